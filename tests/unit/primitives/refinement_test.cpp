// The grid refinement's stopping rule (docs/primitives.md, "Grid refinement"): one test per
// branch of the rule, at the default 128-element cap and the 256-element verification cap.
#include "primitives/refinement.hpp"

#include <gtest/gtest.h>

#include <ostream>

#include "primitives/maneuver_solver.hpp"

namespace helix::primitives {

void PrintTo(RefinementDecision d, std::ostream* os) {
  static const char* const names[] = {"kVerify", "kAccept", "kRefine", "kFallBack", "kStop"};
  *os << names[static_cast<int>(d)];
}

namespace {

using D = RefinementDecision;
using V = GridVerification;

const RefinementOptions kDefaults;  // 128 / 256 elements, defect 0.005, Δt 1 %, verify

// A converged grid of n elements whose Δt (5 s) settled (0.1 % from the coarser grid) and
// whose finer defect is `defect`.
GridLevelResult converged(int n, double defect, V verification = V::kNotRun) {
  return {n, true, 5.0, defect, verification};
}
RefinementState after(double previous_duration, bool fallback = false) {
  return {true, previous_duration, fallback};
}
const RefinementState kSettled = after(5.005);

RefinementOptions without_verification() {
  RefinementOptions o;
  o.verify = false;
  return o;
}

D decide(const GridLevelResult& level, const RefinementState& state = kSettled,
         const RefinementOptions& options = kDefaults) {
  return decide_refinement(level, state, options);
}

TEST(Refinement, DurationSettledWithinOnePercentOfTheFinerGrid) {
  const GridLevelResult level = converged(16, 0.0);
  EXPECT_TRUE(duration_settled(level, after(5.05), kDefaults));   // |Δ| = 1 % of 5 s
  EXPECT_FALSE(duration_settled(level, after(5.06), kDefaults));  // 1.2 %
  EXPECT_FALSE(duration_settled(level, after(4.94), kDefaults));
  EXPECT_FALSE(duration_settled(level, RefinementState{}, kDefaults));  // no coarser grid
}

TEST(Refinement, NotConvergedBelowTheCapRefines) {
  const GridLevelResult level{8, false, 5.0, 0.0, V::kNotRun};
  EXPECT_EQ(decide(level), D::kRefine);
  EXPECT_EQ(decide(level, after(5.0, true)), D::kRefine);
}

TEST(Refinement, FirstGridRefinesEvenWithinTolerance) {
  EXPECT_EQ(decide(converged(2, 0.0), RefinementState{}), D::kRefine);
}

TEST(Refinement, DurationStillMovingBelowTheCapRefines) {
  EXPECT_EQ(decide(converged(32, 0.001), after(5.2)), D::kRefine);
}

TEST(Refinement, FinerDefectAboveToleranceBelowTheCapRefines) {
  EXPECT_EQ(decide(converged(64, 0.0051)), D::kRefine);
}

TEST(Refinement, FineEnoughGridIsVerifiedThenAccepted) {
  EXPECT_EQ(decide(converged(32, 0.005)), D::kVerify);
  EXPECT_EQ(decide(converged(32, 0.005, V::kPassed)), D::kAccept);
}

TEST(Refinement, FineEnoughGridWithoutVerificationIsAccepted) {
  EXPECT_EQ(decide(converged(32, 0.004), kSettled, without_verification()), D::kAccept);
}

TEST(Refinement, FailedVerificationRefinesPastTheCapUpTo256Elements) {
  EXPECT_EQ(decide(converged(32, 0.004, V::kFailed)), D::kRefine);
  EXPECT_EQ(decide(converged(128, 0.004, V::kFailed)), D::kRefine);
  EXPECT_EQ(decide(converged(256, 0.004, V::kFailed)), D::kStop);
}

TEST(Refinement, AtThe128ElementCapAboveToleranceAcceptedOnlyIfItVerifies) {
  // 64 elements is below the cap (its subdivided grid has 128): still refining.
  EXPECT_EQ(decide(converged(64, 0.022)), D::kRefine);
  EXPECT_EQ(decide(converged(128, 0.022)), D::kVerify);
  EXPECT_EQ(decide(converged(128, 0.022, V::kPassed)), D::kAccept);
  EXPECT_EQ(decide(converged(128, 0.022, V::kFailed)), D::kRefine);
}

TEST(Refinement, AtTheCapAboveToleranceWithoutVerificationStops) {
  EXPECT_EQ(decide(converged(128, 0.022), kSettled, without_verification()), D::kStop);
}

TEST(Refinement, AtTheCapDurationStillMovingRefinesUpTo256Elements) {
  EXPECT_EQ(decide(converged(128, 0.003), after(5.06)), D::kRefine);
  EXPECT_EQ(decide(converged(256, 0.003), after(5.06)), D::kStop);
}

TEST(Refinement, NotConvergedAtTheCapFallsBackToTheLastGridInTolerance) {
  const GridLevelResult level{128, false, 5.0, 0.0, V::kNotRun};
  EXPECT_EQ(decide(level, after(5.5, true)), D::kFallBack);
  EXPECT_EQ(decide({256, false, 5.0, 0.0, V::kNotRun}, after(5.5, true)), D::kFallBack);
}

TEST(Refinement, NotConvergedAtTheCapWithoutFallBackStops) {
  const GridLevelResult level{128, false, 5.0, 0.0, V::kNotRun};
  EXPECT_EQ(decide(level, after(5.5, false)), D::kStop);
  // The fall-back grid is only kept when it verifies.
  EXPECT_EQ(decide(level, after(5.5, true), without_verification()), D::kStop);
}

// The rule driven from the default first grid (4 elements) the way solve_maneuver does, with
// grids that never satisfy it: at most 7 grids (4 ... 256 elements), whatever fails.
int grids_until_final(bool converges, bool settles, V verification) {
  RefinementState state;
  int grids = 0;
  for (int n = ManeuverOptions{}.initial_elements;; n *= 2) {
    ++grids;
    const double duration = settles ? 5.0 : 5.0 + 0.1 * grids;
    GridLevelResult level{n, converges, duration, 0.05, V::kNotRun};
    D d = decide(level, state);
    if (d == D::kVerify) {
      level.verification = verification;
      d = decide(level, state);
    }
    if (d != D::kRefine || grids > 100) return grids;
    state = {true, duration, state.has_fallback};
  }
}

TEST(Refinement, BoundedByTheVerificationCap) {
  ASSERT_EQ(ManeuverOptions{}.initial_elements, 4);
  EXPECT_EQ(grids_until_final(false, true, V::kNotRun), 6);  // stops at 128
  EXPECT_EQ(grids_until_final(true, false, V::kNotRun), 7);  // Δt never settles: 256
  EXPECT_EQ(grids_until_final(true, true, V::kFailed), 7);   // never verifies: 256
  EXPECT_EQ(grids_until_final(true, true, V::kPassed), 6);   // accepted at the cap
}

}  // namespace
}  // namespace helix::primitives
