// The one place where plans cross from libcore/smoother to the topic contract
// (idl/planning.idl PlannedTrajectory and PlanReply). Every number comes from the smoother's result
// (exit poses, costs, the maximum load factor); this file maps and labels them.
#pragma once

#include <string>
#include <vector>

#include "planning.h"
#include "smoother/smoother.hpp"

namespace helix::convert {

// The planned trajectory of an accepted `request`: every primitive, decision and goal sample of
// the smoother's last plan. `stamp`: when the plan was made; `compute_time`: s the smoother took.
// Throws std::invalid_argument when the smoother's last plan failed (answer rejected_reply).
helix::PlannedTrajectory plan_to_idl(const helix::PathRequest& request,
                                     const smoother::Smoother& smoother,
                                     const library::MotionLibrary& library, double compute_time,
                                     const helix::Time& stamp);

// The reply to a request whose plan was published: its summary, addressed to its requester.
helix::PlanReply accepted_reply(const helix::PlannedTrajectory& plan, const helix::Time& stamp);

// The reply to a request that got no plan, with the reason (the smoother's, or one it never saw:
// no library yet, wrong schema version, too many vehicles, ...).
helix::PlanReply rejected_reply(const helix::PathRequest& request, const std::string& reason,
                                double compute_time, const helix::Time& stamp);

// A plan as the tracking controller takes it (TrackingController::set_plan): the goal samples and
// the primitives they index, each primitive resolved in `library` (trim / maneuver pointer). The
// primitive's role is not in the contract (only its note) and stays kCoast. Throws
// std::invalid_argument naming the field when the plan is of another schema, library or
// revision, or names a primitive the library lacks: a bad plan never reaches the controller.
struct TrackablePlan {
  std::vector<smoother::GoalSample> samples;
  std::vector<smoother::PlannedPrimitive> primitives;
};
TrackablePlan plan_from_idl(const helix::PlannedTrajectory& plan,
                            const library::MotionLibrary& library);

// The goal samples of a plan alone, which is what a bridge to an autopilot flies (the autopilot
// closes its own loops). Throws std::invalid_argument when the plan is of another schema.
std::vector<smoother::GoalSample> goal_samples_from_idl(const helix::PlannedTrajectory& plan);

}  // namespace helix::convert
