#include "control/tracking_controller.hpp"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>

#include "kinematics/angle.hpp"
#include "vehicle/linearize.hpp"

namespace helix::control {
namespace {

using smoother::Vec3d;

std::array<double, 4> as_array(const vehicle::Controls<double>& u) {
  return {u.a1, u.b1, u.theta0_mr, u.theta0_tr};
}

vehicle::Controls<double> as_controls(const std::array<double, 4>& a) {
  return {a[0], a[1], a[2], a[3]};
}

vehicle::Controls<double> lerp(const vehicle::Controls<double>& a,
                               const vehicle::Controls<double>& b, double w) {
  return {a.a1 + w * (b.a1 - a.a1), a.b1 + w * (b.b1 - a.b1),
          a.theta0_mr + w * (b.theta0_mr - a.theta0_mr),
          a.theta0_tr + w * (b.theta0_tr - a.theta0_tr)};
}

bool finite(const Vec3d& v) { return v.allFinite(); }

double track_of(const Vec3d& v_ned) { return std::atan2(v_ned.y(), v_ned.x()); }

// Below this ground speed [m/s] the track angle is not defined: no heading correction (68).
constexpr double kMinTrackSpeed = 2.0;

}  // namespace

const char* to_string(ControlMode mode) {
  switch (mode) {
    case ControlMode::kIdle:
      return "idle";
    case ControlMode::kManual:
      return "manual";
    case ControlMode::kTrimHold:
      return "trim_hold";
    case ControlMode::kTracking:
      return "tracking";
    case ControlMode::kFailsafe:
      return "failsafe";
  }
  return "?";
}

TrackingController::TrackingController(const vehicle::VehicleParams& params,
                                       const library::MotionLibrary& library,
                                       const GainSchedule& gains, const ControllerConfig& config,
                                       std::size_t max_samples, std::size_t max_primitives)
    : params_(&params),
      library_(&library),
      config_(config),
      compensator_(gains.compensator),
      samples_(max_samples),
      primitives_(max_primitives) {
  for (const library::Trim& t : library.trims) {
    const TrimGain* g = gains.find(t.id);
    if (g == nullptr) continue;
    gain_trims_.push_back(t.id);
    gains_.push_back(g->k);
  }
  // Which way each control moves its axis (67)-(68): the sign of du/dB1, dv/dA1, dw/dtheta0 and
  // dr/dtheta0_tr of the model at the slowest straight-and-level trim with gains.
  const library::Trim* ref = nullptr;
  for (const library::Trim& t : library.trims) {
    if (t.is_straight() && t.is_level() && gain_index(t.id) >= 0 &&
        (ref == nullptr || t.speed() < ref->speed())) {
      ref = &t;
    }
  }
  correction_sign_ = {1.0, 1.0, -1.0, -1.0};
  if (ref != nullptr) {
    const vehicle::LinearModel lm =
        vehicle::linearize(params, ref->state(ref->condition.altitude), ref->controls);
    const double effect[4] = {lm.b(1, 0), lm.b(0, 1), lm.b(2, 2), lm.b(5, 3)};
    for (int i = 0; i < 4; ++i)
      correction_sign_[static_cast<std::size_t>(i)] = effect[i] >= 0 ? 1.0 : -1.0;
  }
}

int TrackingController::gain_index(std::uint32_t trim_id) const {
  for (std::size_t i = 0; i < gain_trims_.size(); ++i) {
    if (gain_trims_[i] == trim_id) return static_cast<int>(i);
  }
  return -1;
}

const library::Trim* TrackingController::nearest_level_trim(double speed) const {
  const library::Trim* best = nullptr;
  for (const library::Trim& t : library_->trims) {
    if (!t.is_straight() || !t.is_level() || gain_index(t.id) < 0) continue;
    if (best == nullptr || std::abs(t.speed() - speed) < std::abs(best->speed() - speed)) best = &t;
  }
  return best;
}

void TrackingController::fail(ControlStatus& status, ControlError error, const char* format, ...) {
  status.error = error;
  va_list args;
  va_start(args, format);
  std::vsnprintf(status.reason.data(), status.reason.size(), format, args);
  va_end(args);
}

void TrackingController::enter_failsafe(ControlError error, const char* reason) {
  const double speed = have_estimate_ ? last_estimate_.v_ned.norm() : 0.0;
  hold_trim_ = nearest_level_trim(speed);
  mode_ = ControlMode::kFailsafe;
  fail(out_.status, error, "failsafe: %s", reason);
  out_.drift_integral.setZero();
  out_.chi_integral = 0.0;
  out_.compensator = {};
}

bool TrackingController::estimate_usable(const VehicleEstimate& e, double now) {
  if (!e.valid) {
    if (mode_ == ControlMode::kTrimHold || mode_ == ControlMode::kTracking) {
      enter_failsafe(ControlError::kNoEstimate, "the estimator reports the estimate unusable");
    }
    return false;
  }
  const bool finite_values = std::isfinite(e.t) && finite(e.r_ned) && finite(e.v_ned) &&
                             finite(e.omega_body) && std::isfinite(e.attitude.phi) &&
                             std::isfinite(e.attitude.theta) && std::isfinite(e.attitude.psi);
  if (!finite_values || (have_estimate_ && e.t < last_estimate_.t)) {
    if (mode_ == ControlMode::kTrimHold || mode_ == ControlMode::kTracking) {
      enter_failsafe(ControlError::kBadEstimate, "estimate not finite or going back in time");
    }
    return false;
  }
  if (now - e.t > config_.estimate_timeout + 1e-9) {
    if (mode_ == ControlMode::kTrimHold || mode_ == ControlMode::kTracking) {
      enter_failsafe(ControlError::kStaleEstimate, "estimate older than its timeout");
    }
    return false;
  }
  last_estimate_ = e;
  have_estimate_ = true;
  out_.load_factor = e.load_factor;
  return true;
}

ControlStatus TrackingController::set_plan(std::span<const smoother::GoalSample> samples,
                                           std::span<const smoother::PlannedPrimitive> primitives) {
  ControlStatus s;
  if (samples.size() < 2 || samples.size() > samples_.size() || primitives.empty() ||
      primitives.size() > primitives_.size()) {
    fail(s, ControlError::kBadPlan, "plan of %zu samples and %zu primitives (capacity %zu, %zu)",
         samples.size(), primitives.size(), samples_.size(), primitives_.size());
    return s;
  }
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const smoother::GoalSample& g = samples[i];
    if (!finite(g.r_ned) || !finite(g.v_ned) || !finite(g.v_body) || !finite(g.omega_body) ||
        !std::isfinite(g.t) || g.primitive < 0 ||
        static_cast<std::size_t>(g.primitive) >= primitives.size()) {
      fail(s, ControlError::kBadPlan, "goal sample %zu: not finite or unknown primitive", i);
      return s;
    }
  }
  for (std::size_t i = 0; i < primitives.size(); ++i) {
    const smoother::PlannedPrimitive& p = primitives[i];
    PrimitiveGains pg;
    pg.start_time = p.start_time;
    pg.duration = p.duration;
    if (p.kind == smoother::PrimitiveKind::kTrim) {
      pg.arrival = pg.departure = gain_index(p.id);
    } else {
      const library::Maneuver* m = library_->find_maneuver(p.id);
      if (m == nullptr) {
        fail(s, ControlError::kBadPlan, "primitive %zu: maneuver %u not in the library", i, p.id);
        return s;
      }
      pg.arrival = gain_index(m->to_trim);
      pg.departure = gain_index(m->from_trim);
      if (pg.departure < 0) pg.departure = pg.arrival;
    }
    if (pg.arrival < 0) {
      const std::uint32_t trim =
          p.kind == smoother::PrimitiveKind::kTrim ? p.id : library_->find_maneuver(p.id)->to_trim;
      const library::Trim* t = library_->find_trim(trim);
      fail(s, ControlError::kNoGain, "primitive %zu: trim %u (%s) has no stabilising gain", i, trim,
           t != nullptr ? t->name.c_str() : "not in the library");
      return s;
    }
    primitives_[i] = pg;
  }
  std::copy(samples.begin(), samples.end(), samples_.begin());
  n_samples_ = samples.size();
  n_primitives_ = primitives.size();
  resync_ = true;
  out_.drift_integral.setZero();
  out_.chi_integral = 0.0;
  out_.compensator = {};
  out_.trajectory_complete = false;
  return s;
}

