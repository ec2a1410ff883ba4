// libFuzzer target for the scenario parser and validator (docs/robustness.md). Every input must end
// as a Scenario or as a ScenarioError naming the file and a JSON pointer — what `pedroute validate`
// turns into exit 0 or exit 2. Any other exception, a crash, a sanitizer report or a leak is a bug;
// so is a valid scenario whose --expand output does not parse back to the same JSON. Mutation: half
// of it on the JSON tree (json_mutator.hpp, so that numbers and polygons vary within valid files),
// half on the bytes (so that the syntax is broken too).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "json_mutator.hpp"
#include "scenario/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::string expanded;
  try {
    expanded = pedroute::scenario_to_json(pedroute::parse_scenario(text, "fuzz.json"));
  } catch (const pedroute::ScenarioError& e) {
    if (e.file() != "fuzz.json" || e.pointer().empty() || e.pointer()[0] != '/') {
      std::fprintf(stderr, "error without file or pointer: %s\n", e.what());
      std::abort();
    }
    return 0;
  }
  // The round trip `pedroute validate --expand` promises (docs/scenario-format.md).
  try {
    if (pedroute::scenario_to_json(pedroute::parse_scenario(expanded, "expanded.json")) != expanded) {
      std::fprintf(stderr, "--expand output does not parse back to itself:\n%s\n", expanded.c_str());
      std::abort();
    }
  } catch (const pedroute::ScenarioError& e) {
    std::fprintf(stderr, "--expand output is rejected: %s\n%s\n", e.what(), expanded.c_str());
    std::abort();
  }
  return 0;
}

extern "C" std::size_t LLVMFuzzerCustomMutator(std::uint8_t* data, std::size_t size, std::size_t max_size,
                                               unsigned seed) {
  return pedroute::fuzz::mutate(data, size, max_size, seed, 2);
}

extern "C" std::size_t LLVMFuzzerCustomCrossOver(const std::uint8_t* a, std::size_t a_size, const std::uint8_t* b,
                                                 std::size_t b_size, std::uint8_t* out, std::size_t max_out,
                                                 unsigned seed) {
  return pedroute::fuzz::cross_over(a, a_size, b, b_size, out, max_out, seed);
}
