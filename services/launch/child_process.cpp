#include "child_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <set>
#include <thread>

extern char** environ;

namespace helix::launch {

namespace {

using Clock = std::chrono::steady_clock;

bool executable_file(const std::string& path) {
  struct stat st {};
  return stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) && access(path.c_str(), X_OK) == 0;
}

ExitStatus status_of(int wait_status) {
  if (WIFSIGNALED(wait_status)) return {0, WTERMSIG(wait_status)};
  return {WEXITSTATUS(wait_status), 0};
}

// The child's side of spawn: only async-signal-safe calls between fork and exec (the launcher
// has DDS threads).
[[noreturn]] void become(const char* path, char* const* argv, char* const* envp, int log_fd,
                         int null_fd, pid_t parent) {
  setpgid(0, 0);
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != parent) _exit(126);  // the launcher died before prctl: do not run orphaned
  dup2(null_fd, STDIN_FILENO);
  dup2(log_fd, STDOUT_FILENO);
  dup2(log_fd, STDERR_FILENO);
  if (syscall(SYS_close_range, 3U, ~0U, 0U) != 0) {
    for (int fd = 3; fd < 1024; ++fd) close(fd);
  }
  signal(SIGINT, SIG_DFL);
  signal(SIGTERM, SIG_DFL);
  signal(SIGPIPE, SIG_DFL);
  sigset_t none;
  sigemptyset(&none);
  sigprocmask(SIG_SETMASK, &none, nullptr);  // the launcher blocks SIGINT/SIGTERM: not the child
  execve(path, argv, envp);
  char digits[16];
  int n = 0;
  for (int e = errno; n == 0 || e > 0; e /= 10) digits[n++] = static_cast<char>('0' + e % 10);
  const char what[] = "helix launch: exec failed, errno ";
  (void)!write(STDERR_FILENO, what, sizeof what - 1);
  while (n > 0) (void)!write(STDERR_FILENO, &digits[--n], 1);
  (void)!write(STDERR_FILENO, "\n", 1);
  _exit(127);
}

}  // namespace

ResolvedExecutable resolve_executable(const std::string& executable) {
  if (executable.find('/') != std::string::npos) {
    if (executable_file(executable)) return {executable, {}};
    return {{}, "'" + executable + "' is not an executable file"};
  }
  const char* path = std::getenv("PATH");
  const std::string dirs = path ? path : "/usr/local/bin:/usr/bin:/bin";
  std::size_t begin = 0;
  while (begin <= dirs.size()) {
    const std::size_t end = std::min(dirs.find(':', begin), dirs.size());
    const std::string dir = end > begin ? dirs.substr(begin, end - begin) : ".";
    const std::string candidate = dir + "/" + executable;
    if (executable_file(candidate)) return {candidate, {}};
    begin = end + 1;
  }
  return {{}, "'" + executable + "' not found on PATH (" + dirs + ")"};
}

Spawned spawn(const SpawnSpec& spec) {
  const int log_fd = open(spec.log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (log_fd < 0) return {-1, "cannot write " + spec.log_path + ": " + std::strerror(errno)};
  const int null_fd = open("/dev/null", O_RDONLY | O_CLOEXEC);
  if (null_fd < 0) {
    close(log_fd);
    return {-1, std::string("cannot open /dev/null: ") + std::strerror(errno)};
  }
  std::vector<std::string> env_text;
  env_text.reserve(spec.env.size());
  for (const auto& [key, value] : spec.env) env_text.push_back(key + "=" + value);
  std::vector<char*> argv;
  std::vector<char*> envp;
  argv.reserve(spec.argv.size() + 1);
  envp.reserve(env_text.size() + 1);
  for (const std::string& a : spec.argv) argv.push_back(const_cast<char*>(a.c_str()));
  for (const std::string& e : env_text) envp.push_back(const_cast<char*>(e.c_str()));
  argv.push_back(nullptr);
  envp.push_back(nullptr);
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid == 0) become(spec.path.c_str(), argv.data(), envp.data(), log_fd, null_fd, parent);
  const int fork_errno = errno;
  close(log_fd);
  close(null_fd);
  if (pid < 0) return {-1, std::string("fork failed: ") + std::strerror(fork_errno)};
  setpgid(pid, pid);  // also here, so the group exists before the launcher signals it
  return {pid, {}};
}

void become_subreaper() { prctl(PR_SET_CHILD_SUBREAPER, 1); }

bool reap_any(int& pid, ExitStatus& status) {
  int wait_status = 0;
  const pid_t r = waitpid(-1, &wait_status, WNOHANG);
  if (r <= 0) return false;
  pid = r;
  status = status_of(wait_status);
  return true;
}

void stop_groups(const std::vector<int>& pids, const std::vector<int>& all_groups,
                 std::chrono::milliseconds grace,
                 const std::function<void(int pid, ExitStatus status)>& on_exit) {
  std::set<int> running(pids.begin(), pids.end());
  const auto reap_until = [&](Clock::time_point deadline, bool leaders_only) {
    while (Clock::now() < deadline && !(leaders_only && running.empty())) {
      int pid = 0;
      ExitStatus status;
      while (reap_any(pid, status)) {
        if (running.erase(pid) != 0) on_exit(pid, status);
      }
      siginfo_t info{};
      if (waitid(P_ALL, 0, &info, WEXITED | WNOHANG | WNOWAIT) < 0 && errno == ECHILD) return;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  };
  for (const int pid : running) kill(-pid, SIGTERM);
  reap_until(Clock::now() + grace, true);
  for (const int pgid : all_groups) kill(-pgid, SIGKILL);
  reap_until(Clock::now() + std::chrono::seconds(5), false);
  for (const int pid : running) on_exit(pid, {0, SIGKILL});  // not reaped in 5 s after SIGKILL
}

std::map<std::string, std::string> current_environment() {
  std::map<std::string, std::string> env;
  for (char** e = environ; e != nullptr && *e != nullptr; ++e) {
    const std::string entry = *e;
    const auto eq = entry.find('=');
    if (eq != std::string::npos) env[entry.substr(0, eq)] = entry.substr(eq + 1);
  }
  return env;
}

}  // namespace helix::launch
