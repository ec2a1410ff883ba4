// Scenarios built in code for the sim tests (no scenario file parser needed): rectangles, an
// L-shaped corner, rooms with a door. Also a FrameSink that observes every step.
#pragma once

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "scenario/scenario.hpp"
#include "sim/frame_sink.hpp"
#include "sim/line_flow.hpp"
#include "sim/simulation.hpp"

namespace pedroute::test {

inline Polygon rect(double x0, double y0, double x1, double y1) {
  return {{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, {}};
}

inline Area area(std::string name, AreaKind kind, Polygon p) { return {std::move(name), kind, std::move(p)}; }

inline Scenario make_scenario(std::vector<Polygon> walkable, std::vector<Polygon> obstacles, std::vector<Area> areas) {
  Scenario sc;
  sc.name = "test";
  sc.geometry.walkable = std::move(walkable);
  sc.geometry.obstacles = std::move(obstacles);
  sc.geometry.areas = std::move(areas);
  sc.model.types = builtin_pedestrian_types(sc.model.params);
  return sc;
}

// A type with a fixed desired speed (uniform [v, v]).
inline void add_fixed_speed_type(Scenario& sc, const std::string& name, double v) {
  PedestrianType t;
  t.name = name;
  t.speed = {SpeedDistribution::Kind::Uniform, v, v};
  t.params = sc.model.params;
  sc.model.types.push_back(t);
}

inline DemandGroup count_group(std::string origin, std::string destination, int count, std::vector<TypeShare> mix = {}) {
  // Designated initialisers (those not named keep their defaults): assigning "g" to a default-
  // constructed name trips a GCC 12 false positive (-Wrestrict in char_traits::copy) once inlined.
  DemandGroup g{.name = "g", .origin = std::move(origin), .destinations = {std::move(destination)}, .count = count,
                .flow = {}, .timetable = {}, .mix = {{"M30-50", 0.5}, {"F30-50", 0.5}},
                .routes = {}};
  if (!mix.empty()) g.mix = std::move(mix);  // empty: the default mix
  return g;
}

// RiMEA test 1: straight corridor 40 m × 2 m.
inline Scenario rimea1_corridor() {
  Scenario sc = make_scenario({rect(0, 0, 40, 2)}, {},
                              {area("start", AreaKind::Origin, rect(0, 0, 0.5, 2)),
                               area("end", AreaKind::Destination, rect(39.5, 0, 40, 2))});
  add_fixed_speed_type(sc, "v1.33", 1.33);
  sc.demand.push_back(count_group("start", "end", 1, {{"v1.33", 1.0}}));
  return sc;
}

// RiMEA test 6: 20 pedestrians round a left corner, arms 2 m wide, outer 12 m × 12 m.
inline Scenario rimea6_corner() {
  Polygon l{{{0, 0}, {12, 0}, {12, 12}, {10, 12}, {10, 2}, {0, 2}}, {}};
  Scenario sc = make_scenario({l}, {},
                              {area("start", AreaKind::Origin, rect(0, 0, 6, 2)),
                               area("end", AreaKind::Destination, rect(10, 11, 12, 12))});
  sc.demand.push_back(count_group("start", "end", 20));
  return sc;
}

// Room [0, depth] × [0, width_room] with a wall of thickness 0.3 at x = depth and a door of the
// given width centred on it, then a 4 m exit corridor ending in the destination.
inline Scenario room_with_door(double room_w, double room_d, double door_w, int count) {
  const double yc = 0.5 * room_w, t = 0.3;
  Scenario sc = make_scenario(
      {rect(0, 0, room_d + t + 4.0, room_w)},
      {rect(room_d, 0, room_d + t, yc - 0.5 * door_w), rect(room_d, yc + 0.5 * door_w, room_d + t, room_w)},
      {area("room", AreaKind::Origin, rect(0, 0, room_d - 0.5, room_w)),
       area("exit", AreaKind::Destination, rect(room_d + t + 3.0, 0, room_d + t + 4.0, room_w))});
  sc.geometry.lines.push_back({"door", {{room_d + t, yc - door_w}, {room_d + t, yc + door_w}}});
  sc.demand.push_back(count_group("room", "exit", count));
  return sc;
}

// RiMEA test 12 layout: room 10 m × 10 m → corridor 5 m × 1 m → room 10 m × 10 m → 1 m exit, with
// counting lines across the corridor's middle ("corridor") and across the exit ("exit").
// exit_w < 1 narrows the exit (a layout that must jam there).
inline Scenario rimea12_layout(int count, double exit_w = 1.0) {
  const double e0 = 5.0 - 0.5 * exit_w, e1 = 5.0 + 0.5 * exit_w;
  Scenario sc = make_scenario(
      {rect(0, 0, 10, 10), rect(10, 4.5, 15, 5.5), rect(15, 0, 25, 10), rect(25, e0, 28, e1)}, {},
      {area("room", AreaKind::Origin, rect(0, 0, 9.5, 10)), area("exit", AreaKind::Destination, rect(27, e0, 28, e1))});
  sc.geometry.lines.push_back({"corridor", {{12.5, 4.0}, {12.5, 6.0}}});
  sc.geometry.lines.push_back({"exit", {{25.0, 4.0}, {25.0, 6.0}}});
  sc.demand.push_back(count_group("room", "exit", count));
  return sc;
}

// Flow through counting line `line` from its forward crossing times, between the 10th and 90th
// percentile of the crossings (start and end transients excluded) [P/s].
// 0 where there is no steady flow to measure (fewer than 10 crossings).
inline double line_flow(const RunResult& r, std::size_t line = 0) {
  const double q = steady_flow(crossing_times(r.lines[line]));
  return std::isnan(q) ? 0.0 : q;
}

// RiMEA 12 layout's late/middle transit ratio between its corridor and exit lines (12.5 m apart).
inline double late_over_middle_transit(const RunResult& r) { return pedroute::late_over_middle_transit(r, 0, 1, 12.5); }

// Calls fn on every step's view.
class EveryStep final : public FrameSink {
 public:
  explicit EveryStep(std::function<void(const AgentsView&)> fn) : fn_(std::move(fn)) {}
  bool wants(long) const override { return true; }
  void write(const AgentsView& v) override { fn_(v); }

 private:
  std::function<void(const AgentsView&)> fn_;
};

}  // namespace pedroute::test
