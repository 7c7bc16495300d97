// Test support of the launcher's integration tests: the processes `helix launch` reports
// starting, read from its output, and the check that none of them, nor any member of their
// process groups, is left running.
#pragma once

#include <gtest/gtest.h>
#include <signal.h>

#include <cerrno>
#include <map>
#include <regex>
#include <string>

namespace helix::test {

// name -> pid of every process and job the launcher reports starting.
inline std::map<std::string, int> launched_pids(const std::string& out) {
  std::map<std::string, int> pids;
  const std::regex line(R"((?:started|job) ([A-Za-z0-9_.-]+) \(pid (\d+)\))");
  for (auto it = std::sregex_iterator(out.begin(), out.end(), line); it != std::sregex_iterator();
       ++it) {
    pids[(*it)[1].str()] = std::stoi((*it)[2].str());
  }
  return pids;
}

// Nothing of the launcher's making runs any more: no leader and no member of its groups.
inline void expect_nothing_left(const std::map<std::string, int>& pids) {
  for (const auto& [name, pid] : pids) {
    errno = 0;
    EXPECT_EQ(kill(pid, 0), -1) << name << " (pid " << pid << ") still runs";
    EXPECT_EQ(errno, ESRCH) << name;
    errno = 0;
    EXPECT_EQ(kill(-pid, 0), -1) << "process group " << pid << " of " << name << " not empty";
    EXPECT_EQ(errno, ESRCH) << name;
  }
}

}  // namespace helix::test
