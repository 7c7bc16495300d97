// Goal-trajectory sampling: (12), (19), (20c) for trims, maneuver histories (27)-(29) in place,
// the cosine blend (70)-(71).
#include "smoother/sampler.hpp"

#include <algorithm>
#include <cmath>

#include "kinematics/angle.hpp"
#include "kinematics/rotation.hpp"

namespace helix::smoother {
namespace {

using kinematics::rotation_about_down;
using kinematics::wrap_angle;

template <class T>
T lerp(const T& a, const T& b, double w) {
  return a + (b - a) * w;
}

vehicle::Controls<double> lerp_controls(const vehicle::Controls<double>& a,
                                        const vehicle::Controls<double>& b, double w) {
  return {lerp(a.a1, b.a1, w), lerp(a.b1, b.b1, w), lerp(a.theta0_mr, b.theta0_mr, w),
          lerp(a.theta0_tr, b.theta0_tr, w)};
}

GoalSample trim_state(const PlannedPrimitive& p, double tau) {
  const library::Trim& trim = *p.trim;
  GoalSample s;
  const double turned = trim.turn_rate() * tau;
  const library::Mat3d r_chi = rotation_about_down(p.chi_entry + turned);
  s.r_ned = p.r_ned_entry + rotation_about_down(p.chi_entry) *
                                kinematics::rotation_integral_about_down(turned) * trim.v_ned() *
                                tau;
  s.v_ned = r_chi * trim.v_ned();
  s.v_body = trim.v_body;
  s.omega_body = trim.omega_body;
  s.attitude = {wrap_angle(trim.attitude.psi + p.chi_entry + turned), trim.attitude.theta,
                trim.attitude.phi};
  s.controls = trim.controls;
  s.load_factor = trim.load_factor;
  return s;
}

// The maneuver state at tau; `cursor` is the sample index to start the search from.
GoalSample maneuver_state(const PlannedPrimitive& p, double tau, std::size_t* cursor) {
  const auto& samples = p.maneuver->samples;
  const library::Mat3d r_chi = rotation_about_down(p.chi_entry);
  GoalSample s;
  if (samples.size() < 2) {
    s.r_ned =
        p.r_ned_entry + r_chi * p.maneuver->delta_r_local * std::clamp(tau / p.duration, 0.0, 1.0);
    return s;
  }
  std::size_t k = std::min(*cursor, samples.size() - 2);
  if (samples[k].t > tau) k = 0;
  while (k + 2 < samples.size() && samples[k + 1].t <= tau) ++k;
  *cursor = k;
  const library::ManeuverSample& a = samples[k];
  const library::ManeuverSample& b = samples[k + 1];
  const double h = b.t - a.t;
  const double w = h > 0.0 ? std::clamp((tau - a.t) / h, 0.0, 1.0) : 0.0;
  // Cubic Hermite in position with the sampled velocities (fourth order).
  const library::Vec3d va = kinematics::dcm_from_euler321(a.attitude) * a.v_body;
  const library::Vec3d vb = kinematics::dcm_from_euler321(b.attitude) * b.v_body;
  const double w2 = w * w;
  const double w3 = w2 * w;
  const library::Vec3d r_local = (2 * w3 - 3 * w2 + 1) * a.r_local + (w3 - 2 * w2 + w) * h * va +
                                 (-2 * w3 + 3 * w2) * b.r_local + (w3 - w2) * h * vb;
  s.r_ned = p.r_ned_entry + r_chi * r_local;
  const double psi = a.attitude.psi + wrap_angle(b.attitude.psi - a.attitude.psi) * w;
  s.attitude = {wrap_angle(psi + p.chi_entry), lerp(a.attitude.theta, b.attitude.theta, w),
                lerp(a.attitude.phi, b.attitude.phi, w)};
  s.v_body = lerp(a.v_body, b.v_body, w);
  s.omega_body = lerp(a.omega_body, b.omega_body, w);
  s.v_ned = kinematics::dcm_from_euler321(s.attitude) * s.v_body;
  s.controls = lerp_controls(a.controls, b.controls, w);
  s.load_factor = lerp(a.load_factor, b.load_factor, w);
  return s;
}

GoalSample state_at(const PlannedPrimitive& p, double tau, std::size_t* cursor) {
  return p.kind == PrimitiveKind::kTrim ? trim_state(p, tau) : maneuver_state(p, tau, cursor);
}

// The cosine blend (70) between trims a -> b switching at t_switch, over `support` (71).
GoalSample cosine_state(const PlannedPrimitive& a, const PlannedPrimitive& b, double t_switch,
                        double support, double t) {
  const library::Trim& ta = *a.trim;
  const library::Trim& tb = *b.trim;
  const double t0 = t_switch - 0.5 * support;
  const double tau = std::clamp(t - t0, 0.0, support);
  const double zeta = tau / support;
  const double w = 0.5 * (1.0 - std::cos(kinematics::kPi * zeta));
  const double chi0 = a.chi_entry + ta.turn_rate() * (t0 - a.start_time);
  const double chi =
      chi0 + ta.turn_rate() * tau +
      (tb.turn_rate() - ta.turn_rate()) *
          (0.5 * tau - support / (2.0 * kinematics::kPi) * std::sin(kinematics::kPi * zeta));
  GoalSample s;
  s.v_ned = rotation_about_down(chi) * lerp(ta.v_ned(), tb.v_ned(), w);
  s.v_body = lerp(ta.v_body, tb.v_body, w);
  s.omega_body = lerp(ta.omega_body, tb.omega_body, w);
  s.attitude = {wrap_angle(chi + lerp(ta.attitude.psi, tb.attitude.psi, w)),
                lerp(ta.attitude.theta, tb.attitude.theta, w),
                lerp(ta.attitude.phi, tb.attitude.phi, w)};
  s.controls = lerp_controls(ta.controls, tb.controls, w);
  s.load_factor = lerp(ta.load_factor, tb.load_factor, w);
  return s;
}

}  // namespace

GoalSample sample_primitive(const PlannedPrimitive& primitive, double tau) {
  std::size_t cursor = 0;
  return state_at(primitive, tau, &cursor);
}

long sample_plan(std::span<const PlannedPrimitive> primitives, double period, double support,
                 std::span<GoalSample> out) {
  if (primitives.empty()) return 0;
  const PlannedPrimitive& last = primitives.back();
  const double end = last.start_time + last.duration;
  const double slots = std::floor(end / period + 1e-9);
  if (!(slots + 2.0 <= static_cast<double>(out.size()))) return -1;  // also inf and NaN (a
  // period of 5e-320 s made the cast to long undefined: found by fuzzing)
  const long grid = static_cast<long>(slots);
  const bool extra = end - grid * period > 1e-9;
  const long count = grid + 1 + (extra ? 1 : 0);
  if (count > static_cast<long>(out.size())) return -1;
  std::size_t p = 0;
  std::size_t cursor = 0;
  library::Vec3d offset = library::Vec3d::Zero();  // ∫ (v_blend - v_switch) dt
  library::Vec3d previous_difference = library::Vec3d::Zero();
  double previous_t = 0.0;
  for (long k = 0; k < count; ++k) {
    const double t = k <= grid ? k * period : end;
    while (p + 1 < primitives.size() && t >= primitives[p + 1].start_time) {
      ++p;
      cursor = 0;
    }
    const PlannedPrimitive& prim = primitives[p];
    GoalSample s = state_at(prim, std::min(t - prim.start_time, prim.duration), &cursor);
    if (support > 0.0) {
      const PlannedPrimitive* a = nullptr;
      const PlannedPrimitive* b = nullptr;
      if (p + 1 < primitives.size() && t > primitives[p + 1].start_time - 0.5 * support) {
        a = &prim;
        b = &primitives[p + 1];
      } else if (p > 0 && t < prim.start_time + 0.5 * support) {
        a = &primitives[p - 1];
        b = &prim;
      }
      library::Vec3d difference = library::Vec3d::Zero();
      if (a != nullptr) {
        const GoalSample blended = cosine_state(*a, *b, b->start_time, support, t);
        difference = blended.v_ned - s.v_ned;
        const library::Vec3d r_switch = s.r_ned;
        s = blended;
        s.r_ned = r_switch;
      }
      offset += 0.5 * (difference + previous_difference) * (t - previous_t);
      s.r_ned += offset;
      previous_difference = difference;
      previous_t = t;
    }
    s.t = t;
    s.primitive = static_cast<int>(p);
    out[k] = s;
  }
  return count;
}

}  // namespace helix::smoother
