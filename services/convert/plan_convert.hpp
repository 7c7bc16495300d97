// The one place where path requests and plans cross between the topic contract
// (idl/planning.idl) and libcore/smoother.
#pragma once

#include <string>
#include <vector>

#include "planning.h"
#include "smoother/smoother.hpp"

namespace helix::convert {

// A PathRequest as the smoother's mission and options. The way-points and speeds are copied
// into `waypoints` and `speeds` (reserved by the caller), which the Mission views.
struct MissionBuffers {
  std::vector<smoother::Vec3d> waypoints;
  std::vector<double> speeds;
};
smoother::Mission mission_from_idl(const helix::PathRequest& request, MissionBuffers& buffers);
smoother::PlanOptions options_from_idl(const helix::PathRequest& request);

// The planned trajectory answering `request` (status ACCEPTED with every primitive, decision
// and goal sample, or REJECTED with the smoother's reason).
helix::PlannedTrajectory plan_to_idl(const helix::PathRequest& request,
                                     const smoother::Smoother& smoother,
                                     const library::MotionLibrary& library, double compute_time);

// A rejection that the smoother never saw (no library yet, wrong schema version, ...).
helix::PlannedTrajectory rejection(const helix::PathRequest& request, const std::string& reason);

}  // namespace helix::convert
