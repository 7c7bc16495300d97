// The helicopter flight-dynamics model: rigid-body 6-DOF equations (1)-(7) with the pole at the
// CG (S = 0), gravity (4), Euler 3-2-1 kinematics (3, 26e), position (2) and the aerodynamic and
// propulsive loads of the main and tail rotors, fuselage, tailplane and fin. Templated on T.
#pragma once

#include <cmath>

#include "kinematics/euler.hpp"
#include "kinematics/types.hpp"
#include "vehicle/atmosphere.hpp"
#include "vehicle/empennage.hpp"
#include "vehicle/fuselage.hpp"
#include "vehicle/main_rotor.hpp"
#include "vehicle/tail_rotor.hpp"
#include "vehicle/vehicle_params.hpp"

namespace helix::vehicle {

// x = (v_body, omega_body, attitude, r_ned); velocities air-relative (no wind). The attitude is
// the Euler 3-2-1 parametrisation p of alpha = R_{E->B} (26e); state_vector.hpp packs x.
template <class T>
struct State {
  kinematics::Vec3<T> v_body = kinematics::Vec3<T>::Zero();      // u, v, w [m/s]
  kinematics::Vec3<T> omega_body = kinematics::Vec3<T>::Zero();  // p, q, r [rad/s]
  kinematics::Euler321<T> attitude;                              // psi, theta, phi [rad]
  kinematics::Vec3<T> r_ned = kinematics::Vec3<T>::Zero();       // m, altitude = -r_ned.z()

  kinematics::Mat3<T> alpha() const { return kinematics::dcm_from_euler321(attitude); }
  T altitude() const { return -r_ned.z(); }
};

// u = (A1 lateral cyclic, B1 longitudinal cyclic, theta0 main rotor, theta0 tail rotor) [rad].
// Blade pitch theta = theta0 + r thtw - A1 cos psi - B1 sin psi: B1 > 0 tilts the disc forward,
// A1 > 0 tilts it to starboard.
template <class T>
struct Controls {
  T a1 = T(0.0);
  T b1 = T(0.0);
  T theta0_mr = T(0.0);
  T theta0_tr = T(0.0);

