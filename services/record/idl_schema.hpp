// The MCAP `omgidl` schema of a helix type: one self-contained IDL text, the files the type's
// file includes (each once, in include order) then its own, with comments, blank lines and
// preprocessor lines removed, so a reader nobody here wrote (Foxglove's omgidl parser) decodes
// the recorded CDR with the contract's own definitions.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace helix::record {

struct IdlSchemaError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// `type` as registered, e.g. "helix::VehicleState" (or one of Foxglove's, idl/foxglove:
// "foxglove::PosesInFrame"); throws IdlSchemaError naming a type that no IDL file defines.
std::string idl_schema(std::string_view type);

// `text` without comments, blank lines and preprocessor lines; the files its #include lines
// name are appended to `includes`.
std::string strip_idl(std::string_view text, std::vector<std::string>& includes);

}  // namespace helix::record
