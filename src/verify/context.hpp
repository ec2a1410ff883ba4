// verify: what every test needs from the runner — the options (quick or full, threads), the
// output directory, writing its scenario files (which are then read back, so that a test runs
// exactly what `pedroute simulate DIR/scenarios/<name>.json` reruns) and running seeds.
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "scenario/model_override.hpp"
#include "scenario/scenario.hpp"
#include "sim/simulation.hpp"

namespace pedroute::verify {

struct VerifyOptions {
  bool quick = false;
  int threads = 1;
  std::filesystem::path out;
  // --model: the model the tests run with (scenario/model_override.hpp: its time step, parameters and
  // per-type radii and parameters); nullopt: the defaults. The tests' populations (free speeds) are their own.
  std::optional<ModelSettings> model;
  std::filesystem::path model_file;  // where `model` came from, for the report
  // --dynamic-potential: every test's scenario walks by the dynamic potential (what the tests give if
  // it were the navigation of groups without routes).
  bool dynamic_potential = false;
  // Set from outside (Python's Ctrl-C): the run stops before the next test, no report written.
  const std::atomic<bool>* stop = nullptr;
};

class TestContext {
 public:
  explicit TestContext(VerifyOptions options);
  bool quick() const { return options_.quick; }
  // The model every test runs with: --model's, or the defaults (with the built-in types).
  const ModelSettings& model() const { return model_; }
  int seeds(int quick_count, int full_count) const { return quick() ? quick_count : full_count; }

  // Writes DIR/scenarios/<name>.json, parses it back (full validation) and builds its world.
  // Returns the world and records the relative path in `scenarios`.
  World scenario(const std::string& name, const Scenario& scenario, std::vector<std::string>& scenarios) const;
  RunResult run(const World& world, std::uint64_t seed, FrameSink* sink = nullptr) const;
  std::filesystem::path figure_path(const std::string& file) const;  // DIR/figures/<file>
  static std::string figure_ref(const std::string& file) { return "figures/" + file; }

 private:
  VerifyOptions options_;
  ModelSettings model_;
};

}  // namespace pedroute::verify
