// PrimitiveRequest bytes as the library server's reader gets them: a sample or dropped; a sample
// gets the server's checks (request_check.hpp) and, when it removes a primitive, the edit leaves
// a library that still passes the full validation.
#include "builder/library_edit.hpp"
#include "fuzz_input.hpp"
#include "helix_dds/cdr.hpp"
#include "library/validation.hpp"
#include "libraryPubSubTypes.h"
#include "request_check.hpp"
#include "smoother/kinematic_library.hpp"

namespace {

const helix::library::MotionLibrary& small_library() {
  static const auto* lib = [] {
    helix::smoother::KinematicLibraryOptions o;
    o.speeds = {20.0, 30.0};
    o.turn_banks = {0.26179938779914941};
    o.climb_rates = {2.5};
    o.spiral_climb_rates = {};
    return new helix::library::MotionLibrary(helix::smoother::build_kinematic_library(o));
  }();
  return *lib;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace helix;
  using Status = builder::EditOutcome::Status;
  helix::PrimitiveRequest request;
  if (!dds::decode<helix::PrimitiveRequestPubSubType>(fuzz::bytes_of(data, size), request)) {
    return 0;
  }
  const auto& lib = small_library();
  const auto check = library_server::check_request(request, lib);
  if (check.status != Status::kDone) {
    if (check.reason.empty()) fuzz::broken("a refused primitive request without a reason");
    return 0;
  }
  const bool remove_trim = request.request_kind() == helix::PRIMITIVE_REQUEST_KIND_REMOVE_TRIM;
  if (!remove_trim && request.request_kind() != helix::PRIMITIVE_REQUEST_KIND_REMOVE_MANEUVER) {
    return 0;  // an add goes to the solver, which the maneuver tests cover
  }
  auto edited = lib;
  const auto outcome = remove_trim ? builder::remove_trim(edited, request.primitive_id())
                                   : builder::remove_maneuver(edited, request.primitive_id());
  if (outcome.status != Status::kDone && !(edited == lib)) {
    fuzz::broken("a refused removal changed the library");
  }
  if (const auto problems = library::validate_library(edited); !problems.empty()) {
    fuzz::broken("a removal left an unsound library: " + problems.front());
  }
  return 0;
}
