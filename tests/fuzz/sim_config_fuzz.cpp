// The simulator configuration (libcore/sim/sim_config): any text is a validated configuration or
// a SimConfigError naming the field.
#include "fuzz_input.hpp"
#include "sim/sim_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace helix;
  sim::SimConfig config;
  try {
    config = sim::parse_sim_config(fuzz::text_of(data, size), "fuzz.yaml");
  } catch (const sim::SimConfigError&) {
    return 0;
  }
  try {
    sim::validate(config, "parsed");
  } catch (const sim::SimConfigError& e) {
    fuzz::broken(std::string("a parsed configuration does not validate: ") + e.what());
  }
  return 0;
}
