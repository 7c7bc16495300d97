// The tracking controller of section IV-B: at every control period the closest point (64)-(65)
// on the sampled plan gives the goal (states, controls u*, outputs y*), the LQR of the goal's
// trim closes the loop on the invariant outputs, u = u* - K (y - y*) (66), and the 1 Hz PI
// compensator corrects the position drift through B1, A1, theta0_mr (67) and the track through
// theta0_tr (68). Modes as the contract's ControlMode; failsafe on a stale or invalid estimate
// or a tracking error beyond its bounds.
//
// Hard real time like Smoother: every buffer is allocated at construction; set_plan() copies
// into them (O(plan size), bounded by the capacity) and update() allocates nothing, never
// throws and does bounded work (at most `closest_point_steps` moves of the walk).
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "control/closest_point.hpp"
#include "control/gain_schedule.hpp"
#include "control/tracking_outputs.hpp"
#include "library/motion_library.hpp"
#include "smoother/plan.hpp"
#include "vehicle/vehicle_params.hpp"

namespace helix::control {

enum class ControlMode : std::uint8_t { kIdle, kManual, kTrimHold, kTracking, kFailsafe };
const char* to_string(ControlMode mode);

// On a maneuver: the arrival trim's gains (the paper), or the two trims' gains blended by the
// maneuver's progress.
enum class GainScheduling : std::uint8_t { kArrivalTrim, kInterpolated };

struct ControllerConfig {
  double period = 0.02;  // s, control period (50 Hz)
  GainScheduling scheduling = GainScheduling::kArrivalTrim;
  // Command rate limits [rad/s] (A1, B1, theta0_mr, theta0_tr): the servos' (deploy/sim).
  std::array<double, 4> rate_limits{0.5, 0.5, 0.5, 1.0};
  int closest_point_steps = 64;      // moves of the closest-point walk per update
  double estimate_timeout = 0.04;    // s: an estimate older than this (2 periods) is stale
  double max_position_error = 50.0;  // m, |r - r*| beyond which tracking fails safe
  double max_attitude_error = 0.8;   // rad, |phi - phi*| or |theta - theta*|
  bool compensator = true;           // the outer loop (67)-(68) on while tracking
};

// The state the controller flies on (helix/state_estimate, or the truth in tests).
struct VehicleEstimate {
  double t = 0.0;  // s
  smoother::Vec3d r_ned = smoother::Vec3d::Zero();
  smoother::Vec3d v_ned = smoother::Vec3d::Zero();       // inertial
  smoother::Vec3d omega_body = smoother::Vec3d::Zero();  // rad/s
  kinematics::Euler321<double> attitude;
  double load_factor = 1.0;  // estimated n: reported in ControlOutput, not used by the law
  bool valid = false;        // the estimator's status is usable (OK or DEGRADED)
};

enum class ControlError : std::uint8_t {
  kNone,
  kNoEstimate,     // no valid estimate yet / estimator reports it unusable
  kStaleEstimate,  // older than estimate_timeout
  kBadEstimate,    // NaN/Inf, time going backwards
  kNoGain,         // a trim of the request/plan has no converged gain
  kNoPlan,         // TRACKING asked without an accepted plan
  kBadPlan,        // too few samples, beyond capacity, NaN, unknown primitive
  kTrackingError,  // position or attitude error beyond the bounds
  kBadCommand,     // the law produced a non-finite command (last finite command held)
  kBadRequest,     // unknown trim, bad manual controls
};

struct ControlStatus {
  ControlError error = ControlError::kNone;
  std::array<char, 160> reason{};  // NUL-terminated, empty when ok
  bool ok() const { return error == ControlError::kNone; }
};

// Everything one update produced (the contract's TrackingStatus and ActuatorCommand).
struct ControlOutput {
  ControlMode mode = ControlMode::kIdle;
  vehicle::Controls<double> controls;       // commanded
  vehicle::Controls<double> controls_goal;  // u*
  vehicle::Controls<double> compensator;    // PI corrections (B1, A1, theta0_mr, theta0_tr)
  OutputVector y = OutputVector::Zero();
  OutputVector y_goal = OutputVector::Zero();
  OutputVector y_error = OutputVector::Zero();
  smoother::Vec3d r_ned_error = smoother::Vec3d::Zero();
  smoother::Vec3d r_body_error = smoother::Vec3d::Zero();
  double chi_error = 0.0;
  std::size_t closest_index = 0;
  double nu = 0.0;
  double goal_t = 0.0;
  int primitive_index = -1;
  std::uint32_t gain_trim_id = library::kNoId;
  double load_factor = 1.0;  // of the last usable estimate
  double load_factor_goal = 1.0;
  bool trajectory_complete = false;
  smoother::Vec3d drift_integral = smoother::Vec3d::Zero();  // m s, body frame
  double chi_integral = 0.0;                                 // rad s
  bool limited = false;  // a position or rate limit shaped the command this period
  ControlStatus status;  // why the last failsafe / refusal happened
};

// A mode request (the contract's ControlModeRequest) in libcore terms: the mode wanted, the trim
// of TRIM_HOLD and FAILSAFE (kNoId: the controller's default, the level trim nearest the current
// speed) and the controls of MANUAL.
struct ModeRequest {
  ControlMode mode = ControlMode::kIdle;
  std::uint32_t trim_id = library::kNoId;
  vehicle::Controls<double> manual;
};

class TrackingController {
 public:
  // Builds the gain table of `library` (which must outlive the controller) from `gains`
  // (check_gains_match first) and preallocates every buffer.
  TrackingController(const vehicle::VehicleParams& params, const library::MotionLibrary& library,
                     const GainSchedule& gains, const ControllerConfig& config,
                     std::size_t max_samples = 200000, std::size_t max_primitives = 1024);

