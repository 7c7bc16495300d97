// The names the tools print for the contract's enums (idl/control.idl ControlMode,
// idl/health.idl HealthState): the enumerator without its prefix, as in the IDL. One place, so
// `helix control`, `helix dds monitor` and helix-view say the same.
#pragma once

#include "control.h"
#include "health.h"

namespace helix::convert {

constexpr const char* control_mode_name(helix::ControlMode mode) {
  switch (mode) {
    case helix::CONTROL_MODE_IDLE:
      return "IDLE";
    case helix::CONTROL_MODE_MANUAL:
      return "MANUAL";
    case helix::CONTROL_MODE_TRIM_HOLD:
      return "TRIM_HOLD";
    case helix::CONTROL_MODE_TRACKING:
      return "TRACKING";
    case helix::CONTROL_MODE_FAILSAFE:
      return "FAILSAFE";
  }
  return "?";
}

constexpr const char* health_state_name(helix::HealthState state) {
  switch (state) {
    case helix::HEALTH_STATE_STARTING:
      return "STARTING";
    case helix::HEALTH_STATE_OK:
      return "OK";
    case helix::HEALTH_STATE_DEGRADED:
      return "DEGRADED";
    case helix::HEALTH_STATE_ERROR:
      return "ERROR";
    case helix::HEALTH_STATE_STOPPING:
      return "STOPPING";
  }
  return "?";
}

}  // namespace helix::convert
