// The closest-point walk (64)-(65) against brute force over every segment of random smooth plans
// (10,000 cases), and its behaviour at the plan's ends and on a hover (repeated samples).
#include "control/closest_point.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace helix::control {
namespace {

using smoother::GoalSample;
using smoother::Vec3d;

// A plan flown at `speed` with a turn rate and climb rate that change every few seconds.
std::vector<GoalSample> random_plan(std::mt19937& rng, double dt, int n) {
  std::uniform_real_distribution<double> speed(8.0, 40.0), turn(-0.15, 0.15), climb(-3.0, 3.0);
  std::vector<GoalSample> s(static_cast<std::size_t>(n));
  double chi = 0.0, v = speed(rng), omega = turn(rng), vz = climb(rng);
  Vec3d r = Vec3d::Zero();
  for (int i = 0; i < n; ++i) {
    if (i % 40 == 0) {
      v = speed(rng);
      omega = turn(rng);
      vz = climb(rng);
    }
    GoalSample& g = s[static_cast<std::size_t>(i)];
    g.t = i * dt;
    g.r_ned = r;
    g.v_ned = Vec3d(v * std::cos(chi), v * std::sin(chi), -vz);
    r += g.v_ned * dt;
    chi += omega * dt;
  }
  return s;
}

// Over every segment the walk can reach from `start` (64 moves either way).
double brute_force(const std::vector<GoalSample>& s, const Vec3d& r, std::size_t start) {
  double best = INFINITY;
  const std::size_t from = start > 64 ? start - 64 : 0;
  for (std::size_t i = from; i + 1 < s.size() && i <= start + 64; ++i) {
    const Vec3d seg = s[i + 1].r_ned - s[i].r_ned;
    const double nu = std::clamp((r - s[i].r_ned).dot(seg) / seg.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (r - (s[i].r_ned + nu * seg)).norm());
  }
  return best;
}

TEST(ClosestPoint, MatchesBruteForceOnRandomPlans) {
  std::mt19937 rng(20261215);
  int cases = 0;
  while (cases < 10000) {
    const std::vector<GoalSample> plan = random_plan(rng, 0.1, 400);
    std::uniform_int_distribution<int> pick(1, 398);
    std::normal_distribution<double> offset(0.0, 2.0);
    for (int k = 0; k < 100; ++k, ++cases) {
      // The vehicle a few metres off a point of the plan (well inside the turn radius, >= 53 m,
      // so the plan cannot come back within the walk's reach), the walk started up to 30
      // samples from it.
      const int i = pick(rng);
      const Vec3d r =
          plan[static_cast<std::size_t>(i)].r_ned + Vec3d{offset(rng), offset(rng), offset(rng)};
      std::uniform_int_distribution<int> start(std::max(0, i - 30), std::min(398, i + 30));
      const std::size_t s0 = static_cast<std::size_t>(start(rng));
      const ClosestPoint c = closest_point(plan, r, s0, 64);
      ASSERT_NEAR(c.distance, brute_force(plan, r, s0), 1e-9) << "case " << cases;
      const Vec3d r_star = (1.0 - c.nu) * plan[c.index].r_ned + c.nu * plan[c.index + 1].r_ned;
      ASSERT_NEAR((r - r_star).norm(), c.distance, 1e-12);
      ASSERT_GE(c.nu, 0.0);
      ASSERT_LE(c.nu, 1.0);
    }
  }
}

TEST(ClosestPoint, WorkIsBoundedByTheStepLimit) {
  std::mt19937 rng(3);
  const std::vector<GoalSample> plan = random_plan(rng, 0.1, 400);
  // The vehicle at sample 300, the walk from 0 with 10 steps: it stops 10 segments on.
  const ClosestPoint c = closest_point(plan, plan[300].r_ned, 0, 10);
  EXPECT_EQ(c.index, 20u);  // 10 moves of the walk, 10 of the descent
}

TEST(ClosestPoint, EndsOfThePlan) {
  std::mt19937 rng(4);
  const std::vector<GoalSample> plan = random_plan(rng, 0.1, 50);
  const Vec3d before = plan[0].r_ned - 20.0 * plan[0].v_ned.normalized();
  const ClosestPoint a = closest_point(plan, before, 5, 64);
  EXPECT_EQ(a.index, 0u);
  EXPECT_EQ(a.nu, 0.0);
  EXPECT_TRUE(a.at_start);
  const Vec3d after = plan[49].r_ned + 20.0 * plan[49].v_ned.normalized();
  const ClosestPoint b = closest_point(plan, after, 40, 64);
  EXPECT_EQ(b.index, 48u);
  EXPECT_EQ(b.nu, 1.0);
  EXPECT_TRUE(b.at_end);
}

TEST(ClosestPoint, WalksThroughAHover) {
  // Samples 10..19 repeat one point (a hover held): the walk passes them going forward.
  std::vector<GoalSample> plan(30);
  for (int i = 0; i < 30; ++i) {
    const double x = i < 10 ? i : (i < 20 ? 10.0 : 10.0 + (i - 19));
    plan[static_cast<std::size_t>(i)].r_ned = Vec3d(x, 0.0, 0.0);
  }
  const ClosestPoint c = closest_point(plan, Vec3d(14.3, 0.5, 0.0), 5, 64);
  EXPECT_EQ(c.index, 23u);
  EXPECT_NEAR(c.nu, 0.3, 1e-12);
}

}  // namespace
}  // namespace helix::control
