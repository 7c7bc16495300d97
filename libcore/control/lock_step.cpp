#include "control/lock_step.hpp"

#include <algorithm>

namespace helix::control {

void LockStepSchedule::on_clock(std::uint64_t step, double time, double wall) {
  if (have_answered_ && step <= answered_) return;
  if (pending_ && step == step_) return;
  pending_ = true;
  step_ = step;
  time_ = time;
  arrived_ = wall;
}

void LockStepSchedule::on_state(std::uint64_t step) {
  if (!have_state_ || step > state_step_) state_step_ = step;
  have_state_ = true;
}

LockStepSchedule::Due LockStepSchedule::due(double wall) const {
  Due d;
  if (!pending_) return d;
  d.step = step_;
  d.time = time_;
  if (have_state()) {
    d.due = true;
  } else if (wall - arrived_ >= wait_) {
    d.due = true;
    d.timed_out = true;
  }
  return d;
}

void LockStepSchedule::answered(std::uint64_t step) {
  have_answered_ = true;
  answered_ = step;
  if (pending_ && step_ <= step) pending_ = false;
}

double LockStepSchedule::wait_left(double wall) const {
  if (!pending_ || have_state()) return 0.0;
  return std::max(0.0, wait_ - (wall - arrived_));
}

void LockStepSchedule::reset() { *this = LockStepSchedule(wait_); }

}  // namespace helix::control
