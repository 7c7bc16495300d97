// The contract's building blocks (common.idl): vectors, Euler angles, controls, row-major
// matrices, geodetic points and times, both ways, every component distinct; Time against its
// definition (sec + nanosec 1e-9 with 0 <= nanosec < 1e9, also for negative times).
#include "common_convert.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "distinct.hpp"

namespace helix::convert::test {
namespace {

TEST(CommonConvert, VectorsAnglesControlsRoundTrip) {
  Distinct d;
  const Vec3d v = d.vec3();
  expect_same(from_idl(to_idl(v)), v, "Vec3");
  const helix::Vec3 vi = to_idl(v);
  EXPECT_EQ(vi.x(), v.x());
  EXPECT_EQ(vi.y(), v.y());
  EXPECT_EQ(vi.z(), v.z());

  const kinematics::Euler321<double> e = d.attitude();
  expect_same(from_idl(to_idl(e)), e, "Euler321");
  const helix::Euler321 ei = to_idl(e);
  EXPECT_EQ(ei.phi(), e.phi);
  EXPECT_EQ(ei.theta(), e.theta);
  EXPECT_EQ(ei.psi(), e.psi);

  const vehicle::Controls<double> u = d.controls();
  expect_same(from_idl(to_idl(u)), u, "Controls");
  const helix::Controls ui = to_idl(u);
  EXPECT_EQ(ui.a1(), u.a1);
  EXPECT_EQ(ui.b1(), u.b1);
  EXPECT_EQ(ui.theta0_mr(), u.theta0_mr);
  EXPECT_EQ(ui.theta0_tr(), u.theta0_tr);
}

TEST(CommonConvert, Matrix3IsRowMajor) {
  Distinct d;
  const Mat3d m = d.mat3();
  const helix::Matrix3 mi = to_idl(m);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      EXPECT_EQ(mi.m()[static_cast<std::size_t>(3 * i + j)], m(i, j)) << i << ", " << j;
    }
  }
  EXPECT_EQ(from_idl(mi), m);
}

TEST(CommonConvert, GeodeticPointRoundTrip) {
  Distinct d;
  const kinematics::Geodetic<double> p{d.value(), d.value(), d.value()};
  const helix::GeodeticPoint pi = to_idl(p);
  EXPECT_EQ(pi.latitude(), p.latitude);
  EXPECT_EQ(pi.longitude(), p.longitude);
  EXPECT_EQ(pi.altitude(), p.altitude);
  const kinematics::Geodetic<double> back = from_idl(pi);
  EXPECT_EQ(back.latitude, p.latitude);
  EXPECT_EQ(back.longitude, p.longitude);
  EXPECT_EQ(back.altitude, p.altitude);
}

TEST(CommonConvert, TimesToTheNearestNanosecond) {
  const helix::Time quarter = to_idl_time(-0.25);
  EXPECT_EQ(quarter.sec(), -1);
  EXPECT_EQ(quarter.nanosec(), 750000000u);
  const helix::Time t = to_idl_time(1234.5678901234);
  EXPECT_EQ(t.sec(), 1234);
  EXPECT_EQ(t.nanosec(), 567890123u);
  // Rounding up to a whole second carries into sec; nanosec stays below 1e9.
  const helix::Time carry = to_idl_time(7.9999999999);
  EXPECT_EQ(carry.sec(), 8);
  EXPECT_EQ(carry.nanosec(), 0u);
  for (double s : {0.0, 1e-9, -1e-9, 0.1, -3.2500000004, 86400.123456789, -1e6 - 0.5}) {
    const helix::Time ti = to_idl_time(s);
    EXPECT_LT(ti.nanosec(), 1000000000u) << s;
    EXPECT_NEAR(from_idl_time(ti), s, 0.5e-9 + 1e-15 * std::abs(s)) << s;
  }
  helix::Time idl;
  idl.sec(-5);
  idl.nanosec(123456789);
  EXPECT_DOUBLE_EQ(from_idl_time(idl), -5.0 + 0.123456789);
  const helix::Time back = to_idl_time(from_idl_time(idl));
  EXPECT_EQ(back.sec(), -5);
  EXPECT_EQ(back.nanosec(), 123456789u);
}

TEST(CommonConvert, BoundedStringsAreCheckedNotCut) {
  EXPECT_NO_THROW(check_bounded(std::string(64, 'v'), "--vehicle-id"));
  EXPECT_NO_THROW(check_bounded("", "mission name", true));
  try {
    check_bounded(std::string(65, 'v'), "--vehicle-id");
    FAIL() << "65 characters accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--vehicle-id"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("1 to 64"), std::string::npos) << e.what();
  }
  EXPECT_THROW(check_bounded("", "--run-id"), std::invalid_argument);
}

}  // namespace
}  // namespace helix::convert::test
