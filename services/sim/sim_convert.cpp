#include "sim_convert.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "common_convert.hpp"
#include "helix_dds/wall_clock.hpp"
#include "kinematics/euler.hpp"
#include "vehicle/atmosphere.hpp"

namespace helix::convert {

namespace {

constexpr double kEarthRadius = 6378137.0;         // m, WGS-84 semi-major axis (flat-earth offsets)
constexpr int kGnssSatellites = 12;                // simulated constellation in view
constexpr double kIsaSeaLevelPressure = 101325.0;  // Pa
constexpr double kIsaPressureExponent = 5.255876;  // g / (R L)

kinematics::Mat3<double> alpha_of(const vehicle::State<double>& s) {
  return kinematics::dcm_from_euler321(s.attitude);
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

}  // namespace

helix::Time to_idl_time(double seconds) {
  helix::Time t;
  const double whole = std::floor(seconds);
  auto nanosec = static_cast<std::int64_t>(std::llround((seconds - whole) * 1e9));
  auto sec = static_cast<std::int64_t>(whole);
  if (nanosec >= 1000000000) {
    nanosec -= 1000000000;
    sec += 1;
  }
  t.sec(static_cast<std::int32_t>(sec));
  t.nanosec(static_cast<std::uint32_t>(nanosec));
  return t;
}

double from_idl_time(const helix::Time& t) { return t.sec() + t.nanosec() * 1e-9; }

void check_bounded(const std::string& text, const std::string& what) {
  if (text.empty() || text.size() > 64) {
    throw std::invalid_argument(what + " '" + text + "' must be 1 to 64 characters");
  }
}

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
  Eigen::Quaterniond q(alpha_of(s));
  q.normalize();
  if (q.w() < 0.0) {
    q.coeffs() = -q.coeffs();
  }
  helix::Quaternion qi;
  qi.w(q.w());
  qi.x(q.x());
  qi.y(q.y());
  qi.z(q.z());
  out.attitude_quaternion(qi);
  out.controls(to_idl(truth.actuators));
  out.load_factor(truth.load_factor);
  out.specific_force_body(to_idl(truth.specific_force_body));
  out.wind_ned(to_idl(truth.wind_ned));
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
  helix::GeodeticPoint fix;
  fix.latitude(origin.latitude() + s.position_ned.x() / kEarthRadius);
  fix.longitude(origin.longitude() +
                s.position_ned.y() / (kEarthRadius * std::cos(origin.latitude())));
  fix.altitude(origin.altitude() - s.position_ned.z());
  out.geodetic(fix);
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
  // ISA troposphere at the measured (pressure) altitude.
  const double ratio =
      1.0 - vehicle::kIsaLapseRate / vehicle::kIsaSeaLevelTemperature * s.baro_altitude;
  out.static_pressure(kIsaSeaLevelPressure * std::pow(std::max(ratio, 0.0), kIsaPressureExponent));
  out.temperature(vehicle::kIsaSeaLevelTemperature * ratio + temperature_offset);
  return out;
}

helix::SimClock to_idl_clock(const sim::StepOutput& out, const std::string& run_id,
                             double step_period, bool lock_step, helix::SimRunState state) {
  helix::SimClock clock;
  clock.schema_version(helix::SCHEMA_VERSION);
  clock.run_id(run_id);
  clock.step(out.step);
  clock.stamp(to_idl_time(out.time));
  clock.step_period(step_period);
  clock.lock_step(lock_step);
  clock.real_time_factor(lock_step ? 0.0 : 1.0);
  clock.state(state);
  clock.wall_stamp(helix::dds::wall_clock_now());
  return clock;
}

}  // namespace helix::convert
