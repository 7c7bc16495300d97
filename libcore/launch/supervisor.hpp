// What the launcher does next, decided without touching a process (so it is unit-tested): start
// each process once the processes it depends on are ready, start the jobs one after the other
// once every process is ready, and stop everything (and say why, with which exit status) when
// the last job ends, a job fails, a process dies or is not ready in time, or a stop is asked.
// The host (services/launch) carries out the actions and reports the events.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "launch/system_file.hpp"

namespace helix::launch {

// How a child ended: `signal` > 0 when a signal killed it, else its exit `code`.
struct ExitStatus {
  int code = 0;
  int signal = 0;
};

// "exited with status 3", "killed by signal 9 (SIGKILL)".
std::string describe(ExitStatus status);
const char* signal_name(int signal);  // "SIGKILL", ... ; "unknown signal" otherwise
// The status a shell would report: the code, or 128 + the signal.
int shell_status(ExitStatus status);

// The last `count` lines of `text` (a log), without a trailing empty line.
std::string last_lines(const std::string& text, std::size_t count);

struct Action {
  enum class Kind {
    kNone,          // nothing to do now: wait for events
    kStartProcess,  // start processes[index]
    kStartJob,      // start jobs[index]
    kStop,          // stop every process still running; the run is over (exit_code, reason)
  };
  Kind kind = Kind::kNone;
  std::size_t index = 0;
};

enum class UnitState { kWaiting, kRunning, kReady, kExited };

class Supervisor {
 public:
  // `system` must be valid (parse_system ok); times are seconds on any monotonic clock from the
  // launch's start. `time_limit` > 0: the whole launch fails when it has not ended by then.
  explicit Supervisor(const SystemFile& system, double time_limit = 0.0);

  // The next action at time `now`; call again until kNone. kStop is returned once.
  Action next(double now);

  void process_started(std::size_t index, int pid, double now);
  // A heartbeat of this process (its pid) in one of its ready states: it is ready.
  void process_healthy(std::size_t index);
  void process_exited(std::size_t index, ExitStatus status, double now);
  void job_started(std::size_t index, int pid, double now);
  void job_exited(std::size_t index, ExitStatus status, double now);
  void stop_requested(int signal);  // SIGINT, SIGTERM to the launcher
  void start_failed(const std::string& name, const std::string& reason);  // fork or set-up failed

  bool stopping() const { return stop_ != StopCause::kNone; }
  bool all_ready() const;
  // After kStop: the launch's exit status (0 when the last job succeeded, a failed job's shell
  // status, 1 when a process died or was not ready in time, 128 + signal on a stop asked by a
  // signal), why it ended, and the unit whose log explains it (or "").
  int exit_code() const { return exit_code_; }
  const std::string& reason() const { return reason_; }
  const std::string& failed_unit() const { return failed_unit_; }

  UnitState process_state(std::size_t index) const { return processes_[index].state; }
  UnitState job_state(std::size_t index) const { return jobs_[index].state; }
  int process_pid(std::size_t index) const { return processes_[index].pid; }

 private:
  enum class StopCause { kNone, kFinished, kFailed, kSignal };
  struct Unit {
    UnitState state = UnitState::kWaiting;
    int pid = -1;
    double started = 0.0;
  };

  void stop(StopCause cause, int exit_code, std::string reason, std::string unit = {});
  bool dependencies_ready(const ProcessSpec& p) const;

  const SystemFile& system_;
  double time_limit_;
  std::vector<std::size_t> order_;
  std::vector<Unit> processes_;
  std::vector<Unit> jobs_;
  std::size_t next_job_ = 0;
  StopCause stop_ = StopCause::kNone;
  bool stop_returned_ = false;
  int exit_code_ = 0;
  std::string reason_;
  std::string failed_unit_;
};

}  // namespace helix::launch
