#include "helix_dds/shutdown.hpp"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <ctime>

namespace helix::dds {

namespace {
std::atomic<bool> g_shutdown{false};
std::atomic<int> g_signal{0};

sigset_t shutdown_set() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  return set;
}
}  // namespace

void block_shutdown_signals() {
  const sigset_t set = shutdown_set();
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
}

bool wait_for_shutdown(std::chrono::milliseconds timeout) {
  if (g_shutdown.load()) {
    return true;
  }
  const sigset_t set = shutdown_set();
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(timeout).count();
  timespec ts{static_cast<time_t>(ns / 1000000000), static_cast<long>(ns % 1000000000)};
  const int sig = sigtimedwait(&set, nullptr, &ts);
  if (sig == SIGINT || sig == SIGTERM) {
    g_signal.store(sig);
    g_shutdown.store(true);
  }
  return g_shutdown.load();
}

int shutdown_signal() { return g_signal.load(); }

}  // namespace helix::dds