ControlStatus TrackingController::request_idle() {
  mode_ = ControlMode::kIdle;
  out_.status = {};
  return {};
}

ControlStatus TrackingController::request_manual(const vehicle::Controls<double>& controls) {
  ControlStatus s;
  const std::array<double, 4> u = as_array(controls);
  for (std::size_t i = 0; i < 4; ++i) {
    if (!std::isfinite(u[i]) || u[i] < params_->limits.min[i] || u[i] > params_->limits.max[i]) {
      fail(s, ControlError::kBadRequest, "manual control %zu = %g outside [%g, %g]", i, u[i],
           params_->limits.min[i], params_->limits.max[i]);
      return s;
    }
  }
  manual_ = controls;
  mode_ = ControlMode::kManual;
  out_.status = {};
  return s;
}

ControlStatus TrackingController::request_trim_hold(std::uint32_t trim_id) {
  ControlStatus s;
  if (!estimate_usable_) {
    fail(s, ControlError::kNoEstimate, "trim hold needs a valid estimate first");
    return s;
  }
  const library::Trim* t = trim_id == library::kNoId
                               ? nearest_level_trim(last_estimate_.v_ned.norm())
                               : library_->find_trim(trim_id);
  if (t == nullptr || gain_index(t->id) < 0) {
    fail(s, ControlError::kNoGain, "trim %u: not in the library or without a stabilising gain",
         trim_id);
    return s;
  }
  hold_trim_ = t;
  mode_ = ControlMode::kTrimHold;
  out_.trajectory_complete = false;
  out_.status = {};
  return s;
}

