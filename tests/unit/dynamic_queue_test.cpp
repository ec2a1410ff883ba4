// The dynamic potential's capacity estimate (docs/dynamic-potential.md, "Queues and capacity"):
// nobody passes an exit before the people ahead have, at the exit's capacity (specific flow ×
// width). Checked against the discharge time of a deterministic queue (D/D/1: N people ahead at a
// service rate C take N/C), and against the reference definition, which prices a queue per metre
// whatever its door.
#include <gtest/gtest.h>

#include <cmath>

#include "../support/dynamic_test_support.hpp"
#include "scenario/scenario.hpp"

namespace pedroute {
namespace {

using test::Crowd;
using test::static_field;

Polygon rect(double x0, double y0, double x1, double y1) { return {{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, {}}; }

// A 10 m × 6 m room whose only exit is a 2 m long passage of the given width in the middle of its
// east wall, the exit area at the passage's end.
struct RoomWithPassage {
  Geometry geometry;
  Polygon exit;
  explicit RoomWithPassage(double width) {
    geometry.walkable = {rect(0, 0, 10, 6), rect(9.9, 3 - width / 2, 12, 3 + width / 2)};
    exit = rect(11.4, 3 - width / 2, 12, 3 + width / 2);
    geometry.areas = {{"room", AreaKind::Origin, rect(0, 0, 10, 6)}, {"exit", AreaKind::Destination, exit}};
  }
};

// 40 standing pedestrians (v0 1.3 m/s) on a 0.5 m lattice filling x 5.5–9.0, y 1.75–4.25.
Crowd standing_block() {
  Crowd c;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 5; ++j) c.add({5.5 + 0.5 * i, 1.75 + 0.5 * j}, {0, 0}, 0);
  return c;
}

double travel_time_behind(double width, QueueEstimate queue) {
  const RoomWithPassage room(width);
  const GridSettings gs;
  DynamicPotentialSettings settings;
  settings.queue = queue;
  const DistanceField s = static_field(room.geometry, room.exit, gs);
  const DynamicPotentialSetup setup = dynamic_potential_setup(room.geometry, room.exit, settings, gs);
  DynamicPotential dp(setup, s);
  dp.update(standing_block().view(), 0);
  // 0.8 m behind the block's last column: beyond the kernel (0.7 m), so all 40 are ahead.
  return dp.travel_time().value({4.7, 3.0});
}

// Passages of whole cells of the coarse grid (0.3 m): the width is read from the cells whose centres
// lie in the passage, so other widths are read to within a cell (ExitWidthIsThePassagesWidth).
TEST(DynamicQueue, CapacityEstimateIsTheDischargeOfThePeopleAhead) {
  for (double width : {1.2, 2.4}) {
    SCOPED_TRACE(width);
    // 40 people ahead at 1.3 P/(m·s) × width, in metres walked freely at their v0 of 1.3 m/s.
    const double expected = 1.3 * 40.0 / (1.3 * width);
    const double t = travel_time_behind(width, QueueEstimate::Capacity);
    EXPECT_NEAR(t, expected, 0.05 * expected);
  }
}

TEST(DynamicQueue, NarrowExitsQueueCostsTwiceTheWideOnesOnlyWithTheCapacityEstimate) {
  const double narrow = travel_time_behind(1.2, QueueEstimate::Capacity);
  const double wide = travel_time_behind(2.4, QueueEstimate::Capacity);
  EXPECT_NEAR(narrow / wide, 2.0, 0.1);
  // As defined, the block costs per metre whatever the door: the two differ by the passage's walls only.
  const double narrow_ref = travel_time_behind(1.2, QueueEstimate::Reference);
  const double wide_ref = travel_time_behind(2.4, QueueEstimate::Reference);
  EXPECT_LT(narrow_ref / wide_ref, 1.1);
}

// With nobody present the capacity estimate is the empty travel time: nobody is ahead of anyone.
TEST(DynamicQueue, NobodyPresentGivesTheEmptyTravelTime) {
  const RoomWithPassage room(1.0);
  const GridSettings gs;
  DynamicPotentialSettings settings;
  settings.queue = QueueEstimate::Capacity;
  const DistanceField s = static_field(room.geometry, room.exit, gs);
  const DynamicPotentialSetup setup = dynamic_potential_setup(room.geometry, room.exit, settings, gs);
  DynamicPotential dp(setup, s);
  dp.update(Crowd{}.view(), 0);
  const auto t = dp.travel_time().values(), empty = setup.empty_time.values();
  for (std::size_t k = 0; k < t.size(); ++k)
    if (std::isfinite(empty[k])) {
      EXPECT_NEAR(t[k], empty[k], 1e-9) << k;
    }
}

// The width the crowd meets at each exit: a passage's width, to within a cell of the coarse grid.
TEST(DynamicQueue, ExitWidthIsThePassagesWidth) {
  for (double width : {0.9, 1.2, 2.4}) {
    const RoomWithPassage room(width);
    DynamicPotentialSettings settings;
    settings.queue = QueueEstimate::Capacity;
    const DynamicPotentialSetup setup = dynamic_potential_setup(room.geometry, room.exit, settings, GridSettings{});
    ASSERT_EQ(setup.exits.size(), 1u);
    EXPECT_NEAR(setup.exits[0].width_m, width, settings.cell_size + 1e-9) << width;
  }
}

TEST(DynamicQueue, CapacityEstimateWithABodyDiscRuleIsRejectedAtItsPointer) {
  const char* text = R"({"geometry": {"walkable": [[[0, 0], [10, 0], [10, 6], [0, 6]]],
    "areas": [{"name": "o", "kind": "origin", "polygon": [[0, 0], [2, 0], [2, 6], [0, 6]]},
              {"name": "d", "kind": "destination", "polygon": [[9, 0], [10, 0], [10, 6], [9, 6]]}]},
    "demand": [{"origin": "o", "destination": "d", "count": 5}],
    "dynamic_potential": {"queue": "capacity", "occupancy": "body-centre"}})";
  try {
    parse_scenario(text, "in.json");
    FAIL() << "accepted";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("/dynamic_potential/queue"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("density"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pedroute
