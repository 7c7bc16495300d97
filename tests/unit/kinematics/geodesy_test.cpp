// Flat-earth geodesy against independent references: the published WGS-84 radii of curvature,
// the nautical mile, and the exact ellipsoid (geodetic -> ECEF -> local NED by the rotation of
// the origin's tangent frame), whose difference to the tangent plane is second order.
#include "kinematics/geodesy.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace helix::kinematics {
namespace {

using Vec3d = Vec3<double>;
using Point = Geodetic<double>;

double deg(double degrees) { return degrees * kPi / 180.0; }

// Geodetic -> ECEF on WGS-84, the closed form.
Vec3d ecef(const Point& p) {
  const double a = 6378137.0;
  const double e2 = 6.69437999014e-3;  // WGS-84 first eccentricity squared (published value)
  const double s = std::sin(p.latitude);
  const double n = a / std::sqrt(1.0 - e2 * s * s);
  return Vec3d((n + p.altitude) * std::cos(p.latitude) * std::cos(p.longitude),
               (n + p.altitude) * std::cos(p.latitude) * std::sin(p.longitude),
               (n * (1.0 - e2) + p.altitude) * s);
}

// The exact NED components of `point` - `origin` in the origin's tangent frame.
Vec3d exact_ned(const Point& point, const Point& origin) {
  const Vec3d d = ecef(point) - ecef(origin);
  const double sl = std::sin(origin.latitude), cl = std::cos(origin.latitude);
  const double so = std::sin(origin.longitude), co = std::cos(origin.longitude);
  return Vec3d(-sl * co * d.x() - sl * so * d.y() + cl * d.z(), -so * d.x() + co * d.y(),
               -cl * co * d.x() - cl * so * d.y() - sl * d.z());
}

TEST(Geodesy, RadiiOfCurvatureAreTheWgs84Ones) {
  // NIMA TR8350.2: M(0) = a (1 - e^2), N(0) = a, M(90) = N(90) = a^2 / b.
  EXPECT_NEAR(meridian_radius(0.0), 6335439.327, 1e-3);
  EXPECT_NEAR(prime_vertical_radius(0.0), 6378137.000, 1e-3);
  EXPECT_NEAR(meridian_radius(deg(45.0)), 6367381.816, 1e-3);
  EXPECT_NEAR(prime_vertical_radius(deg(45.0)), 6388838.290, 1e-3);
  EXPECT_NEAR(meridian_radius(deg(90.0)), 6399593.626, 1e-3);
  EXPECT_NEAR(prime_vertical_radius(deg(90.0)), 6399593.626, 1e-3);
  EXPECT_NEAR(kWgs84EccentricitySquared, 6.69437999014e-3, 1e-14);
}

TEST(Geodesy, AMinuteOfLatitudeAt45DegreesIsANauticalMile) {
  // The nautical mile (1852 m) is the mean minute of latitude; at 45 deg it is 1852.2 m.
  const Point origin{deg(45.0) - deg(1.0 / 120.0), 0.0, 0.0};
  const Point north{deg(45.0) + deg(1.0 / 120.0), 0.0, 0.0};
  EXPECT_NEAR(ned_from_geodetic(north, origin).x(), 1852.2, 0.3);
}

TEST(Geodesy, SmallOffsetsAgreeWithTheEllipsoidToSecondOrder) {
  // The tangent plane differs from the ellipsoid by O(d^2 / R): 1.6e-5 m at 10 m. A wrong radius
  // (the sphere of radius a, 0.7 % off in latitude) would be 7 cm off at 10 m.
  for (double lat : {-60.0, -20.0, 0.0, 37.0, 45.0, 60.0}) {
    const Point origin{deg(lat), deg(-122.4), 350.0};
    for (const Vec3d& r : {Vec3d(10, 0, 0), Vec3d(0, 10, 0), Vec3d(0, 0, -10), Vec3d(7, -6, 3)}) {
      const Point p = geodetic_from_ned(r, origin);
      const Vec3d exact = exact_ned(p, origin);
      EXPECT_LT((exact - r).norm(), 1e-4) << "lat " << lat << " r " << r.transpose();
    }
  }
}

TEST(Geodesy, KilometreOffsetsStayWithinTheFlatEarthBound) {
  // |error| <= d^2 / R (1 + |tan lat|): the drop of the tangent plane and the meridian
  // convergence over the offset d.
  for (double lat : {0.0, 45.0, 60.0}) {
    const Point origin{deg(lat), deg(10.0), 120.0};
    for (const Vec3d& r : {Vec3d(1000, 0, 0), Vec3d(0, 1000, 0), Vec3d(700, -700, -50)}) {
      const double d = r.norm();
      const double bound = d * d / 6.3e6 * (1.0 + std::abs(std::tan(origin.latitude)));
      const Vec3d exact = exact_ned(geodetic_from_ned(r, origin), origin);
      EXPECT_LT((exact - r).norm(), bound) << "lat " << lat << " r " << r.transpose();
    }
  }
}

TEST(Geodesy, RoundTripAndAltitude) {
  const Point origin{0.6457718232379019, -2.1362830044410597, 1234.5678901234567};
  const Vec3d r(1234.5678901234567, -987.65432109876543, -45.678901234567891);
  const Point p = geodetic_from_ned(r, origin);
  EXPECT_DOUBLE_EQ(p.altitude, origin.altitude - r.z());
  EXPECT_LT((ned_from_geodetic(p, origin) - r).norm(), 1e-9);
}

TEST(Geodesy, LongitudeWrapsAcrossTheAntimeridian) {
  const Point origin{deg(-17.7), kPi - 1e-6, 0.0};
  const Vec3d r(0.0, 100.0, 0.0);  // 100 m East: past +180 deg
  const Point p = geodetic_from_ned(r, origin);
  EXPECT_LT(p.longitude, 0.0);
  EXPECT_GT(p.longitude, -kPi);
  // A longitude near pi resolves 4.4e-16 rad: 3e-9 m on the ground.
  EXPECT_LT((ned_from_geodetic(p, origin) - r).norm(), 1e-8);
  const double bound = r.squaredNorm() / 6.3e6 * (1.0 + std::abs(std::tan(origin.latitude)));
  EXPECT_LT((exact_ned(p, origin) - r).norm(), bound);
}

}  // namespace
}  // namespace helix::kinematics
