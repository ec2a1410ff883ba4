// Ctrl-C during `pedroute study`: exit status 130, no output directory, a partial directory that
// holds only the cache of finished stages (no output file, no temporary file), and a rerun of the
// same command that resumes from the cache and writes the same Table 1 as a study never interrupted.
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

extern char** environ;

namespace pedroute {
namespace {

namespace fs = std::filesystem;

pid_t start_study(const fs::path& out) {
  const std::string scenario = std::string(PEDROUTE_SOURCE_DIR) + "/scenarios/figure1-obstacle.json";
  const std::string out_text = out.string();
  // The paper's configuration: two assignment starts, both cached before the interrupt.
  const std::string config = std::string(PEDROUTE_SOURCE_DIR) + "/cases/roca2014/study.json";
  const char* argv[] = {PEDROUTE_CLI, "study", scenario.c_str(), "--config", config.c_str(), "--runs", "20", "--replications", "1",
                        "--threads", "2", "--out", out_text.c_str(), nullptr};
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, PEDROUTE_CLI, &actions, nullptr, const_cast<char**>(argv), environ);
  posix_spawn_file_actions_destroy(&actions);
  return rc == 0 ? pid : -1;
}

int wait_status(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string content(const fs::path& p) {
  std::ostringstream s;
  s << std::ifstream(p).rdbuf();
  return s.str();
}

TEST(StudyInterrupt, CtrlCLeavesOnlyTheCacheAndTheRerunResumes) {
  const fs::path dir = fs::temp_directory_path() / ("pedroute-interrupt-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path out = dir / "study", partial = dir / "study.partial";

  const pid_t pid = start_study(out);
  ASSERT_GT(pid, 0);
  // Interrupt once the first stage (the assignment) is cached, while the Table 1 runs go on.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(5);
  auto cached_assignments = [&] {
    return fs::exists(partial / "cache" / "assignment_equal.json") &&
           fs::exists(partial / "cache" / "assignment_shortest-97.json");
  };
  while (!cached_assignments() && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_EQ(kill(pid, SIGINT), 0);
  ASSERT_EQ(wait_status(pid), 130);

  EXPECT_FALSE(fs::exists(out));
  int cached = 0;
  for (const auto& e : fs::recursive_directory_iterator(partial)) {
    const fs::path rel = fs::relative(e.path(), partial);
    EXPECT_EQ(*rel.begin(), "cache") << rel;  // nothing but the cache
    EXPECT_EQ(rel.string().find(".tmp-"), std::string::npos) << rel;
    cached += e.path().extension() == ".json";
  }
  EXPECT_GE(cached, 2);  // both assignments

  ASSERT_EQ(wait_status(start_study(out)), 0);  // resumes
  EXPECT_FALSE(fs::exists(partial));
  const pid_t fresh = start_study(dir / "fresh");
  ASSERT_EQ(wait_status(fresh), 0);
  EXPECT_EQ(content(out / "table1.json"), content(dir / "fresh" / "table1.json"));
  EXPECT_FALSE(content(out / "table1.json").empty());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace pedroute
