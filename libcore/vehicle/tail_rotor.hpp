// Tail rotor loads (eq 7): actuator disc + blade element, uniform Glauert inflow, quasi-steady
// coning with the delta3 pitch-flap coupling theta = theta0 + k3 beta0 (Padfield 3.2.2).
#pragma once

#include <cmath>

#include "kinematics/types.hpp"
#include "vehicle/inflow.hpp"
#include "vehicle/vehicle_params.hpp"

namespace helix::vehicle {

template <class T>
struct TailRotorLoads {
  kinematics::Vec3<T> force_body;
  kinematics::Vec3<T> moment_body;  // about the CG
  T thrust{};                       // N, along (0, cos cant, -sin cant)
  T ct{};
  T lambda0{};
  T beta0{};
  T torque{};  // N m
  T power{};   // W
};

template <class T>
TailRotorLoads<T> tail_rotor_loads(const TailRotorParams& p, double main_omega, const T& density,
                                   const kinematics::Vec3<T>& v_body,
                                   const kinematics::Vec3<T>& omega_body, const T& theta0) {
  const double omega = p.gearing * main_omega;
  const double omega_r = omega * p.radius;
  const kinematics::Vec3<T> r_tr = p.hub_body.template cast<T>();
  const kinematics::Vec3<T> v_tr = v_body + omega_body.cross(r_tr);
  const kinematics::Vec3<T> thrust_dir(T(0.0), T(std::cos(p.cant)), T(-std::sin(p.cant)));
  const T vn = -v_tr.dot(thrust_dir);  // along the disc axis z_T = -thrust_dir
  const T mu_z = vn / omega_r;
  const T mu2 = (v_tr.squaredNorm() - vn * vn) / (omega_r * omega_r);
  const double sigma = p.solidity();
  const double a = p.lift_slope;
  const double lb2 = 1.0 + p.flap_spring / (p.flap_inertia * omega * omega);
  const double r2 = p.radius * p.radius;
  const T gamma = density * (a * p.chord * r2 * r2 / p.flap_inertia);
  const T g = gamma / (8.0 * lb2);
  const T twist(p.twist);
  // beta0 = g [theta_eff (1 + mu^2) + twist (4/5 + 2/3 mu^2) + 4/3 (mu_z - lambda)],
  // theta_eff = theta0 + k3 beta0: affine in lambda, beta0 = b_c + b_l lambda.
  const T den = T(1.0) - g * p.k3 * (T(1.0) + mu2);
  const T b_c =
      g * (theta0 * (T(1.0) + mu2) + twist * (T(0.8) + mu2 * (2.0 / 3.0)) + mu_z * (4.0 / 3.0)) /
      den;
  const T b_l = -g * (4.0 / 3.0) / den;
  // CT = (a s / 2) [theta_eff (1/3 + mu^2/2) + twist (1 + mu^2)/4 + (mu_z - lambda)/2].
  const T k_th = T(1.0 / 3.0) + 0.5 * mu2;
  const T ct0 = (0.5 * a * sigma) *
                ((theta0 + p.k3 * b_c) * k_th + twist * (T(1.0) + mu2) * 0.25 + 0.5 * mu_z);
  const T ct1 = (0.5 * a * sigma) * (p.k3 * b_l * k_th - T(0.5));

  TailRotorLoads<T> out;
  out.lambda0 = solve_inflow(InflowProblem<T>{mu2, mu_z, ct0, ct1});
  out.ct = ct0 + ct1 * out.lambda0;
  out.beta0 = b_c + b_l * out.lambda0;
  const T norm = density * (omega_r * omega_r * p.disc_area());
  out.thrust = norm * out.ct;
  const T delta = T(p.delta0) + T(p.delta2) * out.ct * out.ct;
  const T cq = (out.lambda0 - mu_z) * out.ct + delta * (sigma / 8.0) * (T(1.0) + 3.0 * mu2);
  out.torque = norm * p.radius * cq;
  out.power = out.torque * omega;
  out.force_body = thrust_dir * out.thrust;
  out.moment_body = r_tr.cross(out.force_body);
  return out;
}

}  // namespace helix::vehicle
