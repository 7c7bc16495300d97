// The kinematic motion library: coordinated trims and smooth-step maneuvers, integrated exactly
// enough (closed-form track, composite Simpson positions) that (27)-(30) hold to ~1e-12.
#include "smoother/kinematic_library.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "kinematics/angle.hpp"
#include "kinematics/euler.hpp"
#include "kinematics/rotation.hpp"

namespace helix::smoother {
namespace {

using library::Maneuver;
using library::ManeuverSample;
using library::MotionLibrary;
using library::Trim;
using library::Vec3d;

// The invariant flight parameters a trim holds and a maneuver blends.
struct Flight {
  double speed = 0.0;       // m/s, |v|
  double climb_rate = 0.0;  // m/s, positive up
  double turn_rate = 0.0;   // rad/s, positive right
};

std::string format(const char* pattern, double a, double b = 0.0) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, pattern, a, b);
  return buffer;
}

double horizontal_speed(const Flight& f) {
  return std::sqrt(std::max(f.speed * f.speed - f.climb_rate * f.climb_rate, 0.0));
}
double flight_path_angle(const Flight& f) {
  return f.speed > 1e-9 ? std::asin(f.climb_rate / f.speed) : 0.0;
}
double bank_angle(const Flight& f) {
  return std::atan(horizontal_speed(f) * f.turn_rate / kGravity);
}

vehicle::Controls<double> synthetic_controls(const Flight& f, double bank, double load_factor) {
  vehicle::Controls<double> u;
  u.a1 = 0.02 + 0.1 * bank;
  u.b1 = -0.01 - 0.0015 * f.speed;
  u.theta0_mr = 0.12 + 0.04 * (load_factor - 1.0) + 0.008 * f.climb_rate +
                0.0004 * (f.speed - 25.0) * (f.speed - 25.0) / 25.0;
  u.theta0_tr = 0.06 + 0.3 * f.turn_rate;
  return u;
}

// Quintic smooth step S(s), its derivative and its integral from 0.
double smooth_step(double s) { return s * s * s * (10.0 + s * (-15.0 + 6.0 * s)); }
double smooth_step_rate(double s) { return 30.0 * s * s * (1.0 - s) * (1.0 - s); }
double smooth_step_integral(double s) { return s * s * s * s * (2.5 + s * (-3.0 + s)); }

// The blended flight of a maneuver from `from` to `to` over `duration`, with the track chi(t) in
// closed form (chi(0) = 0) and, with `correction`, the track change cancelled by a bump.
struct Blend {
  Flight from;
  Flight to;
  double duration = 1.0;
  double raw_track_change = 0.0;  // ∫ omega dt without the correction
  bool correction = false;

  Flight flight_at(double t) const {
    const double s = std::clamp(t / duration, 0.0, 1.0);
    const double w = smooth_step(s);
    Flight f;
    f.speed = from.speed + (to.speed - from.speed) * w;
    f.climb_rate = from.climb_rate + (to.climb_rate - from.climb_rate) * w;
    f.turn_rate = from.turn_rate + (to.turn_rate - from.turn_rate) * w;
    if (correction) f.turn_rate -= raw_track_change * smooth_step_rate(s) / duration;
    return f;
  }
  double track_at(double t) const {
    const double s = std::clamp(t / duration, 0.0, 1.0);
    double chi =
        from.turn_rate * t + (to.turn_rate - from.turn_rate) * duration * smooth_step_integral(s);
    if (correction) chi -= raw_track_change * smooth_step(s);
    return chi;
  }
  Vec3d v_ned_at(double t) const {
    const Flight f = flight_at(t);
    const double chi = track_at(t);
    const double v_h = horizontal_speed(f);
    return Vec3d(v_h * std::cos(chi), v_h * std::sin(chi), -f.climb_rate);
  }
};

// d/dt of f at t in [0, duration]: central differences inside, second-order one-sided ones
// within h of the ends (exact for the quadratic start of the track correction), h = 1e-5 s.
template <class R, class F>
R rate(const F& f, double t, double duration) {
  constexpr double h = 1e-5;
  if (t - h < 0.0) return (-3.0 * f(t) + 4.0 * f(t + h) - f(t + 2.0 * h)) / (2.0 * h);
  if (t + h > duration) return (3.0 * f(t) - 4.0 * f(t - h) + f(t - 2.0 * h)) / (2.0 * h);
  return (f(t + h) - f(t - h)) / (2.0 * h);
}

