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
  StateVector x;
  vehicle::pack_state(s, x.data());
  return x;
}

vehicle::State<double> unpack(const StateVector& x) { return vehicle::unpack_state(x.data()); }

Vec3 wind_body(const vehicle::State<double>& s, const StepInputs& inputs) {
  return s.alpha().transpose() * inputs.wind_ned + inputs.gust_body;
}

vehicle::State<double> air_relative(const vehicle::State<double>& inertial,
                                    const StepInputs& inputs) {
  vehicle::State<double> air = inertial;
  air.v_body = inertial.v_body - wind_body(inertial, inputs);
  return air;
}

bool Dynamics::operator()(const double* x, double* x_dot) const {
  const vehicle::State<double> inertial = vehicle::unpack_state(x);
  const Vec3 w_body = wind_body(inertial, inputs_);
  vehicle::State<double> air = inertial;
  air.v_body = inertial.v_body - w_body;
  const vehicle::Derivative<double> d =
      vehicle::evaluate<double>(*params_, air, inputs_.controls, environment_, nullptr);
  const Vec3 v_dot = d.v_body_dot - inertial.omega_body.cross(w_body);
  const Vec3 r_dot = d.r_ned_dot + inertial.alpha() * w_body;
  vehicle::pack_state(v_dot, d.omega_body_dot, d.attitude_dot, r_dot, x_dot);
  bool finite = true;
  for (int i = 0; i < kStateSize; ++i) finite = finite && std::isfinite(x_dot[i]);
  return finite;
}

vehicle::Outputs<double> Dynamics::outputs(const StateVector& x) const {
  vehicle::Outputs<double> out{};
  const vehicle::State<double> air = air_relative(unpack(x), inputs_);
  vehicle::evaluate(*params_, air, inputs_.controls, environment_, &out);
  return out;
}

}  // namespace helix::sim
