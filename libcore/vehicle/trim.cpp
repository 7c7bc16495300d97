// Damped Newton trim of the model (eq 24): unknowns theta, phi, psi, A1, B1, theta0_mr, theta0_tr.
#include "vehicle/trim.hpp"

#include <ceres/jet.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "kinematics/euler.hpp"

namespace helix::vehicle {
namespace {

constexpr int kN = 7;
using Vec = Eigen::Matrix<double, kN, 1>;
using Jet = ceres::Jet<double, kN>;

// Hover heading is free: below this horizontal speed psi is fixed and the side-slip dropped.
constexpr double kHoverSpeed = 1e-3;

template <class T>
void build(const FlightCondition& fc, const Eigen::Matrix<T, kN, 1>& z, State<T>& x,
           Controls<T>& u) {
  const double vh = std::sqrt(std::max(fc.speed * fc.speed - fc.climb_rate * fc.climb_rate, 0.0));
  const kinematics::Euler321<T> e{z(2), z(0), z(1)};
  const kinematics::Mat3<T> alpha = kinematics::dcm_from_euler321(e);
  const kinematics::Vec3<T> v_ned(T(vh), T(0.0), T(-fc.climb_rate));
  const kinematics::Vec3<T> w_ned(T(0.0), T(0.0), T(fc.turn_rate));
  x.attitude.theta = z(0);
  x.attitude.phi = z(1);
  x.attitude.psi = z(2);
  x.v_body = alpha.transpose() * v_ned;
  x.omega_body = alpha.transpose() * w_ned;
  x.r_ned = kinematics::Vec3<T>(T(0.0), T(0.0), T(-fc.altitude));
  u.a1 = z(3);
  u.b1 = z(4);
  u.theta0_mr = z(5);
  u.theta0_tr = z(6);
}

template <class T>
Eigen::Matrix<T, kN, 1> residual(const VehicleParams& p, const FlightCondition& fc,
                                 const Environment& env, const Eigen::Matrix<T, kN, 1>& z,
                                 bool hover) {
  State<T> x;
  Controls<T> u;
  build(fc, z, x, u);
  const Derivative<T> d = evaluate(p, x, u, env, static_cast<Outputs<T>*>(nullptr));
  Eigen::Matrix<T, kN, 1> r;
  r.template head<3>() = d.v_body_dot;
  r.template segment<3>(3) = d.omega_body_dot;
  r(6) = hover ? T(z(2) - T(0.0)) : T(x.v_body.y() - T(fc.speed * std::sin(fc.sideslip)));
  return r;
}

Vec initial_guess(const VehicleParams& p, const FlightCondition& fc, const Environment& env) {
  const MainRotorParams& m = p.main_rotor;
  const double rho = isa_density(fc.altitude, env.temperature_offset);
  const double ct = p.mass * env.gravity / (rho * m.disc_area() * m.tip_speed() * m.tip_speed());
  const double lambda = std::sqrt(ct / 2.0);
  Vec z = Vec::Zero();
  z(5) = 6.0 * ct / (m.solidity() * m.lift_slope) + 1.5 * lambda - 0.75 * m.twist;
  z(6) = 0.1;
  return z;
}

void clamp_step(Vec& dz) {
  const double biggest = dz.cwiseAbs().maxCoeff();
  if (biggest > 0.2) dz *= 0.2 / biggest;
}

TrimResult solve(const VehicleParams& p, const FlightCondition& fc, const Environment& env, Vec z,
                 const TrimOptions& opt) {
  const double vh = std::sqrt(std::max(fc.speed * fc.speed - fc.climb_rate * fc.climb_rate, 0.0));
  const bool hover = vh < kHoverSpeed;
  TrimResult res;
  res.condition = fc;
  auto eval = [&](const Vec& zz) { return residual<double>(p, fc, env, zz, hover); };
  Vec r = eval(z);
  int it = 0;
  for (; it < opt.max_iterations && r.cwiseAbs().maxCoeff() > opt.tolerance; ++it) {
    Eigen::Matrix<Jet, kN, 1> zj;
    for (int i = 0; i < kN; ++i) zj(i) = Jet(z(i), i);
    const Eigen::Matrix<Jet, kN, 1> rj = residual<Jet>(p, fc, env, zj, hover);
    Eigen::Matrix<double, kN, kN> jac;
    for (int i = 0; i < kN; ++i) jac.row(i) = rj(i).v.transpose();
    Vec dz = jac.colPivHouseholderQr().solve(-r);
    if (!dz.allFinite()) break;
    clamp_step(dz);
    double step = 1.0;
    const double n0 = r.norm();
    Vec z_new = z + dz;
    Vec r_new = eval(z_new);
    for (int k = 0; k < 12 && !(r_new.allFinite() && r_new.norm() < (1.0 - 1e-4 * step) * n0);
         ++k) {
      step *= 0.5;
      z_new = z + step * dz;
      r_new = eval(z_new);
    }
    if (!r_new.allFinite()) break;
    z = z_new;
    r = r_new;
  }
  res.iterations = it;
  res.residual_norm = r.allFinite() ? r.cwiseAbs().maxCoeff() : INFINITY;
  res.status = res.residual_norm <= opt.tolerance ? TrimResult::Status::kConverged
                                                  : TrimResult::Status::kNotConverged;
  build(fc, z, res.state, res.controls);
  evaluate(p, res.state, res.controls, env, &res.outputs);
  if (!res.ok()) {
    std::ostringstream s;
    s << "trim did not converge at V = " << fc.speed << " m/s, climb " << fc.climb_rate
      << " m/s, turn " << fc.turn_rate << " rad/s: max residual " << res.residual_norm << " after "
      << it << " Newton iterations";
    res.reason = s.str();
  }
  const double u[4] = {res.controls.a1, res.controls.b1, res.controls.theta0_mr,
                       res.controls.theta0_tr};
  const char* names[4] = {"A1", "B1", "theta0_mr", "theta0_tr"};
  for (int i = 0; i < 4; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    if (u[i] < p.limits.min[k] || u[i] > p.limits.max[k]) {
      std::ostringstream s;
      s << names[i] << " = " << u[i] << " rad outside [" << p.limits.min[k] << ", "
        << p.limits.max[k] << "]";
      res.limit_notes.push_back(s.str());
    }
  }
  if (res.outputs.power_required > res.outputs.power_available) {
    std::ostringstream s;
    s << "power required " << res.outputs.power_required / 1000.0 << " kW exceeds available "
      << res.outputs.power_available / 1000.0 << " kW (max continuous)";
    res.limit_notes.push_back(s.str());
  }
  return res;
}

Vec unknowns_of(const TrimResult& t) {
  Vec z;
  z << t.state.attitude.theta, t.state.attitude.phi, t.state.attitude.psi, t.controls.a1,
      t.controls.b1, t.controls.theta0_mr, t.controls.theta0_tr;
  return z;
}

}  // namespace

TrimResult trim(const VehicleParams& params, const FlightCondition& condition,
                const Environment& env, const TrimResult* warm_start, const TrimOptions& options) {
  if (!(condition.speed >= 0.0) || std::abs(condition.climb_rate) > condition.speed + 1e-12) {
    TrimResult bad;
    bad.condition = condition;
    bad.status = TrimResult::Status::kInvalidCondition;
    bad.reason = "flight condition needs speed >= |climb rate| (speed is |v|)";
    bad.residual_norm = INFINITY;
    return bad;
  }
  const Vec z0 =
      warm_start != nullptr ? unknowns_of(*warm_start) : initial_guess(params, condition, env);
  TrimResult res = solve(params, condition, env, z0, options);
  if (res.ok() || warm_start != nullptr) return res;
  // Continuation from hover in speed, climb and turn rate scaled along.
  const int steps = std::max(2, static_cast<int>(std::ceil(condition.speed / 5.0)));
  Vec z = initial_guess(params, condition, env);
  TrimResult last;
  for (int k = 1; k <= steps; ++k) {
    const double s = static_cast<double>(k) / steps;
    FlightCondition fc = condition;
    fc.speed = condition.speed * s;
    fc.climb_rate = condition.climb_rate * s;
    fc.turn_rate = condition.turn_rate * s;
    last = solve(params, fc, env, z, options);
    if (!last.ok()) return res;
    z = unknowns_of(last);
  }
  return last;
}

std::vector<TrimResult> trim_sweep(const VehicleParams& params, const FlightCondition& base,
                                   double from, double to, double step, const Environment& env) {
  std::vector<TrimResult> out;
  if (!(step > 0.0)) return out;
  TrimResult prev;
  bool have_prev = false;
  const int n = static_cast<int>(std::floor((to - from) / step + 1e-9)) + 1;
  for (int i = 0; i < n; ++i) {
    FlightCondition fc = base;
    fc.speed = from + i * step;
    TrimResult r = trim(params, fc, env, have_prev ? &prev : nullptr);
    if (!r.ok() && have_prev) r = trim(params, fc, env, nullptr);
    have_prev = r.ok();
    if (have_prev) prev = r;
    out.push_back(r);
  }
  return out;
}

}  // namespace helix::vehicle
