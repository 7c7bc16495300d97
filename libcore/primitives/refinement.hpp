// The stopping rule of the maneuver grid refinement (section IV-A; docs/primitives.md, "Grid
// refinement"), as a pure decision on the results of one grid level. solve_maneuver solves a
// grid of N elements, asks decide_refinement, and does what it says:
//
//   grid N is fine enough when the AL converged on N, the solution re-evaluated on the
//   subdivided grid 2N has a max scaled defect <= refinement_tolerance ("finer defect") and
//   Delta t changed by <= duration_tolerance (relative) from grid N/2. At the cap
//   (2N > max_elements) a converged solution with settled Delta t is a candidate even when its
//   finer defect stays above the tolerance. A candidate is verified by the CVODE re-simulation
//   (when asked) and accepted if it passes (without verification: accepted if fine enough, else
//   refinement stops); a failed verification refines further up to max_elements_verification.
//   At the cap a converged solution whose Delta t still moves also refines up to
//   max_elements_verification; one that did not converge falls back to the last grid that
//   converged with its finer defect in tolerance (if there is one and verification is asked;
//   kept if it verifies). Anything else stops.
//
// Bounded: every kRefine doubles N, and none is returned once 2N exceeds both max_elements and
// max_elements_verification: at most log2(max_elements_verification / initial_elements) + 1
// grids with the defaults (7 from 4 elements).
#pragma once

namespace helix::primitives {

struct RefinementOptions {
  int max_elements = 128;               // the cap of the refinement proper
  int max_elements_verification = 256;  // a failed verification refines up to this grid
  double refinement_tolerance = 0.005;  // max scaled defect on the subdivided grid
  double duration_tolerance = 1e-2;     // relative change of Delta t from the coarser grid
  bool verify = true;                   // judge candidates by the CVODE re-simulation
};

enum class GridVerification {
  kNotRun,
  kPassed,  // the re-simulation ends within the tolerances
  kFailed,
};

// What one grid level produced.
struct GridLevelResult {
  int elements = 0;           // N
  bool converged = false;     // the augmented Lagrangian converged on N
  double duration = 0.0;      // s, Delta t on N
  double finer_defect = 0.0;  // max scaled defect of the solution on the subdivided grid 2N
  GridVerification verification = GridVerification::kNotRun;  // of grid N
};

// What the coarser grid levels left behind.
struct RefinementState {
  bool has_previous = false;       // grid N/2 was solved
  double previous_duration = 0.0;  // s, its Delta t
  bool has_fallback = false;       // a coarser grid converged with its finer defect in tolerance
};

enum class RefinementDecision {
  kVerify,    // a candidate: re-simulate grid N, then decide again with the verification set
  kAccept,    // grid N is the solution
  kRefine,    // subdivide grid N and solve again (warm start)
  kFallBack,  // verify the last grid that converged in tolerance; keep it if it passes
  kStop,      // grid N is final, not accepted: the solution reports why
};

// Converged with its finer defect within the tolerance: a grid the fall-back may return to.
bool converged_in_tolerance(const GridLevelResult& level, const RefinementOptions& options);

// Delta t settled: |Delta t_N - Delta t_N/2| <= duration_tolerance Delta t_N.
bool duration_settled(const GridLevelResult& level, const RefinementState& state,
                      const RefinementOptions& options);

RefinementDecision decide_refinement(const GridLevelResult& level, const RefinementState& state,
                                     const RefinementOptions& options);

}  // namespace helix::primitives
