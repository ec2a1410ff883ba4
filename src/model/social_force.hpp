// model: the operational model. Social Force (Helbing & Molnár 1995, Phys. Rev. E 51, 4282;
// Johansson, Helbing & Shukla 2007, Adv. Complex Syst. 10, 271) combined as the reference tool does
// (spec §3): driving term + isotropic circular repulsion (with our stepping space: a body reaches further
// toward a neighbour the faster it walks at it, docs/simulation.md) + forward elliptical-II ("mean") term +
// exponential wall repulsion (one per local minimum of the wall distance) + zero-mean noise, with a
// hard constraint that no centre ever crosses a wall. The update is parallel and deterministic: every agent reads step t and writes step t+1, and
// the noise is a counter-based hash of (seed, pedestrian id, step).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "geometry/geometry.hpp"
#include "model/model_config.hpp"
#include "model/neighbours.hpp"
#include "model/pair_forces.hpp"
#include "model/parameters.hpp"
#include "geometry/wall_index.hpp"

namespace pedroute {

// The state of all agents at one step (flat arrays, same length).
struct AgentState {
  std::span<const int> id;          // stable pedestrian id (noise counter)
  std::span<const Vec2> position;
  std::span<const Vec2> velocity;
  std::span<const Vec2> desired;    // desired direction e (from the distance field), |e| = 1; shorter
                                    // while a pedestrian holds its place (pre-movement)
  std::span<const double> v0;
  std::span<const double> radius;
  std::span<const int> type;        // index into the model's parameter table
  std::size_t size() const { return id.size(); }
};

struct AgentUpdate {
  std::span<Vec2> position;
  std::span<Vec2> velocity;
};

// The walls as the model reads them: bucketed so that a point's bucket lists every wall within the
// wall force's range or one step's reach (plus clearance) of it. walls: obstacle edges, oriented
// with the walkable side on the right of a → b (as wall_segments emits them; the wall force ignores
// an edge seen from its left); box: the walkable bounding box. Depends on the scenario only (types
// and time step, not the seed), so it is built once per scenario and shared read-only.
WallIndex model_wall_index(std::vector<Segment> walls, Box box, std::span<const SocialForceParams> params,
                           const ModelConfig& config);

// The step in three stages, each a tbb::parallel_for over the agents on flat arrays (run it inside a
// task_arena to bound threads): neighbours (the k nearest per agent), forces (the acceleration of
// each agent from its neighbours, the walls and noise) and move (semi-implicit Euler under the hard
// wall constraint). Every agent reads step t and writes only its own entries, so the result is
// bit-identical for any thread count.
class SocialForceModel {
 public:
  // params: one set per pedestrian type; walls: model_wall_index() of the same params and config
  // (seed aside), which must outlive the model; box: the walkable bounding box.
  SocialForceModel(std::vector<SocialForceParams> params, const WallIndex& walls, Box box, ModelConfig config);

  // Advances every agent one step: find_neighbours, compute_forces, move. `next` must not alias `now`.
  void step(const AgentState& now, long step, AgentUpdate next) {
    find_neighbours(now);
    compute_forces(now, step);
    move(now, next);
  }

  // Stage 1: each agent's k nearest neighbours within its type's search radius.
  void find_neighbours(const AgentState& now);
  // Stage 2: each agent's acceleration from the neighbours found for `now`.
  void compute_forces(const AgentState& now, long step);
  // Stage 3: velocities and positions after the step, from the accelerations computed for `now`.
  void move(const AgentState& now, AgentUpdate next) const;

  // Acceleration of agent a (for tests; after find_neighbours(now)): driving term, pedestrians,
  // walls, noise. min_wall_dist2: the squared distance to the nearest wall within the index's pad.
  Vec2 acceleration(const AgentState& now, int a, long step, double* min_wall_dist2 = nullptr) const;

  const WallIndex& walls() const { return *walls_; }
  const ModelConfig& config() const { return config_; }

 private:
  void move_agent(const AgentState& now, int a, AgentUpdate next) const;
  bool blocked(Vec2 p, Vec2 q, int& segment) const;
  std::vector<SocialForceParams> params_;
  ModelConfig config_;
  const WallIndex* walls_;
  NeighbourGrid grid_;
  int max_k_ = 8;
  // Per pedestrian id: last step's k-th neighbour distance; plus the agent's own move and the largest
  // move of any agent since (max_move_) it is a search hint (never changes the result, see
  // NeighbourGrid::nearest).
  std::vector<double> hint_;
  double max_move_ = 0.0;
  std::uint64_t noise_key_ = 0;  // mix64(mix64(seed) ^ noise stream): the constant part of the noise hash
  // The stages' results per agent (index as in AgentState): neighbours of agent a at
  // [a·max_k_, a·max_k_ + neighbour_count_[a]); acceleration and squared nearest-wall distance.
  std::vector<Neighbour> neighbours_;
  std::vector<int> neighbour_count_;
  std::vector<Vec2> acceleration_;
  std::vector<double> wall_dist2_;
};

inline constexpr int kMaxNeighbours = 32;

}  // namespace pedroute
