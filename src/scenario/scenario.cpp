// The scenario file: JSON → Scenario with full validation, and Scenario → JSON.
// Every problem is a ScenarioError(file, JSON pointer, reason) with the most precise pointer we can
// give; the format and the rules are documented in docs/scenario-format.md.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <set>
#include <stdexcept>
#include <string_view>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "common/files.hpp"
#include "geometry/cleanup.hpp"
#include "geometry/tolerance.hpp"
#include "model/social_force.hpp"
#include "scenario/json_reader.hpp"
#include "scenario/scenario.hpp"
#include "scenario/suggestion.hpp"
#include "scenario/validate.hpp"

namespace pedroute {
namespace {

using namespace json_input;

// Every SocialForceParams field, by its C++ name (scenario keys are the same names).
#define PEDROUTE_SOCIAL_FORCE_FIELDS(X) \
  X(tau_s) X(a_iso) X(b_iso) X(lambda) X(a_mean) X(b_mean) X(vd_s) X(noise) X(neighbours) \
  X(search_radius) X(a_wall) X(b_wall) X(wall_range) X(wall_anisotropy) X(vmax_factor) X(use_iso) X(use_mean) \
  X(stepping_space_s) X(stepping_space_lane_m)

// The scenario's own reads (points, rings, polygons) on top of the typed JSON reads.
class Parser : public Reader {
 public:
  using Reader::Reader;

  Vec2 point(const json& j, const std::string& ptr) const {
    if (!j.is_array() || j.size() != 2) fail(ptr, "a point must be an array [x, y]");
    return {coordinate(j[0], join(ptr, 0)), coordinate(j[1], join(ptr, 1))};
  }

  // Polygon algebra and grids are exact enough only within kMaxCoordinate_m (geometry/tolerance.hpp).
  double coordinate(const json& j, const std::string& ptr) const {
    const double v = number(j, ptr);
    if (std::abs(v) > kMaxCoordinate_m)
      fail(ptr, fmt::format("coordinate {} is too large: pedroute accepts |x|, |y| ≤ {:g} m", v, kMaxCoordinate_m));
    return v;
  }

  Ring ring(const json& j, const std::string& ptr) const {
    array(j, ptr);
    Ring out;
    for (std::size_t i = 0; i < j.size(); ++i) out.push_back(point(j[i], join(ptr, i)));
    return out;
  }

  // Self-intersection gets its own message (Boost's "wrong orientation" would hide it for a bow tie).
  void ring_crossing(const Ring& r, const std::string& ptr) const {
    const std::size_t n = r.size();
    if (n < 4) return;
    for (std::size_t a = 0; a < n; ++a)
      for (std::size_t b = a + 2; b < n; ++b) {
        if (a == 0 && b == n - 1) continue;  // neighbours through the closing point
        if (segments_intersect(r[a], r[(a + 1) % n], {r[b], r[(b + 1) % n]}))
          fail(ptr, fmt::format("invalid polygon: self-intersecting (edge {}–{} crosses edge {}–{})", a, (a + 1) % n,
                                b, (b + 1) % n));
      }
  }

  static std::vector<const Ring*> rings_of(const Polygon& p) {
    std::vector<const Ring*> rings{&p.outer};
    for (const Ring& h : p.holes) rings.push_back(&h);
    return rings;
  }

