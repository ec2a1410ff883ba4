// Ready-made figures built on Canvas: the distance-field picture, density maps and x–y plots.
#pragma once

#include <cmath>

#include <filesystem>
#include <string>
#include <vector>

#include "field/distance_field.hpp"
#include "render/canvas.hpp"

namespace pedroute {

// Draws walkable area (light), obstacles (hatched) and named areas (outlined, labelled by kind
// colour: origin orange, destination green, intermediate blue, measurement cyan).
void draw_geometry(Canvas& canvas, const Geometry& geometry);

// The `pedroute field` picture: geometry, colour map of the field in metres, iso-lines every
// iso_step_m, the target highlighted, colour bar, scale bar.
void render_field(const std::filesystem::path& path, const Geometry& geometry, const DistanceField& field,
                  const Polygon& target, const std::string& title, double iso_step_m = 1.0);

// Density heat map (P/m²) with geometry and colour bar over [0, max_density].
void render_density(const std::filesystem::path& path, const Geometry& geometry, const GridSpec& lattice,
                    const std::vector<double>& density, const std::string& title, double max_density = 4.0);

struct Series {
  std::string label;
  std::vector<double> x, y;
  bool dashed = false;
  int colour_index = -1;  // -1: next in the palette
};

struct PlotOptions {
  std::string title, x_label, y_label;
  int width_px = 900, height_px = 560;
  bool y_from_zero = false;
  double x_include = NAN;  // widen the x axis to include this value (NaN: the data's range alone)
};

// Line plot with axes, ticks, grid and legend (the seed's Figs. 7 and 8).
void render_plot(const std::filesystem::path& path, const std::vector<Series>& series, const PlotOptions& options);

// Several plots side by side in one picture (e.g. Fig. 7 left/right).
void render_plots(const std::filesystem::path& path, const std::vector<std::vector<Series>>& panels,
                  const std::vector<PlotOptions>& options);

}  // namespace pedroute
