#include "smoother/sized_plan.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace helix::smoother {

SizedPlan plan_sized(const library::MotionLibrary& library, const Mission& mission,
                     const PlanOptions& options, std::size_t max_samples) {
  SizedPlan out;
  const std::size_t n = mission.waypoints_ned.size();
  Capacities capacities;
  capacities.max_waypoints = std::max<std::size_t>(n, 2);
  capacities.max_primitives = 12 * n + 16;
  capacities.max_samples = 1;
  PlanOptions first = options;
  first.sample = false;
  auto sizing = std::make_unique<Smoother>(library, capacities);
  out.status = sizing->plan(mission, first);
  if (!out.status.ok() || !options.sample) {
    out.smoother = std::move(sizing);
    return out;
  }
  const double samples = sizing->total_time() / options.sample_period;
  if (!(options.sample_period > 0.0) || !(samples + 4.0 <= static_cast<double>(max_samples))) {
    out.status.error = PlanError::kCapacity;
    std::snprintf(out.status.reason.data(), out.status.reason.size(),
                  "a plan of %.1f s sampled every %g s needs more than %zu samples",
                  sizing->total_time(), options.sample_period, max_samples);
    return out;
  }
  capacities.max_samples = static_cast<std::size_t>(std::ceil(samples)) + 4;
  out.smoother = std::make_unique<Smoother>(library, capacities);
  out.status = out.smoother->plan(mission, options);
  return out;
}

}  // namespace helix::smoother
