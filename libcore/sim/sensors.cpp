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
  if (imu_.due(k)) {
    ImuSample s;
    s.step = k;
    s.time = truth.time;
    s.specific_force_body = accel_error_.measure(
        config_.imu.specific_force, truth.specific_force_body, imu_.period_s, imu_.rng);
    s.angular_rate_body = gyro_error_.measure(config_.imu.angular_rate, truth.state.omega_body,
                                              imu_.period_s, imu_.rng);
    imu_.line.push(k + imu_.delay, s);
  }
  if (gnss_.due(k)) {
    GnssSample s;
    s.step = k;
    s.time = truth.time;
    s.position_ned = position_error_.measure(config_.gnss.position, truth.state.r_ned,
                                             gnss_.period_s, gnss_.rng);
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

}  // namespace helix::sim
