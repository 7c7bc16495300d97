#include "control/lqr.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>

#include "control/lyapunov.hpp"

namespace helix::control {
namespace {

double residual(const Eigen::MatrixXd& a, const Eigen::MatrixXd& s, const Eigen::MatrixXd& q,
                const Eigen::MatrixXd& p) {
  const Eigen::MatrixXd res = a.transpose() * p + p * a - p * s * p + q;
  return res.cwiseAbs().maxCoeff() / std::max(1.0, q.cwiseAbs().maxCoeff());
}

}  // namespace

LqrResult lqr(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const Eigen::MatrixXd& q,
              const Eigen::MatrixXd& r) {
  LqrResult out;
  const Eigen::Index n = a.rows();
  const Eigen::Index m = b.cols();
  if (a.cols() != n || b.rows() != n || q.rows() != n || q.cols() != n || r.rows() != m ||
      r.cols() != m) {
    out.reason = "lqr: inconsistent dimensions";
    return out;
  }
  if (!a.allFinite() || !b.allFinite() || !q.allFinite() || !r.allFinite()) {
    out.reason = "lqr: non-finite A, B, Q or R";
    return out;
  }
  const Eigen::LLT<Eigen::MatrixXd> r_llt(r);
  if (r_llt.info() != Eigen::Success) {
    out.reason = "lqr: R is not positive definite";
    return out;
  }
  const Eigen::MatrixXd r_inv_bt = r_llt.solve(b.transpose());
  const Eigen::MatrixXd s = b * r_inv_bt;
  Eigen::MatrixXd h(2 * n, 2 * n);
  h << a, -s, -q, -a.transpose();
  const Eigen::ComplexEigenSolver<Eigen::MatrixXd> es(h);
  if (es.info() != Eigen::Success) {
    out.status = LqrResult::Status::kNotStabilisable;
    out.reason = "lqr: Hamiltonian eigen-decomposition failed";
    return out;
  }
  Eigen::MatrixXcd u(2 * n, n);
  Eigen::Index stable = 0;
  const double scale = std::max(1.0, h.cwiseAbs().maxCoeff());
  for (Eigen::Index i = 0; i < 2 * n; ++i) {
    const double re = es.eigenvalues()(i).real();
    if (std::abs(re) <= 1e-10 * scale) {
      out.status = LqrResult::Status::kNotStabilisable;
      out.reason =
          "lqr: Hamiltonian eigenvalue on the imaginary axis (an unstable mode is "
          "uncontrollable or undamped and unweighted)";
      return out;
    }
    if (re < 0.0 && stable < n) u.col(stable++) = es.eigenvectors().col(i);
  }
  const Eigen::PartialPivLU<Eigen::MatrixXcd> u1(u.topRows(n));
  Eigen::MatrixXd p = (u.bottomRows(n) * u1.inverse()).real();
  p = 0.5 * (p + p.transpose());
  double best = residual(a, s, q, p);
  // Newton-Kleinman: (A - S P)^T P+ + P+ (A - S P) + Q + P S P = 0.
  for (int k = 0; k < 8 && best > 1e-10; ++k) {
    const Eigen::MatrixXd ac = a - s * p;
    const Eigen::MatrixXd next = solve_lyapunov(ac, q + p * s * p);
    if (next.size() == 0) break;
    const double res = residual(a, s, q, next);
    if (!(res < best)) break;
    p = next;
    best = res;
    out.newton_steps = k + 1;
  }
  out.p = p;
  out.k = r_inv_bt * p;
  out.riccati_residual = best;
  if (!is_hurwitz(a - b * out.k) || !(best < 1e-6)) {
    out.status = LqrResult::Status::kNotStabilisable;
    out.reason = "lqr: no stabilising Riccati solution (residual " + std::to_string(best) + ")";
    return out;
  }
  out.status = LqrResult::Status::kSolved;
  return out;
}

}  // namespace helix::control
