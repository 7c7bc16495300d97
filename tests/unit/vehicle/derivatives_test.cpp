// Exactness of the autodiff derivatives (incl. through the inflow iteration, via the implicit
// function theorem) against central finite differences (step 1e-5, relative).
#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <cmath>

#include "test_support.hpp"
#include "vehicle/model.hpp"

namespace helix::vehicle {
namespace {

constexpr int kIn = 16;   // u v w p q r phi theta psi x y z A1 B1 th0 th0T
constexpr int kOut = 17;  // 12 state rates + lambda0, thrust, power, beta1c, load factor
using Jet = ceres::Jet<double, kIn>;
using In = Eigen::Matrix<double, kIn, 1>;
using Out = Eigen::Matrix<double, kOut, 1>;

template <class T>
Eigen::Matrix<T, kOut, 1> model(const VehicleParams& p, const Eigen::Matrix<T, kIn, 1>& z) {
  State<T> x;
  x.v_body = z.template segment<3>(0);
  x.omega_body = z.template segment<3>(3);
  x.attitude.phi = z(6);
  x.attitude.theta = z(7);
  x.attitude.psi = z(8);
  x.r_ned = z.template segment<3>(9);
  Controls<T> u{z(12), z(13), z(14), z(15)};
  Outputs<T> o;
  const Derivative<T> d = evaluate(p, x, u, Environment{}, &o);
  Eigen::Matrix<T, kOut, 1> f;
  f << d.v_body_dot, d.omega_body_dot, d.attitude_dot.phi, d.attitude_dot.theta, d.attitude_dot.psi,
      d.r_ned_dot, o.lambda0_mr, o.thrust_mr, o.power_required, o.beta1c, o.load_factor;
  return f;
}

void check_point(const VehicleParams& p, const In& z0, const std::string& label) {
  Eigen::Matrix<Jet, kIn, 1> zj;
  for (int i = 0; i < kIn; ++i) zj(i) = Jet(z0(i), i);
  const Eigen::Matrix<Jet, kOut, 1> fj = model<Jet>(p, zj);
  Eigen::Matrix<double, kOut, kIn> jac, fd;
  for (int r = 0; r < kOut; ++r) jac.row(r) = fj(r).v.transpose();
  for (int c = 0; c < kIn; ++c) {
    const double h = 1e-5 * std::max(1.0, std::abs(z0(c)));
    In zp = z0, zm = z0;
    zp(c) += h;
    zm(c) -= h;
    fd.col(c) = (model<double>(p, zp) - model<double>(p, zm)) / (2 * h);
  }
  for (int r = 0; r < kOut; ++r) {
    const double row_scale = std::max(jac.row(r).cwiseAbs().maxCoeff(), 1e-12);
    for (int c = 0; c < kIn; ++c) {
      const double tol = 1e-6 * std::max(std::abs(jac(r, c)), 1e-2 * row_scale);
      EXPECT_NEAR(jac(r, c), fd(r, c), tol) << label << " d out" << r << " / d in" << c;
    }
  }
}

TEST(Derivatives, JetsEqualFiniteDifferencesOverAGrid) {
  int points = 0;
  for (const VehicleParams* p : {&test::lynx(), &test::uh60a()}) {
    for (double u : {6.1, 23.3, 47.9, 71.3}) {
      for (double w : {-3.1, 1.7}) {
        for (double a1 : {-0.031, 0.024}) {
          In z;
          z << u, 1.3 - 0.02 * u, w, 0.07, -0.043, 0.11 * (a1 > 0 ? 1 : -1), 0.05, -0.031, 0.4,
              10.0, -20.0, -350.0, a1, 0.021 + 0.0011 * u, 0.17, 0.11;
          check_point(*p, z, p->name + " u=" + std::to_string(u) + " w=" + std::to_string(w));
          ++points;
        }
      }
    }
  }
  EXPECT_EQ(points, 32);
}

TEST(Derivatives, InflowDerivativeThroughTheIterationNearHover) {
  // d lambda0 / d theta0 in hover from the implicit-function step equals the closed form of
  // CT = (s a / 2)(th0/3 + tw/4 - lambda/2) = 2 lambda^2: d lambda/d th0 = (s a/6)/(4 lambda + s
  // a/4).
  MainRotorParams m = test::lynx().main_rotor;
  m.shaft_tilt = 0.0;
  m.hub_body.setZero();
  using J1 = ceres::Jet<double, 1>;
  const Eigen::Matrix<J1, 3, 1> zero = Eigen::Matrix<J1, 3, 1>::Constant(J1(0.0));
  const MainRotorLoads<J1> r =
      main_rotor_loads(m, J1(1.225), zero, zero, J1(0.0), J1(0.0), J1(0.2, 0));
  const double sa = m.solidity() * m.lift_slope;
  const double lam = r.lambda0.a;
  EXPECT_NEAR(r.lambda0.v(0), (sa / 6) / (4 * lam + sa / 4), 1e-12);
}

}  // namespace
}  // namespace helix::vehicle
