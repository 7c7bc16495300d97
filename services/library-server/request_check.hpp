// What a PrimitiveRequest gets before anything is solved or changed: the library server's rules
// on its fields (load factor, duration guess, grid size) and the builder's checks on its ids and
// condition. One function for the server and for the fuzzer that feeds it arbitrary samples.
#pragma once

#include "builder/library_edit.hpp"
#include "library.h"
#include "library/motion_library.hpp"

namespace helix::library_server {

// kDone when an ADD_TRIM or ADD_MANEUVER may be solved, or a REMOVE_* applied (remove_trim and
// remove_maneuver check their id); otherwise the outcome to answer, with its reason: an unknown
// request kind, n_max not > 1 (or <= 0 for the library's), a duration guess not finite, a grid
// size outside 2..the refinement's largest (or 0), a bad name or condition, unknown trim ids.
// The schema version and the library id are the caller's (another library's request is not
// answered at all).
builder::EditOutcome check_request(const helix::PrimitiveRequest& request,
                                   const library::MotionLibrary& library);

}  // namespace helix::library_server