  Polygon polygon(const json& j, const std::string& ptr) const {
    Polygon p;
    if (j.is_string()) {
      try {
        p = polygon_from_wkt(j.get<std::string>());
      } catch (const std::invalid_argument& e) {
        fail(ptr, e.what());
      }
    } else if (j.is_array()) {
      p.outer = ring(j, ptr);
    } else if (j.is_object()) {
      object(j, ptr, {"outer", "holes"}, {"outer"});
      p.outer = ring(j["outer"], join(ptr, "outer"));
      if (j.contains("holes")) {
        const std::string hp = join(ptr, "holes");
        array(j["holes"], hp);
        for (std::size_t i = 0; i < j["holes"].size(); ++i) p.holes.push_back(ring(j["holes"][i], join(hp, i)));
      }
    } else {
      fail(ptr, fmt::format("a polygon must be an array of points, an object {{\"outer\", \"holes\"}} or a WKT "
                            "string, got {}", type_name(j)));
    }
    // WKT text bypasses point(): its numbers get the same checks here.
    for (const Ring* r : rings_of(p))
      for (Vec2 q : *r)
        if (!std::isfinite(q.x) || !std::isfinite(q.y) || std::abs(q.x) > kMaxCoordinate_m ||
            std::abs(q.y) > kMaxCoordinate_m)
          fail(ptr, fmt::format("point ({}, {}) is not finite or too large: pedroute accepts |x|, |y| ≤ {:g} m", q.x,
                                q.y, kMaxCoordinate_m));
    // Repeated and collinear points (the closing point too) within the tolerance go; our rings store
    // each corner once. What is left must be a polygon, and not a sliver.
    auto cleaned = [&](const Ring& r) {
      Ring c = without_redundant_points(r);
      if (r.size() >= 3 && c.size() < 3)
        fail(ptr, fmt::format("invalid polygon: a sliver, it collapses to fewer than 3 points within the geometry "
                              "tolerance of {:g} m",
                              kGeometryTolerance_m));
      return c;
    };
    p.outer = cleaned(p.outer);
    for (Ring& h : p.holes) h = cleaned(h);
    ring_crossing(p.outer, ptr);
    for (const Ring& h : p.holes) ring_crossing(h, ptr);
    if (const std::string problem = polygon_problem(p); !problem.empty())
      fail(ptr, fmt::format("invalid polygon: {}", problem));
    if (const double w = mean_width(p); w < kGeometryTolerance_m)
      fail(ptr, fmt::format("invalid polygon: a sliver, {:.2g} m wide on average (2 x area / perimeter), thinner than "
                            "the geometry tolerance of {:g} m",
                            w, kGeometryTolerance_m));
    return p;
  }

};

// ----------------------------------------------------------------------------------------------
// Sections

GridSettings parse_grid(const Parser& P, const json& j, const std::string& ptr) {
  P.object(j, ptr, {"cell_size", "wall_penalty", "wall_penalty_range", "wall_penalty_min_speed",
                    "wall_penalty_in_narrow_passages", "memory_limit_mb"});
  GridSettings g;
  P.opt(j, ptr, "cell_size", g.cell_size, {0.0, 5.0, true, false});
  P.opt(j, ptr, "wall_penalty", g.wall_penalty);
  P.opt(j, ptr, "wall_penalty_range", g.wall_penalty_range, kNonNegative);
  P.opt(j, ptr, "wall_penalty_min_speed", g.wall_penalty_min_speed, {0.0, 1.0, true, false});
  P.opt(j, ptr, "wall_penalty_in_narrow_passages", g.wall_penalty_in_narrow_passages);
  P.opt(j, ptr, "memory_limit_mb", g.memory_limit_mb, kPositive);
  return g;
}

// Applies "parameters" overrides onto p.
void parse_parameters(const Parser& P, const json& j, const std::string& ptr, SocialForceParams& p) {
#define PEDROUTE_KEY(name) #name,
  P.object(j, ptr, {PEDROUTE_SOCIAL_FORCE_FIELDS(PEDROUTE_KEY)});
#undef PEDROUTE_KEY
  P.opt(j, ptr, "tau_s", p.tau_s, kPositive);
  P.opt(j, ptr, "a_iso", p.a_iso, kNonNegative);
  P.opt(j, ptr, "b_iso", p.b_iso, kPositive);
  P.opt(j, ptr, "lambda", p.lambda, {0.0, 1.0});
  P.opt(j, ptr, "a_mean", p.a_mean, kNonNegative);
  P.opt(j, ptr, "b_mean", p.b_mean, kPositive);
  P.opt(j, ptr, "vd_s", p.vd_s, kNonNegative);
  P.opt(j, ptr, "noise", p.noise, kNonNegative);
  // The model keeps at most kMaxNeighbours per pedestrian (and refuses more when it is built).
  P.opt(j, ptr, "neighbours", p.neighbours, {0.0, static_cast<double>(kMaxNeighbours)});
  P.opt(j, ptr, "search_radius", p.search_radius, kPositive);
  P.opt(j, ptr, "a_wall", p.a_wall, kNonNegative);
  P.opt(j, ptr, "b_wall", p.b_wall, kPositive);
  P.opt(j, ptr, "wall_range", p.wall_range, kPositive);
  P.opt(j, ptr, "wall_anisotropy", p.wall_anisotropy);
  P.opt(j, ptr, "vmax_factor", p.vmax_factor, {1.0, 10.0});
  P.opt(j, ptr, "use_iso", p.use_iso);
  P.opt(j, ptr, "use_mean", p.use_mean);
  P.opt(j, ptr, "stepping_space_s", p.stepping_space_s, kNonNegative);
  P.opt(j, ptr, "stepping_space_lane_m", p.stepping_space_lane_m, kNonNegative);
}

SpeedDistribution parse_speed(const Parser& P, const json& j, const std::string& ptr) {
  if (!j.is_object()) P.fail(ptr, fmt::format("expected an object, got {}", type_name(j)));
  if (!j.contains("distribution")) P.fail(ptr, "missing required key 'distribution'");
  const std::string kind = P.choice(j["distribution"], join(ptr, "distribution"), {"uniform", "normal"});
  SpeedDistribution s;
  if (kind == "uniform") {
    P.object(j, ptr, {"distribution", "min", "max"}, {"min", "max"});
    s.kind = SpeedDistribution::Kind::Uniform;
    s.a = P.number(j["min"], join(ptr, "min"), kPositive);
    s.b = P.number(j["max"], join(ptr, "max"), {0.0, 10.0, true, false});
    if (s.b < s.a) P.fail(join(ptr, "max"), fmt::format("max {} is below min {}", s.b, s.a));
  } else {
    P.object(j, ptr, {"distribution", "mean", "sd", "min", "max"}, {"mean", "sd"});
    s.kind = SpeedDistribution::Kind::Normal;
    s.a = P.number(j["mean"], join(ptr, "mean"), {0.0, 10.0, true, false});
    s.b = P.number(j["sd"], join(ptr, "sd"), kNonNegative);
    P.opt(j, ptr, "min", s.clip_min, kPositive);
    P.opt(j, ptr, "max", s.clip_max, {0.0, 10.0, true, false});
    if (s.clip_max < s.clip_min) P.fail(join(ptr, "max"), fmt::format("max {} is below min {}", s.clip_max, s.clip_min));
  }
  return s;
}

// {"min", "max"}: a body radius drawn uniformly in [min, max] [m].
void parse_radius(const Parser& P, const json& j, const std::string& ptr, PedestrianType& t) {
  P.object(j, ptr, {"min", "max"}, {"min", "max"});
  t.radius_min = P.number(j["min"], join(ptr, "min"), {0.0, 1.0, true, false});
  t.radius_max = P.number(j["max"], join(ptr, "max"), {0.0, 1.0, true, false});
  if (t.radius_max < t.radius_min) P.fail(join(ptr, "max"), fmt::format("max {} is below min {}", t.radius_max, t.radius_min));
}

ModelSettings parse_model(const Parser& P, const json& j, const std::string& ptr) {
  ModelSettings m;
  P.object(j, ptr, {"time_step_s", "max_time_s", "preset", "parameters", "radius", "types"});
  P.opt(j, ptr, "time_step_s", m.time_step_s, {0.0, 1.0, true, false});
  P.opt(j, ptr, "max_time_s", m.max_time_s, kPositive);
  if (m.max_time_s < m.time_step_s)
    P.fail(join(ptr, "max_time_s"), fmt::format("must be at least one time step ({} s)", m.time_step_s));
  if (j.contains("preset")) {
    const std::string name = P.choice(j["preset"], join(ptr, "preset"),
                                      {"viswalk", "johansson-circular", "johansson-elliptical-1", "johansson-elliptical-2"});
    m.params = *social_force_preset(name);
  }
  if (j.contains("parameters")) parse_parameters(P, j["parameters"], join(ptr, "parameters"), m.params);

  m.types = builtin_pedestrian_types(m.params);
  // The model's body radius: every built-in type's, and where a type of `types` sets none, its too.
  PedestrianType body = m.types.front();
  if (j.contains("radius")) {
    parse_radius(P, j["radius"], join(ptr, "radius"), body);
    for (PedestrianType& t : m.types) t.radius_min = body.radius_min, t.radius_max = body.radius_max;
  }
  const std::size_t builtin_count = m.types.size();
  if (j.contains("types")) {
    const std::string tp = join(ptr, "types");
    P.array(j["types"], tp);
    std::set<std::string> seen;
    for (std::size_t i = 0; i < j["types"].size(); ++i) {
      const json& tj = j["types"][i];
      const std::string ip = join(tp, i);
      P.object(tj, ip, {"name", "speed", "radius", "parameters"}, {"name"});
      const std::string name = P.string(tj["name"], join(ip, "name"));
      if (!seen.insert(name).second) P.fail(join(ip, "name"), fmt::format("pedestrian type '{}' is defined twice", name));
      // A built-in of the same name is the starting point, so that one may override only its radius.
      auto builtin = std::find_if(m.types.begin(), m.types.begin() + static_cast<std::ptrdiff_t>(builtin_count),
                                  [&](const PedestrianType& t) { return t.name == name; });
      PedestrianType t;
      t.name = name;
      t.params = m.params;
      t.radius_min = body.radius_min, t.radius_max = body.radius_max;
      if (builtin != m.types.begin() + static_cast<std::ptrdiff_t>(builtin_count)) t = *builtin;
      else if (!tj.contains("speed"))
        P.fail(ip, fmt::format("missing required key 'speed' (type '{}' is not a built-in type)", name));
      if (tj.contains("speed")) t.speed = parse_speed(P, tj["speed"], join(ip, "speed"));
      if (tj.contains("radius")) parse_radius(P, tj["radius"], join(ip, "radius"), t);
      if (tj.contains("parameters")) parse_parameters(P, tj["parameters"], join(ip, "parameters"), t.params);
      if (builtin != m.types.begin() + static_cast<std::ptrdiff_t>(builtin_count)) *builtin = t;
      else m.types.push_back(t);
    }
  }
  return m;
}

// Whether the area lies in the walkable region (computed at the first area, then kept), with a
// failure of the polygon algebra reported at the area.
bool area_within_walkable(const Parser& P, const Geometry& g, std::optional<WalkableRegion>& region,
                          const Polygon& area, const std::string& ptr) {
  try {
    if (!region) region.emplace(g);
    return region->contains(area);
  } catch (const std::exception& e) {
    P.fail(ptr, fmt::format("cannot compare the area with the walkable region: {}", e.what()));
  }
}

Geometry parse_geometry(const Parser& P, const json& j, const std::string& ptr) {
  P.object(j, ptr, {"walkable", "obstacles", "areas", "lines", "stairs"}, {"walkable"});
  Geometry g;
  const std::string wp = join(ptr, "walkable");
  P.array(j["walkable"], wp);
  if (j["walkable"].empty()) P.fail(wp, "at least one walkable polygon is needed");
  for (std::size_t i = 0; i < j["walkable"].size(); ++i) g.walkable.push_back(P.polygon(j["walkable"][i], join(wp, i)));
  // Lines and stairs must lie within the walkable polygons' box (± the tolerance).
  const Box box = padded(bounding_box(g), kGeometryTolerance_m);
  if (j.contains("obstacles")) {
    const std::string op = join(ptr, "obstacles");
    P.array(j["obstacles"], op);
    for (std::size_t i = 0; i < j["obstacles"].size(); ++i)
      g.obstacles.push_back(P.polygon(j["obstacles"][i], join(op, i)));
  }
  if (j.contains("areas")) {
    const std::string ap = join(ptr, "areas");
    P.array(j["areas"], ap);
    std::optional<WalkableRegion> region;
    for (std::size_t i = 0; i < j["areas"].size(); ++i) {
      const json& aj = j["areas"][i];
      const std::string ip = join(ap, i);
      P.object(aj, ip, {"name", "kind", "polygon"}, {"name", "kind", "polygon"});
      Area a;
      a.name = P.string(aj["name"], join(ip, "name"));
      if (g.find_area(a.name)) P.fail(join(ip, "name"), fmt::format("area name '{}' is used twice", a.name));
      a.kind = *area_kind_from_string(
          P.choice(aj["kind"], join(ip, "kind"), {"origin", "destination", "intermediate", "measurement"}));
      a.polygon = P.polygon(aj["polygon"], join(ip, "polygon"));
      if (!area_within_walkable(P, g, region, a.polygon, join(ip, "polygon")))
        P.fail(join(ip, "polygon"), fmt::format("area '{}' is not inside the walkable area (it leaves the walkable "
                                                "polygons or overlaps an obstacle)", a.name));
      g.areas.push_back(std::move(a));
    }
  }
  if (j.contains("lines")) {
    const std::string lp = join(ptr, "lines");
    P.array(j["lines"], lp);
    std::set<std::string> names;
    for (std::size_t i = 0; i < j["lines"].size(); ++i) {
      const json& lj = j["lines"][i];
      const std::string ip = join(lp, i);
      P.object(lj, ip, {"name", "from", "to"}, {"name", "from", "to"});
      CountingLine line;
      line.name = P.string(lj["name"], join(ip, "name"));
      if (!names.insert(line.name).second) P.fail(join(ip, "name"), fmt::format("line name '{}' is used twice", line.name));
      line.segment.a = P.point(lj["from"], join(ip, "from"));
      line.segment.b = P.point(lj["to"], join(ip, "to"));
      const double tol = kGeometryTolerance_m;
      if (norm(line.segment.b - line.segment.a) < tol) P.fail(join(ip, "to"), "a line needs two distinct points");
      for (const auto& [key, p] : {std::pair{"from", line.segment.a}, std::pair{"to", line.segment.b}})
        if (!contains(box, p))
          P.fail(join(ip, key), "point lies outside the bounding box of the walkable area");
      g.lines.push_back(std::move(line));
    }
  }
  if (j.contains("stairs")) {
    const std::string sp = join(ptr, "stairs");
    P.array(j["stairs"], sp);
    std::set<std::string> names;
    // A factor scales the free speed down; above 1 a stair would be faster than the flat, which no
    // source reports, and the model's reach (largest desired speed) assumes it cannot happen.
    constexpr json_input::Range kFactor{0.0, 1.0, true, false};
    for (std::size_t i = 0; i < j["stairs"].size(); ++i) {
      const json& sj = j["stairs"][i];
      const std::string ip = join(sp, i);
      P.object(sj, ip, {"name", "polygon", "up", "speed_factor_up", "speed_factor_down"},
               {"name", "polygon", "up", "speed_factor_up", "speed_factor_down"});
      Stair st;
      st.name = P.string(sj["name"], join(ip, "name"));
      if (!names.insert(st.name).second) P.fail(join(ip, "name"), fmt::format("stair name '{}' is used twice", st.name));
      st.polygon = P.polygon(sj["polygon"], join(ip, "polygon"));
      for (const Vec2 q : st.polygon.outer)
        if (!contains(box, q))
          P.fail(join(ip, "polygon"), fmt::format("the point ({}, {}) lies outside the bounding box of the walkable area", q.x, q.y));
      const Vec2 up = P.point(sj["up"], join(ip, "up"));
      if (norm(up) < kGeometryTolerance_m) P.fail(join(ip, "up"), "the direction of ascent needs a length > 0");
      // A vector already of unit length to rounding is kept as it is: normalising it again could
      // move its last bit, and `validate --expand` must give back what it read.
      st.up = std::abs(norm(up) - 1.0) <= 4.0 * std::numeric_limits<double>::epsilon() ? up : (1.0 / norm(up)) * up;
      st.up_factor = P.number(sj["speed_factor_up"], join(ip, "speed_factor_up"), kFactor);
      st.down_factor = P.number(sj["speed_factor_down"], join(ip, "speed_factor_down"), kFactor);
      g.stairs.push_back(std::move(st));
    }
  }
  return g;
}

DemandGroup parse_demand_group(const Parser& P, const json& j, const std::string& ptr, std::size_t index) {
  P.object(j, ptr, {"name", "origin", "destination", "count", "flow", "timetable", "mix", "routes", "premovement_s"},
           {"origin", "destination"});
  DemandGroup d;
  d.name = fmt::format("group-{}", index);
  P.opt(j, ptr, "name", d.name, false);
  d.origin = P.string(j["origin"], join(ptr, "origin"));
  // One area name, or an array of them (a destination set).
  const std::string dp = join(ptr, "destination");
  if (j["destination"].is_array()) {
    if (j["destination"].empty()) P.fail(dp, "a destination set needs at least one area");
    for (std::size_t k = 0; k < j["destination"].size(); ++k) {
      std::string name = P.string(j["destination"][k], join(dp, k));
      if (std::find(d.destinations.begin(), d.destinations.end(), name) != d.destinations.end())
        P.fail(join(dp, k), fmt::format("'{}' is listed twice", name));
      d.destinations.push_back(std::move(name));
    }
  } else {
    d.destinations.push_back(P.string(j["destination"], dp));
  }

  const int given = static_cast<int>(j.contains("count")) + static_cast<int>(j.contains("flow")) +
                    static_cast<int>(j.contains("timetable"));
  if (given != 1)
    P.fail(ptr, "give exactly one of 'count' (all at t = 0), 'flow' (inflow over time) or 'timetable' (batches)");
  if (j.contains("count")) {
    d.count = P.integer(j["count"], join(ptr, "count"), kNonNegative);
  } else if (j.contains("flow")) {
    // One period {per_hour, start_s, end_s}, or an array of them (piecewise-constant rates).
    const std::string fp = join(ptr, "flow");
    const json& fj = j["flow"];
    const bool many = fj.is_array();
    if (many && fj.empty()) P.fail(fp, "a flow needs at least one period");
    for (std::size_t k = 0; k < (many ? fj.size() : 1); ++k) {
      const json& f = many ? fj[k] : fj;
      const std::string kp = many ? join(fp, k) : fp;
      P.object(f, kp, {"per_hour", "start_s", "end_s"}, {"per_hour", "end_s"});
      FlowPeriod period;
      period.per_hour = P.number(f["per_hour"], join(kp, "per_hour"), kNonNegative);
      P.opt(f, kp, "start_s", period.start_s, kNonNegative);
      period.end_s = P.number(f["end_s"], join(kp, "end_s"), kNonNegative);
      if (period.end_s < period.start_s)
        P.fail(join(kp, "end_s"), fmt::format("end_s {} is before start_s {}", period.end_s, period.start_s));
      for (std::size_t q = 0; q < d.flow.size(); ++q)
        if (period.start_s < d.flow[q].end_s && d.flow[q].start_s < period.end_s)
          P.fail(kp, fmt::format("period [{}, {}) s overlaps period {} [{}, {}) s", period.start_s, period.end_s, q,
                                 d.flow[q].start_s, d.flow[q].end_s));
      d.flow.push_back(period);
    }
  } else {
    const std::string tp = join(ptr, "timetable");
    P.array(j["timetable"], tp);
    if (j["timetable"].empty()) P.fail(tp, "a timetable needs at least one batch");
    for (std::size_t k = 0; k < j["timetable"].size(); ++k) {
      const std::string kp = join(tp, k);
      P.object(j["timetable"][k], kp, {"time_s", "count"}, {"time_s", "count"});
      Batch b;
      b.time_s = P.number(j["timetable"][k]["time_s"], join(kp, "time_s"), kNonNegative);
      b.count = P.integer(j["timetable"][k]["count"], join(kp, "count"), kNonNegative);
      d.timetable.push_back(b);
    }
  }

  if (j.contains("premovement_s")) {
    const std::string pp = join(ptr, "premovement_s");
    P.object(j["premovement_s"], pp, {"min", "max"}, {"min", "max"});
    d.premovement_min_s = P.number(j["premovement_s"]["min"], join(pp, "min"), kNonNegative);
    d.premovement_max_s = P.number(j["premovement_s"]["max"], join(pp, "max"), kNonNegative);
    if (d.premovement_max_s < d.premovement_min_s)
      P.fail(join(pp, "max"), fmt::format("max {} is below min {}", d.premovement_max_s, d.premovement_min_s));
  }

  if (j.contains("mix")) {
    const std::string mp = join(ptr, "mix");
    P.array(j["mix"], mp);
    d.mix.clear();
    for (std::size_t i = 0; i < j["mix"].size(); ++i) {
      const std::string ip = join(mp, i);
      P.object(j["mix"][i], ip, {"type", "share"}, {"type", "share"});
      TypeShare ts;
      ts.type = P.string(j["mix"][i]["type"], join(ip, "type"));
      ts.share = P.number(j["mix"][i]["share"], join(ip, "share"), kNonNegative);
      d.mix.push_back(ts);
    }
  }

  if (j.contains("routes")) {
    const std::string rp = join(ptr, "routes");
    P.array(j["routes"], rp);
    for (std::size_t i = 0; i < j["routes"].size(); ++i) {
      const json& rj = j["routes"][i];
      const std::string ip = join(rp, i);
      P.object(rj, ip, {"name", "areas", "share"}, {"areas", "share"});
      RouteChoice r;
      P.opt(rj, ip, "name", r.name, true);
      const std::string ap = join(ip, "areas");
      P.array(rj["areas"], ap);
      for (std::size_t k = 0; k < rj["areas"].size(); ++k) r.areas.push_back(P.string(rj["areas"][k], join(ap, k)));
      r.share = P.number(rj["share"], join(ip, "share"), kNonNegative);
      d.routes.push_back(std::move(r));
    }
  }
  return d;
}

RouteGeneratorSettings parse_routes(const Parser& P, const json& j, const std::string& ptr) {
  P.object(j, ptr, {"band_width_m", "slice_m"});
  RouteGeneratorSettings r;
  P.opt(j, ptr, "band_width_m", r.band_width_m, kPositive);
  P.opt(j, ptr, "slice_m", r.slice_m, kPositive);
  if (r.slice_m > r.band_width_m)
    P.fail(join(ptr, "slice_m"), fmt::format("slice_m {} must not exceed band_width_m {}", r.slice_m, r.band_width_m));
  return r;
}

AssignmentSettings parse_assignment(const Parser& P, const json& j, const std::string& ptr) {
  P.object(j, ptr, {"method", "init", "replications", "max_iterations", "spread_tolerance_s", "gap_tolerance",
                    "slice_s", "min_class_pedestrians"});
  AssignmentSettings a;
  if (j.contains("method")) {
    a.method = *method_from_name(P.choice(j["method"], join(ptr, "method"), method_names()));
  }
  if (j.contains("init")) a.init = P.choice(j["init"], join(ptr, "init"), assignment_start_names());
  P.opt(j, ptr, "replications", a.replications, {1.0, 10000.0});
  P.opt(j, ptr, "max_iterations", a.max_iterations, kNonNegative);
  P.opt(j, ptr, "spread_tolerance_s", a.spread_tolerance_s, kNonNegative);
  P.opt(j, ptr, "gap_tolerance", a.gap_tolerance, kNonNegative);
  P.opt(j, ptr, "slice_s", a.slice_s, kNonNegative);
  P.opt(j, ptr, "min_class_pedestrians", a.min_class_pedestrians, {1.0, 1000000.0});
  return a;
}

DynamicPotentialSettings parse_dynamic(const Parser& P, const json& j, const std::string& ptr) {
  P.object(j, ptr, {"enabled", "g", "h", "impact_percent", "interval_s", "cell_size", "occupancy",
                    "saturation_density", "kernel_radius", "direction", "count", "look_ahead_m", "queue",
                    "specific_flow"});
  DynamicPotentialSettings d;
  P.opt(j, ptr, "enabled", d.enabled);
  P.opt(j, ptr, "g", d.g, kNonNegative);
  P.opt(j, ptr, "h", d.h, kNonNegative);
  P.opt(j, ptr, "impact_percent", d.impact_percent, {0.0, 100.0});
  P.opt(j, ptr, "interval_s", d.interval_s, kPositive);
  P.opt(j, ptr, "cell_size", d.cell_size, {0.0, 5.0, true, false});
  if (j.contains("occupancy")) {
    const std::string o = P.choice(j["occupancy"], join(ptr, "occupancy"), {"density", "body-centre", "body-overlap"});
    for (Occupancy x : {Occupancy::Density, Occupancy::BodyCentre, Occupancy::BodyOverlap})
      if (o == occupancy_name(x)) d.occupancy = x;
  }
  P.opt(j, ptr, "saturation_density", d.saturation_density, {0.0, 20.0, true, false});
  P.opt(j, ptr, "kernel_radius", d.kernel_radius, {0.0, 5.0, true, false});
  if (j.contains("direction")) {
    const std::string o = P.choice(j["direction"], join(ptr, "direction"), {"delay-ahead", "travel-time"});
    for (DynamicDirection x : {DynamicDirection::DelayAhead, DynamicDirection::TravelTime})
      if (o == dynamic_direction_name(x)) d.direction = x;
  }
  P.opt(j, ptr, "look_ahead_m", d.look_ahead_m, {0.0, 5.0});
  if (j.contains("count"))
    d.count_all = P.choice(j["count"], join(ptr, "count"), {"same-destination", "all"}) == "all";
  if (j.contains("queue")) {
    const std::string q = P.choice(j["queue"], join(ptr, "queue"), {"reference", "capacity"});
    for (QueueEstimate x : {QueueEstimate::Reference, QueueEstimate::Capacity})
      if (q == queue_estimate_name(x)) d.queue = x;
  }
  P.opt(j, ptr, "specific_flow", d.specific_flow, {0.0, 10.0, true, false});
  // The capacity estimate counts the people ahead from the density the kernel spreads them into.
  if (d.queue == QueueEstimate::Capacity && d.occupancy != Occupancy::Density)
    P.fail(join(ptr, "queue"), "the capacity estimate needs occupancy 'density' (it counts the people on each cell)");
  return d;
}

OutputSettings parse_output(const Parser& P, const json& j, const std::string& ptr) {
  P.object(j, ptr, {"fps", "density_times_s", "density", "trajectories"});
  OutputSettings o;
  P.opt(j, ptr, "fps", o.fps, {0.0, 1000.0, true, false});
  if (j.contains("density_times_s")) {
    const std::string tp = join(ptr, "density_times_s");
    P.array(j["density_times_s"], tp);
    for (std::size_t i = 0; i < j["density_times_s"].size(); ++i)
      o.density_times_s.push_back(P.number(j["density_times_s"][i], join(tp, i), kNonNegative));
  }
  if (j.contains("density")) {
    const std::string dp = join(ptr, "density");
    P.object(j["density"], dp, {"lattice_m", "diameter_m", "average_s"});
    P.opt(j["density"], dp, "lattice_m", o.density.lattice_m, kPositive);
    P.opt(j["density"], dp, "diameter_m", o.density.diameter_m, kPositive);
    P.opt(j["density"], dp, "average_s", o.density.average_s, kPositive);
  }
  P.opt(j, ptr, "trajectories", o.trajectories);
  return o;
}

// "line L, column C" of a byte offset (1-based).
std::string text_position(const std::string& text, std::size_t byte) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < std::min(byte, text.size()); ++i) {
    if (text[i] == '\n') ++line, column = 1;
    else ++column;
  }
  return fmt::format("line {}, column {}", line, column);
}

