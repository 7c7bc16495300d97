// The motion library of section II-D: the look-ups the smoother uses to chain primitives (34-62).
#include "library/motion_library.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace helix::library {
namespace {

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
