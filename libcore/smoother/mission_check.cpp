// The library-independent checks of a mission (mission_check.hpp).
#include "smoother/mission_check.hpp"

#include <cmath>

#include "kinematics/angle.hpp"

namespace helix::smoother {
namespace {

bool finite(const Vec3d& v) {
  return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

PlanStatus check_options(const Mission& mission, const PlanOptions& options) {
  if (!(options.sample_period > 0.0) || !std::isfinite(options.sample_period)) {
    return plan_failure(PlanError::kBadOptions, -1, "sample period must be > 0 s, got %g",
                        options.sample_period);
  }
  if (options.mode == PlanningMode::kCosineInterpolation && !(options.cosine_support > 0.0)) {
    return plan_failure(PlanError::kBadOptions, -1, "cosine support must be > 0 s, got %g",
                        options.cosine_support);
  }
  if (!(mission.hover_time >= 0.0) || !std::isfinite(mission.hover_time)) {
    return plan_failure(PlanError::kBadOptions, -1, "hover time must be >= 0 s, got %g",
                        mission.hover_time);
  }
  return plan_success();
}

PlanStatus check_geometry(std::span<const Vec3d> waypoints_ned) {
  const std::size_t n = waypoints_ned.size();
  for (std::size_t r = 0; r < n; ++r) {
    if (!finite(waypoints_ned[r])) {
      return plan_failure(PlanError::kBadWaypoint, int(r), "way-point %zu is not finite", r);
    }
    if (waypoints_ned[r].cwiseAbs().maxCoeff() > kMaxCoordinate) {
      return plan_failure(PlanError::kBadWaypoint, int(r),
                          "way-point %zu: a coordinate of %.3g m, beyond the %.0e m of a local "
                          "NED frame",
                          r, waypoints_ned[r].cwiseAbs().maxCoeff(), kMaxCoordinate);
    }
  }
  for (std::size_t r = 0; r + 1 < n; ++r) {
    const Vec3d d = waypoints_ned[r + 1] - waypoints_ned[r];
    if (d.norm() < kCoincidentDistance) {
      return plan_failure(PlanError::kDuplicateWaypoint, int(r + 1),
                          "way-point %zu duplicates way-point %zu", r + 1, r);
    }
    if (std::hypot(d.x(), d.y()) < kCoincidentDistance) {
      return plan_failure(PlanError::kVerticalSegment, int(r),
                          "segment %zu -> %zu is vertical (no horizontal track)", r, r + 1);
    }
  }
  for (std::size_t r = 1; r + 1 < n; ++r) {
    const Vec3d t_prev = horizontal_tangent(waypoints_ned[r] - waypoints_ned[r - 1]);
    const Vec3d t_next = horizontal_tangent(waypoints_ned[r + 1] - waypoints_ned[r]);
    if (std::abs(track_change(t_prev, t_next)) > kinematics::kPi - kReversalTolerance) {
      return plan_failure(PlanError::kReversal, int(r),
                          "way-point %zu: 180 degree reversal of the track", r);
    }
  }
  return plan_success();
}

}  // namespace

Vec3d horizontal_tangent(const Vec3d& d) {
  const double horizontal = std::hypot(d.x(), d.y());
  return Vec3d(d.x() / horizontal, d.y() / horizontal, 0.0);
}

double track_change(const Vec3d& t_prev, const Vec3d& t_next) {
  return kinematics::wrap_angle(std::atan2(t_next.y(), t_next.x()) -
                                std::atan2(t_prev.y(), t_prev.x()));
}

PlanStatus check_mission(const Mission& mission, const PlanOptions& options,
                         std::size_t max_waypoints) {
  const std::size_t n = mission.waypoints_ned.size();
  if (n < 2) {
    return plan_failure(PlanError::kTooFewWaypoints, -1, "need at least 2 way-points, got %zu", n);
  }
  if (n > max_waypoints) {
    return plan_failure(PlanError::kCapacity, -1, "%zu way-points exceed the capacity %zu", n,
                        max_waypoints);
  }
  if (mission.speeds.size() != n - 1) {
    return plan_failure(PlanError::kBadOptions, -1,
                        "need one speed per segment: %zu speeds for %zu segments",
                        mission.speeds.size(), n - 1);
  }
  const PlanStatus options_status = check_options(mission, options);
  if (!options_status.ok()) return options_status;
  return check_geometry(mission.waypoints_ned);
}

}  // namespace helix::smoother
