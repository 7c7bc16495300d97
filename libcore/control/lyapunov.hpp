// Continuous Lyapunov equations A^T X + X A + Q = 0, the inner solve of the LQR refinement and
// of the Moerder-Calise output-feedback iteration (two per step). Offline (gain computation):
// dynamic Eigen matrices, allocation allowed.
#pragma once

#include <Eigen/Core>

namespace helix::control {

// X with A^T X + X A + Q = 0 for Hurwitz A (then X is unique; symmetric when Q is), by the
// Kronecker form (I (x) A^T + A^T (x) I) vec X = -vec Q solved with a pivoted LU: n^2
// unknowns, meant for the n <= 12 systems of the controller. Returns an empty matrix when the
// system is singular (A has eigenvalues lambda_i + lambda_j = 0).
Eigen::MatrixXd solve_lyapunov(const Eigen::MatrixXd& a, const Eigen::MatrixXd& q);

// max |real part| check: true when every eigenvalue of `a` has a real part < -margin.
bool is_hurwitz(const Eigen::MatrixXd& a, double margin = 0.0);

}  // namespace helix::control
