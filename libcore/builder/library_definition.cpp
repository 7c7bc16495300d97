#include "builder/library_definition.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <set>

#include "config/yaml_fields.hpp"

namespace helix::builder {

namespace {

using Fields = config::YamlFields<DefinitionError>;

void check_keys(const Fields& f, const YAML::Node& node, config::Keys allowed,
                const std::string& where) {
  if (!node.IsMap()) {
    f.fail(where, "expected a mapping");
  }
  f.reject_unknown_keys(node, where, allowed);
}

// A text that must be present and non-empty: "<field>: missing" otherwise.
std::string required_text(const Fields& f, const YAML::Node& node, const std::string& field) {
  std::string text = node ? f.text(node, field) : std::string();
  if (text.empty()) {
    f.fail(field, "missing");
  }
  return text;
}

TrimSpec parse_trim(const Fields& f, const YAML::Node& node, const std::string& where) {
  check_keys(f, node, {"name", "speed", "climb_rate", "turn_rate", "altitude"}, where);
  TrimSpec spec;
  spec.name = required_text(f, node["name"], where + ".name");
  const std::string at = where + " (" + spec.name + ")";
  if (!node["speed"]) {
    f.fail(at + ".speed", "missing");
  }
  spec.condition.speed = f.number(node["speed"], at + ".speed");
  f.optional(node, at, "climb_rate", &spec.condition.climb_rate);
  f.optional(node, at, "altitude", &spec.condition.altitude);
  if (node["turn_rate"]) {
    const auto text = node["turn_rate"].IsScalar() ? node["turn_rate"].Scalar() : std::string();
    if (text == "fastest_right") {
      spec.fastest_turn = FastestTurn::kRight;
    } else if (text == "fastest_left") {
      spec.fastest_turn = FastestTurn::kLeft;
    } else {
      spec.condition.turn_rate = f.number(node["turn_rate"], at + ".turn_rate");
    }
  }
  if (const std::string problem = vehicle::condition_problem(spec.condition); !problem.empty()) {
    f.fail(at, problem);
  }
  return spec;
}

ManeuverRule parse_rule(const Fields& f, const std::string& text, const std::string& field) {
  if (text == "level_to_same_speed") {
    return ManeuverRule::kLevelToSameSpeed;
  }
  if (text == "level_speed_changes") {
    return ManeuverRule::kLevelSpeedChanges;
  }
  if (text == "climb_turn_to_level_turn") {
    return ManeuverRule::kClimbTurnToLevelTurn;
  }
  f.fail(field,
         "unknown rule '" + text +
             "' (known: level_to_same_speed, level_speed_changes, climb_turn_to_level_turn)");
}

}  // namespace

LibraryDefinition parse_definition(const std::string& yaml_text, const std::string& origin,
                                   const std::string& base_dir) {
  const Fields f(origin);
  const YAML::Node root = f.parse(yaml_text, "not valid YAML");
  check_keys(
      f, root,
      {"library_id", "vehicle", "n_max", "turn_n_max", "zero_track_change", "zero_altitude_change",
       "zero_lateral_change", "trims", "maneuver_rules", "maneuvers"},
      "");
  LibraryDefinition def;
  def.library_id = required_text(f, root["library_id"], "library_id");
  if (def.library_id.size() > 64) {
    f.fail("library_id", "longer than 64 characters");
  }
  if (!root["vehicle"]) {
    f.fail("vehicle", "missing (path of the vehicle data file)");
  }
  std::filesystem::path vehicle = f.text(root["vehicle"], "vehicle");
  if (vehicle.is_relative()) {
    vehicle = std::filesystem::path(base_dir) / vehicle;
  }
  def.vehicle_file = vehicle.lexically_normal().string();
  f.optional(root, "", "n_max", &def.n_max);
  if (def.n_max <= 1.0) {
    f.fail("n_max", "must be > 1");
  }
  f.optional(root, "", "turn_n_max", &def.turn_n_max);
  if (def.turn_n_max <= 1.0 || def.turn_n_max > def.n_max) {
    f.fail("turn_n_max", "must be in (1, n_max]");
  }
  f.optional(root, "", "zero_track_change", &def.zero_track_change);
  f.optional(root, "", "zero_lateral_change", &def.zero_lateral_change);
  f.optional(root, "", "zero_altitude_change", &def.zero_altitude_change);
  if (!root["trims"] || !root["trims"].IsSequence() || root["trims"].size() == 0) {
    f.fail("trims", "missing or empty");
  }
  std::set<std::string> names;
  for (std::size_t i = 0; i < root["trims"].size(); ++i) {
    const std::string where = Fields::at("trims", i);
    auto spec = parse_trim(f, root["trims"][i], where);
    if (!names.insert(spec.name).second) {
      f.fail(where + ".name", "duplicate trim '" + spec.name + "'");
    }
    for (const TrimSpec& earlier : def.trims) {
      if (earlier.condition == spec.condition && earlier.fastest_turn == spec.fastest_turn) {
        f.fail(where + " (" + spec.name + ")",
               "the same flight condition as trim '" + earlier.name + "': one trim per condition");
      }
    }
    def.trims.push_back(spec);
  }
  // A map where a list is wanted threw yaml-cpp's InvalidNode on rules[0] (found by fuzzing).
  if (const auto rules = root["maneuver_rules"]) {
    if (!rules.IsSequence()) f.fail("maneuver_rules", "expected a list of rule names");
    for (std::size_t i = 0; i < rules.size(); ++i) {
      def.rules.push_back(parse_rule(f, f.text(rules[i], Fields::at("maneuver_rules", i)),
                                     Fields::at("maneuver_rules", i)));
    }
  }
  if (const auto list = root["maneuvers"]) {
    if (!list.IsSequence()) f.fail("maneuvers", "expected a list of {from, to}");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string where = Fields::at("maneuvers", i);
      check_keys(f, list[i], {"from", "to"}, where);
      ManeuverSpec m;
      m.from = list[i]["from"] ? f.text(list[i]["from"], where + ".from") : "";
      m.to = list[i]["to"] ? f.text(list[i]["to"], where + ".to") : "";
      for (const auto* end : {&m.from, &m.to}) {
        if (names.count(*end) == 0) {
          f.fail(where, "unknown trim '" + *end + "'");
        }
      }
      def.maneuvers.push_back(m);
    }
  }
  return def;
}

LibraryDefinition load_definition(const std::string& path) {
  return parse_definition(config::read_text_file<DefinitionError>(path, "cannot be read"), path,
                          std::filesystem::absolute(path).parent_path().string());
}

}  // namespace helix::builder
