// The integrated ODE: the vehicle model (eqs 1-7) flown in moving air. The state carries the
// INERTIAL velocity in body axes; the model is evaluated with the air-relative velocity
// v_air = v - w_body (w_body = alpha^T w_ned + gust_body) and (1a), (2) are corrected exactly.
#pragma once

#include <Eigen/Geometry>
#include <array>

#include "kinematics/types.hpp"
#include "vehicle/model.hpp"
#include "vehicle/state_vector.hpp"
#include "vehicle/vehicle_params.hpp"

namespace helix::sim {

using Vec3 = kinematics::Vec3<double>;

// x = (u, v, w inertial in B; p, q, r; phi, theta, psi; north, east, down): vehicle's packing.
using vehicle::kStateSize;
using StateVector = std::array<double, kStateSize>;

// Inputs held constant (zero-order hold) over one control step.
struct StepInputs {
  vehicle::Controls<double> controls;  // blade pitches seen by the rotors [rad]
  Vec3 wind_ned = Vec3::Zero();        // steady wind, NED [m/s]
  Vec3 gust_body = Vec3::Zero();       // turbulence, body axes [m/s]

  bool operator==(const StepInputs& other) const;
};

StateVector pack(const vehicle::State<double>& state);
vehicle::State<double> unpack(const StateVector& x);

// Wind in body axes at attitude of `state`: alpha^T wind_ned + gust_body.
Vec3 wind_body(const vehicle::State<double>& state, const StepInputs& inputs);

// The air-relative state (the model's own state) of an inertial one.
vehicle::State<double> air_relative(const vehicle::State<double>& inertial,
                                    const StepInputs& inputs);

// x_dot = f(x, inputs). With w_body the wind in body axes, (1a) m (v_dot + omega x v) = s and the
// model's air-relative form give v_dot = model.v_dot(v_air) - omega x w_body, and (2) gives
// r_dot = alpha v = model.r_dot(v_air) + alpha w_body; omega_dot and the Euler rates are
// unchanged (no rotational turbulence). Zero wind reduces this to the model exactly.
class Dynamics {
 public:
  Dynamics(const vehicle::VehicleParams& params, const vehicle::Environment& environment)
      : params_(&params), environment_(environment) {}

  void set_inputs(const StepInputs& inputs) { inputs_ = inputs; }
  const StepInputs& inputs() const { return inputs_; }
  const vehicle::VehicleParams& params() const { return *params_; }
  const vehicle::Environment& environment() const { return environment_; }

  // Writes f(x) to x_dot (both kStateSize long); returns false if x_dot is not finite.
  bool operator()(const double* x, double* x_dot) const;

  // Model outputs (loads, load factor) at x under the current inputs.
  vehicle::Outputs<double> outputs(const StateVector& x) const;

 private:
  const vehicle::VehicleParams* params_;
  vehicle::Environment environment_;
  StepInputs inputs_;
};

}  // namespace helix::sim