// The state of a (blended) flight at time t, with the rates of pitch, roll and velocity by
// finite differences of the closed forms.
ManeuverSample sample_at(const Blend& blend, double t, const Vec3d& r_local) {
  const Flight f = blend.flight_at(t);
  const double theta = flight_path_angle(f);
  const double phi = bank_angle(f);
  const double theta_dot = rate<double>(
      [&](double x) { return flight_path_angle(blend.flight_at(x)); }, t, blend.duration);
  const double phi_dot =
      rate<double>([&](double x) { return bank_angle(blend.flight_at(x)); }, t, blend.duration);
  const Vec3d a_ned =
      rate<Vec3d>([&](double x) -> Vec3d { return blend.v_ned_at(x); }, t, blend.duration);

  ManeuverSample sample;
  sample.t = t;
  sample.r_local = r_local;
  sample.v_body = Vec3d(f.speed, 0.0, 0.0);
  sample.omega_body = kinematics::body_rates_from_euler321_rates(theta, phi) *
                      Vec3d(f.turn_rate, theta_dot, phi_dot);
  sample.attitude = {kinematics::wrap_angle(blend.track_at(t)), theta, phi};
  sample.load_factor = (a_ned - Vec3d(0.0, 0.0, kGravity)).norm() / kGravity;
  sample.controls = synthetic_controls(f, phi, sample.load_factor);
  return sample;
}

Trim make_trim(std::uint32_t id, std::string name, const Flight& f) {
  Trim trim;
  trim.id = id;
  trim.name = std::move(name);
  trim.condition.speed = f.speed;
  trim.condition.climb_rate = f.climb_rate;
  trim.condition.turn_rate = f.turn_rate;
  const double theta = flight_path_angle(f);
  const double phi = bank_angle(f);
  trim.v_body = Vec3d(f.speed, 0.0, 0.0);
  trim.attitude = {0.0, theta, phi};
  trim.omega_body = f.turn_rate * trim.alpha().row(2).transpose();
  const double centripetal = horizontal_speed(f) * f.turn_rate / kGravity;
  trim.load_factor = std::sqrt(1.0 + centripetal * centripetal);
  trim.controls = synthetic_controls(f, phi, trim.load_factor);
  trim.power_required = 0.0;
  trim.report.converged = true;
  return trim;
}

Flight flight_of(const Trim& trim) {
  return {trim.condition.speed, trim.condition.climb_rate, trim.condition.turn_rate};
}

Maneuver make_maneuver(std::uint32_t id, const Trim& from, const Trim& to,
                       const KinematicLibraryOptions& options) {
  Blend blend;
  blend.from = flight_of(from);
  blend.to = flight_of(to);
  const double raw_duration =
      options.base_duration + std::abs(blend.to.speed - blend.from.speed) / options.accel +
      std::abs(blend.to.turn_rate - blend.from.turn_rate) / options.turn_accel +
      std::abs(blend.to.climb_rate - blend.from.climb_rate) / options.climb_accel;
  const int intervals = static_cast<int>(std::ceil(raw_duration / options.sample_period - 1e-9));
  blend.duration = intervals * options.sample_period;
  blend.raw_track_change = 0.5 * (blend.from.turn_rate + blend.to.turn_rate) * blend.duration;
  blend.correction = options.zero_track_change;

  Maneuver maneuver;
  maneuver.id = id;
  maneuver.name = from.name + "->" + to.name;
  maneuver.from_trim = from.id;
  maneuver.to_trim = to.id;
  maneuver.duration = blend.duration;
  maneuver.samples.reserve(static_cast<std::size_t>(intervals) + 1);
  Vec3d r_local = Vec3d::Zero();
  const double h = blend.duration / (intervals * options.substeps);
  for (int k = 0; k <= intervals; ++k) {
    const double t = k * options.sample_period;
    maneuver.samples.push_back(sample_at(blend, k == intervals ? blend.duration : t, r_local));
    if (k == intervals) break;
    for (int m = 0; m < options.substeps; ++m) {
      const double a = (k * options.substeps + m) * h;
      r_local +=
          h / 6.0 * (blend.v_ned_at(a) + 4.0 * blend.v_ned_at(a + 0.5 * h) + blend.v_ned_at(a + h));
    }
  }
  const double chi_end = blend.track_at(blend.duration);
  maneuver.delta_r_local = maneuver.samples.back().r_local;
  maneuver.delta_chi = kinematics::wrap_angle(chi_end);
  maneuver.delta_rotation =
      kinematics::rotation_about_down(chi_end) * to.alpha() * from.alpha().transpose();
  maneuver.max_load_factor = 0.0;
  for (const ManeuverSample& s : maneuver.samples) {
    maneuver.max_load_factor = std::max(maneuver.max_load_factor, s.load_factor);
  }
  maneuver.report.converged = true;
  maneuver.verification.passed = true;
  return maneuver;
}

}  // namespace

