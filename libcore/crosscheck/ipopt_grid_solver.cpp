// The NLP of a ceres::Problem plus an AugmentedLagrangian's constraints as an IPOPT TNLP.
#include "crosscheck/ipopt_grid_solver.hpp"

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

namespace helix::crosscheck {
namespace {

using Ipopt::Index;
using Ipopt::Number;

// One residual block as the TNLP evaluates it: its function, its parameter blocks and, per
// block entry, the TNLP variable it is (-1: fixed, constant block or subset manifold).
struct Block {
  const ceres::CostFunction* function;
  std::vector<double*> parameters;
  std::vector<std::vector<int>> variable;  // [parameter block][entry]
  int first_row = 0;                       // constraints: the row of its first residual
  bool inequality = false;
};

// Entry (row, column) of a row-major matrix with `columns` columns.
std::size_t row_major(int row, int column, int columns) {
  return static_cast<std::size_t>(row) * static_cast<std::size_t>(columns) +
         static_cast<std::size_t>(column);
}

// The free entries of a parameter block: all, none (constant) or a subset manifold's.
std::vector<bool> free_entries(const ceres::Problem& problem, double* values) {
  const int size = problem.ParameterBlockSize(values);
  if (problem.IsParameterBlockConstant(values)) return std::vector<bool>(size, false);
  if (!problem.HasManifold(values)) return std::vector<bool>(size, true);
  const ceres::Manifold* m = problem.GetManifold(values);
  const int tangent = m->TangentSize();
  std::vector<double> j(static_cast<std::size_t>(size * tangent), 0.0);
  m->PlusJacobian(values, j.data());
  std::vector<bool> out(static_cast<std::size_t>(size), false);
  int free = 0;
  for (int i = 0; i < size; ++i) {
    for (int k = 0; k < tangent; ++k) {
      const double e = j[row_major(i, k, tangent)];
      if (e != 0.0 && e != 1.0) {
        throw std::invalid_argument("IPOPT cross-check: only subset manifolds are supported");
      }
      if (e == 1.0) {
        out[static_cast<std::size_t>(i)] = true;
        ++free;
      }
    }
  }
  if (free != tangent) {
    throw std::invalid_argument("IPOPT cross-check: only subset manifolds are supported");
  }
  return out;
}

class GridNlp final : public Ipopt::TNLP {
 public:
  GridNlp(ceres::Problem& problem, primitives::AugmentedLagrangian& constraints,
          const primitives::AlOptions& al)
      : problem_(problem), al_(al) {
    // Variables in the order the residuals first use them (deterministic, unlike addresses).
    for (const ceres::ResidualBlockId id : constraints.objective_blocks()) {
      std::vector<double*> parameters;
      problem.GetParameterBlocksForResidualBlock(id, &parameters);
      objective_.push_back(make_block(problem.GetCostFunctionForResidualBlock(id), parameters));
    }
    for (const primitives::AugmentedLagrangian::Constraint& c : constraints.constraints()) {
      Block b = make_block(c.function, c.blocks);
      b.first_row = rows_;
      b.inequality = c.inequality;
      rows_ += c.function->num_residuals();
      constraints_.push_back(std::move(b));
    }
    for (const Block& b : constraints_) {
      for (int r = 0; r < b.function->num_residuals(); ++r) {
        for (const std::vector<int>& entries : b.variable) {
          for (const int v : entries) {
            if (v >= 0) ++jacobian_nonzeros_;
          }
        }
      }
    }
  }

  int iterations() const { return iterations_; }
  bool stopped() const { return stopped_; }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = static_cast<Index>(variables_.size());
    m = rows_;
    nnz_jac_g = jacobian_nonzeros_;
    nnz_h_lag = 0;
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    for (Index i = 0; i < n; ++i) {
      const Variable& v = variables_[static_cast<std::size_t>(i)];
      x_l[i] = problem_.GetParameterLowerBound(v.block, v.index);
      x_u[i] = problem_.GetParameterUpperBound(v.block, v.index);
    }
    for (const Block& b : constraints_) {
      for (int r = 0; r < b.function->num_residuals(); ++r) {
        g_l[b.first_row + r] = b.inequality ? -1e20 : 0.0;
        g_u[b.first_row + r] = 0.0;
      }
    }
    return m == rows_;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* /*z_L*/,
                          Number* /*z_U*/, Index /*m*/, bool init_lambda,
                          Number* /*lambda*/) override {
    if (init_z || init_lambda) return false;
    if (init_x) {
      for (Index i = 0; i < n; ++i) {
        const Variable& v = variables_[static_cast<std::size_t>(i)];
        x[i] = v.block[v.index];
      }
    }
    return true;
  }

