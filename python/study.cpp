#include "study.hpp"

#include <pybind11/numpy.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "common/csv.hpp"
#include "common/files.hpp"
#include "interruptible.hpp"
#include "json.hpp"
#include "output_dir.hpp"
#include "study/study.hpp"

namespace pedroute::python {
namespace {

namespace py = pybind11;
namespace fs = std::filesystem;

bool is_integer(const std::string& text) {
  std::size_t used = 0;
  try {
    (void)std::stoll(text, &used);
  } catch (const std::exception&) {
    return false;
  }
  return used == text.size();
}

// runs.csv as {column: {field: array}}: integer arrays where every cell is an integer, floats otherwise.
py::dict runs_by_column(const fs::path& path) {
  std::stringstream in(read_file(path));
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = csv_cells(line);
  std::map<std::string, std::vector<std::vector<std::string>>> columns;  // column → rows
  std::vector<std::string> order;
  while (std::getline(in, line)) {
    std::vector<std::string> row = csv_cells(line);
    if (row.size() != header.size()) throw std::runtime_error(path.string() + ": a row has the wrong number of cells");
    if (!columns.contains(row[0])) order.push_back(row[0]);
    columns[row[0]].push_back(std::move(row));
  }
  py::dict out;
  for (const std::string& name : order) {
    const auto& rows = columns[name];
    py::dict fields;
    for (std::size_t f = 1; f < header.size(); ++f) {
      const bool integers = std::all_of(rows.begin(), rows.end(), [&](const auto& r) { return is_integer(r[f]); });
      if (integers) {
        py::array_t<std::int64_t> a(static_cast<py::ssize_t>(rows.size()));
        for (std::size_t k = 0; k < rows.size(); ++k) a.mutable_at(k) = std::stoll(rows[k][f]);
        fields[py::str(header[f])] = a;
      } else {
        py::array_t<double> a(static_cast<py::ssize_t>(rows.size()));
        for (std::size_t k = 0; k < rows.size(); ++k) a.mutable_at(k) = std::stod(rows[k][f]);
        fields[py::str(header[f])] = a;
      }
    }
    out[py::str(name)] = fields;
  }
  return out;
}

StudyConfig study_config(const py::object& config, const Scenario& scenario) {
  if (config.is_none()) return default_study_config(scenario);
  if (py::isinstance<py::dict>(config))
    return parse_study_config(json_dumps(config), "<dict>");
  return load_study_config(py::str(config).cast<std::string>());
}


}  // namespace

py::dict study(const Scenario& scenario, int replications, std::uint64_t seed, const py::object& out, int threads,
               int assignment_replications, const py::object& config) {
  if (replications < 1) throw py::value_error("study: replications must be >= 1");
  const StudyConfig columns = study_config(config, scenario);
  const OutputDir dir(out, "study");
  // resume as `pedroute study`: a call after Ctrl-C resumes the finished stages.
  const StudyOptions options{.out = dir.path(), .runs = replications, .threads = threads, .seed = seed,
                             .assignment_replications = assignment_replications, .resume = !dir.temporary(),
                             .stop = nullptr};
  run_interruptibly<StudyInterrupted>([&](const std::atomic<bool>& stop) {
    StudyOptions o = options;
    o.stop = &stop;
    run_study(scenario, columns, o);
  });
  py::dict result;
  result["table1"] = json_file(dir.path() / "table1.json");
  result["runs"] = runs_by_column(dir.path() / "runs.csv");
  std::vector<std::string> starts;  // assignment_<start>.json
  for (const auto& entry : fs::directory_iterator(dir.path())) {
    const std::string name = entry.path().filename().string();
    if (name.starts_with("assignment_") && name.ends_with(".json")) starts.push_back(name.substr(11, name.size() - 16));
  }
  std::sort(starts.begin(), starts.end());
  py::dict assignment;
  for (const std::string& start : starts) assignment[py::str(start)] = json_file(dir.path() / ("assignment_" + start + ".json"));
  result["assignment"] = assignment;
  result["out"] = dir.returned();
  return result;
}

}  // namespace pedroute::python
