// Vehicle data files: the shipped files load, derived rotor numbers match hand calculation
// from the raw file values, and every kind of bad file is rejected naming the field.
#include "vehicle/vehicle_file.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>

#include "test_support.hpp"

namespace helix::vehicle {
namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

double raw(const YAML::Node& root, const std::string& section, const std::string& key) {
  return root[section][key]["value"].as<double>();
}

TEST(VehicleFile, ShippedFilesLoad) {
  EXPECT_EQ(test::lynx().name, "Westland Lynx");
  EXPECT_EQ(test::uh60a().name, "UH-60A");
  EXPECT_NEAR(test::lynx().mass, 4313.7, 1e-9);
  // 16000 lb -> kg, 26.83 ft -> m, 4659 slug ft^2 -> kg m^2 (conversion factors by hand).
  EXPECT_NEAR(test::uh60a().mass, 16000 * 0.45359237, 1e-6);
  EXPECT_NEAR(test::uh60a().main_rotor.radius, 26.83 * 0.3048, 1e-9);
  EXPECT_NEAR(test::uh60a().inertia(0, 0), 4659 * 14.59390294 * 0.3048 * 0.3048, 1e-3);
  EXPECT_NEAR(test::uh60a().main_rotor.shaft_tilt, 3.0 * M_PI / 180.0, 1e-12);
}

TEST(VehicleFile, LynxLockNumberAndFlapFrequencyMatchHandCalculation) {
  const YAML::Node root = YAML::LoadFile(test::data_path("lynx.yaml"));
  const double a0 = raw(root, "main_rotor", "lift_slope");
  const double c = raw(root, "main_rotor", "chord");
  const double r = raw(root, "main_rotor", "radius");
  const double ib = raw(root, "main_rotor", "flap_inertia");
  const double kb = raw(root, "main_rotor", "flap_spring");
  const double om = raw(root, "main_rotor", "omega");
  const double gamma = 1.225 * a0 * c * std::pow(r, 4) / ib;
  const double lb2 = 1.0 + kb / (ib * om * om);
  const MainRotorParams& m = test::lynx().main_rotor;
  EXPECT_NEAR(m.lock_number(1.225), gamma, 1e-9 * gamma);
  EXPECT_NEAR(m.flap_frequency_sq(), lb2, 1e-12);
  EXPECT_NEAR(gamma, 7.1, 0.1);  // vehicle-data.md
  EXPECT_NEAR(lb2, 1.19, 0.01);  // vehicle-data.md
  const double w = test::lynx().mass * 9.80665;
  const double ct = w / (1.225 * M_PI * r * r * std::pow(om * r, 2));
  EXPECT_NEAR(ct, 0.0052, 0.0002);
  EXPECT_NEAR(std::sqrt(w / (2 * 1.225 * M_PI * r * r)), 11.6, 0.1);
}

TEST(VehicleFile, HingeOffsetEquivalentSpring) {
  // Articulated UH-60A: lambda_beta^2 = 1 + 3/2 e / (1 - e) with e = 1.25 ft / 26.83 ft.
  const double e = 1.25 / 26.83;
  EXPECT_NEAR(test::uh60a().main_rotor.flap_frequency_sq(), 1.0 + 1.5 * e / (1.0 - e), 1e-12);
}

TEST(VehicleFile, FuselageTablesKeepDataAndReachTheNinetyDegreeValues) {
  const FuselageParams& f = test::lynx().fuselage;
  const double d = M_PI / 180.0;
  EXPECT_NEAR(f.cd_alpha(0.0), 0.04233, 1e-12);
  EXPECT_NEAR(f.cd_alpha(-21 * d), 0.06661, 1e-12);
  EXPECT_NEAR(f.cm_alpha(12 * d), 0.00573, 1e-12);
  EXPECT_NEAR(f.cy_beta(9 * d), -0.07653, 1e-12);
  EXPECT_NEAR(f.cd_alpha(90 * d), 0.3480, 1e-12);
  EXPECT_NEAR(f.cd_beta(90 * d), 0.4784, 1e-12);
  EXPECT_NEAR(f.cm_alpha(90 * d), 0.03, 1e-12);
  EXPECT_NEAR(f.cn_beta(-90 * d), -0.1, 1e-12);
  // Blending is continuous: no jump larger than the local trend between 3 deg neighbours.
  for (double a = -177.0; a <= 177.0; a += 1.0) {
    EXPECT_LT(std::abs(f.cd_alpha(a * d) - f.cd_alpha((a + 1.0) * d)), 0.02) << a;
  }
}

// Edits the Lynx file as a YAML tree, reloads it and expects an error naming `field`.
void expect_error(const std::function<void(YAML::Node&)>& edit, const std::string& field,
                  const std::string& what) {
  YAML::Node root = YAML::Load(read_text(test::data_path("lynx.yaml")));
  edit(root);
  YAML::Emitter out;
  out << root;
  try {
    parse_vehicle_yaml(out.c_str(), "bad.yaml");
    FAIL() << "no error for " << field;
  } catch (const VehicleFileError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("bad.yaml: " + field), std::string::npos) << msg;
    EXPECT_NE(msg.find(what), std::string::npos) << msg;
  }
}

