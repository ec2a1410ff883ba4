// The output directory of a long call (study, verify): the caller's `out`, or, when it is None, a
// temporary directory that is removed when the call ends, however it ends.
#pragma once

#include <pybind11/pybind11.h>

#include <filesystem>
#include <string>

namespace pedroute::python {

class OutputDir {
 public:
  // `name`: the subdirectory of the temporary directory the call writes (its name shows in messages).
  OutputDir(const pybind11::object& out, const std::string& name) : temporary_(out.is_none()) {
    namespace py = pybind11;
    path_ = temporary_ ? std::filesystem::path(py::module_::import("tempfile").attr("mkdtemp")().cast<std::string>()) / name
                       : std::filesystem::path(py::str(out).cast<std::string>());
  }
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;
  ~OutputDir() {
    if (!temporary_) return;
    try {  // with the GIL held, as every binding runs; a failed removal must not end the interpreter
      pybind11::module_::import("shutil").attr("rmtree")(path_.parent_path().string(), true);
    } catch (...) {
    }
  }
  const std::filesystem::path& path() const { return path_; }
  bool temporary() const { return temporary_; }
  // What the call returns as 'out': the directory, or None when it was temporary.
  pybind11::object returned() const {
    return temporary_ ? pybind11::object(pybind11::none()) : pybind11::object(pybind11::str(path_.string()));
  }

 private:
  bool temporary_;
  std::filesystem::path path_;
};

}  // namespace pedroute::python
