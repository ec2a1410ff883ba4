// sim: the pedestrians present in a run, as flat arrays (one entry per agent, hot loops read them
// in order). The only place that adds, withdraws, removes and reorders agents, so the arrays can
// never fall out of step.
#pragma once

#include <cstdint>
#include <vector>

#include "geometry/geometry.hpp"

namespace pedroute {

struct Agent {
  int id = 0;           // stable pedestrian id (index into RunResult::pedestrians)
  int type = 0;         // index into the type table
  int destination = 0;  // area index of the final destination
  int target = 0;       // area index of the current target (an intermediate area or the destination)
  int leg = 0;          // index of the target in the pedestrian's plan
  Vec2 position, velocity, desired;
  double v0 = 0.0, radius = 0.0;
};

struct AgentStore {
  std::vector<int> id, type, destination, target, leg;
  std::vector<Vec2> position, velocity, desired;
  std::vector<double> v0, radius;

  std::size_t size() const { return id.size(); }
  bool empty() const { return id.empty(); }

  void add(const Agent& a);
  // Keeps the first n agents (withdraws the rest, newest first).
  void truncate(std::size_t n);
  // Removes the agents with removed[a] != 0, keeping the order of the others.
  void remove(const std::vector<std::uint8_t>& removed);
  // Reorders: agent k becomes the former agent order[k] (order is a permutation).
  void permute(const std::vector<int>& order);

 private:
  // Applies f to every per-agent array: the one list of them.
  template <class F>
  void for_each_array(F&& f) {
    f(id), f(type), f(destination), f(target), f(leg);
    f(position), f(velocity), f(desired), f(v0), f(radius);
  }
};

}  // namespace pedroute
