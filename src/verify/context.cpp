#include "verify/context.hpp"

#include "common/files.hpp"

namespace pedroute::verify {

namespace {

ModelSettings default_model() {
  ModelSettings m;
  m.types = builtin_pedestrian_types(m.params);
  return m;
}

}  // namespace

TestContext::TestContext(VerifyOptions options)
    : options_(std::move(options)), model_(options_.model ? *options_.model : default_model()) {
  create_output_directory(options_.out / "scenarios");
  create_output_directory(options_.out / "figures");
}

World TestContext::scenario(const std::string& name, const Scenario& scenario, std::vector<std::string>& scenarios) const {
  const std::string relative = "scenarios/" + name + ".json";
  const std::filesystem::path path = options_.out / relative;
  Scenario written = scenario;
  if (options_.model) apply_model(*options_.model, written);
  if (options_.dynamic_potential) written.dynamic_potential.enabled = true;
  write_file_atomically(path, scenario_to_json(written));
  scenarios.push_back(relative);
  return build_world(load_scenario(path));
}

RunResult TestContext::run(const World& world, std::uint64_t seed, FrameSink* sink) const {
  RunOptions o;
  o.seed = seed;
  o.threads = options_.threads;
  o.trajectories = sink;
  return simulate(world, o);
}

std::filesystem::path TestContext::figure_path(const std::string& file) const { return options_.out / "figures" / file; }

}  // namespace pedroute::verify
