// Augmented-Lagrangian terms as Ceres cost functions and the outer multiplier/penalty loop.
#include "primitives/augmented_lagrangian.hpp"

#include "primitives/kkt_residual.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace helix::primitives {

// Wraps a constraint cost function c(x) into the AL residual of its kind; reads mu and its
// multipliers at every evaluation, so the problem is built once for all outer iterations.
class AugmentedLagrangian::Term final : public ceres::CostFunction {
 public:
  Term(ceres::CostFunction* c, bool inequality, const double* mu, std::vector<double*> blocks)
      : c_(c), inequality_(inequality), mu_(mu), blocks_(std::move(blocks)) {
    set_num_residuals(c->num_residuals());
    *mutable_parameter_block_sizes() = c->parameter_block_sizes();
    lambda_.assign(static_cast<std::size_t>(c->num_residuals()), 0.0);
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    if (!c_->Evaluate(parameters, residuals, jacobians)) return false;
    const double mu = *mu_;
    const double s = std::sqrt(mu);
    const std::vector<int32_t>& sizes = parameter_block_sizes();
    for (int i = 0; i < num_residuals(); ++i) {
      const double shifted = residuals[i] + lambda_[static_cast<std::size_t>(i)] / mu;
      const bool active = !inequality_ || force_active_ || shifted > 0.0;
      residuals[i] = active ? s * shifted : 0.0;
      if (jacobians == nullptr) continue;
      for (std::size_t b = 0; b < sizes.size(); ++b) {
        if (jacobians[b] == nullptr) continue;
        double* row = jacobians[b] + static_cast<std::ptrdiff_t>(i) * sizes[b];
        for (int j = 0; j < sizes[b]; ++j) row[j] = active ? s * row[j] : 0.0;
      }
    }
    return true;
  }

  // The raw constraint values at the current variables.
  std::vector<double> values() const {
    std::vector<double> c(static_cast<std::size_t>(num_residuals()), 0.0);
    c_->Evaluate(blocks_.data(), c.data(), nullptr);
    return c;
  }

  double violation() const {
    double v = 0.0;
    for (const double c : values()) v = std::max(v, inequality_ ? std::max(c, 0.0) : std::abs(c));
    return v;
  }

  void update_multipliers() {
    const std::vector<double> c = values();
    const double mu = *mu_;
    for (std::size_t i = 0; i < c.size(); ++i) {
      lambda_[i] += mu * c[i];
      if (inequality_) lambda_[i] = std::max(0.0, lambda_[i]);
    }
  }

  bool inequality() const { return inequality_; }
  const ceres::CostFunction* function() const { return c_.get(); }
  const std::vector<double*>& blocks() const { return blocks_; }
  // Evaluate an inequality row as active whatever its multiplier (for the KKT residual).
  void set_force_active(bool on) { force_active_ = on; }

 private:
  std::unique_ptr<ceres::CostFunction> c_;
  bool inequality_;
  const double* mu_;
  std::vector<double*> blocks_;
  std::vector<double> lambda_;
  bool force_active_ = false;
};

AugmentedLagrangian::AugmentedLagrangian(ceres::Problem* problem) : problem_(problem) {}

void AugmentedLagrangian::add_equality(ceres::CostFunction* constraint,
                                       const std::vector<double*>& blocks) {
  terms_.push_back(new Term(constraint, false, &mu_, blocks));
  constraint_blocks_.push_back({problem_->AddResidualBlock(terms_.back(), nullptr, blocks), false});
}

void AugmentedLagrangian::add_inequality(ceres::CostFunction* constraint,
                                         const std::vector<double*>& blocks) {
  terms_.push_back(new Term(constraint, true, &mu_, blocks));
  constraint_blocks_.push_back({problem_->AddResidualBlock(terms_.back(), nullptr, blocks), true});
}

std::vector<AugmentedLagrangian::Constraint> AugmentedLagrangian::constraints() const {
  std::vector<Constraint> out;
  out.reserve(terms_.size());
  for (const Term* t : terms_) out.push_back({t->function(), t->blocks(), t->inequality()});
  return out;
}

std::vector<ceres::ResidualBlockId> AugmentedLagrangian::objective_blocks() const {
  std::vector<ceres::ResidualBlockId> all;
  problem_->GetResidualBlocks(&all);
  std::vector<ceres::ResidualBlockId> objective;
  for (const ceres::ResidualBlockId id : all) {
    const bool is_term = std::any_of(constraint_blocks_.begin(), constraint_blocks_.end(),
                                     [&](const ConstraintBlock& c) { return c.id == id; });
    if (!is_term) objective.push_back(id);
  }
  return objective;
}

