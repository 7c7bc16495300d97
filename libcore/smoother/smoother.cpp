// The path smoother: validation, candidate evaluation (pass 1), selection with the room checks
// (pass 2), the primitive chain (pass 3) and the closure check; eqs (34)-(62).
#include "smoother/smoother.hpp"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <limits>
#include <optional>

#include "kinematics/angle.hpp"
#include "kinematics/rotation.hpp"
#include "smoother/mission_check.hpp"
#include "smoother/sampler.hpp"

namespace helix::smoother {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kStraightTolerance = 1e-9;  // rad, |Δχ| below which no turn is needed
// m, largest sideways displacement of a primitive-2 climb (M_ij, T_j, M_ji) that is accepted:
// a straight segment cannot absorb it through (42), and maneuvers solved on the asymmetric
// helicopter drift a few cm sideways even with Δχ = 0. Their end position is only verified to
// 0.5 m (docs/primitives.md), so that is the limit; the tracker removes the rest.
constexpr double kClimbLateralTolerance = 0.5;

double track_of(const Vec3d& tangent) { return std::atan2(tangent.y(), tangent.x()); }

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
  va_list args;
  va_start(args, format);
  status_ = vplan_failure(error, where, format, args);
  va_end(args);
  return false;
}

bool Smoother::fail_altitude(int segment) {
  return fail(PlanError::kAltitudeUnreachable, segment,
              "segment %d: altitude change %.3f m cannot be reached with the library's "
              "climb/descent trims and maneuvers",
              segment, -work_segments_[segment].delta_z);
}

const PlanStatus& Smoother::plan(const Mission& mission, const PlanOptions& options) {
  status_ = PlanStatus{};
  n_waypoints_ = 0;
  n_primitives_ = 0;
  n_samples_ = 0;
  total_time_ = 0.0;
  max_load_factor_ = std::numeric_limits<double>::quiet_NaN();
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
    max_load_factor_ = 0.0;
    for (const GoalSample& g : samples())
      max_load_factor_ = std::max(max_load_factor_, g.load_factor);
  }
  status_.error = PlanError::kNone;
  return status_;
}

bool Smoother::validate(const Mission& mission, const PlanOptions& options) {
  const PlanStatus checked = check_mission(mission, options, capacities_.max_waypoints);
  if (!checked.ok()) {
    status_ = checked;
    return false;
  }
  n_waypoints_ = mission.waypoints_ned.size();
  if (!prepare_segments(mission) || !prepare_end_speeds(mission) || !prepare_speed_changes()) {
    return false;
  }
  prepare_corners();
  return true;
}

// Each segment's start, horizontal tangent and length, Δz and the trim of its speed.
bool Smoother::prepare_segments(const Mission& mission) {
  for (std::size_t r = 0; r + 1 < n_waypoints_; ++r) {
    const Vec3d d = mission.waypoints_ned[r + 1] - mission.waypoints_ned[r];
    SegmentWork& s = work_segments_[r];
    s = SegmentWork{};
    s.start = mission.waypoints_ned[r];
    s.tangent = horizontal_tangent(d);
    s.length = std::hypot(d.x(), d.y());
    s.delta_z = d.z();
    const double speed = mission.speeds[r];
    s.level = std::isfinite(speed) && speed > 0.0 ? index_.straight_level(speed) : -1;
    if (s.level < 0) {
      return fail(PlanError::kUnknownSpeed, int(r),
                  "segment %zu: speed %g m/s is not a straight-and-level trim of the library", r,
                  speed);
    }
  }
  return true;
}

// The trims of the initial and final speeds (hover when asked).
bool Smoother::prepare_end_speeds(const Mission& mission) {
  const std::size_t n = n_waypoints_;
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
    return mission.hover_start
               ? fail(PlanError::kUnknownSpeed, 0,
                      "hover start asked but the library has no hover trim")
               : fail(PlanError::kUnknownSpeed, 0,
                      "initial speed %g m/s is not a straight-and-level trim", initial);
  }
  if (final_level_ < 0) {
    return mission.hover_end
               ? fail(PlanError::kUnknownSpeed, int(n - 1),
                      "hover end asked but the library has no hover trim")
               : fail(PlanError::kUnknownSpeed, int(n - 1),
                      "final speed %g m/s is not a straight-and-level trim", final_speed);
  }
  return true;
}

