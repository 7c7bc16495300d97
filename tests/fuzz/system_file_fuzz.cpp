// The system file of `helix launch` (libcore/launch/system_file): any text is a system or a
// result whose reason names the problem, never a throw.
#include "fuzz_input.hpp"
#include "launch/system_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto result = helix::launch::parse_system(helix::fuzz::text_of(data, size), "fuzz.yaml");
  if (!result.ok() && result.reason.find("fuzz.yaml") == std::string::npos) {
    helix::fuzz::broken("a refused system file's reason does not name the file: " + result.reason);
  }
  return 0;
}
