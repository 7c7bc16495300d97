// The smoother's request and result (section III): the mission (way-points, speeds), the
// options, and the plan: the primitive sequence, the per-way-point decisions, the status.
#pragma once

#include <array>
#include <cstdarg>
#include <cstdint>
#include <limits>
#include <span>

#include "kinematics/euler.hpp"
#include "library/motion_library.hpp"
#include "vehicle/model.hpp"

namespace helix::smoother {

using library::Vec3d;

enum class Strategy : std::uint8_t {
  kMinimumTime,       // smallest transition time t_AD (37), (50), (59)
  kMinimumDeviation,  // smallest J_dist = xi^2 + eta^2 (section III-A)
};

enum class PlanningMode : std::uint8_t {
  kCompatibilized,       // trims joined by the library's maneuvers (section III)
  kInstantSwitch,        // baseline: trims switched instantly at the way-points (section IV-C)
  kCosineInterpolation,  // baseline: trims joined by the cosine blend (70)-(71)
};

// The request. Views: the caller owns the arrays (no copy, no allocation).
struct Mission {
  std::span<const Vec3d> waypoints_ned;  // W_0 ... W_n, m, NED
  std::span<const double> speeds;        // m/s, one per segment W_r -> W_{r+1} (n values)
  double initial_speed = std::numeric_limits<double>::quiet_NaN();  // NaN: speeds[0]
  double final_speed = std::numeric_limits<double>::quiet_NaN();    // NaN: speeds[n-1]
  bool hover_start = false;  // start from a hover at W_0 (initial speed 0)
  bool hover_end = false;    // come to a hover at W_n (final speed 0)
  double hover_time = 0.0;   // s held in hover at each end asked for
};

struct PlanOptions {
  Strategy strategy = Strategy::kMinimumTime;
  PlanningMode mode = PlanningMode::kCompatibilized;
  double cosine_support = 2.0;  // s, Δt of (70)-(71)
  double sample_period = 0.1;   // s, step of the goal trajectory
  bool sample = true;           // false: plan only (no goal trajectory)

  bool operator==(const PlanOptions&) const = default;
};

enum class PrimitiveKind : std::uint8_t { kTrim, kManeuver };

// What a primitive does in the plan.
enum class Role : std::uint8_t {
  kHover,        // hover held at the start or the end
  kCoast,        // straight-and-level trim along a segment
  kSpeedChange,  // acceleration / deceleration maneuver
  kClimb,        // primitive 2: maneuvers and straight climb/descent trim
  kTurn,         // primitive 1: maneuvers and turn trim
  kSpiral,       // primitive 3: maneuvers, climbing turn and level turn
};

struct PlannedPrimitive {
  PrimitiveKind kind = PrimitiveKind::kTrim;
  Role role = Role::kCoast;
  const library::Trim* trim = nullptr;          // kTrim: the trim held
  const library::Maneuver* maneuver = nullptr;  // kManeuver
  std::uint32_t id = library::kNoId;            // trim or maneuver id
  double start_time = 0.0;                      // s
  double duration = 0.0;                        // s: the coasting time of a trim, Δt of a maneuver
  Vec3d r_ned_entry = Vec3d::Zero();            // m
  double chi_entry = 0.0;                       // rad, track at entry (not wrapped)
  Vec3d r_ned_exit = Vec3d::Zero();             // m: (20c) for a trim, (27) for a maneuver
  double chi_exit = 0.0;  // rad, track at exit (not wrapped): chi_entry + turned (20c) / Δχ (29)
  int waypoint = -1;  // the way-point (turn, spiral) or segment start (coast, climb, speed change)
};

enum class Action : std::uint8_t {
  kStart,     // W_0
  kEnd,       // W_n
  kStraight,  // collinear segments: no transition
  kTurn,      // primitive 1
  kSpiral,    // primitive 3 (segment before too short for primitive 2)
  kInstant,   // baseline: instant switches
};

// Why the candidate was picked.
enum class Why : std::uint8_t {
  kNone,
  kMinimumTime,       // smallest transition time among the candidates that fit (44)
  kMinimumDeviation,  // smallest xi^2 + eta^2 among the candidates that fit (44)
  kOppositeTurn,      // no candidate fit (44): turned the other way, 2 pi - Δχ (Fig 2)
  kSegmentTooShort,   // primitive 2 did not fit (51) on the segment before: primitive 3
  kFastestTrim,       // baselines: the fastest turn / climb trim
  kRoomForNext,       // the smallest eta that fits, leaving room for the next way-point (44)
};

const char* to_string(Action action);
const char* to_string(Why why);
const char* to_string(Role role);
const char* to_string(Strategy strategy);
const char* to_string(PlanningMode mode);

// The decision at way-point W_r.
struct WaypointDecision {
  Action action = Action::kStart;
  Why why = Why::kNone;
  Strategy strategy = Strategy::kMinimumTime;
  std::uint32_t turn_trim = library::kNoId;    // T_j (turn or spiral)
  std::uint32_t second_trim = library::kNoId;  // T_k of the spiral
  double delta_chi_requested = 0.0;            // rad, track change of the path at W_r
  double delta_chi_flown = 0.0;                // rad, after (38) / Fig 2 / (60)
  double xi = 0.0;                             // m
  double eta = 0.0;                            // m
  double transition_time = 0.0;                // s, t_AD or t_AF
  bool loop = false;                           // (38) added a full loop
  int candidates_evaluated = 0;
  int candidates_feasible = 0;  // that fit the room checks (44)
  int first_primitive = -1;
  int primitive_count = 0;

