// Independent references for the kinematics tests: Eigen's AngleAxis and the exponential series
// for eq (13), Gauss-Legendre quadrature for eq (22), and an RK4 integrator of eqs (2)-(3).
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <random>

namespace helix::kinematics::test {

using Mat3d = Eigen::Matrix3d;
using Vec3d = Eigen::Vector3d;
using Mat3l = Eigen::Matrix<long double, 3, 3>;

// The double's machine epsilon (2^-52): the tolerances are multiples of it.
constexpr double kEps = 2.220446049250313e-16;

// a x built column by column from Eigen's cross product.
inline Mat3d cross_matrix(const Vec3d& a) {
  Mat3d m;
  for (int i = 0; i < 3; ++i) {
    m.col(i) = a.cross(Vec3d::Unit(i));
  }
  return m;
}

// The rotation by |psi| about psi, from Eigen's AngleAxis.
inline Mat3d angle_axis_rotation(const Vec3d& psi) {
  const double phi = psi.norm();
  if (phi == 0.0) {
    return Mat3d::Identity();
  }
  return Eigen::AngleAxisd(phi, psi / phi).toRotationMatrix();
}

// exp(psi x) by the truncated series in long double, with scaling and squaring.
inline Mat3d exponential_series(const Vec3d& psi) {
  Mat3l a = cross_matrix(psi).cast<long double>();
  int squarings = 0;
  while (a.norm() > 0.25L) {
    a /= 2.0L;
    ++squarings;
  }
  Mat3l term = Mat3l::Identity();
  Mat3l sum = Mat3l::Identity();
  for (int k = 1; k <= 30; ++k) {
    term = (term * a) / static_cast<long double>(k);
    sum += term;
  }
  for (int i = 0; i < squarings; ++i) {
    sum = sum * sum;
  }
  return sum.cast<double>();
}

// sum_k (psi x)^k/(k+1)!, eq (21) as a series, in long double (for |psi| up to a few radians).
inline Mat3d rotation_integral_series(const Vec3d& psi) {
  const Mat3l a = cross_matrix(psi).cast<long double>();
  Mat3l term = Mat3l::Identity();
  Mat3l sum = Mat3l::Identity();
  for (int k = 1; k <= 60; ++k) {
    term = (term * a) / static_cast<long double>(k + 1);
    sum += term;
  }
  return sum.cast<double>();
}

// (1/t) int_0^t R(tau a) dtau, eq (22), by 5-point Gauss-Legendre on `panels` equal panels,
// with R from AngleAxis.
inline Mat3d mean_rotation_by_quadrature(const Vec3d& a, double t, int panels) {
  const double inner = std::sqrt(5.0 - 2.0 * std::sqrt(10.0 / 7.0)) / 3.0;
  const double outer = std::sqrt(5.0 + 2.0 * std::sqrt(10.0 / 7.0)) / 3.0;
  const double w_inner = (322.0 + 13.0 * std::sqrt(70.0)) / 900.0;
  const double w_outer = (322.0 - 13.0 * std::sqrt(70.0)) / 900.0;
  const double x[5] = {0.0, -inner, inner, -outer, outer};
  const double w[5] = {128.0 / 225.0, w_inner, w_inner, w_outer, w_outer};
  const double h = t / panels;
  Mat3l sum = Mat3l::Zero();
  for (int p = 0; p < panels; ++p) {
    const double mid = (p + 0.5) * h;
    for (int j = 0; j < 5; ++j) {
      const double tau = mid + 0.5 * h * x[j];
      sum += (0.5L * w[j]) * angle_axis_rotation(tau * a).cast<long double>();
    }
  }
  return (sum / static_cast<long double>(panels)).cast<double>();
}

// The rigid-body kinematics (2)-(3) with constant v_body, omega_body: r_dot = alpha v_body,
// alpha_dot = alpha omega_body x; classical RK4.
struct RigidBodyState {
  Vec3d r_ned;
  Mat3d alpha;
};

inline RigidBodyState rk4_step(const RigidBodyState& s, const Vec3d& v_body,
                               const Vec3d& omega_body, double dt) {
  const Mat3d w = cross_matrix(omega_body);
  const Mat3d a1 = s.alpha;
  const Mat3d a2 = s.alpha + 0.5 * dt * (a1 * w);
  const Mat3d a3 = s.alpha + 0.5 * dt * (a2 * w);
  const Mat3d a4 = s.alpha + dt * (a3 * w);
  RigidBodyState next;
  next.alpha = s.alpha + (dt / 6.0) * (a1 + 2.0 * a2 + 2.0 * a3 + a4) * w;
  next.r_ned = s.r_ned + (dt / 6.0) * (a1 + 2.0 * a2 + 2.0 * a3 + a4) * v_body;
  return next;
}

// A direction uniform on the unit sphere.
inline Vec3d random_unit_vector(std::mt19937_64& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Vec3d u;
  do {
    u = Vec3d{normal(rng), normal(rng), normal(rng)};
  } while (u.norm() < 1e-3);
  return u.normalized();
}

// The largest element-wise |a - b|.
template <class A, class B>
double max_abs_difference(const A& a, const B& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

}  // namespace helix::kinematics::test
