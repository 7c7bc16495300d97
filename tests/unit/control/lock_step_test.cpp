// LockStepSchedule: every SimClock step is answered exactly once, with its state when it comes
// in, else after the wall-clock wait (so a dead estimator never stalls the simulator).
#include "control/lock_step.hpp"

#include <gtest/gtest.h>

namespace helix::control {
namespace {

TEST(LockStepSchedule, AnswersAStepOnceItsStateIsIn) {
  LockStepSchedule s(0.05);
  EXPECT_FALSE(s.due(0.0).due);
  s.on_clock(1, 0.02, 10.0);
  EXPECT_FALSE(s.due(10.01).due);
  s.on_state(1);
  const auto d = s.due(10.01);
  ASSERT_TRUE(d.due);
  EXPECT_EQ(d.step, 1u);
  EXPECT_DOUBLE_EQ(d.time, 0.02);
  EXPECT_FALSE(d.timed_out);
  s.answered(1);
  EXPECT_FALSE(s.due(10.02).due);
  s.on_clock(1, 0.02, 10.03);  // a duplicate clock sample is not answered twice
  EXPECT_FALSE(s.due(11.0).due);
}

TEST(LockStepSchedule, TimesOutAfterTheWaitWithoutAState) {
  LockStepSchedule s(0.05);
  s.on_clock(7, 0.14, 1.0);
  EXPECT_FALSE(s.due(1.049).due);
  EXPECT_NEAR(s.wait_left(1.02), 0.03, 1e-12);
  const auto d = s.due(1.05);
  ASSERT_TRUE(d.due);
  EXPECT_TRUE(d.timed_out);
  EXPECT_EQ(d.step, 7u);
  s.answered(7);
  EXPECT_EQ(s.wait_left(1.06), 0.0);
  EXPECT_FALSE(s.pending());
}

TEST(LockStepSchedule, AStateAheadOfTheClockCountsForThatStep) {
  LockStepSchedule s(0.05);
  s.on_state(3);  // the estimate of step 3 came before SimClock 3
  s.on_clock(3, 0.06, 0.0);
  EXPECT_TRUE(s.due(0.0).due);
  EXPECT_FALSE(s.due(0.0).timed_out);
  s.answered(3);
  s.on_clock(4, 0.08, 0.0);
  EXPECT_FALSE(s.have_state());
  EXPECT_FALSE(s.due(0.01).due);
}

TEST(LockStepSchedule, ResetForgetsTheAnsweredSteps) {
  LockStepSchedule s(0.05);
  s.on_clock(5, 0.1, 0.0);
  s.on_state(5);
  s.answered(5);
  s.on_clock(1, 0.02, 1.0);
  EXPECT_FALSE(s.pending());
  s.reset();
  s.on_clock(1, 0.02, 1.0);
  EXPECT_TRUE(s.pending());
  EXPECT_FALSE(s.have_state());
}

}  // namespace
}  // namespace helix::control
