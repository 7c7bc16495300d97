// The system file of `helix launch` (YAML, docs/launch.md): the processes of one run (executable,
// arguments, environment, dependencies, readiness) and the jobs run once they are all ready.
// Parsing and validation only; starting processes is the launcher's (services/launch).
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace helix::launch {

// The life-cycle states a service reports on helix/health (idl/health.idl HealthState).
enum class HealthLevel { kStarting, kOk, kDegraded, kError, kStopping };

const char* to_string(HealthLevel level);  // "STARTING", "OK", ...

// When a process counts as ready, so that the processes depending on it (and the jobs) start.
enum class Readiness {
  kStarted,  // as soon as it runs (tools, processes without a heartbeat)
  kHealthy,  // a heartbeat of `health_service`, from this very process (its pid), in a ready state
};

struct ProcessSpec {
  std::string name;        // unique in the file, [A-Za-z0-9_.-]; its log is logs/NAME.log
  std::string executable;  // a path, or a name searched on PATH
  std::vector<std::string> args;
  std::vector<std::pair<std::string, std::string>> env;  // set on top of the launcher's own
  std::vector<std::string> depends_on;  // processes that must be ready before this one starts
  Readiness ready = Readiness::kStarted;
  // kHealthy: the Health.service to wait for; a trailing '*' matches any suffix
  // ("helix-library-server/*").
  std::string health_service;
  std::vector<HealthLevel> ready_states{HealthLevel::kOk};
  double ready_timeout = 30.0;  // s from the start to readiness
};

// A command run after every process is ready; jobs run one after the other, in file order.
struct JobSpec {
  std::string name;
  std::string executable;
  std::vector<std::string> args;
  std::vector<std::pair<std::string, std::string>> env;
  double timeout = 0.0;  // s; 0 = none
};

struct SystemFile {
  std::string name;         // default: the file name without extension
  int domain = -1;          // DDS domain id; -1 = not given (--domain, $HELIX_DOMAIN_ID, 0)
  double stop_grace = 5.0;  // s between SIGTERM and SIGKILL when stopping
  std::map<std::string, std::string> vars;  // defaults of ${NAME}; `helix launch --var` overrides
  std::vector<std::string> required_vars;   // declared without a value (`NAME: ~`): --var needed
  std::vector<ProcessSpec> processes;
  std::vector<JobSpec> jobs;
};

struct SystemFileResult {
  SystemFile system;
  std::string reason;  // names the file and the field, e.g. "a.yaml: processes[1].ready: ..."
  bool ok() const { return reason.empty(); }
};

// Parses and validates (unknown keys, types, names, dependencies and their cycles, readiness).
// `${NAME}` references are kept; substitute() resolves them.
SystemFileResult parse_system(const std::string& yaml_text, const std::string& origin);
SystemFileResult load_system_file(const std::string& path);

// Replaces ${NAME} in every executable, argument, environment value and health service name:
// `variables` first (the launcher's run_dir, domain, system_dir and --var values), then the file's
// vars (whose own values may use `variables`). "$${" is a literal "${". Not ok, naming the field,
// on an unknown or unterminated reference, and when a required variable has no value in
// `variables`.
SystemFileResult substitute(const SystemFile& system,
                            const std::map<std::string, std::string>& variables,
                            const std::string& origin);

// `text` with its references replaced; reason set (and text unchanged) on failure.
struct Substituted {
  std::string text;
  std::string reason;
  bool ok() const { return reason.empty(); }
};
Substituted substitute(const std::string& text, const std::map<std::string, std::string>& vars);

// True when the Health.service `service` is the one `pattern` names (exact, or prefix + '*').
bool health_service_matches(const std::string& pattern, const std::string& service);

}  // namespace helix::launch
