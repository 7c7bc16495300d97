// A library build as independent pure tasks (section IV-A): solve each trim of the
// definition, expand the maneuver rules over the trims that solved, solve each maneuver,
// assemble. Ids follow the definition's order, so a parallel run is deterministic.
#pragma once

#include <vector>

#include "builder/library_definition.hpp"
#include "library/motion_library.hpp"
#include "primitives/maneuver_solver.hpp"
#include "primitives/trim_solver.hpp"

namespace helix::builder {

// Bisection steps of the fastest-turn search: the turn rate is found to
// ω_upper / 2^kFastestTurnSteps (≈ 1e-6 rad/s), a bounded loop.
inline constexpr int kFastestTurnSteps = 20;

// Solves trim spec `index` of the definition. A fastest-turn spec searches the largest
// |turn rate| whose trim is feasible with load factor <= def.turn_n_max (bisection between 0
// and the coordinated-turn bound g tan(acos(1/turn_n_max)) / V).
primitives::TrimSolution solve_trim_spec(const vehicle::VehicleParams& params,
                                         const LibraryDefinition& def, std::size_t index);

// The maneuvers the rules and the explicit list ask for, between the trims that solved
// (`trims` in definition order, failed ones left out), without duplicates, in a fixed order.
std::vector<ManeuverSpec> maneuver_specs(const LibraryDefinition& def,
                                         const std::vector<library::Trim>& trims);

// The maneuver from -> to under the definition's rules (n_max, Δχ = 0 except between two turns,
// Δz = 0 between level trims, Δr·e2 = 0 between straight ones, the Δχ retry out of a turn),
// the other solver options from `base` (e.g. a request's duration guess and element cap). The
// builder and helix-library-server's on-demand maneuvers both solve through here.
primitives::ManeuverSolution solve_maneuver_spec(const vehicle::VehicleParams& params,
                                                 const LibraryDefinition& def,
                                                 const library::Trim& from, const library::Trim& to,
                                                 const primitives::ManeuverOptions& base = {});

struct SolvedManeuver {
  ManeuverSpec spec;
  library::Maneuver maneuver;
};

// Trims and maneuvers get ids 1, 2, ... in the order given; maneuvers are joined to their
// trims by name (a name not among `trims` throws DefinitionError). Revision 1.
library::MotionLibrary assemble_library(const LibraryDefinition& def,
                                        const std::string& vehicle_name,
                                        std::vector<library::Trim> trims,
                                        std::vector<SolvedManeuver> maneuvers);

}  // namespace helix::builder
