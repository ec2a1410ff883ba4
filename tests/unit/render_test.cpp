// Figures: files are written (atomically, in the format of the extension) and pixels land where the
// world-to-pixel mapping, the colour maps and the axis ranges say they must. The plan rectangle is
// located in each picture by filling it with a marker colour first, so the checks do not depend on
// margin sizes.
#include <cairo/cairo.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <string>
#include <unistd.h>

#include <gtest/gtest.h>

#include "render/drawing.hpp"
#include "common/files.hpp"
#include "render/figures.hpp"

namespace pedroute {
namespace {

namespace fs = std::filesystem;

struct Rgb {
  int r = 0, g = 0, b = 0;
};

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint32_t> argb;  // premultiplied; our pictures are opaque (white ground)
  Rgb at(int x, int y) const {
    const std::uint32_t p = argb[static_cast<std::size_t>(y) * width + x];
    return {static_cast<int>((p >> 16) & 0xff), static_cast<int>((p >> 8) & 0xff), static_cast<int>(p & 0xff)};
  }
};

Image load_png(const fs::path& path) {
  cairo_surface_t* s = cairo_image_surface_create_from_png(path.c_str());
  EXPECT_EQ(cairo_surface_status(s), CAIRO_STATUS_SUCCESS) << path;
  Image image;
  image.width = cairo_image_surface_get_width(s);
  image.height = cairo_image_surface_get_height(s);
  const int stride = cairo_image_surface_get_stride(s);
  const unsigned char* data = cairo_image_surface_get_data(s);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      image.argb.push_back(reinterpret_cast<const std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride)[x]);
  cairo_surface_destroy(s);
  return image;
}

bool near(Rgb a, Rgb b, int tolerance) {
  return std::abs(a.r - b.r) <= tolerance && std::abs(a.g - b.g) <= tolerance && std::abs(a.b - b.b) <= tolerance;
}
Rgb bytes(Colour c) {
  return {static_cast<int>(std::lround(c.r * 255)), static_cast<int>(std::lround(c.g * 255)),
          static_cast<int>(std::lround(c.b * 255))};
}

struct PixelBox {
  int x0 = std::numeric_limits<int>::max(), y0 = std::numeric_limits<int>::max(), x1 = -1, y1 = -1;
  bool empty() const { return x1 < 0; }
};
template <class Predicate>
PixelBox box_of(const Image& image, Predicate predicate) {
  PixelBox b;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (predicate(image.at(x, y))) {
        b.x0 = std::min(b.x0, x);
        b.y0 = std::min(b.y0, y);
        b.x1 = std::max(b.x1, x);
        b.y1 = std::max(b.y1, y);
      }
  return b;
}

// A fresh directory per test, removed afterwards.
class RenderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("pedroute_render_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::vector<std::string> files() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir_)) names.push_back(entry.path().filename().string());
    return names;
  }
  fs::path dir_;
};

Polygon rect(double x0, double y0, double x1, double y1) { return {{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, {}}; }

constexpr Colour kMarker{1, 0, 0};  // pure red fills the plan so that tests can find it
bool is_marker(Rgb p) { return p.r == 255 && p.g == 0 && p.b == 0; }

// cairo keeps font caches for the life of the process; release them at exit so that the sanitizer
// build (LeakSanitizer) reports only leaks of ours.
class CairoCaches : public ::testing::Environment {
 public:
  void TearDown() override { cairo_debug_reset_static_data(); }
};
[[maybe_unused]] ::testing::Environment* const kCairoCaches = ::testing::AddGlobalTestEnvironment(new CairoCaches);

TEST(ColourMaps, EndpointsAndMiddleMatchPublishedValues) {
  // matplotlib's viridis: #440154 at 0, #21918c at 0.5, #fde725 at 1; magma: #000004 … #fcfdbf.
  EXPECT_TRUE(near(bytes(viridis(0.0)), {0x44, 0x01, 0x54}, 1));
  EXPECT_TRUE(near(bytes(viridis(0.5)), {0x21, 0x91, 0x8c}, 2));
  EXPECT_TRUE(near(bytes(viridis(1.0)), {0xfd, 0xe7, 0x25}, 1));
  EXPECT_TRUE(near(bytes(magma(0.0)), {0x00, 0x00, 0x04}, 1));
  EXPECT_TRUE(near(bytes(magma(1.0)), {0xfc, 0xfd, 0xbf}, 1));
  // Out of range and NaN clamp to the ends.
  EXPECT_TRUE(near(bytes(viridis(-3.0)), bytes(viridis(0.0)), 0));
  EXPECT_TRUE(near(bytes(viridis(7.0)), bytes(viridis(1.0)), 0));
  EXPECT_TRUE(near(bytes(magma(std::nan(""))), bytes(magma(0.0)), 0));
}

double luminance(Colour c) {  // relative luminance of sRGB (WCAG)
  const auto lin = [](double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); };
  return 0.2126 * lin(c.r) + 0.7152 * lin(c.g) + 0.0722 * lin(c.b);
}

