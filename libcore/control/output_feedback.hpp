// Optimal static output feedback u = -K y, y = C x (eq 66), by the Moerder-Calise iteration
// (Moerder & Calise 1985; Lewis & Syrmos, Optimal Control, sec. 8.1). For the closed loop
// Ac = A - B K C and the expected cost over initial states with E[x0 x0^T] = X,
//   J(K) = tr(P X),  Ac^T P + P Ac + Q + C^T K^T R K C = 0,
// the necessary conditions are, with S from Ac S + S Ac^T + X = 0,
//   K = R^-1 B^T P S C^T (C S C^T)^-1.
// Each step solves the two Lyapunov equations at the current K, takes the K above as the
// search direction and halves the step until the closed loop is Hurwitz and J falls.
// Offline (gain computation).
#pragma once

#include <Eigen/Core>
#include <complex>
#include <string>
#include <vector>

namespace helix::control {

// Converged: the gradient of J, max |dJ/dK|, is at most gradient_tolerance * max(1, J).
struct OutputFeedbackOptions {
  int max_iterations = 500;
  double gradient_tolerance = 1e-8;
  int max_halvings = 30;
  double stability_margin = 0.0;  // closed-loop eigenvalues must have real part < -margin
};

struct OutputFeedbackResult {
  enum class Status {
    kConverged,      // a stationary point: the gradient test met
    kMaxIterations,  // J still falling at the iteration limit (K stabilising, reported)
    kStalled,        // no step length lowers J (K stabilising, reported)
    kUnstableStart,  // the initial gain does not stabilise the closed loop
    kBadInput,       // dimensions, non-finite data, C S C^T singular
  };
  Status status = Status::kBadInput;
  std::string reason;
  Eigen::MatrixXd k;      // m x p output gain
  double cost = 0.0;      // J = tr(P X)
  double gradient = 0.0;  // max |dJ/dK| at the end, dJ/dK = 2 (R K C S C^T - B^T P S C^T)
  int iterations = 0;
  std::vector<std::complex<double>> closed_loop_eigenvalues;  // of A - B K C
  bool ok() const { return status == Status::kConverged; }
};

// K0 must stabilise A - B K0 C (e.g. the full-state LQR gain mapped through C's
// pseudo-inverse). Q >= 0 (n x n), R > 0 (m x m), X > 0 (n x n).
OutputFeedbackResult solve_output_feedback(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                           const Eigen::MatrixXd& c, const Eigen::MatrixXd& q,
                                           const Eigen::MatrixXd& r, const Eigen::MatrixXd& x0,
                                           const Eigen::MatrixXd& k0,
                                           const OutputFeedbackOptions& options = {});

}  // namespace helix::control
