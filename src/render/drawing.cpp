#include "render/drawing.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>
#include <fmt/format.h>

#include "common/files.hpp"

namespace pedroute::render_detail {

Format format_for(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".png") return Format::Png;
  if (ext == ".svg") return Format::Svg;
  if (ext == ".pdf") return Format::Pdf;
  throw std::invalid_argument(path.string() + ": unsupported picture format '" + ext +
                              "' (use .png, .svg or .pdf)");
}

namespace {

void check(cairo_status_t status, const std::filesystem::path& path) {
  if (status != CAIRO_STATUS_SUCCESS)
    throw FileError(path, std::string("cannot draw the picture: ") + cairo_status_to_string(status));
}

}  // namespace

void write_picture(const std::filesystem::path& path, int width, int height, const std::function<void(Cairo*)>& draw) {
  const Format format = format_for(path);  // before creating any file
  width = std::max(width, 1);
  height = std::max(height, 1);
  AtomicFile file(path);
  const std::string temp = file.temp_path().string();
  cairo_surface_t* surface = nullptr;
  switch (format) {
    case Format::Png: surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height); break;
    case Format::Svg: surface = cairo_svg_surface_create(temp.c_str(), width, height); break;
    case Format::Pdf: surface = cairo_pdf_surface_create(temp.c_str(), width, height); break;
  }
  cairo_t* cr = cairo_create(surface);
  try {
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    draw(cr);
    check(cairo_status(cr), path);
  } catch (...) {
    cairo_destroy(cr);
    cairo_surface_destroy(surface);
    throw;
  }
  cairo_destroy(cr);
  cairo_status_t status = CAIRO_STATUS_SUCCESS;
  if (format == Format::Png) {
    status = cairo_surface_write_to_png(surface, temp.c_str());
  } else {
    cairo_surface_finish(surface);  // vector surfaces write their stream here
    status = cairo_surface_status(surface);
  }
  cairo_surface_destroy(surface);
  check(status, path);
  file.commit();
}

void set_colour(Cairo* cr, Colour colour) { cairo_set_source_rgba(cr, colour.r, colour.g, colour.b, colour.a); }

namespace {

void select_font(cairo_t* cr, double size_px, bool bold) {
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size_px);
}

}  // namespace

double text_width(Cairo* cr, const std::string& label, double size_px, bool bold) {
  cairo_save(cr);
  select_font(cr, size_px, bold);
  cairo_text_extents_t extents;
  cairo_text_extents(cr, label.c_str(), &extents);
  cairo_restore(cr);
  return extents.x_advance;
}

double draw_text(Cairo* cr, double x, double y, const std::string& label, const TextStyle& style) {
  cairo_save(cr);
  select_font(cr, style.size_px, style.bold);
  cairo_text_extents_t extents;
  cairo_text_extents(cr, label.c_str(), &extents);
  cairo_translate(cr, x, y);
  cairo_rotate(cr, -style.angle_deg * std::numbers::pi / 180.0);
  double dx = 0.0;
  if (style.align == HAlign::Centre) dx = -extents.x_advance / 2.0;
  if (style.align == HAlign::Right) dx = -extents.x_advance;
  // The middle of a capital letter sits at y: the baseline is ~0.36 em below it, the same for every
  // label, so that rows of labels line up whatever their letters.
  cairo_move_to(cr, dx, 0.36 * style.size_px);
  cairo_text_path(cr, label.c_str());
  if (style.halo) {
    cairo_set_source_rgba(cr, 1, 1, 1, 0.85);
    cairo_set_line_width(cr, std::max(2.0, style.size_px / 5.0));
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_stroke_preserve(cr);
  }
  set_colour(cr, style.colour);
  cairo_fill(cr);
  cairo_restore(cr);
  return extents.x_advance;
}

Ticks nice_ticks(double lo, double hi, int target) {
  Ticks ticks;
  if (!std::isfinite(lo) || !std::isfinite(hi)) {
    lo = 0.0;
    hi = 1.0;
  }
  if (hi < lo) std::swap(lo, hi);
  if (hi - lo <= 1e-12 * std::max(1.0, std::abs(hi))) {  // one value: show a unit range around it
    const double pad = lo == 0.0 ? 1.0 : 0.1 * std::abs(lo);
    lo -= pad;
    hi += pad;
  }
  target = std::max(target, 1);
  const double raw = (hi - lo) / target;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 10.0 * magnitude;
  for (const double m : {1.0, 2.0, 5.0}) {
    if (m * magnitude >= raw * 0.999) {  // smallest round step not below the raw one
      step = m * magnitude;
      break;
    }
  }
  ticks.step = step;
  const double eps = 1e-9;
  ticks.lo = std::floor(lo / step + eps) * step;
  ticks.hi = std::ceil(hi / step - eps) * step;
  const int n = static_cast<int>(std::lround((ticks.hi - ticks.lo) / step));
  for (int k = 0; k <= n; ++k) {
    double v = ticks.lo + k * step;
    if (std::abs(v) < step * 1e-9) v = 0.0;  // no "-0"
    ticks.values.push_back(v);
  }
  ticks.decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + eps)));
  return ticks;
}

std::string format_number(double value, int decimals) {
  if (std::abs(value) < 0.5 * std::pow(10.0, -decimals)) value = 0.0;  // no "-0.0"
  return fmt::format("{:.{}f}", value, decimals);
}

}  // namespace pedroute::render_detail
