#include "flight/nelder_mead.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace helix::flight {

NelderMeadResult nelder_mead(const std::function<double(const std::vector<double>&)>& f,
                             const std::vector<double>& x0, double step, int max_evaluations,
                             double tolerance) {
  const std::size_t n = x0.size();
  NelderMeadResult r;
  auto eval = [&](const std::vector<double>& x) {
    ++r.evaluations;
    const double v = f(x);
    return std::isfinite(v) ? v : INFINITY;
  };
  std::vector<std::vector<double>> p(n + 1, x0);
  std::vector<double> v(n + 1);
  for (std::size_t i = 0; i < n; ++i) p[i + 1][i] += step;
  for (std::size_t i = 0; i <= n; ++i) v[i] = eval(p[i]);
  std::vector<std::size_t> order(n + 1);
  auto along = [&](const std::vector<double>& c, const std::vector<double>& worst, double t) {
    std::vector<double> x(n);
    for (std::size_t j = 0; j < n; ++j) x[j] = c[j] + t * (worst[j] - c[j]);
    return x;
  };
  while (r.evaluations < max_evaluations) {
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
    const std::size_t best = order.front(), worst = order.back(), second = order[n - 1];
    if (std::abs(v[worst] - v[best]) <= tolerance) {
      r.converged = true;
      break;
    }
    std::vector<double> c(n, 0.0);  // centroid of all but the worst
    for (std::size_t i : order) {
      if (i == worst) continue;
      for (std::size_t j = 0; j < n; ++j) c[j] += p[i][j] / static_cast<double>(n);
    }
    const std::vector<double> xr = along(c, p[worst], -1.0);
    const double fr = eval(xr);
    if (fr < v[best]) {
      const std::vector<double> xe = along(c, p[worst], -2.0);
      const double fe = eval(xe);
      p[worst] = fe < fr ? xe : xr;
      v[worst] = std::min(fe, fr);
    } else if (fr < v[second]) {
      p[worst] = xr;
      v[worst] = fr;
    } else {
      const bool outside = fr < v[worst];
      const std::vector<double> xc = along(c, outside ? xr : p[worst], 0.5);
      const double fc = eval(xc);
      if (fc < std::min(fr, v[worst])) {
        p[worst] = xc;
        v[worst] = fc;
      } else {  // shrink towards the best
        for (std::size_t i = 0; i <= n && r.evaluations < max_evaluations; ++i) {
          if (i == best) continue;
          for (std::size_t j = 0; j < n; ++j) p[i][j] = p[best][j] + 0.5 * (p[i][j] - p[best][j]);
          v[i] = eval(p[i]);
        }
      }
    }
  }
  const std::size_t best =
      static_cast<std::size_t>(std::min_element(v.begin(), v.end()) - v.begin());
  r.x = p[best];
  r.f = v[best];
  return r;
}

}  // namespace helix::flight
