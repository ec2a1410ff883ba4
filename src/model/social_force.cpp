#include "model/social_force.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "model/fast_exp.hpp"
#include "model/random.hpp"

namespace pedroute {
namespace {

constexpr std::uint64_t kNoiseStream = 0x6e6f697365ull;  // "noise"

}  // namespace

WallIndex model_wall_index(std::vector<Segment> walls, Box box, std::span<const SocialForceParams> params,
                           const ModelConfig& config) {
  double wall_range = 0.0, vmax_factor = 1.0;
  for (const SocialForceParams& p : params)
    wall_range = std::max(wall_range, p.wall_range), vmax_factor = std::max(vmax_factor, p.vmax_factor);
  // Buckets must hold every wall within the force range and within one step (+ clearance).
  return WallIndex(std::move(walls), padded(box, 1.0), 1.0,
                   std::max(wall_range, vmax_factor * config.max_v0 * config.dt_s + config.wall_clearance_m + 0.05));
}

SocialForceModel::SocialForceModel(std::vector<SocialForceParams> params, const WallIndex& walls, Box box,
                                   ModelConfig config)
    : params_(std::move(params)), config_(config), walls_(&walls), grid_(padded(box, 1.0), config.neighbour_cell_m) {
  if (params_.empty()) throw std::invalid_argument("SocialForceModel: no parameter set");
  noise_key_ = mix64(mix64(config_.seed) ^ kNoiseStream);
  max_k_ = 0;
  for (const auto& p : params_) max_k_ = std::max(max_k_, p.neighbours);
  if (max_k_ > kMaxNeighbours) throw std::invalid_argument("SocialForceModel: at most 32 neighbours");
}

void SocialForceModel::find_neighbours(const AgentState& now) {
  grid_.build(now.position);
  // Hints by pedestrian id (ids are dense from 0); new ids start without a hint.
  int max_id = -1;
  for (int id : now.id) max_id = std::max(max_id, id);
  if (static_cast<int>(hint_.size()) <= max_id) hint_.resize(static_cast<std::size_t>(max_id) + 1, 1e9);
  // Since the last step every agent moved by its current velocity·Δt (semi-implicit Euler), so a
  // k-th neighbour distance grew by at most the agent's own move plus the largest move. That bound
  // is only a search hint: when it is wrong the search falls back to the full radius (same result).
  double max_v2 = 0.0;
  for (const Vec2 v : now.velocity) max_v2 = std::max(max_v2, v.x * v.x + v.y * v.y);
  max_move_ = std::sqrt(max_v2) * config_.dt_s;
  const int n = static_cast<int>(now.size());
  neighbours_.resize(static_cast<std::size_t>(n) * max_k_);
  neighbour_count_.resize(n);
  tbb::parallel_for(tbb::blocked_range<int>(0, n, 64), [&](const tbb::blocked_range<int>& r) {
    for (int a = r.begin(); a < r.end(); ++a) {
      const SocialForceParams& P = params_[now.type[a]];
      const Vec2 v = now.velocity[a];
      const std::size_t pid = static_cast<std::size_t>(now.id[a]);
      const double hint = hint_[pid] + (std::sqrt(v.x * v.x + v.y * v.y) * config_.dt_s + max_move_) * (1.0 + 1e-9) + 1e-9;
      // data(), not [], so that with neighbours 0 everywhere (no list at all) nothing is dereferenced.
      Neighbour* nb = neighbours_.data() + static_cast<std::size_t>(a) * max_k_;
      const int k = grid_.nearest(a, P.neighbours, P.search_radius, hint, nb);
      hint_[pid] = k > 0 && k == P.neighbours ? std::sqrt(nb[k - 1].dist2) : P.search_radius;
      neighbour_count_[a] = k;
    }
  });
}

Vec2 SocialForceModel::acceleration(const AgentState& now, int a, long step, double* min_wall_dist2) const {
  const SocialForceParams& P = params_[now.type[a]];
  const Vec2 p = now.position[a], v = now.velocity[a], e = now.desired[a];
  const double ra = now.radius[a];
  // Driving term (v0·e − v)/τ (Helbing & Molnár 1995, eq. 2).
  double ax = (now.v0[a] * e.x - v.x) / P.tau_s;
  double ay = (now.v0[a] * e.y - v.y) / P.tau_s;

  const Neighbour* nb = neighbours_.data() + static_cast<std::size_t>(a) * max_k_;  // as in find_neighbours
  const int n = neighbour_count_[a];
  const double inv_b_iso = 1.0 / P.b_iso, inv_b_mean = 1.0 / P.b_mean;
  const Vec2 c_v{P.stepping_space_s * v.x, P.stepping_space_s * v.y};  // for the stepping space
  const double inv_lane = P.stepping_space_lane_m > 0.0 ? 1.0 / P.stepping_space_lane_m : 0.0;  // 0: no lane
  // Neighbours in front (cos φ > 0) get the elliptical term too. They are collected branch-free in
  // the first loop and handled in a second one: whether a neighbour is in front is a coin flip, and
  // a mispredicted branch per neighbour cost more than the bookkeeping.
  // Front keeps scalars, not a Separation: a struct member here cost 3 % more instructions a step.
  struct Front {
    int b;
    double dx, dy, dist, inv_dist, w;
  };
  Front front[kMaxNeighbours];
  int nf = 0;
  for (int k = 0; k < n; ++k) {
    const int b = nb[k].index;
    const Vec2 q = now.position[b];
    double dx = p.x - q.x, dy = p.y - q.y;  // d = x_α − x_β
    double dist = std::sqrt(nb[k].dist2);
    if (dist < 1e-9) {  // coincident centres: separate along x, by id, deterministically
      dx = now.id[a] < now.id[b] ? -1e-9 : 1e-9, dy = 0.0, dist = 1e-9;
    }
    const double inv_dist = 1.0 / dist;
    // φ: angle between α's desired direction and the direction to β (−d).
    const double cos_phi = -(e.x * dx + e.y * dy) * inv_dist;
    const double w = anisotropy(P.lambda, cos_phi);
    if (P.use_iso) {
      const Separation s{{dx, dy}, dist, inv_dist};
      // A branch, not the lane formula with 1/W = 0 (the same numbers): the lane's cross product on every
      // pair cost 10 % of the step without one (docs/performance.md); the branch is predictable per type.
      const double claim = inv_lane > 0.0 ? stepping_space_in_lane(c_v, e, inv_lane, s) : stepping_space(c_v, s);
      const Vec2 f = circular_force(P.a_iso * w, inv_b_iso, s, ra + now.radius[b] + claim);
      ax += f.x, ay += f.y;
    }
    front[nf] = {b, dx, dy, dist, inv_dist, w};
    nf += cos_phi > 0.0;
  }
  if (!P.use_mean) nf = 0;
  for (int k = 0; k < nf; ++k) {
    // Elliptical II only for β in front (±90°), y = (v_β − v_α)·Δt.
    const auto [b, dx, dy, dist, inv_dist, w] = front[k];
    const Vec2 vb = now.velocity[b];
    const Vec2 f = elliptical2_force(P.a_mean * w, inv_b_mean, {{dx, dy}, dist, inv_dist},
                                     {(vb.x - v.x) * P.vd_s, (vb.y - v.y) * P.vd_s});
    ax += f.x, ay += f.y;
  }

  // Walls (docs/simulation.md, "Walls"): one interaction per local minimum of the distance from p
  // along each boundary ring, i.e. the foot of the perpendicular on an edge whose interior is
  // nearest, or a vertex that is the nearest point of both its edges. A straight wall split into
  // collinear edges, a door jamb or a convex corner thus act once; a concave corner (two feet) twice.
  // A foot counts only on the walkable side of its edge (walkable lies to the right of a→b,
  // wall_segments' orientation), a vertex only on the walkable side of one of its edges: the far
  // side of a thin wall is hidden behind its near face.
  // Force A_w·w(φ)·exp((R − d)/B_w) away from that point, w as for pedestrians (PTV: w weights every
  // social force) when wall_anisotropy is set.
  const double range2 = P.wall_range * P.wall_range;
  const double inv_b_wall = 1.0 / P.b_wall;
  double min_d2 = walls_->pad() * walls_->pad();
  for (int s : walls_->near(p)) {
    const Segment& w = walls_->segment(s);
    const double ex = w.b.x - w.a.x, ey = w.b.y - w.a.y;
    const double t = closest_param(w, p);
    const double cx = w.a.x + t * ex, cy = w.a.y + t * ey;
    const double wx = p.x - cx, wy = p.y - cy;
    const double d2 = wx * wx + wy * wy;
    min_d2 = std::min(min_d2, d2);
    if (d2 >= range2) continue;
    if (t >= 1.0 && walls_->next(s) >= 0) continue;  // the vertex belongs to the next edge
    const bool behind = ex * (p.y - w.a.y) - ey * (p.x - w.a.x) > 0.0;  // p left of a → b
    if (t <= 0.0) {
      // A vertex: a local minimum only if it is also the previous edge's nearest point, and seen
      // from the walkable side of at least one of its edges (not a corner behind a thin wall).
      const int q = walls_->prev(s);
      if (q >= 0) {
        const Segment& u = walls_->segment(q);
        if (closest_param(u, p) < 1.0) continue;
        if (behind && (u.b.x - u.a.x) * (p.y - u.a.y) - (u.b.y - u.a.y) * (p.x - u.a.x) > 0.0) continue;
      }
    } else if (t < 1.0 && behind) {
      continue;  // a foot seen from behind the wall
    }
    const double d = std::sqrt(d2);
    if (d <= 0.0) continue;
    double f = P.a_wall * exp_bounded((ra - d) * inv_b_wall) / d;
    if (P.wall_anisotropy) f *= anisotropy(P.lambda, -(e.x * wx + e.y * wy) / d);
    ax += f * wx, ay += f * wy;
  }
  if (min_wall_dist2) *min_wall_dist2 = min_d2;

  // Noise ξ (ASSUMPTION, docs/simulation.md): a uniformly random direction with magnitude
  // noise·u, u ∈ [0, 1), drawn afresh each step from hash(seed, id, step); zero mean. The direction
  // is a point of the unit disc by rejection from the square (no trigonometry in the hot loop).
  if (P.noise > 0.0) {
    // = hash_key(seed, kNoiseStream, id, step), with the per-run prefix precomputed.
    std::uint64_t h = mix64(mix64(noise_key_ ^ static_cast<std::uint64_t>(now.id[a])) ^ static_cast<std::uint64_t>(step));
    const double u = to_unit(h);
    double nx, ny, r2;
    do {
      h = mix64(h);
      nx = 2.0 * to_unit(h) - 1.0;
      h = mix64(h);
      ny = 2.0 * to_unit(h) - 1.0;
      r2 = nx * nx + ny * ny;
    } while (r2 > 1.0 || r2 < 1e-12);
    const double m = P.noise * u / std::sqrt(r2);
    ax += m * nx, ay += m * ny;
  }
  return {ax, ay};
}

bool SocialForceModel::blocked(Vec2 p, Vec2 q, int& segment) const {
  const double eps = config_.wall_clearance_m;
  for (int s : walls_->near(p)) {
    const Segment& w = walls_->segment(s);
    if (segments_intersect(p, q, w)) return segment = s, true;
    const double t = closest_param(w, q);
    const double dx = q.x - (w.a.x + t * (w.b.x - w.a.x)), dy = q.y - (w.a.y + t * (w.b.y - w.a.y));
    const double d2 = dx * dx + dy * dy;
    if (d2 < eps * eps) {
      // Moves that do not reduce the clearance below what p had are allowed (sliding along it).
      const double tp = closest_param(w, p);
      const double px = p.x - (w.a.x + tp * (w.b.x - w.a.x)), py = p.y - (w.a.y + tp * (w.b.y - w.a.y));
      if (std::sqrt(d2) < std::sqrt(px * px + py * py) - 1e-9) return segment = s, true;
    }
  }
  return false;
}

void SocialForceModel::compute_forces(const AgentState& now, long step) {
  const int n = static_cast<int>(now.size());
  acceleration_.resize(n);
  wall_dist2_.resize(n);
  tbb::parallel_for(tbb::blocked_range<int>(0, n, 64), [&](const tbb::blocked_range<int>& r) {
    for (int a = r.begin(); a < r.end(); ++a) acceleration_[a] = acceleration(now, a, step, &wall_dist2_[a]);
  });
}

void SocialForceModel::move(const AgentState& now, AgentUpdate next) const {
  const int n = static_cast<int>(now.size());
  tbb::parallel_for(tbb::blocked_range<int>(0, n, 64), [&](const tbb::blocked_range<int>& r) {
    for (int a = r.begin(); a < r.end(); ++a) move_agent(now, a, next);
  });
}

void SocialForceModel::move_agent(const AgentState& now, int a, AgentUpdate next) const {
  const SocialForceParams& P = params_[now.type[a]];
  const double dt = config_.dt_s;
  const double min_wall_d2 = wall_dist2_[a];
  const Vec2 acc = acceleration_[a];
  // Semi-implicit Euler: v(t+Δt) = v + a·Δt (capped at vmax_factor·v0), x(t+Δt) = x + v(t+Δt)·Δt.
  Vec2 v{now.velocity[a].x + acc.x * dt, now.velocity[a].y + acc.y * dt};
  const double vmax = P.vmax_factor * now.v0[a];
  const double speed2 = v.x * v.x + v.y * v.y;
  if (speed2 > vmax * vmax) v = (vmax / std::sqrt(speed2)) * v;
  const Vec2 p = now.position[a];
  Vec2 q{p.x + v.x * dt, p.y + v.y * dt};
  // Hard constraint (spec §3): the step p→q may not cross a wall nor end closer than the clearance.
  // Only checked when some wall is nearer than the step length plus clearance.
  const double reach = std::sqrt(speed2 > vmax * vmax ? vmax * vmax : speed2) * dt + config_.wall_clearance_m;
  int s = -1;
  if (min_wall_d2 <= reach * reach && blocked(p, q, s)) {
    // Slide: drop the displacement component towards the blocking wall (normal from its nearest
    // point to p; at a vertex that is the radial direction, so agents slide round door posts).
    const Segment& w = walls_->segment(s);
    const double t = closest_param(w, p);
    Vec2 n{p.x - (w.a.x + t * (w.b.x - w.a.x)), p.y - (w.a.y + t * (w.b.y - w.a.y))};
    const double ln = norm(n);
    Vec2 disp = q - p;
    if (ln > 0.0) {
      n = (1.0 / ln) * n;
      const double dn = dot(disp, n);
      if (dn < 0.0) disp = disp - dn * n;
    }
    int s2 = -1;
    q = p + disp;
    if (blocked(p, q, s2)) {
      q = p + 0.5 * disp;
      if (blocked(p, q, s2)) q = p;
    }
    v = (1.0 / dt) * (q - p);
  }
  next.position[a] = q;
  next.velocity[a] = v;
}

}  // namespace pedroute
