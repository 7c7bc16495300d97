# helix-estimator configuration: the error-state EKF (docs/estimator.md). Every key is optional
# (built-in defaults = these values); unknown keys are errors. Units: SI, radians.
# The sensor figures match deploy/sim/default.yaml (docs/sim.md); gates are PX4 EKF2's.
vehicle_id: lynx-1           # samples of other vehicles are rejected (helix-estimator --vehicle-id overrides)
gravity: 9.80665             # m/s^2, flat non-rotating Earth (the contract's NED frame)
delay_max: 0.2               # s, fusion horizon: oldest measurement fused at its own instant (PX4 EKF2_DELAY_MAX)
delayed_fusion: true         # false: fuse on arrival, ignoring stamps (for comparison only)

imu:
  rate_hz: 50                # nominal rate: buffer size, "2 IMU periods"
  specific_force_sd: [0.01, 0.01, 0.01]   # m/s^2 per sample (tactical grade, docs/sim.md)
  angular_rate_sd: [3.0e-4, 3.0e-4, 3.0e-4]  # rad/s per sample
  sample_change_factor: 1.0  # + half the change between consecutive specific-force samples as 1-sigma
                             #   process noise: the quadrature error of point samples (docs/estimator.md)
  accel_bias_sd: [0.01, 0.01, 0.01]       # m/s^2, prior (1 mg, tactical grade)
  gyro_bias_sd: [1.5e-5, 1.5e-5, 1.5e-5]  # rad/s, prior (3 deg/h)
  accel_bias_walk: [1.0e-5, 1.0e-5, 1.0e-5]  # m/s^2/sqrt(s)
  gyro_bias_walk: [1.0e-7, 1.0e-7, 1.0e-7]   # rad/s/sqrt(s)
  stale_periods: 1.5         # FAILED while no sample for this many periods (checked at 2 periods)
  max_gap: 0.1               # s: longer IMU gaps are not bridged (re-initialisation)
  frozen_samples: 2          # FAILED after this many bit-identical repeats (0 = off)
  max_angular_rate: 35.0     # rad/s, range check
  max_specific_force: 160    # m/s^2, range check

gnss:
  position_sd: [1.5, 1.5, 3.0]      # m, used when a sample carries no sigma
  velocity_sd: [0.05, 0.05, 0.1]    # m/s, idem
  min_position_sd: 0.01             # m, floor of a reported sigma
  min_velocity_sd: 0.005            # m/s
  position_walk: [0.02, 0.02, 0.04] # m/sqrt(s), receiver error random walk (a state)
  position_bias_sd: 0.0             # m, its prior at initialisation
  antenna_body: [0, 0, 0]           # m, lever arm from the CG
  position_gate: 5.0                # sigma
  velocity_gate: 5.0                # sigma
  timeout: 1.0                      # s without a fused fix -> DEGRADED
  reset_after: 5.0                  # s of continuous rejection -> reset to GNSS
  max_position: 1.0e6               # m, range check
  max_velocity: 150.0               # m/s, range check

heading:
  sd: 0.0087                 # rad, used when a sample carries no sigma
  min_sd: 0.001              # rad, floor of a reported sigma
  bias_sd: 0.0052            # rad, prior of the heading bias (0.3 deg residual deviation)
  bias_walk: 1.0e-6          # rad/sqrt(s)
  gate: 3.0                  # sigma
  timeout: 2.0               # s without a fused heading -> DEGRADED

air_data:
  airspeed_sd: 0.5           # m/s
  baro_sd: 0.3               # m
  baro_bias_sd: 10.0         # m, prior when no GNSS altitude at initialisation
  baro_bias_walk: 1.0e-3     # m/sqrt(s)
  airspeed_gate: 5.0         # sigma
  baro_gate: 5.0             # sigma
  min_airspeed: 10.0         # m/s: slower, the pitot is not fused
  max_airspeed: 150.0        # m/s, range check
  min_altitude: -1000.0      # m, range check
  max_altitude: 20000.0      # m, range check
  timeout: 2.0               # s without a fused baro altitude -> DEGRADED

wind:                        # horizontal wind, first-order Gauss-Markov per axis
  sd: 1.1                    # m/s (Dryden light turbulence sigma_u at 100 m)
  correlation_time: 10.0     # s (L_u / V at 25 m/s); 0 = random walk of intensity sd/sqrt(s)

init:
  tilt_sd: 0.0175            # rad, roll/pitch sigma of the in-flight alignment
  max_sample_age: 0.5        # s, heading / air data used with the first fix

status:                      # 1-sigma bounds (max over the block's horizontal/all axes)
  ok_position_sd: 10.0       # m: above -> DEGRADED
  fail_position_sd: 1000.0   # m: above -> FAILED
  ok_velocity_sd: 1.0
  fail_velocity_sd: 20.0
  ok_attitude_sd: 0.05
  fail_attitude_sd: 0.3
