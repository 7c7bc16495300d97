// The checks of a mission and its options that need no motion library (section III's input):
// way-point count and capacity, one speed per segment, the sample period, the cosine support
// and the hover time, finite way-points within a local frame, distinct consecutive way-points,
// segments with a horizontal track and no 180 degree reversal. The smoother runs them first;
// what depends on the library (speeds that are trims, maneuvers that exist) it checks as it
// prepares its work.
#pragma once

#include <cstddef>

#include "smoother/plan.hpp"

namespace helix::smoother {

// m: consecutive way-points closer than this are duplicates; a segment whose horizontal length
// is below it is vertical (it has no track).
inline constexpr double kCoincidentDistance = 1e-6;
// m: the largest |north|, |east|, |down| of a way-point: a local NED frame (a quarter of the
// Earth's circumference), where doubles still resolve 2 nm.
inline constexpr double kMaxCoordinate = 1e7;
// rad: a track change |Δχ| above pi minus this is a reversal.
inline constexpr double kReversalTolerance = 1e-6;

// The horizontal unit tangent t_r of a segment W_r -> W_r+1 = W_r + d (d not vertical).
Vec3d horizontal_tangent(const Vec3d& d);
// Δχ at a way-point: from the track of t_prev to that of t_next, wrapped to [-pi, pi].
double track_change(const Vec3d& t_prev, const Vec3d& t_next);

// Pure: the first violation in the order above, with its reason and the offending way-point or
// segment; ok when there is none. O(n), no allocation.
PlanStatus check_mission(const Mission& mission, const PlanOptions& options,
                         std::size_t max_waypoints);

}  // namespace helix::smoother