double AugmentedLagrangian::optimality() const {
  const std::vector<ceres::ResidualBlockId> objective = objective_blocks();
  // Active rows: every equality; an inequality at or above -tolerance (weakly active included).
  std::vector<bool> row_active;
  for (Term* t : terms_) {
    for (const double c : t->values()) row_active.push_back(!t->inequality() || c >= -activity_);
    t->set_force_active(true);
  }
  const double omega = kkt_residual(*problem_, objective, constraint_blocks_, row_active);
  for (Term* t : terms_) t->set_force_active(false);
  return omega;
}

double AugmentedLagrangian::max_violation(int kind) const {
  double v = 0.0;
  for (const Term* t : terms_) {
    if (kind == 1 && t->inequality()) continue;
    if (kind == 2 && !t->inequality()) continue;
    v = std::max(v, t->violation());
  }
  return v;
}

double AugmentedLagrangian::violation() const { return max_violation(0); }
double AugmentedLagrangian::equality_violation() const { return max_violation(1); }
double AugmentedLagrangian::inequality_violation() const { return max_violation(2); }

namespace {
// Ends a Ceres solve when the caller's stop predicate says so.
class StopCallback : public ceres::IterationCallback {
 public:
  explicit StopCallback(const std::function<bool()>& stop) : stop_(stop) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& /*summary*/) override {
    if (stop_ && stop_()) {
      stopped_ = true;
      return ceres::SOLVER_ABORT;
    }
    return ceres::SOLVER_CONTINUE;
  }
  bool stopped() const { return stopped_; }

 private:
  const std::function<bool()>& stop_;
  bool stopped_ = false;
};
}  // namespace

AlResult AugmentedLagrangian::solve(const AlOptions& options, ceres::Solver::Options inner) {
  AlResult res;
  mu_ = options.initial_penalty;
  activity_ = options.constraint_tolerance;
  inner.max_num_iterations = options.max_inner_iterations;
  inner.num_threads = 1;
  inner.logging_type = ceres::SILENT;
  inner.minimizer_progress_to_stdout = false;
  StopCallback stop_callback(options.stop);
  if (options.stop) inner.callbacks.push_back(&stop_callback);
  double previous = violation();
  std::string last_termination;
  for (int k = 1; k <= options.max_outer_iterations; ++k) {
    ceres::Solver::Summary summary;
    ceres::Solve(inner, problem_, &summary);
    res.outer_iterations = k;
    res.inner_iterations += static_cast<int>(summary.iterations.size());
    res.violation = violation();
    res.optimality = optimality();
    res.penalty = mu_;
    last_termination = summary.message;
    if (stop_callback.stopped() || (options.stop && options.stop())) {
      res.status = AlResult::Status::kStopped;
      res.reason = "stopped by the caller in outer iteration " + std::to_string(k) +
                   " (violation " + std::to_string(res.violation) + ")";
      return res;
    }
    if (!std::isfinite(res.violation)) {
      res.status = AlResult::Status::kNotFinite;
      res.reason = "constraint values not finite";
      return res;
    }
    if (res.violation <= options.constraint_tolerance &&
        res.optimality <= options.optimality_tolerance) {
      res.status = AlResult::Status::kConverged;
      return res;
    }
    for (Term* t : terms_) t->update_multipliers();
    // Once feasible, the multipliers alone finish the job: a larger penalty would only make the
    // subproblem ill-conditioned (mu |c| at round-off would dominate the gradient it measures).
    if (res.violation > options.constraint_tolerance &&
        res.violation > options.required_reduction * previous) {
      mu_ = std::min(mu_ * options.penalty_growth, options.max_penalty);
    }
    previous = res.violation;
  }
  std::ostringstream s;
  s << "augmented Lagrangian not converged after " << res.outer_iterations
    << " outer iterations: violation " << res.violation << " (tolerance "
    << options.constraint_tolerance << "), optimality " << res.optimality << " (tolerance "
    << options.optimality_tolerance << "), penalty " << mu_
    << ", last Ceres termination: " << last_termination;
  res.reason = s.str();
  return res;
}

}  // namespace helix::primitives
