// Test support of the launcher's integration tests: the environment a launch runs in, the
// processes `helix launch` reports starting (read from its output), the check that none of them,
// nor any member of their process groups, is left running, and a file read whole.
#pragma once

#include <gtest/gtest.h>
#include <signal.h>

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>

#include "process.hpp"

namespace helix::test {

// The DDS isolation of a test on `domain`, with `dirs` (':'-separated) ahead of PATH: where the
// launcher finds the executables a system file names.
inline std::map<std::string, std::string> launch_env(int domain, const std::string& dirs) {
  auto env = isolated_dds_env(domain);
  const char* path = std::getenv("PATH");
  env["PATH"] = dirs + ":" + (path ? path : "/usr/bin:/bin");
  return env;
}

// The whole text of a file ("" when it cannot be read).
inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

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
