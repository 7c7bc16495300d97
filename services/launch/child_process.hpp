// Children of `helix launch`: each started as the leader of its own process group, stdin from
// /dev/null, stdout and stderr into its log file, signals unblocked, no inherited descriptor, and
// killed with the launcher should the launcher die first (PR_SET_PDEATHSIG). Stopping sends
// SIGTERM to each group, SIGKILL to the groups still there after the grace, and reaps them all.
#pragma once

#include <chrono>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "launch/supervisor.hpp"

namespace helix::launch {

// An executable by name (searched on PATH) or path (checked): its path, or why not.
struct ResolvedExecutable {
  std::string path;
  std::string reason;
  bool ok() const { return reason.empty(); }
};
ResolvedExecutable resolve_executable(const std::string& executable);

struct SpawnSpec {
  std::string path;                        // resolved executable
  std::vector<std::string> argv;           // argv[0] included
  std::map<std::string, std::string> env;  // the whole environment of the child
  std::string log_path;                    // created or truncated
};

struct Spawned {
  int pid = -1;  // = its process group id
  std::string reason;
  bool ok() const { return reason.empty(); }
};
Spawned spawn(const SpawnSpec& spec);

// The exit of `pid` if it has ended (reaped), without waiting.
bool try_reap(int pid, ExitStatus& status);

// Stops the process groups `pids` (running group leaders from spawn): SIGTERM, then SIGKILL
// after `grace`, and reaps every leader (`on_exit` is told each one's end); then SIGKILL to
// every group of `all_groups`, for stragglers whose leader is already gone.
void stop_groups(const std::vector<int>& pids, const std::vector<int>& all_groups,
                 std::chrono::milliseconds grace,
                 const std::function<void(int pid, ExitStatus status)>& on_exit);

// The launcher's environment as a map.
std::map<std::string, std::string> current_environment();

}  // namespace helix::launch
