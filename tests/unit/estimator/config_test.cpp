// The estimator's configuration: the shipped file equals the built-in defaults, unknown keys
// and out-of-range values are refused naming the field.
#include <gtest/gtest.h>

#include "estimator/estimator.hpp"
#include "estimator/estimator_config.hpp"

namespace helix::estimator {
namespace {

void expect_refused(const std::string& yaml, const std::string& message) {
  try {
    parse_estimator_config(yaml, "est.yaml");
    FAIL() << "accepted: " << yaml;
  } catch (const EstimatorConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
  }
}

TEST(EstimatorConfig, ShippedFileIsTheDefaults) {
  const EstimatorConfig shipped =
      load_estimator_config(std::string(HELIX_ESTIMATOR_DEPLOY_DIR) + "/default.yaml");
  const EstimatorConfig d;
  EXPECT_TRUE(shipped == d);  // the defaulted ==: every field of every model
}

TEST(EstimatorConfig, BadValuesAreRefusedNamingTheField) {
  expect_refused("gnss: {position_gate: 0}", "est.yaml: gnss.position_gate: must be > 0");
  expect_refused("gnss: {positon_gate: 5}", "gnss.positon_gate: unknown key (expected one of:");
  expect_refused("imu: {specific_force_sd: [1, 2]}", "imu.specific_force_sd: must be a list of 3");
  expect_refused("imu: {rate_hz: fast}", "imu.rate_hz: wrong type");
  expect_refused("delay_max: 3", "delay_max: must be in (0, 2] s");
  expect_refused("wind: 3", "wind: must be a mapping");
  expect_refused("status: {ok_attitude_sd: 1.0}", "status.fail_attitude_sd");
  expect_refused("vehicle_id: ''", "vehicle_id: must be 1..64 characters");
  EstimatorConfig negative;
  negative.gravity = -1.0;
  EXPECT_THROW(Estimator{negative}, EstimatorConfigError);
}

TEST(EstimatorConfig, KeysOverrideTheDefaults) {
  const EstimatorConfig c = parse_estimator_config(
      "vehicle_id: lynx-7\ngnss: {antenna_body: [0.5, 0, -1], reset_after: 3}\n"
      "delayed_fusion: false\n",
      "est.yaml");
  EXPECT_EQ(c.vehicle_id, "lynx-7");
  EXPECT_EQ(c.gnss.antenna_body, Vec3(0.5, 0.0, -1.0));
  EXPECT_EQ(c.gnss.reset_after, 3.0);
  EXPECT_FALSE(c.delayed_fusion);
}

}  // namespace
}  // namespace helix::estimator
