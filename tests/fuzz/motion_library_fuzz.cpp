// MotionLibrary bytes as the smoother's and controller's readers get them: a sample or dropped;
// a sample becomes a validated library or std::invalid_argument (from_idl), and a library the
// conversion accepts is one the smoother can index.
#include <stdexcept>

#include "fuzz_input.hpp"
#include "helix_dds/cdr.hpp"
#include "libraryPubSubTypes.h"
#include "library_convert.hpp"
#include "smoother/smoother.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace helix;
  helix::MotionLibrary sample;
  if (!dds::decode<helix::MotionLibraryPubSubType>(fuzz::bytes_of(data, size), sample)) return 0;
  library::MotionLibrary lib;
  try {
    lib = convert::from_idl(sample);
  } catch (const std::invalid_argument&) {
    return 0;
  }
  smoother::Smoother indexed(lib, smoother::Capacities{8, 64, 1000});
  return 0;
}
