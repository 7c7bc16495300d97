#include "flight_json.hpp"

#include "commands.hpp"

namespace helix::cli {

nlohmann::ordered_json metrics_json(const flight::FlightMetrics& m, bool with_estimator) {
  nlohmann::ordered_json rms = nlohmann::ordered_json::object();
  for (std::size_t i = 0; i < m.rms_output_error.size(); ++i) {
    rms[control::kOutputNames[i]] = m.rms_output_error[i];
  }
  return {{"completed", m.completed},
          {"diverged", m.diverged},
          {"divergence", m.divergence},
          {"flight_time", m.flight_time},
          {"max_load_factor", m.max_load_factor},
          {"max_load_factor_goal", m.max_load_factor_goal},
          {"time_above_n_max", m.time_above_n_max},
          {"rms_position_error", m.rms_position_error},
          {"max_position_error", m.max_position_error},
          {"rms_output_error", rms},
          {"cost", m.cost},
          {"rms_estimate_position_error", with_estimator ? m.rms_estimate_position_error : 0.0}};
}

nlohmann::ordered_json run_json(const RunDescription& d) {
  return {{"plan", d.plan},         {"noise", d.noise},
          {"feedback", d.feedback}, {"cosine_support", d.cosine_support},
          {"n_max", d.n_max},       {"plan_time", d.plan_time},
          {"gains", d.gains},       {"source", d.source},
          {"speed", d.speed}};
}

RunDescription parse_run_json(const nlohmann::json& j, const std::string& origin) {
  auto field = [&](const char* key) -> const nlohmann::json& {
    if (!j.is_object() || !j.contains(key)) throw CliError(origin + ": " + key + ": missing");
    return j.at(key);
  };
  RunDescription d;
  try {
    d.plan = field("plan").get<std::string>();
    d.noise = field("noise").get<bool>();
    d.feedback = field("feedback").get<std::string>();
    d.cosine_support = field("cosine_support").get<double>();
    d.n_max = field("n_max").get<double>();
    d.plan_time = field("plan_time").get<double>();
    d.gains = field("gains").get<std::string>();
    d.source = field("source").get<std::string>();
    d.speed = field("speed").get<double>();
  } catch (const nlohmann::json::exception& e) {
    throw CliError(origin + ": " + e.what());
  }
  if (d.plan != "compatibilized" && d.plan != "instant" && d.plan != "cosine") {
    throw CliError(origin + ": plan: '" + d.plan + "' is not compatibilized, instant or cosine");
  }
  return d;
}

}  // namespace helix::cli
