#include "launcher.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <vector>

#include "child_process.hpp"
#include "health.h"
#include "healthPubSubTypes.h"
#include "health_convert.hpp"
#include "helix_dds/endpoints.hpp"
#include "helix_dds/environment.hpp"
#include "helix_dds/participant.hpp"
#include "helix_dds/shutdown.hpp"
#include "launch/supervisor.hpp"
#include "launch/system_file.hpp"

namespace helix::launch {

namespace {

namespace fs = std::filesystem;
namespace hd = helix::dds;
using Clock = std::chrono::steady_clock;

std::string utc_stamp() {
  const std::time_t now = std::time(nullptr);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y%m%dT%H%M%SZ", std::gmtime(&now));
  return buffer;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string command_line(const std::vector<std::string>& argv) {
  std::string text;
  for (const std::string& a : argv) text += (text.empty() ? "" : " ") + a;
  return text;
}

// What a launch runs: a process or a job, resolved and ready to spawn.
struct Unit {
  bool job = false;
  std::size_t index = 0;
  std::string name;
  SpawnSpec spawn;
};

class Launch {
 public:
  explicit Launch(const LaunchOptions& o) : options_(o), started_(Clock::now()) { prepare(); }

  int run() {
    hd::ParticipantOptions p;
    p.domain_id = domain_;
    p.qos_file = hd::resolve_qos_file(options_.qos_file);
    p.name = "helix-cli/launch";
    p.security = {security_dir_, "helix-cli"};
    hd::Participant participant(p);
    hd::Reader<helix::HealthPubSubType> health(participant, helix::TOPIC_HEALTH);
    say("system '" + system_.name + "' on domain " + std::to_string(domain_) + ", run folder " +
        run_dir_);
    Supervisor supervisor(system_, options_.timeout);
    for (;;) {
      for (Action a = supervisor.next(now()); a.kind != Action::Kind::kNone;
           a = supervisor.next(now())) {
        if (a.kind == Action::Kind::kStop) return stop(supervisor);
        start(supervisor, a.kind == Action::Kind::kStartJob, a.index);
      }
      helix::Health beat;
      while (health.take(beat)) heartbeat(supervisor, beat);
      reap(supervisor);
      echo_job_output();
      if (hd::wait_for_shutdown(std::chrono::milliseconds(20))) {
        supervisor.stop_requested(hd::shutdown_signal());
      }
    }
  }

 private:
  double now() const { return std::chrono::duration<double>(Clock::now() - started_).count(); }

  void say(const std::string& message) {
    std::ostringstream line;
    line << "[launch " << std::fixed << std::setprecision(1) << std::setw(6) << now() << " s] "
         << message << '\n';
    std::cout << line.str() << std::flush;
    if (log_) log_ << line.str() << std::flush;
  }

  void prepare() {
    const SystemFileResult loaded = load_system_file(options_.system_path);
    if (!loaded.ok()) throw LaunchError(loaded.reason);
    const std::optional<int> domain =
        options_.domain
            ? options_.domain
            : (loaded.system.domain >= 0 ? std::optional<int>(loaded.system.domain) : std::nullopt);
    domain_ = hd::resolve_domain_id(domain);
    security_dir_ = hd::resolve_security_dir(options_.security_dir);
    run_dir_ = options_.run_dir.empty() ? "helix-runs/" + loaded.system.name + "-" + utc_stamp()
                                        : options_.run_dir;
    std::error_code ec;
    fs::create_directories(fs::path(run_dir_) / "logs", ec);
    if (ec) throw LaunchError("cannot create the run folder " + run_dir_ + ": " + ec.message());
    run_dir_ = fs::absolute(run_dir_).lexically_normal().string();
    std::map<std::string, std::string> vars = {
        {"run_dir", run_dir_},
        {"domain", std::to_string(domain_)},
        {"system_dir",
         fs::absolute(options_.system_path).parent_path().lexically_normal().string()}};
    for (const auto& [name, value] : options_.vars) {
      if (vars.count(name) != 0) throw LaunchError("--var " + name + ": a built-in variable");
      const auto& required = loaded.system.required_vars;
      if (loaded.system.vars.count(name) == 0 &&
          std::find(required.begin(), required.end(), name) == required.end()) {
        throw LaunchError("--var " + name + ": " + options_.system_path +
                          " has no such variable under vars");
      }
      vars[name] = value;
    }
    const SystemFileResult s = substitute(loaded.system, vars, options_.system_path);
    if (!s.ok()) throw LaunchError(s.reason);
    system_ = s.system;
    std::map<std::string, std::string> base = current_environment();
    base["HELIX_DOMAIN_ID"] = std::to_string(domain_);
    base["HELIX_RUN_DIR"] = run_dir_;
    if (!options_.qos_file.empty()) base["HELIX_QOS_FILE"] = options_.qos_file;
    if (!security_dir_.empty()) base["HELIX_SECURITY_DIR"] = security_dir_;
    const auto unit = [&](bool job, std::size_t i, const std::string& name,
                          const std::string& executable, const std::vector<std::string>& args,
                          const std::vector<std::pair<std::string, std::string>>& env) {
      const ResolvedExecutable path = resolve_executable(executable);
      if (!path.ok()) {
        throw LaunchError(options_.system_path + ": " + (job ? "jobs[" : "processes[") +
                          std::to_string(i) + "] '" + name + "': " + path.reason);
      }
      Unit u{job, i, name, {path.path, {executable}, base, run_dir_ + "/logs/" + name + ".log"}};
      u.spawn.argv.insert(u.spawn.argv.end(), args.begin(), args.end());
      for (const auto& [key, value] : env) u.spawn.env[key] = value;
      return u;
    };
    for (std::size_t i = 0; i < system_.processes.size(); ++i) {
      const ProcessSpec& p = system_.processes[i];
      processes_.push_back(unit(false, i, p.name, p.executable, p.args, p.env));
    }
    for (std::size_t i = 0; i < system_.jobs.size(); ++i) {
      const JobSpec& j = system_.jobs[i];
      jobs_.push_back(unit(true, i, j.name, j.executable, j.args, j.env));
    }
    fs::copy_file(options_.system_path, fs::path(run_dir_) / "system.yaml",
                  fs::copy_options::overwrite_existing, ec);
    log_.open(run_dir_ + "/launch.log");
  }

  void start(Supervisor& supervisor, bool job, std::size_t index) {
    const Unit& u = job ? jobs_[index] : processes_[index];
    const Spawned s = spawn(u.spawn);
    if (!s.ok()) {
      supervisor.start_failed(u.name, s.reason);
      return;
    }
    groups_.push_back(s.pid);
    running_[s.pid] = &u;
    say(std::string(job ? "job " : "started ") + u.name + " (pid " + std::to_string(s.pid) +
        "): " + command_line(u.spawn.argv));
    if (job) {
      supervisor.job_started(index, s.pid, now());
      job_log_.close();
      job_log_.clear();
      job_log_.open(u.spawn.log_path);
    } else {
      supervisor.process_started(index, s.pid, now());
      if (supervisor.process_state(index) == UnitState::kReady) say(u.name + " ready (started)");
    }
  }

  void heartbeat(Supervisor& supervisor, const helix::Health& beat) {
    for (std::size_t i = 0; i < system_.processes.size(); ++i) {
      const ProcessSpec& p = system_.processes[i];
      if (supervisor.process_state(i) != UnitState::kRunning ||
          static_cast<int>(beat.pid()) != supervisor.process_pid(i) ||
          !health_service_matches(p.health_service, beat.service().to_string())) {
        continue;
      }
      const HealthLevel level = helix::convert::to_launch(beat.state());
      for (const HealthLevel ready : p.ready_states) {
        if (level == ready) {
          supervisor.process_healthy(i);
          say(p.name + " ready: " + beat.service().to_string() + " " + to_string(level) +
              (beat.last_error().empty() ? "" : " (" + beat.last_error() + ")"));
          break;
        }
      }
    }
  }

  void reap(Supervisor& supervisor) {
    int pid = 0;
    ExitStatus status;
    while (reap_any(pid, status)) {
      const auto it = running_.find(pid);
      if (it == running_.end()) continue;  // an orphan of a child's
      const Unit& u = *it->second;
      running_.erase(it);
      if (u.job) {
        echo_job_output();
        say("job " + u.name + " " + describe(status));
        supervisor.job_exited(u.index, status, now());
      } else {
        supervisor.process_exited(u.index, status, now());
      }
    }
  }

  // The running job's log, as it grows, on the console.
  void echo_job_output() {
    if (!job_log_.is_open()) return;
    job_log_.clear();
    std::string line;
    char buffer[4096];
    while (job_log_.read(buffer, sizeof buffer) || job_log_.gcount() > 0) {
      std::cout.write(buffer, job_log_.gcount());
    }
    std::cout.flush();
  }

  int stop(const Supervisor& supervisor) {
    say(supervisor.reason());
    if (!running_.empty()) {
      std::vector<int> pids;
      std::string names;
      for (const auto& [pid, unit] : running_) {
        pids.push_back(pid);
        names += (names.empty() ? "" : ", ") + unit->name;
      }
      say("stopping " + names + " (SIGTERM, SIGKILL after " +
          std::to_string(static_cast<int>(system_.stop_grace * 1000)) + " ms)");
      stop_groups(pids, groups_,
                  std::chrono::milliseconds(static_cast<long>(system_.stop_grace * 1000.0)),
                  [&](int pid, ExitStatus status) {
                    say("stopped " + running_.at(pid)->name + ": " + describe(status));
                  });
      running_.clear();
    } else {
      stop_groups({}, groups_, std::chrono::milliseconds(0), [](int, ExitStatus) {});
    }
    echo_job_output();
    if (!supervisor.failed_unit().empty()) {
      const std::string log = run_dir_ + "/logs/" + supervisor.failed_unit() + ".log";
      std::ostringstream message;
      message << "helix launch: " << supervisor.reason() << "\nlast lines of " << log << ":\n"
              << last_lines(read_file(log), options_.log_lines) << '\n';
      std::cerr << message.str() << std::flush;
      if (log_) log_ << message.str() << std::flush;
    }
    say("exit status " + std::to_string(supervisor.exit_code()) + "; logs in " + run_dir_ +
        "/logs");
    return supervisor.exit_code();
  }

  LaunchOptions options_;
  Clock::time_point started_;
  SystemFile system_;
  int domain_ = 0;
  std::string run_dir_;
  std::string security_dir_;
  std::vector<Unit> processes_;
  std::vector<Unit> jobs_;
  std::map<int, const Unit*> running_;  // pid -> unit
  std::vector<int> groups_;             // every process group started
  std::ifstream job_log_;
  std::ofstream log_;
};

}  // namespace

int launch(const LaunchOptions& options) {
  hd::block_shutdown_signals();
  become_subreaper();
  Launch run(options);
  return run.run();
}

}  // namespace helix::launch
