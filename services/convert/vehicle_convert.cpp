#include "vehicle_convert.hpp"

#include <Eigen/Geometry>
#include <limits>

#include "common_convert.hpp"
#include "kinematics/euler.hpp"
#include "kinematics/geodesy.hpp"
#include "vehicle/atmosphere.hpp"

namespace helix::convert {

namespace {

constexpr int kGnssSatellites = 12;  // simulated constellation in view

// alpha as the contract's unit quaternion, scalar part >= 0.
helix::Quaternion quaternion_of(const kinematics::Mat3<double>& alpha) {
  Eigen::Quaterniond q(alpha);
  q.normalize();
  if (q.w() < 0.0) {
    q.coeffs() = -q.coeffs();
  }
  helix::Quaternion out;
  out.w(q.w());
  out.x(q.x());
  out.y(q.y());
  out.z(q.z());
  return out;
}

template <class Sample>
void fill_header(Sample& out, const std::string& vehicle_id, double time, std::uint64_t step,
                 std::uint64_t sequence) {
  out.schema_version(helix::SCHEMA_VERSION);
  out.vehicle_id(vehicle_id);
  out.stamp(to_idl_time(time));
  out.sim_step(step);
  out.sequence_number(sequence);
}

template <class Out, class Sample>
Out header_of(const Sample& s) {
  Out out;
  out.step = s.sim_step();
  out.time = from_idl_time(s.stamp());
  out.valid = true;
  return out;
}

}  // namespace

helix::VehicleState to_idl(const sim::Truth& truth, const std::string& vehicle_id) {
  helix::VehicleState out;
  out.schema_version(helix::SCHEMA_VERSION);
  out.vehicle_id(vehicle_id);
  out.stamp(to_idl_time(truth.time));
  out.sim_step(truth.step);
  const auto& s = truth.state;
  out.r_ned(to_idl(s.r_ned));
  out.v_ned(to_idl(truth.velocity_ned));
  out.v_body(to_idl(s.v_body));
  out.omega_body(to_idl(s.omega_body));
  out.attitude(to_idl(s.attitude));
  out.attitude_quaternion(quaternion_of(s.alpha()));
  out.controls(to_idl(truth.actuators));
  out.load_factor(truth.load_factor);
  out.specific_force_body(to_idl(truth.specific_force_body));
  out.wind_ned(to_idl(truth.wind_ned));
  return out;
}

sim::Truth from_idl(const helix::VehicleState& state) {
  sim::Truth out;
  out.step = state.sim_step();
  out.time = from_idl_time(state.stamp());
  out.state.r_ned = from_idl(state.r_ned());
  out.state.v_body = from_idl(state.v_body());
  out.state.omega_body = from_idl(state.omega_body());
  out.state.attitude = from_idl(state.attitude());
  out.velocity_ned = from_idl(state.v_ned());
  out.wind_ned = from_idl(state.wind_ned());
  out.air_velocity_body = out.state.v_body - out.state.alpha().transpose() * out.wind_ned;
  out.airspeed = out.air_velocity_body.norm();
  out.specific_force_body = from_idl(state.specific_force_body());
  out.load_factor = state.load_factor();
  out.actuators = from_idl(state.controls());
  return out;
}

helix::ImuSample to_idl(const sim::ImuSample& s, const std::string& vehicle_id,
                        std::uint64_t sequence) {
  helix::ImuSample out;
  fill_header(out, vehicle_id, s.time, s.step, sequence);
  out.specific_force_body(to_idl(s.specific_force_body));
  out.omega_body(to_idl(s.angular_rate_body));
  return out;
}

helix::GnssSample to_idl(const sim::GnssSample& s, const std::string& vehicle_id,
                         std::uint64_t sequence, const sim::GnssConfig& config,
                         const helix::GeodeticPoint& origin) {
  helix::GnssSample out;
  fill_header(out, vehicle_id, s.time, s.step, sequence);
  out.fix_type(helix::GNSS_FIX_TYPE_3D);
  out.satellites(kGnssSatellites);
  out.origin(origin);
  out.geodetic(to_idl(kinematics::geodetic_from_ned(s.position_ned, from_idl(origin))));
  out.r_ned(to_idl(s.position_ned));
  out.v_ned(to_idl(s.velocity_ned));
  out.r_ned_sigma(to_idl(config.position.noise_sd));
  out.v_ned_sigma(to_idl(config.velocity.noise_sd));
  return out;
}

helix::HeadingSample to_idl(const sim::HeadingSample& s, const std::string& vehicle_id,
                            std::uint64_t sequence, const sim::HeadingConfig& config) {
  helix::HeadingSample out;
  fill_header(out, vehicle_id, s.time, s.step, sequence);
  const kinematics::Vec3<double> no_field = kinematics::Vec3<double>::Zero();  // not modelled
  out.magnetic_field_body(to_idl(no_field));
  out.heading_valid(true);
  out.heading(s.heading);
  out.heading_sigma(config.heading.noise_sd);
  out.declination(0.0);
  return out;
}

helix::AirDataSample to_idl(const sim::AirDataSample& s, const std::string& vehicle_id,
                            std::uint64_t sequence, double temperature_offset) {
  helix::AirDataSample out;
  fill_header(out, vehicle_id, s.time, s.step, sequence);
  out.airspeed_valid(true);
  out.airspeed(s.airspeed);
  out.baro_altitude(s.baro_altitude);
  out.static_pressure(vehicle::isa_pressure(s.baro_altitude));
  out.temperature(vehicle::isa_temperature(s.baro_altitude, temperature_offset));
  return out;
}

sim::ImuSample from_idl(const helix::ImuSample& s) {
  auto out = header_of<sim::ImuSample>(s);
  out.specific_force_body = from_idl(s.specific_force_body());
  out.angular_rate_body = from_idl(s.omega_body());
  return out;
}

sim::GnssSample from_idl(const helix::GnssSample& s) {
  auto out = header_of<sim::GnssSample>(s);
  out.valid = s.fix_type() != helix::GNSS_FIX_TYPE_NONE;
  out.position_ned = from_idl(s.r_ned());
  out.velocity_ned = from_idl(s.v_ned());
  return out;
}

sim::HeadingSample from_idl(const helix::HeadingSample& s) {
  auto out = header_of<sim::HeadingSample>(s);
  out.valid = s.heading_valid();
  out.heading = s.heading();
  return out;
}

sim::AirDataSample from_idl(const helix::AirDataSample& s) {
  auto out = header_of<sim::AirDataSample>(s);
  out.airspeed = s.airspeed_valid() ? s.airspeed() : std::numeric_limits<double>::quiet_NaN();
  out.baro_altitude = s.baro_altitude();
  return out;
}

}  // namespace helix::convert
