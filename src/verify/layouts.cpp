#include "verify/layouts.hpp"

#include <cmath>

#include <fmt/format.h>

namespace pedroute::verify {

namespace {

Polygon rect(double x0, double y0, double x1, double y1) { return {{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, {}}; }

Area area(std::string name, AreaKind kind, Polygon p) { return {std::move(name), kind, std::move(p)}; }

Scenario base(const std::string& name, std::string description) {
  Scenario s;
  s.name = name;
  s.description = std::move(description);
  s.model.types = builtin_pedestrian_types(s.model.params);
  return s;
}

DemandGroup group(std::string name, std::string origin, std::string destination, int count, std::vector<TypeShare> mix = {}) {
  DemandGroup g;
  g.name = std::move(name);
  g.origin = std::move(origin);
  g.destinations = {std::move(destination)};
  g.count = count;
  if (!mix.empty()) g.mix = std::move(mix);  // empty: the default mix (sim/demand.hpp)
  return g;
}

CountingLine line(std::string name, Vec2 a, Vec2 b) { return {std::move(name), {a, b}}; }

}  // namespace

PedestrianType fixed_speed_type(const Scenario& scenario, const std::string& name, double speed) {
  PedestrianType t;
  t.name = name;
  t.speed = {SpeedDistribution::Kind::Uniform, speed, speed};
  t.params = scenario.model.params;
  return t;
}

Scenario straight_corridor(double length, double width, double speed, const std::string& name) {
  Scenario s = base(name, "Straight corridor " + std::to_string(static_cast<int>(length)) +
                              " m long; one pedestrian at a fixed free speed; time measured between the lines "
                              "'start' (x = 0) and 'end' (x = length).");
  s.geometry.walkable = {rect(-2.5, 0, length + 2.5, width)};
  s.geometry.areas = {area("start", AreaKind::Origin, rect(-2.5, 0.3, -1.5, width - 0.3)),
                      area("exit", AreaKind::Destination, rect(length + 2.0, 0, length + 2.5, width))};
  s.geometry.lines = {line("start", {0, 0}, {0, width}), line("end", {length, 0}, {length, width})};
  const std::string type = "fixed-" + std::to_string(static_cast<int>(std::lround(speed * 100))) + "cm/s";
  s.model.types.push_back(fixed_speed_type(s, type, speed));
  s.demand = {group("walker", "start", "exit", 1, {{type, 1.0}})};
  return s;
}

Scenario stair_corridor(double flight, double speed, bool up, double factor, const std::string& name) {
  Scenario s = base(name, fmt::format("Corridor 2 m wide with a flight of stairs {:g} m long in plan between the lines 'flight-start' "
                                      "and 'flight-end'; one pedestrian at {:g} m/s on the flat walks {} it.",
                                      flight, speed, up ? "up" : "down"));
  const double x0 = 5.0, x1 = x0 + flight, end = x1 + 3.0;
  s.geometry.walkable = {rect(-1.0, 0, end, 2.0)};
  s.geometry.areas = {area("start", AreaKind::Origin, rect(-1.0, 0.3, 0.0, 1.7)),
                      area("exit", AreaKind::Destination, rect(end - 0.5, 0, end, 2.0))};
  s.geometry.lines = {line("flight-start", {x0, 0}, {x0, 2.0}), line("flight-end", {x1, 0}, {x1, 2.0})};
  Stair stair;
  stair.name = "flight";
  stair.polygon = rect(x0, 0, x1, 2.0);
  stair.up = up ? Vec2{1.0, 0.0} : Vec2{-1.0, 0.0};  // walking +x: climbing, or descending a stair that rises back
  stair.up_factor = up ? factor : 1.0;
  stair.down_factor = up ? 1.0 : factor;
  s.geometry.stairs = {stair};
  const std::string type = fmt::format("fixed-{}cm/s", std::lround(speed * 100));
  s.model.types.push_back(fixed_speed_type(s, type, speed));
  s.demand = {group("walker", "start", "exit", 1, {{type, 1.0}})};
  return s;
}

Scenario corridor_to_stair(int count, double up_factor, const std::string& name) {
  Scenario s = base(name, "Room 5 m x 8 m, corridor 12 m x 2 m, a flight of stairs up 3 m long in plan, a 1 m landing "
                          "and the exit (JuPedSim's layout of RiMEA test 13).");
  s.geometry.walkable = {rect(-5.0, -3.0, 0.0, 5.0), rect(0.0, 0.0, 16.5, 2.0)};
  s.geometry.areas = {area("room", AreaKind::Origin, rect(-5.0, -3.0, 0.0, 5.0)),
                      area("exit", AreaKind::Destination, rect(16.0, 0.0, 16.5, 2.0))};
  s.geometry.lines = {line("corridor", {0.5, 0.0}, {0.5, 2.0}), line("stair", {12.0, 0.0}, {12.0, 2.0})};
  Stair stair;
  stair.name = "flight";
  stair.polygon = rect(12.0, 0.0, 15.0, 2.0);
  stair.up = {1.0, 0.0};
  stair.up_factor = up_factor;
  stair.down_factor = 1.0;
  s.geometry.stairs = {stair};
  s.demand = {group("evacuees", "room", "exit", count)};
  s.model.max_time_s = 900;
  return s;
}

Scenario left_corner(double w, double outer, int count, const std::string& name) {
  Scenario s = base(name, "Left corner: first arm along y = 0, second arm up along x = outer; arms " +
                              std::to_string(w) + " m wide.");
  s.geometry.walkable = {{{{0, 0}, {outer, 0}, {outer, outer}, {outer - w, outer}, {outer - w, w}, {0, w}}, {}}};
  s.geometry.areas = {area("start", AreaKind::Origin, rect(0, 0, outer / 2, w)),
                      area("exit", AreaKind::Destination, rect(outer - w, outer - 1, outer, outer))};
  s.demand = {group("walkers", "start", "exit", count)};
  return s;
}

Scenario room_with_door(double depth, double width, double door, int count, std::vector<TypeShare> mix,
                        const std::string& name) {
  Scenario s = base(name, "Room emptied through one door centred in a 0.3 m wall; counting line 'door' across the opening.");
  const double yc = 0.5 * width, t = 0.3;
  s.geometry.walkable = {rect(0, 0, depth + t + 4.0, width)};
  s.geometry.obstacles = {rect(depth, 0, depth + t, yc - 0.5 * door), rect(depth, yc + 0.5 * door, depth + t, width)};
  s.geometry.areas = {area("room", AreaKind::Origin, rect(0, 0, depth, width)),
                      area("exit", AreaKind::Destination, rect(depth + t + 3.0, 0, depth + t + 4.0, width))};
  s.geometry.lines = {line("door", {depth + 0.5 * t, yc - 0.5 * door}, {depth + 0.5 * t, yc + 0.5 * door})};
  s.demand = {group("evacuees", "room", "exit", count, std::move(mix))};
  return s;
}

Scenario wide_bottleneck(int count, double start_density, std::vector<TypeShare> mix, const std::string& name) {
  Scenario s = base(name, "Juelich wide bottleneck 2009_AO_300: a 3 m gap, 1.06 m long, in a hall 6.25 m wide; "
                          "counting line 'bottleneck' across the gap.");
  const double x0 = -2.25, x1 = 4.0, face = 0.53, top = 6.25;
  const double front = -face - 0.2, depth = count / (start_density * (x1 - x0));
  s.geometry.walkable = {rect(x0, front - depth - 0.3, x1, top)};
  s.geometry.obstacles = {rect(x0, -face, -0.6, face), rect(2.4, -face, x1, face)};
  s.geometry.areas = {area("waiting", AreaKind::Origin, rect(x0, front - depth, x1, front)),
                      area("out", AreaKind::Destination, rect(x0, top - 1.25, x1, top))};
  // Drawn towards -x, so that walking +y crosses it forwards (the walkable side is on its right).
  s.geometry.lines = {line("bottleneck", {2.4, 0.0}, {-0.6, 0.0})};
  s.demand = {group("crowd", "waiting", "out", count, std::move(mix))};
  return s;
}

Scenario entrance_gate(int count, std::vector<TypeShare> mix, const std::string& name) {
  Scenario s = base(name, "Entrance gate 0.5 m wide at the end of a corridor of barriers 5.6 m wide (Adrian et al. 2020, "
                          "PedPy's user guide); counting line 'gate' across its mouth.");
  s.geometry.walkable = {rect(-3.5, -2.0, 3.5, 8.0)};
  auto barrier = [](double side) {  // side -1: left, +1: right (the user guide's polygons, mirrored)
    Polygon p;
    for (const Vec2 v : {Vec2{0.7, -1.1}, Vec2{0.25, -1.1}, Vec2{0.25, -0.15}, Vec2{0.4, 0.0}, Vec2{2.8, 0.0},
                         Vec2{2.8, 6.7}, Vec2{3.05, 6.7}, Vec2{3.05, -0.3}, Vec2{0.7, -0.3}})
      p.outer.push_back({side * v.x, v.y});
    return p;
  };
  s.geometry.obstacles = {barrier(-1.0), barrier(+1.0)};
  s.geometry.areas = {area("corridor", AreaKind::Origin, rect(-2.8, 0.0, 2.8, 6.7)),
                      area("inside", AreaKind::Destination, rect(-3.5, -2.0, 3.5, -1.6))};
  // Drawn towards +x, so that walking -y crosses it forwards (the walkable side is on its right).
  s.geometry.lines = {line("gate", {-0.4, 0.0}, {0.4, 0.0})};
  s.demand = {group("crowd", "corridor", "inside", count, std::move(mix))};
  return s;
}

Scenario measured_bottleneck(const BottleneckExperiment& run, std::vector<TypeShare> mix, const std::string& name) {
  return run.run == "ao-300" ? wide_bottleneck(run.persons, run.start_density_p_per_m2, std::move(mix), name)
                             : entrance_gate(run.persons, std::move(mix), name);
}

AreaMeter measured_bottleneck_gap(const BottleneckExperiment& run) {
  return run.run == "ao-300" ? AreaMeter({{-0.6, -0.5}, {2.4, 0.5}}, run.width_m * 1.0, 5.0, 40.0, {0.0, 1.0})
                             : AreaMeter({{-0.25, -1.1}, {0.25, -0.15}}, run.width_m * 0.95, 5.0, 50.0, {0.0, -1.0});
}

Scenario four_exit_room(int count, bool close_north, const std::string& name) {
  Scenario s = base(name, close_north ? "Room 30 m x 20 m, exits of the north wall closed: two 1 m exits (south wall) open."
                                      : "Room 30 m x 20 m with four 1 m exits, two in each long wall.");
  const double t = 0.3, L = 30, W = 20;
  const double doors[2] = {7.0, 22.0};  // x of the left edge of each 1 m exit (quarter points, ours)
  s.geometry.walkable = {rect(-3, -3, L + 3, W + 3)};
  auto long_wall = [&](double y0, double y1, bool open) {
    if (!open) {
      s.geometry.obstacles.push_back(rect(-t, y0, L + t, y1));
      return;
    }
    s.geometry.obstacles.push_back(rect(-t, y0, doors[0], y1));
    s.geometry.obstacles.push_back(rect(doors[0] + 1, y0, doors[1], y1));
    s.geometry.obstacles.push_back(rect(doors[1] + 1, y0, L + t, y1));
  };
  long_wall(-t, 0, true);
  long_wall(W, W + t, !close_north);
  s.geometry.obstacles.push_back(rect(-t, 0, 0, W));
  s.geometry.obstacles.push_back(rect(L, 0, L + t, W));
  Polygon ring = rect(-3, -3, L + 3, W + 3);
  ring.holes.push_back(rect(-1.5, -1.5, L + 1.5, W + 1.5).outer);
  s.geometry.areas = {area("room", AreaKind::Origin, rect(0, 0, L, W)), area("outside", AreaKind::Destination, ring)};
  for (int k = 0; k < 2; ++k) {
    s.geometry.lines.push_back(line("south-" + std::to_string(k + 1), {doors[k], -0.5 * t}, {doors[k] + 1, -0.5 * t}));
    if (!close_north)
      s.geometry.lines.push_back(line("north-" + std::to_string(k + 1), {doors[k], W + 0.5 * t}, {doors[k] + 1, W + 0.5 * t}));
  }
  s.demand = {group("evacuees", "room", "outside", count)};
  s.model.max_time_s = 1800;
  return s;
}

Scenario room_corridor_room(int count, const std::string& name) {
  Scenario s = base(name, "Room 10 m x 10 m, corridor 9 m x 1 m, room 10 m x 10 m, exit 1 m wide.");
  s.geometry.walkable = {rect(0, 0, 10, 10), rect(10, 4.5, 19, 5.5), rect(19, 0, 29, 10), rect(29, 4.5, 31, 5.5)};
  s.geometry.areas = {area("room-1", AreaKind::Origin, rect(0, 0, 10, 10)),
                      area("exit", AreaKind::Destination, rect(30.5, 4.5, 31, 5.5))};
  s.geometry.lines = {line("corridor-end", {18.9, 4.5}, {18.9, 5.5}), line("exit", {29.1, 4.5}, {29.1, 5.5})};
  s.demand = {group("evacuees", "room-1", "exit", count)};
  return s;
}

Scenario counterflow_rooms(int count, int counter, const std::string& name) {
  Scenario s = base(name, "Two rooms 10 m x 10 m joined by a corridor 10 m x 2 m; " + std::to_string(count) +
                              " walk west to east, " + std::to_string(counter) + " east to west.");
  s.geometry.walkable = {rect(0, 0, 10, 10), rect(10, 4, 20, 6), rect(20, 0, 30, 10)};
  s.geometry.areas = {area("west-room", AreaKind::Origin, rect(1, 0, 10, 10)),
                      area("east-room", AreaKind::Origin, rect(20, 0, 29, 10)),
                      area("west-end", AreaKind::Destination, rect(0, 0, 0.5, 10)),
                      area("east-end", AreaKind::Destination, rect(29.5, 0, 30, 10))};
  s.geometry.lines = {line("corridor", {15, 4}, {15, 6})};
  s.demand = {group("eastbound", "west-room", "east-end", count)};
  if (counter > 0) s.demand.push_back(group("westbound", "east-room", "west-end", counter));
  s.model.max_time_s = 600;
  return s;
}

std::string assigned_exit(int room) {
  // North rooms (0–5) alternate west/east; south rooms (6–11) the other way round, so assigned
  // routes cross in the corridor and some walk past the nearer exit.
  const bool west = (room % 2 == 0) == (room < 6);
  return west ? "west" : "east";
}

Scenario rooms_with_assigned_exits(int per_room, const std::string& name) {
  Scenario s = base(name, "Twelve rooms 4 m x 4 m (1 m doors) on both sides of a corridor 32 m x 2 m with an exit at each end; "
                          "each room's occupants use their assigned exit.");
  s.geometry.walkable = {rect(0, 0, 32, 2)};
  s.geometry.areas = {area("exit-west", AreaKind::Destination, rect(0, 0, 0.5, 2)),
                      area("exit-east", AreaKind::Destination, rect(31.5, 0, 32, 2))};
  for (int k = 0; k < 12; ++k) {
    const bool north = k < 6;
    const double x0 = 2.0 + 5.0 * (k % 6);
    const double y0 = north ? 2.3 : -4.3, y1 = y0 + 4.0;
    s.geometry.walkable.push_back(rect(x0, y0, x0 + 4, y1));
    s.geometry.walkable.push_back(north ? rect(x0 + 1.5, 2, x0 + 2.5, 2.3) : rect(x0 + 1.5, -0.3, x0 + 2.5, 0));
    const std::string room = "room-" + std::to_string(k + 1);
    s.geometry.areas.push_back(area(room, AreaKind::Origin, rect(x0, y0, x0 + 4, y1)));
    s.demand.push_back(group(room, room, "exit-" + assigned_exit(k), per_room));
  }
  s.geometry.lines = {line("west", {1, 0}, {1, 2}), line("east", {31, 0}, {31, 2})};
  s.model.max_time_s = 600;
  return s;
}

Scenario two_exit_room(int count, bool dynamic, const std::string& name) {
  Scenario s = base(name, std::string("Room 20 m x 10 m, two 1 m exits in the east wall (near y 1-2 m, far y 8-9 m); the crowd "
                                      "starts in the south half and walks by the ") +
                              (dynamic ? "dynamic potential." : "static shortest-path field."));
  const double t = 0.3;
  s.geometry.walkable = {rect(0, 0, 23, 10)};
  s.geometry.obstacles = {rect(20, 0, 20 + t, 1), rect(20, 2, 20 + t, 8), rect(20, 9, 20 + t, 10)};
  s.geometry.areas = {area("south-half", AreaKind::Origin, rect(0, 0, 12, 5)),
                      area("outside", AreaKind::Destination, rect(22.5, 0, 23, 10))};
  s.geometry.lines = {line("near", {20 + 0.5 * t, 1}, {20 + 0.5 * t, 2}), line("far", {20 + 0.5 * t, 8}, {20 + 0.5 * t, 9})};
  s.demand = {group("evacuees", "south-half", "outside", count)};
  s.dynamic_potential.enabled = dynamic;
  return s;
}

Scenario unequal_exit_room(int count, QueueEstimate queue, const std::string& name) {
  const double wide = 2.4, narrow = 1.2;
  Scenario s = base(name, "Room 20 m x 20 m, an exit passage mid-wall on each side: west and east 2.4 m, north and "
                          "south 1.2 m; the crowd in the central 10 m x 10 m may leave by any.");
  s.geometry.walkable = {rect(0, 0, 20, 20), rect(-2, 10 - wide / 2, 0.1, 10 + wide / 2),
                         rect(19.9, 10 - wide / 2, 22, 10 + wide / 2), rect(10 - narrow / 2, 19.9, 10 + narrow / 2, 22),
                         rect(10 - narrow / 2, -2, 10 + narrow / 2, 0.1)};
  // Exit areas keep 0.05 m from the passages' walls.
  const double w0 = 10 - wide / 2 + 0.05, w1 = 10 + wide / 2 - 0.05;
  const double n0 = 10 - narrow / 2 + 0.05, n1 = 10 + narrow / 2 - 0.05;
  s.geometry.areas = {area("room", AreaKind::Origin, rect(5, 5, 15, 15)),
                      area("west", AreaKind::Destination, rect(-1.95, w0, -1.2, w1)),
                      area("east", AreaKind::Destination, rect(21.2, w0, 21.95, w1)),
                      area("north", AreaKind::Destination, rect(n0, 21.2, n1, 21.95)),
                      area("south", AreaKind::Destination, rect(n0, -1.95, n1, -1.2))};
  DemandGroup g = group("crowd", "room", "west", count);
  g.destinations = {"west", "east", "north", "south"};
  s.demand = {g};
  s.dynamic_potential.queue = queue;
  return s;
}

Scenario crowd_path(CrowdPath path, int count, bool dynamic, const std::string& name) {
  const double w = 5.0, start = 40.0;
  // Corner: first arm to x = start + 10 (inner corner at x = start + 5), second arm up to y = w + 14.
  // Inner path past the start section: 5 + 14 = 19 m; outer path: 10 + 19 = 29 m.
  Scenario s = base(name, "");
  s.geometry.areas.push_back(area("start", AreaKind::Origin, rect(0, 0, start, w)));
  switch (path) {
    case CrowdPath::Corner:
      s.description = "Left corner, 5 m wide arms; inner path 19 m, outer path 29 m past the start section.";
      s.geometry.walkable = {{{{0, 0}, {start + w + 5, 0}, {start + w + 5, w + 15}, {start + 5, w + 15}, {start + 5, w}, {0, w}}, {}}};
      s.geometry.areas.push_back(area("exit", AreaKind::Destination, rect(start + 5, w + 14, start + w + 5, w + 15)));
      break;
    case CrowdPath::Short:
    case CrowdPath::Long: {
      const double len = path == CrowdPath::Short ? 19.0 : 29.0;
      s.description = "Straight 5 m wide corridor, " + std::to_string(static_cast<int>(len)) + " m past the start section.";
      s.geometry.walkable = {rect(0, 0, start + len + 1, w)};
      s.geometry.areas.push_back(area("exit", AreaKind::Destination, rect(start + len, 0, start + len + 1, w)));
      break;
    }
  }
  s.description += dynamic ? " The crowd walks by the dynamic potential." : " The crowd walks by the static shortest-path field.";
  s.demand = {group("crowd", "start", "exit", count)};
  s.dynamic_potential.enabled = dynamic;
  return s;
}

Scenario density_corridor(double density, const std::string& name) {
  Scenario s = base(name, "Corridor 70 m x 4 m, the first 50 m filled at the set density, Weidmann free speeds; the run is "
                          "cut at 15 s (speeds are measured in x in [20, 30] m over 5-15 s).");
  s.geometry.walkable = {rect(0, 0, 70, 4)};
  s.geometry.areas = {area("fill", AreaKind::Origin, rect(0, 0, 50, 4)),
                      area("exit", AreaKind::Destination, rect(68, 0, 70, 4))};
  s.demand = {group("crowd", "fill", "exit", static_cast<int>(std::lround(density * 200.0)), {{"weidmann", 1.0}})};
  s.model.max_time_s = 15.0;
  return s;
}

Scenario population_hall(int count, std::vector<TypeShare> mix, const std::string& name) {
  Scenario s = base(name, "Hall 40 m x 25 m; the run is cut at 1 s: the test reads the free speeds assigned.");
  s.geometry.walkable = {rect(0, 0, 50, 25)};
  s.geometry.areas = {area("hall", AreaKind::Origin, rect(0, 0, 40, 25)),
                      area("exit", AreaKind::Destination, rect(48, 0, 50, 25))};
  s.demand = {group("population", "hall", "exit", count, std::move(mix))};
  s.model.max_time_s = 1.0;
  return s;
}

}  // namespace pedroute::verify
