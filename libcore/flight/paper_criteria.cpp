#include "flight/paper_criteria.hpp"

#include <cstdio>

namespace helix::flight {
namespace {

const ExperimentRun* find(const std::vector<ExperimentRun>& runs, PlanKind plan, bool noise) {
  for (const ExperimentRun& r : runs) {
    if (r.plan == plan && r.noise == noise) return &r;
  }
  return nullptr;
}

std::string fixed(double v, const char* unit) {
  char text[48];
  std::snprintf(text, sizeof text, "%.2f%s", v, unit);
  return text;
}

Criterion missing(std::string what, std::string paper) {
  return {std::move(what), std::move(paper), "no run", false};
}

}  // namespace

std::vector<Criterion> paper_criteria(const std::vector<ExperimentRun>& runs) {
  std::vector<Criterion> out;
  const ExperimentRun* c = find(runs, PlanKind::kCompatibilized, true);
  if (c == nullptr) {
    out.push_back(missing("compatibilized, noise: flown without divergence", "no divergence"));
  } else {
    const FlightMetrics& m = c->metrics;
    out.push_back({"compatibilized, noise: flown without divergence", "no divergence",
                   m.diverged ? "diverged: " + m.divergence : "no divergence", !m.diverged});
    out.push_back({"compatibilized, noise: max load factor <= 1.6", "1.7 (maneuvers' limit 1.5)",
                   fixed(m.max_load_factor, ""), !m.diverged && m.max_load_factor <= 1.6});
    out.push_back({"compatibilized, noise: position error RMS <= 1 m", "small (not given)",
                   fixed(m.rms_position_error, " m"), !m.diverged && m.rms_position_error <= 1.0});
    out.push_back({"compatibilized, noise: position error max <= 3 m", "small (not given)",
                   fixed(m.max_position_error, " m"), !m.diverged && m.max_position_error <= 3.0});
  }
  for (const bool noise : {true, false}) {
    const std::string label = std::string("instant, ") + (noise ? "noise" : "no noise") +
                              ": max load factor >= 2.5 or divergence";
    const ExperimentRun* i = find(runs, PlanKind::kInstant, noise);
    if (i == nullptr) {
      out.push_back(missing(label, "2.8, then divergence"));
      continue;
    }
    const FlightMetrics& m = i->metrics;
    out.push_back({label, "2.8, then divergence",
                   m.diverged ? "diverged: " + m.divergence : fixed(m.max_load_factor, ""),
                   m.diverged || m.max_load_factor >= 2.5});
  }
  const ExperimentRun* k = find(runs, PlanKind::kCosine, true);
  const ExperimentRun* i = find(runs, PlanKind::kInstant, true);
  const std::string label =
      "cosine, noise: no divergence, max load factor between compatibilized and instant";
  if (k == nullptr || c == nullptr || i == nullptr) {
    out.push_back(missing(label, "2.2"));
  } else {
    const FlightMetrics& m = k->metrics;
    const double upper = i->metrics.diverged ? 1e300 : i->metrics.max_load_factor;
    out.push_back({label, "2.2",
                   m.diverged ? "diverged: " + m.divergence : fixed(m.max_load_factor, ""),
                   !m.diverged && m.max_load_factor >= c->metrics.max_load_factor &&
                       m.max_load_factor <= upper});
  }
  return out;
}

}  // namespace helix::flight
