// The flight condition of a trim (24): what is asked of it, flying North. Shared by the trim
// solver (libcore/primitives), the library's trims and the library definitions.
#pragma once

#include <string>

namespace helix::vehicle {

// The altitudes the model holds: the ISA troposphere (atmosphere.hpp), with room below sea level.
inline constexpr double kMinAltitude = -500.0;   // m
inline constexpr double kMaxAltitude = 11000.0;  // m

struct FlightCondition {
  double speed = 0.0;       // m/s, |v| (airspeed, no wind)
  double climb_rate = 0.0;  // m/s, positive up
  double turn_rate = 0.0;   // rad/s about e3 (down): positive turns right
  double altitude = 0.0;    // m, in [kMinAltitude, kMaxAltitude]
  double sideslip = 0.0;    // rad, piloting condition v_body . b2 = V sin(sideslip), |.| < pi/2

  bool operator==(const FlightCondition&) const = default;
};

// What makes `c` a condition no trim can be asked for, naming the field, its value and the rule
// ("altitude 20000 m: outside -500..11000 m, the ISA troposphere the model holds"); empty when
// it is valid. The one check every entry point (trim solver, CLI, simulator, library server,
// library definition) applies.
std::string condition_problem(const FlightCondition& c);

}  // namespace helix::vehicle
