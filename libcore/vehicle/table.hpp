// Look-up table in fixed storage for the fuselage and tail-surface coefficient tables
// (Padfield ch. 3): piecewise linear with rounded corners (lift curves: straight to stall, the
// stall kink replaced by a parabola over +-corner so the model is C1 and the maneuver NLP (31)
// smooth) or monotone cubic Hermite (PCHIP, C1: drag and fuselage tables, so an even C_D(beta)
// has zero slope at 0); the segment is found from the value, the interpolation runs in T.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

#include "vehicle/scalar.hpp"

namespace helix::vehicle {

inline constexpr std::size_t kMaxTablePoints = 128;

// Breakpoints x strictly increasing; outside [x_0, x_{n-1}] the end values are held. Call
// finalize() after filling x, y: linear (corners at interior breakpoints rounded over
// +-min(corner, 0.45 x the shorter neighbouring segment)), or cubic with PCHIP slopes.
struct Table {
  std::array<double, kMaxTablePoints> x{};
  std::array<double, kMaxTablePoints> y{};
  std::array<double, kMaxTablePoints> slope{};
  std::array<double, kMaxTablePoints> corner{};  // linear: half-width of the rounding at x_i
  std::size_t size = 0;
  bool cubic = false;

  double operator()(double at) const { return interpolate(at); }

  // Fritsch-Butland slopes: zero at local extrema (no overshoot), weighted harmonic mean else.
  void finalize(bool cubic_hermite, double corner_half_width = 0.0) {
    cubic = cubic_hermite;
    for (std::size_t i = 0; i < size; ++i) {
      slope[i] = 0.0;
      corner[i] = 0.0;
    }
    if (size < 2) return;
    auto secant = [&](std::size_t i) { return (y[i + 1] - y[i]) / (x[i + 1] - x[i]); };
    if (!cubic) {
      for (std::size_t i = 1; i + 1 < size; ++i) {
        const double room = 0.45 * std::min(x[i] - x[i - 1], x[i + 1] - x[i]);
        corner[i] = std::min(corner_half_width, room);
      }
      return;
    }
    slope[0] = secant(0);
    slope[size - 1] = secant(size - 2);
    for (std::size_t i = 1; i + 1 < size; ++i) {
      const double d0 = secant(i - 1);
      const double d1 = secant(i);
      if (d0 * d1 <= 0.0) continue;
      const double h0 = x[i] - x[i - 1];
      const double h1 = x[i + 1] - x[i];
      const double w0 = 2.0 * h1 + h0;
      const double w1 = h1 + 2.0 * h0;
      slope[i] = (w0 + w1) / (w0 / d0 + w1 / d1);
    }
  }

  template <class T>
  T interpolate(const T& at) const {
    if (size == 0) return T(0.0);
    const double a = value_of(at);
    if (size == 1 || a <= x[0]) return T(y[0]);
    if (a >= x[size - 1]) return T(y[size - 1]);
    std::size_t lo = 0;
    std::size_t hi = size - 1;
    while (hi - lo > 1) {
      const std::size_t mid = (lo + hi) / 2;
      if (x[mid] <= a) {
        lo = mid;
      } else {
        hi = mid;
      }
    }
    const double h = x[hi] - x[lo];
    if (!cubic) {
      // Rounded corner at x_i with slopes d0 | d1: y_i + d0 s + (d1 - d0) (s + c)^2 / (4 c),
      // s = at - x_i in [-c, c]; value and slope meet both lines at s = +-c.
      const std::size_t i = a - x[lo] < x[hi] - a ? lo : hi;
      const double c = corner[i];
      if (c > 0.0 && std::abs(a - x[i]) < c) {
        const double d0 = (y[i] - y[i - 1]) / (x[i] - x[i - 1]);
        const double d1 = (y[i + 1] - y[i]) / (x[i + 1] - x[i]);
        const T s = at - T(x[i]);
        const T sc = s + T(c);
        return T(y[i]) + T(d0) * s + sc * sc * ((d1 - d0) / (4.0 * c));
      }
      return T(y[lo]) + (at - T(x[lo])) * ((y[hi] - y[lo]) / h);
    }
    const T t = (at - T(x[lo])) / h;
    const T t2 = t * t;
    const T t3 = t2 * t;
    return (T(2.0) * t3 - T(3.0) * t2 + T(1.0)) * y[lo] + (t3 - T(2.0) * t2 + t) * (h * slope[lo]) +
           (T(3.0) * t2 - T(2.0) * t3) * y[hi] + (t3 - t2) * (h * slope[hi]);
  }
};

}  // namespace helix::vehicle
