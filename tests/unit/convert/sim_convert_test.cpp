// The simulation clock and the simulator's health (sim.idl, health.idl) from a step's outcome.
#include "sim_convert.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common_convert.hpp"

namespace helix::convert::test {
namespace {

TEST(SimConvert, ClockTickOfAStep) {
  sim::StepOutput out;
  out.step = 8001;
  out.time = 40.005;
  helix::Time wall;
  wall.sec(1700000000);
  wall.nanosec(250);
  const helix::SimClock lock =
      to_idl_clock(out, "run-7", 0.005, true, helix::SIM_RUN_STATE_RUNNING, wall);
  EXPECT_EQ(lock.schema_version(), helix::SCHEMA_VERSION);
  EXPECT_EQ(lock.run_id().to_string(), "run-7");
  EXPECT_EQ(lock.step(), 8001u);
  EXPECT_NEAR(from_idl_time(lock.stamp()), 40.005, 0.5e-9);
  EXPECT_EQ(lock.step_period(), 0.005);
  EXPECT_TRUE(lock.lock_step());
  EXPECT_EQ(lock.real_time_factor(), 0.0);
  EXPECT_EQ(lock.state(), helix::SIM_RUN_STATE_RUNNING);
  EXPECT_TRUE(lock.wall_stamp() == wall);
  const helix::SimClock free =
      to_idl_clock(out, "run-7", 0.005, false, helix::SIM_RUN_STATE_FINISHED, wall);
  EXPECT_FALSE(free.lock_step());
  EXPECT_EQ(free.real_time_factor(), 1.0);
  EXPECT_EQ(free.state(), helix::SIM_RUN_STATE_FINISHED);
}

TEST(SimConvert, HealthOfAStep) {
  sim::StepOutput out;
  EXPECT_TRUE(health_of(out).ok());
  EXPECT_EQ(health_of(out).reason, "");
  out.commands.commands = 5;
  out.commands.clamped = 1;
  out.commands.last_issue = sim::CommandIssue::kAboveMax;
  out.commands.last_channel = 1;
  out.commands.last_value = 0.5;
  out.commands.last_applied = 0.2;
  const SimHealth degraded = health_of(out);
  EXPECT_EQ(degraded.state, helix::HEALTH_STATE_DEGRADED);
  EXPECT_EQ(degraded.reason, "command " + sim::describe(out.commands));
  EXPECT_NE(degraded.reason.find("b1"), std::string::npos) << degraded.reason;
  out.status = sim::StepOutput::Status::kIntegrationFailed;
  out.reason = "step 12: cvode: too much work";
  const SimHealth error = health_of(out);
  EXPECT_EQ(error.state, helix::HEALTH_STATE_ERROR);
  EXPECT_EQ(error.reason, "integration failed: step 12: cvode: too much work");
  EXPECT_FALSE(error.ok());
}

}  // namespace
}  // namespace helix::convert::test
