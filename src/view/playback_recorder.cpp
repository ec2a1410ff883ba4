#include "view/playback_recorder.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "outputs/run_results.hpp"
#include "outputs/trajectory_writer.hpp"
#include "view/walkable_region.hpp"

namespace pedroute {

PlaybackRecorder::PlaybackRecorder(double fps, double dt_s) {
  if (!(fps > 0.0) || !(dt_s > 0.0))
    throw std::invalid_argument(fmt::format("playback recorder: fps ({}) and dt ({}) must be > 0", fps, dt_s));
  every_n_ = frame_stride(fps, dt_s);  // the trajectory file's frames
  fps_ = 1.0 / (static_cast<double>(every_n_) * dt_s);
}

bool PlaybackRecorder::wants(long step) const { return step >= 0 && step % every_n_ == 0; }

void PlaybackRecorder::write(const AgentsView& agents) {
  if (!wants(agents.frame)) return;
  const long frame = agents.frame / every_n_;
  frames_ = std::max(frames_, frame + 1);
  for (std::size_t k = 0; k < agents.size(); ++k) {
    const auto id = static_cast<std::size_t>(agents.id[k]);
    if (id >= tracks_.size()) tracks_.resize(id + 1);
    TrackedPedestrian& t = tracks_[id];
    if (t.positions.empty()) t.first_frame = frame;
    t.positions.push_back(agents.position[k]);
  }
}

Playback PlaybackRecorder::playback(const World& world, const RunResult& result, std::string title) const {
  const SimulationInput& s = world.input;
  Playback out;
  out.title = std::move(title);
  out.fps = fps_;
  out.frames = frames_;
  out.geometry = playback_geometry(world.walkable_wkt, &s.geometry);
  out.density = {.lattice_m = s.output.density.lattice_m, .diameter_m = s.output.density.diameter_m,
                 .window_s = s.output.density.average_s};
  std::vector<PedestrianLabel> labels;
  for (std::size_t id = 0; id < tracks_.size(); ++id) {
    if (tracks_[id].positions.empty()) continue;
    if (id >= result.pedestrians.size()) throw std::logic_error("playback recorder: pedestrian not in the run result");
    const PedestrianRecord& p = result.pedestrians[id];
    TrackedPedestrian t = tracks_[id];
    t.id = static_cast<int>(id);
    t.radius = p.radius;
    out.pedestrians.push_back(std::move(t));
    labels.push_back({.group = p.group, .group_name = group_name(s, p.group), .route_index = p.route,
                      .route_name = route_name(s, p.group, p.route)});
  }
  label_pedestrians(out, labels);
  return out;
}

}  // namespace pedroute
