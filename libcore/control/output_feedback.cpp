#include "control/output_feedback.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>
#include <sstream>

#include "control/lyapunov.hpp"

namespace helix::control {
namespace {

struct Evaluation {
  bool stable = false;
  double cost = INFINITY;
  double gradient = INFINITY;  // max |dJ/dK|
  Eigen::MatrixXd p, s;
};

// dJ/dK = 2 (R K C S C^T - B^T P S C^T).
Eigen::MatrixXd gradient_of(const Eigen::MatrixXd& b, const Eigen::MatrixXd& c,
                            const Eigen::MatrixXd& r, const Eigen::MatrixXd& k,
                            const Evaluation& e) {
  return 2.0 * (r * k * c * e.s * c.transpose() - b.transpose() * e.p * e.s * c.transpose());
}

Evaluation evaluate(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const Eigen::MatrixXd& c,
                    const Eigen::MatrixXd& q, const Eigen::MatrixXd& r, const Eigen::MatrixXd& x0,
                    const Eigen::MatrixXd& k, double margin) {
  Evaluation e;
  const Eigen::MatrixXd ac = a - b * k * c;
  if (!ac.allFinite() || !is_hurwitz(ac, margin)) return e;
  e.p = solve_lyapunov(ac, q + c.transpose() * k.transpose() * r * k * c);
  e.s = solve_lyapunov(ac.transpose(), x0);
  if (e.p.size() == 0 || e.s.size() == 0) return e;
  e.stable = true;
  e.cost = (e.p * x0).trace();
  e.gradient = gradient_of(b, c, r, k, e).cwiseAbs().maxCoeff();
  return e;
}

}  // namespace

OutputFeedbackResult solve_output_feedback(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                           const Eigen::MatrixXd& c, const Eigen::MatrixXd& q,
                                           const Eigen::MatrixXd& r, const Eigen::MatrixXd& x0,
                                           const Eigen::MatrixXd& k0,
                                           const OutputFeedbackOptions& options) {
  using Status = OutputFeedbackResult::Status;
  OutputFeedbackResult out;
  const Eigen::Index n = a.rows(), m = b.cols(), p = c.rows();
  if (a.cols() != n || b.rows() != n || c.cols() != n || q.rows() != n || q.cols() != n ||
      r.rows() != m || r.cols() != m || x0.rows() != n || x0.cols() != n || k0.rows() != m ||
      k0.cols() != p) {
    out.reason = "output feedback: inconsistent dimensions";
    return out;
  }
  if (!a.allFinite() || !b.allFinite() || !c.allFinite() || !q.allFinite() || !r.allFinite() ||
      !x0.allFinite() || !k0.allFinite()) {
    out.reason = "output feedback: non-finite input";
    return out;
  }
  Eigen::MatrixXd k = k0;
  Evaluation e = evaluate(a, b, c, q, r, x0, k, options.stability_margin);
  if (!e.stable) {
    out.status = Status::kUnstableStart;
    out.reason = "output feedback: the initial gain does not stabilise A - B K C";
    out.k = k;
    return out;
  }
  const Eigen::PartialPivLU<Eigen::MatrixXd> r_lu(r);
  out.status = Status::kMaxIterations;
  for (int it = 1; it <= options.max_iterations; ++it) {
    out.iterations = it;
    const Eigen::MatrixXd css = c * e.s * c.transpose();
    const Eigen::FullPivLU<Eigen::MatrixXd> css_lu(css);
    if (!css_lu.isInvertible()) {
      out.status = Status::kBadInput;
      out.reason = "output feedback: C S C^T is singular (outputs linearly dependent)";
      break;
    }
    const Eigen::MatrixXd pscT = e.p * e.s * c.transpose();
    out.gradient = e.gradient;
    if (out.gradient <= options.gradient_tolerance * std::max(1.0, e.cost)) {
      out.status = Status::kConverged;
      break;
    }
    const Eigen::MatrixXd k_star = r_lu.solve(b.transpose() * pscT) * css_lu.inverse();
    const Eigen::MatrixXd dk = k_star - k;
    double step = 1.0;
    Evaluation next;
    bool improved = false;
    for (int h = 0; h <= options.max_halvings; ++h, step *= 0.5) {
      next = evaluate(a, b, c, q, r, x0, k + step * dk, options.stability_margin);
      // Lower J; near the optimum, where J changes at round-off, a smaller gradient at no
      // higher J (to round-off) also counts, so the gradient test can be met.
      const bool lower = next.cost < e.cost - 1e-15 * e.cost;
      const bool flatter = next.cost <= e.cost * (1.0 + 1e-13) && next.gradient < e.gradient;
      if (next.stable && (lower || flatter)) {
        improved = true;
        break;
      }
    }
    if (!improved) {
      out.status = Status::kStalled;
      out.reason = "output feedback: no step along the Moerder-Calise direction lowers J";
      break;
    }
    k += step * dk;
    e = next;
  }
  if (out.status == Status::kMaxIterations) {
    std::ostringstream s;
    s << "output feedback: J still falling after " << options.max_iterations << " iterations";
    out.reason = s.str();
  }
  out.k = k;
  out.cost = e.cost;
  out.gradient = e.gradient;
  const Eigen::EigenSolver<Eigen::MatrixXd> es(a - b * k * c, false);
  for (Eigen::Index i = 0; i < n; ++i) out.closed_loop_eigenvalues.push_back(es.eigenvalues()(i));
  return out;
}

}  // namespace helix::control