library::MotionLibrary build_kinematic_library(const KinematicLibraryOptions& options) {
  MotionLibrary lib;
  lib.library_id = options.zero_track_change ? "kinematic-zero-track" : "kinematic";
  lib.vehicle_name = "kinematic";
  lib.revision = 1;
  std::uint32_t next_id = 1;
  auto add = [&](std::string name, const Flight& f) {
    lib.trims.push_back(make_trim(next_id++, std::move(name), f));
    return lib.trims.size() - 1;
  };
  std::vector<std::size_t> level;
  std::vector<std::vector<std::size_t>> others(options.speeds.size());
  std::vector<std::vector<std::size_t>> level_turns(options.speeds.size());
  std::vector<std::vector<std::size_t>> spirals(options.speeds.size());
  for (std::size_t s = 0; s < options.speeds.size(); ++s) {
    const double v = options.speeds[s];
    level.push_back(add(format("level_%g", v), {v, 0.0, 0.0}));
    for (double c : options.climb_rates) {
      others[s].push_back(add(format("climb_%g_%g", c, v), {v, c, 0.0}));
      others[s].push_back(add(format("descent_%g_%g", c, v), {v, -c, 0.0}));
    }
    for (double bank : options.turn_banks) {
      const double omega = kGravity * std::tan(bank) / v;
      const double deg = bank * 180.0 / kinematics::kPi;
      level_turns[s].push_back(add(format("turn_right_%g_%g", deg, v), {v, 0.0, omega}));
      level_turns[s].push_back(add(format("turn_left_%g_%g", deg, v), {v, 0.0, -omega}));
    }
    for (double c : options.spiral_climb_rates) {
      const double v_h = std::sqrt(v * v - c * c);
      const double omega = kGravity * std::tan(options.spiral_bank) / v_h;
      for (double climb : {c, -c}) {
        const char* kind = climb > 0 ? "climb" : "descent";
        spirals[s].push_back(
            add(std::string(kind) + format("_turn_right_%g_%g", c, v), {v, climb, omega}));
        spirals[s].push_back(
            add(std::string(kind) + format("_turn_left_%g_%g", c, v), {v, climb, -omega}));
      }
    }
  }
  std::size_t hover = 0;
  if (options.hover) hover = add("hover", {0.0, 0.0, 0.0});

  std::uint32_t maneuver_id = 1;
  auto connect = [&](std::size_t i, std::size_t j) {
    lib.maneuvers.push_back(make_maneuver(maneuver_id++, lib.trims[i], lib.trims[j], options));
  };
  for (std::size_t s = 0; s < options.speeds.size(); ++s) {
    for (const auto* group : {&others[s], &level_turns[s], &spirals[s]}) {
      for (std::size_t j : *group) {
        connect(level[s], j);
        connect(j, level[s]);
      }
    }
    for (std::size_t j : spirals[s]) {
      for (std::size_t k : level_turns[s]) connect(j, k);
    }
  }
  for (std::size_t a = 0; a < level.size(); ++a) {
    for (std::size_t b = 0; b < level.size(); ++b) {
      if (a != b) connect(level[a], level[b]);
    }
    if (options.hover) {
      connect(hover, level[a]);
      connect(level[a], hover);
    }
  }
  return lib;
}

}  // namespace helix::smoother