ControlStatus TrackingController::request_tracking() {
  ControlStatus s;
  if (!estimate_usable_) {
    fail(s, ControlError::kNoEstimate, "tracking needs a valid estimate first");
    return s;
  }
  if (!has_plan()) {
    fail(s, ControlError::kNoPlan, "tracking needs an accepted plan");
    return s;
  }
  mode_ = ControlMode::kTracking;
  resync_ = true;
  out_.trajectory_complete = false;
  out_.drift_integral.setZero();
  out_.chi_integral = 0.0;
  out_.compensator = {};
  out_.status = {};
  return s;
}

ControlStatus TrackingController::request_failsafe(std::uint32_t trim_id) {
  ControlStatus s;
  if (trim_id != library::kNoId) {
    const library::Trim* t = library_->find_trim(trim_id);
    if (t == nullptr || gain_index(t->id) < 0) {
      fail(s, ControlError::kNoGain, "trim %u: not in the library or without a stabilising gain",
           trim_id);
      return s;
    }
  }
  enter_failsafe(ControlError::kNone, "requested");
  if (trim_id != library::kNoId) hold_trim_ = library_->find_trim(trim_id);
  if (hold_trim_ == nullptr) {
    mode_ = ControlMode::kIdle;
    out_.status = {};
    fail(s, ControlError::kNoGain, "no level trim with a stabilising gain to hold");
    return s;
  }
  out_.trajectory_complete = false;
  return s;
}

ControlStatus TrackingController::request(const ModeRequest& r) {
  ControlStatus s;
  switch (r.mode) {
    case ControlMode::kIdle:
      s = request_idle();
      break;
    case ControlMode::kManual:
      s = request_manual(r.manual);
      break;
    case ControlMode::kTrimHold:
      s = request_trim_hold(r.trim_id);
      break;
    case ControlMode::kTracking:
      s = request_tracking();
      break;
    case ControlMode::kFailsafe:
      s = request_failsafe(r.trim_id);
      break;
    default:
      fail(s, ControlError::kBadRequest, "unknown mode %d", static_cast<int>(r.mode));
  }
  out_.mode = mode_;  // the echo of a request says the mode it left, not the last period's
  return s;
}

TrackingController::Goal TrackingController::trim_goal(const library::Trim& trim,
                                                       const VehicleEstimate& e) const {
  Goal g;
  g.attitude = trim.attitude;
  g.attitude.psi = e.attitude.psi;  // outputs are invariant about e3: fly it on today's heading
  g.v_body = trim.v_body;
  g.omega_body = trim.omega_body;
  g.v_ned = kinematics::dcm_from_euler321(g.attitude) * g.v_body;
  g.r_ned = e.r_ned;
  g.controls = trim.controls;
  g.load_factor = trim.load_factor;
  return g;
}

TrackingController::Goal TrackingController::plan_goal(const ClosestPoint& c) const {
  const smoother::GoalSample& a = samples_[c.index];
  const smoother::GoalSample& b = samples_[c.index + 1];
  const double w = c.nu;
  Goal g;
  g.r_ned = (1.0 - w) * a.r_ned + w * b.r_ned;
  g.v_ned = (1.0 - w) * a.v_ned + w * b.v_ned;
  g.v_body = (1.0 - w) * a.v_body + w * b.v_body;
  g.omega_body = (1.0 - w) * a.omega_body + w * b.omega_body;
  g.attitude.phi = a.attitude.phi + w * kinematics::wrap_angle(b.attitude.phi - a.attitude.phi);
  g.attitude.theta = a.attitude.theta + w * (b.attitude.theta - a.attitude.theta);
  g.attitude.psi = a.attitude.psi + w * kinematics::wrap_angle(b.attitude.psi - a.attitude.psi);
  g.controls = lerp(a.controls, b.controls, w);
  g.load_factor = (1.0 - w) * a.load_factor + w * b.load_factor;
  return g;
}

