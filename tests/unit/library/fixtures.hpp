// Libraries built by hand for the tests: awkward doubles (subnormals, -0.0, 1e308, 0.1 + 0.2),
// empty and long names, a maneuver without samples; and one mutation per stored field.
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "library/motion_library.hpp"

namespace helix::library::fixtures {

inline const double kDenormMin = std::numeric_limits<double>::denorm_min();  // 4.94e-324
inline const double kSubnormal = 2.2250738585072009e-308;                    // largest subnormal
inline const double kNegZero = -0.0;
inline const double kHuge = 1e308;
inline const double kPointThree = 0.1 + 0.2;  // 0.30000000000000004

// R(angle e3), written out (not from libcore/kinematics); zeros as -0.0 to test their sign.
inline Mat3d rotation_z(double angle) {
  Mat3d r;
  r << std::cos(angle), -std::sin(angle), kNegZero,  //
      std::sin(angle), std::cos(angle), kNegZero,    //
      kNegZero, kNegZero, 1.0;
  return r;
}

// R(angle e1).
inline Mat3d rotation_x(double angle) {
  Mat3d r;
  r << 1.0, 0.0, 0.0,                          //
      0.0, std::cos(angle), -std::sin(angle),  //
      0.0, std::sin(angle), std::cos(angle);
  return r;
}

inline std::string long_utf8_name() {
  std::string name;
  for (int k = 0; k < 50000; ++k) name += "\xC3\xA9";  // U+00E9, 2 bytes: 100000 bytes
  return name + "\xE2\x86\x92\xF0\x9F\x9A\x81";        // U+2192, U+1F681
}

inline ManeuverSample sample(double t, double seed) {
  ManeuverSample s;
  s.t = t;
  s.r_local = Vec3d(seed, -seed * 2, kNegZero);
  s.v_body = Vec3d(30.0 + seed, kDenormMin, -kSubnormal);
  s.omega_body = Vec3d(kPointThree, -kPointThree * seed, 1e-300);
  s.attitude = {kNegZero, 0.05 * seed, -0.1 * seed};
  s.controls = {1e-310, -1e-310, 0.2 + seed, -0.01};
  s.load_factor = 1.0 + seed / 8;
  return s;
}

// Three trims (ids 1, 0xFFFFFFFE, 7; the last one referenced by no maneuver) and two maneuvers
// (one without samples, one from a trim to itself with four samples, two at the same time).
inline MotionLibrary awkward_library() {
  MotionLibrary lib;
  lib.library_id = "lynx-default";
  lib.vehicle_name = "";
  lib.revision = std::numeric_limits<std::uint64_t>::max();

  Trim a;
  a.id = 1;
  a.name = "";
  a.condition = {kPointThree, kNegZero, kDenormMin, kHuge, -kDenormMin};
  a.v_body = Vec3d(kNegZero, kHuge, -kHuge);
  a.omega_body = Vec3d(kDenormMin, -kDenormMin, kPointThree);
  a.attitude = {kNegZero, 0.1, -3.141592653589793};
  a.controls = {1e-310, -1e-310, 0.3, kNegZero};
  a.power_required = -kHuge;
  a.load_factor = kDenormMin;
  a.report = {true,       std::numeric_limits<int>::max(), 0, 0, kDenormMin, kNegZero, kHuge,
              kPointThree};

  Trim b;
  b.id = 0xFFFFFFFEu;
  b.name = long_utf8_name();
  b.condition = {30.0, 2.5, 0.2, 150.0, 0.01};
  b.v_body = Vec3d(29.9, 0.1, -2.4);
  b.omega_body = Vec3d(-0.02, 0.05, 0.19);
  b.attitude = {0.0, 0.07, 0.31};
  b.controls = {0.01, 0.04, 0.25, 0.12};
  b.power_required = 1.2e6;
  b.load_factor = 1.05;
  b.report = {false, 17, 0, 0, 3e-9, 1e-12, 0.0, 0.004};

  Trim c;
  c.id = 7;
  c.name = "level_30 \xE2\x86\x92 turn";
  c.condition = {20.0, -1.0, -0.15, 0.0, kNegZero};
  c.v_body = Vec3d(19.9, -0.05, 1.0);
  c.omega_body = Vec3d(0.01, -0.04, -0.14);
  c.attitude = {0.0, -0.02, -0.2};
  c.controls = {-0.005, 0.03, 0.21, 0.09};
  c.power_required = 8.5e5;
  c.load_factor = 1.02;
  c.report = {true, 9, 0, 0, 1e-11, 0.0, 0.0, 0.002};
  lib.trims = {a, b, c};

  Maneuver m;
  m.id = 3;
  m.name = "";
  m.from_trim = 1;
  m.to_trim = 0xFFFFFFFEu;
  m.duration = kHuge;
  m.delta_r_local = Vec3d(kHuge, -kHuge, kDenormMin);
  m.delta_rotation = rotation_z(kPointThree);
  m.delta_chi = kNegZero;
  m.max_load_factor = kSubnormal;
  m.n_max = kDenormMin;
  m.report = {true, 1234, 7, 64, 1e-10, kDenormMin, 2e-7, 12.5};
  m.verification = {true, kDenormMin, kNegZero, 1e-9, 3e-4, kHuge};

  Maneuver n;
  n.id = 0xFFFFFFFFu;
  n.name = std::string(300, 'x');
  n.from_trim = 0xFFFFFFFEu;
  n.to_trim = 0xFFFFFFFEu;
  n.duration = kPointThree;
  n.delta_r_local = Vec3d(9.0, 0.1, -0.2);
  n.delta_rotation = rotation_x(-1e-3);
  n.delta_chi = 1e-17;
  n.max_load_factor = 1.49;
  n.n_max = 1.5;
  n.report = {false, 0, 1, 2, 0.5, 0.25, 0.125, 0.0625};
  n.verification = {false, 0.1, 0.2, 0.3, 0.4, 0.5};
  n.samples = {sample(0.0, 1.0), sample(0.1, 2.0), sample(0.1, 3.0), sample(kPointThree, 4.0)};
  lib.maneuvers = {m, n};
  return lib;
}

// A small valid library (about 1 kB) for the byte-wise corruption tests.
inline MotionLibrary small_library() {
  MotionLibrary lib;
  lib.library_id = "t";
  lib.vehicle_name = "v";
  lib.revision = 5;
  Trim a;
  a.id = 1;
  a.name = "a";
  a.condition.speed = 20.0;
  a.v_body = Vec3d(20.0, 0.0, 0.0);
  Trim b = a;
  b.id = 2;
  b.name = "b";
  b.condition.speed = 30.0;
  b.v_body = Vec3d(30.0, 0.0, 0.0);
  lib.trims = {a, b};
  Maneuver m;
  m.id = 1;
  m.name = "a->b";
  m.from_trim = 1;
  m.to_trim = 2;
  m.duration = 4.0;
  m.delta_rotation = rotation_z(0.25);
  m.samples = {sample(0.0, 1.0), sample(4.0, 2.0)};
  lib.maneuvers = {m};
  return lib;
}

// One edit per stored field of awkward_library(), each keeping the library valid.
inline std::vector<std::pair<std::string, std::function<void(MotionLibrary&)>>> field_mutations() {
  using L = MotionLibrary&;
  std::vector<std::pair<std::string, std::function<void(MotionLibrary&)>>> m = {
      {"library_id", [](L l) { l.library_id = "lynx-defaulT"; }},
      {"vehicle_name", [](L l) { l.vehicle_name = "Lynx"; }},
      {"revision", [](L l) { l.revision = 0; }},
      {"trim.id", [](L l) { l.trims[2].id = 8; }},
      {"trim.name", [](L l) { l.trims[2].name += " "; }},
      {"trim.condition.speed", [](L l) { l.trims[2].condition.speed = 20.5; }},
      {"trim.condition.climb_rate", [](L l) { l.trims[2].condition.climb_rate = 1.0; }},
      {"trim.condition.turn_rate", [](L l) { l.trims[2].condition.turn_rate = 0.15; }},
      {"trim.condition.altitude", [](L l) { l.trims[2].condition.altitude = 1.0; }},
      {"trim.condition.sideslip", [](L l) { l.trims[2].condition.sideslip = 0.1; }},
      {"trim.v_body.x", [](L l) { l.trims[2].v_body.x() = 19.8; }},
      {"trim.v_body.y", [](L l) { l.trims[2].v_body.y() = 0.05; }},
      {"trim.v_body.z", [](L l) { l.trims[2].v_body.z() = 1.1; }},
      {"trim.omega_body.x", [](L l) { l.trims[2].omega_body.x() = 0.02; }},
      {"trim.omega_body.y", [](L l) { l.trims[2].omega_body.y() = 0.04; }},
      {"trim.omega_body.z", [](L l) { l.trims[2].omega_body.z() = 0.14; }},
      {"trim.attitude.psi", [](L l) { l.trims[2].attitude.psi = 0.5; }},
      {"trim.attitude.theta", [](L l) { l.trims[2].attitude.theta = 0.02; }},
      {"trim.attitude.phi", [](L l) { l.trims[2].attitude.phi = 0.2; }},
      {"trim.controls.a1", [](L l) { l.trims[2].controls.a1 = 0.005; }},
      {"trim.controls.b1", [](L l) { l.trims[2].controls.b1 = 0.031; }},
      {"trim.controls.theta0_mr", [](L l) { l.trims[2].controls.theta0_mr = 0.22; }},
      {"trim.controls.theta0_tr", [](L l) { l.trims[2].controls.theta0_tr = 0.08; }},
      {"trim.power_required", [](L l) { l.trims[2].power_required = 8.6e5; }},
      {"trim.load_factor", [](L l) { l.trims[2].load_factor = 1.03; }},
      {"trim.report.converged", [](L l) { l.trims[2].report.converged = false; }},
      {"trim.report.iterations", [](L l) { l.trims[2].report.iterations = 10; }},
      {"trim.report.outer_iterations", [](L l) { l.trims[2].report.outer_iterations = 1; }},
      {"trim.report.grid_elements", [](L l) { l.trims[2].report.grid_elements = 1; }},
      {"trim.report.residual", [](L l) { l.trims[2].report.residual = 2e-11; }},
      {"trim.report.constraint_violation",
       [](L l) { l.trims[2].report.constraint_violation = 1e-3; }},
      {"trim.report.optimality", [](L l) { l.trims[2].report.optimality = 1e-3; }},
      {"trim.report.solve_time", [](L l) { l.trims[2].report.solve_time = 0.003; }},
      {"maneuver.id", [](L l) { l.maneuvers[1].id = 4; }},
      {"maneuver.name", [](L l) { l.maneuvers[1].name.pop_back(); }},
      {"maneuver.from_trim", [](L l) { l.maneuvers[1].from_trim = 7; }},
      {"maneuver.to_trim", [](L l) { l.maneuvers[1].to_trim = 1; }},
      {"maneuver.duration", [](L l) { l.maneuvers[1].duration = 0.5; }},
      {"maneuver.delta_r_local.x", [](L l) { l.maneuvers[1].delta_r_local.x() = 9.5; }},
      {"maneuver.delta_r_local.y", [](L l) { l.maneuvers[1].delta_r_local.y() = 0.2; }},
      {"maneuver.delta_r_local.z", [](L l) { l.maneuvers[1].delta_r_local.z() = -0.3; }},
      {"maneuver.delta_rotation x", [](L l) { l.maneuvers[1].delta_rotation = rotation_x(2e-3); }},
      {"maneuver.delta_rotation z", [](L l) { l.maneuvers[1].delta_rotation = rotation_z(0.1); }},
      {"maneuver.delta_rotation transposed",
       [](L l) {
         l.maneuvers[1].delta_rotation = Mat3d(l.maneuvers[1].delta_rotation.transpose());
       }},
      {"maneuver.delta_chi", [](L l) { l.maneuvers[1].delta_chi = 0.0; }},
      {"maneuver.max_load_factor", [](L l) { l.maneuvers[1].max_load_factor = 1.4; }},
      {"maneuver.n_max", [](L l) { l.maneuvers[1].n_max = 2.0; }},
      {"maneuver.report.converged", [](L l) { l.maneuvers[1].report.converged = true; }},
      {"maneuver.report.iterations", [](L l) { l.maneuvers[1].report.iterations = 3; }},
      {"maneuver.report.outer_iterations", [](L l) { l.maneuvers[1].report.outer_iterations = 4; }},
      {"maneuver.report.grid_elements", [](L l) { l.maneuvers[1].report.grid_elements = 5; }},
      {"maneuver.report.residual", [](L l) { l.maneuvers[1].report.residual = 0.6; }},
      {"maneuver.report.constraint_violation",
       [](L l) { l.maneuvers[1].report.constraint_violation = 0.7; }},
      {"maneuver.report.optimality", [](L l) { l.maneuvers[1].report.optimality = 0.8; }},
      {"maneuver.report.solve_time", [](L l) { l.maneuvers[1].report.solve_time = 0.9; }},
      {"maneuver.verification.passed", [](L l) { l.maneuvers[1].verification.passed = true; }},
      {"maneuver.verification.speed_error",
       [](L l) { l.maneuvers[1].verification.speed_error = 1.1; }},
      {"maneuver.verification.attitude_error",
       [](L l) { l.maneuvers[1].verification.attitude_error = 1.2; }},
      {"maneuver.verification.body_rate_error",
       [](L l) { l.maneuvers[1].verification.body_rate_error = 1.3; }},
      {"maneuver.verification.track_error",
       [](L l) { l.maneuvers[1].verification.track_error = 1.4; }},
      {"maneuver.verification.position_error",
       [](L l) { l.maneuvers[1].verification.position_error = 1.5; }},
      {"maneuver.samples (one more)",
       [](L l) { l.maneuvers[1].samples.push_back(sample(kPointThree, 5.0)); }},
      {"maneuver.samples (one less)", [](L l) { l.maneuvers[1].samples.pop_back(); }},
      {"sample.t", [](L l) { l.maneuvers[1].samples[1].t = 0.05; }},
      {"sample.r_local.x", [](L l) { l.maneuvers[1].samples[1].r_local.x() = 0.5; }},
      {"sample.r_local.y", [](L l) { l.maneuvers[1].samples[1].r_local.y() = 0.5; }},
      {"sample.r_local.z", [](L l) { l.maneuvers[1].samples[1].r_local.z() = 0.5; }},
      {"sample.v_body.x", [](L l) { l.maneuvers[1].samples[1].v_body.x() = 0.5; }},
      {"sample.v_body.y", [](L l) { l.maneuvers[1].samples[1].v_body.y() = 0.5; }},
      {"sample.v_body.z", [](L l) { l.maneuvers[1].samples[1].v_body.z() = 0.5; }},
      {"sample.omega_body.x", [](L l) { l.maneuvers[1].samples[1].omega_body.x() = 0.5; }},
      {"sample.omega_body.y", [](L l) { l.maneuvers[1].samples[1].omega_body.y() = 0.5; }},
      {"sample.omega_body.z", [](L l) { l.maneuvers[1].samples[1].omega_body.z() = 0.5; }},
      {"sample.attitude.psi", [](L l) { l.maneuvers[1].samples[1].attitude.psi = 0.5; }},
      {"sample.attitude.theta", [](L l) { l.maneuvers[1].samples[1].attitude.theta = 0.5; }},
      {"sample.attitude.phi", [](L l) { l.maneuvers[1].samples[1].attitude.phi = 0.5; }},
      {"sample.controls.a1", [](L l) { l.maneuvers[1].samples[1].controls.a1 = 0.5; }},
      {"sample.controls.b1", [](L l) { l.maneuvers[1].samples[1].controls.b1 = 0.5; }},
      {"sample.controls.theta0_mr",
       [](L l) { l.maneuvers[1].samples[1].controls.theta0_mr = 0.5; }},
      {"sample.controls.theta0_tr",
       [](L l) { l.maneuvers[1].samples[1].controls.theta0_tr = 0.5; }},
      {"sample.load_factor", [](L l) { l.maneuvers[1].samples[1].load_factor = 0.5; }},
      {"one trim less", [](L l) { l.trims.pop_back(); }},
      {"one maneuver less", [](L l) { l.maneuvers.pop_back(); }},
  };
  return m;
}

}  // namespace helix::library::fixtures
