// JSON between the C++ side (text, files) and Python objects, through Python's own json module.
#pragma once

#include <pybind11/pybind11.h>

#include <filesystem>
#include <string>

#include "common/files.hpp"

namespace pedroute::python {

inline pybind11::object json_loads(const std::string& text) {
  return pybind11::module_::import("json").attr("loads")(text);
}
inline std::string json_dumps(const pybind11::object& o) {
  return pybind11::module_::import("json").attr("dumps")(o).cast<std::string>();
}
inline pybind11::object json_file(const std::filesystem::path& path) { return json_loads(read_file(path)); }

}  // namespace pedroute::python
