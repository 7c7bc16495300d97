#include "sim_convert.hpp"

#include "common_convert.hpp"
#include "sim/command_status.hpp"

namespace helix::convert {

helix::SimClock to_idl_clock(const sim::StepOutput& out, const std::string& run_id,
                             double step_period, bool lock_step, helix::SimRunState state,
                             const helix::Time& wall_stamp) {
  helix::SimClock clock;
  clock.schema_version(helix::SCHEMA_VERSION);
  clock.run_id(run_id);
  clock.step(out.step);
  clock.stamp(to_idl_time(out.time));
  clock.step_period(step_period);
  clock.lock_step(lock_step);
  clock.real_time_factor(lock_step ? 0.0 : 1.0);
  clock.state(state);
  clock.wall_stamp(wall_stamp);
  return clock;
}

SimHealth health_of(const sim::StepOutput& out) {
  if (!out.ok()) {
    return {helix::HEALTH_STATE_ERROR, "integration failed: " + out.reason};
  }
  if (out.commands.any_issue()) {
    return {helix::HEALTH_STATE_DEGRADED, "command " + sim::describe(out.commands)};
  }
  return {};
}

}  // namespace helix::convert
