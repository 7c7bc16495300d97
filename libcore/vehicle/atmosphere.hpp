// ISA troposphere (ICAO standard atmosphere): air density with altitude, the parameter pi of
// the aerodynamic loads in eq (7), and the static pressure and temperature an air-data system
// reads. Valid 0-11 km; an optional temperature offset (ISA + dT).
#pragma once

#include <cmath>

namespace helix::vehicle {

inline constexpr double kIsaSeaLevelDensity = 1.225;       // kg/m^3
inline constexpr double kIsaSeaLevelPressure = 101325.0;   // Pa
inline constexpr double kIsaSeaLevelTemperature = 288.15;  // K
inline constexpr double kIsaLapseRate = 0.0065;            // K/m
inline constexpr double kIsaPressureExponent = 5.255876;   // g / (R L)
inline constexpr double kIsaDensityExponent = 4.255876;    // g / (R L) - 1
inline constexpr double kStandardGravity = 9.80665;        // m/s^2

// theta = T / T0 = 1 - L h / T0 of the ISA troposphere at geometric altitude h [m], positive up.
template <class T>
T isa_temperature_ratio(const T& altitude) {
  return T(1.0) - T(kIsaLapseRate / kIsaSeaLevelTemperature) * altitude;
}

// Static pressure [Pa] at altitude [m] (positive up): p0 theta^(g / (R L)). The pressure does
// not depend on a temperature offset (the offset is applied at constant pressure altitude); NaN
// above 44.3 km, where theta < 0 (the formula is the troposphere's: 0-11 km).
template <class T>
T isa_pressure(const T& altitude) {
  using std::pow;
  return T(kIsaSeaLevelPressure) * pow(isa_temperature_ratio(altitude), kIsaPressureExponent);
}

// Static temperature [K] at altitude [m] (positive up): T0 theta + temperature offset [K].
template <class T>
T isa_temperature(const T& altitude, double temperature_offset = 0.0) {
  return T(kIsaSeaLevelTemperature) * isa_temperature_ratio(altitude) + T(temperature_offset);
}

// Density [kg/m^3] at geometric altitude [m] (positive up), temperature offset [K].
template <class T>
T isa_density(const T& altitude, double temperature_offset = 0.0) {
  using std::pow;
  const T theta_isa = isa_temperature_ratio(altitude);
  const double temperature_ratio = 1.0 + temperature_offset / kIsaSeaLevelTemperature;
  return T(kIsaSeaLevelDensity) * pow(theta_isa, kIsaDensityExponent + 1.0) /
         (theta_isa + T(temperature_ratio - 1.0));
}

}  // namespace helix::vehicle