TEST(ColourMaps, LightnessRisesMonotonically) {
  // The defining property of both maps: value order is lightness order.
  for (Colour (*cmap)(double) : {viridis, magma}) {
    double previous = -1.0;
    for (int k = 0; k <= 200; ++k) {
      const double l = luminance(cmap(k / 200.0));
      EXPECT_GT(l, previous) << "t = " << k / 200.0;
      previous = l;
    }
  }
}

TEST(NiceTicks, CoverTheRangeWithRoundSteps) {
  const std::array<std::array<double, 2>, 7> ranges{
      {{0, 1}, {0.3, 9.7}, {-3, 47}, {152.3, 187.1}, {0, 0.0123}, {1e4, 3.3e4}, {5, 5}}};
  for (const auto& [lo, hi] : ranges) {
    const auto t = render_detail::nice_ticks(lo, hi, 5);
    EXPECT_LE(t.lo, lo);
    EXPECT_GE(t.hi, hi);
    EXPECT_GT(t.hi, t.lo);
    const double mantissa = t.step / std::pow(10.0, std::floor(std::log10(t.step) + 1e-9));
    EXPECT_TRUE(std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 || std::abs(mantissa - 5) < 1e-9)
        << "step " << t.step;
    EXPECT_GE(t.values.size(), 3u);
    EXPECT_LE(t.values.size(), 12u);
    EXPECT_NEAR(t.values.front(), t.lo, 1e-12 * std::max(1.0, std::abs(t.lo)));
    EXPECT_NEAR(t.values.back(), t.hi, 1e-9 * std::max(1.0, std::abs(t.hi)));
  }
}

