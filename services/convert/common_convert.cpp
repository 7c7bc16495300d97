#include "common_convert.hpp"

#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace helix::convert {

helix::Time to_idl_time(double seconds) {
  helix::Time t;
  const double whole = std::floor(seconds);
  auto nanosec = static_cast<std::int64_t>(std::llround((seconds - whole) * 1e9));
  auto sec = static_cast<std::int64_t>(whole);
  if (nanosec >= 1000000000) {
    nanosec -= 1000000000;
    sec += 1;
  }
  t.sec(static_cast<std::int32_t>(sec));
  t.nanosec(static_cast<std::uint32_t>(nanosec));
  return t;
}

double from_idl_time(const helix::Time& t) { return t.sec() + t.nanosec() * 1e-9; }

void check_bounded(const std::string& text, const std::string& what, bool allow_empty) {
  if ((text.empty() && !allow_empty) || text.size() > 64) {
    throw std::invalid_argument(what + " '" + text + "' must be " + (allow_empty ? "0" : "1") +
                                " to 64 characters");
  }
}

}  // namespace helix::convert
