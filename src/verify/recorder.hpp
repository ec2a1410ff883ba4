// verify: a FrameSink that keeps every pedestrian's path (for the plan-view figures) and, if asked,
// checks every step that no centre leaves the walkable area and no step crosses a wall segment
// (RiMEA test 6 / IMO test 6: "nobody penetrates a boundary").
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "scenario/scenario.hpp"
#include "sim/frame_sink.hpp"
#include "verify/context.hpp"
#include "verify/verdict.hpp"

namespace pedroute::verify {

class PathRecorder final : public FrameSink {
 public:
  // Keeps a point every `keep_every` steps; with `geometry` non-null checks walls every step.
  PathRecorder(long keep_every, const Geometry* geometry = nullptr);
  bool wants(long) const override { return true; }
  void write(const AgentsView& agents) override;

  const std::vector<std::vector<Vec2>>& paths() const { return paths_; }  // by pedestrian id
  long wall_crossings() const { return wall_crossings_; }  // steps whose displacement crosses a wall
  long off_area() const { return off_area_; }              // positions outside the walkable area
  long positions_checked() const { return checked_; }

 private:
  long keep_every_;
  const Geometry* geometry_;
  std::vector<Segment> walls_;
  std::vector<std::vector<Vec2>> paths_;
  std::vector<Vec2> last_;
  std::vector<char> seen_;
  long wall_crossings_ = 0, off_area_ = 0, checked_ = 0;
};

// A test of one walker (RiMEA 1-3, IMO 1): for each seed, a check that the time between its first
// crossings of counting lines 0 and 1 (NaN if it missed one) lies in [lo, hi], named label(seed);
// seed 1's path as the test's figure <r.id>.png; the verdict.
void judge_walker_times(const TestContext& ctx, const World& world, const std::function<std::string(int seed)>& label,
                        double lo, double hi, TestResult& r);

}  // namespace pedroute::verify
