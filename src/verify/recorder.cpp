#include "verify/recorder.hpp"

#include <cmath>

#include <fmt/format.h>

#include "sim/line_flow.hpp"
#include "verify/figures.hpp"

namespace pedroute::verify {

PathRecorder::PathRecorder(long keep_every, const Geometry* geometry)
    : keep_every_(std::max(1L, keep_every)), geometry_(geometry) {
  if (geometry_) walls_ = wall_segments(*geometry_);
}

void PathRecorder::write(const AgentsView& agents) {
  for (std::size_t k = 0; k < agents.size(); ++k) {
    const auto id = static_cast<std::size_t>(agents.id[k]);
    if (id >= paths_.size()) paths_.resize(id + 1), last_.resize(id + 1), seen_.resize(id + 1, 0);
    const Vec2 p = agents.position[k];
    if (geometry_) {
      ++checked_;
      if (!is_walkable(*geometry_, p)) ++off_area_;
      if (seen_[id])
        for (const Segment& w : walls_)
          if (segments_intersect(last_[id], p, w)) {
            ++wall_crossings_;
            break;
          }
    }
    if (agents.frame % keep_every_ == 0 || !seen_[id]) paths_[id].push_back(p);
    last_[id] = p;
    seen_[id] = 1;
  }
}

void judge_walker_times(const TestContext& ctx, const World& world, const std::function<std::string(int seed)>& label,
                        double lo, double hi, TestResult& r) {
  PathRecorder first(10);
  for (int seed = 1, seeds = ctx.seeds(1, 5); seed <= seeds; ++seed) {
    PathRecorder local(10);
    const RunResult run = ctx.run(world, static_cast<std::uint64_t>(seed), seed == 1 ? &first : &local);
    const std::vector<double> a = crossing_times(run.lines[0]), b = crossing_times(run.lines[1]);
    r.checks.push_back(make_check(label(seed), !a.empty() && !b.empty() ? b.front() - a.front() : NAN, lo, hi, "s"));
  }
  const std::string fig = r.id + ".png";
  render_paths(ctx.figure_path(fig), world.input.geometry, first.paths(), {}, fmt::format("{}: path of the pedestrian (seed 1)", r.id));
  r.figures.push_back(TestContext::figure_ref(fig));
  r.verdict = verdict_of(r.checks);
}

}  // namespace pedroute::verify
