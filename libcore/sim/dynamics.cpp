#include "sim/dynamics.hpp"

#include <cmath>

#include "kinematics/euler.hpp"

namespace helix::sim {

bool StepInputs::operator==(const StepInputs& other) const {
  return controls.a1 == other.controls.a1 && controls.b1 == other.controls.b1 &&
         controls.theta0_mr == other.controls.theta0_mr &&
         controls.theta0_tr == other.controls.theta0_tr && wind_ned == other.wind_ned &&
         gust_body == other.gust_body;
}

StateVector pack(const vehicle::State<double>& s) {
  return {s.v_body.x(),
          s.v_body.y(),
          s.v_body.z(),
          s.omega_body.x(),
          s.omega_body.y(),
          s.omega_body.z(),
          s.phi,
          s.theta,
          s.psi,
          s.r_ned.x(),
          s.r_ned.y(),
          s.r_ned.z()};
}

vehicle::State<double> unpack(const StateVector& x) {
  vehicle::State<double> s;
  s.v_body = Vec3(x[0], x[1], x[2]);
  s.omega_body = Vec3(x[3], x[4], x[5]);
  s.phi = x[6];
  s.theta = x[7];
  s.psi = x[8];
  s.r_ned = Vec3(x[9], x[10], x[11]);
  return s;
}

Vec3 wind_body(const vehicle::State<double>& s, const StepInputs& inputs) {
  const kinematics::Mat3<double> alpha =
      kinematics::dcm_from_euler321(kinematics::Euler321<double>{s.psi, s.theta, s.phi});
  return alpha.transpose() * inputs.wind_ned + inputs.gust_body;
}

vehicle::State<double> air_relative(const vehicle::State<double>& inertial,
                                    const StepInputs& inputs) {
  vehicle::State<double> air = inertial;
  air.v_body = inertial.v_body - wind_body(inertial, inputs);
  return air;
}

Vec3 specific_force_body(const kinematics::Mat3<double>& alpha, const Vec3& accel_ned,
                         double gravity) {
  return alpha.transpose() * (accel_ned - Vec3(0.0, 0.0, gravity));
}

bool Dynamics::operator()(const double* x, double* x_dot) const {
  StateVector state;
  for (int i = 0; i < kStateSize; ++i) state[i] = x[i];
  const vehicle::State<double> inertial = unpack(state);
  const Vec3 w_body = wind_body(inertial, inputs_);
  vehicle::State<double> air = inertial;
  air.v_body = inertial.v_body - w_body;
  const vehicle::Derivative<double> d =
      vehicle::evaluate<double>(*params_, air, inputs_.controls, environment_, nullptr);
  const Vec3 v_dot = d.v_body_dot - inertial.omega_body.cross(w_body);
  const kinematics::Mat3<double> alpha = kinematics::dcm_from_euler321(
      kinematics::Euler321<double>{inertial.psi, inertial.theta, inertial.phi});
  const Vec3 r_dot = d.r_ned_dot + alpha * w_body;
  const double out[kStateSize] = {v_dot.x(),
                                  v_dot.y(),
                                  v_dot.z(),
                                  d.omega_body_dot.x(),
                                  d.omega_body_dot.y(),
                                  d.omega_body_dot.z(),
                                  d.phi_dot,
                                  d.theta_dot,
                                  d.psi_dot,
                                  r_dot.x(),
                                  r_dot.y(),
                                  r_dot.z()};
  bool finite = true;
  for (int i = 0; i < kStateSize; ++i) {
    x_dot[i] = out[i];
    finite = finite && std::isfinite(out[i]);
  }
  return finite;
}

vehicle::Outputs<double> Dynamics::outputs(const StateVector& x) const {
  vehicle::Outputs<double> out{};
  const vehicle::State<double> air = air_relative(unpack(x), inputs_);
  vehicle::evaluate(*params_, air, inputs_.controls, environment_, &out);
  return out;
}

}  // namespace helix::sim
