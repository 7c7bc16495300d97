// Tests of the track angle chi, eq (8), the vertical speeds and wrap_angle.
#include "kinematics/track.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "kinematics/angle.hpp"
#include "reference.hpp"

namespace helix::kinematics {
namespace {

using test::kEps;
using test::Vec3d;

TEST(TrackAngle, SignInAllFourQuadrants) {
  // NED: e1 North, e2 East. chi grows from North towards East.
  EXPECT_NEAR(track_angle(Vec3d(1.0, 1.0, 0.0)), kPi / 4.0, kEps);               // North-East
  EXPECT_NEAR(track_angle(Vec3d(-1.0, 1.0, 0.0)), 3.0 * kPi / 4.0, 2 * kEps);    // South-East
  EXPECT_NEAR(track_angle(Vec3d(-1.0, -1.0, 0.0)), -3.0 * kPi / 4.0, 2 * kEps);  // South-West
  EXPECT_NEAR(track_angle(Vec3d(1.0, -1.0, 0.0)), -kPi / 4.0, kEps);             // North-West
  EXPECT_NEAR(track_angle(Vec3d(3.0, 4.0, 0.0)), std::asin(0.8), 2 * kEps);
  EXPECT_NEAR(track_angle(Vec3d(-3.0, -4.0, 0.0)), std::asin(0.8) - kPi, 1e-14);
}

TEST(TrackAngle, CardinalDirectionsAndHalfOpenRange) {
  EXPECT_EQ(track_angle(Vec3d(20.0, 0.0, 0.0)), 0.0);
  EXPECT_EQ(track_angle(Vec3d(0.0, 20.0, 0.0)), kPi / 2.0);
  EXPECT_EQ(track_angle(Vec3d(0.0, -20.0, 0.0)), -kPi / 2.0);
  EXPECT_EQ(track_angle(Vec3d(-20.0, 0.0, 0.0)), kPi);
  EXPECT_EQ(track_angle(Vec3d(-20.0, -0.0, 0.0)), kPi);
}

TEST(TrackAngle, IgnoresTheVerticalComponent) {
  EXPECT_NEAR(track_angle(Vec3d(1.0, 1.0, -5.0)), kPi / 4.0, kEps);
  EXPECT_NEAR(track_angle(Vec3d(1.0, 1.0, 7.0)), kPi / 4.0, kEps);
}

TEST(VerticalSpeed, PaperSignIsPositiveDownClimbRatePositiveUp) {
  const Vec3d climbing(25.0, 0.0, -3.0);  // 3 m/s up
  EXPECT_EQ(vertical_speed_down(climbing), -3.0);
  EXPECT_EQ(climb_rate(climbing), 3.0);
  const Vec3d descending(25.0, 0.0, 2.0);
  EXPECT_EQ(vertical_speed_down(descending), 2.0);
  EXPECT_EQ(climb_rate(descending), -2.0);
}

TEST(WrapAngle, MapsIntoTheHalfOpenRange) {
  EXPECT_EQ(wrap_angle(0.0), 0.0);
  EXPECT_EQ(wrap_angle(1.0), 1.0);
  EXPECT_EQ(wrap_angle(kPi), kPi);
  EXPECT_EQ(wrap_angle(-kPi), kPi);
  EXPECT_NEAR(wrap_angle(3.0 * kPi), kPi, 1e-14);
  EXPECT_GT(wrap_angle(3.0 * kPi), 0.0);
  EXPECT_NEAR(wrap_angle(-3.0 * kPi), kPi, 1e-14);
  EXPECT_NEAR(wrap_angle(kPi + 0.5), -kPi + 0.5, 1e-14);
  EXPECT_NEAR(wrap_angle(-kPi - 0.5), kPi - 0.5, 1e-14);
  for (int k = -6000; k <= 6000; ++k) {
    const double a = 0.01 * k;
    const double w = wrap_angle(a);
    EXPECT_GT(w, -kPi) << a;
    EXPECT_LE(w, kPi) << a;
    // Same direction: equal cosine and sine.
    EXPECT_NEAR(std::cos(w), std::cos(a), 1e-13) << a;
    EXPECT_NEAR(std::sin(w), std::sin(a), 1e-13) << a;
  }
}

}  // namespace
}  // namespace helix::kinematics
