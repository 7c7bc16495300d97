// The three deployments of docs/deploy.md, each joining a ground station and a vehicle that are
// network namespaces of their own (test_network.hpp), reached only by veth links to a bridge: a
// library server on one, `helix library fetch` on the other. (1) simple discovery with a
// multicast route; (2) the Discovery Server with no multicast route (and a control: without the
// server's address they never meet); (3) static unicast peers, the shipped site file with its
// example addresses replaced. Prints how soon the vehicle had the library.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "executables.hpp"
#include "process.hpp"
#include "test_network.hpp"

using helix::test::isolated_dds_env;
using helix::test::Process;
using helix::test::TestNetwork;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

using namespace helix::test::executables;

namespace {

// Skips the test where network namespaces cannot be made.
#define SKIP_WITHOUT(net)                                                               \
  if (!(net).ok()) {                                                                    \
    GTEST_SKIP() << "cannot make network namespaces here (needs root and `ip netns`): " \
                 << (net).error();                                                      \
  }

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// A library server on the ground station and `helix library fetch` on the vehicle, in
// namespaces of their own, under one deployment's environment.
void expect_fetch_across(TestNetwork& net, std::map<std::string, std::string> ground_env,
                         std::map<std::string, std::string> vehicle_env, const std::string& what) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("helix-hosts-fetch-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string library = (dir / "kinematic.helixlib").string();
  Process make({kHelix, "library", "kinematic", "--out", library}, {});
  ASSERT_EQ(make.wait(60s), 0) << make.output();
  Process server(net.in("ground", {kLibraryServer, "--library", library, "--vehicle",
                                   kSource + "/libcore/vehicle/data/lynx.yaml"}),
                 ground_env);
  const auto start = Clock::now();
  Process fetch(net.in("vehicle", {kHelix, "library", "fetch", "--timeout", "20", "--out",
                                   (dir / "fetched.helixlib").string()}),
                vehicle_env);
  EXPECT_EQ(fetch.wait(40s), 0) << what << "\n" << fetch.output() << server.output();
  EXPECT_NE(fetch.output().find("fetched 'kinematic' revision 1"), std::string::npos)
      << what << "\n"
      << fetch.output();
  std::printf("%s: the vehicle fetched the ground station's library in %.2f s\n", what.c_str(),
              seconds_since(start));
  server.terminate();
  EXPECT_EQ(server.wait(20s), 0) << server.output();
  std::filesystem::remove_all(dir);
}

// Deployment 1: simple discovery, multicast on the LAN, nothing configured but the domain.
TEST(Hosts, DeploymentOneSimpleDiscoveryOnALan) {
  TestNetwork net(151, {"ground", "vehicle"}, /*multicast=*/true);
  SKIP_WITHOUT(net);
  const auto env = isolated_dds_env(151);
  expect_fetch_across(net, env, env, "simple discovery");
}

// Deployment 2: the Discovery Server on a host of its own; no multicast route at all.
TEST(Hosts, DeploymentTwoDiscoveryServer) {
  TestNetwork net(152, {"ground", "vehicle", "discovery"}, /*multicast=*/false);
  SKIP_WITHOUT(net);
  auto env = isolated_dds_env(152);
  env["ROS_DISCOVERY_SERVER"] = net.address("discovery") + ":11811";
  // The server itself, not the `fastdds discovery` wrapper (its child outlives the wrapper).
  Process discovery(net.in("discovery", {helix::test::program("fast-discovery-server"), "-i", "0",
                                         "-l", net.address("discovery"), "-p", "11811"}),
                    env);
  ASSERT_TRUE(discovery.wait_for_output("Server is running", 20s)) << discovery.output();
  expect_fetch_across(net, env, env, "discovery server");
  // Control: without the server's address (and no multicast) the two never meet.
  Process alone(
      net.in("vehicle", {kHelix, "library", "fetch", "--timeout", "3", "--out",
                         std::filesystem::temp_directory_path() / "helix-never.helixlib"}),
      isolated_dds_env(152));
  EXPECT_NE(alone.wait(20s), 0) << alone.output();
}

// Deployment 3: static unicast peers, deploy/hosts/static-peers.xml with its example addresses
// replaced by the namespaces', each host its own profile; no multicast route at all.
TEST(Hosts, DeploymentThreeStaticPeers) {
  TestNetwork net(153, {"ground", "vehicle"}, /*multicast=*/false);
  SKIP_WITHOUT(net);
  const auto site = std::filesystem::temp_directory_path() /
                    ("helix-static-peers-" + std::to_string(getpid()) + ".xml");
  {
    std::ifstream in(kSource + "/deploy/hosts/static-peers.xml");
    std::stringstream text;
    text << in.rdbuf();
    std::string xml = text.str();
    for (const auto& [from, to] :
         {std::pair<std::string, std::string>{"10.0.0.1", net.address("ground")},
          {"10.0.0.2", net.address("vehicle")}}) {
      for (auto at = xml.find(from); at != std::string::npos; at = xml.find(from, at + to.size())) {
        xml.replace(at, from.size(), to);
      }
    }
    std::ofstream(site) << xml;
  }
  auto ground = isolated_dds_env(153);
  ground["SKIP_DEFAULT_XML_FILE"] = "";
  ground["FASTRTPS_DEFAULT_PROFILES_FILE"] = site.string();
  auto vehicle = ground;
  ground["HELIX_PARTICIPANT_PROFILE"] = "helix.participant.ground";
  vehicle["HELIX_PARTICIPANT_PROFILE"] = "helix.participant.vehicle";
  expect_fetch_across(net, ground, vehicle, "static peers");
  std::filesystem::remove(site);
}

}  // namespace
