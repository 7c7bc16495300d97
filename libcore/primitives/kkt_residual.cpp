// Least-squares multipliers over the free columns F from a sparse LDL^T of the augmented
// system, then the projected KKT residual.
#include "primitives/kkt_residual.hpp"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_set>
#include <vector>

namespace helix::primitives {
namespace {

enum class BoundState { kFree, kAtLower, kAtUpper };

// Bound state of every tangent column (blocks with a manifold carry no bounds here).
std::vector<BoundState> bound_states(ceres::Problem& problem, const std::vector<double*>& blocks) {
  std::vector<BoundState> state;
  for (double* b : blocks) {
    const int size = problem.ParameterBlockSize(b);
    if (problem.HasManifold(b)) {
      state.insert(state.end(), static_cast<std::size_t>(problem.ParameterBlockTangentSize(b)),
                   BoundState::kFree);
      continue;
    }
    for (int j = 0; j < size; ++j) {
      const double lo = problem.GetParameterLowerBound(b, j);
      const double hi = problem.GetParameterUpperBound(b, j);
      const double tol = 1e-9 * (1.0 + std::abs(b[j]));
      if (b[j] <= lo + tol) {
        state.push_back(BoundState::kAtLower);
      } else if (b[j] >= hi - tol) {
        state.push_back(BoundState::kAtUpper);
      } else {
        state.push_back(BoundState::kFree);
      }
    }
  }
  return state;
}

// The problem's variable blocks in the order its residual blocks first use them. Ceres'
// GetParameterBlocks lists them by address, so the multipliers' arithmetic (and the residual's
// last digits) changed with where the heap put the grid: solving the same maneuver twice in one
// process gave optimality 4.11775761e-07 and 4.11775931e-07.
std::vector<double*> variable_blocks(ceres::Problem& problem) {
  std::vector<ceres::ResidualBlockId> residuals;
  problem.GetResidualBlocks(&residuals);
  std::vector<double*> blocks, used;
  std::unordered_set<double*> seen;
  for (ceres::ResidualBlockId r : residuals) {
    problem.GetParameterBlocksForResidualBlock(r, &used);
    for (double* b : used) {
      if (!problem.IsParameterBlockConstant(b) && seen.insert(b).second) blocks.push_back(b);
    }
  }
  return blocks;
}

}  // namespace

double kkt_residual(ceres::Problem& problem, const std::vector<ceres::ResidualBlockId>& objective,
                    const std::vector<ConstraintBlock>& constraints,
                    const std::vector<bool>& row_active) {
  const std::vector<double*> blocks = variable_blocks(problem);
  ceres::Problem::EvaluateOptions f_options;
  f_options.parameter_blocks = blocks;
  f_options.residual_blocks = objective;
  std::vector<double> g;
  if (!problem.Evaluate(f_options, nullptr, nullptr, &g, nullptr)) {
    return std::numeric_limits<double>::infinity();
  }
  ceres::Problem::EvaluateOptions c_options;
  c_options.parameter_blocks = blocks;
  std::vector<bool> row_is_inequality;
  for (const ConstraintBlock& c : constraints) {
    c_options.residual_blocks.push_back(c.id);
    const int rows = problem.GetCostFunctionForResidualBlock(c.id)->num_residuals();
    row_is_inequality.insert(row_is_inequality.end(), static_cast<std::size_t>(rows), c.inequality);
  }
  ceres::CRSMatrix a_crs;
  if (!problem.Evaluate(c_options, nullptr, nullptr, nullptr, &a_crs)) {
    return std::numeric_limits<double>::infinity();
  }
  const std::vector<BoundState> state = bound_states(problem, blocks);
  const int n = static_cast<int>(g.size());
  const int m = a_crs.num_rows;
  if (row_active.size() != static_cast<std::size_t>(m)) {
    return std::numeric_limits<double>::infinity();
  }

  using Sparse = Eigen::SparseMatrix<double, Eigen::RowMajor>;
  std::vector<Eigen::Triplet<double>> all_entries;
  std::vector<Eigen::Triplet<double>> free_entries;
  for (int r = 0; r < m; ++r) {
    if (!row_active[static_cast<std::size_t>(r)]) continue;
    for (int k = a_crs.rows[static_cast<std::size_t>(r)];
         k < a_crs.rows[static_cast<std::size_t>(r) + 1]; ++k) {
      const int col = a_crs.cols[static_cast<std::size_t>(k)];
      const double v = a_crs.values[static_cast<std::size_t>(k)];
      all_entries.emplace_back(r, col, v);
      if (state[static_cast<std::size_t>(col)] == BoundState::kFree)
        free_entries.emplace_back(r, col, v);
    }
  }
  Sparse a(m, n);
  a.setFromTriplets(all_entries.begin(), all_entries.end());
  Sparse a_free(m, n);
  a_free.setFromTriplets(free_entries.begin(), free_entries.end());
  Eigen::VectorXd g_free = Eigen::Map<const Eigen::VectorXd>(g.data(), n);
  for (int j = 0; j < n; ++j) {
    if (state[static_cast<std::size_t>(j)] != BoundState::kFree) g_free(j) = 0.0;
  }

  // The least-squares problem min |g_F + A_F^T lambda| through its augmented (quasi-definite)
  // system [[I, A_F^T], [A_F, -delta I]] [r; mu] = [g_F; 0], lambda = -mu: the normal equations
  // A_F A_F^T would be dense (every defect row depends on Delta t); here the Delta t column is
  // a single dense row and column that the AMD ordering eliminates last. delta regularises the
  // empty rows of inactive inequalities (lambda = 0 there).
  double diag_max = 0.0;
  for (int r = 0; r < m; ++r) diag_max = std::max(diag_max, a_free.row(r).squaredNorm());
  const double delta = 1e-14 * std::max(diag_max, 1.0);
  std::vector<Eigen::Triplet<double>> k_entries;
  k_entries.reserve(2 * free_entries.size() + static_cast<std::size_t>(n + m));
  for (int j = 0; j < n; ++j) k_entries.emplace_back(j, j, 1.0);
  for (int r = 0; r < m; ++r) k_entries.emplace_back(n + r, n + r, -delta);
  for (const Eigen::Triplet<double>& t : free_entries) {
    k_entries.emplace_back(n + t.row(), t.col(), t.value());
    k_entries.emplace_back(t.col(), n + t.row(), t.value());
  }
  Eigen::SparseMatrix<double> kkt(n + m, n + m);
  kkt.setFromTriplets(k_entries.begin(), k_entries.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(kkt);
  if (ldlt.info() != Eigen::Success) return std::numeric_limits<double>::infinity();
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n + m);
  rhs.head(n) = g_free;
  const Eigen::VectorXd solution = ldlt.solve(rhs);
  const Eigen::VectorXd lambda = -solution.tail(m);

  const Eigen::VectorXd residual =
      Eigen::Map<const Eigen::VectorXd>(g.data(), n) + a.transpose() * lambda;
  double omega = 0.0;
  for (int j = 0; j < n; ++j) {
    const double rj = residual(j);
    switch (state[static_cast<std::size_t>(j)]) {
      case BoundState::kFree:
        omega = std::max(omega, std::abs(rj));
        break;
      case BoundState::kAtLower:  // KKT: rj >= 0 (the bound's multiplier takes it)
        omega = std::max(omega, std::max(0.0, -rj));
        break;
      case BoundState::kAtUpper:
        omega = std::max(omega, std::max(0.0, rj));
        break;
    }
  }
  // A negative multiplier of an active inequality: its row's pull on the gradient is not
  // allowed (moving inside would lower f); counted in the same gradient units.
  for (int r = 0; r < m; ++r) {
    if (!row_is_inequality[static_cast<std::size_t>(r)] || lambda(r) >= 0.0) continue;
    double row_norm = 0.0;
    for (Sparse::InnerIterator it(a, r); it; ++it)
      row_norm = std::max(row_norm, std::abs(it.value()));
    omega = std::max(omega, -lambda(r) * row_norm);
  }
  return omega;
}

}  // namespace helix::primitives
