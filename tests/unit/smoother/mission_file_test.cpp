// The mission file: the shipped reference mission loads and plans; errors name the field.
#include <gtest/gtest.h>

#include <string>

#include "smoother/mission_file.hpp"
#include "smoother/smoother.hpp"
#include "test_support.hpp"

namespace helix::smoother::test {
namespace {

TEST(MissionFile, ReferenceMissionLoadsAndPlans) {
  const MissionFile file = load_mission_file(std::string(HELIX_MISSIONS_DIR) + "/reference.yaml");
  EXPECT_EQ(file.name, "reference");
  ASSERT_EQ(file.waypoints_ned.size(), 4u);
  EXPECT_EQ(file.waypoints_ned[1], Vec3d(1500, 0, -30));
  EXPECT_EQ(file.speeds, (std::vector<double>{30, 30, 30}));
  EXPECT_EQ(file.initial_speed, 20.0);
  EXPECT_EQ(file.final_speed, 20.0);
  EXPECT_EQ(file.options.mode, PlanningMode::kCompatibilized);
  Smoother smoother(kinematic_library(true));
  EXPECT_TRUE(smoother.plan(file.mission(), file.options).ok()) << smoother.status().reason.data();
}

void expect_error(const std::string& yaml, const std::string& words) {
  try {
    parse_mission(yaml, "m.yaml");
    ADD_FAILURE() << "accepted: " << yaml;
  } catch (const MissionFileError& e) {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST(MissionFile, ErrorsNameTheField) {
  const std::string ok = "waypoints: [[0, 0, 0], [100, 0, 0]]\nspeeds: 30\n";
  EXPECT_EQ(parse_mission(ok).speeds.size(), 1u);
  EXPECT_EQ(parse_mission("waypoints: [[0,0,0],[1,0,0],[2,1,0]]\nspeeds: 20\n").speeds,
            (std::vector<double>{20, 20}));
  expect_error("waypoints: [[0, 0], [100, 0, 0]]\nspeeds: 30\n", "m.yaml: waypoints[0]");
  expect_error("waypoints: [[0, 0, x], [100, 0, 0]]\nspeeds: 30\n", "waypoints[0][2]");
  expect_error(ok + "speedz: 3\n", "speedz: unknown field");
  expect_error(ok + "mode: fast\n", "mode");
  expect_error(ok + "strategy: best\n", "strategy");
  // Was "yaml-cpp: error at line 1, column 7: bad conversion", naming neither file nor field.
  expect_error(ok + "name: [a, b]\n", "m.yaml: name: expected a text, got a list or a map");
  expect_error(ok + "mode: {a: 1}\n", "m.yaml: mode: expected a text");
  expect_error(ok + "hover_start: maybe\n", "hover_start");
  expect_error(ok + "sample_period: 0\n", "sample_period");
  expect_error("waypoints: [[0,0,0],[1,0,0],[2,1,0]]\nspeeds: [20, 20, 20]\n",
               "speeds: expected 2");
  expect_error("waypoints: [[0,0,0]]\nspeeds: 20\n", "waypoints: need at least 2");
  expect_error("[1, 2", "not valid YAML");
  expect_error(ok + "waypoints: [[0, 0, 0], [0, 500, 0]]\n", "m.yaml: waypoints: duplicate key");
  try {
    load_mission_file("/nonexistent/mission.yaml");
    ADD_FAILURE();
  } catch (const MissionFileError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/mission.yaml: cannot open"),
              std::string::npos);
  }
}

}  // namespace
}  // namespace helix::smoother::test
