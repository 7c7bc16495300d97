// The motion library of section II-D: exact comparison of trims (24) and maneuvers (26-30),
// and the look-ups the smoother uses to chain primitives (34-62).
#include "library/motion_library.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace helix::library {
namespace {

bool same(const vehicle::FlightCondition& a, const vehicle::FlightCondition& b) {
  return a.speed == b.speed && a.climb_rate == b.climb_rate && a.turn_rate == b.turn_rate &&
         a.altitude == b.altitude && a.sideslip == b.sideslip;
}

bool same(const vehicle::Controls<double>& a, const vehicle::Controls<double>& b) {
  return a.a1 == b.a1 && a.b1 == b.b1 && a.theta0_mr == b.theta0_mr && a.theta0_tr == b.theta0_tr;
}

bool same(const kinematics::Euler321<double>& a, const kinematics::Euler321<double>& b) {
  return a.psi == b.psi && a.theta == b.theta && a.phi == b.phi;
}

template <class Item>
std::uint32_t next_id(const std::vector<Item>& items, const char* kind) {
  std::uint32_t max_id = kNoId;
  for (const Item& item : items) max_id = std::max(max_id, item.id);
  if (max_id == std::numeric_limits<std::uint32_t>::max()) {
    throw std::overflow_error(std::string("motion library: ") + kind + " ids exhausted");
  }
  return max_id + 1;
}

}  // namespace

vehicle::State<double> Trim::state(double altitude) const {
  vehicle::State<double> x;
  x.v_body = v_body;
  x.omega_body = omega_body;
  x.attitude = attitude;
  x.r_ned = Vec3d(0.0, 0.0, -altitude);
  return x;
}

bool Trim::operator==(const Trim& o) const {
  return id == o.id && name == o.name && same(condition, o.condition) && v_body == o.v_body &&
         omega_body == o.omega_body && same(attitude, o.attitude) && same(controls, o.controls) &&
         power_required == o.power_required && load_factor == o.load_factor && report == o.report;
}

bool ManeuverSample::operator==(const ManeuverSample& o) const {
  return t == o.t && r_local == o.r_local && v_body == o.v_body && omega_body == o.omega_body &&
         same(attitude, o.attitude) && same(controls, o.controls) && load_factor == o.load_factor;
}

bool Maneuver::operator==(const Maneuver& o) const {
  return id == o.id && name == o.name && from_trim == o.from_trim && to_trim == o.to_trim &&
         duration == o.duration && delta_r_local == o.delta_r_local &&
         delta_rotation == o.delta_rotation && delta_chi == o.delta_chi &&
         max_load_factor == o.max_load_factor && n_max == o.n_max && report == o.report &&
         verification == o.verification && samples == o.samples;
}

bool MotionLibrary::operator==(const MotionLibrary& o) const {
  return library_id == o.library_id && vehicle_name == o.vehicle_name && revision == o.revision &&
         trims == o.trims && maneuvers == o.maneuvers;
}

const Trim* MotionLibrary::find_trim(std::uint32_t id) const {
  for (const Trim& trim : trims) {
    if (trim.id == id) return &trim;
  }
  return nullptr;
}

const Trim* MotionLibrary::find_trim(const std::string& name) const {
  for (const Trim& trim : trims) {
    if (trim.name == name) return &trim;
  }
  return nullptr;
}

const Maneuver* MotionLibrary::find_maneuver(std::uint32_t id) const {
  for (const Maneuver& maneuver : maneuvers) {
    if (maneuver.id == id) return &maneuver;
  }
  return nullptr;
}

const Maneuver* MotionLibrary::find_maneuver(std::uint32_t from_trim, std::uint32_t to_trim) const {
  for (const Maneuver& maneuver : maneuvers) {
    if (maneuver.from_trim == from_trim && maneuver.to_trim == to_trim) return &maneuver;
  }
  return nullptr;
}

const Trim* MotionLibrary::find_straight_level(double speed, double tolerance) const {
  const Trim* best = nullptr;
  double best_error = std::numeric_limits<double>::infinity();
  for (const Trim& trim : trims) {
    if (!trim.is_straight() || !trim.is_level()) continue;
    const double error = std::abs(trim.speed() - speed);
    if (error <= tolerance && error < best_error) {
      best = &trim;
      best_error = error;
    }
  }
  return best;
}

std::uint32_t MotionLibrary::next_trim_id() const { return next_id(trims, "trim"); }

std::uint32_t MotionLibrary::next_maneuver_id() const { return next_id(maneuvers, "maneuver"); }

}  // namespace helix::library
