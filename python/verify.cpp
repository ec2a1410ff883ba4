#include "verify.hpp"

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <string>
#include <thread>

#include "common/files.hpp"
#include "interruptible.hpp"
#include "scenario/scenario.hpp"
#include "verify/runner.hpp"

namespace pedroute::python {

namespace py = pybind11;
namespace fs = std::filesystem;

py::dict verify(const py::object& out, bool quick, const py::object& model, int threads) {
  if (threads < 0) throw py::value_error("verify: threads must be >= 0 (0: all cores)");
  verify::VerifyOptions options;
  options.quick = quick;
  options.threads = threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (py::isinstance<py::dict>(model)) {  // parsed before anything runs or is written
    options.model = parse_model_section(py::module_::import("json").attr("dumps")(model).cast<std::string>(), "<dict>");
    options.model_file = "<dict>";
  } else if (!model.is_none()) {
    const std::string path = py::str(model).cast<std::string>();
    options.model = load_model_section(path);
    options.model_file = path;
  }
  const bool temporary = out.is_none();
  const fs::path dir = temporary ? fs::path(py::module_::import("tempfile").attr("mkdtemp")().cast<std::string>()) / "verify"
                                 : fs::path(py::str(out).cast<std::string>());
  options.out = dir;
  auto remove_temporary = [&] {
    if (temporary) py::module_::import("shutil").attr("rmtree")(dir.parent_path().string(), true);
  };
  py::dict result;
  try {
    verify::VerifySummary summary;
    run_interruptibly<verify::VerifyInterrupted>([&](const std::atomic<bool>& stop) {
      verify::VerifyOptions o = options;
      o.stop = &stop;
      summary = verify::run_verification(o);
    });
    result["results"] = py::module_::import("json").attr("loads")(read_file(dir / "results.json"));
    result["passed"] = summary.passed;
    result["failed"] = summary.failed;
    result["not_applicable"] = summary.not_applicable;
    result["out"] = temporary ? py::none() : py::object(py::str(dir.string()));
  } catch (...) {
    remove_temporary();
    throw;
  }
  remove_temporary();
  return result;
}

}  // namespace pedroute::python
