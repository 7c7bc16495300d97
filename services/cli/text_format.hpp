// Formatting shared by the subcommands' reports: a number with a fixed count of decimals, and a
// 3-vector (SI units, the frame its name says; libcore's or the contract's) as a JSON array
// [x, y, z].
#pragma once

#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "common.h"
#include "library/motion_library.hpp"

namespace helix::cli {

inline std::string fixed(double v, int digits) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << v;
  return out.str();
}

inline nlohmann::json vec(const library::Vec3d& v) { return {v.x(), v.y(), v.z()}; }
inline nlohmann::json vec(const helix::Vec3& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace helix::cli
