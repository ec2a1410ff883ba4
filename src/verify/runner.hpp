// verify: runs every guideline test in a fixed order (progress on a terminal) and writes
// DIR/results.json, DIR/report.md and DIR/report.html beside DIR/scenarios/ and DIR/figures/.
#pragma once

#include <stdexcept>
#include <vector>

#include "verify/context.hpp"
#include "verify/verdict.hpp"

namespace pedroute::verify {

struct VerifySummary {
  std::vector<TestResult> results;
  int passed = 0, failed = 0, not_applicable = 0;
  double seconds = 0.0;  // wall time of the whole run
};

// Thrown by run_verification when options.stop was set; the report is not written.
struct VerifyInterrupted : std::runtime_error {
  VerifyInterrupted() : std::runtime_error("verification interrupted") {}
};

VerifySummary run_verification(const VerifyOptions& options);

}  // namespace pedroute::verify
