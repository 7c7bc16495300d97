// Bad requests: each is rejected with its error and a reason naming the problem, never a crash.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "smoother/smoother.hpp"
#include "test_support.hpp"

namespace helix::smoother::test {
namespace {

struct Case {
  std::vector<Vec3d> waypoints;
  std::vector<double> speeds;
  double initial_speed = std::numeric_limits<double>::quiet_NaN();
};

void expect_rejected(Smoother& smoother, const Case& c, PlanError error, const std::string& words,
                     const PlanOptions& options = {}) {
  Mission m;
  m.waypoints_ned = c.waypoints;
  m.speeds = c.speeds;
  m.initial_speed = c.initial_speed;
  const PlanStatus& status = smoother.plan(m, options);
  EXPECT_FALSE(status.ok());
  EXPECT_EQ(status.error, error) << status.reason.data();
  EXPECT_NE(std::string(status.reason.data()).find(words), std::string::npos)
      << status.reason.data();
  EXPECT_TRUE(smoother.primitives().empty());
  EXPECT_TRUE(smoother.samples().empty());
}

TEST(SmootherRejects, BadInput) {
  Smoother s(kinematic_library(false));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  expect_rejected(s, {{Vec3d(0, 0, 0)}, {}}, PlanError::kTooFewWaypoints, "at least 2");
  expect_rejected(s, {{}, {}}, PlanError::kTooFewWaypoints, "at least 2");
  expect_rejected(s, {{Vec3d(0, 0, 0), Vec3d(nan, 0, 0)}, {30}}, PlanError::kBadWaypoint,
                  "way-point 1 is not finite");
  expect_rejected(s, {{Vec3d(0, 0, 0), Vec3d(1000, 0, 0), Vec3d(1000, 0, 0)}, {30, 30}},
                  PlanError::kDuplicateWaypoint, "duplicates");
  expect_rejected(s, {{Vec3d(0, 0, 0), Vec3d(0, 0, -50)}, {30}}, PlanError::kVerticalSegment,
                  "vertical");
  expect_rejected(s, {{Vec3d(0, 0, 0), Vec3d(1000, 0, 0), Vec3d(0, 0, 0)}, {30, 30}},
                  PlanError::kReversal, "180 degree");
  // An acceleration of 20 -> 40 m/s (~460 m) on a 100 m segment.
  expect_rejected(s, {{Vec3d(0, 0, 0), Vec3d(100, 0, 0)}, {40}, 20.0}, PlanError::kTooClose,
                  "too short for its transitions");
  expect_rejected(s, {{Vec3d(0, 0, 0), Vec3d(1000, 0, 0)}, {25}}, PlanError::kUnknownSpeed,
                  "25 m/s");
  expect_rejected(s, {{Vec3d(0, 0, 0), Vec3d(1000, 0, 0)}, {nan}}, PlanError::kUnknownSpeed,
                  "speed");
  expect_rejected(s, {{Vec3d(0, 0, 0), Vec3d(1000, 0, 0)}, {30, 30}}, PlanError::kBadOptions,
                  "one speed per segment");
  // 1 m of climb: the climb maneuvers alone climb more (sign condition below (49)).
  expect_rejected(s, {{Vec3d(0, 0, 0), Vec3d(3000, 0, -1)}, {30}}, PlanError::kAltitudeUnreachable,
                  "altitude change");
  // 300 m of climb over 500 m and no way-point after it for a spiral.
  expect_rejected(s, {{Vec3d(0, 0, 0), Vec3d(500, 0, -300)}, {30}}, PlanError::kTooClose,
                  "climb/descent");
  PlanOptions bad_period;
  bad_period.sample_period = 0.0;
  expect_rejected(s, {{Vec3d(0, 0, 0), Vec3d(1000, 0, 0)}, {30}}, PlanError::kBadOptions,
                  "sample period", bad_period);
}

TEST(SmootherRejects, WayPointsTooCloseForAnyTurn) {
  // Closely spaced way-points always fit the loops of Fig 2 (xi, eta < 0) when the library turns
  // both ways; without its left-turn maneuvers, a 90 degree right turn on a 40 m square fits
  // nothing: the right turns need xi ~ R > 40 m and there is no opposite turn.
  library::MotionLibrary lib = kinematic_library(false);
  std::erase_if(lib.maneuvers, [](const library::Maneuver& m) {
    return m.name.find("turn_left") != std::string::npos;
  });
  Smoother s(lib);
  expect_rejected(
      s, {{Vec3d(0, 0, 0), Vec3d(40, 0, 0), Vec3d(40, 40, 0), Vec3d(0, 40, 0)}, {30, 30, 30}},
      PlanError::kTooClose, "way-points too close");
}

TEST(SmootherRejects, LibraryWithoutClimbs) {
  KinematicLibraryOptions options;
  options.climb_rates.clear();
  options.spiral_climb_rates.clear();
  const library::MotionLibrary lib = build_kinematic_library(options);
  Smoother s(lib);
  expect_rejected(s, {{Vec3d(0, 0, 0), Vec3d(3000, 0, -50), Vec3d(3000, 3000, -50)}, {30, 30}},
                  PlanError::kAltitudeUnreachable, "cannot be reached");
}

TEST(SmootherRejects, CapacitiesExceeded) {
  const Case four{{Vec3d(0, 0, 0), Vec3d(2000, 0, 0), Vec3d(2000, 2000, 0), Vec3d(0, 2000, 0)},
                  {30, 30, 30}};
  Smoother few_waypoints(kinematic_library(false), Capacities{3, 100, 100000});
  expect_rejected(few_waypoints, four, PlanError::kCapacity, "capacity");
  Smoother few_primitives(kinematic_library(false), Capacities{8, 4, 100000});
  expect_rejected(few_primitives, four, PlanError::kCapacity, "primitive capacity");
  Smoother few_samples(kinematic_library(false), Capacities{8, 100, 10});
  expect_rejected(few_samples, four, PlanError::kCapacity, "sample capacity");
  // The same smoother plans again after a rejection.
  Mission m;
  m.waypoints_ned = four.waypoints;
  m.speeds = four.speeds;
  PlanOptions no_samples;
  no_samples.sample = false;
  EXPECT_TRUE(few_samples.plan(m, no_samples).ok());
}

}  // namespace
}  // namespace helix::smoother::test
