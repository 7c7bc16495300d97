// Main rotor loads (eq 7 for the rotor): actuator disc + blade element, uniform inflow,
// quasi-steady first-harmonic flapping with body-rate terms, centre-spring equivalent
// (Padfield, Helicopter Flight Dynamics, 3.2). Worked in hub axes, so hover is not singular.
#pragma once

#include <cmath>

#include "kinematics/types.hpp"
#include "vehicle/inflow.hpp"
#include "vehicle/rotor_harmonics.hpp"
#include "vehicle/scalar.hpp"
#include "vehicle/vehicle_params.hpp"

namespace helix::vehicle {

template <class T>
struct MainRotorLoads {
  kinematics::Vec3<T> force_body;   // N, at the hub
  kinematics::Vec3<T> moment_body;  // N m, about the CG
  T thrust{};                       // N, along -z hub
  T ct{};                           // thrust coefficient
  T lambda0{};                      // uniform induced inflow ratio, positive down
  T mu_x{}, mu_y{}, mu_z{};         // hub-axis velocity ratios (mu_z positive down the shaft)
  T beta0{}, beta1c{}, beta1s{};    // rad: coning, longitudinal (fwd +), lateral (left +) tilt
  T torque{};                       // N m, aerodynamic torque on the rotor
  T power{};                        // W
};

// v_body, omega_body: air-relative velocity of the CG and angular velocity, body axes.
// a1, b1: lateral and longitudinal cyclic, theta = theta0 + r thtw - a1 cos psi - b1 sin psi.
template <class T>
MainRotorLoads<T> main_rotor_loads(const MainRotorParams& p, const T& density,
                                   const kinematics::Vec3<T>& v_body,
                                   const kinematics::Vec3<T>& omega_body, const T& a1, const T& b1,
                                   const T& theta0) {
  using std::cos;
  using std::sin;
  const double cs = std::cos(p.shaft_tilt);
  const double ss = std::sin(p.shaft_tilt);
  const kinematics::Vec3<T> r_hub = p.hub_body.template cast<T>();
  const kinematics::Vec3<T> v_hub = v_body + omega_body.cross(r_hub);
  // Body -> hub: x_h = (c, 0, s), y_h = y, z_h = (-s, 0, c) (shaft tilted forward).
  const T vx = T(cs) * v_hub.x() + T(ss) * v_hub.z();
  const T& vy = v_hub.y();
  const T vz = T(-ss) * v_hub.x() + T(cs) * v_hub.z();
  const T wx = T(cs) * omega_body.x() + T(ss) * omega_body.z();
  const T& wy = omega_body.y();
  const T wz = T(-ss) * omega_body.x() + T(cs) * omega_body.z();

  // The rotor turns at Omega about -z_hub relative to the airframe: a body rate wz about z_hub
  // changes its speed relative to the air to Omega - wz (yaw damping from the rotor torque).
  const T omega_air = T(p.omega) - wz;
  const T omega_r = omega_air * p.radius;
  MainRotorLoads<T> out;
  out.mu_x = vx / omega_r;
  out.mu_y = vy / omega_r;
  out.mu_z = vz / omega_r;
  const T pb = wx / omega_air;
  const T qb = wy / omega_air;
  const T thtw(p.twist);
  const T th1c = -a1;
  const T th1s = -b1;
  const T lb2(p.flap_frequency_sq());
  const T gamma = density * (p.lock_number(1.0));
  const double sigma = p.solidity();

  T m[3][3];
  T rhs0[3];
  T rhsl[3];
  harmonics::flap_equations(out.mu_x, out.mu_y, out.mu_z, pb, qb, theta0, thtw, th1c, th1s, lb2,
                            gamma, m, rhs0, rhsl);
  // M[0][1] = M[0][2] = 0: coning first, then the 2x2 tilt system.
  const T det = m[1][1] * m[2][2] - m[1][2] * m[2][1];
  auto solve = [&](const T(&r)[3], T(&b)[3]) {
    b[0] = r[0] / m[0][0];
    const T r1 = r[1] - m[1][0] * b[0];
    const T r2 = r[2] - m[2][0] * b[0];
    b[1] = (r1 * m[2][2] - m[1][2] * r2) / det;
    b[2] = (m[1][1] * r2 - m[2][1] * r1) / det;
  };
  T bc[3];
  T bl[3];
  solve(rhs0, bc);
  solve(rhsl, bl);

  const T ct_scale(0.5 * sigma * p.lift_slope);
  T ct0;
  T ct1;
  const T zero(0.0);
  const T one(1.0);
  harmonics::thrust(out.mu_x, out.mu_y, out.mu_z, pb, qb, theta0, thtw, th1c, th1s, zero, bc[0],
                    bc[1], bc[2], ct0);
  harmonics::thrust(out.mu_x, out.mu_y, out.mu_z, pb, qb, theta0, thtw, th1c, th1s, one,
                    T(bc[0] + bl[0]), T(bc[1] + bl[1]), T(bc[2] + bl[2]), ct1);
  ct0 *= ct_scale;
  ct1 = ct1 * ct_scale - ct0;

  const InflowProblem<T> inflow{out.mu_x * out.mu_x + out.mu_y * out.mu_y, out.mu_z, ct0, ct1};
  out.lambda0 = solve_inflow(inflow);
  out.ct = ct0 + ct1 * out.lambda0;
  out.beta0 = bc[0] + bl[0] * out.lambda0;
  out.beta1c = bc[1] + bl[1] * out.lambda0;
  out.beta1s = bc[2] + bl[2] * out.lambda0;

  const T delta = T(p.delta0) + T(p.delta2) * out.ct * out.ct;
  T cx;
  T cy;
  T cq;
  harmonics::inplane_and_torque(out.mu_x, out.mu_y, out.mu_z, pb, qb, theta0, thtw, th1c, th1s,
                                out.lambda0, out.beta0, out.beta1c, out.beta1s, T(p.lift_slope),
                                delta, cx, cy, cq);
  const T norm = density * (omega_r * omega_r) * p.disc_area();
  const T fx = norm * (0.5 * sigma) * cx;
  const T fy = norm * (0.5 * sigma) * cy;
  const T fz = -norm * out.ct;
  out.thrust = norm * out.ct;
  out.torque = norm * (0.5 * sigma * p.radius) * cq;
  out.power = out.torque * p.omega;  // shaft power at the shaft speed relative to the airframe
  const double k_half = 0.5 * p.blades * p.effective_spring();
  const T mx_h = -k_half * out.beta1s;
  const T my_h = -k_half * out.beta1c;
  const T mz_h = out.torque;
  // Hub -> body (transpose of the rotation above).
  out.force_body = kinematics::Vec3<T>(T(cs) * fx - T(ss) * fz, fy, T(ss) * fx + T(cs) * fz);
  const kinematics::Vec3<T> m_hub(T(cs) * mx_h - T(ss) * mz_h, my_h, T(ss) * mx_h + T(cs) * mz_h);
  out.moment_body = m_hub + r_hub.cross(out.force_body);
  return out;
}

}  // namespace helix::vehicle