// Parses JSON text; duplicate keys are an error (nlohmann would silently keep the last one).
json parse_json(const Parser& P, const std::string& text) {
  // The parser callback tracks where it is so that a duplicate key gets its precise pointer.
  struct Frame {
    bool is_array;
    std::size_t index = 0;
    std::string key;
    std::set<std::string> keys;
  };
  std::vector<Frame> stack;
  auto path = [&](std::size_t depth) {
    std::string p;
    for (std::size_t i = 0; i < depth; ++i)
      p = stack[i].is_array ? join(p, stack[i].index) : join(p, stack[i].key);
    return p;
  };
  auto element_done = [&] {
    if (!stack.empty() && stack.back().is_array) ++stack.back().index;
  };
  json::parser_callback_t callback = [&](int /*depth*/, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start: stack.push_back(Frame{false, 0, {}, {}}); break;
      case json::parse_event_t::array_start: stack.push_back(Frame{true, 0, {}, {}}); break;
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        stack.pop_back();
        element_done();
        break;
      case json::parse_event_t::key: {
        const std::string key = parsed.get<std::string>();
        if (!stack.back().keys.insert(key).second)
          P.fail(join(path(stack.size() - 1), key), fmt::format("duplicate key '{}'", key));
        stack.back().key = key;
        break;
      }
      case json::parse_event_t::value: element_done(); break;
    }
    return true;
  };
  try {
    return json::parse(text, callback);
  } catch (const json::parse_error& e) {
    // Keep nlohmann's explanation, drop its "[json.exception...] parse error at ...:" prefix.
    std::string what = e.what();
    if (const std::size_t col = what.find("column "); col != std::string::npos)
      if (const std::size_t colon = what.find(": ", col); colon != std::string::npos) what = what.substr(colon + 2);
    P.fail("/", fmt::format("malformed JSON at {}: {}", text_position(text, e.byte > 0 ? e.byte - 1 : 0), what));
  } catch (const json::exception& e) {
    // A number beyond double range ("1e999"): nlohmann stops at the value the frames point to.
    std::string what = e.what();
    if (const std::size_t close = what.find("] "); close != std::string::npos) what = what.substr(close + 2);
    P.fail(path(stack.size()), fmt::format("{} (numbers must fit a double)", what));
  }
}

