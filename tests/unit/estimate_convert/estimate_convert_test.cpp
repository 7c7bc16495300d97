// services/convert/estimate_convert: every field of the sensor samples reaches the estimator
// (header included, so the estimator can refuse foreign samples), and a StateEstimate carries
// the estimate with its covariance in the contract's labelled Euler layout.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "common_convert.hpp"
#include "estimate_convert.hpp"
#include "estimator_flight.hpp"
#include "kinematics/euler.hpp"
#include "vehicle_convert.hpp"

namespace helix::convert {
namespace {

namespace est = helix::estimator;

TEST(EstimateConvert, SensorSamplesKeepEveryField) {
  helix::GnssSample g;
  g.schema_version(helix::SCHEMA_VERSION);
  g.vehicle_id("lynx-7");
  g.stamp(to_idl_time(12.345678901));
  g.sim_step(617);
  g.sequence_number(61);
  g.fix_type(helix::GNSS_FIX_TYPE_2D);
  helix::Vec3 r;
  r.x(1.0);
  r.y(-2.0);
  r.z(-30.0);
  g.r_ned(r);
  g.r_ned_sigma(r);
  const est::GnssSample e = to_estimator(g);
  EXPECT_STREQ(e.header.vehicle_id.data(), "lynx-7");
  EXPECT_EQ(e.header.schema_version, helix::SCHEMA_VERSION);
  EXPECT_NEAR(e.header.stamp, 12.345678901, 1e-9);
  EXPECT_EQ(e.header.sim_step, 617u);
  EXPECT_EQ(e.header.sequence_number, 61u);
  EXPECT_EQ(e.fix, est::GnssFix::k2d);
  EXPECT_EQ(e.r_ned, est::Vec3(1.0, -2.0, -30.0));
  EXPECT_EQ(e.r_ned_sigma, est::Vec3(1.0, -2.0, -30.0));

  helix::HeadingSample h;
  h.vehicle_id(std::string(64, 'v'));  // the longest id: NUL-terminated in the libcore header
  h.heading_valid(true);
  h.heading(-3.0);
  h.heading_sigma(0.01);
  const est::HeadingSample eh = to_estimator(h);
  EXPECT_EQ(std::string(eh.header.vehicle_id.data()), std::string(64, 'v'));
  EXPECT_TRUE(eh.heading_valid);
  EXPECT_EQ(eh.heading, -3.0);
  EXPECT_EQ(eh.heading_sigma, 0.01);

  helix::AirDataSample a;
  a.airspeed_valid(false);
  a.airspeed(12.0);
  a.baro_altitude(150.0);
  const est::AirDataSample ea = to_estimator(a);
  EXPECT_FALSE(ea.airspeed_valid);
  EXPECT_EQ(ea.airspeed, 12.0);
  EXPECT_EQ(ea.baro_altitude, 150.0);

  EXPECT_EQ(to_idl(est::Status::kInitialising), helix::ESTIMATOR_STATUS_INITIALIZING);
  EXPECT_EQ(to_idl(est::Status::kOk), helix::ESTIMATOR_STATUS_VALID);
  EXPECT_EQ(to_idl(est::Status::kDegraded), helix::ESTIMATOR_STATUS_DEGRADED);
  EXPECT_EQ(to_idl(est::Status::kFailed), helix::ESTIMATOR_STATUS_INVALID);
}

// The samples helix-sim publishes (sim_convert) come back as the in-process feed makes them.
TEST(EstimateConvert, SimSamplesRoundTripThroughTheContract) {
  const est::EstimatorConfig config;
  const est::test::Recording rec =
      est::test::record_flight(sim::SimConfig{}, config, evaluation::manoeuvring_scenario(), 1.0);
  const auto& sensors = sim::SimConfig{}.sensors;
  std::uint64_t n = 0;
  for (const est::test::Step& s : rec.steps) {
    if (s.imu) {
      const est::ImuSample back = to_estimator(to_idl(s.frame.imu, "lynx-1", n++));
      EXPECT_EQ(back.omega_body, s.imu_sample.omega_body);
      EXPECT_EQ(back.specific_force_body, s.imu_sample.specific_force_body);
      EXPECT_NEAR(back.header.stamp, s.imu_sample.header.stamp, 1e-9);
      EXPECT_EQ(back.header.sim_step, s.imu_sample.header.sim_step);
    }
    if (s.gnss) {
      const est::GnssSample back =
          to_estimator(to_idl(s.frame.gnss, "lynx-1", 0, sensors.gnss, {}));
      EXPECT_EQ(back.r_ned, s.gnss_sample.r_ned);
      EXPECT_EQ(back.v_ned_sigma, s.gnss_sample.v_ned_sigma);
      EXPECT_EQ(back.fix, est::GnssFix::k3d);
    }
  }
  EXPECT_EQ(n, 51u);
}

TEST(EstimateConvert, StateEstimateCarriesTheLabelledEulerCovariance) {
  const est::EstimatorConfig config;
  const est::test::Recording rec =
      est::test::record_flight(sim::SimConfig{}, config, evaluation::manoeuvring_scenario(), 5.0);
  est::Estimator e(config);
  for (const est::test::Step& s : rec.steps) est::test::feed(e, s);
  ASSERT_EQ(e.status().status, est::Status::kOk);
  helix::StateEstimate out;
  to_idl(e, "lynx-1", 250, 9, out);
  const est::Estimate& x = e.estimate();
  EXPECT_EQ(out.sim_step(), 250u);
  EXPECT_EQ(out.sequence_number(), 9u);
  EXPECT_EQ(out.status(), helix::ESTIMATOR_STATUS_VALID);
  EXPECT_NEAR(from_idl_time(out.stamp()), 5.0, 1e-9);
  EXPECT_EQ(out.r_ned().x(), x.state.r_ned.x());
  EXPECT_EQ(out.heading_bias(), x.state.heading_bias);
  EXPECT_EQ(out.gnss_position_bias_ned().z(), x.state.gnss_bias_ned.z());
  ASSERT_EQ(out.n(), 22u);
  ASSERT_EQ(out.covariance_labels().size(), 22u);
  ASSERT_EQ(out.covariance().size(), 22u * 22u);
  std::set<std::string> labels;
  for (const auto& l : out.covariance_labels()) labels.insert(l.to_string());
  EXPECT_EQ(labels.size(), 22u);
  for (const char* l : {"r_ned.x", "attitude.psi", "wind_ned.y", "baro_altitude_bias",
                        "heading_bias", "gnss_position_bias_ned.z"}) {
    EXPECT_EQ(labels.count(l), 1u) << l;
  }
  const est::Covariance pe = est::euler_covariance(e.covariance(), x.state.attitude);
  for (int i = 0; i < 22; ++i) {
    for (int j = 0; j < 22; ++j) {
      EXPECT_EQ(out.covariance()[static_cast<std::size_t>(22 * i + j)], pe(i, j));
      EXPECT_NEAR(out.covariance()[static_cast<std::size_t>(22 * i + j)],
                  out.covariance()[static_cast<std::size_t>(22 * j + i)], 1e-18);
    }
  }
  // The quaternion (w >= 0) and the Euler angles describe the same attitude; v_body = alpha^T v.
  const auto& q = out.attitude_quaternion();
  EXPECT_GE(q.w(), 0.0);
  const est::Mat3 from_q = est::Quaternion(q.w(), q.x(), q.y(), q.z()).toRotationMatrix();
  const est::Mat3 from_e = kinematics::dcm_from_euler321(kinematics::Euler321<double>{
      out.attitude().psi(), out.attitude().theta(), out.attitude().phi()});
  EXPECT_LT((from_q - from_e).cwiseAbs().maxCoeff(), 1e-12);
  const est::Vec3 v_body = from_q.transpose() * x.state.v_ned;
  EXPECT_NEAR(out.v_body().x(), v_body.x(), 1e-9);
  EXPECT_NEAR(out.load_factor(), x.specific_force_body.norm() / 9.80665, 1e-12);
}

}  // namespace
}  // namespace helix::convert