// Speed changes: at the start of each segment from the speed before, at the end to the final.
bool Smoother::prepare_speed_changes() {
  const std::size_t n = n_waypoints_;
  for (std::size_t r = 0; r + 1 < n; ++r) {
    SegmentWork& s = work_segments_[r];
    const int before = r == 0 ? initial_level_ : work_segments_[r - 1].level;
    if (before != s.level) {
      if (!find_speed_change(int(r), before, s.level, &s.speed_change)) return false;
      s.speed_change_length = s.speed_change->delta_r_local.x();
    }
    if (r + 2 == n && s.level != final_level_) {
      if (!find_speed_change(int(r), s.level, final_level_, &s.final_change)) return false;
      s.speed_change_length += s.final_change->delta_r_local.x();
    }
  }
  return true;
}

bool Smoother::find_speed_change(int segment, int from, int to, const library::Maneuver** out) {
  *out = index_.maneuver(from, to);
  if (*out != nullptr) return true;
  return fail(PlanError::kMissingManeuver, segment,
              "segment %d: no maneuver from %s to %s in the library", segment,
              index_.trim(from).name.c_str(), index_.trim(to).name.c_str());
}

// The corner at each inner way-point and its track change Δχ (no reversal: check_mission).
void Smoother::prepare_corners() {
  for (std::size_t r = 1; r + 1 < n_waypoints_; ++r) {
    CornerWork& c = work_corners_[r];
    c = CornerWork{};
    c.corner = make_corner(work_segments_[r - 1].tangent, work_segments_[r].tangent);
    c.delta_chi = track_change(work_segments_[r - 1].tangent, work_segments_[r].tangent);
    c.straight = std::abs(c.delta_chi) < kStraightTolerance;
  }
}

// Pass 1: every candidate of primitives 1, 2 and 3, in fixed buffers.
bool Smoother::evaluate_candidates() {
  const std::size_t n = n_waypoints_;
  for (std::size_t r = 0; r + 1 < n; ++r) {
    if (changes_altitude(work_segments_[r].delta_z)) evaluate_climbs(r);
  }
  for (std::size_t r = 1; r + 1 < n; ++r) {
    CornerWork& c = work_corners_[r];
    c.xi_lower_bound = c.straight ? 0.0 : kInf;
    if (c.straight) continue;
    evaluate_turns(r);
    if (changes_altitude(work_segments_[r - 1].delta_z)) evaluate_spirals(r);
    if (c.n_turns == 0 && c.n_spirals == 0) {
      return fail(PlanError::kMissingManeuver, int(r),
                  "way-point %zu: the library has no turn at %g m/s reachable by its maneuvers", r,
                  index_.trim(work_segments_[r - 1].level).speed());
    }
  }
  return true;
}

