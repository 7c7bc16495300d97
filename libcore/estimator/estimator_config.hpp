// Configuration of the state estimator: the sensor error models it assumes (process and
// measurement noise, bias priors and walks), innovation gates, the delayed-fusion horizon, the
// state-machine thresholds. Defaults match the sensors of deploy/sim/default.yaml (docs/sim.md)
// and PX4 EKF2's gates; deploy/estimator/default.yaml lists every key.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

#include "kinematics/types.hpp"

namespace helix::estimator {

using Vec3 = kinematics::Vec3<double>;

struct ImuModel {
  double rate_hz = 50.0;  // nominal sample rate: sizes the buffers, defines "2 IMU periods"
  // White noise per sample at rate_hz (the datasheet / docs/sim.md figures).
  Vec3 specific_force_sd = Vec3::Constant(0.01);  // m/s^2
  Vec3 angular_rate_sd = Vec3::Constant(3e-4);    // rad/s
  // Quadrature error of point-sampled specific force: the interval mean is taken as the mean of
  // its end samples, wrong by up to half their difference when the force jumps at the interval's
  // start (ZOH commands, gusts); that much times this factor is added as 1-sigma process noise.
  double sample_change_factor = 1.0;
  Vec3 accel_bias_sd = Vec3::Constant(0.01);    // m/s^2, prior (tactical grade: 1 mg)
  Vec3 gyro_bias_sd = Vec3::Constant(1.5e-5);   // rad/s, prior (tactical grade: 3 deg/h)
  Vec3 accel_bias_walk = Vec3::Constant(1e-5);  // m/s^2/sqrt(s)
  Vec3 gyro_bias_walk = Vec3::Constant(1e-7);   // rad/s/sqrt(s)
  double stale_periods = 1.5;       // FAILED while no sample for this many nominal periods
  double max_gap = 0.1;             // s: a longer gap is not bridged: re-initialisation
  int frozen_samples = 2;           // FAILED after this many bit-identical repeats (0 = off)
  double max_angular_rate = 35.0;   // rad/s, range check (2000 deg/s)
  double max_specific_force = 160;  // m/s^2, range check (16 g)

  bool operator==(const ImuModel&) const = default;
};

struct GnssModel {
  Vec3 position_sd = Vec3(1.5, 1.5, 3.0);       // m, when the sample carries no sigma
  Vec3 velocity_sd = Vec3(0.05, 0.05, 0.1);     // m/s, idem
  double min_position_sd = 0.01;                // m, floor of a reported sigma
  double min_velocity_sd = 0.005;               // m/s, idem
  Vec3 position_walk = Vec3(0.02, 0.02, 0.04);  // m/sqrt(s), receiver error random walk
  double position_bias_sd = 0.0;                // m, its prior at initialisation
  Vec3 antenna_body = Vec3::Zero();             // m, lever arm of the antenna from the CG
  double position_gate = 5.0;                   // sigma (PX4 EKF2_GPS_P_GATE)
  double velocity_gate = 5.0;                   // sigma (PX4 EKF2_GPS_V_GATE)
  double timeout = 1.0;                         // s without a fused fix -> DEGRADED
  double reset_after = 5.0;                     // s of continuous rejection -> reset to GNSS
  double max_position = 1.0e6;                  // m from the origin, range check
  double max_velocity = 150.0;                  // m/s, range check

  bool operator==(const GnssModel&) const = default;
};

struct HeadingModel {
  double sd = 0.0087;       // rad, when the sample carries no sigma
  double min_sd = 0.001;    // rad, floor of a reported sigma
  double bias_sd = 0.0052;  // rad, prior of the heading bias (0.3 deg residual deviation)
  double bias_walk = 1e-6;  // rad/sqrt(s)
  double gate = 3.0;        // sigma (PX4 EKF2_HDG_GATE)
  double timeout = 2.0;     // s without a fused heading -> DEGRADED

  bool operator==(const HeadingModel&) const = default;
};

struct AirDataModel {
  double airspeed_sd = 0.5;      // m/s
  double baro_sd = 0.3;          // m
  double baro_bias_sd = 10.0;    // m, prior when no GNSS altitude at initialisation
  double baro_bias_walk = 1e-3;  // m/sqrt(s)
  double airspeed_gate = 5.0;    // sigma (PX4 EKF2_TAS_GATE)
  double baro_gate = 5.0;        // sigma (PX4 EKF2_BARO_GATE)
  double min_airspeed = 10.0;    // m/s: below, the pitot is not fused (helicopter low speed)
  double max_airspeed = 150.0;   // m/s, range check
  double min_altitude = -1000.0, max_altitude = 20000.0;  // m, range check
  double timeout = 2.0;  // s without a fused baro altitude -> DEGRADED

  bool operator==(const AirDataModel&) const = default;
};

// Horizontal wind as a first-order Gauss-Markov process per NED axis (stationary sd, correlation
// time); defaults: Dryden light turbulence at 100 m and 25 m/s (sigma_u, L_u / V).
struct WindModel {
  double sd = 1.1;                 // m/s
  double correlation_time = 10.0;  // s; 0 = random walk of intensity sd / sqrt(s)

  bool operator==(const WindModel&) const = default;
};

struct InitModel {
  double tilt_sd = 0.0175;      // rad, roll and pitch from the specific force (trim assumption)
  double max_sample_age = 0.5;  // s, heading / air data within this of the first fix

  bool operator==(const InitModel&) const = default;
};

// State machine thresholds on the 1-sigma bounds (max over the block's axes).
struct StatusThresholds {
  double ok_position_sd = 10.0, fail_position_sd = 1000.0;  // m, horizontal
  double ok_velocity_sd = 1.0, fail_velocity_sd = 20.0;     // m/s
  double ok_attitude_sd = 0.05, fail_attitude_sd = 0.3;     // rad

  bool operator==(const StatusThresholds&) const = default;
};

struct EstimatorConfig {
  std::string vehicle_id = "lynx-1";  // samples of other vehicles are rejected
  // Samples of another contract version are rejected: helix-estimator sets the contract's
  // SCHEMA_VERSION (idl/common.idl) here; not a file key.
  std::uint32_t schema_version = 2;
  double gravity = 9.80665;    // m/s^2, flat non-rotating Earth (the contract's frame)
  double delay_max = 0.2;      // s, fusion horizon (PX4 EKF2_DELAY_MAX)
  bool delayed_fusion = true;  // false: fuse on arrival, ignoring the stamp (comparison)
  ImuModel imu;
  GnssModel gnss;
  HeadingModel heading;
  AirDataModel air_data;
  WindModel wind;
  InitModel init;
  StatusThresholds status;

  bool operator==(const EstimatorConfig&) const = default;
};

// A bad configuration; what() names the field, e.g. "est.yaml: gnss.position_gate: must be > 0".
struct EstimatorConfigError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

void validate(const EstimatorConfig& config, const std::string& origin = "estimator config");

// YAML (every key optional, defaults as above; unknown keys are errors naming the field).
EstimatorConfig parse_estimator_config(const std::string& yaml_text, const std::string& origin);
EstimatorConfig load_estimator_config(const std::string& path);

}  // namespace helix::estimator
