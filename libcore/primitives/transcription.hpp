// Direct transcription (31)-(33) of the maneuver problem (26): Hermite-Simpson collocation on N
// uniform finite elements of the free final time Delta t. Nodes carry X = (x, u); the control
// rates w = u_dot are the decision variables, at the nodes and at the element midpoints
// (separated form): w is quadratic in each element, so u is cubic and C1, continuous with the
// trims' controls (26k, 26p). Nodes are shared by neighbouring elements: the state continuity
// (32).
#pragma once

#include <ceres/sized_cost_function.h>

#include <cmath>
#include <vector>

#include "primitives/dynamics_jacobian.hpp"
#include "primitives/model_cache.hpp"
#include "primitives/state_vector.hpp"
#include "vehicle/model.hpp"

namespace helix::primitives {

// Unknown = scale * (scaled variable of Ceres); defects are divided by the state scales.
struct Scales {
  StateVec x = StateVec::Ones();
  RateVec w = RateVec::Ones();
  double duration = 1.0;
};

// The discrete trajectory: N elements, N + 1 nodes, duration Delta t.
struct Grid {
  std::vector<StateVec> x;  // N + 1 nodes
  std::vector<RateVec> w;   // N + 1 nodes
  std::vector<RateVec> wc;  // N element midpoints
  double duration = 0.0;
  int elements() const { return static_cast<int>(x.size()) - 1; }
};

// The Hermite-Simpson midpoint of one element of length h (the interpolant's value there).
StateVec element_midpoint(const vehicle::VehicleParams& p, const vehicle::Environment& env,
                          const StateVec& x0, const RateVec& w0, const StateVec& x1,
                          const RateVec& w1, double h);

// X_c of element k of g.
StateVec element_midpoint(const vehicle::VehicleParams& p, const vehicle::Environment& env,
                          const Grid& g, int k);

// The collocation defect (33b) of one element, unscaled.
StateVec element_defect(const vehicle::VehicleParams& p, const vehicle::Environment& env,
                        const StateVec& x0, const RateVec& w0, const StateVec& x1,
                        const RateVec& w1, const RateVec& wc, double h);

// Max over elements and components of |defect| / scale.
double max_scaled_defect(const vehicle::VehicleParams& p, const vehicle::Environment& env,
                         const Grid& g, const Scales& s);

// Uniform subdivision: every element split in two at its Hermite-Simpson midpoint (warm start).
Grid subdivide(const vehicle::VehicleParams& p, const vehicle::Environment& env, const Grid& g);

// The transcription's control history u(t), t in [0, Delta t]: cubic in each element, its rate
// the quadratic through w_k, w_c, w_k+1 (exactly what the collocation integrates).
vehicle::Controls<double> control_at(const Grid& g, double t);

// What every model residual below holds: the vehicle, its environment, the unknowns' scales and
// the solve's model cache (model_cache.hpp; none: every request evaluates the model).
class ModelTerm {
 protected:
  ModelTerm(const vehicle::VehicleParams* p, const vehicle::Environment& env, const Scales& s,
            ModelCache* cache)
      : p_(p), env_(env), s_(s), cache_(cache) {}
  RhsVec model_rhs(const StateVec& z, RhsJacobian* jacobian) const {
    return cache_ != nullptr ? cache_->rhs(z, jacobian) : rhs(*p_, env_, z, jacobian);
  }
  PathOutputs model_path(const StateVec& z, bool gradients) const {
    return cache_ != nullptr ? cache_->path_outputs(z, gradients)
                             : path_outputs(*p_, env_, z, gradients);
  }
  const vehicle::VehicleParams* p_;
  vehicle::Environment env_;
  Scales s_;
  ModelCache* cache_;
};

// (33b) as a Ceres residual over the scaled (X_k, w_k, X_k+1, w_k+1, w_c, Delta t): exact
// Jacobian by the chain rule through the Hermite-Simpson midpoint, with df/dX from Jets.
class HermiteSimpsonDefect final : public ceres::SizedCostFunction<kNz, kNz, kNu, kNz, kNu, kNu, 1>,
                                   ModelTerm {
 public:
  HermiteSimpsonDefect(const vehicle::VehicleParams* p, const vehicle::Environment& env,
                       const Scales& s, int elements, ModelCache* cache = nullptr)
      : ModelTerm(p, env, s, cache), n_(elements) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  int n_;
};

// (26f) at a node, g <= 0 (scaled): load factor n <= n_max, power required <= available.
class PathConstraint final : public ceres::SizedCostFunction<2, kNz>, ModelTerm {
 public:
  PathConstraint(const vehicle::VehicleParams* p, const vehicle::Environment& env, const Scales& s,
                 double n_max, double power_margin, ModelCache* cache = nullptr)
      : ModelTerm(p, env, s, cache), n_max_(n_max), power_margin_(power_margin) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  double n_max_;
  double power_margin_;
};

// (26f) at an element's Hermite-Simpson midpoint X_c (the state the interpolant passes through
// between two nodes), over the scaled (X_k, w_k, X_k+1, w_k+1, Delta t): exact Jacobian by the
// chain rule through X_c = (X_k + X_k+1)/2 + h/8 (F_k - F_k+1). With the node constraints the
// limits hold at every sample of the maneuver, not only at the nodes.
class MidpointPathConstraint final : public ceres::SizedCostFunction<2, kNz, kNu, kNz, kNu, 1>,
                                     ModelTerm {
 public:
  MidpointPathConstraint(const vehicle::VehicleParams* p, const vehicle::Environment& env,
                         const Scales& s, int elements, double n_max, double power_margin,
                         ModelCache* cache = nullptr)
      : ModelTerm(p, env, s, cache), n_(elements), n_max_(n_max), power_margin_(power_margin) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  int n_;
  double n_max_;
  double power_margin_;
};

// One component of a node as an equality c = (X_i - target) / scale (e.g. Delta chi = 0).
class ComponentEquality final : public ceres::SizedCostFunction<1, kNz> {
 public:
  ComponentEquality(int index, double target, double variable_scale, double scale)
      : index_(index), target_(target), variable_scale_(variable_scale), scale_(scale) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    residuals[0] = (variable_scale_ * parameters[0][index_] - target_) / scale_;
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      for (int k = 0; k < kNz; ++k) jacobians[0][k] = 0.0;
      jacobians[0][index_] = variable_scale_ / scale_;
    }
    return true;
  }

 private:
  int index_;
  double target_;
  double variable_scale_;
  double scale_;
};

