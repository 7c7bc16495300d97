// Configuration: the shipped default file loads to the built-in defaults, and bad files are
// rejected with a message naming the field.
#include <gtest/gtest.h>

#include <string>

#include "sim/sim_config.hpp"

namespace helix::sim {
namespace {

std::string error_of(const std::string& yaml) {
  try {
    parse_sim_config(yaml, "test.yaml");
  } catch (const SimConfigError& e) {
    return e.what();
  }
  return {};
}

TEST(SimConfig, ShippedDefaultFileEqualsTheBuiltInDefaults) {
  const SimConfig file = load_sim_config(std::string(HELIX_SIM_DEPLOY_DIR) + "/default.yaml");
  const SimConfig builtin;
  EXPECT_EQ(file.control_rate_hz, 50.0);
  EXPECT_EQ(file.seed, builtin.seed);
  EXPECT_EQ(file.integrator.relative_tolerance, builtin.integrator.relative_tolerance);
  EXPECT_EQ(file.integrator.reinit_on_input_change, builtin.integrator.reinit_on_input_change);
  EXPECT_EQ(file.actuators.delay_steps, builtin.actuators.delay_steps);
  EXPECT_EQ(file.actuators.servo[3].rate_limit, builtin.actuators.servo[3].rate_limit);
  EXPECT_EQ(file.sensors.imu.angular_rate.noise_sd, builtin.sensors.imu.angular_rate.noise_sd);
  EXPECT_EQ(file.sensors.gnss.position.bias_walk, builtin.sensors.gnss.position.bias_walk);
  EXPECT_EQ(file.sensors.gnss.timing.delay_steps, builtin.sensors.gnss.timing.delay_steps);
  EXPECT_EQ(file.sensors.air_data.altitude.bias, builtin.sensors.air_data.altitude.bias);
  EXPECT_EQ(file.turbulence.enabled, builtin.turbulence.enabled);
  EXPECT_EQ(file.turbulence.wind_speed_6m, builtin.turbulence.wind_speed_6m);
  EXPECT_EQ(file.sensors.faults.gnss_outage_duration, 0.0);
  EXPECT_TRUE(file.sensors.faults.gnss_jump.isZero());
  EXPECT_TRUE(file.sensors.faults.gnss_offset.isZero());
  EXPECT_EQ(file.sensors.faults.imu_freeze_duration, 0.0);
}

TEST(SimConfig, ReadsFaults) {
  const SimConfig c = parse_sim_config(
      "faults: {gnss_outage: {start: 50, duration: 10}, gnss_jump: {time: 30, offset: [50, 0, 0]},"
      " gnss_offset: {time: 40, offset: [0, 20, 0]}, imu_freeze: {start: 70, duration: 1}}\n",
      "t");
  EXPECT_EQ(c.sensors.faults.gnss_outage_start, 50.0);
  EXPECT_EQ(c.sensors.faults.gnss_outage_duration, 10.0);
  EXPECT_EQ(c.sensors.faults.gnss_jump, Vec3(50, 0, 0));
  EXPECT_EQ(c.sensors.faults.gnss_offset_time, 40.0);
  EXPECT_EQ(c.sensors.faults.imu_freeze_duration, 1.0);
  EXPECT_NE(error_of("faults: {gnss_outage: {duration: -1}}").find("faults.gnss_outage.duration"),
            std::string::npos);
  EXPECT_NE(error_of("faults: {gnss_jump: {offset: [1, 2]}}").find("faults.gnss_jump.offset"),
            std::string::npos);
  EXPECT_NE(error_of("faults: {imu_stuck: {start: 1}}").find("faults.imu_stuck: unknown key"),
            std::string::npos);
  // Found by fuzzing: a key that is a map threw yaml-cpp's "bad conversion" out of the loader.
  EXPECT_NE(error_of("turbulence:\n?  enabled: false\n").find("?: a key that is not a name"),
            std::string::npos);
}

TEST(SimConfig, ReadsValues) {
  const SimConfig c = parse_sim_config(
      "seed: 99\nintegrator: {method: rk4, rk4_substeps: 8}\nwind_ned: [1, 2, 3]\n"
      "sensors: {gnss: {rate_hz: 10, position: {noise_sd: [1, 1, 2]}}}\n",
      "t");
  EXPECT_EQ(c.seed, 99u);
  EXPECT_EQ(c.integrator.method, IntegratorMethod::kRk4);
  EXPECT_EQ(c.integrator.rk4_substeps, 8);
  EXPECT_EQ(c.wind_ned, Vec3(1, 2, 3));
  EXPECT_EQ(c.sensors.gnss.timing.rate_hz, 10.0);
  EXPECT_EQ(c.sensors.gnss.position.noise_sd.z(), 2.0);
}

TEST(SimConfig, ErrorsNameTheField) {
  EXPECT_NE(error_of("sensors: {imu: {rate_hz: -5}}").find("sensors.imu.rate_hz"),
            std::string::npos);
  EXPECT_NE(error_of("sensors: {imu: {rate_hz: 30}}").find("must divide"), std::string::npos);
  EXPECT_NE(error_of("sensors: {imu: {bogus: 1}}").find("sensors.imu.bogus: unknown key"),
            std::string::npos);
  EXPECT_NE(error_of("actuators: {b1: {time_constant: -1}}").find("actuators.b1.time_constant"),
            std::string::npos);
  EXPECT_NE(error_of("integrator: {method: euler}").find("integrator.method"), std::string::npos);
  EXPECT_NE(error_of("wind_ned: [1, 2]").find("wind_ned"), std::string::npos);
  EXPECT_NE(error_of("seed: abc").find("seed: wrong type"), std::string::npos);
  EXPECT_NE(error_of("turbulence: {probability_of_exceedance: 0.05}").find("probability"),
            std::string::npos);
  EXPECT_NE(error_of("control_rate_hz: 0").find("control_rate_hz"), std::string::npos);
  EXPECT_NE(error_of("[unclosed").find("not valid YAML"), std::string::npos);
  EXPECT_NE(error_of("sensors: {gnss: {position: {noise_sd: [1, -1, 1]}}}")
                .find("sensors.gnss.position.noise_sd"),
            std::string::npos);
}

}  // namespace
}  // namespace helix::sim
