// Bad requests: each is rejected with its error and a reason naming the problem, never a crash.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "smoother/mission_check.hpp"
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
  // Was "internal: the primitive chain ends ... m from the last way-point", a 300-digit number.
  expect_rejected(s, {{Vec3d(0, 0, 0), Vec3d(1e300, 0, 0)}, {30}}, PlanError::kBadWaypoint,
                  "way-point 1: a coordinate of 1e+300 m, beyond the 1e+07 m of a local NED frame");
  expect_rejected(s, {{Vec3d(0, 0, 0), Vec3d(1000, 0, -1.5e7)}, {30}}, PlanError::kBadWaypoint,
                  "way-point 1: a coordinate of 1.5e+07 m");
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

// Found by fuzzing PathRequest: a sample period of 5e-320 s (positive, so accepted) made the
// sample count infinite and its cast to long undefined; now it is the capacity's answer.
TEST(SmootherRejects, ATinySamplePeriodIsACapacityErrorNotAnOverflow) {
  const Case two{{Vec3d(0, 0, 0), Vec3d(800, 0, 0)}, {20}};
  Smoother s(kinematic_library(false));
  PlanOptions tiny;
  tiny.sample_period = 5.1857130187497237e-320;
  expect_rejected(s, two, PlanError::kCapacity, "sample capacity exceeded", tiny);
}

// The mission's own checks come before those against the library: a 25 m/s segment (no such
// trim) followed by a duplicate way-point, or by a reversal, is rejected for the duplicate or the
// reversal, and check_mission finds them without a library.
TEST(SmootherRejects, MissionChecksComeBeforeTheLibrary) {
  Smoother s(kinematic_library(false));
  const Case duplicate{{Vec3d(0, 0, 0), Vec3d(1000, 0, 0), Vec3d(1000, 0, 0)}, {25, 30}};
  expect_rejected(s, duplicate, PlanError::kDuplicateWaypoint,
                  "way-point 2 duplicates way-point 1");
  const Case reversal{{Vec3d(0, 0, 0), Vec3d(1000, 0, 0), Vec3d(0, 0, 0)}, {25, 30}};
  expect_rejected(s, reversal, PlanError::kReversal, "way-point 1: 180 degree reversal");

  Mission m;
  m.waypoints_ned = duplicate.waypoints;
  m.speeds = duplicate.speeds;
  const PlanStatus checked = check_mission(m, {}, 64);
  EXPECT_FALSE(checked.ok());
  EXPECT_EQ(checked.error, PlanError::kDuplicateWaypoint);
  EXPECT_EQ(checked.waypoint, 2);
  const std::vector<Vec3d> straight = {Vec3d(0, 0, 0), Vec3d(1000, 0, 0)};
  const std::vector<double> unknown = {25};
  m.waypoints_ned = straight;
  m.speeds = unknown;
  const PlanStatus passed = check_mission(m, {}, 64);
  EXPECT_TRUE(passed.ok()) << passed.reason.data();
  EXPECT_EQ(passed.error, PlanError::kNone);
  EXPECT_EQ(passed.reason[0], '\0');
  EXPECT_EQ(check_mission(m, {}, 1).error, PlanError::kCapacity);
}

}  // namespace
}  // namespace helix::smoother::test