// Cost (26a) = Delta t + integral of the control terms, divided by the duration scale T:
// the time term r = sqrt(2 Delta t / T), so 1/2 r^2 = Delta t / T.
class DurationCost final : public ceres::SizedCostFunction<1, 1> {
 public:
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;
};

// Quadrature at one point of weight * |(v - v_ref) / ref|^2: r = sqrt(2 q weight Delta t /
// (N T)) (v - v_ref) / ref, q the quadrature weight per element length (trapezoid: 1 at
// interior nodes; Simpson: 1/3 at interior nodes, 2/3 at midpoints); v = the 4 entries at
// `offset` of a block of size Block (u in X, or w).
template <int Block>
class NodeQuadratureCost final : public ceres::SizedCostFunction<kNu, Block, 1> {
 public:
  NodeQuadratureCost(const RateVec& variable_scale, const RateVec& reference, double ref,
                     double weight_times_q, int elements, int offset)
      : scale_(variable_scale),
        reference_(reference),
        ref_(ref),
        wq_(weight_times_q),
        n_(elements),
        offset_(offset) {}

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const double tau = parameters[1][0];
    if (!(tau > 0.0)) return false;
    const double c = std::sqrt(2.0 * wq_ * tau / n_) / ref_;
    for (int j = 0; j < kNu; ++j) {
      const double dev = scale_(j) * parameters[0][offset_ + j] - reference_(j);
      residuals[j] = c * dev;
      if (jacobians == nullptr) continue;
      if (jacobians[0] != nullptr) {
        for (int k = 0; k < Block; ++k) jacobians[0][j * Block + k] = 0.0;
        jacobians[0][j * Block + offset_ + j] = c * scale_(j);
      }
      if (jacobians[1] != nullptr) jacobians[1][j] = 0.5 * c / tau * dev;
    }
    return true;
  }

 private:
  RateVec scale_;
  RateVec reference_;
  double ref_;
  double wq_;
  int n_;
  int offset_;
};

}  // namespace helix::primitives
