// Runs a library build (libcore/builder's pure tasks) on a pool of threads: all trims,
// then all maneuvers. Results are placed by task index, so the library is identical
// whatever the thread count or completion order. Used by `helix library build` and
// helix-library-server.
#pragma once

#include <functional>
#include <string>

#include "builder/library_definition.hpp"
#include "library/motion_library.hpp"
#include "vehicle/vehicle_params.hpp"

namespace helix::services {

struct BuildEvent {
  enum class Kind { kTrim, kManeuver } kind = Kind::kTrim;
  std::size_t index = 0;  // 1-based within its kind
  std::size_t total = 0;
  std::string name;
  std::string reason;                          // why not; empty when the primitive was solved
  library::SolverReport report;                // solve_time filled (wall clock)
  library::ManeuverVerification verification;  // maneuvers
  bool ok() const { return reason.empty(); }
};

struct BuildSummary {
  library::MotionLibrary library;
  std::size_t trims_failed = 0;
  std::size_t maneuvers_failed = 0;
  double wall_time = 0.0;  // s
};

// `threads` <= 0: one per core. `progress` is called from the worker threads, one call at a
// time (serialised by the runner).
BuildSummary build_library(const builder::LibraryDefinition& definition,
                           const vehicle::VehicleParams& params, const std::string& vehicle_name,
                           int threads, const std::function<void(const BuildEvent&)>& progress);

}  // namespace helix::services
