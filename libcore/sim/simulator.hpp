// The helicopter in flight (paper §IV-B's virtual environment): the vehicle model integrated at
// the control period with zero-order-hold controls, behind actuators, in steady wind and Dryden
// turbulence, observed by sensors. Deterministic: same config, seed and commands -> same run.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "sim/actuators.hpp"
#include "sim/integrator.hpp"
#include "sim/sensors.hpp"
#include "sim/sim_config.hpp"
#include "sim/truth.hpp"
#include "sim/turbulence.hpp"
#include "vehicle/vehicle_params.hpp"

namespace helix::sim {

// Everything a step produced. ok() is false once the integration failed (diverged or left the
// model's domain); the truth is then frozen and `reason` says why, until the next reset().
struct StepOutput {
  enum class Status { kOk, kIntegrationFailed, kAttitudeSingular };
  std::uint64_t step = 0;
  double time = 0.0;
  Status status = Status::kOk;
  std::string reason;
  Truth truth;
  SensorFrame sensors;
  CommandStatus commands;
  bool ok() const { return status == Status::kOk; }
};

class Simulator {
 public:
  // Throws SimConfigError if the configuration is inconsistent with the vehicle (validate()).
  Simulator(const vehicle::VehicleParams& params, const SimConfig& config);
  // The integrator refers to the dynamics member: neither copyable nor movable (hold it by
  // std::unique_ptr to transfer it).
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  // Step 0 at `initial`: an AIR-RELATIVE state (as vehicle::trim returns it: v_body is the
  // velocity through the air); the inertial velocity is v_air + the wind in body axes. The
  // actuators sit at `controls`, their delay line full of it; noise streams restart from the seed.
  const StepOutput& reset(const vehicle::State<double>& initial,
                          const vehicle::Controls<double>& controls);

  // Applies `command` (rad; NaN / out of limits are held / clamped and reported) at step k,
  // integrates [t_k, t_k+1] and samples the sensors at t_k+1. One call = exactly one step.
  const StepOutput& step(const vehicle::Controls<double>& command);

  std::uint64_t step_index() const { return output_.step; }
  double time() const { return output_.time; }
  double step_period() const { return step_; }
  const StepOutput& output() const { return output_; }
  const SimConfig& config() const { return config_; }
  IntegratorStats integrator_stats() const { return integrator_->stats(); }
  // The sensors' current bias + random-walk errors (truth for an estimator's bias states).
  SensorErrors sensor_errors() const { return sensors_.errors(); }

 private:
  void update_truth();

  const vehicle::VehicleParams* params_;
  SimConfig config_;
  double step_;
  Dynamics dynamics_;
  std::unique_ptr<Integrator> integrator_;
  Actuators actuators_;
  DrydenTurbulence turbulence_;
  Sensors sensors_;
  StateVector x_{};
  StepInputs inputs_;
  bool first_step_ = true;
  StepOutput output_;
};

}  // namespace helix::sim
