#include "health_convert.hpp"

namespace helix::convert {

launch::HealthLevel to_launch(helix::HealthState state) {
  switch (state) {
    case helix::HEALTH_STATE_STARTING:
      return launch::HealthLevel::kStarting;
    case helix::HEALTH_STATE_OK:
      return launch::HealthLevel::kOk;
    case helix::HEALTH_STATE_DEGRADED:
      return launch::HealthLevel::kDegraded;
    case helix::HEALTH_STATE_ERROR:
      return launch::HealthLevel::kError;
    case helix::HEALTH_STATE_STOPPING:
      return launch::HealthLevel::kStopping;
  }
  return launch::HealthLevel::kError;  // a value outside the contract is not a ready state
}

}  // namespace helix::convert
