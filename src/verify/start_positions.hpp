// verify: where every pedestrian stood when the run began (the first frame), by pedestrian id; what the
// order a crowd keeps through a bottleneck is read against (verify/bottleneck_experiment.hpp).
#pragma once

#include <vector>

#include "geometry/geometry.hpp"
#include "sim/frame_sink.hpp"

namespace pedroute::verify {

class StartPositions final : public FrameSink {
 public:
  bool wants(long step) const override { return step == 0; }
  void write(const AgentsView& a) override {
    for (std::size_t k = 0; k < a.size(); ++k) {
      const auto id = static_cast<std::size_t>(a.id[k]);
      if (id >= by_id_.size()) by_id_.resize(id + 1, Vec2{NAN, NAN});
      by_id_[id] = a.position[k];
    }
  }
  const std::vector<Vec2>& by_id() const { return by_id_; }

 private:
  std::vector<Vec2> by_id_;
};

}  // namespace pedroute::verify
