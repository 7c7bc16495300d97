// The YAML field mechanics the loaders share (libcore/config/yaml_fields.hpp): every failure
// reads "<file>: <field>: <problem>", written out here in full.
#include "config/yaml_fields.hpp"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace helix::config {
namespace {

struct TestError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

using Fields = YamlFields<TestError>;

template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const TestError& e) {
    return e.what();
  }
  return "no error";
}

TEST(YamlFields, FieldPaths) {
  EXPECT_EQ(Fields::join("", "mass"), "mass");
  EXPECT_EQ(Fields::join("main_rotor", "radius"), "main_rotor.radius");
  EXPECT_EQ(Fields::at("trims", 3), "trims[3]");
  EXPECT_EQ(Fields::at(Fields::at("waypoints", 1), 2), "waypoints[1][2]");
}

TEST(YamlFields, FailNamesTheFileAndTheField) {
  const Fields f("a.yaml");
  EXPECT_EQ(f.origin(), "a.yaml");
  EXPECT_EQ(error_of([&] { f.fail("n_max", "must be > 1"); }), "a.yaml: n_max: must be > 1");
}

TEST(YamlFields, UnknownKeys) {
  const Fields f("a.yaml");
  const YAML::Node node = YAML::Load("{speed: 1, colour: red}");
  EXPECT_EQ(error_of([&] {
              f.reject_unknown_keys(node, "trims[0]", {"speed", "name"});
            }),
            "a.yaml: trims[0].colour: unknown key");
  EXPECT_EQ(error_of([&] {
              f.reject_unknown_keys(node, "", {"speed", "name"}, UnknownKey::kNameAndAllowed);
            }),
            "a.yaml: colour: unknown key (expected one of: speed, name)");
  EXPECT_EQ(error_of([&] { f.reject_unknown_keys(node, "", {"speed", "colour"}); }), "no error");
}

TEST(YamlFields, Texts) {
  const Fields f("m.yaml");
  EXPECT_EQ(f.text(YAML::Load("lynx-1"), "name"), "lynx-1");
  EXPECT_EQ(error_of([&] { f.text(YAML::Load("[a, b]"), "name"); }),
            "m.yaml: name: expected a text, got a list or a map");
  EXPECT_EQ(error_of([&] { f.text(YAML::Load("{a: 1}"), "name"); }),
            "m.yaml: name: expected a text, got a list or a map");
  EXPECT_EQ(error_of([&] { f.text(YAML::Load("name:")["name"], "name"); }),
            "m.yaml: name: empty (expected a text)");
}

TEST(YamlFields, Numbers) {
  const Fields f("m.yaml");
  EXPECT_EQ(f.number(YAML::Load("-2.5e3"), "x"), -2500.0);
  EXPECT_EQ(error_of([&] { f.number(YAML::Load("fast"), "speed"); }),
            "m.yaml: speed: expected a number, got 'fast'");
  EXPECT_EQ(error_of([&] { f.number(YAML::Load("[1, 2]"), "speed"); }),
            "m.yaml: speed: expected a number");
  EXPECT_EQ(error_of([&] { f.number(YAML::Load(".nan"), "speed"); }),
            "m.yaml: speed: must be finite");
  EXPECT_EQ(error_of([&] { f.number(YAML::Load("-.inf"), "speed"); }),
            "m.yaml: speed: must be finite");
}

TEST(YamlFields, ConversionsAndBooleans) {
  const Fields f("s.yaml");
  EXPECT_EQ(f.as<int>(YAML::Load("42"), "seed", "wrong type"), 42);
  EXPECT_EQ(error_of([&] { f.as<int>(YAML::Load("abc"), "seed", "wrong type"); }),
            "s.yaml: seed: wrong type");
  EXPECT_TRUE(f.boolean(YAML::Load("true"), "hover_start"));
  EXPECT_FALSE(f.boolean(YAML::Load("false"), "hover_start"));
  EXPECT_EQ(error_of([&] { f.boolean(YAML::Load("maybe"), "hover_start"); }),
            "s.yaml: hover_start: expected true or false");
}

