// The path smoother: validation, candidate evaluation (pass 1), selection with the room checks
// (pass 2), the primitive chain (pass 3) and the closure check; eqs (34)-(62).
#include "smoother/smoother.hpp"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <limits>

#include "kinematics/angle.hpp"
#include "kinematics/rotation.hpp"
#include "smoother/sampler.hpp"

namespace helix::smoother {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kRoomTolerance = 1e-9;      // m, slack of the room checks (44), (51)
constexpr double kStraightTolerance = 1e-9;  // rad, |Δχ| below which no turn is needed
constexpr double kReversalTolerance = 1e-6;  // rad, |Δχ| above pi - this is a reversal
// m, largest sideways displacement of a primitive-2 climb (M_ij, T_j, M_ji) that is accepted:
// a straight segment cannot absorb it through (42), and maneuvers solved on the asymmetric
// helicopter drift a few cm sideways even with Δχ = 0. Their end position is only verified to
// 0.5 m (docs/primitives.md), so that is the limit; the tracker removes the rest.
constexpr double kClimbLateralTolerance = 0.5;

bool finite(const Vec3d& v) {
  return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

}  // namespace

Smoother::Smoother(const library::MotionLibrary& library, const Capacities& capacities)
    : index_(library), capacities_(capacities) {
  const std::size_t w = std::max<std::size_t>(capacities.max_waypoints, 2);
  turn_stride_ = std::max<std::size_t>(2 * index_.max_level_turns(), 1);
  spiral_stride_ = std::max<std::size_t>(index_.max_climbing_turns() * index_.max_level_turns(), 1);
  climb_stride_ = std::max<std::size_t>(index_.max_straight_climbs(), 1);
  turn_buffer_.resize(w * turn_stride_);
  spiral_buffer_.resize(w * spiral_stride_);
  climb_buffer_.resize(w * climb_stride_);
  work_segments_.resize(w);
  work_corners_.resize(w);
  segments_.resize(w);
  decisions_.resize(w);
  primitives_.resize(capacities.max_primitives);
  samples_.resize(capacities.max_samples);
}

bool Smoother::fail(PlanError error, int where, const char* format, ...) {
  status_.error = error;
  status_.waypoint = where;
  va_list args;
  va_start(args, format);
  std::vsnprintf(status_.reason.data(), status_.reason.size(), format, args);
  va_end(args);
  return false;
}

const PlanStatus& Smoother::plan(const Mission& mission, const PlanOptions& options) {
  status_ = PlanStatus{};
  n_waypoints_ = 0;
  n_primitives_ = 0;
  n_samples_ = 0;
  total_time_ = 0.0;
  strategy_ = options.strategy;
  if (!validate(mission, options)) return status_;
  bool ok = false;
  if (options.mode == PlanningMode::kCompatibilized) {
    ok = evaluate_candidates() && select_compatibilized(options.strategy) &&
         build_compatibilized(mission);
  } else {
    ok = select_and_build_instant(mission) && (options.mode != PlanningMode::kCosineInterpolation ||
                                               check_cosine_support(options.cosine_support));
  }
  ok = ok && verify_end(mission);
  if (!ok) {
    n_primitives_ = 0;
    return status_;
  }
  total_time_ = pose_t_;
  if (options.sample) {
    const double support =
        options.mode == PlanningMode::kCosineInterpolation ? options.cosine_support : 0.0;
    const long count = sample_plan(primitives(), options.sample_period, support, samples_);
    if (count < 0) {
      fail(PlanError::kCapacity, -1,
           "sample capacity exceeded: %.0f samples needed at %g s, capacity %zu",
           std::floor(total_time_ / options.sample_period) + 2, options.sample_period,
           capacities_.max_samples);
      n_primitives_ = 0;
      return status_;
    }
    n_samples_ = static_cast<std::size_t>(count);
  }
  status_.error = PlanError::kNone;
  return status_;
}

bool Smoother::validate(const Mission& mission, const PlanOptions& options) {
  const std::size_t n = mission.waypoints_ned.size();
  if (n < 2) return fail(PlanError::kTooFewWaypoints, -1, "need at least 2 way-points, got %zu", n);
  if (n > capacities_.max_waypoints) {
    return fail(PlanError::kCapacity, -1, "%zu way-points exceed the capacity %zu", n,
                capacities_.max_waypoints);
  }
  if (mission.speeds.size() != n - 1) {
    return fail(PlanError::kBadOptions, -1,
                "need one speed per segment: %zu speeds for %zu segments", mission.speeds.size(),
                n - 1);
  }
  if (!(options.sample_period > 0.0) || !std::isfinite(options.sample_period)) {
    return fail(PlanError::kBadOptions, -1, "sample period must be > 0 s, got %g",
                options.sample_period);
  }
  if (options.mode == PlanningMode::kCosineInterpolation && !(options.cosine_support > 0.0)) {
    return fail(PlanError::kBadOptions, -1, "cosine support must be > 0 s, got %g",
                options.cosine_support);
  }
  if (!(mission.hover_time >= 0.0) || !std::isfinite(mission.hover_time)) {
    return fail(PlanError::kBadOptions, -1, "hover time must be >= 0 s, got %g",
                mission.hover_time);
  }
  for (std::size_t r = 0; r < n; ++r) {
    if (!finite(mission.waypoints_ned[r])) {
      return fail(PlanError::kBadWaypoint, int(r), "way-point %zu is not finite", r);
    }
  }
  n_waypoints_ = n;
  for (std::size_t r = 0; r + 1 < n; ++r) {
    const Vec3d d = mission.waypoints_ned[r + 1] - mission.waypoints_ned[r];
    if (d.norm() < 1e-6) {
      return fail(PlanError::kDuplicateWaypoint, int(r + 1),
                  "way-point %zu duplicates way-point %zu", r + 1, r);
    }
    const double horizontal = std::hypot(d.x(), d.y());
    if (horizontal < 1e-6) {
      return fail(PlanError::kVerticalSegment, int(r),
                  "segment %zu -> %zu is vertical (no horizontal track)", r, r + 1);
    }
    SegmentWork& s = work_segments_[r];
    s = SegmentWork{};
    s.start = mission.waypoints_ned[r];
    s.tangent = Vec3d(d.x() / horizontal, d.y() / horizontal, 0.0);
    s.length = horizontal;
    s.delta_z = d.z();
    const double speed = mission.speeds[r];
    s.level = std::isfinite(speed) && speed > 0.0 ? index_.straight_level(speed) : -1;
    if (s.level < 0) {
      return fail(PlanError::kUnknownSpeed, int(r),
                  "segment %zu: speed %g m/s is not a straight-and-level trim of the library", r,
                  speed);
    }
  }
  hover_ = index_.straight_level(0.0);
  const double initial = mission.hover_start                 ? 0.0
                         : std::isnan(mission.initial_speed) ? mission.speeds[0]
                                                             : mission.initial_speed;
  const double final_speed = mission.hover_end                 ? 0.0
                             : std::isnan(mission.final_speed) ? mission.speeds[n - 2]
                                                               : mission.final_speed;
  initial_level_ = std::isfinite(initial) && initial >= 0.0 ? index_.straight_level(initial) : -1;
  final_level_ =
      std::isfinite(final_speed) && final_speed >= 0.0 ? index_.straight_level(final_speed) : -1;
  if (initial_level_ < 0) {
    return fail(PlanError::kUnknownSpeed, 0,
                mission.hover_start ? "hover start asked but the library has no hover trim"
                                    : "initial speed %g m/s is not a straight-and-level trim",
                initial);
  }
  if (final_level_ < 0) {
    return fail(PlanError::kUnknownSpeed, int(n - 1),
                mission.hover_end ? "hover end asked but the library has no hover trim"
                                  : "final speed %g m/s is not a straight-and-level trim",
                final_speed);
  }
  // Speed changes: at the start of each segment from the speed before, at the end to the final.
  for (std::size_t r = 0; r + 1 < n; ++r) {
    SegmentWork& s = work_segments_[r];
    const int before = r == 0 ? initial_level_ : work_segments_[r - 1].level;
    if (before != s.level) {
      s.speed_change = index_.maneuver(before, s.level);
      if (s.speed_change == nullptr) {
        return fail(PlanError::kMissingManeuver, int(r),
                    "segment %zu: no maneuver from %s to %s in the library", r,
                    index_.trim(before).name.c_str(), index_.trim(s.level).name.c_str());
      }
      s.speed_change_length = s.speed_change->delta_r_local.x();
    }
    if (r + 2 == n && s.level != final_level_) {
      s.final_change = index_.maneuver(s.level, final_level_);
      if (s.final_change == nullptr) {
        return fail(PlanError::kMissingManeuver, int(r),
                    "segment %zu: no maneuver from %s to %s in the library", r,
                    index_.trim(s.level).name.c_str(), index_.trim(final_level_).name.c_str());
      }
      s.speed_change_length += s.final_change->delta_r_local.x();
    }
  }
  for (std::size_t r = 1; r + 1 < n; ++r) {
    CornerWork& c = work_corners_[r];
    c = CornerWork{};
    c.corner = make_corner(work_segments_[r - 1].tangent, work_segments_[r].tangent);
    c.delta_chi = kinematics::wrap_angle(
        std::atan2(work_segments_[r].tangent.y(), work_segments_[r].tangent.x()) - c.corner.chi0);
    if (std::abs(c.delta_chi) > kinematics::kPi - kReversalTolerance) {
      return fail(PlanError::kReversal, int(r), "way-point %zu: 180 degree reversal of the track",
                  r);
    }
    c.straight = std::abs(c.delta_chi) < kStraightTolerance;
  }
  return true;
}

// Pass 1: every candidate of primitives 1, 2 and 3, in fixed buffers.
bool Smoother::evaluate_candidates() {
  const std::size_t n = n_waypoints_;
  for (std::size_t r = 0; r + 1 < n; ++r) {
    SegmentWork& s = work_segments_[r];
    if (std::abs(s.delta_z) < 1e-9) continue;
    ClimbCandidate* out = climbs(int(r));
    for (int j : index_.straight_climbs(s.level)) {
      const library::Maneuver* up = index_.maneuver(s.level, j);
      const library::Maneuver* down = index_.maneuver(j, s.level);
      if (up == nullptr || down == nullptr) continue;
      ClimbCandidate c;
      if (evaluate_climb(s.delta_z, index_.trim(j), j, *up, *down, &c) &&
          std::abs(c.lateral) <= kClimbLateralTolerance) {
        out[s.n_climbs++] = c;
      }
    }
  }
  for (std::size_t r = 1; r + 1 < n; ++r) {
    CornerWork& c = work_corners_[r];
    const SegmentWork& before = work_segments_[r - 1];
    c.xi_lower_bound = c.straight ? 0.0 : kInf;
    if (c.straight) continue;
    const int level = before.level;
    TurnCandidate* out = turns(int(r));
    for (int sense = 0; sense < 2; ++sense) {
      const double delta_chi =
          sense == 0 ? c.delta_chi : c.delta_chi - std::copysign(kinematics::kTwoPi, c.delta_chi);
      for (int j : index_.level_turns(level)) {
        const library::Maneuver* in = index_.maneuver(level, j);
        const library::Maneuver* out_m = index_.maneuver(j, level);
        if (in == nullptr || out_m == nullptr) continue;
        TurnCandidate t;
        if (evaluate_turn(c.corner, delta_chi, index_.trim(j), j, *in, *out_m, &t)) {
          t.opposite = sense == 1;
          out[c.n_turns++] = t;
          c.xi_lower_bound = std::min(c.xi_lower_bound, t.xi);
        }
      }
      if (sense == 0) c.n_normal = c.n_turns;
    }
    if (std::abs(before.delta_z) >= 1e-9) {
      SpiralCandidate* sp = spirals(int(r));
      for (int j : index_.climbing_turns(level)) {
        const library::Maneuver* m_ij = index_.maneuver(level, j);
        if (m_ij == nullptr) continue;
        for (int k : index_.level_turns(level)) {
          const library::Maneuver* m_jk = index_.maneuver(j, k);
          const library::Maneuver* m_kl = index_.maneuver(k, level);
          if (m_jk == nullptr || m_kl == nullptr) continue;
          SpiralCandidate candidate;
          if (evaluate_spiral(c.corner, c.delta_chi, before.delta_z, index_.trim(j), j,
                              index_.trim(k), k, *m_ij, *m_jk, *m_kl, &candidate)) {
            sp[c.n_spirals++] = candidate;
            c.xi_lower_bound = std::min(c.xi_lower_bound, candidate.xi);
          }
        }
      }
    }
    if (c.n_turns == 0 && c.n_spirals == 0) {
      return fail(PlanError::kMissingManeuver, int(r),
                  "way-point %zu: the library has no turn at %g m/s reachable by its maneuvers", r,
                  index_.trim(level).speed());
    }
  }
  return true;
}

// The best primitive-2 candidate of a segment whose horizontal length fits `room`: the smallest
// t_AD (50). -1 when none fits.
int Smoother::best_climb(int segment, double room) const {
  const SegmentWork& s = work_segments_[segment];
  int best = -1;
  for (int i = 0; i < s.n_climbs; ++i) {
    const ClimbCandidate& c = climbs(segment)[i];
    if (c.length > room + kRoomTolerance) continue;
    if (best < 0 || c.transition_time < climbs(segment)[best].transition_time) best = i;
  }
  return best;
}

// The decision at W_r given the end eta_prev of the smoothing before: the best candidate by
// `strategy` (or, with least_eta, the one of smallest eta) that fits the room checks.
bool Smoother::select_corner(std::size_t r, double eta_prev, Strategy strategy, bool least_eta) {
  const std::size_t n = n_waypoints_;
  CornerWork& c = work_corners_[r];
  SegmentWork& before = work_segments_[r - 1];
  const SegmentWork& after = work_segments_[r];
  WaypointDecision& d = decisions_[r];
  d = WaypointDecision{};
  d.strategy = strategy;
  d.delta_chi_requested = c.delta_chi;
  const double room_prev = before.length - eta_prev - before.speed_change_length;
  const bool next_is_last = r + 2 == n;
  const bool after_climbs = std::abs(after.delta_z) >= 1e-9;
  double after_climb_bound = 0.0;
  if (after_climbs && next_is_last) {
    after_climb_bound = kInf;
    for (int i = 0; i < after.n_climbs; ++i) {
      after_climb_bound = std::min(after_climb_bound, climbs(int(r))[i].length);
    }
  }
  if (after_climbs && next_is_last && after.n_climbs == 0) {
    return fail(PlanError::kAltitudeUnreachable, int(r),
                "segment %zu: altitude change %.3f m cannot be reached with the library's "
                "climb/descent trims and maneuvers",
                r, -after.delta_z);
  }
  const double next_xi = next_is_last ? 0.0 : work_corners_[r + 1].xi_lower_bound;
  const double room_next = after.length - after.speed_change_length - next_xi - after_climb_bound;
  const bool before_climbs = std::abs(before.delta_z) >= 1e-9;

  double best_metric = kInf;
  int best = -1;
  int best_climb_choice = -1;
  if (c.straight) {
    d.action = Action::kStraight;
    d.candidates_evaluated = 1;
    const int climb = before_climbs ? best_climb(int(r - 1), room_prev) : -1;
    if (room_prev >= -kRoomTolerance && room_next >= -kRoomTolerance &&
        (!before_climbs || climb >= 0)) {
      best = 0;
      best_climb_choice = climb;
      d.candidates_feasible = 1;
    }
  } else {
    const TurnCandidate* cands = turns(int(r));
    for (int sense = 0; sense < 2 && best < 0; ++sense) {
      const int begin = sense == 0 ? 0 : c.n_normal;
      const int end = sense == 0 ? c.n_normal : c.n_turns;
      for (int i = begin; i < end; ++i) {
        const TurnCandidate& t = cands[i];
        ++d.candidates_evaluated;
        if (t.xi > room_prev + kRoomTolerance || t.eta > room_next + kRoomTolerance) continue;
        int climb = -1;
        double time = t.transition_time;
        if (before_climbs) {
          climb = best_climb(int(r - 1), room_prev - t.xi);
          if (climb < 0) continue;
          time += climbs(int(r - 1))[climb].transition_time;
        }
        ++d.candidates_feasible;
        const double metric = least_eta                            ? t.eta
                              : strategy == Strategy::kMinimumTime ? time
                                                                   : t.deviation();
        if (metric < best_metric) {
          best_metric = metric;
          best = i;
          best_climb_choice = climb;
        }
      }
    }
  }
  c.spiral = false;
  if (best < 0 && before_climbs && !c.straight) {
    const SpiralCandidate* cands = spirals(int(r));
    for (int i = 0; i < c.n_spirals; ++i) {
      const SpiralCandidate& s = cands[i];
      ++d.candidates_evaluated;
      if (s.xi > room_prev + kRoomTolerance || s.eta > room_next + kRoomTolerance) continue;
      ++d.candidates_feasible;
      const double metric = least_eta                            ? s.eta
                            : strategy == Strategy::kMinimumTime ? s.transition_time
                                                                 : s.deviation();
      if (metric < best_metric) {
        best_metric = metric;
        best = i;
      }
    }
    c.spiral = best >= 0;
  }
  if (best < 0) {
    if (before_climbs && before.n_climbs == 0 && c.n_spirals == 0) {
      return fail(PlanError::kAltitudeUnreachable, int(r - 1),
                  "segment %zu: altitude change %.3f m cannot be reached with the library's "
                  "climb/descent trims and maneuvers",
                  r - 1, -before.delta_z);
    }
    return fail(PlanError::kTooClose, int(r),
                "way-point %zu: way-points too close, none of %d candidates fits the room "
                "checks (44)/(51) (%.3f m before, %.3f m after)",
                r, d.candidates_evaluated, room_prev, room_next);
  }
  c.choice = best;
  before.climb = c.spiral ? -1 : best_climb_choice;
  before.via_spiral = c.spiral;
  if (c.straight) {
    c.xi = c.eta = 0.0;
    d.why = Why::kNone;
  } else if (c.spiral) {
    const SpiralCandidate& s = spirals(int(r))[best];
    c.xi = s.xi;
    c.eta = s.eta;
    d.action = Action::kSpiral;
    d.why = Why::kSegmentTooShort;
    d.turn_trim = index_.trim(s.trim_j).id;
    d.second_trim = index_.trim(s.trim_k).id;
    d.delta_chi_flown = s.delta_chi;
    d.transition_time = s.transition_time;
  } else {
    const TurnCandidate& t = turns(int(r))[best];
    c.xi = t.xi;
    c.eta = t.eta;
    d.action = Action::kTurn;
    d.why = t.opposite                           ? Why::kOppositeTurn
            : least_eta                          ? Why::kRoomForNext
            : strategy == Strategy::kMinimumTime ? Why::kMinimumTime
                                                 : Why::kMinimumDeviation;
    d.turn_trim = index_.trim(t.trim_j).id;
    d.delta_chi_flown = t.delta_chi;
    d.transition_time = t.transition_time;
    d.loop = t.loop;
  }
  d.xi = c.xi;
  d.eta = c.eta;
  c.least_eta = least_eta;
  return true;
}

// Pass 2: forward over the way-points; the room checks (44) use the final end eta-hat of the
// smoothing before and a lower bound of the start xi-hat of the one after (the smallest xi of
// its candidates). When no candidate fits at W_r, W_r-1 is decided once more taking its fitting
// candidate of smallest eta, and W_r retried: at most two selections per way-point.
bool Smoother::select_compatibilized(Strategy strategy) {
  const std::size_t n = n_waypoints_;
  for (std::size_t r = 1; r + 1 < n; ++r) {
    const double eta_prev = r >= 2 ? work_corners_[r - 1].eta : 0.0;
    if (select_corner(r, eta_prev, strategy, false)) continue;
    if (r < 2 || work_corners_[r - 1].least_eta) return false;
    const double eta_prev_prev = r >= 3 ? work_corners_[r - 2].eta : 0.0;
    if (!select_corner(r - 1, eta_prev_prev, strategy, true)) return false;
    if (!select_corner(r, work_corners_[r - 1].eta, strategy, false)) return false;
    status_ = PlanStatus{};
  }
  // The last segment: its climb (primitive 2 only) and the final speed change.
  SegmentWork& last = work_segments_[n - 2];
  const double eta_prev = n >= 3 ? work_corners_[n - 2].eta : 0.0;
  const double room = last.length - eta_prev - last.speed_change_length;
  if (room < -kRoomTolerance) {
    return fail(PlanError::kTooClose, int(n - 2),
                "segment %zu: too short for its transitions (%.3f m missing)", n - 2, -room);
  }
  if (std::abs(last.delta_z) >= 1e-9) {
    last.climb = best_climb(int(n - 2), room);
    if (last.climb < 0) {
      if (last.n_climbs == 0) {
        return fail(PlanError::kAltitudeUnreachable, int(n - 2),
                    "segment %zu: altitude change %.3f m cannot be reached with the library's "
                    "climb/descent trims and maneuvers",
                    n - 2, -last.delta_z);
      }
      return fail(PlanError::kTooClose, int(n - 2),
                  "segment %zu: too short (%.3f m of room) for the climb/descent of %.3f m", n - 2,
                  room, -last.delta_z);
    }
  }
  return true;
}

bool Smoother::push_trim(const library::Trim& trim, double duration, Role role, int waypoint) {
  if (n_primitives_ >= primitives_.size()) {
    return fail(PlanError::kCapacity, waypoint, "primitive capacity %zu exceeded",
                primitives_.size());
  }
  PlannedPrimitive& p = primitives_[n_primitives_++];
  p = PlannedPrimitive{};
  p.kind = PrimitiveKind::kTrim;
  p.role = role;
  p.trim = &trim;
  p.id = trim.id;
  p.start_time = pose_t_;
  p.duration = duration;
  p.r_ned_entry = pose_r_;
  p.chi_entry = pose_chi_;
  p.waypoint = waypoint;
  // (20c) rotated into place: r(t) = r_0 + R(chi e3) S(omega_T e3 t) alpha_T v_T t.
  const double turned = trim.turn_rate * duration;
  pose_r_ += kinematics::rotation_about_down(pose_chi_) *
             kinematics::rotation_integral_about_down(turned) * trim.v_ned() * duration;
  pose_chi_ += turned;
  pose_t_ += duration;
  return true;
}

bool Smoother::push_maneuver(const library::Maneuver& maneuver, Role role, int waypoint) {
  if (n_primitives_ >= primitives_.size()) {
    return fail(PlanError::kCapacity, waypoint, "primitive capacity %zu exceeded",
                primitives_.size());
  }
  PlannedPrimitive& p = primitives_[n_primitives_++];
  p = PlannedPrimitive{};
  p.kind = PrimitiveKind::kManeuver;
  p.role = role;
  p.maneuver = &maneuver;
  p.id = maneuver.id;
  p.start_time = pose_t_;
  p.duration = maneuver.duration;
  p.r_ned_entry = pose_r_;
  p.chi_entry = pose_chi_;
  p.waypoint = waypoint;
  // (27) rotated into place (40a), (29).
  pose_r_ += kinematics::rotation_about_down(pose_chi_) * maneuver.delta_r_local;
  pose_chi_ += maneuver.delta_chi;
  pose_t_ += maneuver.duration;
  return true;
}

// Pass 3: the chain of primitives, each entered at the exit pose of the one before.
bool Smoother::build_compatibilized(const Mission& mission) {
  const std::size_t n = n_waypoints_;
  pose_r_ = mission.waypoints_ned[0];
  pose_chi_ = std::atan2(work_segments_[0].tangent.y(), work_segments_[0].tangent.x());
  pose_t_ = 0.0;
  WaypointDecision& start = decisions_[0];
  start = WaypointDecision{};
  start.action = Action::kStart;
  start.strategy = strategy_;
  start.first_primitive = 0;
  if (mission.hover_start && mission.hover_time > 0.0) {
    if (!push_trim(index_.trim(initial_level_), mission.hover_time, Role::kHover, 0)) return false;
  }
  start.primitive_count = int(n_primitives_);
  for (std::size_t r = 0; r + 1 < n; ++r) {
    SegmentWork& s = work_segments_[r];
    SegmentDecision& out = segments_[r];
    out = SegmentDecision{};
    out.length = s.length;
    out.track = std::atan2(s.tangent.y(), s.tangent.x());
    out.delta_z = s.delta_z;
    out.speed = index_.trim(s.level).speed();
    out.speed_change_length = s.speed_change_length;
    out.climb_candidates_evaluated = s.n_climbs;
    if (s.speed_change && !push_maneuver(*s.speed_change, Role::kSpeedChange, int(r))) return false;
    if (s.climb >= 0) {
      const ClimbCandidate& c = climbs(int(r))[s.climb];
      out.climb_trim = index_.trim(c.trim_j).id;
      out.climb_length = c.length;
      out.climb_time = c.transition_time;
      for (int i = 0; i < s.n_climbs; ++i) {
        if (climbs(int(r))[i].length <= c.length + kRoomTolerance) ++out.climb_candidates_feasible;
      }
      if (!push_maneuver(*c.m_ij, Role::kClimb, int(r)) ||
          !push_trim(index_.trim(c.trim_j), c.coasting_time, Role::kClimb, int(r)) ||
          !push_maneuver(*c.m_ji, Role::kClimb, int(r))) {
        return false;
      }
    }
    const bool last = r + 2 == n;
    const double target =
        last ? s.length - (s.final_change ? s.final_change->delta_r_local.x() : 0.0)
             : s.length - work_corners_[r + 1].xi;
    const double along = (pose_r_ - s.start).dot(s.tangent);
    const double speed = index_.trim(s.level).speed();
    const double coast = std::max((target - along) / speed, 0.0);
    out.coasting_time = coast;
    if (coast > 0.0 && !push_trim(index_.trim(s.level), coast, Role::kCoast, int(r))) return false;
    if (last) break;
    // The transition at W_{r+1}.
    const int w = int(r + 1);
    CornerWork& c = work_corners_[w];
    WaypointDecision& d = decisions_[w];
    d.first_primitive = int(n_primitives_);
    if (c.spiral) {
      const SpiralCandidate& sp = spirals(w)[c.choice];
      if (!push_maneuver(*sp.m_ij, Role::kSpiral, w) ||
          !push_trim(index_.trim(sp.trim_j), sp.coasting_time_j, Role::kSpiral, w) ||
          !push_maneuver(*sp.m_jk, Role::kSpiral, w) ||
          !push_trim(index_.trim(sp.trim_k), sp.coasting_time_k, Role::kSpiral, w) ||
          !push_maneuver(*sp.m_kl, Role::kSpiral, w)) {
        return false;
      }
    } else if (!c.straight) {
      const TurnCandidate& t = turns(w)[c.choice];
      if (!push_maneuver(*t.m_ij, Role::kTurn, w) ||
          !push_trim(index_.trim(t.trim_j), t.coasting_time, Role::kTurn, w) ||
          !push_maneuver(*t.m_jk, Role::kTurn, w)) {
        return false;
      }
    }
    d.primitive_count = int(n_primitives_) - d.first_primitive;
  }
  const SegmentWork& last = work_segments_[n - 2];
  WaypointDecision& end = decisions_[n - 1];
  end = WaypointDecision{};
  end.action = Action::kEnd;
  end.strategy = strategy_;
  end.first_primitive = int(n_primitives_);
  if (last.final_change && !push_maneuver(*last.final_change, Role::kSpeedChange, int(n - 2))) {
    return false;
  }
  if (mission.hover_end && mission.hover_time > 0.0 &&
      !push_trim(index_.trim(final_level_), mission.hover_time, Role::kHover, int(n - 1))) {
    return false;
  }
  end.primitive_count = int(n_primitives_) - end.first_primitive;
  return true;
}

// The chain must end at W_n: with exactly consistent maneuvers within 1 mm (the property tests
// check that independently); maneuvers solved on the helicopter drift sideways by up to
// kClimbLateralTolerance on straight segments, where (42) cannot absorb it. Beyond that a
// violated closure is a bug, never a silent plan.
bool Smoother::verify_end(const Mission& mission) {
  const Vec3d miss = pose_r_ - mission.waypoints_ned[n_waypoints_ - 1];
  if (!(miss.norm() < 1e-3 + 2.0 * kClimbLateralTolerance)) {
    return fail(PlanError::kInternal, int(n_waypoints_ - 1),
                "internal: the primitive chain ends %.6f m from the last way-point", miss.norm());
  }
  return true;
}

}  // namespace helix::smoother