  // Copies a plan in (samples and the primitives they index). Refused, leaving the current plan,
  // when it is too large, malformed or uses a trim without gains; then `reason` says why. While
  // TRACKING, the new plan takes over at its closest point; the integrators restart.
  ControlStatus set_plan(std::span<const smoother::GoalSample> samples,
                         std::span<const smoother::PlannedPrimitive> primitives);
  bool has_plan() const { return n_samples_ >= 2; }

  // Mode requests (the contract's ControlModeRequest). TRIM_HOLD and TRACKING need a valid
  // estimate (the last update's); TRACKING needs a plan; TRIM_HOLD a trim with gains (kNoId: the
  // level trim nearest the current speed). FAILSAFE is left only by such a request; asking for
  // it holds `trim_id` (kNoId: as the automatic failsafe) with its LQR while the estimate is
  // usable, else the trim's controls.
  ControlStatus request_idle();
  ControlStatus request_manual(const vehicle::Controls<double>& controls);
  ControlStatus request_trim_hold(std::uint32_t trim_id);
  ControlStatus request_tracking();
  ControlStatus request_failsafe(std::uint32_t trim_id);
  // Dispatches `r` to the request of its mode.
  ControlStatus request(const ModeRequest& r);

  // One control period at time `now` with the latest estimate. No allocation, no exception.
  const ControlOutput& update(const VehicleEstimate& estimate, double now);

  // The last period's output; its mode is the one after the last request(), applied or not.
  const ControlOutput& output() const { return out_; }
  ControlMode mode() const { return mode_; }
  const ControllerConfig& config() const { return config_; }

 private:
  struct Goal {
    smoother::Vec3d r_ned, v_ned, v_body, omega_body;
    kinematics::Euler321<double> attitude;
    vehicle::Controls<double> controls;
    double load_factor = 1.0;
  };
  struct PrimitiveGains {
    int arrival = -1;    // index in gains_ (the trim held, or the maneuver's arrival trim)
    int departure = -1;  // maneuvers: the departure trim's
    double start_time = 0.0, duration = 0.0;
  };

  int gain_index(std::uint32_t trim_id) const;
  const library::Trim* nearest_level_trim(double speed) const;
  void enter_failsafe(ControlError error, const char* reason);
  void fail(ControlStatus& status, ControlError error, const char* format, ...);
  bool estimate_usable(const VehicleEstimate& e, double now);
  Goal trim_goal(const library::Trim& trim, const VehicleEstimate& e) const;
  Goal plan_goal(const ClosestPoint& c) const;
  void regulate(const Goal& goal, const OutputGain& k, const VehicleEstimate& e);
  void compensate(const Goal& goal, const VehicleEstimate& e);
  void shape_command(const vehicle::Controls<double>& wanted);
  void resync();

  const vehicle::VehicleParams* params_;
  const library::MotionLibrary* library_;
  ControllerConfig config_;
  CompensatorGains compensator_;
  std::vector<std::uint32_t> gain_trims_;  // trim ids with a converged gain
  std::vector<OutputGain> gains_;
  std::array<double, 4> correction_sign_{};  // per channel, from B of the hover/level trims

  std::vector<smoother::GoalSample> samples_;
  std::vector<PrimitiveGains> primitives_;
  std::size_t n_samples_ = 0, n_primitives_ = 0;

  ControlMode mode_ = ControlMode::kIdle;
  const library::Trim* hold_trim_ = nullptr;
  vehicle::Controls<double> manual_;
  VehicleEstimate last_estimate_;
  bool have_estimate_ = false;
  bool estimate_usable_ = false;  // the last update's estimate was usable
  double last_time_ = -1e300;
  std::size_t cursor_ = 0;
  bool resync_ = false;
  double next_outer_ = 0.0;
  bool have_command_ = false;
  ControlOutput out_;
};

}  // namespace helix::control
