// The simulation contract (idl/sim.idl, and the simulator's health) <-> libcore/sim: the clock
// tick of a step and the health state a step's outcome reports.
#pragma once

#include <string>

#include "health.h"
#include "sim.h"
#include "sim/simulator.hpp"

namespace helix::convert {

// The SimClock tick of step `out` (sim time out.time); real_time_factor 1 free-running, 0 in
// lock-step (as fast as the loop answers).
helix::SimClock to_idl_clock(const sim::StepOutput& out, const std::string& run_id,
                             double step_period, bool lock_step, helix::SimRunState state,
                             const helix::Time& wall_stamp);

// What a step reports on the health topic: ERROR once the integration failed (reason: its
// error), DEGRADED once a command was clamped or held (reason: which, sim::describe), else OK.
struct SimHealth {
  helix::HealthState state = helix::HEALTH_STATE_OK;
  std::string reason;
  bool ok() const { return state == helix::HEALTH_STATE_OK; }
};
SimHealth health_of(const sim::StepOutput& out);

}  // namespace helix::convert
