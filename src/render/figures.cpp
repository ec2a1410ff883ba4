#include "render/figures.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <cairo.h>
#include <fmt/format.h>

#include "render/drawing.hpp"

namespace pedroute {

using render_detail::draw_text;
using render_detail::HAlign;
using render_detail::TextStyle;

namespace {

constexpr Colour kWalkable{0.88, 0.88, 0.88};
constexpr Colour kWalkableEdge{0.45, 0.45, 0.45};
constexpr Colour kObstacle{0.62, 0.06, 0.06};
constexpr Colour kCountingLine{0.1, 0.1, 0.1};
constexpr Colour kStair{0.45, 0.25, 0.60};

Colour kind_colour(AreaKind kind) {
  switch (kind) {
    case AreaKind::Origin: return {0.96, 0.55, 0.10};
    case AreaKind::Destination: return {0.13, 0.63, 0.25};
    case AreaKind::Intermediate: return {0.16, 0.33, 0.85};
    case AreaKind::Measurement: return {0.0, 0.78, 0.88};
  }
  return {};
}

Colour with_alpha(Colour c, double a) {
  c.a = a;
  return c;
}

// White → yellow → red → black: empty floor stays white, crowding reads as heat (the convention of
// pedestrian-simulation density pictures), and the map stays monotone in lightness.
Colour density_colours(double t) {
  static constexpr std::array<std::array<double, 3>, 7> kAnchors{{{1.00, 1.00, 1.00},
                                                                   {1.00, 0.98, 0.62},
                                                                   {1.00, 0.86, 0.20},
                                                                   {0.99, 0.55, 0.06},
                                                                   {0.86, 0.16, 0.05},
                                                                   {0.48, 0.02, 0.02},
                                                                   {0.05, 0.00, 0.00}}};
  if (!(t > 0.0)) t = 0.0;
  if (t > 1.0) t = 1.0;
  const double s = t * (kAnchors.size() - 1);
  const std::size_t k = std::min<std::size_t>(static_cast<std::size_t>(s), kAnchors.size() - 2);
  const double f = s - k;
  return {(1 - f) * kAnchors[k][0] + f * kAnchors[k + 1][0], (1 - f) * kAnchors[k][1] + f * kAnchors[k + 1][1],
          (1 - f) * kAnchors[k][2] + f * kAnchors[k + 1][2]};
}

Vec2 centroid(const Ring& ring) {
  double a = 0, cx = 0, cy = 0;
  for (std::size_t k = 0; k < ring.size(); ++k) {
    const Vec2 p = ring[k], q = ring[(k + 1) % ring.size()];
    const double c = cross(p, q);
    a += c;
    cx += (p.x + q.x) * c;
    cy += (p.y + q.y) * c;
  }
  if (std::abs(a) < 1e-12) {
    Vec2 mean{};
    for (const Vec2& p : ring) mean = mean + p;
    return ring.empty() ? mean : (1.0 / ring.size()) * mean;
  }
  return {cx / (3 * a), cy / (3 * a)};
}

struct GeometryStyle {
  bool fill_walkable = true;
  double area_fill_alpha = 0.25;
};

void draw_obstacles_and_areas(Canvas& canvas, const Geometry& geometry, const GeometryStyle& style) {
  const double ppm = canvas.pixels_per_metre();
  std::vector<std::pair<std::string, Colour>> legend;
  for (const Polygon& walkable : geometry.walkable) canvas.stroke_polygon(walkable, kWalkableEdge, 1.0);
  for (const Polygon& obstacle : geometry.obstacles) {
    canvas.fill_polygon(obstacle, {1, 1, 1});
    canvas.hatch_polygon(obstacle, kObstacle, 6.0 / ppm);  // ~6 px apart at any scale
    canvas.stroke_polygon(obstacle, kObstacle, 1.5);
  }
  if (!geometry.obstacles.empty()) legend.emplace_back("obstacle", kObstacle);
  // Stairs: tinted, with an arrow up the flight through the middle (and its factors beside it).
  for (const Stair& stair : geometry.stairs) {
    canvas.fill_polygon(stair.polygon, with_alpha(kStair, 0.22));
    canvas.stroke_polygon(stair.polygon, kStair, 1.5);
    const Box b = bounding_box(stair.polygon);
    const Vec2 c = centroid(stair.polygon.outer);
    const double half = 0.3 * std::max(std::abs(stair.up.x) * (b.max.x - b.min.x) + std::abs(stair.up.y) * (b.max.y - b.min.y), 0.2);
    const Vec2 tip = c + half * stair.up, n{-stair.up.y, stair.up.x};
    const double head = std::min(0.4 * half, 12.0 / ppm);
    canvas.polyline({c - half * stair.up, tip}, kStair, 2.0);
    canvas.polyline({tip - head * stair.up + 0.6 * head * n, tip, tip - head * stair.up - 0.6 * head * n}, kStair, 2.0);
    canvas.text(c + 14.0 / ppm * n, fmt::format("{}: up x{:.2g}, down x{:.2g}", stair.name, stair.up_factor, stair.down_factor), 10.0, kStair);
  }
  if (!geometry.stairs.empty()) legend.emplace_back("stair (arrow: up)", kStair);
  for (const AreaKind kind : {AreaKind::Origin, AreaKind::Measurement, AreaKind::Intermediate, AreaKind::Destination}) {
    bool any = false;
    for (const Area& area : geometry.areas) {
      if (area.kind != kind) continue;
      any = true;
      const Colour c = kind_colour(kind);
      if (style.area_fill_alpha > 0) canvas.fill_polygon(area.polygon, with_alpha(c, style.area_fill_alpha));
      canvas.stroke_polygon(area.polygon, c, 2.0);
    }
    if (any) legend.emplace_back(std::string(to_string(kind)) + " area", kind_colour(kind));
  }
  // Names last, so that no outline crosses them. A tall narrow area gets its name turned upright.
  for (const Area& area : geometry.areas) {
    const Box b = bounding_box(area.polygon);
    const double w_px = (b.max.x - b.min.x) * ppm, h_px = (b.max.y - b.min.y) * ppm;
    const double text_px = 0.6 * 12.0 * static_cast<double>(area.name.size());
    const bool upright = text_px > w_px && h_px > w_px;
    canvas.text(centroid(area.polygon.outer), area.name, 12.0, {0.05, 0.05, 0.05}, upright ? 90.0 : 0.0);
  }
  for (const CountingLine& line : geometry.lines) {
    canvas.polyline({line.segment.a, line.segment.b}, kCountingLine, 2.0, true);
    canvas.text(0.5 * (line.segment.a + line.segment.b), line.name, 11.0, kCountingLine);
  }
  if (!geometry.lines.empty()) legend.emplace_back("counting line", kCountingLine);
  canvas.legend(legend);
}

void draw_geometry_styled(Canvas& canvas, const Geometry& geometry, const GeometryStyle& style) {
  if (style.fill_walkable)
    for (const Polygon& walkable : geometry.walkable) canvas.fill_polygon(walkable, kWalkable);
  draw_obstacles_and_areas(canvas, geometry, style);
}

// Scale for a plan picture: about 1100 px wide, at most ~700 px tall, within sane bounds.
double plan_scale(const Box& box) {
  const double w = std::max(box.max.x - box.min.x, 1e-3), h = std::max(box.max.y - box.min.y, 1e-3);
  return std::clamp(std::min(1100.0 / w, 700.0 / h), 1.0, 200.0);
}

}  // namespace

void draw_geometry(Canvas& canvas, const Geometry& geometry) { draw_geometry_styled(canvas, geometry, {}); }

void render_field(const std::filesystem::path& path, const Geometry& geometry, const DistanceField& field,
                  const Polygon& target, const std::string& title, double iso_step_m) {
  const Box box = bounding_box(geometry);
  const double ppm = plan_scale(box);
  Canvas canvas(padded(box, 4.0 / ppm), ppm, title);
  for (const Polygon& walkable : geometry.walkable) canvas.fill_polygon(walkable, kWalkable);
  const GridSpec& spec = field.spec();
  const std::vector<double> values(field.values().begin(), field.values().end());
  double hi = 0.0;
  for (const double v : values)
    if (std::isfinite(v)) hi = std::max(hi, v);
  if (!(hi > 0.0)) hi = 1.0;
  canvas.raster(spec.x0, spec.y0, spec.h, spec.nx, spec.ny, values, 0.0, hi, viridis);
  if (iso_step_m > 0.0)  // white, half transparent: visible on dark and light parts of viridis
    canvas.iso_lines(spec.x0, spec.y0, spec.h, spec.nx, spec.ny, values, iso_step_m, {1, 1, 1, 0.55}, 1.0);
  const Colour target_colour = kind_colour(AreaKind::Destination);
  canvas.fill_polygon(target, with_alpha(target_colour, 0.55));
  canvas.stroke_polygon(target, {0.0, 0.35, 0.1}, 3.0);
  draw_obstacles_and_areas(canvas, geometry, {false, 0.0});
  canvas.colour_bar(0.0, hi, viridis, "distance to target [m]");
  canvas.scale_bar();
  std::vector<std::pair<std::string, Colour>> legend{{"target", target_colour}};
  if (iso_step_m > 0.0) legend.emplace_back(fmt::format("iso-line every {:g} m", iso_step_m), Colour{1, 1, 1});
  bool unreachable = false;  // walkable cells the march never reached show the plain floor colour
  for (int idx = 0; idx < spec.size() && !unreachable; ++idx)
    unreachable = !std::isfinite(values[idx]) && is_walkable(geometry, spec.centre(idx));
  if (unreachable) legend.emplace_back("unreachable", kWalkable);
  canvas.legend(legend);
  canvas.save(path);
}

void render_density(const std::filesystem::path& path, const Geometry& geometry, const GridSpec& lattice,
                    const std::vector<double>& density, const std::string& title, double max_density) {
  if (density.size() != static_cast<std::size_t>(lattice.size()))
    throw std::invalid_argument(
        fmt::format("render_density: {} values for a {}×{} lattice", density.size(), lattice.nx, lattice.ny));
  if (!(max_density > 0.0)) max_density = 1.0;
  const Box box = bounding_box(geometry);
  const double ppm = plan_scale(box);
  Canvas canvas(padded(box, 4.0 / ppm), ppm, title);
  // Only walkable cells are coloured; elsewhere the obstacles' hatching shows.
  std::vector<double> shown(density.size(), std::numeric_limits<double>::quiet_NaN());
  for (int idx = 0; idx < lattice.size(); ++idx)
    if (is_walkable(geometry, lattice.centre(idx))) shown[idx] = density[idx];
  canvas.raster(lattice.x0, lattice.y0, lattice.h, lattice.nx, lattice.ny, shown, 0.0, max_density, density_colours);
  draw_obstacles_and_areas(canvas, geometry, {false, 0.0});
  canvas.colour_bar(0.0, max_density, density_colours, "density [P/m²]");
  canvas.scale_bar();
  canvas.save(path);
}

// ---- plots ---------------------------------------------------------------------------------------

namespace {

// Distinguishable colours (Tableau 10 order, deuteranopia-friendlier first pairs).
constexpr std::array<Colour, 10> kPalette{{{0.122, 0.467, 0.706},
                                           {1.000, 0.498, 0.055},
                                           {0.173, 0.627, 0.173},
                                           {0.839, 0.153, 0.157},
                                           {0.580, 0.404, 0.741},
                                           {0.549, 0.337, 0.294},
                                           {0.890, 0.467, 0.761},
                                           {0.498, 0.498, 0.498},
                                           {0.737, 0.741, 0.133},
                                           {0.090, 0.745, 0.812}}};

std::vector<Colour> series_colours(const std::vector<Series>& series) {
  std::vector<Colour> colours;
  int next = 0;
  for (const Series& s : series) {
    const int index = s.colour_index >= 0 ? s.colour_index : next++;
    colours.push_back(kPalette[static_cast<std::size_t>(index) % kPalette.size()]);
  }
  return colours;
}

void data_range(const std::vector<Series>& series, bool y, double& lo, double& hi) {
  lo = std::numeric_limits<double>::infinity();
  hi = -lo;
  for (const Series& s : series) {
    const std::size_t n = std::min(s.x.size(), s.y.size());
    for (std::size_t k = 0; k < n; ++k) {
      if (!std::isfinite(s.x[k]) || !std::isfinite(s.y[k])) continue;
      const double v = y ? s.y[k] : s.x[k];
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  if (!(lo <= hi)) {
    lo = 0.0;
    hi = 1.0;
  }
}

constexpr double kPlotText = 13.0;

void draw_marker(cairo_t* cr, double x, double y, Colour colour, bool hollow) {
  cairo_new_path(cr);
  cairo_arc(cr, x, y, 3.5, 0, 2 * std::numbers::pi);
  if (hollow) {
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_fill_preserve(cr);
    render_detail::set_colour(cr, colour);
    cairo_set_line_width(cr, 1.6);
    cairo_stroke(cr);
  } else {
    render_detail::set_colour(cr, colour);
    cairo_fill(cr);
  }
}

void set_series_line(cairo_t* cr, const Series& s, Colour colour) {
  render_detail::set_colour(cr, colour);
  cairo_set_line_width(cr, 2.0);
  if (s.dashed) {
    const double dashes[] = {7.0, 4.0};
    cairo_set_dash(cr, dashes, 2, 0.0);
  } else {
    cairo_set_dash(cr, nullptr, 0, 0.0);
  }
}

// One plot in the rectangle [ox, ox + width] × [0, height].
void draw_plot(cairo_t* cr, double ox, const std::vector<Series>& series, const PlotOptions& options) {
  const double width = options.width_px, height = options.height_px;
  const std::vector<Colour> colours = series_colours(series);
  double x_lo, x_hi, y_lo, y_hi;
  data_range(series, false, x_lo, x_hi);
  data_range(series, true, y_lo, y_hi);
  if (!std::isnan(options.x_include)) x_lo = std::min(x_lo, options.x_include), x_hi = std::max(x_hi, options.x_include);
  if (options.y_from_zero) {
    y_lo = std::min(y_lo, 0.0);
    y_hi = std::max(y_hi, 0.0);
  }

  const double top = options.title.empty() ? 16.5 : 44.5;
  const double bottom = std::round(height - (options.x_label.empty() ? 36.0 : 58.0)) + 0.5;
  const int y_target = std::clamp(static_cast<int>((bottom - top) / 70.0), 3, 8);
  const auto yt = render_detail::nice_ticks(y_lo, y_hi, y_target);
  double tick_w = 0;
  for (const double v : yt.values)
    tick_w = std::max(tick_w, render_detail::text_width(cr, render_detail::format_number(v, yt.decimals), kPlotText));
  // Frame edges on pixel centres (x.5) so that the 1 px frame is crisp.
  const double left = std::round(ox + 14.0 + (options.y_label.empty() ? 0.0 : kPlotText + 10.0) + tick_w + 10.0) + 0.5;

  // Legend column to the right of the frame, so that it never hides data.
  double legend_w = 0;
  bool any_label = false;
  for (const Series& s : series) {
    if (s.label.empty()) continue;
    any_label = true;
    legend_w = std::max(legend_w, render_detail::text_width(cr, s.label, kPlotText));
  }
  const double swatch = 30.0;
  if (any_label) legend_w += swatch + 8.0 + 20.0;
  const double right = std::round(ox + width - 20.0 - legend_w) + 0.5;
  const int x_target = std::clamp(static_cast<int>((right - left) / 90.0), 3, 10);
  const auto xt = render_detail::nice_ticks(x_lo, x_hi, x_target);

  const auto to_x = [&](double x) { return left + (x - xt.lo) / (xt.hi - xt.lo) * (right - left); };
  const auto to_y = [&](double y) { return bottom - (y - yt.lo) / (yt.hi - yt.lo) * (bottom - top); };

  // Grid and ticks.
  cairo_set_line_width(cr, 1.0);
  TextStyle tick_style;
  tick_style.size_px = kPlotText;
  for (const double v : xt.values) {
    const double x = std::round(to_x(v)) + 0.5;
    cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
    cairo_move_to(cr, x, top);
    cairo_line_to(cr, x, bottom);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.15, 0.15, 0.15);
    cairo_move_to(cr, x, bottom);
    cairo_line_to(cr, x, bottom + 5);
    cairo_stroke(cr);
    tick_style.align = HAlign::Centre;
    draw_text(cr, x, bottom + 8 + kPlotText / 2, render_detail::format_number(v, xt.decimals), tick_style);
  }
  for (const double v : yt.values) {
    const double y = std::round(to_y(v)) + 0.5;
    cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
    cairo_move_to(cr, left, y);
    cairo_line_to(cr, right, y);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.15, 0.15, 0.15);
    cairo_move_to(cr, left - 5, y);
    cairo_line_to(cr, left, y);
    cairo_stroke(cr);
    tick_style.align = HAlign::Right;
    draw_text(cr, left - 8, y, render_detail::format_number(v, yt.decimals), tick_style);
  }

  // Series. The axes are rounded out to whole ticks, so data fits by construction; the clip, a few
  // pixels wider than the frame, lets a marker on the frame show whole.
  cairo_save(cr);
  cairo_rectangle(cr, left - 6, top - 6, right - left + 12, bottom - top + 12);
  cairo_clip(cr);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (std::size_t s = 0; s < series.size(); ++s) {
    const Series& ser = series[s];
    const std::size_t n = std::min(ser.x.size(), ser.y.size());
    cairo_new_path(cr);
    bool pen_down = false;
    for (std::size_t k = 0; k < n; ++k) {
      if (!std::isfinite(ser.x[k]) || !std::isfinite(ser.y[k])) {
        pen_down = false;  // a gap in the data is a gap in the line
        continue;
      }
      if (pen_down)
        cairo_line_to(cr, to_x(ser.x[k]), to_y(ser.y[k]));
      else
        cairo_move_to(cr, to_x(ser.x[k]), to_y(ser.y[k]));
      pen_down = true;
    }
    set_series_line(cr, ser, colours[s]);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0.0);
    if (n <= 60)  // few points (iterations): mark them; dashed series get hollow marks
      for (std::size_t k = 0; k < n; ++k)
        if (std::isfinite(ser.x[k]) && std::isfinite(ser.y[k]))
          draw_marker(cr, to_x(ser.x[k]), to_y(ser.y[k]), colours[s], ser.dashed);
  }
  cairo_restore(cr);

