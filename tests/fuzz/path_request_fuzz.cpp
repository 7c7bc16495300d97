// PathRequest bytes as the smoother's reader gets them (CDR, through the DDS layer's
// CheckedType): a sample or dropped; a sample becomes a mission or a reason
// (mission_from_idl), and a mission is planned by the smoother (planning_check.hpp).
#include "fuzz_input.hpp"
#include "helix_dds/cdr.hpp"
#include "mission_convert.hpp"
#include "planningPubSubTypes.h"
#include "planning_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace helix;
  helix::PathRequest request;
  if (!dds::decode<helix::PathRequestPubSubType>(fuzz::bytes_of(data, size), request)) return 0;
  const auto asked = convert::mission_from_idl(request, &fuzz::kinematic_library(), 64);
  if (!asked.ok()) return 0;
  fuzz::plan_and_check(asked.mission.mission(), asked.mission.options);
  return 0;
}
