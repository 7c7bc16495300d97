// Hermite-Simpson collocation: midpoint, defect, its chain-rule Jacobian, refinement and the
// control interpolant; path constraints and cost terms of the transcription.
#include "primitives/transcription.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "primitives/dynamics_jacobian.hpp"

namespace helix::primitives {
namespace {

using Mat16 = Eigen::Matrix<double, kNz, kNz>;
using Mat16x4 = Eigen::Matrix<double, kNz, kNu>;

// F = (f(X), w): the full transcription rate.
StateVec full_rate(const RhsVec& f, const RateVec& w) {
  StateVec r;
  r.head<kNx>() = f;
  r.tail<kNu>() = w;
  return r;
}

// dF/dX = [df/dX; 0].
Mat16 rate_jacobian(const RhsJacobian& a) {
  Mat16 g = Mat16::Zero();
  g.topRows<kNx>() = a;
  return g;
}

Mat16x4 selector() {
  Mat16x4 e = Mat16x4::Zero();
  e.bottomRows<kNu>().setIdentity();
  return e;
}

// (26f) scaled so that 0.1 g of load factor and 10 % of power are one unit: the residuals
// g <= 0 and their gradient rows (d/dX, unscaled X) of a node or midpoint.
constexpr double kPathUnit = 0.1;

bool path_residuals(const PathOutputs& o, double n_max, double power_margin, double* g) {
  g[0] = (o.load_factor - n_max) / kPathUnit;
  g[1] = (o.power_ratio - (1.0 - power_margin)) / kPathUnit;
  return std::isfinite(g[0]) && std::isfinite(g[1]);
}

}  // namespace

StateVec element_midpoint(const vehicle::VehicleParams& p, const vehicle::Environment& env,
                          const StateVec& x0, const RateVec& w0, const StateVec& x1,
                          const RateVec& w1, double h) {
  const StateVec f0 = full_rate(rhs(p, env, x0, nullptr), w0);
  const StateVec f1 = full_rate(rhs(p, env, x1, nullptr), w1);
  return 0.5 * (x0 + x1) + h / 8.0 * (f0 - f1);
}

StateVec element_midpoint(const vehicle::VehicleParams& p, const vehicle::Environment& env,
                          const Grid& g, int k) {
  const std::size_t i = static_cast<std::size_t>(k);
  return element_midpoint(p, env, g.x[i], g.w[i], g.x[i + 1], g.w[i + 1],
                          g.duration / g.elements());
}

StateVec element_defect(const vehicle::VehicleParams& p, const vehicle::Environment& env,
                        const StateVec& x0, const RateVec& w0, const StateVec& x1,
                        const RateVec& w1, const RateVec& wc, double h) {
  const StateVec f0 = full_rate(rhs(p, env, x0, nullptr), w0);
  const StateVec f1 = full_rate(rhs(p, env, x1, nullptr), w1);
  const StateVec xc = 0.5 * (x0 + x1) + h / 8.0 * (f0 - f1);
  const StateVec fc = full_rate(rhs(p, env, xc, nullptr), wc);
  return x1 - x0 - h / 6.0 * (f0 + 4.0 * fc + f1);
}

double max_scaled_defect(const vehicle::VehicleParams& p, const vehicle::Environment& env,
                         const Grid& g, const Scales& s) {
  const double h = g.duration / g.elements();
  double worst = 0.0;
  for (int k = 0; k < g.elements(); ++k) {
    const std::size_t i = static_cast<std::size_t>(k);
    const StateVec d = element_defect(p, env, g.x[i], g.w[i], g.x[i + 1], g.w[i + 1], g.wc[i], h);
    worst = std::max(worst, d.cwiseQuotient(s.x).cwiseAbs().maxCoeff());
  }
  return worst;
}

Grid subdivide(const vehicle::VehicleParams& p, const vehicle::Environment& env, const Grid& g) {
  Grid fine;
  fine.duration = g.duration;
  for (int k = 0; k < g.elements(); ++k) {
    const std::size_t i = static_cast<std::size_t>(k);
    const RateVec &w0 = g.w[i], &wc = g.wc[i], &w1 = g.w[i + 1];
    fine.x.push_back(g.x[i]);
    fine.w.push_back(w0);
    // The rate quadratic at s = 1/4 and 3/4 of the element.
    fine.wc.push_back(0.375 * w0 + 0.75 * wc - 0.125 * w1);
    fine.x.push_back(element_midpoint(p, env, g, k));
    fine.w.push_back(wc);
    fine.wc.push_back(-0.125 * w0 + 0.75 * wc + 0.375 * w1);
  }
  fine.x.push_back(g.x.back());
  fine.w.push_back(g.w.back());
  return fine;
}

vehicle::Controls<double> control_at(const Grid& g, double t) {
  const int n = g.elements();
  const double h = g.duration / n;
  const double tc = std::clamp(t, 0.0, g.duration);
  const int k = std::min(static_cast<int>(std::floor(tc / h)), n - 1);
  const std::size_t i = static_cast<std::size_t>(k);
  const double tau = tc - k * h;
  const RateVec u =
      g.x[i].tail<kNu>() + g.w[i] * tau + (g.w[i + 1] - g.w[i]) * (tau * tau / (2 * h));
  return vehicle::Controls<double>{u(0), u(1), u(2), u(3)};
}

bool HermiteSimpsonDefect::Evaluate(double const* const* parameters, double* residuals,
                                    double** jacobians) const {
  const StateVec x0 = s_.x.cwiseProduct(Eigen::Map<const StateVec>(parameters[0]));
  const RateVec w0 = s_.w.cwiseProduct(Eigen::Map<const RateVec>(parameters[1]));
  const StateVec x1 = s_.x.cwiseProduct(Eigen::Map<const StateVec>(parameters[2]));
  const RateVec w1 = s_.w.cwiseProduct(Eigen::Map<const RateVec>(parameters[3]));
  const RateVec wc = s_.w.cwiseProduct(Eigen::Map<const RateVec>(parameters[4]));
  const double dt = s_.duration * parameters[5][0];
  const double h = dt / n_;
  const bool need_jac = jacobians != nullptr;

  RhsJacobian a0, a1, ac;
  const StateVec f0 = full_rate(model_rhs(x0, need_jac ? &a0 : nullptr), w0);
  const StateVec f1 = full_rate(model_rhs(x1, need_jac ? &a1 : nullptr), w1);
  const StateVec xc = 0.5 * (x0 + x1) + h / 8.0 * (f0 - f1);
  const StateVec fc = full_rate(model_rhs(xc, need_jac ? &ac : nullptr), wc);
  const StateVec d = x1 - x0 - h / 6.0 * (f0 + 4.0 * fc + f1);
  if (!d.allFinite()) return false;
  Eigen::Map<StateVec> r(residuals);
  r = d.cwiseQuotient(s_.x);
  if (!need_jac) return true;

  const Mat16 g0 = rate_jacobian(a0);
  const Mat16 g1 = rate_jacobian(a1);
  const Mat16 gc = rate_jacobian(ac);
  const Mat16x4 e = selector();
  const Mat16 id = Mat16::Identity();
  // Midpoint sensitivities.
  const Mat16 dxc_dx0 = 0.5 * id + h / 8.0 * g0;
  const Mat16 dxc_dx1 = 0.5 * id - h / 8.0 * g1;
  const Mat16x4 dxc_dw0 = h / 8.0 * e;
  const Mat16x4 dxc_dw1 = -h / 8.0 * e;
  const StateVec dxc_ddt = (f0 - f1) / (8.0 * n_);
  const Eigen::Matrix<double, 1, kNz> inv_s = s_.x.cwiseInverse().transpose();

  using RowMajor16 = Eigen::Matrix<double, kNz, kNz, Eigen::RowMajor>;
  using RowMajor16x4 = Eigen::Matrix<double, kNz, kNu, Eigen::RowMajor>;
  if (jacobians[0] != nullptr) {
    const Mat16 j = -id - h / 6.0 * (g0 + 4.0 * gc * dxc_dx0);
    Eigen::Map<RowMajor16> out(jacobians[0]);
    out = inv_s.transpose().asDiagonal() * j * s_.x.asDiagonal();
  }
  if (jacobians[1] != nullptr) {
    const Mat16x4 j = -h / 6.0 * (e + 4.0 * gc * dxc_dw0);
    Eigen::Map<RowMajor16x4> out(jacobians[1]);
    out = inv_s.transpose().asDiagonal() * j * s_.w.asDiagonal();
  }
  if (jacobians[2] != nullptr) {
    const Mat16 j = id - h / 6.0 * (4.0 * gc * dxc_dx1 + g1);
    Eigen::Map<RowMajor16> out(jacobians[2]);
    out = inv_s.transpose().asDiagonal() * j * s_.x.asDiagonal();
  }
  if (jacobians[3] != nullptr) {
    const Mat16x4 j = -h / 6.0 * (4.0 * gc * dxc_dw1 + e);
    Eigen::Map<RowMajor16x4> out(jacobians[3]);
    out = inv_s.transpose().asDiagonal() * j * s_.w.asDiagonal();
  }
  if (jacobians[4] != nullptr) {
    const Mat16x4 j = -h / 6.0 * 4.0 * e;
    Eigen::Map<RowMajor16x4> out(jacobians[4]);
    out = inv_s.transpose().asDiagonal() * j * s_.w.asDiagonal();
  }
  if (jacobians[5] != nullptr) {
    const StateVec j = -(f0 + 4.0 * fc + f1) / (6.0 * n_) - h / 6.0 * 4.0 * gc * dxc_ddt;
    Eigen::Map<StateVec> out(jacobians[5]);
    out = j.cwiseQuotient(s_.x) * s_.duration;
  }
  return true;
}

bool PathConstraint::Evaluate(double const* const* parameters, double* residuals,
                              double** jacobians) const {
  const StateVec x = s_.x.cwiseProduct(Eigen::Map<const StateVec>(parameters[0]));
  const bool need_jac = jacobians != nullptr && jacobians[0] != nullptr;
  const PathOutputs o = model_path(x, need_jac);
  if (!path_residuals(o, n_max_, power_margin_, residuals)) return false;
  if (need_jac) {
    for (int k = 0; k < kNz; ++k) {
      jacobians[0][k] = o.d_load_factor(k) * s_.x(k) / kPathUnit;
      jacobians[0][kNz + k] = o.d_power_ratio(k) * s_.x(k) / kPathUnit;
    }
  }
  return true;
}

bool MidpointPathConstraint::Evaluate(double const* const* parameters, double* residuals,
                                      double** jacobians) const {
  const StateVec x0 = s_.x.cwiseProduct(Eigen::Map<const StateVec>(parameters[0]));
  const RateVec w0 = s_.w.cwiseProduct(Eigen::Map<const RateVec>(parameters[1]));
  const StateVec x1 = s_.x.cwiseProduct(Eigen::Map<const StateVec>(parameters[2]));
  const RateVec w1 = s_.w.cwiseProduct(Eigen::Map<const RateVec>(parameters[3]));
  const double dt = s_.duration * parameters[4][0];
  const double h = dt / n_;
  const bool need_jac = jacobians != nullptr;
  RhsJacobian a0, a1;
  const StateVec f0 = full_rate(model_rhs(x0, need_jac ? &a0 : nullptr), w0);
  const StateVec f1 = full_rate(model_rhs(x1, need_jac ? &a1 : nullptr), w1);
  const StateVec xc = 0.5 * (x0 + x1) + h / 8.0 * (f0 - f1);
  const PathOutputs o = model_path(xc, need_jac);
  if (!path_residuals(o, n_max_, power_margin_, residuals)) return false;
  if (!need_jac) return true;

  const Mat16 id = Mat16::Identity();
  const Mat16 dxc_dx0 = 0.5 * id + h / 8.0 * rate_jacobian(a0);
  const Mat16 dxc_dx1 = 0.5 * id - h / 8.0 * rate_jacobian(a1);
  const Mat16x4 e = selector();
  const StateVec dxc_ddt = (f0 - f1) / (8.0 * n_);
  const Eigen::Matrix<double, 1, kNz> rows[2] = {o.d_load_factor / kPathUnit,
                                                 o.d_power_ratio / kPathUnit};
  for (std::ptrdiff_t i = 0; i < 2; ++i) {
    const Eigen::Matrix<double, 1, kNz>& d = rows[static_cast<std::size_t>(i)];
    if (jacobians[0] != nullptr) {
      Eigen::Map<Eigen::Matrix<double, 1, kNz>>(jacobians[0] + i * kNz) =
          (d * dxc_dx0).cwiseProduct(s_.x.transpose());
    }
    if (jacobians[1] != nullptr) {
      Eigen::Map<Eigen::Matrix<double, 1, kNu>>(jacobians[1] + i * kNu) =
          (d * (h / 8.0) * e).cwiseProduct(s_.w.transpose());
    }
    if (jacobians[2] != nullptr) {
      Eigen::Map<Eigen::Matrix<double, 1, kNz>>(jacobians[2] + i * kNz) =
          (d * dxc_dx1).cwiseProduct(s_.x.transpose());
    }
    if (jacobians[3] != nullptr) {
      Eigen::Map<Eigen::Matrix<double, 1, kNu>>(jacobians[3] + i * kNu) =
          (d * (-h / 8.0) * e).cwiseProduct(s_.w.transpose());
    }
    if (jacobians[4] != nullptr) jacobians[4][i] = d.dot(dxc_ddt.transpose()) * s_.duration;
  }
  return true;
}

bool DurationCost::Evaluate(double const* const* parameters, double* residuals,
                            double** jacobians) const {
  const double tau = parameters[0][0];
  if (!(tau > 0.0)) return false;
  residuals[0] = std::sqrt(2.0 * tau);
  if (jacobians != nullptr && jacobians[0] != nullptr) jacobians[0][0] = 1.0 / residuals[0];
  return true;
}

}  // namespace helix::primitives
