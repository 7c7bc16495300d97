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

// Makes the launcher the reaper of its children's orphans (PR_SET_CHILD_SUBREAPER), so that
// no process of its groups outlives it as a zombie of someone else.
void become_subreaper();

// Reaps one ended child, without waiting: a process started, or an orphan of one; false when
// none has ended.
bool reap_any(int& pid, ExitStatus& status);

// Stops the process groups `pids` (running group leaders from spawn): SIGTERM, then SIGKILL
// after `grace` (`on_exit` is told each leader's end); then SIGKILL to every group of
// `all_groups`, for the members left, and reaps every child and orphan.
void stop_groups(const std::vector<int>& pids, const std::vector<int>& all_groups,
                 std::chrono::milliseconds grace,
                 const std::function<void(int pid, ExitStatus status)>& on_exit);

// The launcher's environment as a map.
std::map<std::string, std::string> current_environment();

}  // namespace helix::launch
