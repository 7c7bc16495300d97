// The one place where a heartbeat's state (idl/health.idl HealthState) crosses to libcore/launch,
// whose supervisor decides readiness from it.
#pragma once

#include "health.h"
#include "launch/system_file.hpp"

namespace helix::convert {

launch::HealthLevel to_launch(helix::HealthState state);

}  // namespace helix::convert