// ----------------------------------------------------------------------------------------------
// Writing

json to_json(Vec2 p) { return json::array({p.x, p.y}); }

json to_json(const Ring& ring) {
  json a = json::array();
  for (Vec2 p : ring) a.push_back(to_json(p));
  return a;
}

json to_json(const Polygon& polygon) {
  if (polygon.holes.empty()) return to_json(polygon.outer);
  json holes = json::array();
  for (const Ring& h : polygon.holes) holes.push_back(to_json(h));
  return json{{"outer", to_json(polygon.outer)}, {"holes", holes}};
}

json params_to_json(const SocialForceParams& p) {
  json j = json::object();
#define PEDROUTE_WRITE(name) j[#name] = p.name;
  PEDROUTE_SOCIAL_FORCE_FIELDS(PEDROUTE_WRITE)
#undef PEDROUTE_WRITE
  return j;
}

// Only the fields of p that differ from base.
json params_diff(const SocialForceParams& p, const SocialForceParams& base) {
  json j = json::object();
#define PEDROUTE_DIFF(name) if (p.name != base.name) j[#name] = p.name;
  PEDROUTE_SOCIAL_FORCE_FIELDS(PEDROUTE_DIFF)
#undef PEDROUTE_DIFF
  return j;
}

json speed_to_json(const SpeedDistribution& s) {
  if (s.kind == SpeedDistribution::Kind::Uniform) return json{{"distribution", "uniform"}, {"min", s.a}, {"max", s.b}};
  return json{{"distribution", "normal"}, {"mean", s.a}, {"sd", s.b}, {"min", s.clip_min}, {"max", s.clip_max}};
}

