#include "evaluation/sim_feed.hpp"

#include <algorithm>
#include <cstring>

#include "kinematics/euler.hpp"

namespace helix::evaluation {

SimFeed::SimFeed(const sim::SensorsConfig& sensors, const estimator::EstimatorConfig& config)
    : sensors_(sensors) {
  const std::size_t n = std::min(config.vehicle_id.size(), base_.vehicle_id.size() - 1);
  std::memcpy(base_.vehicle_id.data(), config.vehicle_id.data(), n);
  base_.schema_version = config.schema_version;
}

estimator::SampleHeader SimFeed::header(std::uint64_t step, double time,
                                        std::uint64_t* sequence) const {
  estimator::SampleHeader h = base_;
  h.stamp = time;
  h.sim_step = step;
  h.sequence_number = (*sequence)++;
  return h;
}

estimator::ImuSample SimFeed::imu(const sim::ImuSample& s) {
  estimator::ImuSample out;
  out.header = header(s.step, s.time, &imu_seq_);
  out.specific_force_body = s.specific_force_body;
  out.omega_body = s.angular_rate_body;
  return out;
}

estimator::GnssSample SimFeed::gnss(const sim::GnssSample& s) {
  estimator::GnssSample out;
  out.header = header(s.step, s.time, &gnss_seq_);
  out.fix = estimator::GnssFix::k3d;
  out.r_ned = s.position_ned;
  out.v_ned = s.velocity_ned;
  out.r_ned_sigma = sensors_.gnss.position.noise_sd;
  out.v_ned_sigma = sensors_.gnss.velocity.noise_sd;
  return out;
}

estimator::HeadingSample SimFeed::heading(const sim::HeadingSample& s) {
  estimator::HeadingSample out;
  out.header = header(s.step, s.time, &heading_seq_);
  out.heading_valid = true;
  out.heading = s.heading;
  out.heading_sigma = sensors_.heading.heading.noise_sd;
  return out;
}

estimator::AirDataSample SimFeed::air_data(const sim::AirDataSample& s) {
  estimator::AirDataSample out;
  out.header = header(s.step, s.time, &air_data_seq_);
  out.airspeed_valid = true;
  out.airspeed = s.airspeed;
  out.baro_altitude = s.baro_altitude;
  return out;
}

int SimFeed::feed(const sim::SensorFrame& frame, estimator::Estimator& estimator) {
  int refused = 0;
  if (frame.imu.valid) {
    refused += !estimator.update(imu(frame.imu)).ok();
  }
  if (frame.heading.valid) {
    refused += !estimator.update(heading(frame.heading)).ok();
  }
  if (frame.air_data.valid) {
    refused += !estimator.update(air_data(frame.air_data)).ok();
  }
  if (frame.gnss.valid) {
    refused += !estimator.update(gnss(frame.gnss)).ok();
  }
  return refused;
}

estimator::NominalState truth_state(const sim::Truth& truth, const sim::SensorErrors& errors) {
  estimator::NominalState x;
  x.r_ned = truth.state.r_ned;
  x.v_ned = truth.velocity_ned;
  x.attitude = estimator::Quaternion(truth.state.alpha()).normalized();
  x.gyro_bias_body = errors.angular_rate;
  x.accel_bias_body = errors.specific_force;
  x.wind_ne = estimator::Vec2(truth.wind_ned.x(), truth.wind_ned.y());
  x.baro_bias = errors.baro_altitude;
  x.heading_bias = errors.heading;
  x.gnss_bias_ned = errors.gnss_position;
  return x;
}

}  // namespace helix::evaluation
