// The library's data model and queries (section II-D): exact equality, look-ups by id, name and
// (T_i, T_j), the straight-and-level trim of a speed, fresh ids, and the semantic validation.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "fixtures.hpp"
#include "library/motion_library.hpp"
#include "library/validation.hpp"

namespace helix::library {
namespace {

using fixtures::rotation_z;

Trim make_trim(std::uint32_t id, const std::string& name, Vec3d v_body, double turn_rate = 0.0,
               double climb_rate = 0.0) {
  Trim t;
  t.id = id;
  t.name = name;
  t.v_body = v_body;
  t.condition.speed = v_body.norm();
  t.condition.turn_rate = turn_rate;
  t.condition.climb_rate = climb_rate;
  return t;
}

Maneuver make_maneuver(std::uint32_t id, std::uint32_t from, std::uint32_t to) {
  Maneuver m;
  m.id = id;
  m.name = std::to_string(from) + "->" + std::to_string(to);
  m.from_trim = from;
  m.to_trim = to;
  m.duration = 3.0;
  m.delta_rotation = rotation_z(0.4);
  return m;
}

// Speeds from Pythagorean triples, so that |v_body| is exact: |(16, 0, 12)| = 20.
MotionLibrary query_library() {
  MotionLibrary lib;
  lib.trims = {
      make_trim(4, "hover", Vec3d(0, 0, 0)),
      make_trim(2, "turn_right_20", Vec3d(16, 0, 12), 0.25),
      make_trim(9, "climb_20", Vec3d(16, 0, 12), 0.0, 2.0),
      make_trim(3, "level_20", Vec3d(16, 0, 12)),
      make_trim(6, "level_30", Vec3d(18, 0, 24)),
      make_trim(5, "level_30b", Vec3d(24, 0, 18)),  // a second trim at 30 m/s
      make_trim(7, "level_20.05", Vec3d(20.05, 0, 0)),
  };
  lib.maneuvers = {make_maneuver(10, 3, 2), make_maneuver(12, 2, 3), make_maneuver(11, 3, 6),
                   make_maneuver(13, 3, 6)};
  return lib;
}

TEST(MotionLibrary, EqualityIsFieldByField) {
  const MotionLibrary base = fixtures::awkward_library();
  EXPECT_TRUE(base == fixtures::awkward_library());
  for (const auto& [field, mutate] : fixtures::field_mutations()) {
    MotionLibrary changed = base;
    mutate(changed);
    EXPECT_FALSE(changed == base) << field;
    EXPECT_FALSE(base == changed) << field;
  }
}

TEST(MotionLibrary, EqualityIsThatOfDoubles) {
  MotionLibrary a = query_library();
  MotionLibrary b = a;
  a.trims[0].power_required = 0.0;
  b.trims[0].power_required = -0.0;
  EXPECT_TRUE(a == b);  // IEEE ==: the file keeps the sign (library_file_test)
  b.trims[0].power_required = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(b == b);
}

TEST(MotionLibrary, FindTrimByIdAndName) {
  const MotionLibrary lib = query_library();
  ASSERT_NE(lib.find_trim(3u), nullptr);
  EXPECT_EQ(lib.find_trim(3u)->name, "level_20");
  EXPECT_EQ(lib.find_trim(std::uint32_t{4})->name, "hover");
  EXPECT_EQ(lib.find_trim(1u), nullptr);
  EXPECT_EQ(lib.find_trim(kNoId), nullptr);
  ASSERT_NE(lib.find_trim(std::string("level_30")), nullptr);
  EXPECT_EQ(lib.find_trim(std::string("level_30"))->id, 6u);
  EXPECT_EQ(lib.find_trim(std::string("level_3")), nullptr);
  EXPECT_EQ(lib.find_trim(std::string("")), nullptr);
  EXPECT_EQ(lib.find_trim(std::string("LEVEL_30")), nullptr);
  EXPECT_EQ(MotionLibrary{}.find_trim(1u), nullptr);
  EXPECT_EQ(MotionLibrary{}.find_trim(std::string("hover")), nullptr);
}

TEST(MotionLibrary, FindReturnsPointersIntoTheLibrary) {
  const MotionLibrary lib = query_library();
  EXPECT_EQ(lib.find_trim(6u), &lib.trims[4]);
  EXPECT_EQ(lib.find_maneuver(12u), &lib.maneuvers[1]);
}

TEST(MotionLibrary, FindManeuverByIdAndTrims) {
  const MotionLibrary lib = query_library();
  ASSERT_NE(lib.find_maneuver(11u), nullptr);
  EXPECT_EQ(lib.find_maneuver(11u)->to_trim, 6u);
  EXPECT_EQ(lib.find_maneuver(99u), nullptr);

  ASSERT_NE(lib.find_maneuver(3u, 2u), nullptr);
  EXPECT_EQ(lib.find_maneuver(3u, 2u)->id, 10u);
  ASSERT_NE(lib.find_maneuver(2u, 3u), nullptr);  // the direction matters
  EXPECT_EQ(lib.find_maneuver(2u, 3u)->id, 12u);
  EXPECT_EQ(lib.find_maneuver(3u, 6u)->id, 11u);  // the first of two in storage order
  EXPECT_EQ(lib.find_maneuver(6u, 3u), nullptr);
  EXPECT_EQ(lib.find_maneuver(3u, 3u), nullptr);
  EXPECT_EQ(lib.find_maneuver(kNoId, kNoId), nullptr);
}

TEST(MotionLibrary, FindStraightLevel) {
  const MotionLibrary lib = query_library();
  // Turning and climbing trims at 20 m/s come first in storage but are not straight and level.
  ASSERT_NE(lib.find_straight_level(20.0), nullptr);
  EXPECT_EQ(lib.find_straight_level(20.0)->name, "level_20");
  EXPECT_EQ(lib.find_straight_level(20.0 + 5e-7)->name, "level_20");
  EXPECT_EQ(lib.find_straight_level(20.0 - 5e-7)->name, "level_20");
  EXPECT_EQ(lib.find_straight_level(20.0 + 2e-6), nullptr);  // default tolerance 1e-6
  EXPECT_EQ(lib.find_straight_level(20.01), nullptr);
  EXPECT_EQ(lib.find_straight_level(20.01, 0.02)->name, "level_20");
  // Within tolerance of two trims: the closer one (20.05 is 0.01 from 20.04, 20 is 0.04).
  EXPECT_EQ(lib.find_straight_level(20.04, 0.1)->name, "level_20.05");
  EXPECT_EQ(lib.find_straight_level(20.01, 0.1)->name, "level_20");
  // Two trims at exactly 30 m/s: the first in storage order.
  EXPECT_EQ(lib.find_straight_level(30.0)->name, "level_30");
  EXPECT_EQ(lib.find_straight_level(0.0)->name, "hover");
  EXPECT_EQ(lib.find_straight_level(25.0, 1.0), nullptr);
  EXPECT_EQ(MotionLibrary{}.find_straight_level(20.0), nullptr);
}

TEST(MotionLibrary, FindStraightLevelUsesTheTrimsVelocity) {
  MotionLibrary lib;
  Trim t = make_trim(1, "level_20", Vec3d(16, 0, 12));
  t.condition.speed = 25.0;  // what was asked; the solved velocity says 20
  lib.trims = {t};
  EXPECT_NE(lib.find_straight_level(20.0), nullptr);
  EXPECT_EQ(lib.find_straight_level(25.0), nullptr);
}

TEST(MotionLibrary, NextIds) {
  MotionLibrary lib;
  EXPECT_EQ(lib.next_trim_id(), 1u);
  EXPECT_EQ(lib.next_maneuver_id(), 1u);
  lib = query_library();
  EXPECT_EQ(lib.next_trim_id(), 10u);      // ids 4 2 9 3 6 5 7
  EXPECT_EQ(lib.next_maneuver_id(), 14u);  // ids 10 12 11 13
  lib.trims[1].id = 0xFFFFFFFEu;
  EXPECT_EQ(lib.next_trim_id(), 0xFFFFFFFFu);
  lib.trims[1].id = 0xFFFFFFFFu;
  EXPECT_THROW(lib.next_trim_id(), std::overflow_error);  // never wraps to kNoId
  lib.maneuvers[0].id = 0xFFFFFFFFu;
  EXPECT_THROW(lib.next_maneuver_id(), std::overflow_error);
}

// Validation: each case breaks one thing and expects exactly one problem naming it.
class Validate : public ::testing::Test {
 protected:
  MotionLibrary lib = query_library();

