#include "verify.hpp"

#include <atomic>
#include <string>

#include "common/threads.hpp"
#include "interruptible.hpp"
#include "json.hpp"
#include "output_dir.hpp"
#include "scenario/scenario.hpp"
#include "verify/runner.hpp"

namespace pedroute::python {

namespace py = pybind11;

py::dict verify(const py::object& out, bool quick, const py::object& model, int threads, bool dynamic_potential) {
  if (threads < 0) throw py::value_error("verify: threads must be >= 0 (0: all cores)");
  verify::VerifyOptions options;
  options.quick = quick;
  options.dynamic_potential = dynamic_potential;
  options.threads = thread_count(threads);
  if (py::isinstance<py::dict>(model)) {  // parsed before anything runs or is written
    options.model = parse_model_section(json_dumps(model), "<dict>");
    options.model_file = "<dict>";
  } else if (!model.is_none()) {
    const std::string path = py::str(model).cast<std::string>();
    options.model = load_model_section(path);
    options.model_file = path;
  }
  const OutputDir dir(out, "verify");
  options.out = dir.path();
  verify::VerifySummary summary;
  run_interruptibly<verify::VerifyInterrupted>([&](const std::atomic<bool>& stop) {
    verify::VerifyOptions o = options;
    o.stop = &stop;
    summary = verify::run_verification(o);
  });
  py::dict result;
  result["results"] = json_file(dir.path() / "results.json");
  result["passed"] = summary.passed;
  result["failed"] = summary.failed;
  result["not_applicable"] = summary.not_applicable;
  result["out"] = dir.returned();
  return result;
}

}  // namespace pedroute::python