TEST_F(RenderTest, PngIsWrittenAtomicallyWithThePlanAtScale) {
  const double ppm = 20.0;
  Canvas canvas({{0, 0}, {10, 5}}, ppm, "A title");
  canvas.fill_polygon(rect(0, 0, 10, 5), kMarker);
  canvas.scale_bar();
  const fs::path path = dir_ / "plan.png";
  canvas.save(path);

  std::ifstream in(path, std::ios::binary);
  std::array<unsigned char, 8> signature{};
  in.read(reinterpret_cast<char*>(signature.data()), 8);
  const std::array<unsigned char, 8> png{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  EXPECT_EQ(signature, png);
  EXPECT_EQ(files(), std::vector<std::string>{"plan.png"});  // no temporary left behind

  const Image image = load_png(path);
  const PixelBox plan = box_of(image, is_marker);
  ASSERT_FALSE(plan.empty());
  EXPECT_NEAR(plan.x1 - plan.x0 + 1, 10 * ppm, 1);  // equal aspect at the requested scale
  EXPECT_NEAR(plan.y1 - plan.y0 + 1, 5 * ppm, 1);
  EXPECT_GE(plan.y0, 18);                      // room for the title above
  EXPECT_GE(image.height - 1 - plan.y1, 10);   // and for the scale bar below
  EXPECT_GE(image.width, 10 * ppm);
}

// World [-1, 11] × [-1, 6] filled with the marker; cells cover [0, 10] × [0, 5] with h = 1.
struct RasterSetup {
  static constexpr double ppm = 20.0;
  Box world{{-1, -1}, {11, 6}};
  int nx = 10, ny = 5;
};
// Pixel at world point p given the located plan box (y up).
std::array<int, 2> pixel_of(const PixelBox& plan, const Box& world, double ppm, Vec2 p) {
  return {plan.x0 + static_cast<int>(std::floor((p.x - world.min.x) * ppm)),
          plan.y0 + static_cast<int>(std::floor((world.max.y - p.y) * ppm))};
}

TEST_F(RenderTest, RasterOfLinearFieldShowsViridisEndpointsAtTheEnds) {
  const RasterSetup s;
  for (const bool along_y : {false, true}) {
    Canvas canvas(s.world, s.ppm, "");
    canvas.fill_polygon(rect(s.world.min.x, s.world.min.y, s.world.max.x, s.world.max.y), kMarker);
    const fs::path path = dir_ / (along_y ? "y.png" : "x.png");
    // The plan's red frame, one metre wide around the cells, locates the plan.
    std::vector<double> v(static_cast<std::size_t>(s.nx * s.ny));
    for (int j = 0; j < s.ny; ++j)
      for (int i = 0; i < s.nx; ++i) v[static_cast<std::size_t>(j * s.nx + i)] = along_y ? j : i;
    canvas.raster(0, 0, 1, s.nx, s.ny, v, 0, along_y ? s.ny - 1 : s.nx - 1, viridis);
    canvas.save(path);
    const Image image = load_png(path);
    const PixelBox plan = box_of(image, is_marker);
    ASSERT_NEAR(plan.x1 - plan.x0 + 1, 12 * s.ppm, 1);
    const Vec2 low = along_y ? Vec2{4.5, 0.5} : Vec2{0.5, 2.5};   // cell with the smallest value
    const Vec2 high = along_y ? Vec2{4.5, 4.5} : Vec2{9.5, 2.5};  // cell with the largest value
    const auto [lx, ly] = pixel_of(plan, s.world, s.ppm, low);
    const auto [hx, hy] = pixel_of(plan, s.world, s.ppm, high);
    EXPECT_TRUE(near(image.at(lx, ly), {0x44, 0x01, 0x54}, 2)) << "along_y " << along_y;
    EXPECT_TRUE(near(image.at(hx, hy), {0xfd, 0xe7, 0x25}, 2)) << "along_y " << along_y;
    // Outside the cells the plan shows through.
    const auto [ox, oy] = pixel_of(plan, s.world, s.ppm, {10.5, 5.5});
    EXPECT_TRUE(is_marker(image.at(ox, oy)));
  }
}

TEST_F(RenderTest, NonFiniteCellsAreTransparent) {
  const RasterSetup s;
  Canvas canvas(s.world, s.ppm, "");
  canvas.fill_polygon(rect(s.world.min.x, s.world.min.y, s.world.max.x, s.world.max.y), kMarker);
  std::vector<double> v(static_cast<std::size_t>(s.nx * s.ny), 0.5);
  v[2 * s.nx + 3] = std::numeric_limits<double>::quiet_NaN();
  v[2 * s.nx + 6] = std::numeric_limits<double>::infinity();
  v[1 * s.nx + 6] = -std::numeric_limits<double>::infinity();
  canvas.raster(0, 0, 1, s.nx, s.ny, v, 0, 1, magma);
  const fs::path path = dir_ / "nan.png";
  canvas.save(path);
  const Image image = load_png(path);
  const PixelBox plan = box_of(image, is_marker);
  for (const Vec2 hole : {Vec2{3.5, 2.5}, Vec2{6.5, 2.5}, Vec2{6.5, 1.5}}) {
    const auto [x, y] = pixel_of(plan, s.world, s.ppm, hole);
    EXPECT_TRUE(is_marker(image.at(x, y))) << hole.x << ", " << hole.y;
  }
  const auto [x, y] = pixel_of(plan, s.world, s.ppm, {4.5, 2.5});
  EXPECT_TRUE(near(image.at(x, y), bytes(magma(0.5)), 2));
}

TEST_F(RenderTest, HatchIsClippedToTheObstacle) {
  const double ppm = 20.0;
  const Box world{{0, 0}, {10, 10}};
  const Colour blue{0, 0, 1}, hatch{0.6, 0, 0};
  Canvas canvas(world, ppm, "");
  canvas.fill_polygon(rect(0, 0, 10, 10), blue);
  canvas.fill_polygon(rect(3, 3, 7, 7), {1, 1, 1});  // "diagonal red lines on white ground"
  canvas.hatch_polygon(rect(3, 3, 7, 7), hatch, 0.5);
  const fs::path path = dir_ / "hatch.png";
  canvas.save(path);
  const Image image = load_png(path);
  const PixelBox plan = box_of(image, [](Rgb p) { return p.r == 0 && p.g == 0 && p.b == 255; });
  ASSERT_NEAR(plan.x1 - plan.x0 + 1, 10 * ppm, 1);
  int inside = 0, hatched = 0, outside_not_blue = 0;
  for (int y = plan.y0; y <= plan.y1; ++y) {
    for (int x = plan.x0; x <= plan.x1; ++x) {
      const double wx = (x - plan.x0 + 0.5) / ppm, wy = 10 - (y - plan.y0 + 0.5) / ppm;
      const Rgb p = image.at(x, y);
      if (wx > 3.1 && wx < 6.9 && wy > 3.1 && wy < 6.9) {
        ++inside;
        if (near(p, bytes(hatch), 40)) ++hatched;
      } else if (wx < 2.9 || wx > 7.1 || wy < 2.9 || wy > 7.1) {
        if (!(p.r == 0 && p.g == 0 && p.b == 255)) ++outside_not_blue;
      }
    }
  }
  // Lines 1.5 px wide every 0.5 m = 10 px cover roughly 15 % of the square.
  EXPECT_GT(hatched, inside / 20);
  EXPECT_LT(hatched, inside / 2);
  EXPECT_EQ(outside_not_blue, 0);
}

// Columns (relative to the plan's left edge) where a black line darkens the blue ground of a row.
std::vector<double> dark_columns(const Image& image, const PixelBox& plan, int row) {
  std::vector<double> centres;
  int start = -1;
  for (int x = plan.x0; x <= plan.x1 + 1; ++x) {
    const bool dark = x <= plan.x1 && [&] {
      const Rgb p = image.at(x, row);
      return p.b < 200;
    }();
    if (dark && start < 0) start = x;
    if (!dark && start >= 0) {
      centres.push_back(0.5 * (start + x - 1) - plan.x0);
      start = -1;
    }
  }
  return centres;
}

TEST_F(RenderTest, IsoLinesOfLinearFieldLieAtMultiplesOfTheStep) {
  const double ppm = 20.0, h = 0.25;
  const int nx = 40, ny = 16;
  const Box world{{0, 0}, {10, 4}};
  std::vector<double> v(static_cast<std::size_t>(nx * ny));
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) v[static_cast<std::size_t>(j * nx + i)] = (i + 0.5) * h;  // value = x
  for (const bool with_hole : {false, true}) {
    std::vector<double> values = v;
    if (with_hole)  // cells with centres 5.125 … 5.875 m unknown: no line at x = 5 or 6
      for (int j = 0; j < ny; ++j)
        for (int i = 20; i <= 23; ++i) values[static_cast<std::size_t>(j * nx + i)] = kInfinity;
    Canvas canvas(world, ppm, "");
    canvas.fill_polygon(rect(0, 0, 10, 4), {0, 0, 1});
    canvas.iso_lines(0, 0, h, nx, ny, values, 1.0, {0, 0, 0}, 1.0);
    const fs::path path = dir_ / "iso.png";
    canvas.save(path);
    const Image image = load_png(path);
    const PixelBox plan = box_of(image, [](Rgb p) { return p.b > 200 && p.r < 60 && p.g < 60; });
    ASSERT_NEAR(plan.x1 - plan.x0 + 1, 10 * ppm, 1);
    const std::vector<double> columns = dark_columns(image, plan, (plan.y0 + plan.y1) / 2);
    std::vector<int> expected_x = {1, 2, 3, 4, 5, 6, 7, 8, 9};
    if (with_hole) expected_x = {1, 2, 3, 4, 7, 8, 9};
    ASSERT_EQ(columns.size(), expected_x.size()) << "with_hole " << with_hole;
    for (std::size_t k = 0; k < columns.size(); ++k) EXPECT_NEAR(columns[k], expected_x[k] * ppm, 1.0);
  }
}