bool same_type(const PedestrianType& a, const PedestrianType& b) {
  return a.name == b.name && a.speed.kind == b.speed.kind && a.speed.a == b.speed.a && a.speed.b == b.speed.b &&
         a.speed.clip_min == b.speed.clip_min && a.speed.clip_max == b.speed.clip_max &&
         a.radius_min == b.radius_min && a.radius_max == b.radius_max && params_diff(a.params, b.params).empty();
}

// Pretty printing that keeps points and short rings on one line: an array without objects is
// written compactly if that fits in about a line, everything else is indented.
void write_pretty(const json& j, int indent, std::string& out) {
  const std::string pad(static_cast<std::size_t>(indent), ' ');
  const std::string inner(static_cast<std::size_t>(indent + 2), ' ');
  if (j.is_object() && !j.empty()) {
    out += "{\n";
    std::size_t i = 0;
    for (const auto& [key, value] : j.items()) {
      out += inner + json(key).dump() + ": ";
      write_pretty(value, indent + 2, out);
      out += ++i < j.size() ? ",\n" : "\n";
    }
    out += pad + "}";
    return;
  }
  if (j.is_array() && !j.empty()) {
    const bool has_object = std::any_of(j.begin(), j.end(), [](const json& e) { return e.is_object(); });
    std::string compact = j.dump();
    if (!has_object && compact.size() + static_cast<std::size_t>(indent) <= 100) {
      // Space after commas for readability (inside strings too rarely matters here: no objects).
      std::string spaced;
      bool in_string = false;
      for (std::size_t k = 0; k < compact.size(); ++k) {
        const char c = compact[k];
        if (c == '"' && (k == 0 || compact[k - 1] != '\\')) in_string = !in_string;
        spaced += c;
        if (c == ',' && !in_string) spaced += ' ';
      }
      out += spaced;
      return;
    }
    out += "[\n";
    for (std::size_t k = 0; k < j.size(); ++k) {
      out += inner;
      write_pretty(j[k], indent + 2, out);
      out += k + 1 < j.size() ? ",\n" : "\n";
    }
    out += pad + "]";
    return;
  }
  out += j.dump();
}

}  // namespace

