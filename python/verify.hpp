// pedroute.verify(): the verification suite of `pedroute verify` (verify/runner.hpp) called as it is,
// its results read back from the results.json it writes.
#pragma once

#include <pybind11/pybind11.h>

namespace pedroute::python {

// Runs every test (quick: CI's fewer seeds and densities) into `out` (a temporary directory, removed
// afterwards, when None) with the GIL released; Ctrl-C stops it before the next test
// (KeyboardInterrupt, no report). model: None (the defaults), a scenario or model file's path, or
// its dict; only its "model" section is read, before anything runs (ScenarioError with pointer).
// Returns {'results': results.json as a dict, 'passed', 'failed', 'not_applicable', 'out'}; a failed
// test is a result, not an exception.
pybind11::dict verify(const pybind11::object& out, bool quick, const pybind11::object& model, int threads,
                      bool dynamic_potential);

}  // namespace pedroute::python
