// verify: the scenario generators of the verification tests, one per layout family. Every layout is
// an ordinary Scenario (written to DIR/scenarios/ by the runner), so each test can be rerun with
// `pedroute simulate`. Dimensions follow the guideline where it gives them; where it does not, the
// choice is ours and stated in docs/verification.md.
#pragma once

#include <string>
#include <vector>

#include "scenario/scenario.hpp"
#include "verify/area_meter.hpp"
#include "verify/bottleneck_experiment.hpp"

namespace pedroute::verify {

// A pedestrian type with one fixed free speed (uniform [v, v]).
PedestrianType fixed_speed_type(const Scenario& scenario, const std::string& name, double speed);

// RiMEA 1 / IMO 1: straight corridor `length` × `width`; one pedestrian starts 1.5–2 m before the
// line "start" (x = 0) at a fixed free speed and walks past the line "end" (x = length).
Scenario straight_corridor(double length, double width, double speed, const std::string& name);

// RiMEA 2 / 3: a corridor 2 m wide with a flight of stairs `flight` m long (in plan) between the
// lines "flight-start" (x = 5) and "flight-end" (x = 5 + flight), flat 5 m before and 3 m after it; one pedestrian
// at a fixed free speed walks up it (`up`) or down it (the stair's `up` then points back along the
// walk), with the stair's factor `factor` for that direction (the other direction's factor is 1).
Scenario stair_corridor(double flight, double speed, bool up, double factor, const std::string& name);

// RiMEA 13: a room 5 m × 8 m empties into a corridor 12 m × 2 m that ends in a flight of stairs up,
// 3 m in plan, then a 1 m landing and the exit; the stair's up factor `up_factor`. Lines "corridor"
// (0.5 m into the corridor) and "stair" (the stair's foot).
Scenario corridor_to_stair(int count, double up_factor, const std::string& name);

// RiMEA 6 / IMO 6: `count` pedestrians in the first arm of a left corner (arms `arm_width` wide,
// outer square `outer` × `outer`), destination at the end of the second arm.
Scenario left_corner(double arm_width, double outer, int count, const std::string& name);

// A room `depth` (x) × `width` (y) emptied through one door of `door_width` centred in a 0.3 m wall
// at x = depth, then a 4 m exit corridor; counting line "door" across the opening. IMO 4 and the
// bottleneck band test.
Scenario room_with_door(double depth, double width, double door_width, int count, std::vector<TypeShare> mix,
                        const std::string& name);

// The Jülich wide bottleneck 2009_AO_300 (verify/bottleneck_experiment.hpp), walls as its geo.xml: a hall
// 6.25 m wide (x -2.25..4), a gap x -0.6..2.4 (3 m) between walls at y -0.53..0.53, the hall 5.72 m on
// beyond it (destination: its last 1.25 m). In front, the hall is extended upstream to hold `count` at
// `start_density` P/m² (the experiment's in view at the start; the rest walked into view later).
// Counting line "bottleneck" across the gap at y = 0.
Scenario wide_bottleneck(int count, double start_density, std::vector<TypeShare> mix, const std::string& name);

// The entrance gate of Adrian, Seyfried & Sieben 2020 as PedPy's user guide draws it
// (verify/bottleneck_experiment.hpp, "gate-050"): barriers forming a corridor 5.6 m wide (x -2.8..2.8,
// y 0..6.7) that funnel into a gate 0.5 m wide (x -0.25..0.25) from y = 0 to -1.1, walking -y; `count`
// start in the corridor. Counting line "gate" across the funnel's mouth at y = 0.
Scenario entrance_gate(int count, std::vector<TypeShare> mix, const std::string& name);

// The layout of a measured bottleneck run (verify/bottleneck_experiment.hpp): wide_bottleneck for
// "ao-300", entrance_gate for "gate-050", with the run's persons and start density.
Scenario measured_bottleneck(const BottleneckExperiment& run, std::vector<TypeShare> mix, const std::string& name);

// The stretch of that layout's gap the experiment's density and speed are measured over (its
// docs/data/bottleneck-experiments.csv header), as a meter in the layout's coordinates.
AreaMeter measured_bottleneck_gap(const BottleneckExperiment& run);

// RiMEA 9 / IMO 9: room 30 m × 20 m in 0.3 m walls, two 1 m exits in each long wall; with
// `close_north` the two exits in the north wall are walled up. Destination: a ring outside the room.
Scenario four_exit_room(int count, bool close_north, const std::string& name);

// RiMEA 12: room 10 × 10 m → corridor 9 m × 1 m → room 10 × 10 m → 1 m exit; lines "corridor-end"
// and "exit".
Scenario room_corridor_room(int count, const std::string& name);

// IMO 8: two rooms 10 × 10 m joined by a corridor 10 m × 2 m; `count` walk from the west room to the
// east room, `counter` from the east room to the west room at the same time.
Scenario counterflow_rooms(int count, int counter, const std::string& name);

// RiMEA 10 / IMO 10: 12 rooms (4 × 4 m, 1 m doors) on both sides of a 32 m × 2 m corridor with an
// exit at each end; every room is one demand group with an assigned exit.
Scenario rooms_with_assigned_exits(int per_room, const std::string& name);
// The exit ("west" or "east") assigned to room k (0–11): ours, chosen so that the two flows cross.
std::string assigned_exit(int room);

// RiMEA 11: room 20 m x 10 m with two 1 m exits in its east wall (y 1-2 m "near", y 8-9 m "far"),
// `count` pedestrians in the room's south half; with `dynamic` the crowd walks by the dynamic
// potential (scenario setting), else by the static shortest-path field. Lines "near" and "far".
Scenario two_exit_room(int count, bool dynamic, const std::string& name);

// Exits of unequal width: a 20 m × 20 m room with an exit passage (2.1 m long) in the middle of each
// wall, west and east 2.4 m wide, north and south 1.2 m, exit areas "west", "east", "north", "south" at
// their ends; `count` pedestrians in the central 10 m × 10 m may leave by any (a destination set).
// `queue`: the dynamic potential's queue estimate (the crowd walks by the static field unless a run
// switches the potential on).
Scenario unequal_exit_room(int count, QueueEstimate queue, const std::string& name);

// RiMEA 15: `count` pedestrians in a 40 m × 5 m start section walk either round a left corner
// (second arm 5 m wide, 14 m past the inner corner) or along a straight 5 m corridor as long as the
// corner's inner path ("short") or outer path ("long"); with `dynamic` by the dynamic potential
// (scenario setting), else by the static shortest-path field.
enum class CrowdPath { Corner, Short, Long };
Scenario crowd_path(CrowdPath path, int count, bool dynamic, const std::string& name);

// RiMEA 4: corridor 70 m × 4 m, the first 50 m filled at `density` P/m² (Weidmann free speeds), run
// for 15 s; speeds are measured in x ∈ [20, 30] m.
Scenario density_corridor(double density, const std::string& name);

// RiMEA 7 / IMO 7: `count` pedestrians of a population mix placed in a 40 m × 25 m hall (the run
// is cut at 1 s: the test reads the free speeds assigned).
Scenario population_hall(int count, std::vector<TypeShare> mix, const std::string& name);

}  // namespace pedroute::verify