  void expect_one_problem(const std::string& where, const std::string& what) {
    const std::vector<std::string> problems = validate_library(lib);
    ASSERT_EQ(problems.size(), 1u) << ::testing::PrintToString(problems);
    EXPECT_NE(problems[0].find(where), std::string::npos) << problems[0];
    EXPECT_NE(problems[0].find(what), std::string::npos) << problems[0];
  }
};

TEST_F(Validate, SoundLibrariesHaveNoProblems) {
  EXPECT_TRUE(validate_library(lib).empty()) << ::testing::PrintToString(validate_library(lib));
  EXPECT_TRUE(validate_library(MotionLibrary{}).empty());
  EXPECT_TRUE(validate_library(fixtures::awkward_library()).empty())
      << ::testing::PrintToString(validate_library(fixtures::awkward_library()));
  EXPECT_TRUE(validate_library(fixtures::small_library()).empty());
}

TEST_F(Validate, DanglingTrimIds) {
  lib.maneuvers[2].from_trim = 42;
  expect_one_problem("maneuvers[2] (id 11", "from_trim 42 is not a trim of the library");
  lib.maneuvers[2].from_trim = 3;
  lib.maneuvers[3].to_trim = kNoId;
  expect_one_problem("maneuvers[3] (id 13", "to_trim 0 is not a trim");
  lib.maneuvers[3].to_trim = 6;
  lib.trims.erase(lib.trims.begin() + 4);  // level_30, id 6: maneuvers 11 and 13 dangle
  EXPECT_EQ(validate_library(lib).size(), 2u);
}

TEST_F(Validate, DuplicateIds) {
  lib.trims[6].id = 3;
  expect_one_problem("trims[6] (id 3 \"level_20.05\")", "duplicate trim id 3 (also trims[3])");
  lib.trims[6].id = 7;
  lib.maneuvers[3].id = 10;
  expect_one_problem("maneuvers[3]", "duplicate maneuver id 10 (also maneuvers[0])");
  lib.maneuvers[3].id = 3;  // a maneuver may share a number with a trim: ids are per kind
  EXPECT_TRUE(validate_library(lib).empty());
}

TEST_F(Validate, NoIdIsNotAnId) {
  lib.trims[0].id = kNoId;
  expect_one_problem("trims[0]", "id is 0");
  lib.trims[0].id = 4;
  lib.maneuvers[1].id = kNoId;
  expect_one_problem("maneuvers[1]", "id is 0");
}

TEST_F(Validate, NonFiniteNumbers) {
  lib.maneuvers[1].duration = std::numeric_limits<double>::quiet_NaN();
  expect_one_problem("maneuvers[1]", "duration is nan");
  lib.maneuvers[1].duration = 3.0;
  lib.trims[2].omega_body.y() = -std::numeric_limits<double>::infinity();
  expect_one_problem("trims[2]", "omega_body.y is -inf");
  lib.trims[2].omega_body.y() = 0.0;
  lib.trims[5].report.solve_time = std::numeric_limits<double>::quiet_NaN();
  expect_one_problem("trims[5]", "report.solve_time is nan");
  lib.trims[5].report.solve_time = 0.0;
  lib.maneuvers[0].samples = {fixtures::sample(0.0, 1.0), fixtures::sample(1.0, 1.0)};
  lib.maneuvers[0].samples[1].controls.theta0_tr = std::numeric_limits<double>::quiet_NaN();
  expect_one_problem("maneuvers[0] (id 10 \"3->2\").samples[1]", "controls.theta0_tr is nan");
  lib.maneuvers[0].samples[1].controls.theta0_tr = 0.0;
  lib.maneuvers[2].verification.track_error = std::numeric_limits<double>::infinity();
  expect_one_problem("maneuvers[2]", "verification.track_error is inf");
}

TEST_F(Validate, NegativeMagnitudes) {
  lib.maneuvers[0].duration = -1.0;
  expect_one_problem("maneuvers[0]", "duration is negative");
  lib.maneuvers[0].duration = 3.0;
  lib.trims[0].report.iterations = -1;
  expect_one_problem("trims[0]", "report.iterations is negative");
  lib.trims[0].report.iterations = 0;
  lib.maneuvers[0].n_max = 0.0;
  expect_one_problem("maneuvers[0]", "n_max is not positive");
}

TEST_F(Validate, DeltaRotationMustBeARotation) {
  lib.maneuvers[1].delta_rotation = 1.001 * rotation_z(0.4);
  expect_one_problem("maneuvers[1]", "delta_rotation is not a rotation");
  Mat3d reflection = Mat3d::Identity();
  reflection(2, 2) = -1.0;  // orthonormal, det -1
  lib.maneuvers[1].delta_rotation = reflection;
  expect_one_problem("maneuvers[1]", "det = -1");
  lib.maneuvers[1].delta_rotation = Mat3d::Zero();
  expect_one_problem("maneuvers[1]", "non-orthonormal");
  // A rotation assembled by a solver carries rounding: 1e-12 off is still a rotation.
  lib.maneuvers[1].delta_rotation = rotation_z(0.4);
  lib.maneuvers[1].delta_rotation(0, 1) += 1e-12;
  EXPECT_TRUE(validate_library(lib).empty());
  lib.maneuvers[1].delta_rotation(0, 1) += 1e-8;
  expect_one_problem("maneuvers[1]", "delta_rotation is not a rotation");
}

TEST_F(Validate, SampleTimes) {
  Maneuver& m = lib.maneuvers[0];  // duration 3
  m.samples = {fixtures::sample(0.0, 1.0), fixtures::sample(1.5, 1.0), fixtures::sample(1.5, 2.0),
               fixtures::sample(3.0, 1.0)};
  EXPECT_TRUE(validate_library(lib).empty());  // equal times allowed (control jumps)
  m.samples[2].t = 1.4;
  expect_one_problem("samples[2]", "is before the previous sample");
  m.samples[2].t = 1.5;
  m.samples[3].t = 3.0 + 1e-6;
  expect_one_problem("samples[3]", "is after the duration 3");
  m.samples[3].t = 3.0 * (1 + 1e-12);  // rounding of the grid sum: accepted
  EXPECT_TRUE(validate_library(lib).empty());
  m.samples[0].t = -0.5;
  expect_one_problem("samples[0]", "t is negative");
}

TEST_F(Validate, NamesAreUtf8) {
  lib.trims[1].name = "bad\xFF";
  expect_one_problem("trims[1] (id 2 <not UTF-8>)", "name is not valid UTF-8");
  lib.trims[1].name = "\xC0\xAF";  // overlong '/'
  expect_one_problem("trims[1]", "name is not valid UTF-8");
  lib.trims[1].name = "\xED\xA0\x80";  // surrogate U+D800
  expect_one_problem("trims[1]", "name is not valid UTF-8");
  lib.trims[1].name = "\xF4\x90\x80\x80";  // U+110000
  expect_one_problem("trims[1]", "name is not valid UTF-8");
  lib.trims[1].name = "\xE2\x86";  // cut short
  expect_one_problem("trims[1]", "name is not valid UTF-8");
  lib.trims[1].name = "vol \xC3\xA0 30 \xE2\x86\x92 \xF0\x9F\x9A\x81";
  EXPECT_TRUE(validate_library(lib).empty());
  lib.library_id = "\x80";
  expect_one_problem("library", "library_id is not valid UTF-8");
  lib.library_id = "";
  lib.vehicle_name = "\xFE";
  expect_one_problem("library", "vehicle_name is not valid UTF-8");
}

TEST_F(Validate, ListsEveryProblem) {
  lib.trims[0].id = kNoId;
  lib.trims[1].load_factor = std::numeric_limits<double>::quiet_NaN();
  lib.maneuvers[0].to_trim = 77;
  lib.maneuvers[1].duration = -2.0;
  EXPECT_EQ(validate_library(lib).size(), 4u);
}

}  // namespace
}  // namespace helix::library
