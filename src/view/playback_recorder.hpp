// Records a run in memory for a player, for runs that write no trajectory file (the study's
// representative runs). Frames are taken as TrajectoryWriter takes them: every round(1/(fps·dt))
// steps, so a recorded run and the same run read back from its file give the same Playback.
#pragma once

#include <string>
#include <vector>

#include "sim/simulation.hpp"
#include "view/playback.hpp"

namespace pedroute {

class PlaybackRecorder final : public FrameSink {
 public:
  PlaybackRecorder(double fps, double dt_s);
  bool wants(long step) const override;
  void write(const AgentsView& agents) override;
  // The recorded frames with the run's geometry, pedestrian groups, routes and radii.
  Playback playback(const World& world, const RunResult& result, std::string title) const;

 private:
  long every_n_;
  double fps_;
  long frames_ = 0;
  std::vector<TrackedPedestrian> tracks_;  // by pedestrian id
};

}  // namespace pedroute
