// `helix launch SYSTEM.yaml`: runs a system of processes and jobs (docs/launch.md,
// services/launch). Exits with the launch's status: the last job's, 1 on a failure, 128 + signal
// when stopped by SIGINT or SIGTERM.
#include <cstdlib>
#include <iostream>

#include "commands.hpp"
#include "launcher.hpp"

namespace helix::cli {

namespace {

struct LaunchCommandOptions {
  launch::LaunchOptions launch;
  std::vector<std::string> vars;
};

void run_launch(LaunchCommandOptions& o) {
  for (const std::string& v : o.vars) {
    const auto eq = v.find('=');
    if (eq == std::string::npos || eq == 0) throw CliError("--var " + v + ": expected NAME=VALUE");
    o.launch.vars[v.substr(0, eq)] = v.substr(eq + 1);
  }
  if (o.launch.timeout < 0.0) throw CliError("--timeout must be >= 0 s");
  int status = 0;
  try {
    status = launch::launch(o.launch);
  } catch (const launch::LaunchError& e) {
    throw CliError(std::string("launch: ") + e.what());
  }
  std::cout.flush();
  if (status != 0) std::exit(status);
}

}  // namespace

void add_launch_command(CLI::App& app) {
  auto o = std::make_shared<LaunchCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "launch", "Start a system of processes, wait until they are healthy, run its jobs, stop all");
  cmd->add_option("system", o->launch.system_path, "System file (YAML, docs/launch.md)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--run-dir", o->launch.run_dir,
                  "Run folder: logs/NAME.log per process (default: helix-runs/NAME-UTC)");
  cmd->add_option("--domain", o->launch.domain,
                  "DDS domain id for every process (default: the file's, $HELIX_DOMAIN_ID, 0)");
  cmd->add_option("--qos-file", o->launch.qos_file, "Fast DDS XML QoS profiles, for every process");
  cmd->add_option("--security", o->launch.security_dir,
                  "DDS-Security folder for every process (default: $HELIX_SECURITY_DIR, none)");
  cmd->add_option("--timeout", o->launch.timeout, "Seconds for the whole launch (0: none)");
  cmd->add_option("--var", o->vars, "NAME=VALUE: sets a variable of the file's vars")
      ->allow_extra_args(false);
  cmd->add_option("--log-lines", o->launch.log_lines, "Lines of a failed process's log shown");
  cmd->callback([o] { run_launch(*o); });
}

}  // namespace helix::cli
