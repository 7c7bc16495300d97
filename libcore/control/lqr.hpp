// Full-state LQR: K = R^-1 B^T P with P the stabilising solution of the continuous algebraic
// Riccati equation A^T P + P A - P B R^-1 B^T P + Q = 0. The controller uses it as the
// stabilising start of the Moerder-Calise iteration and as the lower bound the output-feedback
// cost must not beat. Offline.
#pragma once

#include <Eigen/Core>
#include <string>

namespace helix::control {

struct LqrResult {
  enum class Status { kSolved, kNotStabilisable, kBadInput };
  Status status = Status::kBadInput;
  std::string reason;
  Eigen::MatrixXd p;              // Riccati solution, symmetric positive semi-definite
  Eigen::MatrixXd k;              // m x n gain, u = -K x
  double riccati_residual = 0.0;  // max |A^T P + P A - P B R^-1 B^T P + Q| / max(1, |Q|)
  int newton_steps = 0;
  bool ok() const { return status == Status::kSolved; }
};

// Stable invariant subspace of the Hamiltonian [A, -B R^-1 B^T; -Q, -A^T] (eigenvectors),
// P = Re(U2 U1^-1), then Newton-Kleinman steps (each a Lyapunov solve) until the residual is
// below 1e-10 relative or stops improving (at most 8). Q symmetric n x n (>= 0), R symmetric
// positive definite m x m.
LqrResult lqr(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const Eigen::MatrixXd& q,
              const Eigen::MatrixXd& r);

}  // namespace helix::control