void TrackingController::regulate(const Goal& goal, const OutputGain& k, const VehicleEstimate& e) {
  const kinematics::Vec3<double> d = speed_direction(goal.v_body);
  const kinematics::Mat3<double> alpha = kinematics::dcm_from_euler321(e.attitude);
  const Vec3d v_body = alpha.transpose() * e.v_ned;
  out_.y = tracking_outputs(v_body, e.omega_body, e.attitude, d);
  out_.y_goal = tracking_outputs(goal.v_body, goal.omega_body, goal.attitude, d);
  out_.y_error = out_.y - out_.y_goal;
  out_.y_error(6) = kinematics::wrap_angle(out_.y_error(6));
  out_.controls_goal = goal.controls;
  out_.load_factor_goal = goal.load_factor;
  const Eigen::Matrix<double, kControls, 1> du = -k * out_.y_error;
  const vehicle::Controls<double>& c = out_.compensator;
  shape_command({goal.controls.a1 + du(0) + c.a1, goal.controls.b1 + du(1) + c.b1,
                 goal.controls.theta0_mr + du(2) + c.theta0_mr,
                 goal.controls.theta0_tr + du(3) + c.theta0_tr});
}

void TrackingController::compensate(const Goal& goal, const VehicleEstimate& e) {
  const kinematics::Mat3<double> alpha = kinematics::dcm_from_euler321(e.attitude);
  out_.r_ned_error = e.r_ned - goal.r_ned;
  out_.r_body_error = alpha.transpose() * out_.r_ned_error;
  const bool has_track = std::hypot(e.v_ned.x(), e.v_ned.y()) > kMinTrackSpeed &&
                         std::hypot(goal.v_ned.x(), goal.v_ned.y()) > kMinTrackSpeed;
  out_.chi_error =
      has_track ? kinematics::wrap_angle(track_of(e.v_ned) - track_of(goal.v_ned)) : 0.0;
  if (!config_.compensator || e.t + 1e-9 < next_outer_) return;
  next_outer_ = e.t + compensator_.period;
  const double period = compensator_.period;
  const double alpha33 = std::cos(e.attitude.theta) * std::cos(e.attitude.phi);
  // (67) along b1 (B1), b2 (A1), b3 (theta0_mr); (68) the track through theta0_tr.
  const double error[4] = {out_.r_body_error.x(), out_.r_body_error.y(), out_.r_body_error.z(),
                           alpha33 * out_.chi_error};
  const Vec3d v_error = alpha.transpose() * (e.v_ned - goal.v_ned);
  const double rate[4] = {v_error.x(), v_error.y(), v_error.z(), 0.0};
  const double kd[4] = {compensator_.kd[0], compensator_.kd[1], compensator_.kd[2], 0.0};
  double* integral[4] = {&out_.drift_integral.x(), &out_.drift_integral.y(),
                         &out_.drift_integral.z(), &out_.chi_integral};
  const double kp[4] = {compensator_.kp[0], compensator_.kp[1], compensator_.kp[2],
                        compensator_.kp_heading};
  const double ki[4] = {compensator_.ki[0], compensator_.ki[1], compensator_.ki[2],
                        compensator_.ki_heading};
  // Channel order of the corrections: B1, A1, theta0_mr, theta0_tr.
  double correction[4];
  for (int i = 0; i < 4; ++i) {
    const std::size_t si = static_cast<std::size_t>(i);
    const double integrated = *integral[i] + error[i] * period;
    const double wanted =
        -correction_sign_[si] * (kp[i] * error[i] + ki[i] * integrated + kd[i] * rate[i]);
    const double bound = compensator_.max_correction[si];
    // Anti-windup: the integrator moves only while the correction is inside its bound.
    if (std::abs(wanted) <= bound) *integral[i] = integrated;
    correction[i] = std::clamp(wanted, -bound, bound);
  }
  out_.compensator = {correction[1], correction[0], correction[2], correction[3]};
}

void TrackingController::shape_command(const vehicle::Controls<double>& wanted) {
  const std::array<double, 4> w = as_array(wanted);
  for (double v : w) {
    if (!std::isfinite(v)) {
      enter_failsafe(ControlError::kBadCommand, "the control law gave a non-finite command");
      return;
    }
  }
  std::array<double, 4> u = as_array(out_.controls);
  for (std::size_t i = 0; i < 4; ++i) {
    double v = w[i];
    if (have_command_) {
      const double step = config_.rate_limits[i] * config_.period;
      const double limited = std::clamp(v, u[i] - step, u[i] + step);
      out_.limited = out_.limited || limited != v;
      v = limited;
    }
    const double clamped = std::clamp(v, params_->limits.min[i], params_->limits.max[i]);
    out_.limited = out_.limited || clamped != v;
    u[i] = clamped;
  }
  out_.controls = as_controls(u);
  have_command_ = true;
}

