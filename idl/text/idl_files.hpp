// The contract's IDL files verbatim (generated at build time by idl/embed_schemas.cmake), so a
// recording carries the IDL its samples were generated from (services/record/idl_schema.hpp).
#pragma once

#include <span>
#include <string_view>

namespace helix::idl {

struct IdlFile {
  std::string_view name;  // e.g. "vehicle.idl"
  std::string_view text;
};

// Every idl/*.idl, sorted by name.
std::span<const IdlFile> idl_files();

}  // namespace helix::idl
