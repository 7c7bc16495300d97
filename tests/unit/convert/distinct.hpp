// Fixture values for the round-trip tests: every field gets its own double with a full mantissa
// (the k-th is (-1)^k (k + 1 + 1 / sqrt(k + 2)), never a round number, never repeated), so a
// swapped, dropped or narrowed field cannot compare equal by chance.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "kinematics/euler.hpp"
#include "kinematics/types.hpp"
#include "vehicle/model.hpp"

namespace helix::convert::test {

using Vec3d = kinematics::Vec3<double>;
using Mat3d = kinematics::Mat3<double>;

class Distinct {
 public:
  double value() {
    const double k = static_cast<double>(k_++);
    return (k_ % 2 == 0 ? -1.0 : 1.0) * (k + 1.0 + 1.0 / std::sqrt(k + 2.0));
  }
  double positive() { return std::abs(value()); }
  std::uint32_t id() { return 1000u + static_cast<std::uint32_t>(k_++); }
  Vec3d vec3() {
    const double x = value();
    const double y = value();
    return Vec3d(x, y, value());
  }
  Mat3d mat3() {
    Mat3d m;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) m(i, j) = value();
    }
    return m;
  }
  // Angles within (-pi, pi] (theta within the Euler 3-2-1 range), still all distinct.
  kinematics::Euler321<double> attitude() {
    const double psi = angle(3.0);
    const double theta = angle(1.5);
    return {psi, theta, angle(3.0)};
  }
  vehicle::Controls<double> controls() {
    const double a1 = value();
    const double b1 = value();
    const double theta0_mr = value();
    return {a1, b1, theta0_mr, value()};
  }

 private:
  double angle(double limit) {
    const double v = value();
    return std::fmod(v, limit);
  }
  int k_ = 0;
};

inline void expect_same(const Vec3d& a, const Vec3d& b, const char* what) {
  for (int i = 0; i < 3; ++i) EXPECT_EQ(a[i], b[i]) << what << "[" << i << "]";
}

inline void expect_same(const kinematics::Euler321<double>& a,
                        const kinematics::Euler321<double>& b, const char* what) {
  EXPECT_EQ(a.psi, b.psi) << what << ".psi";
  EXPECT_EQ(a.theta, b.theta) << what << ".theta";
  EXPECT_EQ(a.phi, b.phi) << what << ".phi";
}

inline void expect_same(const vehicle::Controls<double>& a, const vehicle::Controls<double>& b,
                        const char* what) {
  EXPECT_EQ(a.a1, b.a1) << what << ".a1";
  EXPECT_EQ(a.b1, b.b1) << what << ".b1";
  EXPECT_EQ(a.theta0_mr, b.theta0_mr) << what << ".theta0_mr";
  EXPECT_EQ(a.theta0_tr, b.theta0_tr) << what << ".theta0_tr";
}

}  // namespace helix::convert::test
