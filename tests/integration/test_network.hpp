// A private test network standing for several hosts: one network namespace per role, each with
// its own loopback and one veth link to a Linux bridge in the test's namespace, addresses
// 10.77.SUBNET.(i+1)/24 in the order of the roles. The roles reach each other only over those
// links (helix.participant is UDPv4 only: no shared memory), by unicast, and by multicast when
// asked. Needs root (CI runs as root); made
// in the constructor, removed in the destructor, and any leftover of the same names (a run
// killed before its destructor) removed first.
#pragma once

#include <signal.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "process.hpp"

namespace helix::test {

// The path of the program `name` on PATH or in the system folders ("" when absent): the test
// support starts programs by path.
inline std::string program(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::string dirs = std::string(path != nullptr ? path : "") + ":/usr/sbin:/sbin:/usr/bin:/bin";
  for (std::size_t at = 0; at <= dirs.size();) {
    const std::size_t end = std::min(dirs.find(':', at), dirs.size());
    const std::filesystem::path candidate = std::filesystem::path(dirs.substr(at, end - at)) / name;
    if (end > at && std::filesystem::exists(candidate)) return candidate.string();
    at = end + 1;
  }
  return "";
}

class TestNetwork {
 public:
  // `multicast`: a route for multicast by the link (simple discovery works, as on a LAN); without
  // it only unicast leaves a namespace (discovery must be by server or by static peers).
  TestNetwork(int subnet, std::vector<std::string> roles, bool multicast)
      : subnet_(subnet), roles_(std::move(roles)) {
    remove();
    ok_ = run({"ip", "link", "add", bridge(), "type", "bridge"}) &&
          run({"ip", "link", "set", bridge(), "type", "bridge", "mcast_snooping", "0"}) &&
          run({"ip", "link", "set", bridge(), "up"});
    for (std::size_t i = 0; ok_ && i < roles_.size(); ++i) {
      const std::string ns = name(i);
      ok_ = run({"ip", "netns", "add", ns}) &&
            run({"ip", "link", "add", veth(i), "type", "veth", "peer", "name", "eth0", "netns",
                 ns}) &&
            run({"ip", "link", "set", veth(i), "master", bridge(), "up"}) &&
            run({"ip", "-n", ns, "addr", "add", address(roles_[i]) + "/24", "dev", "eth0"}) &&
            run({"ip", "-n", ns, "link", "set", "eth0", "up"}) &&
            run({"ip", "-n", ns, "link", "set", "lo", "up"}) &&
            (!multicast || run({"ip", "-n", ns, "route", "add", "224.0.0.0/4", "dev", "eth0"}));
    }
  }
  ~TestNetwork() { remove(); }
  TestNetwork(const TestNetwork&) = delete;
  TestNetwork& operator=(const TestNetwork&) = delete;

  // False when the network could not be made (not root, no netns support): error() says why.
  bool ok() const { return ok_; }
  const std::string& error() const { return error_; }

