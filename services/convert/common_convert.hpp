// Conversions of the contract's building blocks (idl/common.idl) to and from
// libcore's Eigen and kinematics types.
#pragma once

#include <string>

#include "common.h"
#include "kinematics/euler.hpp"
#include "kinematics/geodesy.hpp"
#include "kinematics/types.hpp"
#include "vehicle/model.hpp"

namespace helix::convert {

inline helix::Vec3 to_idl(const kinematics::Vec3<double>& v) {
  helix::Vec3 out;
  out.x(v.x());
  out.y(v.y());
  out.z(v.z());
  return out;
}

inline kinematics::Vec3<double> from_idl(const helix::Vec3& v) {
  return kinematics::Vec3<double>(v.x(), v.y(), v.z());
}

inline helix::Euler321 to_idl(const kinematics::Euler321<double>& e) {
  helix::Euler321 out;
  out.phi(e.phi);
  out.theta(e.theta);
  out.psi(e.psi);
  return out;
}

inline kinematics::Euler321<double> from_idl(const helix::Euler321& e) {
  return kinematics::Euler321<double>{e.psi(), e.theta(), e.phi()};
}

inline helix::Controls to_idl(const vehicle::Controls<double>& u) {
  helix::Controls out;
  out.a1(u.a1);
  out.b1(u.b1);
  out.theta0_mr(u.theta0_mr);
  out.theta0_tr(u.theta0_tr);
  return out;
}

inline vehicle::Controls<double> from_idl(const helix::Controls& u) {
  vehicle::Controls<double> out;
  out.a1 = u.a1();
  out.b1 = u.b1();
  out.theta0_mr = u.theta0_mr();
  out.theta0_tr = u.theta0_tr();
  return out;
}

inline helix::Matrix3 to_idl(const kinematics::Mat3<double>& m) {
  helix::Matrix3 out;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      out.m()[3 * static_cast<std::size_t>(i) + static_cast<std::size_t>(j)] = m(i, j);
    }
  }
  return out;
}

inline kinematics::Mat3<double> from_idl(const helix::Matrix3& m) {
  kinematics::Mat3<double> out;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      out(i, j) = m.m()[3 * static_cast<std::size_t>(i) + static_cast<std::size_t>(j)];
    }
  }
  return out;
}

inline helix::GeodeticPoint to_idl(const kinematics::Geodetic<double>& p) {
  helix::GeodeticPoint out;
  out.latitude(p.latitude);
  out.longitude(p.longitude);
  out.altitude(p.altitude);
  return out;
}

inline kinematics::Geodetic<double> from_idl(const helix::GeodeticPoint& p) {
  return {p.latitude(), p.longitude(), p.altitude()};
}

// Seconds on the run's time base as a contract Time, to the nearest nanosecond
// ({-1, 750000000} = -0.25 s), and back.
helix::Time to_idl_time(double seconds);
double from_idl_time(const helix::Time& t);

// A string<64> field value: throws std::invalid_argument naming `what` unless 1..64 characters
// (0..64 with `allow_empty`). The generated setters would cut a longer string silently.
void check_bounded(const std::string& text, const std::string& what, bool allow_empty = false);

}  // namespace helix::convert