  bool eval_f(Index n, const Number* x, bool /*new_x*/, Number& obj_value) override {
    set(n, x);
    obj_value = 0.0;
    for (const Block& b : objective_) {
      if (!evaluate(b, false)) return false;
      for (const double r : residuals_) obj_value += 0.5 * r * r;
    }
    return std::isfinite(obj_value);
  }

  bool eval_grad_f(Index n, const Number* x, bool /*new_x*/, Number* grad_f) override {
    set(n, x);
    std::fill(grad_f, grad_f + n, 0.0);
    for (const Block& b : objective_) {
      if (!evaluate(b, true)) return false;
      const int rows = b.function->num_residuals();
      for (std::size_t p = 0; p < b.parameters.size(); ++p) {
        const int size = static_cast<int>(b.variable[p].size());
        for (int j = 0; j < size; ++j) {
          const int v = b.variable[p][static_cast<std::size_t>(j)];
          if (v < 0) continue;
          for (int r = 0; r < rows; ++r) {
            grad_f[v] +=
                residuals_[static_cast<std::size_t>(r)] * jacobians_[p][row_major(r, j, size)];
          }
        }
      }
    }
    return true;
  }

  bool eval_g(Index n, const Number* x, bool /*new_x*/, Index /*m*/, Number* g) override {
    set(n, x);
    for (const Block& b : constraints_) {
      if (!evaluate(b, false)) return false;
      for (std::size_t r = 0; r < residuals_.size(); ++r) g[b.first_row + r] = residuals_[r];
    }
    return true;
  }

  bool eval_jac_g(Index n, const Number* x, bool /*new_x*/, Index /*m*/, Index /*nele_jac*/,
                  Index* iRow, Index* jCol, Number* values) override {
    Index k = 0;
    if (values == nullptr) {
      for (const Block& b : constraints_) {
        for (int r = 0; r < b.function->num_residuals(); ++r) {
          for (const std::vector<int>& entries : b.variable) {
            for (const int v : entries) {
              if (v < 0) continue;
              iRow[k] = b.first_row + r;
              jCol[k] = v;
              ++k;
            }
          }
        }
      }
      return true;
    }
    set(n, x);
    for (const Block& b : constraints_) {
      if (!evaluate(b, true)) return false;
      for (int r = 0; r < b.function->num_residuals(); ++r) {
        for (std::size_t p = 0; p < b.parameters.size(); ++p) {
          const int size = static_cast<int>(b.variable[p].size());
          for (int j = 0; j < size; ++j) {
            if (b.variable[p][static_cast<std::size_t>(j)] < 0) continue;
            values[k++] = jacobians_[p][row_major(r, j, size)];
          }
        }
      }
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn /*status*/, Index n, const Number* x,
                         const Number* /*z_L*/, const Number* /*z_U*/, Index /*m*/,
                         const Number* /*g*/, const Number* /*lambda*/, Number /*obj_value*/,
                         const Ipopt::IpoptData* /*ip_data*/,
                         Ipopt::IpoptCalculatedQuantities* /*ip_cq*/) override {
    set(n, x);
  }

  bool intermediate_callback(Ipopt::AlgorithmMode /*mode*/, Index iter, Number /*obj_value*/,
                             Number /*inf_pr*/, Number /*inf_du*/, Number /*mu*/, Number /*d_norm*/,
                             Number /*regularization_size*/, Number /*alpha_du*/,
                             Number /*alpha_pr*/, Index /*ls_trials*/,
                             const Ipopt::IpoptData* /*ip_data*/,
                             Ipopt::IpoptCalculatedQuantities* /*ip_cq*/) override {
    iterations_ = iter;
    if (al_.stop && al_.stop()) stopped_ = true;
    return !stopped_;
  }

 private:
  struct Variable {
    double* block;
    int index;
  };

  Block make_block(const ceres::CostFunction* function, const std::vector<double*>& parameters) {
    Block b{function, parameters, {}, 0, false};
    for (double* p : parameters) {
      auto it = index_.find(p);
      if (it == index_.end()) {
        const std::vector<bool> free = free_entries(problem_, p);
        std::vector<int> entries(free.size(), -1);
        for (std::size_t i = 0; i < free.size(); ++i) {
          if (!free[i]) continue;
          entries[i] = static_cast<int>(variables_.size());
          variables_.push_back({p, static_cast<int>(i)});
        }
        it = index_.emplace(p, std::move(entries)).first;
      }
      b.variable.push_back(it->second);
    }
    return b;
  }

  void set(Index n, const Number* x) {
    for (Index i = 0; i < n; ++i) {
      const Variable& v = variables_[static_cast<std::size_t>(i)];
      v.block[v.index] = x[i];
    }
  }

  // residuals_ (and jacobians_ when asked) of one block at the current values.
  bool evaluate(const Block& b, bool with_jacobians) {
    residuals_.assign(static_cast<std::size_t>(b.function->num_residuals()), 0.0);
    jacobians_.resize(b.parameters.size());
    jacobian_pointers_.assign(b.parameters.size(), nullptr);
    for (std::size_t p = 0; p < b.parameters.size() && with_jacobians; ++p) {
      jacobians_[p].assign(residuals_.size() * b.variable[p].size(), 0.0);
      jacobian_pointers_[p] = jacobians_[p].data();
    }
    const bool ok = b.function->Evaluate(b.parameters.data(), residuals_.data(),
                                         with_jacobians ? jacobian_pointers_.data() : nullptr);
    return ok && std::all_of(residuals_.begin(), residuals_.end(),
                             [](double r) { return std::isfinite(r); });
  }

  ceres::Problem& problem_;
  const primitives::AlOptions& al_;
  std::unordered_map<double*, std::vector<int>> index_;
  std::vector<Variable> variables_;
  std::vector<Block> objective_;
  std::vector<Block> constraints_;
  int rows_ = 0;
  Index jacobian_nonzeros_ = 0;
  std::vector<double> residuals_;
  std::vector<std::vector<double>> jacobians_;
  std::vector<double*> jacobian_pointers_;
  int iterations_ = 0;
  bool stopped_ = false;
};

std::string status_text(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded:
      return "solved";
    case Ipopt::Solved_To_Acceptable_Level:
      return "solved to acceptable level";
    case Ipopt::Infeasible_Problem_Detected:
      return "infeasible problem detected";
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return "search direction too small";
    case Ipopt::Diverging_Iterates:
      return "diverging iterates";
    case Ipopt::User_Requested_Stop:
      return "stopped by the caller";
    case Ipopt::Maximum_Iterations_Exceeded:
      return "maximum iterations exceeded";
    case Ipopt::Restoration_Failed:
      return "restoration failed";
    case Ipopt::Error_In_Step_Computation:
      return "error in step computation";
    case Ipopt::Invalid_Number_Detected:
      return "invalid number detected";
    default:
      return "IPOPT status " + std::to_string(static_cast<int>(s));
  }
}

std::string scientific(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2e", v);
  return text;
}

}  // namespace