  bool operator==(const Controls&) const = default;
};

// x_dot, member by member as State: attitude_dot holds (psi_dot, theta_dot, phi_dot) (26e).
template <class T>
struct Derivative {
  kinematics::Vec3<T> v_body_dot;
  kinematics::Vec3<T> omega_body_dot;
  kinematics::Euler321<T> attitude_dot;
  kinematics::Vec3<T> r_ned_dot;
};

struct Environment {
  double gravity = kStandardGravity;  // m/s^2
  double temperature_offset = 0.0;    // K, ISA + dT
};

template <class T>
struct Outputs {
  T load_factor{};      // |aerodynamic + propulsive force| / (m g)
  T power_required{};   // W at the engines: (main + tail rotor shaft power) / (1 - losses)
  T power_available{};  // W: all engines at max continuous power, sigma^x lapse
  T density{};          // kg/m^3
  T thrust_mr{}, thrust_tr{};
  T ct_mr{};
  T beta0{}, beta1c{}, beta1s{};  // rad: coning, longitudinal (fwd +), lateral (left +) disc tilt
  T lambda0_mr{}, lambda0_tr{};
  T advance_ratio{};  // |in-plane hub velocity| / (Omega R)
  T torque_mr{}, torque_tr{};
  T power_mr{}, power_tr{};   // W, rotor shaft powers
  T sideslip{}, incidence{};  // rad, fuselage
  T tailplane_incidence{}, fin_sideslip{};
  T downwash_tailplane{};                // m/s
  kinematics::Vec3<T> force_aero_body;   // N, sum of all aero + propulsive loads
  kinematics::Vec3<T> moment_aero_body;  // N m, about the CG
};

// Evaluates x_dot = f(x, u) and, if out != nullptr, the outputs. No allocation, no I/O.
template <class T>
Derivative<T> evaluate(const VehicleParams& p, const State<T>& x, const Controls<T>& u,
                       const Environment& env, Outputs<T>* out) {
  using kinematics::Vec3;
  const T altitude = x.altitude();
  const T rho = isa_density(altitude, env.temperature_offset);
  const MainRotorLoads<T> mr =
      main_rotor_loads(p.main_rotor, rho, x.v_body, x.omega_body, u.a1, u.b1, u.theta0_mr);
  const TailRotorLoads<T> tr =
      tail_rotor_loads(p.tail_rotor, p.main_rotor.omega, rho, x.v_body, x.omega_body, u.theta0_tr);
  const FuselageLoads<T> fus = fuselage_loads(p.fuselage, rho, x.v_body, x.omega_body);
  const T lambda_total = mr.lambda0 - mr.mu_z;
  const T immersion =
      wake_immersion(p.main_rotor, p.downwash, p.tailplane.position_body, mr.mu_x, lambda_total);
  const T w_down = p.downwash.wake_factor * immersion * mr.lambda0 * p.main_rotor.tip_speed();
  const SurfaceLoads<T> tp = tailplane_loads(p.tailplane, rho, x.v_body, x.omega_body, w_down);
  const SurfaceLoads<T> fn = fin_loads(p.fin, rho, x.v_body, x.omega_body);

  const Vec3<T> f_aero =
      mr.force_body + tr.force_body + fus.force_body + tp.force_body + fn.force_body;
  const Vec3<T> m_aero =
      mr.moment_body + tr.moment_body + fus.moment_body + tp.moment_body + fn.moment_body;

  using std::cos;
  using std::sin;
  const T c_theta = cos(x.attitude.theta);
  const T s_theta = sin(x.attitude.theta);
  const T c_phi = cos(x.attitude.phi);
  const T s_phi = sin(x.attitude.phi);
  const Vec3<T> g_body(-s_theta, s_phi * c_theta, c_phi * c_theta);  // alpha^T e3

  Derivative<T> d;
  // (1a) with l = m v: m (v_dot + omega x v) = m g alpha^T e3 + s_aero.
  d.v_body_dot = f_aero / p.mass + g_body * env.gravity - x.omega_body.cross(x.v_body);
  // (1b) with h = J omega at the CG: J omega_dot + omega x J omega = m_aero.
  const Vec3<T> h = p.inertia.template cast<T>() * x.omega_body;
  d.omega_body_dot = p.inertia_inv.template cast<T>() * (m_aero - x.omega_body.cross(h));
  const kinematics::Mat3<T> rates =
      kinematics::euler321_rates_from_body_rates(x.attitude.theta, x.attitude.phi);
  const Vec3<T> euler_dot = rates * x.omega_body;
  d.attitude_dot = kinematics::Euler321<T>{euler_dot(0), euler_dot(1), euler_dot(2)};
  // (2): r_dot = alpha v_body.
  d.r_ned_dot = x.alpha() * x.v_body;

  if (out != nullptr) {
    using std::pow;
    const double weight = p.mass * env.gravity;
    out->load_factor = safe_sqrt(f_aero.squaredNorm(), 1e-3) / weight;
    out->power_mr = mr.power;
    out->power_tr = tr.power;
    out->power_required = (mr.power + tr.power) / (1.0 - p.engines.transmission_loss);
    out->power_available = (p.engines.count * p.engines.max_continuous_power) *
                           pow(rho / kIsaSeaLevelDensity, p.engines.lapse_exponent);
    out->density = rho;
    out->thrust_mr = mr.thrust;
    out->thrust_tr = tr.thrust;
    out->ct_mr = mr.ct;
    out->beta0 = mr.beta0;
    out->beta1c = mr.beta1c;
    out->beta1s = mr.beta1s;
    out->lambda0_mr = mr.lambda0;
    out->lambda0_tr = tr.lambda0;
    out->advance_ratio = safe_sqrt(mr.mu_x * mr.mu_x + mr.mu_y * mr.mu_y, 1e-9);
    out->torque_mr = mr.torque;
    out->torque_tr = tr.torque;
    out->sideslip = fus.sideslip;
    out->incidence = fus.incidence;
    out->tailplane_incidence = tp.angle;
    out->fin_sideslip = fn.angle;
    out->downwash_tailplane = w_down;
    out->force_aero_body = f_aero;
    out->moment_aero_body = m_aero;
  }
  return d;
}

}  // namespace helix::vehicle
