// The ISA troposphere against the published table (ICAO Doc 7488: pressure and temperature at
// 0, 1, 5 and 11 km) and the ideal-gas law p = rho R T, which ties the three functions together.
#include "vehicle/atmosphere.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace helix::vehicle {
namespace {

constexpr double kAirGasConstant = 287.05287;  // J/(kg K), ICAO specific gas constant of air

struct TableRow {
  double altitude;     // m
  double pressure;     // Pa
  double temperature;  // K
  double density;      // kg/m^3
};

// ICAO standard atmosphere, as tabulated (pressure to 0.1 Pa, density to 1e-4 kg/m^3).
constexpr TableRow kTable[] = {
    {0.0, 101325.0, 288.15, 1.2250},
    {1000.0, 89874.6, 281.65, 1.1116},
    {5000.0, 54019.9, 255.65, 0.7361},
    {11000.0, 22632.1, 216.65, 0.3639},
};

TEST(Atmosphere, PressureTemperatureAndDensityMatchTheIsaTable) {
  for (const TableRow& row : kTable) {
    EXPECT_NEAR(isa_pressure(row.altitude), row.pressure, 0.06) << row.altitude << " m";
    EXPECT_NEAR(isa_temperature(row.altitude), row.temperature, 1e-9) << row.altitude << " m";
    EXPECT_NEAR(isa_density(row.altitude), row.density, 6e-5) << row.altitude << " m";
  }
}

TEST(Atmosphere, TheThreeObeyTheIdealGasLawWithATemperatureOffset) {
  for (double h : {-300.0, 0.0, 1234.5678901234567, 4000.0, 10999.0}) {
    for (double offset : {-15.0, 0.0, 20.0}) {
      const double rho = isa_pressure(h) / (kAirGasConstant * isa_temperature(h, offset));
      EXPECT_NEAR(isa_density(h, offset) / rho, 1.0, 2e-5) << h << " m, ISA " << offset << " K";
    }
  }
}

TEST(Atmosphere, TheOffsetShiftsTheTemperatureOnly) {
  EXPECT_DOUBLE_EQ(isa_temperature(2500.0, 12.5) - isa_temperature(2500.0), 12.5);
  EXPECT_NEAR(isa_temperature(2500.0), 288.15 - 0.0065 * 2500.0, 1e-12);
}

}  // namespace
}  // namespace helix::vehicle
