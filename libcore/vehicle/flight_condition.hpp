// The flight condition of a trim (24): what is asked of it, flying North. Shared by the trim
// solver (libcore/primitives), the library's trims and the library definitions.
#pragma once

namespace helix::vehicle {

struct FlightCondition {
  double speed = 0.0;       // m/s, |v| (airspeed, no wind)
  double climb_rate = 0.0;  // m/s, positive up
  double turn_rate = 0.0;   // rad/s about e3 (down): positive turns right
  double altitude = 0.0;    // m
  double sideslip = 0.0;    // rad, piloting condition v_body . b2 = V sin(sideslip)

  bool operator==(const FlightCondition&) const = default;
};

}  // namespace helix::vehicle
