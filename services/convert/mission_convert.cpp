#include "mission_convert.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "common_convert.hpp"

namespace helix::convert {

namespace {

// A speed a request can carry: NaN ("not given") as -1, a negative one is an error.
double speed_to_idl(double speed, const std::string& field) {
  if (std::isnan(speed)) {
    return -1.0;
  }
  if (speed < 0.0) {
    throw std::invalid_argument("mission " + field + " " + std::to_string(speed) +
                                " m/s: must be >= 0 (a path request's negative speed means "
                                "'not given')");
  }
  return speed;
}

double speed_from_idl(double speed) {
  return speed >= 0.0 ? speed : std::numeric_limits<double>::quiet_NaN();
}

std::string schema_problem(const helix::PathRequest& r) {
  if (r.schema_version() == helix::SCHEMA_VERSION) {
    return {};
  }
  return "schema version " + std::to_string(r.schema_version()) + ", this smoother speaks " +
         std::to_string(helix::SCHEMA_VERSION);
}

}  // namespace

helix::PathRequest to_idl(const smoother::MissionFile& m) {
  check_bounded(m.name, "mission name", true);
  helix::PathRequest out;
  out.schema_version(helix::SCHEMA_VERSION);
  out.mission_name(m.name);
  for (const auto& w : m.waypoints_ned) {
    out.waypoints_ned().push_back(to_idl(w));
  }
  out.segment_speeds(m.speeds);
  out.initial_speed(speed_to_idl(m.initial_speed, "initial_speed"));
  out.final_speed(speed_to_idl(m.final_speed, "final_speed"));
  out.strategy(m.options.strategy == smoother::Strategy::kMinimumDeviation
                   ? helix::SMOOTHING_STRATEGY_MIN_DEVIATION
                   : helix::SMOOTHING_STRATEGY_MIN_TIME);
  switch (m.options.mode) {
    case smoother::PlanningMode::kCompatibilized:
      out.planning_mode(helix::PLANNING_MODE_COMPATIBILIZED);
      break;
    case smoother::PlanningMode::kInstantSwitch:
      out.planning_mode(helix::PLANNING_MODE_INSTANT_SWITCH);
      break;
    case smoother::PlanningMode::kCosineInterpolation:
      out.planning_mode(helix::PLANNING_MODE_COSINE_INTERPOLATION);
      break;
  }
  out.cosine_support(m.options.cosine_support);
  out.hover_at_start(m.hover_start);
  out.hover_at_end(m.hover_end);
  out.hover_time(m.hover_time);
  out.sample_period(m.options.sample_period);
  return out;
}

MissionRequest mission_from_idl(const helix::PathRequest& r) {
  MissionRequest out;
  out.reason = schema_problem(r);
  if (!out.ok()) {
    return out;
  }
  smoother::MissionFile& m = out.mission;
  m.name = r.mission_name().to_string();
  m.waypoints_ned.reserve(r.waypoints_ned().size());
  for (const auto& w : r.waypoints_ned()) {
    m.waypoints_ned.push_back(from_idl(w));
  }
  m.speeds.assign(r.segment_speeds().begin(), r.segment_speeds().end());
  m.initial_speed = speed_from_idl(r.initial_speed());
  m.final_speed = speed_from_idl(r.final_speed());
  m.hover_start = r.hover_at_start();
  m.hover_end = r.hover_at_end();
  m.hover_time = r.hover_time();
  switch (r.strategy()) {
    case helix::SMOOTHING_STRATEGY_MIN_TIME:
      m.options.strategy = smoother::Strategy::kMinimumTime;
      break;
    case helix::SMOOTHING_STRATEGY_MIN_DEVIATION:
      m.options.strategy = smoother::Strategy::kMinimumDeviation;
      break;
    default:
      out.reason = "unknown smoothing strategy " + std::to_string(static_cast<int>(r.strategy()));
      return out;
  }
  switch (r.planning_mode()) {
    case helix::PLANNING_MODE_COMPATIBILIZED:
      m.options.mode = smoother::PlanningMode::kCompatibilized;
      break;
    case helix::PLANNING_MODE_INSTANT_SWITCH:
      m.options.mode = smoother::PlanningMode::kInstantSwitch;
      break;
    case helix::PLANNING_MODE_COSINE_INTERPOLATION:
      m.options.mode = smoother::PlanningMode::kCosineInterpolation;
      break;
    default:
      out.reason = "unknown planning mode " + std::to_string(static_cast<int>(r.planning_mode()));
      return out;
  }
  m.options.cosine_support = r.cosine_support();
  m.options.sample_period = r.sample_period();
  m.options.sample = true;
  return out;
}

MissionRequest mission_from_idl(const helix::PathRequest& r, const library::MotionLibrary* served,
                                std::size_t max_waypoints) {
  MissionRequest refused;
  const std::string asked = r.library_id().to_string();
  refused.reason = schema_problem(r);
  if (!refused.ok()) {
    return refused;
  }
  if (served == nullptr) {
    refused.reason = "no motion library received yet";
  } else if (!asked.empty() && asked != served->library_id) {
    refused.reason = "library '" + asked + "' is not the one served ('" + served->library_id + "')";
  } else if (r.waypoints_ned().size() > max_waypoints) {
    refused.reason = std::to_string(r.waypoints_ned().size()) + " way-points, at most " +
                     std::to_string(max_waypoints);
  } else {
    return mission_from_idl(r);
  }
  return refused;
}

}  // namespace helix::convert
