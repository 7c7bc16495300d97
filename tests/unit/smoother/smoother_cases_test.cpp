// Constructed cases: the section IV-C reference mission in all three modes, the two strategies
// picking different turns, the opposite turn of Fig 2, primitive 3, hover ends, baselines.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "plan_checks.hpp"
#include "smoother/baselines.hpp"
#include "smoother/fillet.hpp"

namespace helix::smoother::test {
namespace {

// Total duration of the primitives of way-point r's transition.
double transition_duration(const Smoother& s, int r) {
  const WaypointDecision& d = s.decisions()[r];
  double total = 0.0;
  for (int k = 0; k < d.primitive_count; ++k)
    total += s.primitives()[d.first_primitive + k].duration;
  return total;
}

TEST(SmootherCases, ReferenceMissionCompatibilized) {
  const RandomMission rm = reference_mission();
  const Mission mission = rm.mission();
  const auto& lib = kinematic_library(true);
  Smoother smoother(lib);
  const PlanStatus& status = smoother.plan(mission);
  ASSERT_TRUE(status.ok()) << status.reason.data();
  const Closure c = check_plan(smoother, mission, lib);
  EXPECT_LT(c.position, 1e-3);
  EXPECT_LT(c.segment, 1e-3);
  EXPECT_LT(c.track, 1e-9);
  EXPECT_LT(check_samples(smoother.samples()), 1e-3);
  const auto prims = smoother.primitives();
  // Accelerate 20 -> 30 first, decelerate 30 -> 20 last.
  ASSERT_EQ(prims.front().kind, PrimitiveKind::kManeuver);
  EXPECT_EQ(prims.front().role, Role::kSpeedChange);
  EXPECT_EQ(lib.find_trim(prims.front().maneuver->from_trim)->speed(), 20.0);
  EXPECT_EQ(lib.find_trim(prims.front().maneuver->to_trim)->speed(), 30.0);
  EXPECT_EQ(prims.back().role, Role::kSpeedChange);
  EXPECT_EQ(lib.find_trim(prims.back().maneuver->to_trim)->speed(), 20.0);
  // Climb on the first segment, descend on the last (primitive 2).
  EXPECT_NE(smoother.segments()[0].climb_trim, library::kNoId);
  EXPECT_GT(lib.find_trim(smoother.segments()[0].climb_trim)->climb_rate(), 0.0);
  EXPECT_LT(lib.find_trim(smoother.segments()[2].climb_trim)->climb_rate(), 0.0);
  // Two right turns of 90 degrees at the maximum turn rate of the library at 30 m/s.
  double max_rate = 0.0;
  for (const auto& t : lib.trims) {
    if (std::abs(t.speed() - 30.0) < 1e-9 && t.is_level())
      max_rate = std::max(max_rate, t.turn_rate());
  }
  for (int r : {1, 2}) {
    const WaypointDecision& d = smoother.decisions()[r];
    EXPECT_EQ(d.action, Action::kTurn);
    EXPECT_EQ(d.why, Why::kMinimumTime);
    EXPECT_NEAR(d.delta_chi_flown, kinematics::kPi / 2, 1e-12);
    EXPECT_EQ(lib.find_trim(d.turn_trim)->turn_rate(), max_rate);
    EXPECT_GT(d.candidates_evaluated, 0);
    EXPECT_GT(d.candidates_feasible, 0);
  }
  // Ends at the last way-point, at rest in the time the primitives sum to.
  EXPECT_LT((smoother.samples().back().r_ned - mission.waypoints_ned.back()).norm(), 1e-6);
  double sum = 0.0;
  for (const auto& p : prims) sum += p.duration;
  EXPECT_NEAR(smoother.total_time(), sum, 1e-9);
  // The load factor never exceeds the steepest turn's.
  double n_max = 0.0;
  for (const auto& s : smoother.samples()) n_max = std::max(n_max, s.load_factor);
  EXPECT_LT(n_max, 1.0 / std::cos(deg(30.0)) + 1e-6);
}

TEST(SmootherCases, ReferenceMissionBaselines) {
  const RandomMission rm = reference_mission();
  const Mission mission = rm.mission();
  const auto& lib = kinematic_library(true);
  Smoother smoother(lib);
  for (PlanningMode mode : {PlanningMode::kInstantSwitch, PlanningMode::kCosineInterpolation}) {
    PlanOptions options;
    options.mode = mode;
    options.cosine_support = 2.0;
    const PlanStatus& status = smoother.plan(mission, options);
    ASSERT_TRUE(status.ok()) << to_string(mode) << ": " << status.reason.data();
    for (const auto& p : smoother.primitives()) EXPECT_EQ(p.kind, PrimitiveKind::kTrim);
    const Closure c = check_plan(smoother, mission, lib);
    EXPECT_LT(c.position, 1e-3) << to_string(mode);
    EXPECT_LT(c.segment, 1e-3) << to_string(mode);
    // The instant plan's turns are arcs tangent to both segments: xi = eta = R tan(45 deg).
    const WaypointDecision& d = smoother.decisions()[1];
    const library::Trim& tj = *lib.find_trim(d.turn_trim);
    EXPECT_NEAR(d.xi, tj.speed() / tj.turn_rate(), 1e-9);
    const auto samples = smoother.samples();
    if (mode == PlanningMode::kInstantSwitch) {
      EXPECT_LT(check_samples(samples, true), 1e-3);
      EXPECT_LT((samples.back().r_ned - mission.waypoints_ned.back()).norm(), 1e-6);
    } else {
      // (70): the turn rate ramps through the switch instead of jumping; the blended path stays
      // within a few metres of the instant one.
      double max_rate_step = 0.0;
      for (std::size_t k = 1; k < samples.size(); ++k) {
        max_rate_step =
            std::max(max_rate_step, (samples[k].omega_body - samples[k - 1].omega_body).norm());
      }
      EXPECT_LT(max_rate_step, 0.25 * std::abs(tj.turn_rate()));
      EXPECT_LT((samples.back().r_ned - mission.waypoints_ned.back()).norm(), 20.0);
    }
  }
  // A support longer than a trim hold is rejected with the reason.
  PlanOptions options;
  options.mode = PlanningMode::kCosineInterpolation;
  options.cosine_support = 100.0;
  const PlanStatus& status = smoother.plan(mission, options);
  EXPECT_FALSE(status.ok());
  EXPECT_NE(std::string(status.reason.data()).find("cosine support"), std::string::npos);
  // The largest support is the shortest hold of the instant sequence (its ends count double):
  // planned exactly at it, accepted; a millisecond more, refused.
  PlanOptions instant;
  instant.mode = PlanningMode::kInstantSwitch;
  ASSERT_TRUE(smoother.plan(mission, instant).ok());
  const std::span<const PlannedPrimitive> chain = smoother.primitives();
  double shortest = 2.0 * std::min(chain.front().duration, chain.back().duration);
  for (std::size_t i = 1; i + 1 < chain.size(); ++i)
    shortest = std::min(shortest, chain[i].duration);
  const double largest = largest_cosine_support(chain);
  EXPECT_DOUBLE_EQ(largest, shortest);
  options.cosine_support = largest;
  EXPECT_TRUE(smoother.plan(mission, options).ok()) << smoother.status().reason.data();
  options.cosine_support = largest + 1e-3;
  EXPECT_FALSE(smoother.plan(mission, options).ok());
}

TEST(SmootherCases, StrategiesPickDifferentTurns) {
  // 50 degree right turn at 20 m/s, null-track maneuvers: the 15 degree bank turn is faster
  // (shorter maneuvers), the 30 degree bank turn deviates less from the way-point.
  const auto& lib = kinematic_library(true);
  const std::vector<Vec3d> w = {
      Vec3d(0, 0, 0), Vec3d(3000, 0, 0),
      Vec3d(3000 + 3000 * std::cos(deg(50)), 3000 * std::sin(deg(50)), 0)};
  const std::vector<double> speeds = {20.0, 20.0};
  Mission mission;
  mission.waypoints_ned = w;
  mission.speeds = speeds;
  Smoother time_smoother(lib);
  Smoother deviation_smoother(lib);
  PlanOptions options;
  ASSERT_TRUE(time_smoother.plan(mission, options).ok());
  options.strategy = Strategy::kMinimumDeviation;
  ASSERT_TRUE(deviation_smoother.plan(mission, options).ok());
  const WaypointDecision& t = time_smoother.decisions()[1];
  const WaypointDecision& d = deviation_smoother.decisions()[1];
  EXPECT_NE(t.turn_trim, d.turn_trim);
  EXPECT_EQ(t.why, Why::kMinimumTime);
  EXPECT_EQ(d.why, Why::kMinimumDeviation);
  // Measured on the plans: time from the primitive durations, deviation from the switching points.
  EXPECT_LT(transition_duration(time_smoother, 1), transition_duration(deviation_smoother, 1));
  auto deviation = [&](const Smoother& s) {
    const WaypointDecision& dd = s.decisions()[1];
    const Vec3d a = s.primitives()[dd.first_primitive].r_ned_entry;
    const Vec3d e = exit_position(s.primitives()[dd.first_primitive + dd.primitive_count - 1]);
    return (a - w[1]).squaredNorm() + (e - w[1]).squaredNorm();
  };
  EXPECT_LT(deviation(deviation_smoother), deviation(time_smoother));
  EXPECT_LT(std::abs(lib.find_trim(t.turn_trim)->turn_rate()),
            std::abs(lib.find_trim(d.turn_trim)->turn_rate()));
}

TEST(SmootherCases, CloseWayPointsTurnTheOtherWay) {
  // A 150 degree right turn needs xi ~ R tan(75 deg) ~ 600 m at 20 m/s; with 250 m segments the
  // only fit is the 210 degree left turn of Fig 2.
  const auto& lib = kinematic_library(true);
  const double a = deg(150);
  const std::vector<Vec3d> w = {Vec3d(0, 0, 0), Vec3d(250, 0, 0),
                                Vec3d(250 + 250 * std::cos(a), 250 * std::sin(a), 0)};
  const std::vector<double> speeds = {20.0, 20.0};
  Mission mission;
  mission.waypoints_ned = w;
  mission.speeds = speeds;
  Smoother smoother(lib);
  const PlanStatus& status = smoother.plan(mission);
  ASSERT_TRUE(status.ok()) << status.reason.data();
  const WaypointDecision& d = smoother.decisions()[1];
  EXPECT_EQ(d.why, Why::kOppositeTurn);
  EXPECT_NEAR(d.delta_chi_flown, a - kinematics::kTwoPi, 1e-12);
  EXPECT_LT(lib.find_trim(d.turn_trim)->turn_rate(), 0.0);
  const Closure c = check_plan(smoother, mission, lib);
  EXPECT_LT(c.segment, 1e-3);
  EXPECT_LT(c.track, 1e-9);
}

TEST(SmootherCases, ShortClimbingSegmentUsesTheSpiral) {
  // 80 m up over 300 m at 30 m/s: primitive 2 needs far more room, primitive 3 climbs on a
  // spiral at the next way-point.
  const auto& lib = kinematic_library(false);
  const std::vector<Vec3d> w = {Vec3d(0, 0, 0), Vec3d(300, 0, -80), Vec3d(300, 2000, -80)};
  const std::vector<double> speeds = {30.0, 30.0};
  Mission mission;
  mission.waypoints_ned = w;
  mission.speeds = speeds;
  Smoother smoother(lib);
  const PlanStatus& status = smoother.plan(mission);
  ASSERT_TRUE(status.ok()) << status.reason.data();
  const WaypointDecision& d = smoother.decisions()[1];
  EXPECT_EQ(d.action, Action::kSpiral);
  EXPECT_EQ(d.why, Why::kSegmentTooShort);
  EXPECT_LT(lib.find_trim(d.turn_trim)->v_ned().z(), 0.0);  // climbing turn
  EXPECT_TRUE(lib.find_trim(d.second_trim)->is_level());
  EXPECT_EQ(d.primitive_count, 5);
  const Closure c = check_plan(smoother, mission, lib);
  EXPECT_LT(c.position, 1e-3);
  EXPECT_LT(c.segment, 1e-3);
  EXPECT_LT(c.altitude, 1e-3);
  EXPECT_LT(c.track, 1e-9);
  // The exit F is at the way-point's altitude and (mod 2 pi) on the next segment's track.
  const auto& last = smoother.primitives()[d.first_primitive + d.primitive_count - 1];
  EXPECT_NEAR(exit_position(last).z(), -80.0, 1e-6);
  EXPECT_NEAR(kinematics::wrap_angle(d.delta_chi_flown - kinematics::kPi / 2), 0.0, 1e-9);
}

TEST(SmootherCases, HoverAtBothEndsAndCollinearWayPoints) {
  const auto& lib = kinematic_library(true);
  const std::vector<Vec3d> w = {Vec3d(0, 0, 0), Vec3d(800, 0, 0), Vec3d(1600, 0, 0)};
  const std::vector<double> speeds = {20.0, 30.0};
  Mission mission;
  mission.waypoints_ned = w;
  mission.speeds = speeds;
  mission.hover_start = true;
  mission.hover_end = true;
  mission.hover_time = 5.0;
  Smoother smoother(lib);
  const PlanStatus& status = smoother.plan(mission);
  ASSERT_TRUE(status.ok()) << status.reason.data();
  const auto prims = smoother.primitives();
  EXPECT_EQ(prims.front().role, Role::kHover);
  EXPECT_EQ(prims.front().trim->speed(), 0.0);
  EXPECT_EQ(prims.back().role, Role::kHover);
  EXPECT_EQ(smoother.decisions()[1].action, Action::kStraight);
  EXPECT_EQ(smoother.samples().front().v_ned.norm(), 0.0);
  EXPECT_LT((smoother.samples().back().r_ned - w.back()).norm(), 1e-6);
  const Closure c = check_plan(smoother, mission, lib);
  EXPECT_LT(c.position, 1e-3);
  EXPECT_LT(check_samples(smoother.samples()), 1e-3);
}

TEST(SmootherCases, FilletArcsAreTangent) {
  const std::vector<Vec3d> w = {Vec3d(0, 0, 0), Vec3d(1000, 0, 0), Vec3d(1000, 1000, 0)};
  const std::vector<double> speeds = {30.0, 30.0};
  std::array<FilletArc, 4> arcs;
  const FilletResult r = plan_fillet(w, speeds, deg(30), arcs);
  ASSERT_TRUE(r.ok()) << r.reason.data();
  EXPECT_EQ(r.reason[0], '\0');
  ASSERT_EQ(r.arcs, 1u);
  const double radius = 900.0 / (kGravity * std::tan(deg(30)));
  EXPECT_NEAR(arcs[0].radius, radius, 1e-9);
  EXPECT_NEAR((arcs[0].start - arcs[0].center).norm(), radius, 1e-9);
  EXPECT_NEAR((arcs[0].end - arcs[0].center).norm(), radius, 1e-9);
  EXPECT_NEAR(r.length, 2000.0 - 2 * radius + radius * kinematics::kPi / 2, 1e-9);
}

// The arc of a 90 degree turn at 30 m/s needs R tan 45° = 158.9 m of each segment: 100 m is
// short by 58.9 m; a 180 degree turn has no tangent arc.
TEST(SmootherCases, FilletRejectsOverlapsAndReversals) {
  const std::vector<double> speeds = {30.0, 30.0};
  std::array<FilletArc, 4> arcs;
  const double radius = 900.0 / (kGravity * std::tan(deg(30)));
  const std::vector<Vec3d> close = {Vec3d(0, 0, 0), Vec3d(100, 0, 0), Vec3d(100, 1000, 0)};
  const FilletResult overlap = plan_fillet(close, speeds, deg(30), arcs);
  EXPECT_FALSE(overlap.ok());
  EXPECT_EQ(overlap.status, FilletStatus::kOverlap);
  char expected[64];
  std::snprintf(expected, sizeof expected, "overlap by %.3f m", radius - 100.0);
  EXPECT_NE(std::string(overlap.reason.data()).find(expected), std::string::npos)
      << overlap.reason.data();
  const std::vector<Vec3d> back = {Vec3d(0, 0, 0), Vec3d(1000, 0, 0), Vec3d(0, 0, 0)};
  EXPECT_EQ(plan_fillet(back, speeds, deg(30), arcs).status, FilletStatus::kReversal);
  EXPECT_EQ(plan_fillet(close, std::vector<double>{30.0}, deg(30), arcs).status,
            FilletStatus::kBadInput);
}

}  // namespace
}  // namespace helix::smoother::test
