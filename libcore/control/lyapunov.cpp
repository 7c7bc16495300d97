#include "control/lyapunov.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

namespace helix::control {

Eigen::MatrixXd solve_lyapunov(const Eigen::MatrixXd& a, const Eigen::MatrixXd& q) {
  const Eigen::Index n = a.rows();
  const Eigen::Index n2 = n * n;
  // vec(A^T X) = (I (x) A^T) vec X and vec(X A) = (A^T (x) I) vec X, column-major vec.
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(n2, n2);
  for (Eigen::Index j = 0; j < n; ++j) {
    m.block(j * n, j * n, n, n) += a.transpose();
    for (Eigen::Index i = 0; i < n; ++i) {
      m.block(j * n, i * n, n, n).diagonal().array() += a(i, j);
    }
  }
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(m);
  if (!lu.isInvertible()) return {};
  const Eigen::VectorXd x = lu.solve(-Eigen::Map<const Eigen::VectorXd>(q.data(), n2));
  Eigen::MatrixXd xm = Eigen::Map<const Eigen::MatrixXd>(x.data(), n, n);
  if (q.isApprox(q.transpose(), 0.0)) return 0.5 * (xm + xm.transpose());
  return xm;
}

bool is_hurwitz(const Eigen::MatrixXd& a, double margin) {
  const Eigen::EigenSolver<Eigen::MatrixXd> es(a, false);
  if (es.info() != Eigen::Success) return false;
  return (es.eigenvalues().real().array() < -margin).all();
}

}  // namespace helix::control
