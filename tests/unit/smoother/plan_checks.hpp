// Independent checks of a plan: primitive end poses chained by numerical integration, the
// switching points against the way-point geometry, library membership, the goal samples against
// their own velocities.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <span>

#include "kinematics/euler.hpp"
#include "smoother/smoother.hpp"
#include "test_support.hpp"

namespace helix::smoother::test {

struct Closure {
  double position = 0.0;     // m, worst mismatch of chained poses at primitive boundaries
  double segment = 0.0;      // m, worst distance of a transition end from its segment line
  double altitude = 0.0;     // m, worst altitude error at transition ends
  double track = 0.0;        // rad, worst track error after a transition
  double direction = 0.0;    // rad, worst velocity-direction jump at boundaries
  double sample_step = 0.0;  // m, worst |Δr - trapezoid of v| between goal samples
  void merge(const Closure& o) {
    position = std::max(position, o.position);
    segment = std::max(segment, o.segment);
    altitude = std::max(altitude, o.altitude);
    track = std::max(track, o.track);
    direction = std::max(direction, o.direction);
    sample_step = std::max(sample_step, o.sample_step);
  }
};

// The velocity (NED) at the start or end of a primitive, from the trim or the maneuver history.
inline Vec3d boundary_velocity(const PlannedPrimitive& p, bool at_end) {
  const library::Mat3d r_chi = kinematics::rotation_about_down(p.chi_entry);
  if (p.kind == PrimitiveKind::kTrim) {
    const double turned = at_end ? p.trim->turn_rate() * p.duration : 0.0;
    return kinematics::rotation_about_down(p.chi_entry + turned) * p.trim->v_ned();
  }
  const library::ManeuverSample& s =
      at_end ? p.maneuver->samples.back() : p.maneuver->samples.front();
  return r_chi * kinematics::dcm_from_euler321(s.attitude) * s.v_body;
}

inline Vec3d exit_position(const PlannedPrimitive& p) {
  if (p.kind == PrimitiveKind::kTrim)
    return integrate_trim(*p.trim, p.r_ned_entry, p.chi_entry, p.duration);
  return p.r_ned_entry +
         kinematics::rotation_about_down(p.chi_entry) * p.maneuver->samples.back().r_local;
}

inline double horizontal_angle(const Vec3d& a, const Vec3d& b) {
  return std::abs(kinematics::wrap_angle(std::atan2(b.y(), b.x()) - std::atan2(a.y(), a.x())));
}

template <class T>
bool member(const T* item, const std::vector<T>& items) {
  return !items.empty() && item >= items.data() && item < items.data() + items.size();
}

// Checks every property of the issue on a successful plan; returns the closure figures.
inline Closure check_plan(const Smoother& smoother, const Mission& mission,
                          const library::MotionLibrary& lib) {
  Closure c;
  const auto prims = smoother.primitives();
  const auto& w = mission.waypoints_ned;
  const std::size_t n = w.size();
  EXPECT_FALSE(prims.empty());
  if (prims.empty()) return c;
  EXPECT_LT((prims.front().r_ned_entry - w[0]).norm(), 1e-9);
  auto tangent = [&](std::size_t r) {
    const Vec3d d = w[r + 1] - w[r];
    return Vec3d(d.x(), d.y(), 0.0).normalized();
  };
  for (std::size_t k = 0; k < prims.size(); ++k) {
    const PlannedPrimitive& p = prims[k];
    EXPECT_GE(p.duration, 0.0) << "primitive " << k;  // coasting times >= 0
    if (p.kind == PrimitiveKind::kTrim) {
      EXPECT_TRUE(member(p.trim, lib.trims)) << "primitive " << k;
      EXPECT_EQ(p.trim->id, p.id);
    } else {
      EXPECT_TRUE(member(p.maneuver, lib.maneuvers)) << "primitive " << k;
      EXPECT_EQ(p.maneuver->id, p.id);
      EXPECT_DOUBLE_EQ(p.duration, p.maneuver->duration);
    }
    const Vec3d exit = exit_position(p);
    const Vec3d v_exit = boundary_velocity(p, true);
    if (k + 1 < prims.size()) {
      const PlannedPrimitive& q = prims[k + 1];
      EXPECT_NEAR(q.start_time, p.start_time + p.duration, 1e-9);
      c.position = std::max(c.position, (exit - q.r_ned_entry).norm());
      const Vec3d v_entry = boundary_velocity(q, false);
      if (v_exit.norm() > 1e-6 && v_entry.norm() > 1e-6) {
        const Vec3d a = v_exit.normalized();
        const Vec3d b = v_entry.normalized();
        c.direction = std::max(c.direction, std::atan2(a.cross(b).norm(), a.dot(b)));
      }
    } else {
      c.position = std::max(c.position, (exit - w[n - 1]).norm());
    }
    // A transition group ends here when the next primitive has another role or way-point.
    const bool group_end =
        k + 1 == prims.size() || prims[k + 1].role != p.role || prims[k + 1].waypoint != p.waypoint;
    if (!group_end) continue;
    int segment = -1;
    double altitude = 0.0;
    switch (p.role) {
      case Role::kTurn:
      case Role::kSpiral:
        segment = p.waypoint;
        altitude = w[p.waypoint].z();
        break;
      case Role::kClimb:
        segment = p.waypoint;
        altitude = w[p.waypoint + 1].z();
        break;
      case Role::kSpeedChange:
      case Role::kCoast:
        segment = std::min<int>(p.waypoint, int(n) - 2);
        altitude = std::nan("");
        break;
      case Role::kHover:
        break;
    }
    if (segment < 0) continue;
    const Vec3d t = tangent(segment);
    c.segment = std::max(c.segment, distance_to_line(exit, w[segment], t));
    if (!std::isnan(altitude)) c.altitude = std::max(c.altitude, std::abs(exit.z() - altitude));
    if (v_exit.norm() > 1e-6) c.track = std::max(c.track, horizontal_angle(v_exit, t));
  }
  // The switching points A (entry) and D/F (exit) of each turn against xi, eta of (42).
  for (std::size_t r = 1; r + 1 < n; ++r) {
    const WaypointDecision& d = smoother.decisions()[r];
    if (d.action != Action::kTurn && d.action != Action::kSpiral) continue;
    const PlannedPrimitive& first = prims[d.first_primitive];
    const PlannedPrimitive& last = prims[d.first_primitive + d.primitive_count - 1];
    const Vec3d entry = first.r_ned_entry;
    const Vec3d exit = exit_position(last);
    c.segment = std::max(c.segment, distance_to_line(entry, w[r - 1], tangent(r - 1)));
    EXPECT_NEAR((w[r] - entry).dot(tangent(r - 1)), d.xi, 1e-3) << "way-point " << r;
    EXPECT_NEAR((exit - w[r]).dot(tangent(r)), d.eta, 1e-3) << "way-point " << r;
  }
  return c;
}

// The goal samples: consecutive positions agree with the trapezoid of the sampled velocities
// (across primitive switches too, unless `skip_switches`: the instant baseline jumps in speed).
inline double check_samples(std::span<const GoalSample> samples, bool skip_switches = false) {
  double worst = 0.0;
  for (std::size_t k = 1; k < samples.size(); ++k) {
    if (skip_switches && samples[k].primitive != samples[k - 1].primitive) continue;
    const double dt = samples[k].t - samples[k - 1].t;
    const Vec3d predicted = 0.5 * (samples[k].v_ned + samples[k - 1].v_ned) * dt;
    worst = std::max(worst, (samples[k].r_ned - samples[k - 1].r_ned - predicted).norm());
  }
  return worst;
}

}  // namespace helix::smoother::test
