// Growing and pruning a MotionLibrary after it was built (the library server's requests):
// each edit either applies whole, with a new revision, or leaves the library untouched
// and says why.
#pragma once

#include <cstdint>
#include <string>

#include "library/motion_library.hpp"
#include "primitives/maneuver_solver.hpp"
#include "primitives/trim_solver.hpp"

namespace helix::builder {

struct EditOutcome {
  enum class Status {
    kDone,            // applied; library.revision incremented
    kAlreadyPresent,  // an equivalent primitive exists (primitive_id); nothing changed
    kRejected,        // invalid request (unknown id, bad name); nothing computed or changed
    kFailed,          // computed but not converged, infeasible or not verified; nothing changed
  };
  Status status = Status::kRejected;
  std::uint32_t primitive_id = library::kNoId;
  std::string reason;
};

// Checks before solving: the ids exist, the maneuver is not already there.
EditOutcome check_add_maneuver(const library::MotionLibrary& lib, std::uint32_t from_trim,
                               std::uint32_t to_trim);
// Checks before solving a trim: the name (if given) is free and the condition is sane.
EditOutcome check_add_trim(const library::MotionLibrary& lib, const std::string& name,
                           const vehicle::FlightCondition& condition);

// Adds a solved trim (next id; name defaulted to "trim_<id>" when empty). Both adds refuse
// (kFailed, library unchanged) a primitive that would make the library fail
// library::validate_library, so a library server never publishes or saves an unsound library.
EditOutcome add_trim(library::MotionLibrary& lib, const primitives::TrimSolution& solution,
                     const std::string& name);
// Adds a solved maneuver; refused unless it converged and passed verification.
EditOutcome add_maneuver(library::MotionLibrary& lib, const primitives::ManeuverSolution& solution);
// Removes a trim and every maneuver to or from it.
EditOutcome remove_trim(library::MotionLibrary& lib, std::uint32_t id);
EditOutcome remove_maneuver(library::MotionLibrary& lib, std::uint32_t id);

}  // namespace helix::builder
