// The semantic validation of a motion library (section II-D): what every path that receives a
// library (a file, a DDS sample, a library server edit) checks before it uses or passes it on.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "library/motion_library.hpp"

namespace helix::library {

// Semantic problems of a library, one line each (empty when it is sound): non-finite numbers,
// negative magnitudes, non-orthonormal ΔR (28), ids 0 or duplicated, maneuvers naming trims
// that are not in the library, sample times out of order, strings that are not UTF-8. Each line
// starts with the record, e.g. `maneuvers[2] (id 11 "level_20->level_30"): duration is nan`.
std::vector<std::string> validate_library(const MotionLibrary& library);

// "<first problem>" or "<first problem> (and N more)"; "" when there is none.
std::string summarize_problems(const std::vector<std::string>& problems);

// How a problem names a record: `trims[2] (id 3 "turn_right_30")` (`kind` "trims" or
// "maneuvers"; a long name shortened, one that is not UTF-8 shown as <not UTF-8>).
std::string record_label(const char* kind, std::size_t index, std::uint32_t id,
                         const std::string& name);

}  // namespace helix::library
