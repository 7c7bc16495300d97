// Sensor models, each sampled every `period` control steps and released `delay_steps` later
// (exact to the step), with white noise, bias and random-walk bias (sensor_noise.hpp): IMU
// (specific force s_aero/m and angular rate, body axes), GNSS (position, velocity NED),
// magnetic heading, air data (airspeed, barometric altitude).
#pragma once

#include <cstdint>

#include "sim/delay_line.hpp"
#include "sim/random.hpp"
#include "sim/sensor_noise.hpp"
#include "sim/truth.hpp"

namespace helix::sim {

struct SensorTiming {
  bool enabled = true;
  double rate_hz = 50.0;  // must divide the control rate: period = control rate / rate steps
  int delay_steps = 0;    // transport delay [control steps]
};

// Defaults: a tactical-grade IMU (Groves 2013, Table 4.1-4.2 class; Honeywell HG1700 class):
// gyro ARW 0.15 deg/sqrt(h) -> sd = ARW sqrt(50 Hz) = 3e-4 rad/s, bias ~3 deg/h;
// accelerometer VRW ~0.085 m/s/sqrt(h) -> sd 0.01 m/s^2 at 50 Hz, bias ~1 mg.
struct ImuConfig {
  SensorTiming timing{true, 50.0, 0};
  VectorNoise specific_force{Vec3::Constant(0.01), Vec3(0.010, -0.008, 0.012), Vec3::Zero()};
  VectorNoise angular_rate{Vec3::Constant(3e-4), Vec3(1.5e-5, -1.0e-5, 2.0e-5), Vec3::Zero()};
};

// Defaults: a single-frequency GPS receiver (u-blox M8 class datasheet: 2.5 m CEP horizontal,
// 0.05 m/s velocity; GPS SPS Performance Standard 2020 for the vertical ~2x horizontal), 5 Hz,
// 0.1 s latency; the slowly varying error as a random-walk bias.
struct GnssConfig {
  SensorTiming timing{true, 5.0, 5};
  VectorNoise position{Vec3(1.5, 1.5, 3.0), Vec3::Zero(), Vec3(0.02, 0.02, 0.04)};
  VectorNoise velocity{Vec3(0.05, 0.05, 0.1), Vec3::Zero(), Vec3::Zero()};
};

// Defaults: a compensated magnetometer heading, 0.5 deg noise, 0.3 deg residual deviation, 10 Hz.
struct HeadingConfig {
  SensorTiming timing{true, 10.0, 0};
  ScalarNoise heading{0.0087, 0.005, 0.0};
};

// Defaults: pitot-static air data at 25 Hz, 20 ms latency: airspeed 0.5 m/s, baro altitude 0.3 m
// noise with a 1 m setting (QNH) bias.
struct AirDataConfig {
  SensorTiming timing{true, 25.0, 1};
  ScalarNoise airspeed{0.5, 0.0, 0.0};
  ScalarNoise altitude{0.3, 1.0, 0.0};
};

// Injected sensor faults (estimator tests and evaluations); none by default. Times are sim
// times of the measured truth (sample stamps).
struct SensorFaults {
  double gnss_outage_start = 0.0;     // s: no GNSS fix is taken in [start, start + duration)
  double gnss_outage_duration = 0.0;  // s, 0 = none
  double gnss_jump_time = 0.0;        // s: the first fix at or after it is offset once (outlier)
  Vec3 gnss_jump = Vec3::Zero();      // m, NED, zero = none
  double gnss_offset_time = 0.0;      // s: every fix from then on is offset (a real change)
  Vec3 gnss_offset = Vec3::Zero();    // m, NED, zero = none
  double imu_freeze_start = 0.0;  // s: the IMU repeats its last values in [start, start + duration)
  double imu_freeze_duration = 0.0;  // s, 0 = none
};

struct SensorsConfig {
  ImuConfig imu;
  GnssConfig gnss;
  HeadingConfig heading;
  AirDataConfig air_data;
  SensorFaults faults;
};

// The error each channel adds besides white noise (constant bias + random walk), as applied to
// the last sample taken: the truth of the biases an estimator estimates.
struct SensorErrors {
  Vec3 specific_force = Vec3::Zero();  // m/s^2
  Vec3 angular_rate = Vec3::Zero();    // rad/s
  Vec3 gnss_position = Vec3::Zero();   // m
  Vec3 gnss_velocity = Vec3::Zero();   // m/s
  double heading = 0.0;                // rad
  double airspeed = 0.0;               // m/s
  double baro_altitude = 0.0;          // m
};

// `time` is the sim time of the truth that was measured; `valid` is true at the step where a new
// sample is released (its delay after `time`); otherwise the previous sample is repeated.
struct SampleStamp {
  std::uint64_t step = 0;  // step of the measured truth (SimClock.step, the IDL sim_step)
  double time = 0.0;
  bool valid = false;

  bool operator==(const SampleStamp&) const = default;
};

struct ImuSample : SampleStamp {
  Vec3 specific_force_body = Vec3::Zero();  // m/s^2
  Vec3 angular_rate_body = Vec3::Zero();    // rad/s

  bool operator==(const ImuSample&) const = default;
};

struct GnssSample : SampleStamp {
  Vec3 position_ned = Vec3::Zero();  // m
  Vec3 velocity_ned = Vec3::Zero();  // m/s

  bool operator==(const GnssSample&) const = default;
};

struct HeadingSample : SampleStamp {
  double heading = 0.0;  // rad, magnetic = true (no declination), (-pi, pi]

  bool operator==(const HeadingSample&) const = default;
};

struct AirDataSample : SampleStamp {
  double airspeed = 0.0;       // m/s, true airspeed
  double baro_altitude = 0.0;  // m, positive up

  bool operator==(const AirDataSample&) const = default;
};

struct SensorFrame {
  ImuSample imu;
  GnssSample gnss;
  HeadingSample heading;
  AirDataSample air_data;
};

// Sample period in steps of a rate at the control step, or 0 if it is not a whole number >= 1.
int period_steps(double rate_hz, double step);

class Sensors {
 public:
  Sensors(const SensorsConfig& config, double step, std::uint64_t seed);

  void reset();
  // Samples the truth of step k (if due) and releases what is due at step k.
  const SensorFrame& update(const Truth& truth);
  const SensorFrame& frame() const { return frame_; }
  SensorErrors errors() const;

 private:
  template <class Sample>
  struct Channel {
    Channel(const SensorTiming& timing, double step, std::uint64_t seed);
    bool due(std::uint64_t k) const { return enabled && k % period == 0; }
    bool enabled;
    std::uint64_t period;
    std::uint64_t delay;
    double period_s;
    Rng rng;
    DelayLine<Sample> line;
  };
  template <class Sample>
  static void release(Channel<Sample>& channel, std::uint64_t k, Sample* out);

  SensorsConfig config_;
  std::uint64_t seed_;
  double step_;
  Channel<ImuSample> imu_;
  Channel<GnssSample> gnss_;
  Channel<HeadingSample> heading_;
  Channel<AirDataSample> air_data_;
  VectorError accel_error_, gyro_error_, position_error_, velocity_error_;
  ScalarError heading_error_, airspeed_error_, altitude_error_;
  bool gnss_jumped_ = false;
  ImuSample last_imu_;
  SensorFrame frame_;
};

}  // namespace helix::sim
