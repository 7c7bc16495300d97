// Library definitions and build tasks: parsing errors name the field, the rules give the
// paper's maneuver set (counted independently), the fastest-turn search brackets the limit,
// edits refuse a primitive that would make the library unsound.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <set>

#include "builder/library_build.hpp"
#include "builder/library_definition.hpp"
#include "builder/library_edit.hpp"
#include "vehicle/vehicle_file.hpp"

namespace hb = helix::builder;

namespace {

const std::string kSource = HELIX_SOURCE_DIR;
const std::string kPaperDefinition = kSource + "/deploy/library/lynx-paper.yaml";

std::string error_of(const std::string& yaml) {
  try {
    hb::parse_definition(yaml, "def.yaml", "/base");
  } catch (const hb::DefinitionError& e) {
    return e.what();
  }
  return "";
}

// Stand-ins for solved trims: only the fields the rules read.
std::vector<helix::library::Trim> trims_of(const hb::LibraryDefinition& def,
                                           const std::set<std::string>& failed = {}) {
  std::vector<helix::library::Trim> trims;
  for (const auto& spec : def.trims) {
    if (failed.count(spec.name) != 0) {
      continue;
    }
    helix::library::Trim t;
    t.name = spec.name;
    t.condition = spec.condition;
    const double rate = spec.fastest_turn == hb::FastestTurn::kRight  ? 0.2
                        : spec.fastest_turn == hb::FastestTurn::kLeft ? -0.2
                                                                      : spec.condition.turn_rate;
    t.condition.turn_rate = rate;
    trims.push_back(t);
  }
  return trims;
}

TEST(Definition, PaperLibraryParses) {
  const auto def = hb::load_definition(kPaperDefinition);
  EXPECT_EQ(def.library_id, "lynx-paper");
  EXPECT_TRUE(std::filesystem::exists(def.vehicle_file)) << def.vehicle_file;
  EXPECT_EQ(def.trims.size(), 28u);
  EXPECT_EQ(def.rules.size(), 3u);
  EXPECT_EQ(def.maneuvers.size(), 2u);
  EXPECT_DOUBLE_EQ(def.n_max, 1.5);
  EXPECT_TRUE(def.zero_track_change);
}

TEST(Definition, ErrorsNameTheField) {
  const std::string head = "library_id: x\nvehicle: v.yaml\n";
  EXPECT_NE(
      error_of(head + "trims: [{name: a, speed: 10}]\ncolour: red\n").find("colour: unknown key"),
      std::string::npos);
  EXPECT_NE(error_of(head + "trims: [{name: a, speed: 10}, {name: a, speed: 20}]\n")
                .find("trims[1].name: duplicate trim 'a'"),
            std::string::npos);
  EXPECT_NE(error_of(head + "trims: [{name: a, speed: 10, climb_rate: 12}]\n")
                .find("trims[0] (a): climb_rate 12 m/s: exceeds speed 10 m/s"),
            std::string::npos);
  EXPECT_NE(error_of(head + "trims: [{name: a, speed: 10, altitude: 20000}]\n")
                .find("trims[0] (a): altitude 20000 m: outside -500..11000 m"),
            std::string::npos)
      << error_of(head + "trims: [{name: a, speed: 10, altitude: 20000}]\n");
  // Was "yaml-cpp: error at line 3, column 16: bad conversion".
  EXPECT_NE(error_of(head + "trims: [{name: [a], speed: 10}]\n")
                .find("def.yaml: trims[0].name: expected a text, got a list or a map"),
            std::string::npos);
  // Found by fuzzing: a map where a list is wanted threw yaml-cpp's "invalid node".
  EXPECT_NE(error_of(head + "trims: [{name: a, speed: 10}]\nmaneuvers: {o: a}\n")
                .find("def.yaml: maneuvers: expected a list of {from, to}"),
            std::string::npos);
  EXPECT_NE(error_of(head + "trims: [{name: a, speed: 10}]\nmaneuver_rules: {level: 1}\n")
                .find("def.yaml: maneuver_rules: expected a list of rule names"),
            std::string::npos);
  // A key that is not a name, and a key given twice: the shared YAML rules (yaml_fields.hpp).
  EXPECT_NE(error_of(head + "? [trims]: 1\n").find("def.yaml: ?: a key that is not a name"),
            std::string::npos);
  EXPECT_NE(error_of(head + "trims: [{name: a, speed: 10}]\nvehicle: w.yaml\n")
                .find("def.yaml: vehicle: duplicate key"),
            std::string::npos);
  EXPECT_NE(error_of("library_id: [x]\nvehicle: v.yaml\ntrims: [{name: a, speed: 10}]\n")
                .find("def.yaml: library_id: expected a text"),
            std::string::npos);
  // Two names for one flight condition would be two trims of one state.
  EXPECT_NE(error_of(head + "trims: [{name: a, speed: 10}, {name: b, speed: 10.0}]\n")
                .find("trims[1] (b): the same flight condition as trim 'a'"),
            std::string::npos);
  EXPECT_NE(error_of(head + "trims: [{name: a, speed: fast}]\n").find("expected a number"),
            std::string::npos);
  EXPECT_NE(error_of(head + "trims: [{name: a, speed: -1}]\n")
                .find("speed -1 m/s: must be a finite number >= 0"),
            std::string::npos);
  EXPECT_NE(error_of(head + "trims: [{name: a, speed: 10}]\nmaneuver_rules: [loops]\n")
                .find("unknown rule 'loops'"),
            std::string::npos);
  EXPECT_NE(error_of(head + "trims: [{name: a, speed: 10}]\nmaneuvers: [{from: a, to: b}]\n")
                .find("unknown trim 'b'"),
            std::string::npos);
  EXPECT_NE(
      error_of(head + "n_max: 0.9\ntrims: [{name: a, speed: 10}]\n").find("n_max: must be > 1"),
      std::string::npos);
  EXPECT_NE(
      error_of("vehicle: v.yaml\ntrims: [{name: a, speed: 10}]\n").find("library_id: missing"),
      std::string::npos);
  const std::string syntax = error_of(head + "trims: [{name: a, speed: 10}\n");
  EXPECT_EQ(syntax.rfind("def.yaml: not valid YAML: ", 0), 0u) << syntax;
  EXPECT_NE(syntax.find("line 4"), std::string::npos) << syntax;
}

TEST(Rules, PaperLibraryHasTheExpectedManeuvers) {
  const auto def = hb::load_definition(kPaperDefinition);
  const auto specs = hb::maneuver_specs(def, trims_of(def));
  // Independent count: 3 speeds x 8 other trims x 2 directions, 3 x 2 speed changes,
  // 3 speeds x 4 climbing/descending turns -> level turn, hover <-> level_10.
  EXPECT_EQ(specs.size(), 3u * 8u * 2u + 6u + 12u + 2u);
  std::set<std::pair<std::string, std::string>> unique;
  for (const auto& s : specs) {
    EXPECT_NE(s.from, s.to);
    EXPECT_TRUE(unique.emplace(s.from, s.to).second) << s.from << "->" << s.to;
  }
  for (const std::string speed : {"10", "20", "30"}) {
    for (const std::string other : {"climb_", "descent_", "turn_right_", "turn_left_",
                                    "climb_turn_right_", "descent_turn_left_"}) {
      EXPECT_TRUE(unique.count({"level_" + speed, other + speed})) << other << speed;
      EXPECT_TRUE(unique.count({other + speed, "level_" + speed})) << other << speed;
    }
    EXPECT_TRUE(unique.count({"climb_turn_right_" + speed, "turn_right_" + speed}));
    EXPECT_TRUE(unique.count({"descent_turn_left_" + speed, "turn_left_" + speed}));
    EXPECT_FALSE(unique.count({"climb_turn_right_" + speed, "turn_left_" + speed}));
  }
  EXPECT_TRUE(unique.count({"level_10", "level_30"}));
  EXPECT_TRUE(unique.count({"level_30", "level_20"}));
  EXPECT_TRUE(unique.count({"hover", "level_10"}));
  EXPECT_FALSE(unique.count({"hover", "level_20"}));
  EXPECT_FALSE(unique.count({"level_10", "turn_right_20"}));
}

TEST(Rules, ManeuversOfAFailedTrimAreLeftOut) {
  const auto def = hb::load_definition(kPaperDefinition);
  const auto specs = hb::maneuver_specs(def, trims_of(def, {"turn_right_20", "hover"}));
  // turn_right_20: 2 level maneuvers + 1 from climb_turn_right_20 + 1 from descent_turn_right_20;
  // hover: 2 explicit.
  EXPECT_EQ(specs.size(), 3u * 8u * 2u + 6u + 12u + 2u - 4u - 2u);
  for (const auto& s : specs) {
    EXPECT_NE(s.from, "turn_right_20");
    EXPECT_NE(s.to, "turn_right_20");
    EXPECT_NE(s.from, "hover");
  }
}

TEST(Assemble, IdsFollowTheOrderAndJoinTrimsByName) {
  const auto def = hb::load_definition(kPaperDefinition);
  auto trims = trims_of(def);
  std::vector<hb::SolvedManeuver> maneuvers{{{"level_20", "turn_right_20"}, {}},
                                            {{"turn_right_20", "level_20"}, {}}};
  const auto lib = hb::assemble_library(def, "lynx", trims, maneuvers);
  ASSERT_EQ(lib.trims.size(), 28u);
  EXPECT_EQ(lib.trims.front().id, 1u);
  EXPECT_EQ(lib.trims.back().id, 28u);
  ASSERT_EQ(lib.maneuvers.size(), 2u);
  EXPECT_EQ(lib.maneuvers[0].id, 1u);
  EXPECT_EQ(lib.find_trim(lib.maneuvers[0].from_trim)->name, "level_20");
  EXPECT_EQ(lib.find_trim(lib.maneuvers[0].to_trim)->name, "turn_right_20");
  EXPECT_EQ(lib.revision, 1u);
  std::vector<hb::SolvedManeuver> dangling{{{"level_20", "nowhere"}, {}}};
  EXPECT_THROW(hb::assemble_library(def, "lynx", trims, dangling), hb::DefinitionError);
}

TEST(FastestTurn, BracketsTheLoadFactorLimit) {
  auto def = hb::parse_definition(
      "library_id: t\nvehicle: " + kSource +
          "/libcore/vehicle/data/lynx.yaml\nturn_n_max: 1.3\n"
          "trims: [{name: turn_right_20, speed: 20, turn_rate: fastest_right}]\n",
      "t.yaml", "/");
  const auto params = helix::vehicle::load_vehicle_file(def.vehicle_file);
  const auto fastest = hb::solve_trim_spec(params, def, 0);
  ASSERT_TRUE(fastest.ok()) << fastest.reason;
  const double rate = fastest.trim.turn_rate();
  EXPECT_GT(rate, 0.0);
  // The trim's turn rate (its condition's) is the one it flies: (alpha omega_body).e3 (24d).
  EXPECT_NEAR((fastest.trim.alpha() * fastest.trim.omega_body).z(), rate, 1e-9);
  EXPECT_LE(fastest.outputs.load_factor, 1.3 + 1e-9);
  // A coordinated turn at load factor n has bank acos(1/n): omega = g tan(bank) / V.
  const double kinematic = helix::vehicle::kStandardGravity * std::tan(std::acos(1.0 / 1.3)) / 20.0;
  EXPECT_NEAR(rate, kinematic, 0.05 * kinematic);
  // Slightly faster is outside the envelope.
  helix::primitives::TrimRequest faster;
  faster.condition = def.trims[0].condition;
  faster.condition.turn_rate = rate * 1.01;
  helix::primitives::TrimSolverOptions options;
  options.limits.n_max = 1.3;
  EXPECT_FALSE(helix::primitives::solve_trim(params, faster, options).ok());
}

// The library server's edits validate what they add: a solved primitive that would make the
// library unsound (here a NaN power, a ΔR that is not a rotation) is refused with the
// validation's reason, and the library is left exactly as it was.
TEST(Edit, RefusesPrimitivesThatWouldMakeTheLibraryUnsound) {
  using Status = hb::EditOutcome::Status;
  helix::library::MotionLibrary lib;
  lib.library_id = "edit";
  helix::primitives::TrimSolution level;
  level.status = helix::primitives::TrimStatus::kFeasible;
  level.trim.condition.speed = 20.0;
  level.trim.v_body = helix::library::Vec3d(20.0, 0.0, 0.0);
  ASSERT_EQ(hb::add_trim(lib, level, "level_20").status, Status::kDone);
  const helix::library::MotionLibrary before = lib;
  const auto expect_refused = [&](const hb::EditOutcome& outcome, const std::string& reason) {
    EXPECT_EQ(outcome.status, Status::kFailed);
    EXPECT_NE(outcome.reason.find(reason), std::string::npos) << outcome.reason;
    EXPECT_EQ(lib, before);
  };

  helix::primitives::TrimSolution nan_power = level;
  nan_power.trim.power_required = std::numeric_limits<double>::quiet_NaN();
  nan_power.trim.condition.speed = 25.0;  // another condition: not the trim already there
  expect_refused(hb::add_trim(lib, nan_power, "broken"),
                 "the solved trim would make the library invalid: trims[1] (id 2 \"broken\"): "
                 "power_required is nan");

  helix::primitives::ManeuverSolution hold;
  hold.status = helix::primitives::ManeuverStatus::kConverged;
  hold.maneuver.from_trim = 1;
  hold.maneuver.to_trim = 1;
  hold.maneuver.duration = 1.0;
  hold.maneuver.verification.passed = true;
  hold.maneuver.delta_rotation = 2.0 * helix::library::Mat3d::Identity();
  expect_refused(hb::add_maneuver(lib, hold),
                 "maneuvers[0] (id 1 \"level_20->level_20\"): delta_rotation is not a rotation");

  hold.maneuver.delta_rotation = helix::library::Mat3d::Identity();
  EXPECT_EQ(hb::add_maneuver(lib, hold).status, Status::kDone);
  EXPECT_EQ(lib.revision, before.revision + 1);
  EXPECT_EQ(lib.maneuvers.size(), 1u);
}

// The same condition under another name is the trim already there, not a second one; a
// condition outside the model's envelope is refused naming the field, before any solve.
TEST(Edit, ATrimConditionIsAddedOnce) {
  using Status = hb::EditOutcome::Status;
  helix::library::MotionLibrary lib;
  helix::primitives::TrimSolution level;
  level.status = helix::primitives::TrimStatus::kFeasible;
  level.trim.condition.speed = 20.0;
  level.trim.v_body = helix::library::Vec3d(20.0, 0.0, 0.0);
  ASSERT_EQ(hb::add_trim(lib, level, "level_20").status, Status::kDone);
  const auto again = hb::check_add_trim(lib, "cruise", level.trim.condition);
  EXPECT_EQ(again.status, Status::kAlreadyPresent);
  EXPECT_EQ(again.primitive_id, lib.trims[0].id);
  EXPECT_NE(again.reason.find("'level_20' has this flight condition"), std::string::npos)
      << again.reason;
  EXPECT_EQ(hb::add_trim(lib, level, "cruise").status, Status::kAlreadyPresent);
  EXPECT_EQ(lib.trims.size(), 1u);

  helix::vehicle::FlightCondition high = level.trim.condition;
  high.altitude = 20000.0;
  const auto refused = hb::check_add_trim(lib, "", high);
  EXPECT_EQ(refused.status, Status::kRejected);
  EXPECT_NE(refused.reason.find("altitude 20000 m"), std::string::npos) << refused.reason;
}

}  // namespace

