// `pedroute verify --quick` end to end: every guideline test is listed with a verdict, every
// pass/fail verdict follows from its measured values and bounds, the exit status follows from the
// verdicts, no test fails but the known one, every scenario written re-validates with `pedroute validate`, and report.html embeds every
// figure, and one thread gives the same results as two. Bad arguments exit with status 2.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../support/cli.hpp"

namespace pedroute {
namespace {

using nlohmann::json;
using test_support::run_cli;

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(VerifyCli, BadArgumentsExitTwo) {
  EXPECT_EQ(run_cli("verify"), 2);                                 // --out is required
  EXPECT_EQ(run_cli("verify --out /tmp/x --threads -1"), 2);       // not a thread count
  EXPECT_EQ(run_cli("verify --out /tmp/x --no-such-option"), 2);
  // A bad --model file is read before anything is written: exit 2 and no output directory.
  const auto out = std::filesystem::temp_directory_path() / "pedroute_verify_bad_model";
  std::filesystem::remove_all(out);
  const auto model = std::filesystem::temp_directory_path() / "pedroute_verify_bad_model.json";
  std::ofstream(model) << R"({"model": {"parameters": {"tau_s": 0}}})";
  EXPECT_EQ(run_cli("verify --model " + model.string() + " --out " + out.string()), 2);
  EXPECT_EQ(run_cli("verify --model /nonexistent/model.json --out " + out.string()), 2);
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(VerifyCli, QuickRunReportsEveryTestConsistently) {
  const auto out = std::filesystem::temp_directory_path() / "pedroute_verify_quick";
  std::filesystem::remove_all(out);
  const int status = run_cli("verify --quick --threads 2 --out " + out.string());
  ASSERT_TRUE(status == 0 || status == 1) << status;
  const json results = json::parse(slurp(out / "results.json"));
  EXPECT_EQ(results["mode"], "quick");

  // Every numbered test of both guidelines (RiMEA 1–16, IMO 1–11) and the bottleneck band, once each.
  std::set<std::string> expected = {"bottleneck", "exit-widths"};
  for (int k = 1; k <= 16; ++k) expected.insert("rimea-" + std::to_string(k));
  for (int k = 1; k <= 11; ++k) expected.insert("imo-" + std::to_string(k));
  // No test fails: a model change that fails any guideline test must not land unnoticed. rimea-16, the
  // last to fail, passes since it runs 10 seeds (docs/verification.md, rimea-16).
  std::set<std::string> seen;
  int failed = 0, passed = 0;
  std::size_t figures = 0;
  for (const json& t : results["tests"]) {
    const std::string id = t["id"];
    EXPECT_TRUE(seen.insert(id).second) << "listed twice: " << id;
    const std::string verdict = t["verdict"];
    if (verdict == "not applicable") {
      // The stair tests run since the format has stairs (docs/simulation.md, "Stairs").
      EXPECT_FALSE(id == "rimea-2" || id == "rimea-3" || id == "rimea-13") << id << " is judged, not skipped";
      EXPECT_FALSE(t["reason"].get<std::string>().empty()) << id;
      EXPECT_TRUE(t["checks"].empty()) << id;
      continue;
    }
    ASSERT_TRUE(verdict == "pass" || verdict == "fail") << id << ": " << verdict;
    ASSERT_FALSE(t["checks"].empty()) << id;
    bool all = true;
    for (const json& c : t["checks"]) {
      const double lo = c["lo"].is_null() ? -INFINITY : c["lo"].get<double>();
      const double hi = c["hi"].is_null() ? INFINITY : c["hi"].get<double>();
      const bool holds = !c["value"].is_null() && c["value"].get<double>() >= lo && c["value"].get<double>() <= hi;
      EXPECT_EQ(c["pass"].get<bool>(), holds) << id << ": " << c["what"];
      all = all && holds;
    }
    EXPECT_EQ(verdict, all ? "pass" : "fail") << id;
    (all ? passed : failed) += 1;
    EXPECT_TRUE(all) << "fails: " << id;
    // rimea-4 judges the band at every set density (quick: 0.5, 1, 2, 3 P/m²), also where the measured
    // density scatters above the set one (3.07 for a set 3 once fell out of a bound on the measured value).
    if (id == "rimea-4") {
      int judged = 0;
      for (const json& c : t["checks"]) judged += c["what"].get<std::string>().starts_with("speed at ") ? 1 : 0;
      EXPECT_EQ(judged, 4);
    }
    // rimea-16 judges the band's bins by the walkers' own line densities; those spread round each ring's
    // N/L (0.27-2.07 P/m), so every bin from the free end to past the densest ring is judged.
    if (id == "rimea-16") {
      std::set<std::string> judged;
      for (const json& c : t["checks"]) judged.insert(c["what"].get<std::string>());
      for (const char* bin : {"0.0-0.2", "0.2-0.4", "0.4-0.6", "0.6-0.8", "0.8-1.0", "1.0-1.2", "1.2-1.4", "1.4-1.6", "1.6-1.8",
                              "1.8-2.0", "2.0-2.2", "2.2-2.4"})
        EXPECT_TRUE(judged.contains(fmt::format("median speed, line density {} P/m", bin))) << bin;
    }
    EXPECT_FALSE(t["figures"].empty()) << id;
    // Every test writes the scenarios it ran, except rimea-16's ring: the model alone in a periodic
    // corridor, which the scenario format cannot express (docs/verification.md).
    EXPECT_EQ(t["scenarios"].empty(), id == "rimea-16") << id;
    for (const json& f : t["figures"]) {
      EXPECT_TRUE(std::filesystem::exists(out / f.get<std::string>())) << f;
      ++figures;
    }
    for (const json& s : t["scenarios"])
      EXPECT_EQ(run_cli("validate " + (out / s.get<std::string>()).string()), 0) << s;
  }
  EXPECT_EQ(seen, expected);
  EXPECT_EQ(results["failed"].get<int>(), failed);
  EXPECT_EQ(results["passed"].get<int>(), passed);
  EXPECT_EQ(status, failed > 0 ? 1 : 0);

  // report.html is self-contained: one embedded PNG per figure reference, no links to figure files.
  const std::string html = slurp(out / "report.html");
  EXPECT_EQ(occurrences(html, "src=\"data:image/png;base64,"), figures);
  EXPECT_EQ(occurrences(html, "src=\"figures/"), 0u);
  const std::string md = slurp(out / "report.md");
  for (const json& t : results["tests"]) EXPECT_NE(md.find(t["id"].get<std::string>()), std::string::npos);

  EXPECT_EQ(results["model"], "defaults");

  // A run is a pure function of scenario and seed: one thread gives the same measured values, and so
  // does the default model given explicitly with --model (the viswalk preset, the default time step).
  const auto out1 = std::filesystem::temp_directory_path() / "pedroute_verify_quick_1thread";
  std::filesystem::remove_all(out1);
  const auto defaults = std::filesystem::temp_directory_path() / "pedroute_verify_default_model.json";
  std::ofstream(defaults) << R"({"model": {"preset": "viswalk", "time_step_s": 0.05}})";
  EXPECT_EQ(run_cli("verify --quick --threads 1 --model " + defaults.string() + " --out " + out1.string()), status);
  const json results1 = json::parse(slurp(out1 / "results.json"));
  EXPECT_EQ(results1["tests"], results["tests"]);
  EXPECT_EQ(results1["model"], defaults.string());
}

TEST(VerifyCli, ModelFileReachesEveryScenario) {
  // Every scenario the suite writes runs with the --model file's parameters and bodies.
  const auto out = std::filesystem::temp_directory_path() / "pedroute_verify_model_run";
  std::filesystem::remove_all(out);
  const auto model = std::filesystem::temp_directory_path() / "pedroute_verify_model_run.json";
  std::ofstream(model) << R"({"model": {"parameters": {"tau_s": 0.45},
                                      "types": [{"name": "weidmann", "radius": {"min": 0.19, "max": 0.24}}]}})";
  const int status = run_cli("verify --quick --model " + model.string() + " --out " + out.string());
  ASSERT_TRUE(status == 0 || status == 1) << status;
  const json results = json::parse(slurp(out / "results.json"));
  EXPECT_EQ(results["model"], model.string());
  EXPECT_NE(slurp(out / "report.md").find("Model: the \"model\" section of `" + model.string()), std::string::npos);
  int scenarios = 0, bodies = 0;
  for (const json& t : results["tests"])
    for (const json& file : t["scenarios"]) {
      const json sc = json::parse(slurp(out / file.get<std::string>()));
      EXPECT_EQ(sc["model"]["parameters"]["tau_s"], 0.45) << file;
      for (const json& type : sc["model"].value("types", json::array()))
        if (type["name"] == "weidmann" || type["name"].get<std::string>().rfind("fixed-", 0) == 0) {
          EXPECT_EQ(type["radius"]["min"], 0.19) << file << " " << type["name"];
          ++bodies;
        }
      ++scenarios;
    }
  EXPECT_GT(scenarios, 30);
  EXPECT_GT(bodies, 30);  // the Weidmann-speed populations and the fixed-speed walkers
}

}  // namespace
}  // namespace pedroute
