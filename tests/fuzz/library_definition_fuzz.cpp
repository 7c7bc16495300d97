// The library definition (libcore/builder/library_definition): any text is a definition or a
// DefinitionError naming the field. Relative vehicle paths resolve in deploy/library, as the
// shipped definition's do.
#include "builder/library_definition.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    helix::builder::parse_definition(helix::fuzz::text_of(data, size), "fuzz.yaml",
                                     helix::fuzz::kSourceDir + "/deploy/library");
  } catch (const helix::builder::DefinitionError&) {
  }
  return 0;
}
