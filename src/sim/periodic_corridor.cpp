#include "sim/periodic_corridor.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "model/pedestrian_type.hpp"
#include "model/random.hpp"
#include "model/social_force.hpp"

namespace pedroute {

namespace {

// history: the unwrapped x of n walkers, one row per step. At every `every_s`, for each walker whose speed
// window lies inside the history: its 1-D Voronoi line density among the file's order along the ring (the
// neighbours in front and behind, across the seam) and its mean speed over LineSample::window_s.
std::vector<LineSample> line_samples(const std::vector<double>& history, int n, double L, double dt, double every_s) {
  const long rows = static_cast<long>(history.size()) / n;
  const long half = std::max(1L, std::lround(0.5 * LineSample::window_s / dt));
  const long every = std::max(1L, std::lround(every_s / dt));
  std::vector<LineSample> out;
  std::vector<std::pair<double, int>> order(static_cast<std::size_t>(n));
  for (long row = half; row + half < rows; row += every) {
    const double* x = &history[static_cast<std::size_t>(row * n)];
    for (int k = 0; k < n; ++k) order[k] = {std::fmod(std::fmod(x[k], L) + L, L), k};
    std::sort(order.begin(), order.end());
    for (int i = 0; i < n; ++i) {
      const double behind = order[(i + n - 1) % n].first - (i == 0 ? L : 0.0);
      const double front = order[(i + 1) % n].first + (i == n - 1 ? L : 0.0);
      const int k = order[i].second;
      const double speed = (history[static_cast<std::size_t>((row + half) * n + k)] -
                            history[static_cast<std::size_t>((row - half) * n + k)]) / (2.0 * half * dt);
      out.push_back({2.0 / (front - behind), speed});
    }
  }
  return out;
}

}  // namespace

FdPoint periodic_fd(double rho, std::uint64_t seed, const SocialForceParams& params, const PeriodicCorridor& c) {
  const double L = c.length_m, W = c.width_m;
  const double ghost = params.search_radius + 0.5;
  ModelConfig config;
  config.dt_s = c.dt_s;
  config.seed = seed;
  config.max_v0 = 2.5;
  const Box box{{-ghost - 2.0, -0.5}, {L + ghost + 2.0, W + 0.5}};
  // Walkable corridor on the right of each wall (wall_segments' orientation).
  const WallIndex walls = model_wall_index({{{L + ghost + 1.0, 0.0}, {-ghost - 1.0, 0.0}}, {{-ghost - 1.0, W}, {L + ghost + 1.0, W}}},
                                           box, {{params}}, config);
  SocialForceModel model({params}, walls, box, config);
  // Start: a jittered hexagonal lattice with N = ρ·L·W sites, rows along the corridor.
  const int n = static_cast<int>(std::lround(rho * L * W));
  const double spacing = std::sqrt(2.0 / (std::sqrt(3.0) * rho));
  const double usable = std::max(W - 2.0 * c.radius_max, 0.0);
  const int rows = std::max(1, static_cast<int>(std::lround(usable / (0.5 * std::sqrt(3.0) * spacing))) + 1);
  const int per_row = (n + rows - 1) / rows;
  const double ax = L / per_row, ay = rows > 1 ? usable / (rows - 1) : 0.0;
  SplitMix64 rng(seed);
  const SpeedDistribution free_speed{SpeedDistribution::Kind::Normal, c.v0_mean, c.v0_sd, 0.3, 2.5};
  std::vector<int> id, type;
  std::vector<Vec2> pos, vel, des;
  std::vector<double> v0, radius;
  for (int k = 0; k < n; ++k) {
    const int row = k % rows, col = k / rows;
    const double x = (col + 0.5 * (row % 2) + 0.2 * (rng.uniform() - 0.5)) * ax;
    const double y = c.radius_max + row * ay + (rows > 1 ? 0.2 * ay * (rng.uniform() - 0.5) : 0.0) + (rows == 1 ? 0.5 * usable : 0.0);
    id.push_back(k), type.push_back(0);
    pos.push_back({std::fmod(x + L, L), std::clamp(y, 0.06, W - 0.06)});
    vel.push_back({0.0, 0.0}), des.push_back({1.0, 0.0});
    v0.push_back(draw_speed(free_speed, rng));
    radius.push_back(c.radius_min + (c.radius_max - c.radius_min) * rng.uniform());
  }
  // Real pedestrians first, then this step's ghosts (ids from n upwards, in a fixed order).
  std::vector<int> gid, gtype;
  std::vector<Vec2> gpos, gvel, gdes, npos, nvel;
  std::vector<double> gv0, grad;
  double speed_sum = 0.0, offset_sum = 0.0;
  long samples = 0;
  // Unwrapped x of every walker at every step of the averaging window (for the line samples' speeds).
  const bool line = c.sample_every_s > 0.0;
  std::vector<double> unwrapped, history;
  for (const Vec2& p : pos) unwrapped.push_back(p.x);
  const long steps = std::lround((c.warmup_s + c.measure_s) / c.dt_s), warm = std::lround(c.warmup_s / c.dt_s);
  for (long step = 0; step < steps; ++step) {
    gid = id, gtype = type, gpos = pos, gvel = vel, gdes = des, gv0 = v0, grad = radius;
    for (int k = 0; k < n; ++k) {
      const double shift = pos[k].x < ghost ? L : (pos[k].x > L - ghost ? -L : 0.0);
      if (shift == 0.0) continue;
      gid.push_back(static_cast<int>(gid.size())), gtype.push_back(0);
      gpos.push_back({pos[k].x + shift, pos[k].y}), gvel.push_back(vel[k]), gdes.push_back(des[k]);
      gv0.push_back(v0[k]), grad.push_back(radius[k]);
    }
    npos.resize(gpos.size()), nvel.resize(gpos.size());
    model.step({gid, gpos, gvel, gdes, gv0, grad, gtype}, step, {npos, nvel});
    for (int k = 0; k < n; ++k) {
      unwrapped[k] += npos[k].x - pos[k].x;
      pos[k] = {std::fmod(npos[k].x + L, L), npos[k].y};
      vel[k] = nvel[k];
    }
    if (step < warm) continue;
    if (line) history.insert(history.end(), unwrapped.begin(), unwrapped.end());
    for (int k = 0; k < n; ++k) speed_sum += vel[k].x, offset_sum += std::abs(pos[k].y - 0.5 * W);
    samples += n;
  }
  FdPoint result{n / (L * W), speed_sum / static_cast<double>(samples), offset_sum / static_cast<double>(samples),
                 n > 0 ? *std::min_element(v0.begin(), v0.end()) : NAN, {}};
  if (line && n >= 2) result.line_samples = line_samples(history, n, L, c.dt_s, c.sample_every_s);
  return result;
}

}  // namespace pedroute
