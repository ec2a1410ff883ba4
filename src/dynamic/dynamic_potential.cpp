// Dynamic potential (spec §7; Kretz 2009, arXiv:0901.0170; Kretz et al. 2011, arXiv:1107.2004):
// a travel-time field T with F|∇T| = 1 on a coarse grid, where the slowness 1/F is raised by the
// crowd (crowd_slowness.hpp): by g·(1 + h·cos θ) in a dense group, θ the angle between a
// pedestrian's velocity and ∇S.
#include "dynamic/dynamic_potential.hpp"

#include <algorithm>
#include <cmath>

namespace pedroute {

double occupied_slowness(Vec2 velocity, double v0, Vec2 static_gradient, const DynamicPotentialSettings& settings) {
  const double grad_len = norm(static_gradient);
  // cos-like term v·∇S/(v0|∇S|): −1 walking to the goal at v0, 0 standing, +1 walking away.
  const double along = (v0 > 0.0 && grad_len > 1e-12) ? dot(velocity, static_gradient) / (v0 * grad_len) : 0.0;
  return 1.0 + std::max(0.0, settings.g * (1.0 + settings.h * along));
}

DynamicPotential::DynamicPotential(const DynamicPotentialSetup& setup, const DistanceField& static_field)
    : setup_(&setup),
      static_field_(&static_field),
      travel_time_(setup.empty_time),
      delay_(setup.zero_delay),
      delay_values_(setup.zero_delay.values().begin(), setup.zero_delay.values().end()),
      slowness_(setup.base_slowness),
      speed_(setup.base_slowness.size()),
      crowd_(setup.grid, setup.settings, setup.kernel_coverage),
      marcher_(setup.grid) {
  if (setup.settings.queue == QueueEstimate::Capacity) queue_.emplace(setup);
}

void DynamicPotential::update(const AgentsView& agents, int destination_area) {
  const DynamicPotentialSettings& settings = setup_->settings;
  const std::span<const double> empty_time = setup_->empty_time.values();
  bodies_.clear();
  double v0_sum = 0.0;
  for (std::size_t k = 0; k < agents.size(); ++k) {
    if (!settings.count_all && agents.destination[k] != destination_area) continue;
    const Vec2 p = agents.position[k];
    const Vec2 grad = static_field_->gradient(p);
    // On a stair the free speed is v0 times the stair's factor (the base slowness carries the
    // stair itself), so a walker at its stair speed counts as unimpeded, as one at v0 on the flat.
    const double free_speed = agents.v0[k] * setup_->stairs.speed_factor(p, -1.0 * grad);
    const double extra = occupied_slowness(agents.velocity[k], free_speed, grad, settings) - 1.0;
    bodies_.push_back({p, agents.radius[k], extra});
    if (queue_) v0_sum += agents.v0[k];  // the capacity estimate's mean free speed
  }
  crowd_.apply(bodies_, setup_->base_slowness, slowness_);
  const int n = setup_->grid.spec.size();
  for (int idx = 0; idx < n; ++idx) speed_[idx] = std::isfinite(slowness_[idx]) ? 1.0 / slowness_[idx] : 0.0;
  FastMarchingOptions options;  // second order, as the static field
  options.speed = speed_;
  if (queue_) {
    const double v_ref = bodies_.empty() ? 1.0 : v0_sum / static_cast<double>(bodies_.size());
    queue_->solve(crowd_, options, v_ref, marcher_, solution_);
  } else {
    marcher_.solve(setup_->sources, options, solution_);
  }
  travel_time_.assign(solution_);  // buffers reused: an update allocates nothing
  for (int idx = 0; idx < n; ++idx)
    delay_values_[idx] = std::isfinite(solution_[idx]) && std::isfinite(empty_time[idx])
                             ? solution_[idx] - empty_time[idx]
                             : kInfinity;
  delay_.assign(delay_values_);
  updated_ = true;
}

Vec2 DynamicPotential::direction(Vec2 p) const {
  const DynamicPotentialSettings& settings = setup_->settings;
  const double w = std::clamp(settings.impact_percent / 100.0, 0.0, 1.0);
  if (!updated_ || w <= 0.0) return static_field_->direction(p);
  // T ≈ S_fine + (T_coarse − S_coarse): the crowd's delay comes from the coarse grid, the shape of the
  // empty field from the fine static one. With nobody present and no stairs the delay is exactly 0
  // and the walking direction is exactly the static one (the coarse grid's own discretisation error
  // cancels); stairs add their extra time to the delay (dynamic_potential_setup.cpp).
  // The delay is read look_ahead_m ahead along the static direction (0 for the density occupancy, see
  // dynamic_potential_setup()). DynamicDirection::TravelTime: plain −∇T at the pedestrian instead.
  const Vec2 e_static = static_field_->direction(p);
  const Vec2 g = settings.direction == DynamicDirection::TravelTime
                     ? travel_time_.gradient(p)
                     : static_field_->gradient(p) + delay_.gradient(p + setup_->look_ahead_m * e_static);
  const double g_len = norm(g);
  if (g_len < 1e-12) return static_field_->direction(p);
  const Vec2 e_dyn = (-1.0 / g_len) * g;
  if (w >= 1.0) return e_dyn;
  const Vec2 blend = w * e_dyn + (1.0 - w) * e_static;
  const double len = norm(blend);
  return len > 1e-9 ? (1.0 / len) * blend : e_dyn;  // opposite directions: follow the quicker one
}

}  // namespace pedroute
