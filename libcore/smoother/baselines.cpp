// The section IV-C baselines: instant switching between trims and the cosine-support check.
#include "smoother/baselines.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "kinematics/angle.hpp"

namespace helix::smoother {
namespace {

// The trim of `candidates` with the largest |rate| whose sign is `sense`, -1 when none.
template <class Rate>
int fastest(const LibraryIndex& index, std::span<const int> candidates, double sense, Rate rate) {
  int best = -1;
  double best_rate = 0.0;
  for (int j : candidates) {
    const double value = rate(index.trim(j));
    if (value * sense <= 0.0) continue;
    if (std::abs(value) > best_rate) {
      best_rate = std::abs(value);
      best = j;
    }
  }
  return best;
}

}  // namespace

bool Smoother::select_and_build_instant(const Mission& mission) {
  const std::size_t n = n_waypoints_;
  pose_r_ = mission.waypoints_ned[0];
  pose_chi_ = std::atan2(work_segments_[0].tangent.y(), work_segments_[0].tangent.x());
  pose_t_ = 0.0;
  decisions_[0] = WaypointDecision{};
  decisions_[0].action = Action::kStart;
  decisions_[0].strategy = strategy_;
  decisions_[0].first_primitive = 0;
  if (mission.hover_start && mission.hover_time > 0.0 &&
      !push_trim(index_.trim(initial_level_), mission.hover_time, Role::kHover, 0)) {
    return false;
  }
  decisions_[0].primitive_count = int(n_primitives_);
  double eta_prev = 0.0;
  for (std::size_t r = 0; r + 1 < n; ++r) {
    const SegmentWork& s = work_segments_[r];
    SegmentDecision& out = segments_[r];
    out = SegmentDecision{};
    out.length = s.length;
    out.track = std::atan2(s.tangent.y(), s.tangent.x());
    out.delta_z = s.delta_z;
    out.speed = index_.trim(s.level).speed();
    int climb = -1;
    double climb_time = 0.0;
    double climb_length = 0.0;
    if (std::abs(s.delta_z) >= 1e-9) {
      climb = fastest(index_, index_.straight_climbs(s.level), s.delta_z,
                      [](const library::Trim& t) { return t.v_ned().z(); });
      if (climb < 0) {
        return fail(PlanError::kAltitudeUnreachable, int(r),
                    "segment %zu: no straight climb/descent trim for %.3f m", r, -s.delta_z);
      }
      const library::Vec3d v = index_.trim(climb).v_ned();
      climb_time = s.delta_z / v.z();
      climb_length = v.x() * climb_time;
      out.climb_trim = index_.trim(climb).id;
      out.climb_length = climb_length;
      out.climb_time = climb_time;
    }
    const bool last = r + 2 == n;
    int turn = -1;
    double xi_next = 0.0;
    double turn_time = 0.0;
    if (!last && !work_corners_[r + 1].straight) {
      const double delta_chi = work_corners_[r + 1].delta_chi;
      turn = fastest(index_, index_.level_turns(s.level), delta_chi,
                     [](const library::Trim& t) { return t.turn_rate(); });
      if (turn < 0) {
        return fail(PlanError::kMissingManeuver, int(r + 1),
                    "way-point %zu: no level turn trim at %g m/s", r + 1, out.speed);
      }
      const library::Trim& tj = index_.trim(turn);
      const double radius = std::hypot(tj.v_ned().x(), tj.v_ned().y()) / std::abs(tj.turn_rate());
      xi_next = radius * std::tan(0.5 * std::abs(delta_chi));
      turn_time = std::abs(delta_chi / tj.turn_rate());
    }
    const double room = s.length - eta_prev - climb_length - xi_next;
    if (room < -1e-9) {
      return fail(PlanError::kTooClose, int(r),
                  "segment %zu: too short for instant switching (%.3f m missing)", r, -room);
    }
    if (climb >= 0 && !push_trim(index_.trim(climb), climb_time, Role::kClimb, int(r))) {
      return false;
    }
    const double along = (pose_r_ - s.start).dot(s.tangent);
    const double coast = std::max((s.length - xi_next - along) / out.speed, 0.0);
    out.coasting_time = coast;
    if (coast > 0.0 && !push_trim(index_.trim(s.level), coast, Role::kCoast, int(r))) return false;
    if (last) break;
    WaypointDecision& d = decisions_[r + 1];
    d = WaypointDecision{};
    d.strategy = strategy_;
    d.delta_chi_requested = work_corners_[r + 1].delta_chi;
    d.first_primitive = int(n_primitives_);
    if (turn >= 0) {
      d.action = Action::kInstant;
      d.why = Why::kFastestTrim;
      d.turn_trim = index_.trim(turn).id;
      d.delta_chi_flown = d.delta_chi_requested;
      d.xi = d.eta = xi_next;
      d.transition_time = turn_time;
      d.candidates_evaluated = int(index_.level_turns(s.level).size());
      d.candidates_feasible = 1;
      if (!push_trim(index_.trim(turn), turn_time, Role::kTurn, int(r + 1))) return false;
    } else {
      d.action = Action::kStraight;
    }
    d.primitive_count = int(n_primitives_) - d.first_primitive;
    eta_prev = xi_next;
  }
  WaypointDecision& end = decisions_[n - 1];
  end = WaypointDecision{};
  end.action = Action::kEnd;
  end.strategy = strategy_;
  end.first_primitive = int(n_primitives_);
  if (mission.hover_end && mission.hover_time > 0.0 &&
      !push_trim(index_.trim(final_level_), mission.hover_time, Role::kHover, int(n - 1))) {
    return false;
  }
  end.primitive_count = int(n_primitives_) - end.first_primitive;
  return true;
}

// Every blend (71) must stay within its two trims: holds of at least Δt (Δt/2 at the ends).
bool Smoother::check_cosine_support(double support) {
  double shortest = std::numeric_limits<double>::infinity();
  int where = -1;
  for (std::size_t i = 0; i < n_primitives_; ++i) {
    const bool end = i == 0 || i + 1 == n_primitives_;
    const double usable = end ? 2.0 * primitives_[i].duration : primitives_[i].duration;
    if (usable < shortest) {
      shortest = usable;
      where = int(i);
    }
  }
  if (n_primitives_ > 1 && support > shortest) {
    return fail(PlanError::kBadOptions, primitives_[where].waypoint,
                "cosine support %.3f s exceeds the shortest trim hold %.3f s (primitive %d)",
                support, shortest, where);
  }
  return true;
}

}  // namespace helix::smoother