void TrackingController::resync() {
  // A new plan or a new engagement: the closest segment over the whole plan (bounded by its
  // size), then the walk as usual.
  double best = INFINITY;
  for (std::size_t i = 0; i + 1 < n_samples_; ++i) {
    const ClosestPoint c =
        closest_point(std::span(samples_.data(), n_samples_), last_estimate_.r_ned, i, 0);
    if (c.distance < best) {
      best = c.distance;
      cursor_ = i;
    }
  }
  resync_ = false;
  next_outer_ = last_estimate_.t;
}

const ControlOutput& TrackingController::update(const VehicleEstimate& estimate, double now) {
  out_.limited = false;
  const bool usable = estimate_usable(estimate, now) && now >= last_time_;
  estimate_usable_ = usable;
  last_time_ = std::max(last_time_, now);
  const VehicleEstimate& e = last_estimate_;
  switch (mode_) {
    case ControlMode::kIdle:
      if (!have_command_ && have_estimate_) {
        const library::Trim* t = nearest_level_trim(e.v_ned.norm());
        if (t != nullptr) out_.controls = t->controls;
      }
      break;
    case ControlMode::kManual:
      shape_command(manual_);
      break;
    case ControlMode::kFailsafe:
    case ControlMode::kTrimHold: {
      if (hold_trim_ == nullptr) break;
      out_.gain_trim_id = hold_trim_->id;
      if (!usable) {
        shape_command(hold_trim_->controls);  // no feedback on a bad estimate: the trim's controls
        break;
      }
      regulate(trim_goal(*hold_trim_, e),
               gains_[static_cast<std::size_t>(gain_index(hold_trim_->id))], e);
      break;
    }
    case ControlMode::kTracking: {
      if (!usable) break;  // estimate_usable() has entered the failsafe
      if (resync_) resync();
      const std::span<const smoother::GoalSample> plan(samples_.data(), n_samples_);
      const ClosestPoint c = closest_point(plan, e.r_ned, cursor_, config_.closest_point_steps);
      cursor_ = c.index;
      out_.closest_index = c.index;
      out_.nu = c.nu;
      out_.goal_t = (1.0 - c.nu) * plan[c.index].t + c.nu * plan[c.index + 1].t;
      const int prim = plan[c.nu < 1.0 ? c.index : c.index + 1].primitive;
      out_.primitive_index = prim;
      const PrimitiveGains& pg = primitives_[static_cast<std::size_t>(prim)];
      if (c.at_end) {
        // End of the plan: hold the arrival trim.
        out_.trajectory_complete = true;
        const std::uint32_t id = gain_trims_[static_cast<std::size_t>(pg.arrival)];
        hold_trim_ = library_->find_trim(id);
        mode_ = ControlMode::kTrimHold;
        out_.compensator = {};
        regulate(trim_goal(*hold_trim_, e), gains_[static_cast<std::size_t>(pg.arrival)], e);
        break;
      }
      const Goal goal = plan_goal(c);
      OutputGain k = gains_[static_cast<std::size_t>(pg.arrival)];
      if (config_.scheduling == GainScheduling::kInterpolated && pg.departure != pg.arrival &&
          pg.duration > 0.0) {
        const double s = std::clamp((out_.goal_t - pg.start_time) / pg.duration, 0.0, 1.0);
        k = (1.0 - s) * gains_[static_cast<std::size_t>(pg.departure)] + s * k;
      }
      out_.gain_trim_id = gain_trims_[static_cast<std::size_t>(pg.arrival)];
      compensate(goal, e);
      if (out_.r_ned_error.norm() > config_.max_position_error ||
          std::abs(kinematics::wrap_angle(e.attitude.phi - goal.attitude.phi)) >
              config_.max_attitude_error ||
          std::abs(e.attitude.theta - goal.attitude.theta) > config_.max_attitude_error) {
        enter_failsafe(ControlError::kTrackingError, "tracking error beyond its bounds");
        regulate(trim_goal(*hold_trim_, e),
                 gains_[static_cast<std::size_t>(gain_index(hold_trim_->id))], e);
        break;
      }
      regulate(goal, k, e);
      break;
    }
  }
  out_.mode = mode_;
  return out_;
}

}  // namespace helix::control
