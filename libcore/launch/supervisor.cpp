#include "launch/supervisor.hpp"

#include <csignal>
#include <sstream>

#include "launch/start_order.hpp"

namespace helix::launch {

namespace {

std::string seconds(double s) {
  std::ostringstream out;
  out.precision(3);
  out << s << " s";
  return out.str();
}

std::string states_text(const std::vector<HealthLevel>& states) {
  std::string text;
  for (std::size_t i = 0; i < states.size(); ++i) {
    text += (i == 0                   ? ""
             : i + 1 == states.size() ? " or "
                                      : ", ") +
            std::string(to_string(states[i]));
  }
  return text;
}

}  // namespace

const char* signal_name(int signal) {
  switch (signal) {
    case SIGHUP:
      return "SIGHUP";
    case SIGINT:
      return "SIGINT";
    case SIGQUIT:
      return "SIGQUIT";
    case SIGILL:
      return "SIGILL";
    case SIGABRT:
      return "SIGABRT";
    case SIGBUS:
      return "SIGBUS";
    case SIGFPE:
      return "SIGFPE";
    case SIGKILL:
      return "SIGKILL";
    case SIGSEGV:
      return "SIGSEGV";
    case SIGPIPE:
      return "SIGPIPE";
    case SIGALRM:
      return "SIGALRM";
    case SIGTERM:
      return "SIGTERM";
    default:
      return "unknown signal";
  }
}

std::string describe(ExitStatus status) {
  if (status.signal > 0) {
    return "killed by signal " + std::to_string(status.signal) + " (" + signal_name(status.signal) +
           ")";
  }
  return "exited with status " + std::to_string(status.code);
}

int shell_status(ExitStatus status) {
  return status.signal > 0 ? 128 + status.signal : status.code;
}

std::string last_lines(const std::string& text, std::size_t count) {
  if (count == 0) return {};
  std::size_t end = text.size();
  while (end > 0 && text[end - 1] == '\n') --end;
  std::size_t begin = end;
  std::size_t lines = 0;
  while (begin > 0 && !(text[begin - 1] == '\n' && ++lines == count)) --begin;
  return text.substr(begin, end - begin);
}

Supervisor::Supervisor(const SystemFile& system, double time_limit)
    : system_(system),
      time_limit_(time_limit),
      order_(start_order(system.processes).order),
      processes_(system.processes.size()),
      jobs_(system.jobs.size()) {}

bool Supervisor::dependencies_ready(const ProcessSpec& p) const {
  for (const std::string& d : p.depends_on) {
    for (std::size_t i = 0; i < system_.processes.size(); ++i) {
      if (system_.processes[i].name == d && processes_[i].state != UnitState::kReady) return false;
    }
  }
  return true;
}

bool Supervisor::all_ready() const {
  for (const Unit& u : processes_) {
    if (u.state != UnitState::kReady) return false;
  }
  return true;
}

void Supervisor::stop(StopCause cause, int exit_code, std::string reason, std::string unit) {
  if (stop_ != StopCause::kNone) return;  // the first cause is the one reported
  stop_ = cause;
  exit_code_ = exit_code;
  reason_ = std::move(reason);
  failed_unit_ = std::move(unit);
}

Action Supervisor::next(double now) {
  if (stop_ != StopCause::kNone) {
    if (stop_returned_) return {};
    stop_returned_ = true;
    return {Action::Kind::kStop, 0};
  }
  if (time_limit_ > 0.0 && now > time_limit_) {
    stop(StopCause::kFailed, 1, "the launch did not end within " + seconds(time_limit_));
    return next(now);
  }
  for (std::size_t i = 0; i < processes_.size(); ++i) {
    const ProcessSpec& p = system_.processes[i];
    if (processes_[i].state == UnitState::kRunning && p.ready == Readiness::kHealthy &&
        now - processes_[i].started > p.ready_timeout) {
      stop(StopCause::kFailed, 1,
           "process '" + p.name + "' (pid " + std::to_string(processes_[i].pid) +
               ") not ready within " + seconds(p.ready_timeout) + ": no heartbeat of '" +
               p.health_service + "' from it in state " + states_text(p.ready_states) +
               " on helix/health",
           p.name);
      return next(now);
    }
  }
  if (next_job_ > 0 && jobs_[next_job_ - 1].state == UnitState::kRunning) {
    const JobSpec& j = system_.jobs[next_job_ - 1];
    if (j.timeout > 0.0 && now - jobs_[next_job_ - 1].started > j.timeout) {
      stop(StopCause::kFailed, 1,
           "job '" + j.name + "' did not finish within " + seconds(j.timeout), j.name);
      return next(now);
    }
  }
  for (const std::size_t i : order_) {
    if (processes_[i].state == UnitState::kWaiting && dependencies_ready(system_.processes[i])) {
      return {Action::Kind::kStartProcess, i};
    }
  }
  if (!all_ready()) return {};
  if (next_job_ < jobs_.size() &&
      (next_job_ == 0 || jobs_[next_job_ - 1].state == UnitState::kExited)) {
    return {Action::Kind::kStartJob, next_job_};
  }
  return {};
}

void Supervisor::process_started(std::size_t index, int pid, double now) {
  Unit& u = processes_[index];
  u.pid = pid;
  u.started = now;
  u.state = system_.processes[index].ready == Readiness::kStarted ? UnitState::kReady
                                                                  : UnitState::kRunning;
}

void Supervisor::process_healthy(std::size_t index) {
  if (processes_[index].state == UnitState::kRunning) processes_[index].state = UnitState::kReady;
}

void Supervisor::process_exited(std::size_t index, ExitStatus status, double now) {
  Unit& u = processes_[index];
  const bool was_ready = u.state == UnitState::kReady;
  u.state = UnitState::kExited;
  const ProcessSpec& p = system_.processes[index];
  stop(StopCause::kFailed, 1,
       "process '" + p.name + "' (" + p.executable + ", pid " + std::to_string(u.pid) + ") " +
           describe(status) + " " + seconds(now - u.started) + " after its start" +
           (was_ready ? "" : ", before it was ready"),
       p.name);
}

void Supervisor::job_started(std::size_t index, int pid, double now) {
  Unit& u = jobs_[index];
  u.pid = pid;
  u.started = now;
  u.state = UnitState::kRunning;
  next_job_ = index + 1;
}

void Supervisor::job_exited(std::size_t index, ExitStatus status, double now) {
  Unit& u = jobs_[index];
  u.state = UnitState::kExited;
  const JobSpec& j = system_.jobs[index];
  if (status.signal > 0 || status.code != 0) {
    stop(StopCause::kFailed, shell_status(status),
         "job '" + j.name + "' " + describe(status) + " after " + seconds(now - u.started), j.name);
  } else if (index + 1 == jobs_.size()) {
    stop(StopCause::kFinished, 0, "the last job, '" + j.name + "', succeeded");
  }
}

void Supervisor::stop_requested(int signal) {
  stop(StopCause::kSignal, 128 + signal, std::string("stopped by ") + signal_name(signal));
}

void Supervisor::start_failed(const std::string& name, const std::string& reason) {
  stop(StopCause::kFailed, 1, "'" + name + "' could not be started: " + reason, name);
}

}  // namespace helix::launch
