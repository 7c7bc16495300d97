#include "sim/simulator.hpp"

#include <cmath>

#include "kinematics/euler.hpp"

namespace helix::sim {

namespace {
constexpr std::uint64_t kTurbulenceStream = 5;
// Euler 3-2-1 kinematics are singular at theta = +-90 deg: stop before.
constexpr double kMaxPitch = 1.5;
}  // namespace

Simulator::Simulator(const vehicle::VehicleParams& params, const SimConfig& config)
    : params_(&params),
      config_((validate(config), config)),
      step_(1.0 / config.control_rate_hz),
      dynamics_(params, config.environment),
      integrator_(make_integrator(config.integrator, dynamics_)),
      actuators_(config.actuators, params.limits, step_),
      turbulence_(config.turbulence, stream_seed(config.seed, kTurbulenceStream)),
      sensors_(config.sensors, step_, config.seed) {}

const StepOutput& Simulator::reset(const vehicle::State<double>& initial,
                                   const vehicle::Controls<double>& controls) {
  actuators_.reset(controls);
  turbulence_ = DrydenTurbulence(config_.turbulence, stream_seed(config_.seed, kTurbulenceStream));
  turbulence_.reset();
  sensors_.reset();
  const double airspeed = initial.v_body.norm();
  const double altitude = -initial.r_ned.z();
  turbulence_.step(step_, airspeed, altitude);
  inputs_ = StepInputs{controls, config_.wind_ned, turbulence_.gust(altitude)};
  vehicle::State<double> inertial = initial;
  inertial.v_body = initial.v_body + wind_body(initial, inputs_);
  x_ = pack(inertial);
  dynamics_.set_inputs(inputs_);
  integrator_->reset(0.0, x_);
  first_step_ = true;
  output_ = StepOutput{};
  update_truth();
  output_.sensors = sensors_.update(output_.truth);
  output_.commands = actuators_.status();
  return output_;
}

const StepOutput& Simulator::step(const vehicle::Controls<double>& command) {
  const std::uint64_t k = output_.step;
  StepInputs next = inputs_;
  next.controls = actuators_.step(command, k);
  output_.commands = actuators_.status();
  if (!output_.ok()) return output_;
  // Gust of [t_k, t_k+1] from the state at t_k (frozen over the step).
  next.gust_body = turbulence_.step(step_, output_.truth.airspeed, -output_.truth.state.r_ned.z());
  const bool changed = first_step_ || !(next == inputs_);
  inputs_ = next;
  dynamics_.set_inputs(inputs_);
  const double t_end = static_cast<double>(k + 1) * step_;
  StateVector x = x_;
  std::string error = integrator_->advance(t_end, changed, &x);
  first_step_ = false;
  StepOutput::Status status = StepOutput::Status::kIntegrationFailed;
  if (error.empty() && !(std::abs(x[vehicle::state_index::kTheta]) < kMaxPitch)) {
    status = StepOutput::Status::kAttitudeSingular;
    error = "pitch attitude beyond +-86 deg (Euler 3-2-1 singularity): run stopped";
  }
  if (!error.empty()) {
    output_.status = status;
    output_.reason = "step " + std::to_string(k) + ": " + error;
    return output_;
  }
  x_ = x;
  output_.step = k + 1;
  output_.time = t_end;
  update_truth();
  output_.sensors = sensors_.update(output_.truth);
  return output_;
}

void Simulator::update_truth() {
  Truth& t = output_.truth;
  t.step = output_.step;
  t.time = output_.time;
  t.state = unpack(x_);
  const kinematics::Mat3<double> alpha = t.state.alpha();
  const Vec3 w_body = wind_body(t.state, inputs_);
  t.velocity_ned = alpha * t.state.v_body;
  t.air_velocity_body = t.state.v_body - w_body;
  t.wind_ned = alpha * w_body;
  t.airspeed = t.air_velocity_body.norm();
  // Loads at t_k+1 under the inputs held over the step just ended (the left limit).
  const vehicle::Outputs<double> out = dynamics_.outputs(x_);
  t.specific_force_body = out.force_aero_body / params_->mass;
  t.load_factor = out.load_factor;
  t.actuators = actuators_.positions();
}

}  // namespace helix::sim
