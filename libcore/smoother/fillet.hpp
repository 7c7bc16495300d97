// The benchmark's baseline: a plain kinematic fillet smoother, the approach a user would pick
// without a motion library: constant-radius arcs R = V^2 / (g tan phi_max) tangent to both
// segments at each way-point, at the segment speed; no dynamics, no maneuvers.
#pragma once

#include <array>
#include <cstddef>
#include <span>

#include "library/motion_library.hpp"

namespace helix::smoother {

struct FilletArc {
  library::Vec3d start = library::Vec3d::Zero();  // tangent point on segment r-1
  library::Vec3d end = library::Vec3d::Zero();    // tangent point on segment r
  library::Vec3d center = library::Vec3d::Zero();
  double radius = 0.0;     // m
  double delta_chi = 0.0;  // rad, positive right
  double distance = 0.0;   // m, from the way-point to each tangent point, R tan(|Δχ|/2)
};

enum class FilletStatus {
  kPlanned,
  kBadInput,      // fewer than 2 way-points, not one speed per segment, or `out` too small
  kShortSegment,  // a segment without horizontal length
  kReversal,      // a 180 degree turn
  kOverlap,       // the arcs at both ends of a segment overlap
};

struct FilletResult {
  FilletStatus status = FilletStatus::kBadInput;
  std::array<char, 128> reason{};  // NUL-terminated, empty when ok()
  std::size_t arcs = 0;            // written to `out`
  double length = 0.0;             // m, horizontal path length
  double time = 0.0;               // s
  bool ok() const { return status == FilletStatus::kPlanned; }
};

// One arc per inner way-point; fails (status and reason) on bad input, when arcs overlap, or at
// a reversal. O(1) per way-point, no allocation.
FilletResult plan_fillet(std::span<const library::Vec3d> waypoints_ned,
                         std::span<const double> speeds, double bank_max, std::span<FilletArc> out);

}  // namespace helix::smoother
