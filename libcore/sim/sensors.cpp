#include "sim/sensors.hpp"

#include <cmath>

#include "kinematics/angle.hpp"

namespace helix::sim {

namespace {
enum Stream : std::uint64_t { kImu = 1, kGnss = 2, kHeading = 3, kAirData = 4 };
}  // namespace

int period_steps(double rate_hz, double step) {
  if (!(rate_hz > 0.0) || !(step > 0.0)) return 0;
  const double ratio = 1.0 / (rate_hz * step);
  const double rounded = std::round(ratio);
  if (rounded < 1.0 || std::abs(ratio - rounded) > 1e-9 * rounded) return 0;
  return static_cast<int>(rounded);
}

template <class Sample>
Sensors::Channel<Sample>::Channel(const SensorTiming& timing, double step, std::uint64_t seed)
    : enabled(timing.enabled),
      period(static_cast<std::uint64_t>(std::max(period_steps(timing.rate_hz, step), 1))),
      delay(static_cast<std::uint64_t>(std::max(timing.delay_steps, 0))),
      period_s(static_cast<double>(period) * step),
      rng(seed),
      line(static_cast<std::size_t>(delay / period + 1)) {}

Sensors::Sensors(const SensorsConfig& config, double step, std::uint64_t seed)
    : config_(config),
      seed_(seed),
      step_(step),
      imu_(config.imu.timing, step, stream_seed(seed, kImu)),
      gnss_(config.gnss.timing, step, stream_seed(seed, kGnss)),
      heading_(config.heading.timing, step, stream_seed(seed, kHeading)),
      air_data_(config.air_data.timing, step, stream_seed(seed, kAirData)) {}

void Sensors::reset() { *this = Sensors(config_, step_, seed_); }

template <class Sample>
void Sensors::release(Channel<Sample>& channel, std::uint64_t k, Sample* out) {
  out->valid = false;
  Sample due;
  if (channel.line.pop_due(k, &due)) {
    *out = due;
    out->valid = true;
  }
}

const SensorFrame& Sensors::update(const Truth& truth) {
  const std::uint64_t k = truth.step;
  const SensorFaults& faults = config_.faults;
  const auto inside = [&truth](double start, double duration) {
    return duration > 0.0 && truth.time >= start && truth.time < start + duration;
  };
  if (imu_.due(k)) {
    ImuSample s;
    s.step = k;
    s.time = truth.time;
    s.specific_force_body = accel_error_.measure(
        config_.imu.specific_force, truth.specific_force_body, imu_.period_s, imu_.rng);
    s.angular_rate_body = gyro_error_.measure(config_.imu.angular_rate, truth.state.omega_body,
                                              imu_.period_s, imu_.rng);
    if (inside(faults.imu_freeze_start, faults.imu_freeze_duration) && k > 0) {
      s.specific_force_body = last_imu_.specific_force_body;
      s.angular_rate_body = last_imu_.angular_rate_body;
    }
    last_imu_ = s;
    imu_.line.push(k + imu_.delay, s);
  }
  if (gnss_.due(k) && !inside(faults.gnss_outage_start, faults.gnss_outage_duration)) {
    GnssSample s;
    s.step = k;
    s.time = truth.time;
    s.position_ned = position_error_.measure(config_.gnss.position, truth.state.r_ned,
                                             gnss_.period_s, gnss_.rng);
    if (!faults.gnss_jump.isZero() && !gnss_jumped_ && truth.time >= faults.gnss_jump_time) {
      s.position_ned += faults.gnss_jump;
      gnss_jumped_ = true;
    }
    if (!faults.gnss_offset.isZero() && truth.time >= faults.gnss_offset_time) {
      s.position_ned += faults.gnss_offset;
    }
    s.velocity_ned = velocity_error_.measure(config_.gnss.velocity, truth.velocity_ned,
                                             gnss_.period_s, gnss_.rng);
    gnss_.line.push(k + gnss_.delay, s);
  }
  if (heading_.due(k)) {
    HeadingSample s;
    s.step = k;
    s.time = truth.time;
    s.heading = kinematics::wrap_angle(heading_error_.measure(
        config_.heading.heading, truth.state.attitude.psi, heading_.period_s, heading_.rng));
    heading_.line.push(k + heading_.delay, s);
  }
  if (air_data_.due(k)) {
    AirDataSample s;
    s.step = k;
    s.time = truth.time;
    s.airspeed = airspeed_error_.measure(config_.air_data.airspeed, truth.airspeed,
                                         air_data_.period_s, air_data_.rng);
    s.baro_altitude = altitude_error_.measure(config_.air_data.altitude, -truth.state.r_ned.z(),
                                              air_data_.period_s, air_data_.rng);
    air_data_.line.push(k + air_data_.delay, s);
  }
  release(imu_, k, &frame_.imu);
  release(gnss_, k, &frame_.gnss);
  release(heading_, k, &frame_.heading);
  release(air_data_, k, &frame_.air_data);
  return frame_;
}

SensorErrors Sensors::errors() const {
  SensorErrors e;
  e.specific_force = config_.imu.specific_force.bias + accel_error_.last_walk();
  e.angular_rate = config_.imu.angular_rate.bias + gyro_error_.last_walk();
  e.gnss_position = config_.gnss.position.bias + position_error_.last_walk();
  e.gnss_velocity = config_.gnss.velocity.bias + velocity_error_.last_walk();
  e.heading = config_.heading.heading.bias + heading_error_.last_walk();
  e.airspeed = config_.air_data.airspeed.bias + airspeed_error_.last_walk();
  e.baro_altitude = config_.air_data.altitude.bias + altitude_error_.last_walk();
  return e;
}

}  // namespace helix::sim
