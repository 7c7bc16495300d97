#include "request_check.hpp"

#include <cmath>
#include <sstream>
#include <string>

#include "library_convert.hpp"
#include "primitives/maneuver_solver.hpp"

namespace helix::library_server {
namespace {

using Status = builder::EditOutcome::Status;

std::string number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

builder::EditOutcome refused(const std::string& what) {
  return builder::EditOutcome{Status::kRejected, library::kNoId, what};
}

// n_max and duration_guess: a number, or <= 0 for the default (a NaN is not a default);
// max_grid_elements within the refinement's largest grid, or 0 for the default.
builder::EditOutcome maneuver_options_problem(const helix::PrimitiveRequest& r) {
  if (std::isnan(r.n_max()) || std::isinf(r.n_max()) || (r.n_max() > 0.0 && r.n_max() <= 1.0)) {
    return refused("n_max " + number(r.n_max()) +
                   ": must be a load factor > 1, or <= 0 for the library's");
  }
  if (!std::isfinite(r.duration_guess())) {
    return refused("duration_guess " + number(r.duration_guess()) +
                   ": must be finite (s), or <= 0 for the server's");
  }
  const auto most =
      static_cast<std::uint32_t>(primitives::ManeuverOptions{}.max_elements_verification);
  if (r.max_grid_elements() == 1 || r.max_grid_elements() > most) {
    return refused("max_grid_elements " + std::to_string(r.max_grid_elements()) +
                   ": must be in 2.." + std::to_string(most) + ", or 0 for the server's");
  }
  return builder::EditOutcome{Status::kDone, library::kNoId, ""};
}

}  // namespace

builder::EditOutcome check_request(const helix::PrimitiveRequest& r,
                                   const library::MotionLibrary& library) {
  switch (r.request_kind()) {
    case helix::PRIMITIVE_REQUEST_KIND_ADD_TRIM:
      return builder::check_add_trim(library, r.name().to_string(),
                                     convert::from_idl(r.condition()));
    case helix::PRIMITIVE_REQUEST_KIND_ADD_MANEUVER: {
      auto check = maneuver_options_problem(r);
      return check.status == Status::kDone
                 ? builder::check_add_maneuver(library, r.from_trim_id(), r.to_trim_id())
                 : check;
    }
    case helix::PRIMITIVE_REQUEST_KIND_REMOVE_TRIM:
    case helix::PRIMITIVE_REQUEST_KIND_REMOVE_MANEUVER:
      return builder::EditOutcome{Status::kDone, library::kNoId, ""};
  }
  return refused("unknown request kind " + std::to_string(static_cast<int>(r.request_kind())));
}

}  // namespace helix::library_server
