// pedroute.study(): the study runner (study/study.hpp, `pedroute study`) called as it is, its results
// read back from the files it writes, so the binding follows whatever columns the runner produces.
#pragma once

#include <pybind11/pybind11.h>

#include <cstdint>

#include "scenario/scenario.hpp"

namespace pedroute::python {

// Runs the study of `config` (None: the default columns; a path to a study configuration file; or its
// dict) into `out` (a temporary directory, removed afterwards, when None) with the GIL
// released; Ctrl-C stops it after the runs in flight (KeyboardInterrupt; with `out` given, a call
// after that resumes the finished stages, as `pedroute study` does). Returns {'table1': table1.json,
// 'runs': {column: {runs.csv field: array}}, 'assignment': {start: assignment_<start>.json}, 'out'}.
pybind11::dict study(const Scenario& scenario, int replications, std::uint64_t seed, const pybind11::object& out,
                     int threads, int assignment_replications, const pybind11::object& config);

}  // namespace pedroute::python
