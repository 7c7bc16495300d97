// The Nelder–Mead simplex (Nelder & Mead 1965, the standard coefficients 1, 2, 1/2, 1/2): a
// derivative-free minimiser for the gain tuning of (63), whose objective — a closed-loop flight's
// tracking error — is piecewise smooth at best (closest-point segment switches, divergence
// penalties), so gradients would be noise. Bounded: stops after `max_evaluations`.
#pragma once

#include <functional>
#include <vector>

namespace helix::flight {

struct NelderMeadResult {
  std::vector<double> x;  // the best point found
  double f = 0.0;         // its value
  int evaluations = 0;
  bool converged = false;  // the simplex's values spread less than the tolerance
};

// Minimises f from x0 with an initial simplex of x0 and x0 + step e_i; stops when the values of
// the simplex spread less than `tolerance` or after `max_evaluations` calls of f.
NelderMeadResult nelder_mead(const std::function<double(const std::vector<double>&)>& f,
                             const std::vector<double>& x0, double step, int max_evaluations,
                             double tolerance);

}  // namespace helix::flight
