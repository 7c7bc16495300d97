// Test support: start a real process with arguments and environment overrides,
// capture its combined output to a file, wait for it with a timeout.
#pragma once

#include <chrono>
#include <map>
#include <string>
#include <vector>

namespace helix::test {

class Process {
 public:
  // Starts `argv[0]` with `argv`; `env` entries override the current environment
  // (an empty value unsets the variable). Output goes to a temporary file.
  Process(const std::vector<std::string>& argv, const std::map<std::string, std::string>& env);
  ~Process();  // kills the process if it still runs
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;

  // Exit status, or -1 on timeout (then the process is killed), or 128+signal.
  int wait(std::chrono::milliseconds timeout);
  // Sends SIGTERM.
  void terminate();
  // Sends `signal`.
  void signal(int signal);
  int pid() const { return pid_; }
  // Everything the process printed so far (stdout and stderr).
  std::string output() const;
  // Waits until the output from its `from`-th character on contains `text`; false on timeout or
  // process exit.
  bool wait_for_output(const std::string& text, std::chrono::milliseconds timeout,
                       std::size_t from = 0);

 private:
  int pid_ = -1;
  int status_ = -1;
  bool exited_ = false;
  std::string log_path_;
};

// Environment for an isolated DDS test: own domain id, no default XML, no
// discovery server (platform trap 7).
std::map<std::string, std::string> isolated_dds_env(int domain_id);

// The number printed right after the first `before` in `out` (a figure in a process's output),
// -1 when `before` is absent or no number follows it.
double figure(const std::string& out, const std::string& before);

// Applies `env` to this process (an empty value unsets the variable), so that its own DDS
// participants join the same isolated domain as the processes it starts.
void adopt_env(const std::map<std::string, std::string>& env);

}  // namespace helix::test
