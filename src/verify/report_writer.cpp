#include "verify/report_writer.hpp"

#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "common/files.hpp"
#include "study/report.hpp"

namespace pedroute::verify {

namespace {

using nlohmann::json;

json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }


std::string interval(const Check& c) {
  if (c.lo == c.hi) return fmt::format("= {:g}", c.lo);
  if (!std::isfinite(c.lo)) return fmt::format("≤ {:g}", c.hi);
  if (!std::isfinite(c.hi)) return fmt::format("≥ {:g}", c.lo);
  return fmt::format("{:g} – {:g}", c.lo, c.hi);
}

json to_json(const TestResult& r) {
  json checks = json::array();
  for (const Check& c : r.checks)
    checks.push_back({{"what", c.what}, {"value", number_or_null(c.value)}, {"lo", number_or_null(c.lo)},
                      {"hi", number_or_null(c.hi)}, {"unit", c.unit}, {"pass", c.pass}});
  return {{"id", r.id},           {"guideline", r.guideline}, {"title", r.title},   {"layout", r.layout},
          {"criterion", r.criterion}, {"checks", checks},     {"notes", r.notes},   {"verdict", to_string(r.verdict)},
          {"reason", r.reason},   {"figures", r.figures},     {"scenarios", r.scenarios}};
}

}  // namespace

void write_verification_report(const VerifyOptions& options, const VerifySummary& summary) {
  json tests = json::array();
  for (const TestResult& r : summary.results) tests.push_back(to_json(r));
  const std::string model = options.model ? options.model_file.string() : std::string("defaults");
  const json root = {{"mode", options.quick ? "quick" : "full"},
                     {"model", model},
                     {"navigation", options.dynamic_potential ? "dynamic potential" : "as each test sets it"},
                     {"passed", summary.passed},
                     {"failed", summary.failed},
                     {"not_applicable", summary.not_applicable},
                     {"seconds", summary.seconds},
                     {"tests", tests}};
  write_file_atomically(options.out / "results.json", root.dump(2) + "\n");

  Report report("pedroute verification (RiMEA, IMO MSC.1/Circ.1533)");
  report.paragraph(fmt::format("Mode: **{}**. {} passed, {} failed, {} not applicable; {:.0f} s wall time. Every scenario "
                               "is in `scenarios/` and reruns with `pedroute simulate scenarios/<name>.json --seed N`.",
                               options.quick ? "quick" : "full", summary.passed, summary.failed, summary.not_applicable,
                               summary.seconds));
  report.paragraph(options.model ? fmt::format("Model: the \"model\" section of `{}` (parameters, radii and time step; "
                                               "every test keeps its own population). Its settings are in each scenario.",
                                               options.model_file.string())
                                 : std::string("Model: the defaults (the viswalk preset, docs/simulation.md)."));
  if (options.dynamic_potential)
    report.paragraph("Navigation: every scenario walks by the dynamic potential (`--dynamic-potential`), whatever its "
                     "test sets.");
  std::vector<std::vector<std::string>> rows;
  for (const TestResult& r : summary.results)
    rows.push_back({r.id, r.guideline, r.title, to_string(r.verdict)});
  report.table({"test", "source", "title", "verdict"}, rows);
  for (const TestResult& r : summary.results) {
    report.heading(fmt::format("{}: {} — {}", r.id, r.title, to_string(r.verdict)));
    report.paragraph("Source: " + r.guideline + ".");
    if (r.verdict == Verdict::NotApplicable) {
      report.paragraph("Not applicable: " + r.reason);
      continue;
    }
    report.paragraph("Layout: " + r.layout);
    report.paragraph("Criterion: " + r.criterion);
    std::vector<std::vector<std::string>> checks;
    for (const Check& c : r.checks)
      checks.push_back({c.what, std::isfinite(c.value) ? fmt::format("{:.4g}", c.value) : "n/a",
                        interval(c) + (c.unit.empty() ? "" : " " + c.unit), c.pass ? "pass" : "FAIL"});
    report.table({"check", "measured", "criterion", "result"}, checks);
    for (const std::string& n : r.notes) report.paragraph(n);
    for (const std::string& f : r.figures) report.figure(f, r.id + ", " + r.title + " (" + f + ")");
    std::string files;
    for (const std::string& s : r.scenarios) files += (files.empty() ? "`" : ", `") + s + "`";
    // A test that runs the model alone (rimea-16's ring) has no scenario to list; its layout says so.
    if (!files.empty()) report.paragraph("Scenarios: " + files + ".");
  }
  write_file_atomically(options.out / "report.md", report.markdown());
  write_file_atomically(options.out / "report.html", report.html(options.out));
}

}  // namespace pedroute::verify
