// Linearisation of the model about a trim by forward-mode autodiff, and the mode classifier.
#include "vehicle/linearize.hpp"

#include <ceres/jet.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace helix::vehicle {
namespace {

constexpr int kVars = kLinearStates + kLinearControls;
using Jet = ceres::Jet<double, kVars>;

}  // namespace

Eigen::Matrix<double, kLinearStates, 1> linear_state_of(const State<double>& x) {
  Eigen::Matrix<double, kLinearStates, 1> s;
  s << x.v_body, x.omega_body, x.attitude.phi, x.attitude.theta;
  return s;
}

LinearModel linearize(const VehicleParams& params, const TrimResult& trim, const Environment& env) {
  State<Jet> x;
  Controls<Jet> u;
  const Eigen::Matrix<double, kLinearStates, 1> s0 = linear_state_of(trim.state);
  for (int i = 0; i < 3; ++i) {
    x.v_body(i) = Jet(s0(i), i);
    x.omega_body(i) = Jet(s0(3 + i), 3 + i);
  }
  x.attitude.phi = Jet(s0(6), 6);
  x.attitude.theta = Jet(s0(7), 7);
  x.attitude.psi = Jet(trim.state.attitude.psi);
  x.r_ned = trim.state.r_ned.cast<Jet>();
  u.a1 = Jet(trim.controls.a1, 8);
  u.b1 = Jet(trim.controls.b1, 9);
  u.theta0_mr = Jet(trim.controls.theta0_mr, 10);
  u.theta0_tr = Jet(trim.controls.theta0_tr, 11);
  const Derivative<Jet> d = evaluate(params, x, u, env, static_cast<Outputs<Jet>*>(nullptr));
  Jet f[kLinearStates] = {d.v_body_dot(0),     d.v_body_dot(1),     d.v_body_dot(2),
                          d.omega_body_dot(0), d.omega_body_dot(1), d.omega_body_dot(2),
                          d.attitude_dot.phi,  d.attitude_dot.theta};
  LinearModel lm;
  for (int i = 0; i < kLinearStates; ++i) {
    lm.a.row(i) = f[i].v.head<kLinearStates>().transpose();
    lm.b.row(i) = f[i].v.tail<kLinearControls>().transpose();
  }
  Eigen::EigenSolver<Eigen::Matrix<double, kLinearStates, kLinearStates>> es(lm.a);
  const Eigen::Matrix<std::complex<double>, kLinearStates, kLinearStates> v = es.eigenvectors();
  const Eigen::Matrix<std::complex<double>, kLinearStates, kLinearStates> left = v.inverse();
  for (int i = 0; i < kLinearStates; ++i) {
    Mode m;
    m.eigenvalue = es.eigenvalues()(i);
    m.vector = v.col(i);
    for (int j = 0; j < kLinearStates; ++j) m.participation(j) = std::abs(v(j, i) * left(i, j));
    m.participation /= std::max(m.participation.sum(), 1e-300);
    m.name = classify_mode(m.eigenvalue, m.participation, trim.condition.speed);
    lm.modes.push_back(m);
  }
  std::sort(lm.modes.begin(), lm.modes.end(), [](const Mode& a, const Mode& b) {
    if (a.eigenvalue.real() != b.eigenvalue.real())
      return a.eigenvalue.real() < b.eigenvalue.real();
    return a.eigenvalue.imag() > b.eigenvalue.imag();
  });
  return lm;
}

std::string classify_mode(const std::complex<double>& eigenvalue,
                          const Eigen::Matrix<double, kLinearStates, 1>& participation,
                          double speed) {
  const Eigen::Matrix<double, kLinearStates, 1>& w = participation;
  if (std::abs(eigenvalue) < 1e-9) return "neutral";
  const double lon = w(0) + w(2) + w(4) + w(7);
  const double lat = w(1) + w(3) + w(5) + w(6);
  const bool hover = speed < 10.0;
  const bool oscillatory = std::abs(eigenvalue.imag()) > 1e-9;
  if (oscillatory) {
    if (lon >= lat) {
      if (hover) return "hover pitch oscillation";
      return std::abs(eigenvalue.imag()) < 1.0 ? "phugoid" : "pitch short-period oscillation";
    }
    if (hover) return "hover roll oscillation";
    return w(3) + w(6) > w(1) + w(5) ? "roll oscillation" : "dutch roll";
  }
  int k = 0;
  for (int i = 1; i < kLinearStates; ++i) {
    if (w(i) > w(k)) k = i;
  }
  // A real mode that grows is a divergence, one that decays a subsidence.
  const std::string kind = eigenvalue.real() > 0.0 ? " divergence" : " subsidence";
  switch (k) {
    case 0:
      return "surge" + kind;
    case 2:
      return "heave" + kind;
    case 4:
    case 7:
      return "pitch" + kind;
    case 3:
      return "roll" + kind;
    default:
      break;
  }
  if (!hover && std::abs(eigenvalue.real()) < 0.2) return "spiral";
  return (k == 5 ? "yaw" : (k == 1 ? "sideslip" : "spiral")) + kind;
}

}  // namespace helix::vehicle