primitives::AlResult solve_with_ipopt(ceres::Problem& problem,
                                      primitives::AugmentedLagrangian& constraints,
                                      const primitives::AlOptions& al,
                                      const IpoptOptions& options) {
  Ipopt::SmartPtr<GridNlp> nlp = new GridNlp(problem, constraints, al);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  Ipopt::OptionsList& o = *app->Options();
  o.SetStringValue("sb", "yes");
  o.SetIntegerValue("print_level", options.print_level);
  o.SetStringValue("hessian_approximation", "limited-memory");
  o.SetStringValue("nlp_scaling_method", "none");  // the transcription's own scaling, as Ceres'
  o.SetNumericValue("tol", options.tolerance);
  o.SetNumericValue("acceptable_tol", options.acceptable_tolerance);
  o.SetNumericValue("constr_viol_tol", al.constraint_tolerance);
  // Bounds held as stated, as Ceres holds them (IPOPT relaxes them by 1e-8 by default).
  o.SetNumericValue("bound_relax_factor", 0.0);
  o.SetIntegerValue("max_iter", options.max_iterations);
  primitives::AlResult res;
  if (app->Initialize() != Ipopt::Solve_Succeeded) {
    res.reason = "IPOPT did not initialise";
    return res;
  }
  const Ipopt::ApplicationReturnStatus status =
      app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(nlp));
  res.outer_iterations = 1;
  res.inner_iterations = nlp->iterations();
  res.violation = constraints.violation();
  res.optimality = constraints.optimality();
  const bool solved =
      status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
  if (nlp->stopped()) {
    res.status = primitives::AlResult::Status::kStopped;
    res.reason = "stopped by the caller in IPOPT iteration " + std::to_string(res.inner_iterations);
  } else if (!std::isfinite(res.violation)) {
    res.status = primitives::AlResult::Status::kNotFinite;
    res.reason = "constraint values not finite";
  } else if (solved && res.violation <= al.constraint_tolerance) {
    res.status = primitives::AlResult::Status::kConverged;
  } else {
    res.reason = "IPOPT: " + status_text(status) + " after " +
                 std::to_string(res.inner_iterations) + " iterations, violation " +
                 scientific(res.violation) + " (tolerance " + scientific(al.constraint_tolerance) +
                 ")";
  }
  return res;
}

primitives::GridNlpSolver ipopt_grid_solver(const IpoptOptions& options) {
  return [options](ceres::Problem& problem, primitives::AugmentedLagrangian& constraints,
                   const primitives::AlOptions& al) {
    return solve_with_ipopt(problem, constraints, al, options);
  };
}

}  // namespace helix::crosscheck