TEST_F(RenderTest, VectorFormatsAreProducedByExtension) {
  Canvas canvas({{0, 0}, {4, 3}}, 30, "vector");
  canvas.fill_polygon(rect(1, 1, 3, 2), viridis(0.3));
  canvas.colour_bar(0, 10, viridis, "value [m]");
  canvas.legend({{"thing", {1, 0, 0}}});
  for (const std::string name : {"plan.svg", "plan.pdf", "plan.PNG"}) canvas.save(dir_ / name);
  const std::string svg = read_file(dir_ / "plan.svg"), pdf = read_file(dir_ / "plan.pdf");
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_EQ(pdf.rfind("%PDF", 0), 0u);
  EXPECT_GT(svg.size(), 500u);
  EXPECT_GT(pdf.size(), 500u);
  EXPECT_EQ(load_png(dir_ / "plan.PNG").width > 4 * 30, true);
  EXPECT_EQ(files().size(), 3u);
}

TEST_F(RenderTest, UnknownExtensionThrowsAndWritesNothing) {
  Canvas canvas({{0, 0}, {4, 3}}, 30, "");
  EXPECT_THROW(canvas.save(dir_ / "plan.bmp"), std::invalid_argument);
  EXPECT_THROW(render_plot(dir_ / "plot.txt", {}, {}), std::invalid_argument);
  EXPECT_TRUE(files().empty());
}

