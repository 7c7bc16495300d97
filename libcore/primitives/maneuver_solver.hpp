// Maneuvers M_ij (section II-C): the optimal-control problem (26) with J = Delta t + integral of
// the control terms (section IV-A), transcribed (31)-(33) on uniform grids refined from 2
// elements with warm starts, solved by the augmented-Lagrangian loop around Ceres (sparse normal
// Cholesky), then verified by CVODE re-simulation.
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "library/motion_library.hpp"
#include "primitives/augmented_lagrangian.hpp"
#include "primitives/refinement.hpp"
#include "primitives/transcription.hpp"
#include "primitives/verification.hpp"
#include "vehicle/model.hpp"

namespace helix::primitives {

// The solver of one grid's NLP (the problem holds the unknowns, their bounds and the objective;
// `constraints` the transcription's equalities and inequalities), leaving the solution in the
// problem's parameter blocks. Empty: the augmented Lagrangian around Ceres, the production path.
// A cross-check substitutes another method on the same NLP (libcore/crosscheck: IPOPT).
using GridNlpSolver = std::function<AlResult(ceres::Problem& problem,
                                             AugmentedLagrangian& constraints, const AlOptions&)>;

struct ManeuverOptions {
  vehicle::Environment environment;
  double n_max = 1.5;             // (26f) load factor limit at every node
  double power_margin = 0.0;      // (26f) P_req <= (1 - margin) P_avail at every node
  bool zero_track_change = true;  // Delta chi = 0 (the paper's choice for every maneuver)
  // Delta r . e3 = 0: the maneuver ends at its start altitude (for maneuvers between two level
  // trims, so that the smoother's horizontal closure (39)-(42) holds in 3-D).
  bool zero_altitude_change = false;
  // Delta r . e2 = 0 in L: the maneuver ends on its start line (for maneuvers between two
  // straight trims, e.g. speed changes: a straight segment cannot absorb a lateral offset).
  bool zero_lateral_change = false;
  // Components of Delta r (27) in L fixed at the end (m; unset: free), e.g. the continuous
  // minimum-time turn that must end on a given line (issue 16, libcore/quantization).
  std::array<std::optional<double>, 3> end_r_local;
  double max_control_rate = 1.0;  // rad/s, |u_dot| bound of all four controls (see docs)
  // Cost (26a): J = Delta t + integral of control_weight |(u - u_lin(t)) / control_reference|^2
  // + rate_weight |u_dot / rate_reference|^2 dt, u_lin the linear blend of the two trims'
  // controls (deviations rather than absolute controls: see docs/primitives.md).
  double control_weight = 1.0;
  double control_reference = 0.05;  // rad
  double rate_weight = 1.0;
  double rate_reference = 0.1;  // rad/s
  double min_duration = 0.1;    // s, bounds of the free final time
  double max_duration = 30.0;
  double initial_duration = 0.0;  // s, 0: estimated from the two trims
  // The first grid of the refinement. Not 2: that grid has as many unknowns as equalities (33
  // against 33-34) and no solver found it feasible in any maneuver (docs/primitives.md).
  int initial_elements = 4;
  // The refinement's stopping rule and its caps: refinement.hpp.
  int max_elements = RefinementOptions{}.max_elements;
  int max_elements_verification = RefinementOptions{}.max_elements_verification;
  double refinement_tolerance = RefinementOptions{}.refinement_tolerance;
  double duration_tolerance = RefinementOptions{}.duration_tolerance;
  AlOptions al = default_al();
  // Each model evaluation of an iterate made once (model_cache.hpp); off only to show it changes
  // nothing.
  bool model_cache = true;
  GridNlpSolver grid_solver;
  bool verify = RefinementOptions{}.verify;
  VerificationOptions verification;

  static AlOptions default_al() {
    AlOptions a;
    a.constraint_tolerance = 1e-6;
    a.optimality_tolerance = 1e-3;
    a.max_outer_iterations = 20;
    a.max_inner_iterations = 100;
    a.initial_penalty = 100.0;
    return a;
  }
};

// One grid of the refinement sequence.
struct GridLevel {
  int elements = 0;
  double duration = 0.0;
  double finer_defect = 0.0;  // max scaled defect of the solution on the subdivided grid
  double cost = 0.0;          // s, J (26a) of the solution on this grid
  AlResult al;
};

enum class ManeuverStatus {
  kConverged,       // accepted by the stopping rule on the final grid, verified when asked
  kNotConverged,    // the augmented Lagrangian did not converge on the final grid
  kNotVerified,     // converged, but the CVODE re-simulation ends outside the tolerances
  kNotRefined,      // converged (and verified), but refinement stopped short of the rule
  kInvalidRequest,  // an end trim's load factor exceeds n_max: infeasible at that end
  kStopped,         // the caller's stop request (AlOptions::stop) ended it: no answer
};

struct ManeuverSolution {
  ManeuverStatus status = ManeuverStatus::kNotConverged;
  std::string reason;  // why not; empty when ok()
  library::Maneuver maneuver;
  Grid grid;          // the final transcription (unscaled)
  double cost = 0.0;  // s, J (26a) on the final grid
  std::vector<GridLevel> levels;
  bool ok() const { return status == ManeuverStatus::kConverged; }
};

ManeuverSolution solve_maneuver(const vehicle::VehicleParams& params, const library::Trim& from,
                                const library::Trim& to, const ManeuverOptions& options = {});

}  // namespace helix::primitives
