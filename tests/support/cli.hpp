// Test support: run the pedroute CLI (PEDROUTE_CLI, defined by tests/CMakeLists.txt) with arguments
// and return its exit status (−1 if it did not exit normally); run_cli_output also keeps stdout and stderr.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

namespace pedroute::test_support {

inline int run_cli(const std::string& args) {
  const int status = std::system((std::string(PEDROUTE_CLI) + " " + args + " >/dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

struct CliOutput {
  int status = -1;
  std::string err;
  std::string out;
};

inline std::string read_and_remove(const std::filesystem::path& file) {
  std::ostringstream text;
  text << std::ifstream(file).rdbuf();
  std::filesystem::remove(file);
  return text.str();
}

// `env` is prepended to the command line ("NAME=value ..."); stdout and stderr are kept.
inline CliOutput run_cli_output(const std::string& args, const std::string& env = "") {
  const std::filesystem::path base =
      std::filesystem::temp_directory_path() / ("pedroute-cli-" + std::to_string(::getpid()));
  const std::string out_file = base.string() + ".out", err_file = base.string() + ".err";
  const int status = std::system((env + " " + std::string(PEDROUTE_CLI) + " " + args + " >'" + out_file + "' 2>'" +
                                  err_file + "'").c_str());
  CliOutput out;
  out.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  out.err = read_and_remove(err_file);
  out.out = read_and_remove(out_file);
  return out;
}

}  // namespace pedroute::test_support
