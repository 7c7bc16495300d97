// A mission planned by a smoother sized to it: a first pass without samples gives the plan's
// duration, the second plans and samples into buffers of that size. Offline convenience for
// tools and tests (it allocates); real-time users keep one Smoother built for their limits.
#pragma once

#include <memory>

#include "smoother/smoother.hpp"

namespace helix::smoother {

struct SizedPlan {
  std::unique_ptr<Smoother> smoother;  // holds the plan (primitives, samples)
  PlanStatus status;
  bool ok() const { return status.ok(); }
};

// Status kCapacity when the plan would need more than `max_samples` goal samples.
SizedPlan plan_sized(const library::MotionLibrary& library, const Mission& mission,
                     const PlanOptions& options, std::size_t max_samples = 5000000);

}  // namespace helix::smoother
