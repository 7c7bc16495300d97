// Chi-square quantiles for the consistency tests of Bar-Shalom, Li & Kirubarajan (2001, §5.4):
// over N Monte-Carlo runs, N times the average NEES of an n-dimensional error is chi^2(N n), so the
// two-sided 95 % region of the average is [chi2_{0.025}(N n), chi2_{0.975}(N n)] / N; likewise
// the average NIS of an m-dimensional innovation with N m degrees of freedom.
#pragma once

namespace helix::evaluation {

// Regularised lower incomplete gamma P(a, x) (series below a + 1, continued fraction above).
double regularized_gamma_p(double a, double x);

// x with P(dof / 2, x / 2) = p: the p-quantile of chi^2(dof), by bisection to 1e-12 relative.
double chi_square_quantile(double p, double dof);

struct Bounds {
  double lower = 0.0;
  double upper = 0.0;
  bool contains(double v) const { return v >= lower && v <= upper; }
};

// The 95 % two-sided region of the average of `runs` chi^2(dim) variables.
Bounds average_chi_square_bounds(int dim, int runs, double confidence = 0.95);

}  // namespace helix::evaluation
