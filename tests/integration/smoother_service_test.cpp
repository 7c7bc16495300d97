// helix-smoother over real DDS, fed by helix-library-server: a path request published by a
// separate process comes back as a planned trajectory; a bad request comes back rejected with
// its reason; a mission file sent as a request plans exactly as `helix plan` plans the file.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>

#include "executables.hpp"
#include "process.hpp"

using helix::test::isolated_dds_env;
using helix::test::Process;
using namespace std::chrono_literals;

using namespace helix::test::executables;

namespace {

constexpr int kDomain = 125;

// The reference mission of section IV-C (deploy/missions/reference.yaml): accelerate 20 -> 30
// m/s, climb 30 m, two 90 degree right turns, descend 30 m, decelerate to 20 m/s.
const std::string kReference = "0,0,0;1500,0,-30;1500,1000,-30;0,1000,0";
const std::string kReferenceSpeeds = "30,30,30";

// The number after the first `label` in `out` (-1 when absent).
double number_after(const std::string& out, const std::string& label) {
  const auto at = out.find(label);
  if (at == std::string::npos) {
    return -1.0;
  }
  std::stringstream ss(out.substr(at + label.size()));
  double value = -1.0;
  ss >> value;
  return value;
}

// A field of helix_path_client's answer line, "name value".
double field(const std::string& out, const std::string& name) {
  return number_after(out, name + " ");
}

// A number of `helix plan --json` output, "\"key\": value".
double json_number(const std::string& out, const std::string& key) {
  return number_after(out, "\"" + key + "\": ");
}

std::size_t count(const std::string& out, const std::string& what) {
  std::size_t n = 0;
  for (auto at = out.find(what); at != std::string::npos; at = out.find(what, at + 1)) ++n;
  return n;
}

TEST(SmootherService, PlansRequestsAndRejectsBadOnes) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("helix-smoother-test-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string library = (dir / "kinematic.helixlib").string();
  {
    Process make({kHelix, "library", "kinematic", "--out", library}, isolated_dds_env(kDomain));
    ASSERT_EQ(make.wait(60s), 0) << make.output();
  }
  Process smoother({kSmoother}, isolated_dds_env(kDomain));
  Process server({kLibraryServer, "--library", library, "--vehicle",
                  kSource + "/libcore/vehicle/data/lynx.yaml"},
                 isolated_dds_env(kDomain));
  ASSERT_TRUE(smoother.wait_for_output("using library", 30s))
      << smoother.output() << server.output();

  Process good({kPathClient, "--request-id", "7", "--waypoints", kReference, "--speeds",
                kReferenceSpeeds, "--initial-speed", "20", "--final-speed", "20"},
               isolated_dds_env(kDomain));
  EXPECT_EQ(good.wait(30s), 0) << good.output();
  EXPECT_NE(good.output().find("status ACCEPTED"), std::string::npos)
      << good.output() << smoother.output();
  // Goal samples are continuous: consecutive samples are one sample period of flight apart.
  EXPECT_GT(field(good.output(), "samples"), 1000.0) << good.output();
  EXPECT_LT(field(good.output(), "max_step"), 1.05) << good.output();
  EXPECT_GT(field(good.output(), "max_step"), 0.95) << good.output();

  // Every field of the mission file crosses DDS (hover_time included): the same plan as the
  // CLI's, to the last digit.
  const std::string hover_mission = kSource + "/deploy/missions/hover-ends.yaml";
  Process from_file({kHelix, "plan", "--library", library, "--mission", hover_mission, "--json"},
                    isolated_dds_env(kDomain));
  ASSERT_EQ(from_file.wait(60s), 0) << from_file.output();
  Process from_request({kPathClient, "--request-id", "10", "--mission", hover_mission},
                       isolated_dds_env(kDomain));
  EXPECT_EQ(from_request.wait(30s), 0) << from_request.output();
  ASSERT_NE(from_request.output().find("status ACCEPTED"), std::string::npos)
      << from_request.output() << smoother.output();
  EXPECT_EQ(field(from_request.output(), "hover"), 10.0) << from_request.output();
  EXPECT_EQ(field(from_request.output(), "duration"), json_number(from_file.output(), "total_time"))
      << from_request.output();
  EXPECT_EQ(field(from_request.output(), "max_load_factor"),
            json_number(from_file.output(), "max_load_factor"))
      << from_request.output();
  EXPECT_EQ(field(from_request.output(), "samples"),
            static_cast<double>(count(from_file.output(), "\"load_factor\":")))
      << from_request.output();

  Process unknown_speed(
      {kPathClient, "--request-id", "8", "--waypoints", "0,0,0;500,0,0", "--speeds", "27"},
      isolated_dds_env(kDomain));
  EXPECT_EQ(unknown_speed.wait(30s), 0) << unknown_speed.output();
  EXPECT_NE(unknown_speed.output().find("status REJECTED"), std::string::npos)
      << unknown_speed.output();
  EXPECT_NE(unknown_speed.output().find("27"), std::string::npos) << unknown_speed.output();

  Process one_point({kPathClient, "--request-id", "9", "--waypoints", "0,0,0", "--speeds", ""},
                    isolated_dds_env(kDomain));
  EXPECT_EQ(one_point.wait(30s), 0) << one_point.output();
  EXPECT_NE(one_point.output().find("status REJECTED"), std::string::npos) << one_point.output();

  smoother.terminate();
  server.terminate();
  EXPECT_EQ(smoother.wait(20s), 0) << smoother.output();
  EXPECT_EQ(server.wait(20s), 0) << server.output();
  std::filesystem::remove_all(dir);
}

TEST(SmootherService, RejectsRequestsBeforeAnyLibrary) {
  Process smoother({kSmoother}, isolated_dds_env(126));
  ASSERT_TRUE(smoother.wait_for_output("waiting for a motion library", 30s)) << smoother.output();
  Process client(
      {kPathClient, "--request-id", "1", "--waypoints", "0,0,0;500,0,0", "--speeds", "20"},
      isolated_dds_env(126));
  EXPECT_EQ(client.wait(30s), 0) << client.output();
  EXPECT_NE(client.output().find("status REJECTED reason no motion library received yet"),
            std::string::npos)
      << client.output();
  smoother.terminate();
  EXPECT_EQ(smoother.wait(20s), 0) << smoother.output();
}

}  // namespace
