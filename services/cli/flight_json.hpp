// A flight's figures (flight::FlightMetrics) as JSON, the same for `helix controller fly` and
// `helix report`; and the run description (run.json) a flight leaves in its run folder.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "flight/flight_metrics.hpp"

namespace helix::cli {

nlohmann::ordered_json metrics_json(const flight::FlightMetrics& m, bool with_estimator);

// The run folder's description of one flight: what was flown and how (docs/experiment.md).
struct RunDescription {
  std::string plan;  // compatibilized | instant | cosine
  bool noise = true;
  std::string feedback;  // truth | estimate
  double cosine_support = 0.0;
  double n_max = 1.5;
  double plan_time = 0.0;
  std::string gains;   // gains file flown (its weights give the cost (63)); may be empty
  std::string source;  // "in-process lock-step" | "five services over DDS, recorded"
  double speed = 0.0;  // simulated seconds per wall second (0: not measured)
};

nlohmann::ordered_json run_json(const RunDescription& d);
// Throws CliError naming `origin` and the field when a field is missing or of the wrong type.
RunDescription parse_run_json(const nlohmann::json& j, const std::string& origin);

}  // namespace helix::cli
