// `helix launch SYSTEM.yaml` (docs/launch.md): starts a system file's processes in dependency
// order, each in its own process group with its log in RUN_DIR/logs/NAME.log, waits for each to
// be ready (a heartbeat on helix/health from that very process, or just started), runs the jobs
// one after the other (their output also on the console), and stops and reaps everything when
// the last job ends, something fails or SIGINT/SIGTERM arrives. libcore/launch decides; this
// file carries the decisions out.
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>

namespace helix::launch {

struct LaunchOptions {
  std::string system_path;
  std::string run_dir;        // empty: helix-runs/NAME-YYYYMMDDTHHMMSSZ in the working directory
  std::optional<int> domain;  // else the file's domain, else $HELIX_DOMAIN_ID, else 0
  std::string qos_file;       // passed to the children as HELIX_QOS_FILE when given
  std::string security_dir;   // else $HELIX_SECURITY_DIR; passed to the children as it
  double timeout = 0.0;       // s for the whole launch; 0 = none
  std::map<std::string, std::string> vars;  // --var NAME=VALUE, over the file's vars
  std::size_t log_lines = 15;               // lines of a failed unit's log shown
};

// A launch that cannot begin (bad system file, unknown variable, executable not found, run
// folder not writable); what() says which and where. Nothing was started.
struct LaunchError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Runs the launch to its end and returns its exit status (Supervisor::exit_code). Blocks SIGINT
// and SIGTERM in the calling process (they are received synchronously); call it before any
// other thread starts.
int launch(const LaunchOptions& options);

}  // namespace helix::launch
