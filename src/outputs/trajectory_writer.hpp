// Trajectories as SQLite in the layout of JuPedSim's trajectory writer, version 2 (readable by
// PedPy): trajectory_data(frame, id, pos_x, pos_y, ori_x, ori_y) indexed on (frame, id),
// metadata(key, value) with version, fps, xmin, xmax, ymin, ymax, geometry(hash, wkt) and
// frame_data(frame, geometry_hash). Optionally also a CSV (frame,time,id,x,y,vx,vy).
// The file is written to a temporary path and renamed into place by finish().
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "sim/frame_sink.hpp"

namespace pedroute {

// Output frames are every `frame_stride(fps, dt)` simulation steps (at least 1), so the rate actually
// written is 1 / (stride · dt). Shared by every frame sink that mirrors the trajectory file.
long frame_stride(double fps, double dt_s);

class TrajectoryWriter final : public FrameSink {
 public:
  // fps: output frame rate; dt_s: the simulation step (frames are every round(1/(fps·dt)) steps).
  TrajectoryWriter(const std::filesystem::path& sqlite_path, const std::string& walkable_wkt, double fps,
                   double dt_s, const std::filesystem::path& csv_path = {});
  ~TrajectoryWriter();
  TrajectoryWriter(const TrajectoryWriter&) = delete;
  TrajectoryWriter& operator=(const TrajectoryWriter&) = delete;

  bool wants(long step) const override;          // true on steps that become output frames
  void write(const AgentsView& agents) override;  // call when wants(agents.frame)
  void finish();                          // writes metadata, commits, renames into place

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pedroute