  // The strategy's measure of the transition: t_AD or t_AF in s for minimum time, J_dist =
  // xi^2 + eta^2 in m^2 for minimum deviation (section III-A).
  double cost() const {
    return strategy == Strategy::kMinimumDeviation ? xi * xi + eta * eta : transition_time;
  }
};

// The decisions on segment W_r -> W_{r+1}.
struct SegmentDecision {
  double length = 0.0;               // m, horizontal
  double track = 0.0;                // rad
  double delta_z = 0.0;              // m, down
  double speed = 0.0;                // m/s
  double speed_change_length = 0.0;  // m, along the track (start, and end of the last segment)
  std::uint32_t climb_trim = library::kNoId;  // primitive 2's T_j (kNoId: none or via a spiral)
  double climb_length = 0.0;                  // m, |Δr12|
  double climb_time = 0.0;                    // s, t_AD (50)
  int climb_candidates_evaluated = 0;
  int climb_candidates_feasible = 0;
  double coasting_time = 0.0;  // s, total straight-and-level coasting on the segment
};

enum class PlanError : std::uint8_t {
  kNone,        // planned
  kNotPlanned,  // no plan() has finished yet
  kTooFewWaypoints,
  kBadWaypoint,  // NaN / infinite
  kDuplicateWaypoint,
  kVerticalSegment,
  kReversal,  // 180 degree turn
  kTooClose,  // no primitive fits
  kUnknownSpeed,
  kAltitudeUnreachable,
  kMissingManeuver,
  kCapacity,
  kBadOptions,
  kInternal,
};

struct PlanStatus {
  PlanError error = PlanError::kNotPlanned;
  int waypoint = -1;               // the offending way-point or segment, -1 when none
  std::array<char, 256> reason{};  // NUL-terminated, empty when ok
  bool ok() const { return error == PlanError::kNone; }
};

// A passed status; a failed one: `error` at `waypoint` (-1: none), the reason formatted by the
// printf rules and truncated to fit. No allocation.
PlanStatus plan_success();
PlanStatus plan_failure(PlanError error, int waypoint, const char* format, ...)
    __attribute__((format(printf, 3, 4)));
PlanStatus vplan_failure(PlanError error, int waypoint, const char* format, std::va_list args);

// One point of the sampled goal trajectory (section IV-B's P_i*).
struct GoalSample {
  double t = 0.0;
  Vec3d r_ned = Vec3d::Zero();
  Vec3d v_ned = Vec3d::Zero();
  Vec3d v_body = Vec3d::Zero();
  Vec3d omega_body = Vec3d::Zero();
  kinematics::Euler321<double> attitude{0, 0, 0};
  vehicle::Controls<double> controls;
  double load_factor = 1.0;
  int primitive = -1;

  bool operator==(const GoalSample&) const = default;
};

}  // namespace helix::smoother