// Primitive 2 on segment r: M_ij, T_j, M_ji for each straight climb/descent T_j of its speed.
void Smoother::evaluate_climbs(std::size_t r) {
  SegmentWork& s = work_segments_[r];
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

// Primitive 1 at W_r: each level turn T_j of the arrival speed, in the requested sense, then
// the opposite sense (Fig 2).
void Smoother::evaluate_turns(std::size_t r) {
  CornerWork& c = work_corners_[r];
  const int level = work_segments_[r - 1].level;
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
}

// Primitive 3 at W_r: each climbing/descending turn T_j and level turn T_k of the arrival speed.
void Smoother::evaluate_spirals(std::size_t r) {
  CornerWork& c = work_corners_[r];
  const SegmentWork& before = work_segments_[r - 1];
  const int level = before.level;
  SpiralCandidate* out = spirals(int(r));
  for (int j : index_.climbing_turns(level)) {
    const library::Maneuver* m_ij = index_.maneuver(level, j);
    if (m_ij == nullptr) continue;
    for (int k : index_.level_turns(level)) {
      const library::Maneuver* m_jk = index_.maneuver(j, k);
      const library::Maneuver* m_kl = index_.maneuver(k, level);
      if (m_jk == nullptr || m_kl == nullptr) continue;
      SpiralCandidate candidate;
      if (evaluate_spiral(c.corner, c.delta_chi, before.delta_z, index_.trim(j), j, index_.trim(k),
                          k, *m_ij, *m_jk, *m_kl, &candidate)) {
        out[c.n_spirals++] = candidate;
        c.xi_lower_bound = std::min(c.xi_lower_bound, candidate.xi);
      }
    }
  }
}

// The best primitive-2 candidate of a segment whose horizontal length fits `room`: the smallest
// t_AD (50). -1 when none fits.
int Smoother::best_climb(int segment, double room) const {
  const std::span<const ClimbCandidate> candidates(climbs(segment),
                                                   std::size_t(work_segments_[segment].n_climbs));
  return pick_best(candidates,
                   [room](const ClimbCandidate& c) -> std::optional<double> {
                     if (c.length > room + kRoomTolerance) return std::nullopt;
                     return c.transition_time;
                   })
      .index;
}

// The decision at W_r given the end eta_prev of the smoothing before: the best candidate by
// `strategy` (or, with least_eta, the one of smallest eta) that fits the room checks.
bool Smoother::select_corner(std::size_t r, double eta_prev, Strategy strategy, bool least_eta) {
  CornerWork& c = work_corners_[r];
  WaypointDecision& d = decisions_[r];
  d = WaypointDecision{};
  d.strategy = strategy;
  d.delta_chi_requested = c.delta_chi;
  Room room;
  if (!corner_room(r, eta_prev, &room)) return false;
  const Ranking ranking{strategy, least_eta};
  Choice choice;
  if (c.straight) {
    choice = choose_straight(r, room);
  } else {
    choice = choose_turn(r, room, ranking);
    if (choice.index < 0 && changes_altitude(work_segments_[r - 1].delta_z)) {
      choice = choose_spiral(r, room, ranking);
    }
  }
  c.spiral = choice.spiral;
  if (choice.index < 0) return fail_corner(r, room);
  record_corner(r, choice, ranking);
  return true;
}

// The room (44), (51) before W_r on segment r-1: what the smoothing before (its end eta_prev)
// and the speed change leave; after W_r on segment r: less the speed change, a lower bound of
// the next way-point's xi and, on the last segment, its shortest climb.
bool Smoother::corner_room(std::size_t r, double eta_prev, Room* room) {
  const SegmentWork& before = work_segments_[r - 1];
  const SegmentWork& after = work_segments_[r];
  const bool next_is_last = r + 2 == n_waypoints_;
  double after_climb_bound = 0.0;
  if (next_is_last && changes_altitude(after.delta_z)) {
    if (after.n_climbs == 0) return fail_altitude(int(r));
    after_climb_bound = kInf;
    for (int i = 0; i < after.n_climbs; ++i) {
      after_climb_bound = std::min(after_climb_bound, climbs(int(r))[i].length);
    }
  }
  const double next_xi = next_is_last ? 0.0 : work_corners_[r + 1].xi_lower_bound;
  room->before = before.length - eta_prev - before.speed_change_length;
  room->after = after.length - after.speed_change_length - next_xi - after_climb_bound;
  return true;
}

// No track change: fits when both rooms are open and the segment before's climb fits.
Smoother::Choice Smoother::choose_straight(std::size_t r, const Room& room) {
  WaypointDecision& d = decisions_[r];
  d.action = Action::kStraight;
  d.candidates_evaluated = 1;
  const bool before_climbs = changes_altitude(work_segments_[r - 1].delta_z);
  const int climb = before_climbs ? best_climb(int(r - 1), room.before) : -1;
  Choice choice;
  if (room.before >= -kRoomTolerance && room.after >= -kRoomTolerance &&
      (!before_climbs || climb >= 0)) {
    choice.index = 0;
    choice.climb = climb;
    d.candidates_feasible = 1;
  }
  return choice;
}

// Primitive 1, in the requested sense, else the opposite one: a turn fits when its xi and eta
// do (44) and the climb of the segment before fits in what the turn leaves of it (51).
Smoother::Choice Smoother::choose_turn(std::size_t r, const Room& room, const Ranking& ranking) {
  const CornerWork& c = work_corners_[r];
  WaypointDecision& d = decisions_[r];
  const int before = int(r - 1);
  const bool before_climbs = changes_altitude(work_segments_[before].delta_z);
  const auto metric = [&](const TurnCandidate& t) -> std::optional<double> {
    if (!room.fits(t.xi, t.eta)) return std::nullopt;
    double time = t.transition_time;
    if (before_climbs) {
      const int climb = best_climb(before, room.before - t.xi);
      if (climb < 0) return std::nullopt;
      time += climbs(before)[climb].transition_time;
    }
    return ranking.metric(t.eta, time, t.deviation());
  };
  const std::span<const TurnCandidate> all(turns(int(r)), std::size_t(c.n_turns));
  Choice choice;
  for (int sense = 0; sense < 2 && choice.index < 0; ++sense) {
    const std::size_t begin = sense == 0 ? 0 : std::size_t(c.n_normal);
    const std::size_t end = sense == 0 ? std::size_t(c.n_normal) : all.size();
    const Pick pick = pick_best(all.subspan(begin, end - begin), metric);
    d.candidates_evaluated += pick.evaluated;
    d.candidates_feasible += pick.feasible;
    if (pick.index >= 0) choice.index = int(begin) + pick.index;
  }
  if (choice.index >= 0 && before_climbs) {
    choice.climb = best_climb(before, room.before - all[std::size_t(choice.index)].xi);
  }
  return choice;
}

// Primitive 3, when no turn fits on a segment that climbs.
Smoother::Choice Smoother::choose_spiral(std::size_t r, const Room& room, const Ranking& ranking) {
  WaypointDecision& d = decisions_[r];
  const std::span<const SpiralCandidate> all(spirals(int(r)),
                                             std::size_t(work_corners_[r].n_spirals));
  const Pick pick = pick_best(all, [&](const SpiralCandidate& s) -> std::optional<double> {
    if (!room.fits(s.xi, s.eta)) return std::nullopt;
    return ranking.metric(s.eta, s.transition_time, s.deviation());
  });
  d.candidates_evaluated += pick.evaluated;
  d.candidates_feasible += pick.feasible;
  Choice choice;
  choice.index = pick.index;
  choice.spiral = pick.index >= 0;
  return choice;
}

bool Smoother::fail_corner(std::size_t r, const Room& room) {
  const SegmentWork& before = work_segments_[r - 1];
  if (changes_altitude(before.delta_z) && before.n_climbs == 0 && work_corners_[r].n_spirals == 0) {
    return fail_altitude(int(r - 1));
  }
  return fail(PlanError::kTooClose, int(r),
              "way-point %zu: way-points too close, none of %d candidates fits the room "
              "checks (44)/(51) (%.3f m before, %.3f m after)",
              r, decisions_[r].candidates_evaluated, room.before, room.after);
}

void Smoother::record_corner(std::size_t r, const Choice& choice, const Ranking& ranking) {
  CornerWork& c = work_corners_[r];
  SegmentWork& before = work_segments_[r - 1];
  WaypointDecision& d = decisions_[r];
  c.choice = choice.index;
  before.climb = c.spiral ? -1 : choice.climb;
  before.via_spiral = c.spiral;
  if (c.straight) {
    c.xi = c.eta = 0.0;
    d.why = Why::kNone;
  } else if (c.spiral) {
    const SpiralCandidate& s = spirals(int(r))[choice.index];
    c.xi = s.xi;
    c.eta = s.eta;
    d.action = Action::kSpiral;
    d.why = Why::kSegmentTooShort;
    d.turn_trim = index_.trim(s.trim_j).id;
    d.second_trim = index_.trim(s.trim_k).id;
    d.delta_chi_flown = s.delta_chi;
    d.transition_time = s.transition_time;
  } else {
    const TurnCandidate& t = turns(int(r))[choice.index];
    c.xi = t.xi;
    c.eta = t.eta;
    d.action = Action::kTurn;
    d.why = t.opposite ? Why::kOppositeTurn : ranking.why();
    d.turn_trim = index_.trim(t.trim_j).id;
    d.delta_chi_flown = t.delta_chi;
    d.transition_time = t.transition_time;
    d.loop = t.loop;
  }
  d.xi = c.xi;
  d.eta = c.eta;
  c.least_eta = ranking.least_eta;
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
  return select_last_segment();
}

// The last segment: its climb (primitive 2 only) and the final speed change.
bool Smoother::select_last_segment() {
  const std::size_t n = n_waypoints_;
  SegmentWork& last = work_segments_[n - 2];
  const double eta_prev = n >= 3 ? work_corners_[n - 2].eta : 0.0;
  const double room = last.length - eta_prev - last.speed_change_length;
  if (room < -kRoomTolerance) {
    return fail(PlanError::kTooClose, int(n - 2),
                "segment %zu: too short for its transitions (%.3f m missing)", n - 2, -room);
  }
  if (!changes_altitude(last.delta_z)) return true;
  last.climb = best_climb(int(n - 2), room);
  if (last.climb >= 0) return true;
  if (last.n_climbs == 0) return fail_altitude(int(n - 2));
  return fail(PlanError::kTooClose, int(n - 2),
              "segment %zu: too short (%.3f m of room) for the climb/descent of %.3f m", n - 2,
              room, -last.delta_z);
}

PlannedPrimitive* Smoother::next_primitive(Role role, double duration, int waypoint) {
  if (n_primitives_ >= primitives_.size()) {
    fail(PlanError::kCapacity, waypoint, "primitive capacity %zu exceeded", primitives_.size());
    return nullptr;
  }
  PlannedPrimitive& p = primitives_[n_primitives_++];
  p = PlannedPrimitive{};
  p.role = role;
  p.start_time = pose_t_;
  p.duration = duration;
  p.r_ned_entry = pose_r_;
  p.chi_entry = pose_chi_;
  p.waypoint = waypoint;
  return &p;
}

bool Smoother::push_trim(const library::Trim& trim, double duration, Role role, int waypoint) {
  PlannedPrimitive* p = next_primitive(role, duration, waypoint);
  if (p == nullptr) return false;
  p->kind = PrimitiveKind::kTrim;
  p->trim = &trim;
  p->id = trim.id;
  // (20c) rotated into place: r(t) = r_0 + R(chi e3) S(omega_T e3 t) alpha_T v_T t.
  const double turned = trim.turn_rate() * duration;
  pose_r_ += kinematics::rotation_about_down(pose_chi_) *
             kinematics::rotation_integral_about_down(turned) * trim.v_ned() * duration;
  pose_chi_ += turned;
  pose_t_ += duration;
  p->r_ned_exit = pose_r_;
  p->chi_exit = pose_chi_;
  return true;
}

bool Smoother::push_maneuver(const library::Maneuver& maneuver, Role role, int waypoint) {
  PlannedPrimitive* p = next_primitive(role, maneuver.duration, waypoint);
  if (p == nullptr) return false;
  p->kind = PrimitiveKind::kManeuver;
  p->maneuver = &maneuver;
  p->id = maneuver.id;
  // (27) rotated into place (40a), (29).
  pose_r_ += kinematics::rotation_about_down(pose_chi_) * maneuver.delta_r_local;
  pose_chi_ += maneuver.delta_chi;
  pose_t_ += maneuver.duration;
  p->r_ned_exit = pose_r_;
  p->chi_exit = pose_chi_;
  return true;
}

bool Smoother::begin_chain(const Mission& mission) {
  pose_r_ = mission.waypoints_ned[0];
  pose_chi_ = track_of(work_segments_[0].tangent);
  pose_t_ = 0.0;
  WaypointDecision& start = decisions_[0];
  start = WaypointDecision{};
  start.action = Action::kStart;
  start.strategy = strategy_;
  start.first_primitive = 0;
  if (mission.hover_start && mission.hover_time > 0.0 &&
      !push_trim(index_.trim(initial_level_), mission.hover_time, Role::kHover, 0)) {
    return false;
  }
  start.primitive_count = int(n_primitives_);
  return true;
}

bool Smoother::end_chain(const Mission& mission, const library::Maneuver* final_change) {
  const std::size_t n = n_waypoints_;
  WaypointDecision& end = decisions_[n - 1];
  end = WaypointDecision{};
  end.action = Action::kEnd;
  end.strategy = strategy_;
  end.first_primitive = int(n_primitives_);
  if (final_change && !push_maneuver(*final_change, Role::kSpeedChange, int(n - 2))) {
    return false;
  }
  if (mission.hover_end && mission.hover_time > 0.0 &&
      !push_trim(index_.trim(final_level_), mission.hover_time, Role::kHover, int(n - 1))) {
    return false;
  }
  end.primitive_count = int(n_primitives_) - end.first_primitive;
  return true;
}

SegmentDecision& Smoother::begin_segment(std::size_t r) {
  const SegmentWork& s = work_segments_[r];
  SegmentDecision& out = segments_[r];
  out = SegmentDecision{};
  out.length = s.length;
  out.track = track_of(s.tangent);
  out.delta_z = s.delta_z;
  out.speed = index_.trim(s.level).speed();
  return out;
}

bool Smoother::coast_to(std::size_t r, double target, SegmentDecision& out) {
  const SegmentWork& s = work_segments_[r];
  const double along = (pose_r_ - s.start).dot(s.tangent);
  const double coast = std::max((target - along) / index_.trim(s.level).speed(), 0.0);
  out.coasting_time = coast;
  return !(coast > 0.0) || push_trim(index_.trim(s.level), coast, Role::kCoast, int(r));
}

// Pass 3: the chain of primitives, each entered at the exit pose of the one before.
bool Smoother::build_compatibilized(const Mission& mission) {
  const std::size_t n = n_waypoints_;
  if (!begin_chain(mission)) return false;
  for (std::size_t r = 0; r + 1 < n; ++r) {
    if (!build_segment(r)) return false;
    if (r + 2 == n) break;
    const int w = int(r + 1);
    WaypointDecision& d = decisions_[w];
    d.first_primitive = int(n_primitives_);
    if (!build_corner(w)) return false;
    d.primitive_count = int(n_primitives_) - d.first_primitive;
  }
  return end_chain(mission, work_segments_[n - 2].final_change);
}

// Segment r: its speed change, its climb (primitive 2) and the coasting up to the next
// transition (the final speed change on the last segment).
bool Smoother::build_segment(std::size_t r) {
  const SegmentWork& s = work_segments_[r];
  SegmentDecision& out = begin_segment(r);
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
  const double target = r + 2 == n_waypoints_
                            ? s.length - (s.final_change ? s.final_change->delta_r_local.x() : 0.0)
                            : s.length - work_corners_[r + 1].xi;
  return coast_to(r, target, out);
}

// The transition at W_w: primitive 3 or 1 (nothing when straight).
bool Smoother::build_corner(int w) {
  const CornerWork& c = work_corners_[w];
  if (c.spiral) {
    const SpiralCandidate& sp = spirals(w)[c.choice];
    return push_maneuver(*sp.m_ij, Role::kSpiral, w) &&
           push_trim(index_.trim(sp.trim_j), sp.coasting_time_j, Role::kSpiral, w) &&
           push_maneuver(*sp.m_jk, Role::kSpiral, w) &&
           push_trim(index_.trim(sp.trim_k), sp.coasting_time_k, Role::kSpiral, w) &&
           push_maneuver(*sp.m_kl, Role::kSpiral, w);
  }
  if (c.straight) return true;
  const TurnCandidate& t = turns(w)[c.choice];
  return push_maneuver(*t.m_ij, Role::kTurn, w) &&
         push_trim(index_.trim(t.trim_j), t.coasting_time, Role::kTurn, w) &&
         push_maneuver(*t.m_jk, Role::kTurn, w);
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
