// The vehicle file (libcore/vehicle/vehicle_file): any text is vehicle parameters or a
// VehicleFileError naming the field.
#include "fuzz_input.hpp"
#include "vehicle/vehicle_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    helix::vehicle::parse_vehicle_yaml(helix::fuzz::text_of(data, size), "fuzz.yaml");
  } catch (const helix::vehicle::VehicleFileError&) {
  }
  return 0;
}
