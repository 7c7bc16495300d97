// Shared fixtures of the smoother tests: the kinematic libraries, a random mission generator and
// the independent references (trims integrated numerically, way-point geometry).
#pragma once

#include <cmath>
#include <random>
#include <vector>

#include "kinematics/angle.hpp"
#include "kinematics/rotation.hpp"
#include "smoother/kinematic_library.hpp"
#include "smoother/mission_file.hpp"
#include "smoother/plan.hpp"

namespace helix::smoother::test {

inline const library::MotionLibrary& kinematic_library(bool zero_track_change) {
  static const library::MotionLibrary with_track = build_kinematic_library({});
  static const library::MotionLibrary zero_track = [] {
    KinematicLibraryOptions options;
    options.zero_track_change = true;
    return build_kinematic_library(options);
  }();
  return zero_track_change ? zero_track : with_track;
}

inline double deg(double degrees) { return degrees * kinematics::kPi / 180.0; }

// Exit pose of a trim held for `duration` from (r0, chi0), integrated numerically (composite
// Simpson on r' = R((chi0 + omega t) e3) v_T, 2000 intervals): independent of (20c).
inline Vec3d integrate_trim(const library::Trim& trim, const Vec3d& r0, double chi0,
                            double duration) {
  const int steps = 2000;
  const double h = duration / steps;
  const Vec3d v = trim.v_ned();
  auto velocity = [&](double t) {
    const double chi = chi0 + trim.turn_rate() * t;
    return Vec3d(std::cos(chi) * v.x() - std::sin(chi) * v.y(),
                 std::sin(chi) * v.x() + std::cos(chi) * v.y(), v.z());
  };
  Vec3d r = r0;
  for (int i = 0; i < steps; ++i) {
    const double a = i * h;
    r += h / 6.0 * (velocity(a) + 4.0 * velocity(a + 0.5 * h) + velocity(a + h));
  }
  return r;
}

// Horizontal distance of p from the line through a with horizontal unit direction t.
inline double distance_to_line(const Vec3d& p, const Vec3d& a, const Vec3d& t) {
  const Vec3d d = p - a;
  return std::abs(d.x() * t.y() - d.y() * t.x());
}

// A mission with its way-points and speeds owned (as read from a mission file).
using RandomMission = MissionFile;

// Turns of 5-175 degrees both ways, climbs and descents of 10-80 m, close (150-400 m) and far
// (400-3000 m) way-points, speed changes among the library's 20, 30, 40 m/s, hover ends.
inline RandomMission random_mission(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  RandomMission m;
  const int n = 3 + static_cast<int>(unit(rng) * 6);  // 3..8 way-points
  const double speeds[] = {20.0, 30.0, 40.0};
  double chi = unit(rng) * kinematics::kTwoPi - kinematics::kPi;
  Vec3d w{unit(rng) * 1000.0, unit(rng) * 1000.0, -100.0 * unit(rng)};
  m.waypoints_ned.push_back(w);
  for (int r = 0; r + 1 < n; ++r) {
    if (r > 0) {
      const double turn = deg(5.0 + 170.0 * unit(rng));
      chi += unit(rng) < 0.5 ? turn : -turn;
    }
    const double length = unit(rng) < 0.3 ? 150.0 + 250.0 * unit(rng) : 400.0 + 2600.0 * unit(rng);
    double dz = 0.0;
    if (unit(rng) < 0.4) dz = (unit(rng) < 0.5 ? -1.0 : 1.0) * (10.0 + 70.0 * unit(rng));
    w += Vec3d(length * std::cos(chi), length * std::sin(chi), dz);
    m.waypoints_ned.push_back(w);
    m.speeds.push_back(unit(rng) < 0.3 ? speeds[static_cast<int>(unit(rng) * 3) % 3]
                                       : (r == 0 ? 30.0 : m.speeds.back()));
  }
  m.initial_speed = unit(rng) < 0.3 ? speeds[static_cast<int>(unit(rng) * 3) % 3] : m.speeds[0];
  m.final_speed = unit(rng) < 0.3 ? speeds[static_cast<int>(unit(rng) * 3) % 3] : m.speeds.back();
  m.hover_start = unit(rng) < 0.05;
  m.hover_end = unit(rng) < 0.05;
  m.hover_time = m.hover_start || m.hover_end ? 3.0 : 0.0;
  return m;
}

// The paper's reference mission (section IV-C): accelerate 20 -> 30 m/s, climb 30 m, 90 degree
// right turn, straight and level at 30 m/s, 90 degree right turn, descend 30 m, decelerate to 20.
inline RandomMission reference_mission() {
  RandomMission m;
  m.waypoints_ned = {Vec3d(0, 0, 0), Vec3d(1500, 0, -30), Vec3d(1500, 1000, -30),
                     Vec3d(0, 1000, 0)};
  m.speeds = {30.0, 30.0, 30.0};
  m.initial_speed = 20.0;
  m.final_speed = 20.0;
  return m;
}

}  // namespace helix::smoother::test
