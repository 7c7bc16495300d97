// Integration tests of the DDS layer with real processes over real DDS. Each test
// uses its own domain id and a clean environment, so ctest -j runs them in parallel.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <string>

#include "executables.hpp"
#include "process.hpp"

using helix::test::isolated_dds_env;
using helix::test::Process;
using namespace std::chrono_literals;

using namespace helix::test::executables;

namespace {

std::string temp_file(const std::string& content) {
  char tmpl[] = "/tmp/helix-qos-XXXXXX";
  const int fd = mkstemp(tmpl);
  EXPECT_GE(fd, 0);
  std::ofstream(tmpl) << content;
  close(fd);
  return tmpl;
}

TEST(DdsLayer, LateJoiningReaderReceivesPlannedTrajectoryIdentically) {
  const auto env = isolated_dds_env(101);
  Process writer({kDdsProbe, "write-trajectory", "--points", "2000", "--hold-ms", "30000"}, env);
  ASSERT_TRUE(writer.wait_for_output("written 2000 samples", 15s)) << writer.output();
  Process reader({kDdsProbe, "read-trajectory", "--points", "2000", "--timeout-ms", "15000"}, env);
  EXPECT_EQ(reader.wait(20s), 0) << reader.output();
  EXPECT_NE(reader.output().find("received identical trajectory, 2000 samples"), std::string::npos)
      << reader.output();
  writer.terminate();
  EXPECT_EQ(writer.wait(10s), 0) << "writer did not shut down cleanly on SIGTERM\n"
                                 << writer.output();
}

TEST(DdsLayer, ReaderOnAnotherDomainReceivesNothing) {
  Process writer({kDdsProbe, "write-trajectory", "--points", "10", "--hold-ms", "30000"},
                 isolated_dds_env(102));
  ASSERT_TRUE(writer.wait_for_output("written", 15s)) << writer.output();
  Process reader({kDdsProbe, "read-trajectory", "--points", "10", "--timeout-ms", "2000"},
                 isolated_dds_env(103));
  EXPECT_EQ(reader.wait(15s), 3) << reader.output();
  writer.terminate();
  EXPECT_EQ(writer.wait(10s), 0) << writer.output();
}

TEST(DdsLayer, PingLoopsBackThroughTheMiddleware) {
  Process ping({kHelix, "dds", "ping", "--count", "20"}, isolated_dds_env(104));
  EXPECT_EQ(ping.wait(30s), 0) << ping.output();
  EXPECT_NE(ping.output().find("domain 104: 20 samples written and read back"), std::string::npos)
      << ping.output();
}

TEST(DdsLayer, MonitorShutsDownCleanlyOnSigterm) {
  Process monitor({kHelix, "dds", "monitor", "--duration", "60"}, isolated_dds_env(105));
  std::this_thread::sleep_for(1s);
  const auto start = std::chrono::steady_clock::now();
  monitor.terminate();
  EXPECT_EQ(monitor.wait(10s), 0) << monitor.output();
  EXPECT_LT(std::chrono::steady_clock::now() - start, 5s);
}

// Defect: the monitor never said a service was gone. A service killed with kill -9 is reported
// LOST once its heartbeat is 2.5 s late: 1.5 to 2.5 s after the kill (domain 187). One that stops
// in order (its last beat STOPPING) is not.
TEST(DdsLayer, MonitorReportsAKilledServiceLost) {
  const auto env = isolated_dds_env(187);
  Process monitor({kHelix, "dds", "monitor", "--duration", "60"}, env);
  Process killed({kSmoother}, env);
  Process stopped({kSim, "--mode", "realtime", "--vehicle-id", "calm"}, env);
  ASSERT_TRUE(monitor.wait_for_output("helix-smoother on ", 30s)) << monitor.output();
  ASSERT_TRUE(monitor.wait_for_output("helix-sim/calm on ", 30s)) << monitor.output();
  std::this_thread::sleep_for(1200ms);  // a beat or two more of each
  stopped.terminate();
  EXPECT_EQ(stopped.wait(10s), 0) << stopped.output();
  const auto kill_time = std::chrono::steady_clock::now();
  killed.signal(SIGKILL);
  ASSERT_TRUE(monitor.wait_for_output("helix-smoother: LOST (no heartbeat for", 10s))
      << monitor.output();
  const auto detected = std::chrono::steady_clock::now() - kill_time;
  std::printf("LOST reported %.2f s after kill -9\n",
              std::chrono::duration<double>(detected).count());
  EXPECT_GT(detected, 1200ms) << monitor.output();
  EXPECT_LT(detected, 3500ms) << monitor.output();
  std::this_thread::sleep_for(1s);
  EXPECT_EQ(monitor.output().find("helix-sim/calm: LOST"), std::string::npos) << monitor.output();
  monitor.terminate();
  EXPECT_EQ(monitor.wait(10s), 0) << monitor.output();
}

struct BadInput {
  std::vector<std::string> args;
  std::map<std::string, std::string> extra_env;
  std::string message;
};

void expect_rejected(const BadInput& bad, int domain) {
  auto env = isolated_dds_env(domain);
  for (const auto& [k, v] : bad.extra_env) {
    env[k] = v;
  }
  std::vector<std::string> argv{kHelix};
  argv.insert(argv.end(), bad.args.begin(), bad.args.end());
  Process p(argv, env);
  const int status = p.wait(30s);
  EXPECT_NE(status, 0) << p.output();
  EXPECT_LT(status, 128) << "crashed (signal): " << p.output();
  EXPECT_NE(p.output().find(bad.message), std::string::npos)
      << "expected '" << bad.message << "' in:\n"
      << p.output();
}

TEST(DdsLayerBadInput, UnknownWriterProfileIsNamed) {
  expect_rejected({{"dds", "ping", "--writer-profile", "helix.nope.writer"},
                   {},
                   "unknown data-writer QoS profile 'helix.nope.writer'"},
                  106);
}

TEST(DdsLayerBadInput, UnknownParticipantProfileIsNamed) {
  expect_rejected({{"dds", "ping", "--participant-profile", "nobody"},
                   {},
                   "unknown participant QoS profile 'nobody'"},
                  107);
}

TEST(DdsLayerBadInput, MalformedXmlProfileFileIsNamed) {
  const std::string file = temp_file("<dds><profiles><participant profile_name=\"x\"></dds>");
  expect_rejected({{"dds", "ping", "--qos-file", file}, {}, "'" + file + "' is malformed"}, 108);
  std::remove(file.c_str());
}

TEST(DdsLayerBadInput, MissingProfileFileIsNamed) {
  expect_rejected({{"dds", "ping", "--qos-file", "/nonexistent/helix.xml"},
                   {},
                   "'/nonexistent/helix.xml' (from the command line) does not exist"},
                  109);
}

TEST(DdsLayerBadInput, OutOfRangeDomainIdIsNamed) {
  expect_rejected({{"dds", "ping", "--domain", "233"},
                   {},
                   "domain id 233 from the command line is out of range 0..232"},
                  110);
  expect_rejected({{"dds", "ping", "--domain", "-1"}, {}, "out of range 0..232"}, 110);
}

TEST(DdsLayerBadInput, NonNumericDomainIdFromEnvironmentIsNamed) {
  expect_rejected({{"dds", "ping"},
                   {{"HELIX_DOMAIN_ID", "seven"}},
                   "domain id 'seven' from HELIX_DOMAIN_ID is not an integer"},
                  111);
}

TEST(CliBadInput, UnknownSubcommandIsNamed) {
  expect_rejected({{"frobnicate"}, {}, "frobnicate"}, 112);
}

TEST(CliBadInput, UnknownOptionIsNamed) {
  expect_rejected({{"kinematics", "helix", "--speed", "20", "--wobble", "3"}, {}, "--wobble"}, 112);
}

}  // namespace
