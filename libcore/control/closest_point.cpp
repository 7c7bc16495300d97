#include "control/closest_point.hpp"

#include <algorithm>

namespace helix::control {
namespace {

// nu of (65) on segment i; a degenerate segment counts as passed (nu = 2).
double nu_on(std::span<const smoother::GoalSample> s, std::size_t i, const smoother::Vec3d& r) {
  const smoother::Vec3d seg = s[i + 1].r_ned - s[i].r_ned;
  const double l2 = seg.squaredNorm();
  if (l2 < kMinSegmentLength * kMinSegmentLength) return 2.0;
  return (r - s[i].r_ned).dot(seg) / l2;
}

}  // namespace

ClosestPoint closest_point(std::span<const smoother::GoalSample> samples, const smoother::Vec3d& r,
                           std::size_t start, int max_steps) {
  const std::size_t last = samples.size() - 2;  // last segment
  std::size_t i = std::min(start, last);
  double nu = nu_on(samples, i, r);
  int direction = 0;  // +1 forward, -1 backward once chosen
  for (int step = 0; step < max_steps; ++step) {
    if (nu > 1.0 && i < last && direction >= 0) {
      ++i;
      direction = 1;
    } else if (nu < 0.0 && i > 0 && direction <= 0) {
      const double nu_prev = nu_on(samples, i - 1, r);
      if (nu_prev > 1.0) break;  // between two segments: the vertex P_i* is the closest point
      --i;
      direction = -1;
    } else {
      break;
    }
    nu = nu_on(samples, i, r);
  }
  // On the inside of a bend the projections of neighbouring segments overlap: both can hold
  // 0 <= nu <= 1. Step to a neighbour while it is strictly closer (the local minimum of the
  // distance), within the same step budget.
  auto distance_on = [&](std::size_t k) {
    const double n = std::clamp(nu_on(samples, k, r), 0.0, 1.0);
    return (r - ((1.0 - n) * samples[k].r_ned + n * samples[k + 1].r_ned)).norm();
  };
  double here = distance_on(i);
  for (int step = 0; step < max_steps; ++step) {
    if (i < last && direction >= 0 && distance_on(i + 1) < here) {
      ++i;
      direction = 1;
    } else if (i > 0 && direction <= 0 && distance_on(i - 1) < here) {
      --i;
      direction = -1;
    } else {
      break;
    }
    here = distance_on(i);
  }
  nu = nu_on(samples, i, r);
  ClosestPoint c;
  c.index = i;
  c.at_start = i == 0 && nu < 0.0;
  c.at_end = i == last && nu >= 1.0;
  c.nu = std::clamp(nu, 0.0, 1.0);
  const smoother::Vec3d r_star = (1.0 - c.nu) * samples[i].r_ned + c.nu * samples[i + 1].r_ned;
  c.distance = (r - r_star).norm();
  return c;
}

}  // namespace helix::control
