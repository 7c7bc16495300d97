// The figures issue 13 asks the experiment to reach, from the paper's section IV-C, judged on the
// six runs' metrics: the compatibilized plan flown with noise (n <= 1.6, position RMS <= 1 m, max
// <= 3 m, no divergence), the instant switches (n >= 2.5 or divergence, with and without noise),
// the cosine blend (no divergence, n between the two). Pure: the report prints what it returns.
#pragma once

#include <string>
#include <vector>

#include "flight/flight_metrics.hpp"

namespace helix::flight {

enum class PlanKind { kCompatibilized, kInstant, kCosine };

struct ExperimentRun {
  PlanKind plan = PlanKind::kCompatibilized;
  bool noise = true;  // turbulence, wind and sensor noise on
  FlightMetrics metrics;
};

struct Criterion {
  std::string what;      // "compatibilized, noise: max load factor <= 1.6"
  std::string paper;     // the paper's figure, e.g. "1.7 g"
  std::string measured;  // "1.59", "diverged: ...", "no run"
  bool met = false;
};

std::vector<Criterion> paper_criteria(const std::vector<ExperimentRun>& runs);

}  // namespace helix::flight
