// The one place where missions cross between the topic contract (idl/planning.idl PathRequest)
// and libcore/smoother. A PathRequest carries everything a mission file can say
// (smoother::MissionFile): a mission planned from its file and from a request made of it gives
// the same plan, bit for bit.
#pragma once

#include <cstddef>
#include <string>

#include "library/motion_library.hpp"
#include "planning.h"
#include "smoother/mission_file.hpp"

namespace helix::convert {

// The mission fields of a request: schema version, mission name, way-points, speeds, end
// conditions, strategy, planning mode, cosine support, sample period. The caller sets
// vehicle_id, requester, request_id, stamp and library_id. Throws std::invalid_argument naming
// the field when a request cannot say it: a name over 64 characters, a negative initial or
// final speed (a request's negative speed means "not given").
helix::PathRequest to_idl(const smoother::MissionFile& mission);

// A request as the smoother takes it.
struct MissionRequest {
  smoother::MissionFile mission;  // mission() is the view Smoother::plan takes, options its options
  std::string reason;             // why it cannot be planned; empty when it can
  bool ok() const { return reason.empty(); }
};

// Not ok when the schema version differs or the strategy or planning mode is not one of the
// contract's. The initial state is not part of a mission (the smoother plans from W_0).
MissionRequest mission_from_idl(const helix::PathRequest& request);

// As above, for a smoother serving `served` (nullptr: no library yet) with room for
// `max_waypoints`: also not ok without a library, when another library is asked for, or when the
// request has more way-points than the room.
MissionRequest mission_from_idl(const helix::PathRequest& request,
                                const library::MotionLibrary* served, std::size_t max_waypoints);

}  // namespace helix::convert
