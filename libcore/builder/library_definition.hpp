// What a motion library contains (section IV-A of the paper), read from a YAML
// definition file: the trims to solve and the rules that pick the maneuvers between them.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "vehicle/flight_condition.hpp"

namespace helix::builder {

struct DefinitionError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Which way a "fastest turn" trim turns; kNone for a trim with a given turn rate.
enum class FastestTurn { kNone, kRight, kLeft };

struct TrimSpec {
  std::string name;                    // unique, e.g. "level_30", "turn_right_30"
  vehicle::FlightCondition condition;  // speed, climb rate (up +), turn rate (right +), altitude
  FastestTurn fastest_turn = FastestTurn::kNone;  // turn rate searched: the fastest feasible
};

// Rules that generate maneuvers from the solved trims (section IV-A):
enum class ManeuverRule {
  kLevelToSameSpeed,      // each straight-and-level trim to every other trim of its speed, and back
  kLevelSpeedChanges,     // between every two straight-and-level trims of different speeds
  kClimbTurnToLevelTurn,  // each climbing/descending turn to the level turn of its speed and
                          // direction (primitive 3's M_jk)
};

struct ManeuverSpec {
  std::string from;  // trim name
  std::string to;    // trim name
  bool operator==(const ManeuverSpec&) const = default;
};

struct LibraryDefinition {
  std::string library_id;            // e.g. "lynx-paper"
  std::string vehicle_file;          // absolute path (relative entries resolved to the file)
  double n_max = 1.5;                // maneuver load-factor limit (26f)
  double turn_n_max = 1.45;          // load-factor limit of the fastest-turn trims
  bool zero_track_change = true;     // Δχ = 0 on every maneuver (the paper's choice)
  bool zero_altitude_change = true;  // Δz = 0 on maneuvers between two level trims
  bool zero_lateral_change = true;   // Δr·e2 = 0 (in L) on maneuvers between two straight trims
  std::vector<TrimSpec> trims;
  std::vector<ManeuverRule> rules;
  std::vector<ManeuverSpec> maneuvers;  // listed explicitly (e.g. hover <-> slow speed)
};

// Reads a definition; errors name the file and the field (unknown key, missing name,
// duplicate trim, bad number, unknown rule, maneuver naming an unknown trim).
LibraryDefinition load_definition(const std::string& path);
LibraryDefinition parse_definition(const std::string& yaml_text, const std::string& origin,
                                   const std::string& base_dir);

}  // namespace helix::builder