  std::string address(const std::string& role) const {
    return "10.77." + std::to_string(subnet_) + "." + std::to_string(index(role) + 1);
  }
  // `argv` run inside the role's namespace.
  std::vector<std::string> in(const std::string& role, std::vector<std::string> argv) const {
    argv.insert(argv.begin(), {program("ip"), "netns", "exec", name(index(role))});
    return argv;
  }
  // The role's host drops `fraction` of the packets it sends to `peer`'s, at random
  // (iptables-legacy's statistic match: the kernel here has no netem).
  bool lose(const std::string& role, const std::string& peer, double fraction) {
    return iptables(role, {"-A", "OUTPUT", "-d", address(peer), "-m", "statistic", "--mode",
                           "random", "--probability", std::to_string(fraction), "-j", "DROP"});
  }
  // The role's host holds what it sends to `peer`'s for `delay_ms` (an NFQUEUE rule and
  // `delayer`, tests/integration/link_delay.cpp, in its namespace: the kernel here has no netem).
  // After a lose() rule, the packets it drops are not delayed.
  bool delay(const std::string& role, const std::string& peer, double delay_ms,
             const std::string& delayer) {
    auto& running = delayers_[role];
    if (!running) {
      running = std::make_unique<Process>(in(role, {delayer, "1", std::to_string(delay_ms)}),
                                          std::map<std::string, std::string>{});
      if (!running->wait_for_output("link delay ready", std::chrono::seconds(10))) {
        error_ = "helix_link_delay in " + name(index(role)) + ": " + running->output();
        return false;
      }
    }
    // --queue-bypass: should the delayer die, packets pass undelayed instead of being dropped.
    return iptables(role, {"-A", "OUTPUT", "-d", address(peer), "-j", "NFQUEUE", "--queue-num", "1",
                           "--queue-bypass"});
  }
  // What the delayers said (packets held, lateness), once they are stopped.
  std::string delay_report() {
    std::string out;
    for (auto& [role, p] : delayers_) {
      p->signal(SIGTERM);
      p->wait(std::chrono::seconds(5));
      out += role + ": " + p->output();
    }
    delayers_.clear();
    return out;
  }
  // The role's link down (its host cut off the network) or up again.
  bool cut(const std::string& role) {
    return run({"ip", "-n", name(index(role)), "link", "set", "eth0", "down"});
  }
  bool restore(const std::string& role) {
    return run({"ip", "-n", name(index(role)), "link", "set", "eth0", "up"});
  }

 private:
  // iptables-legacy with `rule` inside the role's namespace (error() says why it failed).
  bool iptables(const std::string& role, const std::vector<std::string>& rule) {
    const std::string iptables = program("iptables-legacy");
    if (iptables.empty()) {
      error_ = "no `iptables-legacy` program (Debian package iptables)";
      return false;
    }
    std::vector<std::string> argv{program("ip"), "netns", "exec", name(index(role)), iptables};
    argv.insert(argv.end(), rule.begin(), rule.end());
    Process p(argv, {});
    if (p.wait(std::chrono::seconds(10)) == 0) return true;
    error_ = "iptables-legacy in " + name(index(role)) + ": " + p.output();
    return false;
  }
  std::size_t index(const std::string& role) const {
    for (std::size_t i = 0; i < roles_.size(); ++i) {
      if (roles_[i] == role) return i;
    }
    return roles_.size();
  }
  std::string name(std::size_t i) const {
    return "helix-t" + std::to_string(subnet_) + "-" + roles_[i];
  }
  std::string veth(std::size_t i) const {
    return "hx" + std::to_string(subnet_) + "v" + std::to_string(i);
  }
  std::string bridge() const { return "hx" + std::to_string(subnet_) + "br"; }

  static std::vector<std::string> ip(std::vector<std::string> argv) {
    argv[0] = program("ip");
    return argv;
  }
  bool run(const std::vector<std::string>& argv) {
    if (program("ip").empty()) {
      error_ = "no `ip` program (iproute2)";
      return false;
    }
    Process p(ip(argv), {});
    if (p.wait(std::chrono::seconds(10)) == 0) return true;
    error_ = argv[0];
    for (std::size_t i = 1; i < argv.size(); ++i) error_ += " " + argv[i];
    error_ += ": " + p.output();
    return false;
  }
  void remove() {
    if (program("ip").empty()) return;
    for (std::size_t i = 0; i < roles_.size(); ++i) {
      // Whatever still runs inside (a child its parent left behind) goes first: a namespace
      // with a process in it outlives `ip netns del`.
      Process pids(ip({"ip", "netns", "pids", name(i)}), {});
      pids.wait(std::chrono::seconds(10));
      std::istringstream listed(pids.output());
      for (long pid = 0; listed >> pid;) {
        if (pid > 1) ::kill(static_cast<pid_t>(pid), SIGKILL);
      }
      Process(ip({"ip", "netns", "del", name(i)}), {}).wait(std::chrono::seconds(10));
      Process(ip({"ip", "link", "del", veth(i)}), {}).wait(std::chrono::seconds(10));
    }
    Process(ip({"ip", "link", "del", bridge()}), {}).wait(std::chrono::seconds(10));
  }

  int subnet_;
  std::vector<std::string> roles_;
  std::map<std::string, std::unique_ptr<Process>> delayers_;
  bool ok_ = false;
  std::string error_;
};

}  // namespace helix::test
