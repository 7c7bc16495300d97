// Subcommand groups of the `helix` CLI. Each group lives in its own file and
// registers itself on the root app; main.cpp only wires them together.
#pragma once

#include <CLI/CLI.hpp>

namespace helix::cli {

// Every subcommand reports failures by throwing CliError; main prints
// "helix: <message>" on stderr and exits with a non-zero status.
struct CliError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

void add_kinematics_command(CLI::App& app);  // kinematics_command.cpp
void add_topics_command(CLI::App& app);      // topics_command.cpp
void add_dds_command(CLI::App& app);         // dds_command.cpp
void add_model_command(CLI::App& app);       // model_command.cpp
void add_library_command(CLI::App& app);     // library_command.cpp
// `helix library fetch | request` (over DDS), added to the library subcommand.
void add_library_remote_commands(CLI::App& library);  // library_remote_command.cpp
// `helix library crosscheck` (IPOPT against the augmented Lagrangian).
void add_library_crosscheck_command(CLI::App& library);  // crosscheck_command.cpp
// `helix library quantization` (the compatibilized plan against the continuous problem).
void add_library_quantization_command(CLI::App& library);  // quantization_command.cpp
void add_plan_command(CLI::App& app);                      // plan_command.cpp
void add_controller_command(CLI::App& app);                // controller_command.cpp
void add_estimator_command(CLI::App& app);                 // estimator_command.cpp
void add_report_command(CLI::App& app);                    // report_command.cpp
void add_control_command(CLI::App& app);                   // control_command.cpp
void add_launch_command(CLI::App& app);                    // launch_command.cpp
void add_record_command(CLI::App& app);                    // record_command.cpp

}  // namespace helix::cli