Scenario parse_scenario(const std::string& json_text, const std::string& file_label) {
  const Parser P(file_label);
  const json root = parse_json(P, json_text);
  P.object(root, "", {"name", "description", "geometry", "grid", "demand", "model", "routes", "assignment",
                      "dynamic_potential", "output"},
           {"geometry"});
  Scenario s;
  s.source = file_label;
  P.opt(root, "", "name", s.name, true);
  P.opt(root, "", "description", s.description, true);
  if (root.contains("grid")) s.grid = parse_grid(P, root["grid"], "/grid");
  if (root.contains("model")) s.model = parse_model(P, root["model"], "/model");
  else s.model.types = builtin_pedestrian_types(s.model.params);
  s.geometry = parse_geometry(P, root["geometry"], "/geometry");
  if (root.contains("demand")) {
    P.array(root["demand"], "/demand");
    for (std::size_t i = 0; i < root["demand"].size(); ++i)
      s.demand.push_back(parse_demand_group(P, root["demand"][i], join(std::string("/demand"), i), i));
  }
  if (root.contains("routes")) s.routes = parse_routes(P, root["routes"], "/routes");
  if (root.contains("assignment")) s.assignment = parse_assignment(P, root["assignment"], "/assignment");
  if (root.contains("dynamic_potential"))
    s.dynamic_potential = parse_dynamic(P, root["dynamic_potential"], "/dynamic_potential");
  if (root.contains("output")) s.output = parse_output(P, root["output"], "/output");
  validate(s);
  return s;
}

