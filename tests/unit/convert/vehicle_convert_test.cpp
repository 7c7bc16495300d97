// The vehicle contract (vehicle.idl) both ways: the truth and each sensor sample with every
// field distinct; the derived IDL fields against independent references: the attitude
// quaternion against the Euler 3-2-1 closed form, the GNSS fix against the flat-earth offsets of
// the origin's WGS-84 radii, the air data against the ISA table.
#include "vehicle_convert.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common_convert.hpp"
#include "distinct.hpp"
#include "reference.hpp"

namespace helix::convert::test {
namespace {

sim::Truth distinct_truth() {
  Distinct d;
  sim::Truth t;
  t.step = 123456789012ULL;
  t.time = 4321.125;  // whole nanoseconds: exact through Time
  t.state.r_ned = d.vec3();
  t.state.v_body = d.vec3();
  t.state.omega_body = d.vec3();
  const kinematics::Euler321<double> e = d.attitude();
  t.state.attitude = e;
  t.velocity_ned = d.vec3();
  t.wind_ned = d.vec3();
  t.air_velocity_body = t.state.v_body - alpha_321(e).transpose() * t.wind_ned;
  t.airspeed = t.air_velocity_body.norm();
  t.specific_force_body = d.vec3();
  t.load_factor = d.value();
  t.actuators = d.controls();
  return t;
}

TEST(VehicleConvert, TruthToVehicleStateToTruthGivesEveryFieldBack) {
  const sim::Truth t = distinct_truth();
  const sim::Truth back = from_idl(to_idl(t, "lynx-1"));
  EXPECT_EQ(back.step, t.step);
  EXPECT_EQ(back.time, t.time);
  expect_same(back.state.r_ned, t.state.r_ned, "r_ned");
  expect_same(back.state.v_body, t.state.v_body, "v_body");
  expect_same(back.state.omega_body, t.state.omega_body, "omega_body");
  expect_same(back.state.attitude, t.state.attitude, "attitude");
  expect_same(back.velocity_ned, t.velocity_ned, "velocity_ned");
  expect_same(back.wind_ned, t.wind_ned, "wind_ned");
  expect_same(back.specific_force_body, t.specific_force_body, "specific_force_body");
  EXPECT_EQ(back.load_factor, t.load_factor);
  expect_same(back.actuators, t.actuators, "actuators");
  // Not in VehicleState: derived from v_body, the attitude and the wind.
  EXPECT_LT((back.air_velocity_body - t.air_velocity_body).norm(), 1e-12 * t.airspeed);
  EXPECT_NEAR(back.airspeed, t.airspeed, 1e-12 * t.airspeed);
}

TEST(VehicleConvert, VehicleStateCarriesTheAttitudeAsAQuaternionToo) {
  const sim::Truth t = distinct_truth();
  const helix::VehicleState s = to_idl(t, "lynx-1");
  EXPECT_EQ(s.schema_version(), helix::SCHEMA_VERSION);
  EXPECT_EQ(s.vehicle_id().to_string(), "lynx-1");
  EXPECT_EQ(s.sim_step(), t.step);
  const auto q = quaternion_321(t.state.attitude);
  EXPECT_GE(s.attitude_quaternion().w(), 0.0);
  EXPECT_NEAR(s.attitude_quaternion().w(), q[0], 1e-15);
  EXPECT_NEAR(s.attitude_quaternion().x(), q[1], 1e-15);
  EXPECT_NEAR(s.attitude_quaternion().y(), q[2], 1e-15);
  EXPECT_NEAR(s.attitude_quaternion().z(), q[3], 1e-15);
  // IDL -> libcore -> IDL: the same sample (the quaternion derived again).
  EXPECT_TRUE(to_idl(from_idl(s), "lynx-1") == s);
}

TEST(VehicleConvert, ImuSampleRoundTrip) {
  Distinct d;
  const sim::ImuSample imu{{987654321ULL, 12.5, true}, d.vec3(), d.vec3()};
  const helix::ImuSample idl = to_idl(imu, "lynx-1", 77);
  EXPECT_EQ(idl.sequence_number(), 77u);
  EXPECT_EQ(idl.sim_step(), imu.step);
  const sim::ImuSample back = from_idl(idl);
  EXPECT_TRUE(back == imu);  // the defaulted ==: every field, bit for bit
  EXPECT_TRUE(to_idl(back, "lynx-1", 77) == idl);
}

TEST(VehicleConvert, GnssSamplePlacesTheFixOnWgs84AroundTheOrigin) {
  Distinct d;
  const sim::GnssSample gnss{{5550ULL, 27.75, true}, d.vec3(), d.vec3()};
  sim::GnssConfig config;
  config.position.noise_sd = d.vec3();
  config.velocity.noise_sd = d.vec3();
  helix::GeodeticPoint origin;
  origin.latitude(0.7853981633974483);  // 45 deg
  origin.longitude(-0.1234567890123457);
  origin.altitude(250.0);
  const helix::GnssSample idl = to_idl(gnss, "lynx-1", 3, config, origin);
  EXPECT_EQ(idl.fix_type(), helix::GNSS_FIX_TYPE_3D);
  EXPECT_TRUE(idl.origin() == origin);
  expect_same(from_idl(idl.r_ned_sigma()), config.position.noise_sd, "r_ned_sigma");
  expect_same(from_idl(idl.v_ned_sigma()), config.velocity.noise_sd, "v_ned_sigma");
  // At 45 deg: M = 6367381.816 m, N = 6388838.290 m (WGS-84), plus the origin's altitude.
  const double m = 6367381.816 + 250.0;
  const double n = (6388838.290 + 250.0) * std::cos(origin.latitude());
  EXPECT_NEAR(idl.geodetic().latitude(), origin.latitude() + gnss.position_ned.x() / m, 1e-15);
  EXPECT_NEAR(idl.geodetic().longitude(), origin.longitude() + gnss.position_ned.y() / n, 1e-15);
  EXPECT_EQ(idl.geodetic().altitude(), 250.0 - gnss.position_ned.z());
  const sim::GnssSample back = from_idl(idl);
  EXPECT_TRUE(back == gnss);  // the defaulted ==: every field, bit for bit
  EXPECT_TRUE(to_idl(back, "lynx-1", 3, config, origin) == idl);
  helix::GnssSample no_fix = idl;
  no_fix.fix_type(helix::GNSS_FIX_TYPE_NONE);
  EXPECT_FALSE(from_idl(no_fix).valid);
}

TEST(VehicleConvert, HeadingSampleRoundTrip) {
  Distinct d;
  const sim::HeadingSample heading{{42ULL, 0.375, true}, d.value()};
  sim::HeadingConfig config;
  config.heading.noise_sd = d.positive();
  const helix::HeadingSample idl = to_idl(heading, "lynx-1", 9, config);
  EXPECT_EQ(idl.heading_sigma(), config.heading.noise_sd);
  EXPECT_TRUE(idl.heading_valid());
  const sim::HeadingSample back = from_idl(idl);
  EXPECT_EQ(back.step, heading.step);
  EXPECT_EQ(back.time, heading.time);
  EXPECT_EQ(back.heading, heading.heading);
  EXPECT_TRUE(back.valid);
  EXPECT_TRUE(to_idl(back, "lynx-1", 9, config) == idl);
  helix::HeadingSample raw = idl;
  raw.heading_valid(false);
  EXPECT_FALSE(from_idl(raw).valid);
}

TEST(VehicleConvert, AirDataCarriesTheIsaPressureAndTemperature) {
  const sim::AirDataSample air{{8ULL, 1.5, true}, 23.456789012345678, 1000.0};
  const helix::AirDataSample idl = to_idl(air, "lynx-1", 5, 7.25);
  EXPECT_NEAR(idl.static_pressure(), 89874.6, 0.06);     // ISA table, 1000 m
  EXPECT_NEAR(idl.temperature(), 281.65 + 7.25, 1e-12);  // ISA + 7.25 K
  EXPECT_EQ(idl.airspeed(), air.airspeed);
  EXPECT_EQ(idl.baro_altitude(), air.baro_altitude);
  const sim::AirDataSample back = from_idl(idl);
  EXPECT_EQ(back.step, air.step);
  EXPECT_EQ(back.time, air.time);
  EXPECT_EQ(back.airspeed, air.airspeed);
  EXPECT_EQ(back.baro_altitude, air.baro_altitude);
  EXPECT_TRUE(to_idl(back, "lynx-1", 5, 7.25) == idl);
  EXPECT_NEAR(
      to_idl(sim::AirDataSample{{0, 0.0, true}, 0.0, 5000.0}, "v", 0, 0.0).static_pressure(),
      54019.9, 0.06);
  helix::AirDataSample hover = idl;
  hover.airspeed_valid(false);
  EXPECT_TRUE(std::isnan(from_idl(hover).airspeed));
  EXPECT_EQ(from_idl(hover).baro_altitude, air.baro_altitude);
}

}  // namespace
}  // namespace helix::convert::test
