#include "vehicle/flight_condition.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

namespace helix::vehicle {

namespace {
// A value with its unit, in the shortest form (never hundreds of digits).
std::string value(double v, const char* unit) {
  std::ostringstream out;
  out << v << ' ' << unit;
  return out.str();
}
}  // namespace

std::string condition_problem(const FlightCondition& c) {
  if (!(std::isfinite(c.speed) && c.speed >= 0.0)) {
    return "speed " + value(c.speed, "m/s") + ": must be a finite number >= 0";
  }
  if (!std::isfinite(c.climb_rate))
    return "climb_rate " + value(c.climb_rate, "m/s") + ": not finite";
  if (std::abs(c.climb_rate) > c.speed + 1e-12) {
    return "climb_rate " + value(c.climb_rate, "m/s") + ": exceeds speed " + value(c.speed, "m/s") +
           " in magnitude (speed is |v|)";
  }
  if (!std::isfinite(c.turn_rate))
    return "turn_rate " + value(c.turn_rate, "rad/s") + ": not finite";
  if (!(c.altitude >= kMinAltitude && c.altitude <= kMaxAltitude)) {
    std::ostringstream range;
    range << kMinAltitude << ".." << kMaxAltitude << " m";
    return "altitude " + value(c.altitude, "m") + ": outside " + range.str() +
           ", the ISA troposphere the model holds";
  }
  if (!(std::abs(c.sideslip) < std::numbers::pi / 2.0)) {
    return "sideslip " + value(c.sideslip, "rad") + ": must be finite, |sideslip| < pi/2";
  }
  return "";
}

}  // namespace helix::vehicle
