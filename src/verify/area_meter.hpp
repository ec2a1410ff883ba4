// verify: a classic measurement area. Over t ∈ [t0, t1] it counts the pedestrians whose centre lies in a
// box (min ≤ p < max) and sums their velocity along a direction: mean density and mean speed there.
#pragma once

#include <cmath>

#include "geometry/geometry.hpp"
#include "sim/frame_sink.hpp"

namespace pedroute::verify {

class AreaMeter final : public FrameSink {
 public:
  AreaMeter(Box box, double area_m2, double t0_s, double t1_s, Vec2 direction)
      : box_(box), area_m2_(area_m2), t0_(t0_s), t1_(t1_s), direction_(direction) {}
  bool wants(long) const override { return true; }
  void write(const AgentsView& a) override {
    if (a.time_s < t0_ || a.time_s > t1_) return;
    ++frames_;
    for (std::size_t k = 0; k < a.size(); ++k) {
      const Vec2 p = a.position[k];
      if (p.x < box_.min.x || p.x >= box_.max.x || p.y < box_.min.y || p.y >= box_.max.y) continue;
      speed_sum_ += a.velocity[k].x * direction_.x + a.velocity[k].y * direction_.y;
      count_sum_ += 1.0;
    }
  }
  double density() const { return frames_ > 0 ? count_sum_ / frames_ / area_m2_ : NAN; }  // P/m²
  double speed() const { return count_sum_ > 0 ? speed_sum_ / count_sum_ : NAN; }          // m/s

 private:
  Box box_;
  double area_m2_, t0_, t1_;
  Vec2 direction_;
  double speed_sum_ = 0.0, count_sum_ = 0.0;
  long frames_ = 0;
};

}  // namespace pedroute::verify
