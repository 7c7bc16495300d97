// The mission file (libcore/smoother/mission_file): any text is a mission or a MissionFileError
// naming the field; a mission read is planned by the smoother (planning_check.hpp).
#include "fuzz_input.hpp"
#include "planning_check.hpp"
#include "smoother/mission_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace helix;
  smoother::MissionFile file;
  try {
    file = smoother::parse_mission(fuzz::text_of(data, size), "fuzz.yaml");
  } catch (const smoother::MissionFileError&) {
    return 0;
  }
  fuzz::plan_and_check(file.mission(), file.options);
  return 0;
}
