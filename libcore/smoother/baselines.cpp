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
  if (!begin_chain(mission)) return false;
  double eta_prev = 0.0;
  for (std::size_t r = 0; r + 1 < n_waypoints_; ++r) {
    if (!build_instant_segment(r, &eta_prev)) return false;
  }
  return end_chain(mission, nullptr);
}

// Segment r and the switch at W_r+1: its climb trim from the segment start, the coasting, and
// the turn trim on the arc tangent to both segments; eta_prev: that arc's distance, in and out.
bool Smoother::build_instant_segment(std::size_t r, double* eta_prev) {
  const SegmentWork& s = work_segments_[r];
  SegmentDecision& out = begin_segment(r);
  int climb = -1;
  int turn = -1;
  double xi_next = 0.0;
  double turn_time = 0.0;
  if (!instant_climb(r, out, &climb) || !instant_turn(r, &turn, &xi_next, &turn_time)) {
    return false;
  }
  const double room = s.length - *eta_prev - out.climb_length - xi_next;
  if (room < -kRoomTolerance) {
    return fail(PlanError::kTooClose, int(r),
                "segment %zu: too short for instant switching (%.3f m missing)", r, -room);
  }
  if (climb >= 0 && !push_trim(index_.trim(climb), out.climb_time, Role::kClimb, int(r))) {
    return false;
  }
  if (!coast_to(r, s.length - xi_next, out)) return false;
  if (r + 2 == n_waypoints_) return true;
  *eta_prev = xi_next;
  return record_instant_turn(r, turn, xi_next, turn_time);
}

// The fastest straight climb/descent trim of the segment's speed, held for Δz / V_z.
bool Smoother::instant_climb(std::size_t r, SegmentDecision& out, int* climb) {
  const SegmentWork& s = work_segments_[r];
  if (!changes_altitude(s.delta_z)) return true;
  *climb = fastest(index_, index_.straight_climbs(s.level), s.delta_z,
                   [](const library::Trim& t) { return t.v_ned().z(); });
  if (*climb < 0) {
    return fail(PlanError::kAltitudeUnreachable, int(r),
                "segment %zu: no straight climb/descent trim for %.3f m", r, -s.delta_z);
  }
  const library::Vec3d v = index_.trim(*climb).v_ned();
  out.climb_trim = index_.trim(*climb).id;
  out.climb_time = s.delta_z / v.z();
  out.climb_length = v.x() * out.climb_time;
  return true;
}

// The fastest level turn trim of the segment's speed at W_r+1, held for |Δχ| / |omega| on the
// arc of tangent distance xi = (V / |omega|) tan(|Δχ| / 2); none at the end or when straight.
bool Smoother::instant_turn(std::size_t r, int* turn, double* xi_next, double* turn_time) {
  if (r + 2 == n_waypoints_ || work_corners_[r + 1].straight) return true;
  const int level = work_segments_[r].level;
  const double delta_chi = work_corners_[r + 1].delta_chi;
  *turn = fastest(index_, index_.level_turns(level), delta_chi,
                  [](const library::Trim& t) { return t.turn_rate(); });
  if (*turn < 0) {
    return fail(PlanError::kMissingManeuver, int(r + 1),
                "way-point %zu: no level turn trim at %g m/s", r + 1, index_.trim(level).speed());
  }
  const library::Trim& tj = index_.trim(*turn);
  const double radius = std::hypot(tj.v_ned().x(), tj.v_ned().y()) / std::abs(tj.turn_rate());
  *xi_next = radius * std::tan(0.5 * std::abs(delta_chi));
  *turn_time = std::abs(delta_chi / tj.turn_rate());
  return true;
}

// The decision at W_r+1 and its turn trim (-1: straight on).
bool Smoother::record_instant_turn(std::size_t r, int turn, double xi_next, double turn_time) {
  const int w = int(r + 1);
  WaypointDecision& d = decisions_[w];
  d = WaypointDecision{};
  d.strategy = strategy_;
  d.delta_chi_requested = work_corners_[w].delta_chi;
  d.first_primitive = int(n_primitives_);
  if (turn >= 0) {
    const int level = work_segments_[r].level;
    d.action = Action::kInstant;
    d.why = Why::kFastestTrim;
    d.turn_trim = index_.trim(turn).id;
    d.delta_chi_flown = d.delta_chi_requested;
    d.xi = d.eta = xi_next;
    d.transition_time = turn_time;
    d.candidates_evaluated = int(index_.level_turns(level).size());
    d.candidates_feasible = 1;
    if (!push_trim(index_.trim(turn), turn_time, Role::kTurn, w)) return false;
  } else {
    d.action = Action::kStraight;
  }
  d.primitive_count = int(n_primitives_) - d.first_primitive;
  return true;
}

// Every blend (71) must stay within its two trims: holds of at least Δt (Δt/2 at the ends).
namespace {

// How much of primitive i a cosine blend may use: its duration, twice that at the chain's ends.
double usable_hold(std::span<const PlannedPrimitive> p, std::size_t i) {
  const bool end = i == 0 || i + 1 == p.size();
  return end ? 2.0 * p[i].duration : p[i].duration;
}

std::size_t shortest_hold(std::span<const PlannedPrimitive> p) {
  std::size_t where = 0;
  for (std::size_t i = 1; i < p.size(); ++i) {
    if (usable_hold(p, i) < usable_hold(p, where)) where = i;
  }
  return where;
}

}  // namespace

double largest_cosine_support(std::span<const PlannedPrimitive> primitives) {
  if (primitives.size() < 2) return std::numeric_limits<double>::infinity();
  return usable_hold(primitives, shortest_hold(primitives));
}

bool Smoother::check_cosine_support(double support) {
  const std::span<const PlannedPrimitive> chain(primitives_.data(), n_primitives_);
  if (chain.size() < 2) return true;
  const std::size_t where = shortest_hold(chain);
  if (support > usable_hold(chain, where)) {
    return fail(PlanError::kBadOptions, chain[where].waypoint,
                "cosine support %.3f s exceeds the shortest trim hold %.3f s (primitive %d)",
                support, usable_hold(chain, where), static_cast<int>(where));
  }
  return true;
}

}  // namespace helix::smoother
