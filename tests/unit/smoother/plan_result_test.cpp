// The plan's derived results against independent references: each primitive's exit pose against
// the numerically integrated trim / the maneuver's stored history, each decision's cost against
// the durations and switching points of its primitives, the maximum load factor against the
// coordinated-turn closed form n = 1 / cos(phi) and the samples themselves.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "plan_checks.hpp"
#include "smoother/smoother.hpp"
#include "test_support.hpp"

namespace helix::smoother::test {
namespace {

// Exit poses: the position against exit_position (Simpson-integrated trims, the maneuver's last
// sample rotated into place), the track against the exit velocity, and chained exactly: a
// primitive starts where the one before ends, and the last ends at W_n.
void check_exits(const Smoother& smoother, const Mission& mission) {
  const auto prims = smoother.primitives();
  ASSERT_FALSE(prims.empty());
  for (std::size_t k = 0; k < prims.size(); ++k) {
    const PlannedPrimitive& p = prims[k];
    EXPECT_LT((p.r_ned_exit - exit_position(p)).norm(), 1e-6) << "primitive " << k;
    const Vec3d v = boundary_velocity(p, true);
    if (std::hypot(v.x(), v.y()) > 1.0) {
      EXPECT_NEAR(kinematics::wrap_angle(p.chi_exit - std::atan2(v.y(), v.x())), 0.0, 1e-9)
          << "primitive " << k;
    }
    if (k + 1 < prims.size()) {
      EXPECT_EQ(p.r_ned_exit, prims[k + 1].r_ned_entry) << "primitive " << k;
      EXPECT_EQ(p.chi_exit, prims[k + 1].chi_entry) << "primitive " << k;
    }
  }
  EXPECT_LT((prims.back().r_ned_exit - mission.waypoints_ned.back()).norm(), 1e-3);
}

// Cost: minimum time is the duration of the decision's primitives; minimum deviation is
// xi^2 + eta^2 with xi, eta measured from W_r along the tracks to the switching points (42).
void check_costs(const Smoother& smoother, const Mission& mission) {
  const auto prims = smoother.primitives();
  const auto& w = mission.waypoints_ned;
  auto tangent = [&](std::size_t r) {
    const Vec3d d = w[r + 1] - w[r];
    return Vec3d(d.x(), d.y(), 0.0).normalized();
  };
  for (std::size_t r = 1; r + 1 < w.size(); ++r) {
    const WaypointDecision& d = smoother.decisions()[r];
    if (d.action != Action::kTurn && d.action != Action::kSpiral) continue;
    const PlannedPrimitive& first = prims[d.first_primitive];
    const PlannedPrimitive& last = prims[d.first_primitive + d.primitive_count - 1];
    if (d.strategy == Strategy::kMinimumTime) {
      double duration = 0.0;
      for (int k = 0; k < d.primitive_count; ++k) duration += prims[d.first_primitive + k].duration;
      EXPECT_NEAR(d.cost(), duration, 1e-9) << "way-point " << r;
    } else {
      const double xi = (w[r] - first.r_ned_entry).dot(tangent(r - 1));
      const double eta = (exit_position(last) - w[r]).dot(tangent(r));
      EXPECT_NEAR(d.cost(), xi * xi + eta * eta, 1e-3 * (1.0 + d.cost())) << "way-point " << r;
    }
  }
}

TEST(PlanResult, ExitPosesAndCostsOfTheReferenceMissionInEveryMode) {
  const RandomMission reference = reference_mission();
  Smoother smoother(kinematic_library(false));
  for (PlanningMode mode : {PlanningMode::kCompatibilized, PlanningMode::kInstantSwitch,
                            PlanningMode::kCosineInterpolation}) {
    for (Strategy strategy : {Strategy::kMinimumTime, Strategy::kMinimumDeviation}) {
      PlanOptions options;
      options.mode = mode;
      options.strategy = strategy;
      const PlanStatus& status = smoother.plan(reference.mission(), options);
      ASSERT_TRUE(status.ok()) << status.reason.data();
      check_exits(smoother, reference.mission());
      if (mode == PlanningMode::kCompatibilized) check_costs(smoother, reference.mission());
    }
  }
}

TEST(PlanResult, ExitPosesAndCostsOfRandomMissions) {
  std::mt19937_64 rng(2007);
  Smoother smoother(kinematic_library(false));
  int planned = 0;
  for (int i = 0; i < 100; ++i) {
    const RandomMission m = random_mission(rng);
    PlanOptions options;
    options.strategy = i % 2 ? Strategy::kMinimumDeviation : Strategy::kMinimumTime;
    if (!smoother.plan(m.mission(), options).ok()) continue;
    ++planned;
    check_exits(smoother, m.mission());
    check_costs(smoother, m.mission());
  }
  EXPECT_GT(planned, 50);
}

TEST(PlanResult, MaxLoadFactorIsTheCoordinatedTurnsAndThatOfTheSamples) {
  const auto& lib = kinematic_library(false);
  const RandomMission reference = reference_mission();
  Smoother smoother(lib);
  ASSERT_TRUE(smoother.plan(reference.mission()).ok());
  double of_samples = 0.0;
  for (const GoalSample& g : smoother.samples()) of_samples = std::max(of_samples, g.load_factor);
  EXPECT_EQ(smoother.max_load_factor(), of_samples);
  // Every turn trim flown is sampled: n >= 1 / cos(phi_T) of the steepest; and the samples never
  // exceed what the library says of the primitives flown.
  double steepest_turn = 1.0;
  double library_bound = 0.0;
  for (const PlannedPrimitive& p : smoother.primitives()) {
    if (p.kind == PrimitiveKind::kTrim) {
      if (p.duration > 0.2) {
        steepest_turn = std::max(steepest_turn, 1.0 / std::cos(p.trim->attitude.phi));
      }
      library_bound = std::max(library_bound, p.trim->load_factor);
    } else {
      library_bound = std::max(library_bound, p.maneuver->max_load_factor);
    }
  }
  EXPECT_GT(steepest_turn, 1.05);  // the reference mission turns
  EXPECT_GE(smoother.max_load_factor(), steepest_turn - 1e-9);
  EXPECT_LE(smoother.max_load_factor(), library_bound + 1e-9);
}

TEST(PlanResult, MaxLoadFactorOfStraightLevelFlightIsOne) {
  const std::vector<Vec3d> w = {Vec3d(0, 0, 0), Vec3d(2000, 0, 0), Vec3d(4000, 0, 0)};
  const std::vector<double> speeds = {30.0, 30.0};
  Mission mission;
  mission.waypoints_ned = w;
  mission.speeds = speeds;
  Smoother smoother(kinematic_library(false));
  ASSERT_TRUE(smoother.plan(mission).ok());
  EXPECT_NEAR(smoother.max_load_factor(), 1.0, 1e-12);
  PlanOptions unsampled;
  unsampled.sample = false;
  ASSERT_TRUE(smoother.plan(mission, unsampled).ok());
  EXPECT_TRUE(std::isnan(smoother.max_load_factor()));
}

}  // namespace
}  // namespace helix::smoother::test
