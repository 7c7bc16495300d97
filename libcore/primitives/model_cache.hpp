// The model at the transcription's states, evaluated once per iterate. The defect (33b) and the
// path constraints (26f) of each element ask for f(X), df/dX and the path outputs at its two
// nodes and its Hermite-Simpson midpoint: 7 Jet evaluations per element of 2 points of its own
// (the nodes are shared with the neighbours), which were 2/3 of a maneuver solve's time
// (docs/primitives.md, "Where the time goes"). Entries are keyed by the state's exact bits, so
// every answer is the one the model gives (the solution is bit-identical with and without);
// direct-mapped with a fixed number of slots (a colliding state replaces the older one), all
// allocated at construction. One per solve: not thread-safe (the solver runs one thread).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "primitives/dynamics_jacobian.hpp"

namespace helix::primitives {

class ModelCache {
 public:
  ModelCache(const vehicle::VehicleParams* p, const vehicle::Environment& env,
             std::size_t slots = 2048);

  // As primitives::rhs and primitives::path_outputs.
  RhsVec rhs(const StateVec& z, RhsJacobian* jacobian);
  PathOutputs path_outputs(const StateVec& z, bool gradients);

  std::int64_t evaluations() const { return evaluations_; }  // of the model
  std::int64_t requests() const { return requests_; }

 private:
  struct Entry {
    StateVec z = StateVec::Zero();
    bool valid = false;
    ModelEvaluation value;
  };
  const ModelEvaluation& at(const StateVec& z, bool derivatives);

  const vehicle::VehicleParams* p_;
  vehicle::Environment env_;
  std::vector<Entry> values_, derivatives_;  // without and with derivatives
  std::int64_t evaluations_ = 0, requests_ = 0;
};

}  // namespace helix::primitives
