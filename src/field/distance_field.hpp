// Eikonal distance / travel-time fields: F(x)·|∇T(x)| = 1 with T = 0 on the source cells, solved by
// Fast Marching (Sethian 1996) with the second-order upwind stencil where available (as scikit-fmm),
// first order otherwise. Non-walkable and unreachable cells hold +∞, never NaN.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "field/grid.hpp"

namespace pedroute {

struct FastMarchingOptions {
  int order = 2;                          // 1 or 2
  std::span<const double> speed = {};     // F per cell (size nx*ny), empty = 1 everywhere
  double stop_at = kInfinity;             // stop marching once T exceeds this (narrow band)
  std::span<const std::uint8_t> region = {};  // optional mask restricting the march (1 = allowed)
  std::span<const double> source_values = {}; // optional initial T per source (default 0)
};

// A scalar field on a grid plus its precomputed gradient, so that sampling in the simulation's hot
// loop is a bilinear lookup.
class DistanceField {
 public:
  DistanceField() = default;
  DistanceField(GridSpec spec, std::vector<double> values);
  // New values on the same grid (size spec().size(), else std::invalid_argument), reusing this
  // field's buffers: a field recomputed every interval allocates nothing.
  void assign(std::span<const double> values);

  const GridSpec& spec() const { return spec_; }
  std::span<const double> values() const { return values_; }
  double at_cell(int idx) const { return values_[idx]; }

  // Bilinear interpolation over finite neighbours; +∞ if none is finite.
  double value(Vec2 p) const;
  // Unit walking direction −∇T/|∇T| at p (bilinear interpolation of cell gradients, one-sided
  // differences next to obstacles). Returns {0,0} only where no finite neighbour exists.
  Vec2 direction(Vec2 p) const;
  // Raw gradient ∇T at p (interpolated).
  Vec2 gradient(Vec2 p) const;

 private:
  void compute_gradient();
  GridSpec spec_{};
  std::vector<double> values_;
  std::vector<float> gx_, gy_;  // cell gradients; 0 where undefined
  // 1 where cell (i, j) and its neighbours (i+1, j), (i, j+1), (i+1, j+1) all exist and are finite:
  // the bilinear stencil anchored there needs no per-corner checks (the common case).
  std::vector<std::uint8_t> full_block_;
};

// Fast Marching from the given source cells (T = 0 there, or options.source_values). A one-shot
// wrapper around MarchingWorkspace (marching_workspace.hpp), which fields re-solved often should keep.
std::vector<double> fast_marching(const Grid& grid, std::span<const int> sources,
                                  const FastMarchingOptions& options = {});

// Fast Marching sources for a distance map to an area polygon with sub-cell accuracy: the walkable
// cells inside it (value 0) and the walkable cells touching them from outside, valued with their
// exact distance to the polygon's edges. Seeding the march this way puts the zero level on the
// polygon, not on the staircase of its cells, so the walking direction near an intermediate area's
// iso-line edge is not bent by the grid (seed §1.1). distance_to() uses it; pass cells/values to fast_marching()
// for other uses. With a speed field the outside values are travel times (distance / F).
struct FieldSources {
  std::vector<int> cells;
  std::vector<double> values;
};
FieldSources polygon_sources(const Grid& grid, const Polygon& polygon, std::span<const double> speed = {});
// The same for the union of several polygons (a destination set): zero inside any, the distance to
// the nearest edge of any outside.
FieldSources polygon_sources(const Grid& grid, std::span<const Polygon> polygons, std::span<const double> speed = {});

// Distance field to an area polygon, seeded with polygon_sources (options.source_values is ignored).
DistanceField distance_to(const Grid& grid, const Polygon& target, const FastMarchingOptions& options = {});
// Distance field to the union of several polygons (the nearest of them).
DistanceField distance_to(const Grid& grid, std::span<const Polygon> targets, const FastMarchingOptions& options = {});

}  // namespace pedroute