TEST(YamlFields, OptionalFieldsKeepTheirDefaultWhenAbsent) {
  const Fields f("d.yaml");
  const YAML::Node root = YAML::Load("{n_max: 2.5, hover: true, bad: x}");
  double n_max = 1.5;
  double turn_n_max = 1.2;
  bool hover = false;
  f.optional(root, "", "n_max", &n_max);
  f.optional(root, "", "turn_n_max", &turn_n_max);
  f.optional(root, "", "hover", &hover);
  EXPECT_EQ(n_max, 2.5);
  EXPECT_EQ(turn_n_max, 1.2);
  EXPECT_TRUE(hover);
  EXPECT_EQ(error_of([&] { f.optional(root, "trims[0]", "bad", &n_max); }),
            "d.yaml: trims[0].bad: expected a number, got 'x'");
  EXPECT_EQ(error_of([&] { f.optional(root, "", "bad", &hover); }),
            "d.yaml: bad: expected true or false");
}

TEST(YamlFields, ParseAndReadFile) {
  const Fields f("bad.yaml");
  EXPECT_EQ(f.parse("a: 1", "not valid YAML")["a"].as<int>(), 1);
  const std::string syntax = error_of([&] { f.parse("{a: [1,", "not valid YAML"); });
  EXPECT_EQ(syntax.rfind("bad.yaml: not valid YAML: ", 0), 0u) << syntax;
  EXPECT_EQ(error_of([] { read_text_file<TestError>("/nonexistent/x.yaml", "cannot open"); }),
            "/nonexistent/x.yaml: cannot open");
}

// yaml-cpp keeps both entries of a repeated key and a look-up finds the first: the second list
// of way-points, or a repeated vehicle field, would be silently dropped (issue 14, defect 7).
TEST(YamlFields, DuplicateKeysAreRefusedAnywhere) {
  const Fields f("m.yaml");
  EXPECT_EQ(error_of([&] { f.parse("waypoints: [1]\nspeeds: 2\nwaypoints: [3]", "bad"); }),
            "m.yaml: waypoints: duplicate key");
  EXPECT_EQ(error_of([&] { f.parse("main_rotor: {radius: 6.4, chord: 0.4, radius: 7}", "bad"); }),
            "m.yaml: main_rotor.radius: duplicate key");
  EXPECT_EQ(error_of([&] { f.parse("trims:\n  - {name: a}\n  - {name: b, name: c}", "bad"); }),
            "m.yaml: trims[1].name: duplicate key");
  EXPECT_EQ(error_of([&] { f.parse("a: {x: 1}\nb: {x: 1}", "bad"); }), "no error");
}

// Found by fuzzing the vehicle file and the simulator configuration: a key that is a map, a list
// or nothing threw yaml-cpp's "bad conversion" (no file, no field) out of every loader, and the
// fuzzers' processes terminated. Now it is the file's error, at the key's place.
TEST(YamlFields, KeysThatAreNotNamesAreRefused) {
  const Fields f("v.yaml");
  EXPECT_EQ(error_of([&] { f.parse("main_rotor:\n  ? {a: 1}\n  : 2", "bad"); }),
            "v.yaml: main_rotor.?: a key that is not a name (a list, a map or nothing)");
  EXPECT_EQ(error_of([&] { f.parse("? [1, 2]\n: x", "bad"); }),
            "v.yaml: ?: a key that is not a name (a list, a map or nothing)");
  EXPECT_EQ(error_of([&] { f.parse("trims:\n  - {: 1}", "bad"); }),
            "v.yaml: trims[0].?: a key that is not a name (a list, a map or nothing)");
}

// A file that might never end is refused before it is read: a device such as /dev/zero (read
// until the kernel killed the process, 24 GB, issue 14 defect 2), a FIFO, a folder; and a
// regular file above the documented 16 MiB.
TEST(YamlFields, EndlessOrHugeFilesAreRefusedBeforeReading) {
  EXPECT_EQ(error_of([] { read_text_file<TestError>("/dev/zero", "cannot open"); }),
            "/dev/zero: not a regular file");
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("helix-yaml-fields-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string fifo = (dir / "fifo.yaml").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(error_of([&] { read_text_file<TestError>(fifo, "cannot open"); }),
            fifo + ": not a regular file");
  EXPECT_EQ(error_of([&] { read_text_file<TestError>(dir.string(), "cannot open"); }),
            dir.string() + ": not a regular file");
  const std::string big = (dir / "big.yaml").string();
  {
    std::ofstream out(big);
    out << "a: 1\n";
  }
  std::filesystem::resize_file(big, kMaxTextFileBytes + 1);
  EXPECT_EQ(error_of([&] { read_text_file<TestError>(big, "cannot open"); }),
            big + ": larger than 16 MiB");
  std::filesystem::resize_file(big, kMaxTextFileBytes);
  EXPECT_EQ(read_text_file<TestError>(big, "cannot open").size(), kMaxTextFileBytes);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace helix::config
