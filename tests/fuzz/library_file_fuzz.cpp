// The motion library file loader (libcore/library/library_codec): any bytes are a library or a
// LibraryFileError, and a library read is the one written back (encode then decode gives it
// again, field for field).
#include "fuzz_input.hpp"
#include "library/library_codec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace helix;
  library::MotionLibrary lib;
  try {
    lib = library::decode_library(fuzz::bytes_of(data, size), "fuzz.helixlib");
  } catch (const library::LibraryFileError&) {
    return 0;
  }
  const auto again = library::decode_library(library::encode_library(lib), "re-encoded");
  if (!(again == lib)) fuzz::broken("a decoded library differs once encoded and decoded again");
  return 0;
}
