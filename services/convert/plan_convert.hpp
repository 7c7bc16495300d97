// The one place where plans cross from libcore/smoother to the topic contract
// (idl/planning.idl PlannedTrajectory). Every number comes from the smoother's result (exit
// poses, costs, the maximum load factor); this file maps and labels them.
#pragma once

#include <string>

#include "planning.h"
#include "smoother/smoother.hpp"

namespace helix::convert {

// The planned trajectory answering `request`: status ACCEPTED with every primitive, decision
// and goal sample of the smoother's last plan, or REJECTED with the smoother's reason. `stamp`:
// when the plan was made; `compute_time`: s the smoother took.
helix::PlannedTrajectory plan_to_idl(const helix::PathRequest& request,
                                     const smoother::Smoother& smoother,
                                     const library::MotionLibrary& library, double compute_time,
                                     const helix::Time& stamp);

// A rejection that the smoother never saw (no library yet, wrong schema version, ...).
helix::PlannedTrajectory rejection(const helix::PathRequest& request, const std::string& reason,
                                   const helix::Time& stamp);

}  // namespace helix::convert
