// Failures a user can cause end with "error: <path>: <reason>" and exit status 2, and leave nothing
// half-written: a directory or a missing file as the scenario, an output directory that cannot be
// created, and a disk that fills up while outputs are written (injected with a preloaded library,
// tests/support/full_disk_preload.cpp, so that it needs no root and no special file system).
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "../support/cli.hpp"

namespace pedroute {
namespace {

namespace fs = std::filesystem;
using test_support::CliOutput;
using test_support::run_cli_output;

const std::string kCorridor = std::string(PEDROUTE_SOURCE_DIR) + "/scenarios/corridor.json";

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / (name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string content(const fs::path& p) {
  std::ostringstream s;
  s << std::ifstream(p, std::ios::binary).rdbuf();
  return s.str();
}

// Every regular file below dir, by path relative to dir.
std::map<std::string, std::string> files_below(const fs::path& dir) {
  std::map<std::string, std::string> out;
  if (!fs::exists(dir)) return out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out[fs::relative(e.path(), dir).string()] = content(e.path());
  return out;
}

TEST(CliErrors, DirectoryAsScenario) {
  const fs::path dir = fresh_dir("pedroute-dir-scenario");
  const CliOutput r = run_cli_output("validate '" + dir.string() + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(contains(r.err, "error: " + dir.string() + ": /: cannot read the file: is a directory")) << r.err;
  EXPECT_FALSE(contains(r.err, "JSON")) << r.err;
  fs::remove_all(dir);
}

TEST(CliErrors, MissingScenario) {
  const CliOutput r = run_cli_output("simulate /nonexistent/pedroute/s.json --out /tmp/pedroute-never-written");
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(contains(r.err, "/nonexistent/pedroute/s.json: /: cannot read the file: no such file")) << r.err;
  EXPECT_FALSE(fs::exists("/tmp/pedroute-never-written"));
}

TEST(CliErrors, OutputDirectoryThatCannotBeCreated) {
  // A path below a regular file cannot be a directory, whoever runs the test (root ignores modes).
  const fs::path dir = fresh_dir("pedroute-out-under-file");
  std::ofstream(dir / "file") << "x";
  for (const std::string& command : {"simulate " + kCorridor, "routes " + kCorridor,
                                     "field " + kCorridor + " --target end"}) {
    SCOPED_TRACE(command);
    const CliOutput r = run_cli_output(command + " --out '" + (dir / "file" / "out").string() + "'");
    EXPECT_EQ(r.status, 2);
    EXPECT_TRUE(contains(r.err, "error: " + (dir / "file" / "out").string() + ": cannot create the output directory"))
        << r.err;
    EXPECT_FALSE(contains(r.err, "filesystem error")) << r.err;
  }
  EXPECT_EQ(files_below(dir).size(), 1u);  // only the file we made
  fs::remove_all(dir);
}

// A disk that fills after 0 bytes, 5 %, half and all but one byte of a simulate run's outputs: exit 2 with the
// file and "No space left on device"; every file left is complete (byte-identical to the same run on
// a disk with room: a run is a pure function of scenario and seed) and no temporary file remains.
TEST(CliErrors, FullDiskLeavesOnlyCompleteFiles) {
  const fs::path dir = fresh_dir("pedroute-full-disk");
  const std::string args = "simulate " + kCorridor + " --seed 4 --density-times 5 --out ";
  ASSERT_EQ(run_cli_output(args + "'" + (dir / "room").string() + "'").status, 0);
  const std::map<std::string, std::string> complete = files_below(dir / "room");
  ASSERT_GE(complete.size(), 6u);
  long total = 0;
  for (const auto& [name, bytes] : complete) total += static_cast<long>(bytes.size());
  for (const long budget : {0L, total / 20, total / 2, total - 1}) {
    SCOPED_TRACE(budget);
    const fs::path out = dir / ("full-" + std::to_string(budget));
    const CliOutput r = run_cli_output(args + "'" + out.string() + "'",
                                       "ASAN_OPTIONS=verify_asan_link_order=0 LD_PRELOAD='" PEDROUTE_FULL_DISK_LIB
                                       "' PEDROUTE_TEST_FULL_DIR='" + out.string() + "' PEDROUTE_TEST_FULL_AFTER=" +
                                           std::to_string(budget));
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_TRUE(contains(r.err, "error: " + out.string() + "/")) << r.err;
    EXPECT_TRUE(contains(r.err, "No space left on device") || contains(r.err, "disk") ||
                contains(r.err, "error while writing"))
        << r.err;
    const std::map<std::string, std::string> left = files_below(out);
    EXPECT_LT(left.size(), complete.size());
    for (const auto& [name, bytes] : left) {
      ASSERT_TRUE(complete.count(name)) << "unexpected file " << name;
      EXPECT_EQ(bytes, complete.at(name)) << name << " is incomplete";
    }
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace pedroute
