// The pedroute CLI: one file per sub-command (cmd_*.cpp), each adding itself to the app.
// Errors in user input are reported as "error: <file>: <json pointer>: <reason>" with exit status 2.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "scenario/scenario.hpp"

namespace pedroute::cli {

void add_version_command(CLI::App& app);
void add_validate_command(CLI::App& app);
void add_field_command(CLI::App& app);
void add_routes_command(CLI::App& app);
void add_simulate_command(CLI::App& app);
void add_calibrate_command(CLI::App& app);
void add_assign_command(CLI::App& app);
void add_study_command(CLI::App& app);
void add_verify_command(CLI::App& app);
void add_view_command(CLI::App& app);


// One player page of run directories, side by side (cmd_view.cpp; also `simulate --view`); prints sizes.
void write_run_view(const std::vector<std::filesystem::path>& run_dirs, const std::filesystem::path& out, double fps,
                    const Scenario* scenario, const std::string& title);

}  // namespace pedroute::cli
