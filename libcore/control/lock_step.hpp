// When the controller answers a step of a lock-step run (the protocol of idl/control.idl): step
// k is answered exactly once, as soon as the state of step k is in, or `wait` seconds (wall
// clock) after SimClock k arrived without it. Then the controller is run on its last state
// at t_k, so its staleness test (ControllerConfig::estimate_timeout) trips the failsafe and the
// simulator keeps stepping: the loop never stalls on a dead estimator.
//
// Pure bookkeeping: the caller passes the wall time; no clock, no allocation.
#pragma once

#include <cstdint>

namespace helix::control {

class LockStepSchedule {
 public:
  explicit LockStepSchedule(double wait) : wait_(wait) {}

  // SimClock step k at sim time t_k arrived at wall time `wall`. A step not after the last one
  // answered is ignored (a duplicate), except after reset().
  void on_clock(std::uint64_t step, double time, double wall);
  // A state (estimate or truth) of step k arrived.
  void on_state(std::uint64_t step);

  struct Due {
    bool due = false;        // a step is to be answered now
    std::uint64_t step = 0;  // which
    double time = 0.0;       // its sim time t_k
    bool timed_out = false;  // answered without its state (waited `wait`)
  };
  Due due(double wall) const;
  // Step k was answered: nothing is due until SimClock k + 1.
  void answered(std::uint64_t step);

  // Wall seconds left before the pending step times out (0 when none is pending or due).
  double wait_left(double wall) const;
  bool pending() const { return pending_; }
  // The state of the pending step is in (or none is pending).
  bool have_state() const { return !pending_ || (have_state_ && state_step_ >= step_); }
  // A new run (the clock restarts): forget every step.
  void reset();

 private:
  double wait_;
  bool pending_ = false;
  std::uint64_t step_ = 0;
  double time_ = 0.0, arrived_ = 0.0;
  bool have_state_ = false, have_answered_ = false;
  std::uint64_t state_step_ = 0, answered_ = 0;
};

}  // namespace helix::control
