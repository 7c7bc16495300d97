// The closest point of section IV-B on the sampled plan P_i*: on the segment P_i* -> P_{i+1}*,
// nu = (r - r_i*).(r_{i+1}* - r_i*) / |r_{i+1}* - r_i*|^2 (65) and r* = (1 - nu) r_i* + nu r_{i+1}*
// (64a); nu > 1 (nu < 0) moves to the next (previous) segment. Where the projections of two
// neighbouring segments overlap (inside a bend) the walk then steps on while a neighbour is
// closer. It starts at the last segment, never reverses, and makes at most 2 `max_steps` moves:
// bounded work, no allocation.
#pragma once

#include <cstddef>
#include <span>

#include "smoother/plan.hpp"

namespace helix::control {

struct ClosestPoint {
  std::size_t index = 0;  // segment i: P_i* -> P_{i+1}*
  double nu = 0.0;        // in [0, 1]
  double distance = 0.0;  // m, |r - r*|
  bool at_start = false;  // before the first sample (nu clamped up to 0 on segment 0)
  bool at_end = false;    // at or beyond the last sample (nu clamped to 1 on the last segment)
};

// Segments shorter than this [m] (a hover held in place) are walked through.
inline constexpr double kMinSegmentLength = 1e-6;

// `samples` has at least 2 entries; `start` is the segment of the last call (clamped).
ClosestPoint closest_point(std::span<const smoother::GoalSample> samples, const smoother::Vec3d& r,
                           std::size_t start, int max_steps);

}  // namespace helix::control
