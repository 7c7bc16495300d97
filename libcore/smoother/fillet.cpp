// Kinematic fillet smoother: tangent arcs of radius V^2 / (g tan phi_max).
#include "smoother/fillet.hpp"

#include <cmath>
#include <cstdarg>
#include <cstdio>

#include "kinematics/angle.hpp"
#include "smoother/kinematic_library.hpp"

namespace helix::smoother {
namespace {

FilletResult& failed(FilletResult& result, FilletStatus status, const char* format, ...)
    __attribute__((format(printf, 3, 4)));

FilletResult& failed(FilletResult& result, FilletStatus status, const char* format, ...) {
  result.status = status;
  va_list args;
  va_start(args, format);
  std::vsnprintf(result.reason.data(), result.reason.size(), format, args);
  va_end(args);
  return result;
}

// The arc of radius R at `waypoint` tangent to the segments of unit tangents t (in) and t_out.
FilletArc make_arc(const library::Vec3d& waypoint, const library::Vec3d& t,
                   const library::Vec3d& t_out, double radius, double delta_chi) {
  FilletArc arc;
  arc.radius = radius;
  arc.delta_chi = delta_chi;
  arc.distance = radius * std::tan(0.5 * std::abs(delta_chi));
  arc.start = waypoint - arc.distance * t;
  arc.end = waypoint + arc.distance * t_out;
  const library::Vec3d normal =
      delta_chi >= 0.0 ? library::Vec3d(-t.y(), t.x(), 0.0) : library::Vec3d(t.y(), -t.x(), 0.0);
  arc.center = arc.start + radius * normal;
  return arc;
}

}  // namespace

FilletResult plan_fillet(std::span<const library::Vec3d> waypoints_ned,
                         std::span<const double> speeds, double bank_max,
                         std::span<FilletArc> out) {
  FilletResult result;
  const std::size_t n = waypoints_ned.size();
  if (n < 2 || speeds.size() + 1 != n || out.size() + 2 < n) {
    return failed(result, FilletStatus::kBadInput, "%zu way-points, %zu speeds, room for %zu arcs",
                  n, speeds.size(), out.size());
  }
  double previous = 0.0;  // tangent distance used at the way-point before
  for (std::size_t r = 0; r + 1 < n; ++r) {
    const library::Vec3d d = waypoints_ned[r + 1] - waypoints_ned[r];
    const double length = std::hypot(d.x(), d.y());
    if (!(length > 1e-6)) {
      return failed(result, FilletStatus::kShortSegment, "segment %zu has no horizontal length", r);
    }
    const library::Vec3d t(d.x() / length, d.y() / length, 0.0);
    double next = 0.0;
    if (r + 2 < n) {
      const library::Vec3d e = waypoints_ned[r + 2] - waypoints_ned[r + 1];
      const double chi_in = std::atan2(d.y(), d.x());
      const double chi_out = std::atan2(e.y(), e.x());
      const double delta_chi = kinematics::wrap_angle(chi_out - chi_in);
      if (std::abs(delta_chi) > kinematics::kPi - 1e-6) {
        return failed(result, FilletStatus::kReversal, "way-point %zu: 180 degree reversal", r + 1);
      }
      const double radius = speeds[r] * speeds[r] / (kGravity * std::tan(bank_max));
      const double e_length = std::hypot(e.x(), e.y());
      if (!(e_length > 1e-6)) {
        return failed(result, FilletStatus::kShortSegment, "segment %zu has no horizontal length",
                      r + 1);
      }
      const library::Vec3d t_out(e.x() / e_length, e.y() / e_length, 0.0);
      out[r] = make_arc(waypoints_ned[r + 1], t, t_out, radius, delta_chi);
      next = out[r].distance;
      result.arcs = r + 1;
      const double arc_length = radius * std::abs(delta_chi);
      result.length += arc_length;
      result.time += arc_length / speeds[r];
    }
    const double straight = length - previous - next;
    if (straight < 0.0) {
      return failed(result, FilletStatus::kOverlap,
                    "segment %zu: the arcs overlap by %.3f m (radius V^2 / (g tan phi_max))", r,
                    -straight);
    }
    result.length += straight;
    result.time += straight / speeds[r];
    previous = next;
  }
  result.status = FilletStatus::kPlanned;
  return result;
}

}  // namespace helix::smoother
