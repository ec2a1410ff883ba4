#include <cstdio>
#include <exception>
#include <filesystem>

#include <fmt/format.h>

#include "commands.hpp"
#include "distributed/ranks.hpp"
#include "common/files.hpp"
#include "scenario/scenario.hpp"
#include "sim/placement_error.hpp"
#include "study/study.hpp"

int main(int argc, char** argv) {
  // Under mpirun: every rank runs the command, replications are split between them, and only rank 0
  // prints (the others' output would repeat it) and writes (apps/pedroute/rank_output.hpp).
  const pedroute::MpiSession mpi(argc, argv);
  const pedroute::Ranks ranks = pedroute::world_ranks();
  if (!ranks.root()) {
    if (!std::freopen("/dev/null", "w", stdout) || !std::freopen("/dev/null", "w", stderr)) return 1;
  }
  CLI::App app{"pedroute: pedestrian microsimulation with travel-time route assignment"};
  app.require_subcommand(1);
  pedroute::cli::add_version_command(app);
  pedroute::cli::add_validate_command(app);
  pedroute::cli::add_field_command(app);
  pedroute::cli::add_routes_command(app);
  pedroute::cli::add_simulate_command(app);
  pedroute::cli::add_calibrate_command(app);
  pedroute::cli::add_assign_command(app);
  pedroute::cli::add_study_command(app);
  pedroute::cli::add_verify_command(app);
  pedroute::cli::add_view_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  } catch (const pedroute::ScenarioError& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return 2;
  } catch (const pedroute::FileError& e) {  // a path the user gave: missing, a directory, unwritable, full
    fmt::print(stderr, "error: {}\n", e.what());
    return 2;
  } catch (const pedroute::StudyInterrupted& e) {  // Ctrl-C: the conventional status of SIGINT
    fmt::print(stderr, "interrupted: {}\n", e.what());
    return 130;
  } catch (const std::filesystem::filesystem_error& e) {  // the same, from a file operation not wrapped above
    fmt::print(stderr, "error: {}: {}\n", e.path1().string(), e.code().message());
    return 2;
  } catch (const pedroute::PlacementError& e) {  // a command that knows its file reports a ScenarioError
    fmt::print(stderr, "error: /demand/{}/count: {}\n", e.group(), e.what());
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    // Bad input fails on every rank alike (above); anything else may have hit one rank only,
    // and the others would wait for it forever.
    if (ranks.size > 1) {
      std::fflush(stderr);
      pedroute::MpiSession::abort(1);
    }
    return 1;
  }
  return 0;
}
