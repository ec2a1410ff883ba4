// pedroute.Simulation: a run stepped from Python (control loops). It owns the World and the frame
// recorder the C++ Simulation reads and writes, so result() is the RunResult simulate() returns.
#pragma once

#include <pybind11/pybind11.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "run_result.hpp"
#include "scenario/scenario.hpp"
#include "sim/simulation.hpp"

namespace pedroute::python {

class SimulationPy {
 public:
  SimulationPy(const Scenario& scenario, std::uint64_t seed, bool dynamic_potential, int threads, double fps);
  // Up to n time steps (fewer if the run ends); whether anyone is still walking or still to come.
  bool step(long n);
  double time() const;
  // The present pedestrians as arrays: id, group, x, y, vx, vy, route, target, v0, radius.
  py::dict agents() const;
  std::vector<std::string> target_names() const;  // by target index (agents()['target'])
  int add_agent(double x, double y, const py::object& group, std::optional<int> route, double v0, double radius);
  void set_route(int id, int route);
  const RunResultPy& result();  // ends the run; the same object on every call

 private:
  Simulation& running();  // the C++ simulation; RuntimeError once result() has ended it

  std::uint64_t seed_;
  double dt_s_;
  std::vector<std::string> groups_;  // demand group names, for add_agent(group="name")
  std::unique_ptr<World> world_;
  std::unique_ptr<FrameRecorder> recorder_;
  std::unique_ptr<Simulation> sim_;
  std::optional<RunResultPy> result_;
};

}  // namespace pedroute::python
