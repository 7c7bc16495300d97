// The price of quantization: the common-point timing against hand-computed cases; the continuous
// 90 degree turn and climb solved on coarse grids against the compatibilized plans of a small
// library (level, turn and climb trims at 30 m/s and their maneuvers): the continuous problem,
// free of the library's quantization, is never slower to the outgoing line and keeps n <= n_max.
#include "quantization/quantization_price.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

#include "builder/library_build.hpp"
#include "test_support.hpp"

namespace helix::quantization {
namespace {

using primitives::test::lynx;
using primitives::test::request;

TEST(CommonPoint, TheEarlierJoinerIsTimedOnAtTheTrimSpeed) {
  // The plan joins the line at 100 m after 10 s, the continuous one at 130 m after 8 s; at
  // 30 m/s the plan needs 1 s more to 130 m.
  const CommonPointTimes t = common_point_times(10.0, 100.0, 8.0, 130.0, 30.0);
  EXPECT_DOUBLE_EQ(t.plan, 11.0);
  EXPECT_DOUBLE_EQ(t.continuous, 8.0);
  const CommonPointTimes u = common_point_times(10.0, 160.0, 8.0, 130.0, 30.0);
  EXPECT_DOUBLE_EQ(u.plan, 10.0);
  EXPECT_DOUBLE_EQ(u.continuous, 9.0);
}

primitives::ManeuverOptions coarse() {
  primitives::ManeuverOptions o;
  o.max_elements = 16;
  o.max_elements_verification = 16;
  o.refinement_tolerance = 0.5;
  o.verify = false;
  return o;
}

// Level, right turn (0.2 rad/s) and climb (3 m/s) at 30 m/s with the four maneuvers the two
// tasks use, through the builder's rules, on coarse grids.
const library::MotionLibrary& small_library() {
  static const library::MotionLibrary lib = [] {
    builder::LibraryDefinition def;
    def.library_id = "quantization-test";
    def.n_max = 1.5;
    std::vector<library::Trim> trims;
    const auto add = [&](const char* name, double climb, double turn) {
      primitives::TrimRequest r = request(30.0, climb, turn);
      r.name = name;
      const primitives::TrimSolution s = primitives::solve_trim(lynx(), r);
      EXPECT_TRUE(s.ok()) << s.reason;
      library::Trim t = s.trim;
      t.name = name;
      trims.push_back(t);
    };
    add("level_30", 0.0, 0.0);
    add("turn_right_30", 0.0, 0.2);
    add("climb_30", 3.0, 0.0);
    std::vector<builder::SolvedManeuver> maneuvers;
    const auto solve = [&](std::size_t from, std::size_t to) {
      const primitives::ManeuverSolution s =
          builder::solve_maneuver_spec(lynx(), def, trims[from], trims[to], coarse());
      EXPECT_TRUE(s.levels.back().al.ok()) << s.reason;
      maneuvers.push_back({{trims[from].name, trims[to].name}, s.maneuver});
    };
    solve(0, 1);
    solve(1, 0);
    solve(0, 2);
    solve(2, 0);
    for (const library::Trim& t : trims) def.trims.push_back({t.name, t.condition, {}});
    return builder::assemble_library(def, "Westland Lynx", trims, maneuvers);
  }();
  return lib;
}

// The figures of one price, for the test log.
void print(const char* task, const PriceResult& p) {
  std::printf(
      "%s: plan %.3f s at %.1f m, continuous %.3f s at %.1f m (n %.3f): %.3f / %.3f s, "
      "%+.1f %%\n",
      task, p.plan_duration, p.plan_along, p.continuous_duration, p.continuous_along,
      p.continuous_max_load_factor, p.plan_time, p.continuous_time, 100.0 * p.excess);
}

TEST(Price, TheContinuousTurnIsFasterAndWithinTheLoadFactorLimit) {
  PriceRequest r;
  r.task = Task::kTurn;
  const PriceResult p = price_of_quantization(lynx(), small_library(), r, coarse());
  print("turn", p);
  // Feasible (the limits hold) is what the claim needs: a feasible continuous trajectory faster
  // than the plan bounds the price from below. The augmented Lagrangian may stop just short of
  // its optimality tolerance on this minimum-time problem (docs/primitives.md, the cross-check).
  ASSERT_GT(p.continuous_elements, 0) << p.reason;
  EXPECT_LE(p.continuous_violation, 1e-6) << p.reason;
  EXPECT_GT(p.plan_duration, 0.0);
  EXPECT_LT(p.continuous_duration, p.plan_duration);
  EXPECT_GE(p.excess, 0.0);
  EXPECT_LE(p.continuous_max_load_factor, 1.5 + 1e-6);
  // A right turn from North joins the outgoing (eastbound) line east of its start.
  EXPECT_GT(p.plan_along, 0.0);
  EXPECT_GT(p.continuous_along, 0.0);
}

TEST(Price, TheContinuousClimbIsNotSlowerToTheCommonPoint) {
  PriceRequest r;
  r.task = Task::kClimb;
  const PriceResult p = price_of_quantization(lynx(), small_library(), r, coarse());
  print("climb", p);
  ASSERT_GT(p.continuous_elements, 0) << p.reason;
  EXPECT_LE(p.continuous_violation, 1e-6) << p.reason;
  EXPECT_GE(p.excess, -1e-3);
  EXPECT_LE(p.continuous_max_load_factor, 1.5 + 1e-6);
}

TEST(Price, RefusesATurnThatIsNotNinetyDegrees) {
  PriceRequest r;
  r.turn_angle = 1.0;
  const PriceResult p = price_of_quantization(lynx(), small_library(), r, coarse());
  EXPECT_FALSE(p.ok);
  EXPECT_NE(p.reason.find("90 degrees"), std::string::npos) << p.reason;
}

TEST(Price, NamesAMissingTrim) {
  PriceRequest r;
  r.speed = 25.0;
  const PriceResult p = price_of_quantization(lynx(), small_library(), r, coarse());
  EXPECT_FALSE(p.ok);
  EXPECT_NE(p.reason.find("no straight-and-level trim at 25"), std::string::npos) << p.reason;
}

}  // namespace
}  // namespace helix::quantization