Geometry room_with_wall() {
  Geometry g;
  g.walkable.push_back(rect(0, 0, 10, 6));
  g.obstacles.push_back(rect(4, 0, 4.5, 4));
  g.areas.push_back({"start", AreaKind::Origin, rect(0, 0, 1.5, 6)});
  g.areas.push_back({"goal", AreaKind::Destination, rect(9, 0, 10, 6)});
  return g;
}

int count(const Image& image, Rgb colour, int tolerance) {
  int n = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) n += near(image.at(x, y), colour, tolerance) ? 1 : 0;
  return n;
}

TEST_F(RenderTest, FieldFigureShowsFieldObstacleAndTarget) {
  const Geometry g = room_with_wall();
  const Grid grid = rasterise(g, 0.1);
  const DistanceField field = distance_to(grid, g.areas[1].polygon);
  const fs::path path = dir_ / "field.png";
  render_field(path, g, field, g.areas[1].polygon, "distance to goal", 1.0);
  EXPECT_EQ(files(), std::vector<std::string>{"field.png"});
  const Image image = load_png(path);
  EXPECT_GT(image.width, 600);
  // The farthest cells (behind the wall, lower left) carry the top of the map, yellow; the hatch is
  // dark red.
  EXPECT_GT(count(image, bytes(viridis(1.0)), 12), 20);
  EXPECT_GT(count(image, {158, 15, 15}, 30), 50);
}

TEST_F(RenderTest, DensityFigureIsWhiteWhenEmptyAndDarkAtTheMaximum) {
  const Geometry g = room_with_wall();
  const GridSpec lattice{0, 0, 0.2, 50, 30};
  std::vector<double> density(static_cast<std::size_t>(lattice.size()));
  for (int idx = 0; idx < lattice.size(); ++idx) density[idx] = lattice.centre(idx).x > 6.0 ? 9.0 : 0.0;
  const fs::path path = dir_ / "density.png";
  render_density(path, g, lattice, density, "density", 4.0);
  const Image image = load_png(path);
  // Empty floor is white and density above the maximum saturates to (near) black: each covers a
  // large part of the plan (4 m × 6 m of 10 m × 6 m at ~110 px/m).
  const int plan_px = 10 * 6 * 100 * 100;
  EXPECT_GT(count(image, {255, 255, 255}, 0), plan_px / 4);
  EXPECT_GT(count(image, {13, 0, 0}, 14), plan_px / 10);
  EXPECT_GT(count(image, {158, 15, 15}, 30), 50);  // the wall is still hatched on top
}

