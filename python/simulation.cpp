#include "simulation.hpp"

#include <pybind11/numpy.h>

#include <algorithm>
#include <utility>

#include "sim/world.hpp"

namespace pedroute::python {

SimulationPy::SimulationPy(const Scenario& scenario, std::uint64_t seed, bool dynamic_potential, int threads, double fps)
    : seed_(seed), dt_s_(scenario.model.time_step_s) {
  for (const DemandGroup& d : scenario.demand) groups_.push_back(d.name);
  recorder_ = std::make_unique<FrameRecorder>(fps > 0.0 ? fps : scenario.output.fps, dt_s_, py::none(), 0);
  py::gil_scoped_release release;
  world_ = std::make_unique<World>(build_world(scenario));
  RunOptions options;
  options.seed = seed;
  options.threads = threads;
  options.dynamic_potential = dynamic_potential;
  options.trajectories = recorder_.get();
  sim_ = std::make_unique<Simulation>(*world_, std::move(options));
}

Simulation& SimulationPy::running() {
  if (!sim_) throw std::logic_error("the simulation has ended: result() was called");
  return *sim_;
}

bool SimulationPy::step(long n) {
  Simulation& sim = running();
  py::gil_scoped_release release;  // the recorder takes it back every output frame (signals)
  for (long k = 0; k < n; ++k)
    if (!sim.step()) break;
  return sim.running();
}

double SimulationPy::time() const { return sim_ ? sim_->time_s() : result_->summary["end_time_s"].cast<double>(); }

py::dict SimulationPy::agents() const {
  if (!sim_) throw std::logic_error("the simulation has ended: result() was called");
  const AgentsView a = sim_->agents();
  const std::span<const int> target = sim_->targets();
  const std::vector<PedestrianRecord>& records = sim_->pedestrians();
  const auto n = static_cast<py::ssize_t>(a.size());
  py::array_t<std::int64_t> id(n), group(n), route(n), tgt(n);
  py::array_t<double> x(n), y(n), vx(n), vy(n), v0(n), radius(n);
  for (py::ssize_t k = 0; k < n; ++k) {
    const auto i = static_cast<std::size_t>(k);
    const PedestrianRecord& rec = records[static_cast<std::size_t>(a.id[i])];
    id.mutable_at(k) = a.id[i], group.mutable_at(k) = rec.group, route.mutable_at(k) = rec.route;
    tgt.mutable_at(k) = target[i];
    x.mutable_at(k) = a.position[i].x, y.mutable_at(k) = a.position[i].y;
    vx.mutable_at(k) = a.velocity[i].x, vy.mutable_at(k) = a.velocity[i].y;
    v0.mutable_at(k) = a.v0[i], radius.mutable_at(k) = a.radius[i];
  }
  py::dict d;
  d["id"] = id, d["group"] = group, d["x"] = x, d["y"] = y, d["vx"] = vx, d["vy"] = vy;
  d["route"] = route, d["target"] = tgt, d["v0"] = v0, d["radius"] = radius;
  return d;
}

std::vector<std::string> SimulationPy::target_names() const {
  std::vector<std::string> names;
  for (const std::vector<int>& areas : world_->target_areas) {
    std::string name;
    for (int a : areas) name += (name.empty() ? "" : "|") + world_->input.geometry.areas[static_cast<std::size_t>(a)].name;
    names.push_back(name);
  }
  return names;
}

int SimulationPy::add_agent(double x, double y, const py::object& group, std::optional<int> route, double v0,
                            double radius) {
  AddedAgent added{.position = {x, y}, .group = 0, .route = route, .v0 = v0, .radius = radius};
  if (py::isinstance<py::str>(group)) {
    const auto name = group.cast<std::string>();
    const auto found = std::find(groups_.begin(), groups_.end(), name);
    if (found == groups_.end()) throw std::invalid_argument("add_agent: no demand group named '" + name + "'");
    added.group = static_cast<int>(found - groups_.begin());
  } else {
    added.group = group.cast<int>();
  }
  return running().add_agent(added);
}

void SimulationPy::set_route(int id, int route) { running().set_route(id, route); }

const RunResultPy& SimulationPy::result() {
  if (!result_) {
    RunResult r;
    std::string wkt;
    {
      py::gil_scoped_release release;
      r = running().finish();
      wkt = world_->walkable_wkt;
    }
    result_.emplace(r, *recorder_, seed_, std::move(wkt), dt_s_, world_->input.geometry.areas);
    sim_.reset();
  }
  return *result_;
}

}  // namespace pedroute::python
