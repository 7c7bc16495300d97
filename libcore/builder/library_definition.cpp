#include "builder/library_definition.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace helix::builder {

namespace {

[[noreturn]] void fail(const std::string& origin, const std::string& field,
                       const std::string& why) {
  throw DefinitionError(origin + ": " + field + ": " + why);
}

void check_keys(const YAML::Node& node, const std::set<std::string>& allowed,
                const std::string& origin, const std::string& where) {
  if (!node.IsMap()) {
    fail(origin, where, "expected a mapping");
  }
  for (const auto& kv : node) {
    const auto key = kv.first.as<std::string>();
    if (allowed.count(key) == 0) {
      fail(origin, where.empty() ? key : where + "." + key, "unknown key");
    }
  }
}

double number(const YAML::Node& node, const std::string& origin, const std::string& field) {
  double value = 0.0;
  try {
    value = node.as<double>();
  } catch (const YAML::Exception&) {
    fail(origin, field, "expected a number, got '" + node.as<std::string>("?") + "'");
  }
  if (!std::isfinite(value)) {
    fail(origin, field, "must be finite");
  }
  return value;
}

TrimSpec parse_trim(const YAML::Node& node, const std::string& origin, const std::string& where) {
  check_keys(node, {"name", "speed", "climb_rate", "turn_rate", "altitude"}, origin, where);
  TrimSpec spec;
  if (!node["name"] || node["name"].as<std::string>().empty()) {
    fail(origin, where + ".name", "missing");
  }
  spec.name = node["name"].as<std::string>();
  const std::string at = where + " (" + spec.name + ")";
  if (!node["speed"]) {
    fail(origin, at + ".speed", "missing");
  }
  spec.condition.speed = number(node["speed"], origin, at + ".speed");
  if (spec.condition.speed < 0.0) {
    fail(origin, at + ".speed", "must be >= 0 m/s");
  }
  if (node["climb_rate"]) {
    spec.condition.climb_rate = number(node["climb_rate"], origin, at + ".climb_rate");
  }
  if (std::abs(spec.condition.climb_rate) > spec.condition.speed && spec.condition.speed > 0.0) {
    fail(origin, at + ".climb_rate", "|climb_rate| must not exceed speed");
  }
  if (node["altitude"]) {
    spec.condition.altitude = number(node["altitude"], origin, at + ".altitude");
  }
  if (node["turn_rate"]) {
    const auto text = node["turn_rate"].as<std::string>();
    if (text == "fastest_right") {
      spec.fastest_turn = FastestTurn::kRight;
    } else if (text == "fastest_left") {
      spec.fastest_turn = FastestTurn::kLeft;
    } else {
      spec.condition.turn_rate = number(node["turn_rate"], origin, at + ".turn_rate");
    }
  }
  return spec;
}

ManeuverRule parse_rule(const std::string& text, const std::string& origin,
                        const std::string& field) {
  if (text == "level_to_same_speed") {
    return ManeuverRule::kLevelToSameSpeed;
  }
  if (text == "level_speed_changes") {
    return ManeuverRule::kLevelSpeedChanges;
  }
  if (text == "climb_turn_to_level_turn") {
    return ManeuverRule::kClimbTurnToLevelTurn;
  }
  fail(origin, field,
       "unknown rule '" + text +
           "' (known: level_to_same_speed, level_speed_changes, climb_turn_to_level_turn)");
}

}  // namespace

LibraryDefinition parse_definition(const std::string& yaml_text, const std::string& origin,
                                   const std::string& base_dir) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    fail(origin, "line " + std::to_string(e.mark.line + 1), e.msg);
  }
  check_keys(
      root,
      {"library_id", "vehicle", "n_max", "turn_n_max", "zero_track_change", "zero_altitude_change",
       "zero_lateral_change", "trims", "maneuver_rules", "maneuvers"},
      origin, "");
  LibraryDefinition def;
  if (!root["library_id"] || root["library_id"].as<std::string>().empty()) {
    fail(origin, "library_id", "missing");
  }
  def.library_id = root["library_id"].as<std::string>();
  if (def.library_id.size() > 64) {
    fail(origin, "library_id", "longer than 64 characters");
  }
  if (!root["vehicle"]) {
    fail(origin, "vehicle", "missing (path of the vehicle data file)");
  }
  std::filesystem::path vehicle = root["vehicle"].as<std::string>();
  if (vehicle.is_relative()) {
    vehicle = std::filesystem::path(base_dir) / vehicle;
  }
  def.vehicle_file = vehicle.lexically_normal().string();
  if (root["n_max"]) {
    def.n_max = number(root["n_max"], origin, "n_max");
  }
  if (def.n_max <= 1.0) {
    fail(origin, "n_max", "must be > 1");
  }
  if (root["turn_n_max"]) {
    def.turn_n_max = number(root["turn_n_max"], origin, "turn_n_max");
  }
  if (def.turn_n_max <= 1.0 || def.turn_n_max > def.n_max) {
    fail(origin, "turn_n_max", "must be in (1, n_max]");
  }
  if (root["zero_track_change"]) {
    def.zero_track_change = root["zero_track_change"].as<bool>();
  }
  if (root["zero_lateral_change"]) {
    def.zero_lateral_change = root["zero_lateral_change"].as<bool>();
  }
  if (root["zero_altitude_change"]) {
    def.zero_altitude_change = root["zero_altitude_change"].as<bool>();
  }
  if (!root["trims"] || !root["trims"].IsSequence() || root["trims"].size() == 0) {
    fail(origin, "trims", "missing or empty");
  }
  std::set<std::string> names;
  for (std::size_t i = 0; i < root["trims"].size(); ++i) {
    auto spec = parse_trim(root["trims"][i], origin, "trims[" + std::to_string(i) + "]");
    if (!names.insert(spec.name).second) {
      fail(origin, "trims[" + std::to_string(i) + "].name", "duplicate trim '" + spec.name + "'");
    }
    def.trims.push_back(spec);
  }
  if (const auto rules = root["maneuver_rules"]) {
    for (std::size_t i = 0; i < rules.size(); ++i) {
      def.rules.push_back(parse_rule(rules[i].as<std::string>(), origin,
                                     "maneuver_rules[" + std::to_string(i) + "]"));
    }
  }
  if (const auto list = root["maneuvers"]) {
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string where = "maneuvers[" + std::to_string(i) + "]";
      check_keys(list[i], {"from", "to"}, origin, where);
      ManeuverSpec m;
      m.from = list[i]["from"].as<std::string>("");
      m.to = list[i]["to"].as<std::string>("");
      for (const auto* end : {&m.from, &m.to}) {
        if (names.count(*end) == 0) {
          fail(origin, where, "unknown trim '" + *end + "'");
        }
      }
      def.maneuvers.push_back(m);
    }
  }
  return def;
}

LibraryDefinition load_definition(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw DefinitionError(path + ": cannot be read");
  }
  std::stringstream text;
  text << in.rdbuf();
  return parse_definition(text.str(), path, std::filesystem::absolute(path).parent_path().string());
}

}  // namespace helix::builder
