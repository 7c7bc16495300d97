// Mission file parsing (yaml-cpp), with errors naming the file and the field.
#include "smoother/mission_file.hpp"

#include <yaml-cpp/yaml.h>

#include "config/yaml_fields.hpp"

namespace helix::smoother {
namespace {

using Fields = config::YamlFields<MissionFileError>;

}  // namespace

Strategy parse_strategy(const std::string& text) {
  if (text == "time" || text == "minimum_time") return Strategy::kMinimumTime;
  if (text == "deviation" || text == "minimum_deviation") return Strategy::kMinimumDeviation;
  throw MissionFileError("strategy: expected time or deviation, got '" + text + "'");
}

PlanningMode parse_mode(const std::string& text) {
  if (text == "compatibilized") return PlanningMode::kCompatibilized;
  if (text == "instant") return PlanningMode::kInstantSwitch;
  if (text == "cosine") return PlanningMode::kCosineInterpolation;
  throw MissionFileError("mode: expected compatibilized, instant or cosine, got '" + text + "'");
}

Mission MissionFile::mission() const {
  Mission m;
  m.waypoints_ned = waypoints_ned;
  m.speeds = speeds;
  m.initial_speed = initial_speed;
  m.final_speed = final_speed;
  m.hover_start = hover_start;
  m.hover_end = hover_end;
  m.hover_time = hover_time;
  return m;
}

MissionFile parse_mission(const std::string& yaml_text, const std::string& origin) {
  const Fields f(origin);
  const YAML::Node root = f.parse(yaml_text, "not valid YAML");
  if (!root.IsMap()) throw MissionFileError(origin + ": expected a map of mission fields");
  MissionFile m;
  for (const auto& item : root) {
    const std::string key = item.first.as<std::string>();
    const YAML::Node& v = item.second;
    if (key == "name") {
      m.name = f.text(v, key);
    } else if (key == "waypoints") {
      if (!v.IsSequence()) f.fail(key, "expected a list of [north, east, down]");
      for (std::size_t i = 0; i < v.size(); ++i) {
        const std::string field = Fields::at(key, i);
        if (!v[i].IsSequence() || v[i].size() != 3) {
          f.fail(field, "expected 3 numbers [north, east, down]");
        }
        m.waypoints_ned.emplace_back(f.number(v[i][0], Fields::at(field, 0)),
                                     f.number(v[i][1], Fields::at(field, 1)),
                                     f.number(v[i][2], Fields::at(field, 2)));
      }
    } else if (key == "speeds") {
      if (v.IsScalar()) {
        m.speeds.push_back(f.number(v, key));
      } else if (v.IsSequence()) {
        for (std::size_t i = 0; i < v.size(); ++i)
          m.speeds.push_back(f.number(v[i], Fields::at(key, i)));
      } else {
        f.fail(key, "expected a number or a list of numbers (m/s)");
      }
    } else if (key == "initial_speed") {
      m.initial_speed = f.number(v, key);
    } else if (key == "final_speed") {
      m.final_speed = f.number(v, key);
    } else if (key == "hover_start") {
      m.hover_start = f.boolean(v, key);
    } else if (key == "hover_end") {
      m.hover_end = f.boolean(v, key);
    } else if (key == "hover_time") {
      m.hover_time = f.number(v, key);
    } else if (key == "strategy") {
      try {
        m.options.strategy = parse_strategy(f.text(v, key));
      } catch (const MissionFileError& e) {
        throw MissionFileError(origin + ": " + e.what());
      }
    } else if (key == "mode") {
      try {
        m.options.mode = parse_mode(f.text(v, key));
      } catch (const MissionFileError& e) {
        throw MissionFileError(origin + ": " + e.what());
      }
    } else if (key == "cosine_support") {
      m.options.cosine_support = f.number(v, key);
    } else if (key == "sample_period") {
      m.options.sample_period = f.number(v, key);
      if (!(m.options.sample_period > 0.0)) f.fail(key, "must be > 0");
    } else {
      f.fail(key, "unknown field");
    }
  }
  if (m.waypoints_ned.size() < 2) f.fail("waypoints", "need at least 2 way-points");
  const std::size_t segments = m.waypoints_ned.size() - 1;
  if (m.speeds.size() == 1 && segments > 1) m.speeds.assign(segments, m.speeds[0]);
  if (m.speeds.size() != segments) {
    f.fail("speeds", "expected " + std::to_string(segments) + " speeds (one per segment), got " +
                         std::to_string(m.speeds.size()));
  }
  return m;
}

MissionFile load_mission_file(const std::string& path) {
  return parse_mission(config::read_text_file<MissionFileError>(path, "cannot open"), path);
}

}  // namespace helix::smoother
