// Property tests over 10,000+ random missions (fixed seed): continuity, closure on the segments,
// tracks, coasting times and library membership, each checked independently of the smoother.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <random>

#include "plan_checks.hpp"

namespace helix::smoother::test {
namespace {

TEST(SmootherProperty, RandomMissionsCloseOnTheSegments) {
  std::mt19937_64 rng(20070611);
  Smoother with_track(kinematic_library(false));
  Smoother zero_track(kinematic_library(true));
  Closure worst;
  int planned = 0;
  int sampled = 0;
  std::map<PlanError, int> rejections;
  std::map<Action, int> actions;
  int opposite = 0;
  int retried = 0;
  int loops = 0;
  const int missions = 10000;
  for (int i = 0; i < missions; ++i) {
    const RandomMission rm = random_mission(rng);
    const bool zero = i % 2 == 1;
    Smoother& smoother = zero ? zero_track : with_track;
    PlanOptions options;
    options.strategy = i % 3 == 0 ? Strategy::kMinimumDeviation : Strategy::kMinimumTime;
    options.sample = i % 50 == 0;
    options.sample_period = 0.05;
    const Mission mission = rm.mission();
    const PlanStatus& status = smoother.plan(mission, options);
    if (!status.ok()) {
      ++rejections[status.error];
      EXPECT_TRUE(status.error == PlanError::kTooClose ||
                  status.error == PlanError::kAltitudeUnreachable)
          << "mission " << i << ": " << status.reason.data();
      EXPECT_NE(status.reason[0], '\0');
      continue;
    }
    ++planned;
    const Closure c = check_plan(smoother, mission, kinematic_library(zero));
    worst.merge(c);
    if (c.position > 1e-3 || c.segment > 1e-3 || c.altitude > 1e-3 || c.track > 1e-9) {
      ADD_FAILURE() << "mission " << i << ": closure " << c.position << " m, segment " << c.segment
                    << " m, altitude " << c.altitude << " m, track " << c.track << " rad";
    }
    for (std::size_t r = 1; r + 1 < mission.waypoints_ned.size(); ++r) {
      const WaypointDecision& d = smoother.decisions()[r];
      ++actions[d.action];
      opposite += d.why == Why::kOppositeTurn;
      retried += d.why == Why::kRoomForNext;
      loops += d.loop;
    }
    if (options.sample) {
      ++sampled;
      worst.sample_step = std::max(worst.sample_step, check_samples(smoother.samples()));
      EXPECT_NEAR(smoother.samples().back().t, smoother.total_time(), 1e-9);
      EXPECT_LT((smoother.samples().back().r_ned - mission.waypoints_ned.back()).norm(), 1e-3);
    }
  }
  std::printf(
      "planned %d of %d missions (%d sampled); worst: boundary %.3g m, segment %.3g m, "
      "altitude %.3g m, track %.3g rad, direction %.3g rad, sample step %.3g m\n",
      planned, missions, sampled, worst.position, worst.segment, worst.altitude, worst.track,
      worst.direction, worst.sample_step);
  std::printf(
      "turns %d, spirals %d, straight %d, opposite turns %d, loops (38) %d, re-decided "
      "for the next way-point %d; rejected: too close %d, altitude %d\n",
      actions[Action::kTurn], actions[Action::kSpiral], actions[Action::kStraight], opposite, loops,
      retried, rejections[PlanError::kTooClose], rejections[PlanError::kAltitudeUnreachable]);
  EXPECT_GT(planned, missions / 2);
  EXPECT_GT(actions[Action::kSpiral], 0);
  EXPECT_GT(opposite, 0);
  EXPECT_GT(retried, 0);
  EXPECT_LT(worst.position, 1e-3);
  EXPECT_LT(worst.segment, 1e-3);
  EXPECT_LT(worst.altitude, 1e-3);
  EXPECT_LT(worst.track, 1e-9);
  EXPECT_LT(worst.direction, 1e-6);
  EXPECT_LT(worst.sample_step, 1e-3);
}

}  // namespace
}  // namespace helix::smoother::test
