// Flat-earth geodesy: positions in the NED frame E (x North, y East, z Down) about a reference
// point as latitude, longitude and altitude on the WGS-84 ellipsoid, and back. The tangent plane
// at the reference is scaled by the ellipsoid's radii of curvature there (meridian M, prime
// vertical N): exact to first order in the offset, the flat-earth assumption of the paper's
// inertial frame. Not for offsets of tens of km, nor within a few km of the poles.
#pragma once

#include <cmath>

#include "kinematics/angle.hpp"
#include "kinematics/types.hpp"

namespace helix::kinematics {

// WGS-84 defining constants (NIMA TR8350.2).
inline constexpr double kWgs84SemiMajorAxis = 6378137.0;         // m, a
inline constexpr double kWgs84Flattening = 1.0 / 298.257223563;  // f
inline constexpr double kWgs84EccentricitySquared =              // e^2 = f (2 - f)
    kWgs84Flattening * (2.0 - kWgs84Flattening);

// A point on the ellipsoid: geodetic latitude (positive North) and longitude (positive East) in
// rad, altitude above the ellipsoid in m (positive UP).
template <class T>
struct Geodetic {
  T latitude;
  T longitude;
  T altitude;
};

// Meridian radius of curvature M = a (1 - e^2) / (1 - e^2 sin^2 lat)^(3/2), m.
template <class T>
T meridian_radius(const T& latitude) {
  using std::pow;
  using std::sin;
  const T s = sin(latitude);
  const T w = T(1.0) - T(kWgs84EccentricitySquared) * s * s;
  return T(kWgs84SemiMajorAxis * (1.0 - kWgs84EccentricitySquared)) / pow(w, 1.5);
}

// Prime-vertical radius of curvature N = a / sqrt(1 - e^2 sin^2 lat), m.
template <class T>
T prime_vertical_radius(const T& latitude) {
  using std::sin;
  using std::sqrt;
  const T s = sin(latitude);
  return T(kWgs84SemiMajorAxis) / sqrt(T(1.0) - T(kWgs84EccentricitySquared) * s * s);
}

// The point at r_ned from `origin`: lat = lat0 + north / (M0 + h0),
// lon = lon0 + east / ((N0 + h0) cos lat0) wrapped to (-pi, pi], h = h0 - down.
template <class T>
Geodetic<T> geodetic_from_ned(const Vec3<T>& r_ned, const Geodetic<T>& origin) {
  using std::cos;
  const T h0 = origin.altitude;
  Geodetic<T> p{};
  p.latitude = origin.latitude + r_ned.x() / (meridian_radius(origin.latitude) + h0);
  p.longitude =
      wrap_angle(origin.longitude + r_ned.y() / ((prime_vertical_radius(origin.latitude) + h0) *
                                                 cos(origin.latitude)));
  p.altitude = h0 - r_ned.z();
  return p;
}

// The inverse: the NED position of `point` from `origin` on the same tangent plane.
template <class T>
Vec3<T> ned_from_geodetic(const Geodetic<T>& point, const Geodetic<T>& origin) {
  using std::cos;
  const T h0 = origin.altitude;
  return Vec3<T>((point.latitude - origin.latitude) * (meridian_radius(origin.latitude) + h0),
                 wrap_angle(point.longitude - origin.longitude) *
                     (prime_vertical_radius(origin.latitude) + h0) * cos(origin.latitude),
                 h0 - point.altitude);
}

}  // namespace helix::kinematics