namespace {

// Between two level trims the builder imposes Δz = 0 (and Δχ = 0): the maneuver, solved and
// re-simulated by CVODE, ends at its start altitude and heading; between two turning trims Δχ
// is left free.
TEST(ManeuverSpec, LevelToTurnKeepsAltitudeAndTrack) {
  auto def = hb::parse_definition("library_id: t\nvehicle: " + kSource +
                                      "/libcore/vehicle/data/lynx.yaml\n"
                                      "trims: [{name: level_30, speed: 30},"
                                      " {name: turn_right_30, speed: 30, turn_rate: 0.2}]\n",
                                  "t.yaml", "/");
  const auto params = helix::vehicle::load_vehicle_file(def.vehicle_file);
  const auto level = hb::solve_trim_spec(params, def, 0);
  const auto turn = hb::solve_trim_spec(params, def, 1);
  ASSERT_TRUE(level.ok() && turn.ok());
  const auto m = hb::solve_maneuver_spec(params, def, level.trim, turn.trim);
  ASSERT_TRUE(m.ok()) << m.reason;
  EXPECT_LT(std::abs(m.maneuver.delta_r_local.z()), 1e-3);
  EXPECT_LT(std::abs(m.maneuver.delta_chi), 1e-3);
  EXPECT_TRUE(m.maneuver.verification.passed);
  EXPECT_LT(m.maneuver.verification.position_error, 0.5);
}

}  // namespace