TEST(VehicleFile, BadFilesNameTheField) {
  expect_error([](YAML::Node& r) { r["main_rotor"].remove("radius"); }, "main_rotor.radius",
               "missing field");
  expect_error([](YAML::Node& r) { r["main_rotor"]["radios"] = r["main_rotor"]["chord"]; },
               "main_rotor.radios", "unknown key");
  expect_error([](YAML::Node& r) { r["mass"]["unit"] = "m"; }, "mass.unit", "not accepted");
  expect_error([](YAML::Node& r) { r["mass"]["value"] = -4313.7; }, "mass", "must be positive");
  expect_error([](YAML::Node& r) { r["inertia"]["iyy"]["value"] = 0.0; }, "inertia.iyy",
               "must be positive");
  expect_error([](YAML::Node& r) { r["tail_rotor"]["radius"]["value"] = "big"; },
               "tail_rotor.radius.value", "not a number");
  expect_error([](YAML::Node& r) { r["fin"]["area"].remove("source"); }, "fin.area.source",
               "missing field");
  // Defect 8: a list where a text belongs read as "" and was reported as an empty source or an
  // unknown unit ''.
  expect_error([](YAML::Node& r) { r["fin"]["area"]["source"] = YAML::Load("[a, b]"); },
               "fin.area.source", "expected a text, got a list or a map");
  expect_error([](YAML::Node& r) { r["mass"]["unit"] = YAML::Load("{kg: 1}"); }, "mass.unit",
               "expected a text, got a list or a map");
  expect_error([](YAML::Node& r) { r["name"] = YAML::Load("[lynx]"); }, "name",
               "expected a text, got a list or a map");
  expect_error([](YAML::Node& r) { r["main_rotor"]["blades"]["value"] = 3.5; }, "main_rotor.blades",
               "whole number");
  expect_error([](YAML::Node& r) { r["controls"]["b1"]["max"]["value"] = -1.0; }, "controls.b1",
               "min must be below max");
  expect_error(
      [](YAML::Node& r) {
        YAML::Node v = r["fuselage"]["cd_alpha"]["value"];
        v.push_back(0.1);
      },
      "fuselage.cd_alpha", "values for");
  expect_error([](YAML::Node& r) { r["main_rotor"]["shaft_tilt"]["unit"] = "grad"; },
               "main_rotor.shaft_tilt.unit", "expected one of: deg, rad");
  expect_error([](YAML::Node& r) { r["extra"] = 1; }, "extra", "unknown key");
}

TEST(VehicleFile, MissingFileAndSyntaxError) {
  EXPECT_THROW(load_vehicle_file("/nonexistent/vehicle.yaml"), VehicleFileError);
  EXPECT_THROW(parse_vehicle_yaml("mass: {value: [", "x.yaml"), VehicleFileError);
  // Found by fuzzing: a key that is a map threw yaml-cpp's "bad conversion" (no file, no field).
  EXPECT_THROW(parse_vehicle_yaml("? flap_spring: {value: 2511.24}\n", "x.yaml"), VehicleFileError);
}

}  // namespace
}  // namespace helix::vehicle
