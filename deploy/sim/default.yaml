# helix-sim configuration: the paper's setting (Bottasso et al. 2007, §IV-B): 50 Hz control,
# actuator and sensor models, process (turbulence) and measurement noise, delays.
# Every key is optional (built-in defaults = these values); unknown keys are errors.
# Units: SI, radians. Sources of the figures: docs/sim.md.
control_rate_hz: 50          # control step 0.02 s; zero-order-hold commands
seed: 1                      # one seed for every noise stream: same seed -> same run

integrator:
  method: cvode_bdf          # cvode_bdf | cvode_adams | rk4
  relative_tolerance: 1.0e-7
  abs_tol: {velocity: 1.0e-6, rate: 1.0e-7, angle: 1.0e-7, position: 1.0e-5}
  max_internal_steps: 5000   # per control step
  rk4_substeps: 4            # only for method rk4
  reinit_on_input_change: true   # CVODE restarts when the held inputs jump (exact ZOH)

actuators:                   # position limits: the vehicle data file's controls
  delay_steps: 1             # transport delay [control steps]
  a1:        {time_constant: 0.05, rate_limit: 0.5}   # s, rad/s (0 = none)
  b1:        {time_constant: 0.05, rate_limit: 0.5}
  theta0_mr: {time_constant: 0.05, rate_limit: 0.5}
  theta0_tr: {time_constant: 0.05, rate_limit: 1.0}

wind_ned: [0.0, 0.0, 0.0]    # steady wind (air velocity) NED, m/s

turbulence:                  # Dryden, MIL-F-8785C
  enabled: true
  wind_speed_6m: 7.72        # m/s, W20 (15 kt light, 30 kt moderate, 45 kt severe)
  probability_of_exceedance: 1.0e-2   # above 2000 ft: 1e-2 light, 1e-3 moderate, 1e-5 severe
  min_airspeed: 5.0          # m/s, floor of V in the time constants L/V

environment:
  gravity: 9.80665
  temperature_offset: 0.0    # K, ISA + dT

sensors:                     # rate_hz must divide control_rate_hz; delay in control steps
  imu:                       # tactical grade
    enabled: true
    rate_hz: 50
    delay_steps: 0
    specific_force: {noise_sd: [0.01, 0.01, 0.01], bias: [0.010, -0.008, 0.012], bias_walk: [0, 0, 0]}
    angular_rate: {noise_sd: [3.0e-4, 3.0e-4, 3.0e-4], bias: [1.5e-5, -1.0e-5, 2.0e-5], bias_walk: [0, 0, 0]}
  gnss:
    enabled: true
    rate_hz: 5
    delay_steps: 5
    position: {noise_sd: [1.5, 1.5, 3.0], bias: [0, 0, 0], bias_walk: [0.02, 0.02, 0.04]}
    velocity: {noise_sd: [0.05, 0.05, 0.1], bias: [0, 0, 0], bias_walk: [0, 0, 0]}
  heading:
    enabled: true
    rate_hz: 10
    delay_steps: 0
    heading: {noise_sd: 0.0087, bias: 0.005, bias_walk: 0}
  air_data:
    enabled: true
    rate_hz: 25
    delay_steps: 1
    airspeed: {noise_sd: 0.5, bias: 0.0, bias_walk: 0}
    altitude: {noise_sd: 0.3, bias: 1.0, bias_walk: 0}

faults:                      # injected sensor faults (estimator tests, `helix estimator evaluate`)
  gnss_outage: {start: 0.0, duration: 0.0}      # s: no GNSS fix taken in [start, start + duration); 0 = none
  gnss_jump: {time: 0.0, offset: [0, 0, 0]}     # s, m NED: the first fix at or after `time` offset once (outlier)
  gnss_offset: {time: 0.0, offset: [0, 0, 0]}   # s, m NED: every fix from `time` on offset (a real change)
  imu_freeze: {start: 0.0, duration: 0.0}       # s: the IMU repeats its last values in [start, start + duration)
