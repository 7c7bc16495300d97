// The grid refinement's stopping rule (refinement.hpp).
#include "primitives/refinement.hpp"

#include <cmath>

namespace helix::primitives {

bool converged_in_tolerance(const GridLevelResult& level, const RefinementOptions& options) {
  return level.converged && level.finer_defect <= options.refinement_tolerance;
}

bool duration_settled(const GridLevelResult& level, const RefinementState& state,
                      const RefinementOptions& options) {
  return state.has_previous && std::abs(level.duration - state.previous_duration) <=
                                   options.duration_tolerance * level.duration;
}

RefinementDecision decide_refinement(const GridLevelResult& level, const RefinementState& state,
                                     const RefinementOptions& options) {
  const bool settled = duration_settled(level, state, options);
  const bool fine_enough = converged_in_tolerance(level, options) && settled;
  const bool at_cap = 2 * level.elements > options.max_elements;
  const bool at_verification_cap = 2 * level.elements > options.max_elements_verification;
  if (fine_enough || (at_cap && level.converged && settled)) {
    if (!options.verify)
      return fine_enough ? RefinementDecision::kAccept : RefinementDecision::kStop;
    switch (level.verification) {
      case GridVerification::kNotRun:
        return RefinementDecision::kVerify;
      case GridVerification::kPassed:
        return RefinementDecision::kAccept;
      case GridVerification::kFailed:
        return at_verification_cap ? RefinementDecision::kStop : RefinementDecision::kRefine;
    }
  }
  if (at_cap && !level.converged) {
    return options.verify && state.has_fallback ? RefinementDecision::kFallBack
                                                : RefinementDecision::kStop;
  }
  if (at_cap && at_verification_cap) return RefinementDecision::kStop;
  return RefinementDecision::kRefine;
}

}  // namespace helix::primitives
