// Names of the plan's enumerations, for reports and the CLI; the status constructors.
#include "smoother/plan.hpp"

#include <cstdio>

namespace helix::smoother {

const char* to_string(Action action) {
  switch (action) {
    case Action::kStart:
      return "start";
    case Action::kEnd:
      return "end";
    case Action::kStraight:
      return "straight";
    case Action::kTurn:
      return "turn";
    case Action::kSpiral:
      return "spiral";
    case Action::kInstant:
      return "instant";
  }
  return "?";
}

const char* to_string(Why why) {
  switch (why) {
    case Why::kNone:
      return "";
    case Why::kMinimumTime:
      return "smallest transition time among the candidates that fit (44)";
    case Why::kMinimumDeviation:
      return "smallest xi^2 + eta^2 among the candidates that fit (44)";
    case Why::kOppositeTurn:
      return "no candidate fit (44): opposite turn 2 pi - dchi (Fig 2)";
    case Why::kSegmentTooShort:
      return "segment before too short for primitive 2 (51): spiral";
    case Why::kFastestTrim:
      return "baseline: fastest trim, instant switches";
    case Why::kRoomForNext:
      return "smallest eta that fits (44), leaving room for the next way-point";
  }
  return "?";
}

const char* to_string(Role role) {
  switch (role) {
    case Role::kHover:
      return "hover";
    case Role::kCoast:
      return "coast";
    case Role::kSpeedChange:
      return "speed_change";
    case Role::kClimb:
      return "climb";
    case Role::kTurn:
      return "turn";
    case Role::kSpiral:
      return "spiral";
  }
  return "?";
}

const char* to_string(Strategy strategy) {
  return strategy == Strategy::kMinimumTime ? "minimum_time" : "minimum_deviation";
}

const char* to_string(PlanningMode mode) {
  switch (mode) {
    case PlanningMode::kCompatibilized:
      return "compatibilized";
    case PlanningMode::kInstantSwitch:
      return "instant";
    case PlanningMode::kCosineInterpolation:
      return "cosine";
  }
  return "?";
}

PlanStatus plan_success() {
  PlanStatus status;
  status.error = PlanError::kNone;
  return status;
}

PlanStatus plan_failure(PlanError error, int waypoint, const char* format, ...) {
  va_list args;
  va_start(args, format);
  const PlanStatus status = vplan_failure(error, waypoint, format, args);
  va_end(args);
  return status;
}

PlanStatus vplan_failure(PlanError error, int waypoint, const char* format, std::va_list args) {
  PlanStatus status;
  status.error = error;
  status.waypoint = waypoint;
  std::vsnprintf(status.reason.data(), status.reason.size(), format, args);
  return status;
}

}  // namespace helix::smoother