namespace {

json dynamic_potential_json(const DynamicPotentialSettings& dp) {
  json j{{"enabled", dp.enabled}, {"g", dp.g}, {"h", dp.h}, {"impact_percent", dp.impact_percent},
         {"interval_s", dp.interval_s}, {"cell_size", dp.cell_size},
         {"occupancy", occupancy_name(dp.occupancy)},
         {"saturation_density", dp.saturation_density},
         {"kernel_radius", dp.kernel_radius},
         {"direction", dynamic_direction_name(dp.direction)},
         {"count", dp.count_all ? "all" : "same-destination"},
         {"queue", queue_estimate_name(dp.queue)},
         {"specific_flow", dp.specific_flow}};
  if (dp.look_ahead_m >= 0.0) j["look_ahead_m"] = dp.look_ahead_m;
  return j;
}

std::string read_input(const std::filesystem::path& path) {
  try {
    return read_file(path);
  } catch (const FileError& e) {
    throw ScenarioError(path.string(), "/", fmt::format("cannot read the file: {}", e.reason()));
  }
}

}  // namespace

Scenario load_scenario(const std::filesystem::path& path) {
  Scenario s = parse_scenario(read_input(path), path.string());
  s.source = path;
  return s;
}

ModelSettings parse_model_section(const std::string& json_text, const std::string& file_label) {
  const Parser P(file_label);
  const json root = parse_json(P, json_text);
  if (!root.is_object()) P.fail("/", fmt::format("expected an object, got {}", type_name(root)));
  if (!root.contains("model")) P.fail("/", "missing required key 'model'");
  return parse_model(P, root["model"], "/model");
}