// Finds the plot frame by walking from the picture's centre to the first dark pixel each way.
PixelBox find_frame(const Image& image) {
  const auto dark = [&](int x, int y) {
    const Rgb p = image.at(x, y);
    return p.r < 90 && p.g < 90 && p.b < 90;
  };
  const int cx = image.width / 2, cy = image.height / 2;
  PixelBox f;
  for (f.x0 = cx; f.x0 > 0 && !dark(f.x0, cy); --f.x0) {}
  for (f.x1 = cx; f.x1 < image.width - 1 && !dark(f.x1, cy); ++f.x1) {}
  for (f.y0 = cy; f.y0 > 0 && !dark(cx, f.y0); --f.y0) {}
  for (f.y1 = cy; f.y1 < image.height - 1 && !dark(cx, f.y1); ++f.y1) {}
  return f;
}
bool saturated(Rgb p) { return std::abs(p.r - p.g) + std::abs(p.g - p.b) + std::abs(p.b - p.r) > 90; }

TEST_F(RenderTest, PlotPlacesAPointAtItsDataCoordinate) {
  // Round data extremes give the axes [0, 10] × [0, 100]; the marker of (2, 80) then sits at 20 %
  // of the frame's width from the left and 80 % of its height from the bottom.
  Series s{"", {0, 2, 10}, {0, 80, 100}};
  PlotOptions options{"plot", "x [m]", "y [s]"};
  const fs::path path = dir_ / "plot.png";
  render_plot(path, {s}, options);
  const Image image = load_png(path);
  EXPECT_EQ(image.width, options.width_px);
  EXPECT_EQ(image.height, options.height_px);
  const PixelBox f = find_frame(image);
  const double x = f.x0 + 0.2 * (f.x1 - f.x0), y = f.y1 - 0.8 * (f.y1 - f.y0);
  int hits = 0;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) hits += saturated(image.at(static_cast<int>(x) + dx, static_cast<int>(y) + dy));
  EXPECT_EQ(hits, 9) << "frame " << f.x0 << ".." << f.x1 << " × " << f.y0 << ".." << f.y1;
}

TEST_F(RenderTest, PlotAxesContainAllData) {
  // Not-round extremes: every point, with its marker, must lie strictly inside the frame, and the
  // data must use most of it (the range is not wildly larger than the data).
  Series a{"", {0.3, 2, 5, 9.7}, {-3, 10, 47, 20}};
  Series b{"", {1, 4, 8}, {5, 30, 0}, true};
  const fs::path path = dir_ / "plot.png";
  render_plot(path, {a, b}, {"", "x", "y"});
  const Image image = load_png(path);
  const PixelBox f = find_frame(image);
  const PixelBox data = box_of(image, saturated);
  ASSERT_FALSE(data.empty());
  EXPECT_GT(data.x0, f.x0 + 1);
  EXPECT_LT(data.x1, f.x1 - 1);
  EXPECT_GT(data.y0, f.y0 + 1);
  EXPECT_LT(data.y1, f.y1 - 1);
  EXPECT_GT(data.x1 - data.x0, 0.8 * (f.x1 - f.x0));
  EXPECT_GT(data.y1 - data.y0, 0.7 * (f.y1 - f.y0));
}

TEST_F(RenderTest, PlotsArePlacedSideBySide) {
  std::vector<Series> left{{"one", {1, 2, 3}, {1, 4, 9}}}, right{{"two", {1, 2}, {3, 2}, true}};
  PlotOptions a{"left", "i", "t [s]"}, b{"right", "i", "share"};
  a.width_px = 400;
  b.width_px = 500;
  b.height_px = 300;
  b.y_from_zero = true;
  const fs::path path = dir_ / "plots.png";
  render_plots(path, {left, right}, {a, b});
  const Image image = load_png(path);
  EXPECT_EQ(image.width, 900);
  EXPECT_EQ(image.height, a.height_px);
  EXPECT_THROW(render_plots(dir_ / "bad.png", {left}, {a, b}), std::invalid_argument);
}

}  // namespace
}  // namespace pedroute
