// IDL <-> libcore/control (idl/control.idl): the state the controller flies on (the estimator's
// StateEstimate, or the simulator's truth VehicleState), mode requests, and the controller's
// output as the ActuatorCommand and the TrackingStatus it publishes.
#pragma once

#include <cstdint>
#include <string>

#include "control.h"
#include "control/tracking_controller.hpp"
#include "vehicle.h"

namespace helix::convert {

helix::ControlMode to_idl(control::ControlMode mode);
control::ControlMode from_idl(helix::ControlMode mode);

// t = the estimate's stamp; valid only when the estimator says VALID or DEGRADED (the contract:
// "control only on VALID or DEGRADED").
control::VehicleEstimate to_control(const helix::StateEstimate& e);
// The truth as a perfect estimate (valid), for tests and for flying without the estimator.
control::VehicleEstimate to_control(const helix::VehicleState& s);

// The mode, the trim (NO_ID = the controller's default) and the manual controls. Throws
// std::invalid_argument naming the field on a schema version mismatch or request_id NO_ID.
control::ModeRequest from_idl(const helix::ControlModeRequest& r);

// What the service adds to a ControlOutput on the topics.
struct ControlContext {
  std::string vehicle_id;
  double stamp = 0.0;                       // s, when the output was computed
  std::uint64_t sim_step = 0;               // the lock-step step answered; 0 free-running
  double estimate_stamp = 0.0;              // s, t of the state the output was computed from
  std::uint32_t mode_request_id = 0;        // last ControlModeRequest applied (NO_ID: none)
  std::uint32_t trajectory_request_id = 0;  // request_id of the plan tracked (NO_ID: none)
};

// Fill `out` (every field of the IDL; no allocation once the vehicle id's storage is sized).
void to_idl(const control::ControlOutput& o, const ControlContext& c, std::uint64_t sequence,
            helix::ActuatorCommand& out);
void to_idl(const control::ControlOutput& o, const ControlContext& c, helix::TrackingStatus& out);

helix::TrackingOutputs to_idl_outputs(const control::OutputVector& y);
control::OutputVector from_idl(const helix::TrackingOutputs& y);

}  // namespace helix::convert