ModelSettings load_model_section(const std::filesystem::path& path) {
  return parse_model_section(read_input(path), path.string());
}

std::string scenario_to_json(const Scenario& s) {
  json root;
  root["name"] = s.name;
  root["description"] = s.description;

  json geometry;
  geometry["walkable"] = json::array();
  for (const Polygon& p : s.geometry.walkable) geometry["walkable"].push_back(to_json(p));
  geometry["obstacles"] = json::array();
  for (const Polygon& p : s.geometry.obstacles) geometry["obstacles"].push_back(to_json(p));
  geometry["areas"] = json::array();
  for (const Area& a : s.geometry.areas)
    geometry["areas"].push_back(json{{"name", a.name}, {"kind", to_string(a.kind)}, {"polygon", to_json(a.polygon)}});
  geometry["lines"] = json::array();
  for (const CountingLine& l : s.geometry.lines)
    geometry["lines"].push_back(json{{"name", l.name}, {"from", to_json(l.segment.a)}, {"to", to_json(l.segment.b)}});
  if (!s.geometry.stairs.empty()) {
    geometry["stairs"] = json::array();
    for (const Stair& st : s.geometry.stairs)
      geometry["stairs"].push_back(json{{"name", st.name}, {"polygon", to_json(st.polygon)}, {"up", to_json(st.up)},
                                        {"speed_factor_up", st.up_factor}, {"speed_factor_down", st.down_factor}});
  }
  root["geometry"] = geometry;

  root["grid"] = json{{"cell_size", s.grid.cell_size},
                      {"wall_penalty", s.grid.wall_penalty},
                      {"wall_penalty_range", s.grid.wall_penalty_range},
                      {"wall_penalty_min_speed", s.grid.wall_penalty_min_speed},
                      {"wall_penalty_in_narrow_passages", s.grid.wall_penalty_in_narrow_passages},
                      {"memory_limit_mb", s.grid.memory_limit_mb}};

  root["demand"] = json::array();
  for (const DemandGroup& d : s.demand) {
    json g{{"name", d.name}, {"origin", d.origin}};
    g["destination"] = d.destinations.size() == 1 ? json(d.destinations.front()) : json(d.destinations);
    auto period_json = [](const FlowPeriod& f) {
      return json{{"per_hour", f.per_hour}, {"start_s", f.start_s}, {"end_s", f.end_s}};
    };
    if (d.flow.size() == 1) {
      g["flow"] = period_json(d.flow.front());
    } else if (!d.flow.empty()) {
      g["flow"] = json::array();
      for (const FlowPeriod& f : d.flow) g["flow"].push_back(period_json(f));
    } else if (!d.timetable.empty()) {
      g["timetable"] = json::array();
      for (const Batch& b : d.timetable) g["timetable"].push_back(json{{"time_s", b.time_s}, {"count", b.count}});
    } else {
      g["count"] = d.count;
    }
    if (d.premovement_max_s > 0.0) g["premovement_s"] = json{{"min", d.premovement_min_s}, {"max", d.premovement_max_s}};
    g["mix"] = json::array();
    for (const TypeShare& t : d.mix) g["mix"].push_back(json{{"type", t.type}, {"share", t.share}});
    if (!d.routes.empty()) {
      g["routes"] = json::array();
      for (const RouteChoice& r : d.routes) {
        json rj;
        if (!r.name.empty()) rj["name"] = r.name;
        rj["areas"] = r.areas;
        rj["share"] = r.share;
        g["routes"].push_back(rj);
      }
    }
    root["demand"].push_back(g);
  }

  json model{{"time_step_s", s.model.time_step_s}, {"max_time_s", s.model.max_time_s},
             {"parameters", params_to_json(s.model.params)}};
  // Only types that are new or differ from the built-in of the same name.
  const std::vector<PedestrianType> builtins = builtin_pedestrian_types(s.model.params);
  json types = json::array();
  for (const PedestrianType& t : s.model.types) {
    const auto b = std::find_if(builtins.begin(), builtins.end(), [&](const PedestrianType& x) { return x.name == t.name; });
    if (b != builtins.end() && same_type(t, *b)) continue;
    json tj{{"name", t.name}, {"speed", speed_to_json(t.speed)}, {"radius", {{"min", t.radius_min}, {"max", t.radius_max}}}};
    if (json diff = params_diff(t.params, s.model.params); !diff.empty()) tj["parameters"] = diff;
    types.push_back(tj);
  }
  if (!types.empty()) model["types"] = types;
  root["model"] = model;

  root["routes"] = json{{"band_width_m", s.routes.band_width_m}, {"slice_m", s.routes.slice_m}};
  root["assignment"] = json{{"method", method_name(s.assignment.method)},
                            {"init", s.assignment.init},
                            {"replications", s.assignment.replications},
                            {"max_iterations", s.assignment.max_iterations},
                            {"spread_tolerance_s", s.assignment.spread_tolerance_s},
                            {"gap_tolerance", s.assignment.gap_tolerance},
                            {"slice_s", s.assignment.slice_s},
                            {"min_class_pedestrians", s.assignment.min_class_pedestrians}};
  root["dynamic_potential"] = dynamic_potential_json(s.dynamic_potential);
  root["output"] = json{{"fps", s.output.fps},
                        {"density_times_s", s.output.density_times_s},
                        {"density", {{"lattice_m", s.output.density.lattice_m},
                                     {"diameter_m", s.output.density.diameter_m},
                                     {"average_s", s.output.density.average_s}}},
                        {"trajectories", s.output.trajectories}};
  std::string out;
  write_pretty(root, 0, out);
  return out + "\n";
}

}  // namespace pedroute
