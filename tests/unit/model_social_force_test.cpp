// model/: the Social Force terms, the wall index, the counter-based random numbers and the step
// against independent references (direct formulas, brute force, analytic relaxation).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "model/neighbours.hpp"
#include "model/random.hpp"
#include "model/social_force.hpp"
#include "geometry/wall_index.hpp"

namespace pedroute {
namespace {

TEST(SocialForceTerms, AnisotropyLimits) {
  EXPECT_DOUBLE_EQ(anisotropy(0.176, 1.0), 1.0);     // straight ahead: full weight
  EXPECT_DOUBLE_EQ(anisotropy(0.176, -1.0), 0.176);  // behind: λ
  EXPECT_DOUBLE_EQ(anisotropy(0.2, 0.0), 0.6);       // beside: (1 + λ)/2
}

TEST(SocialForceTerms, CircularIsExponentialInGap) {
  const Vec2 f = circular_force(2.72, 1.0 / 0.2, separation({0.6, 0.0}), 0.45);
  EXPECT_NEAR(f.x, 2.72 * std::exp((0.45 - 0.6) / 0.2), 1e-12);
  EXPECT_DOUBLE_EQ(f.y, 0.0);
  // Doubling the gap by B multiplies by e^-1.
  const Vec2 g = circular_force(2.72, 1.0 / 0.2, separation({0.8, 0.0}), 0.45);
  EXPECT_NEAR(g.x / f.x, std::exp(-1.0), 1e-12);
}

TEST(SocialForceTerms, CircularIsGradientOfPotential) {
  // f = −∇_d V with V = A·B·exp((R − |d|)/B): compare with a central finite difference.
  const double A = 2.72, B = 0.2, R = 0.45;
  const Vec2 d{0.5, -0.3};
  auto V = [&](Vec2 x) { return A * B * std::exp((R - norm(x)) / B); };
  const double h = 1e-6;
  const Vec2 f = circular_force(A, 1.0 / B, separation(d), R);
  EXPECT_NEAR(f.x, -(V({d.x + h, d.y}) - V({d.x - h, d.y})) / (2 * h), 1e-6);
  EXPECT_NEAR(f.y, -(V({d.x, d.y + h}) - V({d.x, d.y - h})) / (2 * h), 1e-6);
}

// Semi-minor axis b of elliptical II (Johansson et al. 2007, eq. 4), written out independently:
// 2b = √((|d| + |d − y|)² − |y|²).
double elliptical2_b(Vec2 d, Vec2 y) {
  const double sum = norm(d) + norm(d - y);
  return 0.5 * std::sqrt(std::max(sum * sum - dot(y, y), 0.0));
}

TEST(SocialForceTerms, EllipticalIIReducesToCircularWhenNoRelativeVelocity) {
  // y = 0: 2b = 2|d|, so b = |d| and f = A·exp(−|d|/B)·d/|d|.
  const Vec2 d{1.2, -0.5};
  const Vec2 f = elliptical2_force(0.4, 1.0 / 2.8, separation(d), {0.0, 0.0});
  const double ld = norm(d);
  EXPECT_NEAR(elliptical2_b(d, {0, 0}), ld, 1e-12);
  EXPECT_NEAR(f.x, 0.4 * std::exp(-ld / 2.8) * d.x / ld, 1e-12);
  EXPECT_NEAR(f.y, 0.4 * std::exp(-ld / 2.8) * d.y / ld, 1e-12);
}

TEST(SocialForceTerms, EllipticalIIIsGradientOfPotential) {
  // f = −∇_d V with V = A·B·exp(−b/B): compare with a central finite difference.
  const double A = 0.4, B = 2.8;
  const Vec2 d{1.5, 0.7}, y{-2.0, 0.3};
  auto V = [&](Vec2 x) { return A * B * std::exp(-elliptical2_b(x, y) / B); };
  const double h = 1e-6;
  const double fx = -(V({d.x + h, d.y}) - V({d.x - h, d.y})) / (2 * h);
  const double fy = -(V({d.x, d.y + h}) - V({d.x, d.y - h})) / (2 * h);
  const Vec2 f = elliptical2_force(A, 1.0 / B, separation(d), y);
  EXPECT_NEAR(f.x, fx, 1e-6);
  EXPECT_NEAR(f.y, fy, 1e-6);
}

TEST(SocialForceTerms, EllipticalIIStrongerForApproachingNeighbour) {
  // β 3 m ahead and 0.5 m to the side, coming towards α at 1.3 m/s vs standing still: the
  // approaching one pushes harder, away from β (−y) and back (−x).
  const Vec2 d{-3.0, -0.5};
  const Vec2 approaching = elliptical2_force(0.4, 1.0 / 2.8, separation(d), {-1.3 * 3.0, 0.0});
  const Vec2 standing = elliptical2_force(0.4, 1.0 / 2.8, separation(d), {0.0, 0.0});
  EXPECT_GT(norm(approaching), 2.0 * norm(standing));
  EXPECT_LT(approaching.y, 0.0);
  EXPECT_LT(standing.x, 0.0);
  // Exactly head-on the lateral direction is undefined; the force stays finite.
  const Vec2 head_on = elliptical2_force(0.4, 1.0 / 2.8, separation({-3.0, 0.0}), {-3.9, 0.0});
  EXPECT_TRUE(std::isfinite(head_on.x) && std::isfinite(head_on.y));
}

TEST(WallIndex, ClearanceMatchesBruteForce) {
  std::vector<Segment> walls{{{0, 0}, {10, 0}}, {{10, 0}, {10, 5}}, {{3, 2}, {4, 3}}, {{6, 4}, {6.5, 1}}};
  WallIndex index(walls, {{-1, -1}, {11, 6}}, 1.0, 2.0);
  std::mt19937_64 gen(3);
  std::uniform_real_distribution<double> ux(-0.5, 10.5), uy(-0.5, 5.5);
  for (int k = 0; k < 2000; ++k) {
    const Vec2 p{ux(gen), uy(gen)};
    double best = 2.0;
    for (const Segment& s : walls) best = std::min(best, norm(closest_point(s, p) - p));
    EXPECT_NEAR(index.clearance(p), best, 1e-12);
  }
  EXPECT_EQ(index.next(0), 1);
  EXPECT_EQ(index.prev(1), 0);
  EXPECT_EQ(index.next(2), -1);
}

TEST(Random, CounterBasedUniformIsUniform) {
  // Mean and variance of 1e5 hashed draws match U[0,1) (1/2, 1/12) to ~4 standard errors.
  double sum = 0.0, sum2 = 0.0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double u = to_unit(hash_key(42, 1, static_cast<std::uint64_t>(i), 17));
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u, sum2 += u * u;
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  EXPECT_NEAR(mean, 0.5, 4 * std::sqrt(1.0 / 12.0 / n));
  EXPECT_NEAR(var, 1.0 / 12.0, 0.002);
}

// Stepping space (docs/simulation.md): c·max(0, v_α·(x_β − x_α)/|d|), α's own speed toward β only; the
// function takes c·v_α.
TEST(SocialForceTerms, SteppingSpaceIsTheWalkersOwnSpeedTowardTheOther) {
  const Separation ahead = separation({-0.6, 0.0});  // β 0.6 m ahead of α in +x (d = x_α − x_β)
  const auto c_v = [](double c, Vec2 v) { return Vec2{c * v.x, c * v.y}; };
  EXPECT_NEAR(stepping_space(c_v(0.15, {1.2, 0.0}), ahead), 0.18, 1e-15);  // walking at β: 0.15 s × 1.2 m/s
  EXPECT_NEAR(stepping_space(c_v(0.15, {1.2, 0.5}), ahead), 0.18, 1e-15);  // a sideways component adds nothing
  EXPECT_DOUBLE_EQ(stepping_space(c_v(0.15, {0.0, 0.7}), ahead), 0.0);     // walking past β
  EXPECT_DOUBLE_EQ(stepping_space(c_v(0.15, {-1.0, 0.0}), ahead), 0.0);    // walking away from β
  EXPECT_DOUBLE_EQ(stepping_space(c_v(0.0, {1.2, 0.0}), ahead), 0.0);      // rigid discs
  // At 45° to the line of centres only the component toward β counts: |v|·cos 45°.
  EXPECT_NEAR(stepping_space(c_v(0.2, {1.0, 1.0}), separation({-1.0, -1.0})), 0.2 * std::sqrt(2.0), 1e-12);
  // In the circular term it acts as a larger radius sum: the push from β ahead grows by exp(c·v/B).
  const double r = 0.45, c = 0.15, v = 1.0;
  const Vec2 rigid = circular_force(2.72, 1.0 / 0.2, ahead, r);
  const Vec2 walking = circular_force(2.72, 1.0 / 0.2, ahead, r + stepping_space(c_v(c, {v, 0.0}), ahead));
  EXPECT_NEAR(walking.x / rigid.x, std::exp(c * v / 0.2), 1e-12);
}

// In a lane of half-width W along the desired direction: full claim straight ahead, (1 − (h/W)²) of it for
// β at lateral distance h from α's walking line, none from h = W on; the lateral distance is measured from
// the desired direction, not the velocity.
TEST(SocialForceTerms, SteppingSpaceInALaneFadesWithTheLateralDistance) {
  const auto c_v = [](double c, Vec2 v) { return Vec2{c * v.x, c * v.y}; };
  const Vec2 e{1.0, 0.0};
  const double W = 0.2;
  const Separation ahead = separation({-0.6, 0.0});
  EXPECT_NEAR(stepping_space_in_lane(c_v(0.6, {1.0, 0.0}), e, 1.0 / W, ahead), 0.6, 1e-15);
  // β 0.1 m to the side, 0.6 m ahead: the claim toward β (0.6·cos θ) times 1 − (0.1/0.2)² = 0.75.
  const Separation side = separation({-0.6, -0.1});
  EXPECT_NEAR(stepping_space_in_lane(c_v(0.6, {1.0, 0.0}), e, 1.0 / W, side),
              0.75 * stepping_space(c_v(0.6, {1.0, 0.0}), side), 1e-15);
  EXPECT_NEAR(stepping_space(c_v(0.6, {1.0, 0.0}), side), 0.6 * 0.6 / std::hypot(0.6, 0.1), 1e-15);
  // In the next lane (h ≥ W) nothing is claimed, on either side.
  EXPECT_DOUBLE_EQ(stepping_space_in_lane(c_v(0.6, {1.0, 0.0}), e, 1.0 / W, separation({-0.4, 0.25})), 0.0);
  EXPECT_DOUBLE_EQ(stepping_space_in_lane(c_v(0.6, {1.0, 0.0}), e, 1.0 / W, separation({-0.4, -0.2})), 0.0);
  // The lane follows e: walking obliquely (v at 45°) toward β straight ahead along e keeps β in the lane.
  EXPECT_NEAR(stepping_space_in_lane(c_v(0.6, {1.0, 1.0}), e, 1.0 / W, ahead), 0.6, 1e-15);
  // An ever wider lane is the claim without one.
  EXPECT_NEAR(stepping_space_in_lane(c_v(0.6, {1.0, 0.0}), e, 1e-9, side), stepping_space(c_v(0.6, {1.0, 0.0}), side),
              1e-12);
}

// Single agent in free space, no noise: relaxes to v0·e with time constant τ (analytic).
TEST(SocialForceModel, FreeAgentRelaxesWithTau) {
  SocialForceParams p;
  p.noise = 0.0;
  ModelConfig c;
  c.dt_s = 0.01;
  const Box box{{-50, -50}, {50, 50}};
  const WallIndex walls = model_wall_index({}, box, {{p}}, c);
  SocialForceModel model({p}, walls, box, c);
  std::vector<int> id{0}, type{0};
  std::vector<Vec2> pos{{0, 0}}, vel{{0, 0}}, des{{1, 0}}, pos2(1), vel2(1);
  std::vector<double> v0{1.3}, rad{0.2};
  for (int s = 0; s < 40; ++s) {  // 0.4 s = τ
    model.step({id, pos, vel, des, v0, rad, type}, s, {pos2, vel2});
    std::swap(pos, pos2), std::swap(vel, vel2);
  }
  // Explicit Euler on dv/dt = (v0 − v)/τ: v_n = v0·(1 − (1 − Δt/τ)^n) → ≈ v0·(1 − e^-1).
  EXPECT_NEAR(vel[0].x, 1.3 * (1.0 - std::pow(1.0 - 0.01 / 0.4, 40)), 1e-12);
  EXPECT_NEAR(vel[0].x, 1.3 * (1.0 - std::exp(-1.0)), 0.01);
  EXPECT_DOUBLE_EQ(vel[0].y, 0.0);
}

// The step's acceleration is the driving term (v0·e − v)/τ plus the tested pair terms weighted by
// w(φ), the elliptical one only for a neighbour in front (spec §3): one neighbour, no walls, no noise.
TEST(SocialForceModel, AccelerationIsDrivingPlusTheTestedPairTerms) {
  for (double lane : {0.0, 0.5}) {  // the stepping space without a lane, and in one 0.5 m either side
    SocialForceParams p;
    p.noise = 0.0;
    p.stepping_space_lane_m = lane;
    const ModelConfig c;
    const Box box{{-10, -10}, {10, 10}};
    const WallIndex walls = model_wall_index({}, box, {{p}}, c);
    SocialForceModel model({p}, walls, box, c);
    std::vector<int> id{0, 1}, type{0, 0};
    std::vector<Vec2> pos{{0, 0}, {0.8, 0.3}}, vel{{1.0, 0.1}, {-0.5, 0.2}}, des{{1, 0}, {0.6, 0.8}};  // 1 is in front of 0, 0 behind 1
    std::vector<double> v0{1.3, 1.1}, rad{0.22, 0.25};
    const AgentState state{id, pos, vel, des, v0, rad, type};
    model.find_neighbours(state);
    for (int a : {0, 1}) {
      const int b = 1 - a;
      const Separation s = separation(pos[a] - pos[b]);
      const double cos_phi = -dot(des[a], s.d) * s.inv_dist;
      const double w = anisotropy(p.lambda, cos_phi);
      Vec2 expected = (1.0 / p.tau_s) * (v0[a] * des[a] - vel[a]);
      // Stepping space: α's radius toward β grows by c times α's own speed toward β, in a lane by
      // 1 − (h/W)², h the distance of β from α's line along its desired direction (written out here).
      const double toward = std::max(dot(vel[a], pos[b] - pos[a]) / norm(pos[b] - pos[a]), 0.0);
      const Vec2 rel = pos[b] - pos[a];
      const double h = std::abs(des[a].x * rel.y - des[a].y * rel.x);
      const double in_lane = lane > 0.0 ? std::max(1.0 - (h / lane) * (h / lane), 0.0) : 1.0;
      expected = expected + circular_force(p.a_iso * w, 1.0 / p.b_iso, s, rad[a] + rad[b] + p.stepping_space_s * toward * in_lane);
      if (cos_phi > 0.0) expected = expected + elliptical2_force(p.a_mean * w, 1.0 / p.b_mean, s, p.vd_s * (vel[b] - vel[a]));
      const Vec2 acc = model.acceleration(state, a, 0);
      EXPECT_NEAR(acc.x, expected.x, 1e-12) << "agent " << a << ", lane " << lane;
      EXPECT_NEAR(acc.y, expected.y, 1e-12) << "agent " << a << ", lane " << lane;
    }
  }
}

// With neighbours 0 (a valid setting: nobody reacts to anybody) the acceleration is the driving term
// alone, however close the others stand, step after step. Found by the run fuzzer: the neighbour
// search then read a distance from before an empty list (a segmentation fault, `simulate` too).
TEST(SocialForceModel, NoNeighboursMeansOnlyTheDrivingTerm) {
  SocialForceParams p;
  p.noise = 0.0;
  p.neighbours = 0;
  const ModelConfig c;
  const Box box{{-10, -10}, {10, 10}};
  const WallIndex walls = model_wall_index({}, box, {{p}}, c);
  SocialForceModel model({p}, walls, box, c);
  std::vector<int> id{0, 1, 2}, type{0, 0, 0};
  std::vector<Vec2> pos{{0, 0}, {0.3, 0}, {0, 0.3}}, vel{{1.0, 0.1}, {-0.5, 0.2}, {0, 0}}, des{{1, 0}, {-1, 0}, {0, 1}};
  std::vector<Vec2> pos2(3), vel2(3);
  const std::vector<double> v0{1.3, 1.1, 1.2}, rad{0.22, 0.25, 0.2};
  for (long step = 0; step < 3; ++step) {
    const AgentState state{id, pos, vel, des, v0, rad, type};
    model.find_neighbours(state);
    for (int a = 0; a < 3; ++a) {
      const Vec2 expected = (1.0 / p.tau_s) * (v0[a] * des[a] - vel[a]);
      const Vec2 acc = model.acceleration(state, a, step);
      EXPECT_DOUBLE_EQ(acc.x, expected.x) << "agent " << a << ", step " << step;
      EXPECT_DOUBLE_EQ(acc.y, expected.y) << "agent " << a << ", step " << step;
    }
    model.step(state, step, {pos2, vel2});
    std::swap(pos, pos2), std::swap(vel, vel2);
  }
}

// An agent driven straight into a wall at full force never crosses it and keeps the clearance.
TEST(SocialForceModel, HardWallConstraintHoldsUnderPush) {
  SocialForceParams p;
  p.a_wall = 0.0;  // no repulsion at all: only the constraint stops it
  p.vmax_factor = 3.0;
  ModelConfig c;
  const Box box{{-60, -60}, {60, 60}};
  const WallIndex walls = model_wall_index({{{5, -60}, {5, 60}}}, box, {{p}}, c);
  SocialForceModel model({p}, walls, box, c);
  std::vector<int> id{0}, type{0};
  std::vector<Vec2> pos{{4.0, 0}}, vel{{0, 0}}, des{{0.8, 0.6}}, pos2(1), vel2(1);
  std::vector<double> v0{2.5}, rad{0.2};
  for (int s = 0; s < 200; ++s) {
    model.step({id, pos, vel, des, v0, rad, type}, s, {pos2, vel2});
    ASSERT_LE(pos2[0].x, 5.0 - c.wall_clearance_m + 1e-9) << "step " << s;
    std::swap(pos, pos2), std::swap(vel, vel2);
  }
  EXPECT_GT(pos[0].y, 2.0);  // it slid along the wall instead of sticking
}

}  // namespace
}  // namespace pedroute