  // Frame.
  cairo_set_source_rgb(cr, 0.15, 0.15, 0.15);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, left, top, right - left, bottom - top);
  cairo_stroke(cr);

  // Labels.
  TextStyle label_style;
  label_style.size_px = kPlotText + 1;
  label_style.align = HAlign::Centre;
  if (!options.x_label.empty())
    draw_text(cr, (left + right) / 2, bottom + 8 + kPlotText + 14 + kPlotText / 2, options.x_label, label_style);
  if (!options.y_label.empty()) {
    label_style.angle_deg = 90.0;
    draw_text(cr, ox + 14.0 + (kPlotText + 1) / 2, (top + bottom) / 2, options.y_label, label_style);
  }
  if (!options.title.empty()) {
    TextStyle title_style;
    title_style.size_px = 16.0;
    title_style.bold = true;
    title_style.align = HAlign::Centre;
    draw_text(cr, (left + right) / 2, 22.0, options.title, title_style);
  }

  // Legend entries: a short line (dashed like the series) with a marker, and the label.
  double ly = top + 10.0;
  const double lx = right + 20.0;
  for (std::size_t s = 0; s < series.size(); ++s) {
    if (series[s].label.empty()) continue;
    cairo_new_path(cr);
    cairo_move_to(cr, lx, ly);
    cairo_line_to(cr, lx + swatch, ly);
    set_series_line(cr, series[s], colours[s]);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0.0);
    draw_marker(cr, lx + swatch / 2, ly, colours[s], series[s].dashed);
    TextStyle style;
    style.size_px = kPlotText;
    draw_text(cr, lx + swatch + 8.0, ly, series[s].label, style);
    ly += 22.0;
  }
}

}  // namespace

void render_plot(const std::filesystem::path& path, const std::vector<Series>& series, const PlotOptions& options) {
  render_plots(path, {series}, {options});
}

void render_plots(const std::filesystem::path& path, const std::vector<std::vector<Series>>& panels,
                  const std::vector<PlotOptions>& options) {
  if (panels.size() != options.size())
    throw std::invalid_argument(
        fmt::format("render_plots: {} panels but {} option sets", panels.size(), options.size()));
  int width = 0, height = 0;
  for (const PlotOptions& o : options) {
    if (o.width_px < 200 || o.height_px < 150)
      throw std::invalid_argument("render_plots: a panel must be at least 200×150 px");
    width += o.width_px;
    height = std::max(height, o.height_px);
  }
  render_detail::write_picture(path, width, height, [&](render_detail::Cairo* cr) {
    double ox = 0;
    for (std::size_t p = 0; p < panels.size(); ++p) {
      draw_plot(cr, ox, panels[p], options[p]);
      ox += options[p].width_px;
    }
  });
}

}  // namespace pedroute
