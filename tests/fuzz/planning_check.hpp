// A mission planned by the real-time smoother on the kinematic library: plan() answers ok with
// finite samples, or a failure with its reason, never a throw.
#pragma once

#include <cmath>
#include <string>

#include "fuzz_input.hpp"
#include "smoother/kinematic_library.hpp"
#include "smoother/smoother.hpp"

namespace helix::fuzz {

inline const library::MotionLibrary& kinematic_library() {
  static const auto* lib = new library::MotionLibrary(smoother::build_kinematic_library());
  return *lib;
}

inline void plan_and_check(const smoother::Mission& mission, const smoother::PlanOptions& options) {
  static auto* planner = new smoother::Smoother(kinematic_library());
  const auto& status = planner->plan(mission, options);
  if (!status.ok()) {
    if (status.reason[0] == '\0') broken("a failed plan without a reason");
    return;
  }
  if (!std::isfinite(planner->total_time())) broken("an accepted plan of non-finite duration");
  for (const auto& sample : planner->samples()) {
    if (!std::isfinite(sample.t) || !sample.r_ned.allFinite()) {
      broken("an accepted plan with a non-finite sample");
    }
  }
}

}  // namespace helix::fuzz
