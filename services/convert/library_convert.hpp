// The one place where the motion library crosses between libcore (helix::library)
// and the topic contract (idl/library.idl). Every libcore field maps to an IDL field;
// derived IDL fields (v_ned, margins, ...) are computed here.
#pragma once

#include "library.h"
#include "library/motion_library.hpp"

namespace helix::convert {

helix::MotionLibrary to_idl(const library::MotionLibrary& lib);

// Throws std::invalid_argument naming the problem when the sample is unusable: another schema
// version, or a library that library::validate_library finds unsound (NaN, dangling or
// duplicate ids, a ΔR that is not a rotation, ...): a bad sample never becomes a library.
library::MotionLibrary from_idl(const helix::MotionLibrary& msg);

helix::FlightCondition to_idl(const vehicle::FlightCondition& c);
vehicle::FlightCondition from_idl(const helix::FlightCondition& c);
helix::SolverReport to_idl(const library::SolverReport& r);
library::SolverReport from_idl(const helix::SolverReport& r);

}  // namespace helix::convert
