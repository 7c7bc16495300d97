// The maneuver OCP (26): initial guess, scaling, the Ceres problem of one grid with its
// augmented-Lagrangian terms, the refinement loop and the describing quantities (27)-(30).
#include "primitives/maneuver_solver.hpp"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>

#include "kinematics/angle.hpp"
#include "kinematics/euler.hpp"
#include "primitives/dynamics_jacobian.hpp"

namespace helix::primitives {
namespace {

StateVec trim_state(const library::Trim& t, double altitude) {
  return pack(t.state(altitude), t.controls);
}

RateVec controls_vec(const vehicle::Controls<double>& u) {
  return RateVec(u.a1, u.b1, u.theta0_mr, u.theta0_tr);
}

double estimated_duration(const library::Trim& from, const library::Trim& to) {
  const double dv = std::abs(to.speed() - from.speed());
  const double dangle = std::abs(to.attitude.phi - from.attitude.phi) +
                        std::abs(to.attitude.theta - from.attitude.theta);
  return std::clamp(2.0 + dv / 1.5 + 6.0 * dangle, 2.0, 20.0);
}

// Every unknown scaled to O(1) over the maneuver: unknown = scale * Ceres variable.
Scales make_scales(const library::Trim& from, const library::Trim& to, double dt0) {
  Scales s;
  const double v = std::max(from.speed(), to.speed());
  s.x.segment<3>(ix::kV).setConstant(5.0);
  s.x.segment<3>(ix::kOmega).setConstant(0.1);
  s.x.segment<3>(ix::kPhi).setConstant(0.1);
  s.x.segment<3>(ix::kR).setConstant(std::max(5.0, 0.2 * v * dt0));
  s.x.segment<kNu>(ix::kU).setConstant(0.02);
  s.w.setConstant(0.05);
  s.duration = dt0;
  return s;
}

// Linear blend of the two trims (the paper's coarse grids make a crude guess good enough).
Grid initial_grid(const StateVec& x0, const StateVec& x1, const library::Trim& from,
                  const library::Trim& to, int n, double dt, double max_rate) {
  Grid g;
  g.duration = dt;
  const RateVec du = x1.tail<kNu>() - x0.tail<kNu>();
  for (int k = 0; k <= n; ++k) {
    const double f = static_cast<double>(k) / n;
    StateVec x = (1.0 - f) * x0 + f * x1;
    x.segment<3>(ix::kR) =
        x0.segment<3>(ix::kR) + f * dt * ((1.0 - 0.5 * f) * from.v_ned() + 0.5 * f * to.v_ned());
    g.x.push_back(x);
    const bool interior = k > 0 && k < n;
    const RateVec w = RateVec((du / dt).cwiseMax(-max_rate).cwiseMin(max_rate));
    g.w.push_back(interior ? w : RateVec::Zero());
    if (k < n) g.wc.push_back(w);
  }
  return g;
}

ceres::Solver::Options sparse_options(const AlOptions& al) {
  ceres::Solver::Options o;
  o.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  o.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
  o.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  o.function_tolerance = 1e-15;
  o.gradient_tolerance = 0.01 * al.optimality_tolerance;
  o.parameter_tolerance = 1e-15;
  o.num_threads = 1;
  return o;
}

// The unknowns of one grid scaled to O(1), as Ceres sees them: nodes xi, node rates eta,
// midpoint rates eta_c, duration tau.
struct ScaledGrid {
  std::vector<StateVec> xi;
  std::vector<RateVec> eta;
  std::vector<RateVec> eta_c;
  double tau = 0.0;
  int n = 0;  // elements

  ScaledGrid(const Grid& g, const Scales& s) : n(g.elements()) {
    const std::size_t nodes = static_cast<std::size_t>(n) + 1;
    xi.resize(nodes);
    eta.resize(nodes);
    eta_c.resize(nodes - 1);
    for (std::size_t k = 0; k < nodes; ++k) {
      xi[k] = g.x[k].cwiseQuotient(s.x);
      eta[k] = g.w[k].cwiseQuotient(s.w);
      if (k + 1 < nodes) eta_c[k] = g.wc[k].cwiseQuotient(s.w);
    }
    tau = g.duration / s.duration;
  }
  void unscale(const Scales& s, Grid& g) const {
    for (std::size_t k = 0; k < xi.size(); ++k) {
      g.x[k] = xi[k].cwiseProduct(s.x);
      g.w[k] = eta[k].cwiseProduct(s.w);
      if (k + 1 < xi.size()) g.wc[k] = eta_c[k].cwiseProduct(s.w);
    }
    g.duration = tau * s.duration;
  }
};

// (31)-(33): the Hermite-Simpson defects, the cost (26a) by Simpson quadrature and the path
// constraints (26f) at the nodes and midpoints.
void add_transcription(const vehicle::VehicleParams& params, const ManeuverOptions& options,
                       const Scales& s, const RateVec& u_from, const RateVec& u_to,
                       ceres::Problem& problem, AugmentedLagrangian& al, ScaledGrid& v,
                       ModelCache* cache) {
  const vehicle::Environment& env = options.environment;
  const int n = v.n;
  const std::size_t nodes = v.xi.size();
  for (std::size_t k = 0; k + 1 < nodes; ++k) {
    al.add_equality(new HermiteSimpsonDefect(&params, env, s, n, cache),
                    {v.xi[k].data(), v.eta[k].data(), v.xi[k + 1].data(), v.eta[k + 1].data(),
                     v.eta_c[k].data(), &v.tau});
    // Simpson weight 4/6 of the rate term at the midpoint.
    problem.AddResidualBlock(
        new NodeQuadratureCost<kNu>(s.w, RateVec::Zero(), options.rate_reference,
                                    options.rate_weight * 2.0 / 3.0, n, 0),
        nullptr, v.eta_c[k].data(), &v.tau);
    for (int j = 0; j < kNu; ++j) {
      problem.SetParameterLowerBound(v.eta_c[k].data(), j, -options.max_control_rate / s.w(j));
      problem.SetParameterUpperBound(v.eta_c[k].data(), j, options.max_control_rate / s.w(j));
    }
  }
  problem.AddResidualBlock(new DurationCost, nullptr, &v.tau);
  for (std::size_t k = 0; k + 1 < nodes; ++k) {
    al.add_inequality(
        new MidpointPathConstraint(&params, env, s, n, options.n_max, options.power_margin, cache),
        {v.xi[k].data(), v.eta[k].data(), v.xi[k + 1].data(), v.eta[k + 1].data(), &v.tau});
  }
  const RateVec u_scale = s.x.tail<kNu>();
  for (std::size_t k = 1; k + 1 < nodes; ++k) {
    const double f = static_cast<double>(k) / n;
    const RateVec u_ref = (1.0 - f) * u_from + f * u_to;
    problem.AddResidualBlock(new NodeQuadratureCost<kNz>(u_scale, u_ref, options.control_reference,
                                                         options.control_weight, n, ix::kU),
                             nullptr, v.xi[k].data(), &v.tau);
    problem.AddResidualBlock(
        new NodeQuadratureCost<kNu>(s.w, RateVec::Zero(), options.rate_reference,
                                    options.rate_weight / 3.0, n, 0),
        nullptr, v.eta[k].data(), &v.tau);
    al.add_inequality(
        new PathConstraint(&params, env, s, options.n_max, options.power_margin, cache),
        {v.xi[k].data()});
  }
}

// (26g-26k): the start node and its rate are the start trim's; (26p): w(Delta t) = 0;
// (26l-26p) fix the end node except its position and heading; Delta chi = 0 is an AL equality
// on the end heading (fixing it outright makes the first coarse solves much less robust), and
// so are the optional zero lateral and altitude changes and any fixed component of Delta r.
void add_boundary_conditions(const ManeuverOptions& options, const Scales& s, double psi_end,
                             const Grid& g, ceres::Problem& problem, AugmentedLagrangian& al,
                             ScaledGrid& v) {
  problem.SetParameterBlockConstant(v.xi.front().data());
  problem.SetParameterBlockConstant(v.eta.front().data());
  problem.SetParameterBlockConstant(v.eta.back().data());
  std::vector<int> fixed;
  for (int i = 0; i < kNz; ++i) {
    const bool is_r = i >= ix::kR && i < ix::kR + 3;
    if (!is_r && i != ix::kPsi) fixed.push_back(i);
  }
  if (options.zero_track_change) {
    al.add_equality(new ComponentEquality(ix::kPsi, psi_end, s.x(ix::kPsi), s.x(ix::kPsi)),
                    {v.xi.back().data()});
  }
  if (options.zero_lateral_change) {
    const int y = ix::kR + 1;
    al.add_equality(new ComponentEquality(y, g.x.front()(y), s.x(y), s.x(y)), {v.xi.back().data()});
  }
  if (options.zero_altitude_change) {
    const int z = ix::kR + 2;
    al.add_equality(new ComponentEquality(z, g.x.front()(z), s.x(z), s.x(z)), {v.xi.back().data()});
  }
  for (int axis = 0; axis < 3; ++axis) {
    const std::optional<double>& target = options.end_r_local[static_cast<std::size_t>(axis)];
    if (!target) continue;
    const int i = ix::kR + axis;
    al.add_equality(new ComponentEquality(i, g.x.front()(i) + *target, s.x(i), s.x(i)),
                    {v.xi.back().data()});
  }
  problem.SetManifold(v.xi.back().data(), new ceres::SubsetManifold(kNz, fixed));
}

// Bounds: controls and their rates (26f), pitch away from the Euler singularity, Delta t.
void add_bounds(const vehicle::VehicleParams& params, const ManeuverOptions& options,
                const Scales& s, ceres::Problem& problem, ScaledGrid& v) {
  for (std::size_t k = 1; k + 1 < v.xi.size(); ++k) {
    for (int j = 0; j < kNu; ++j) {
      const std::size_t jj = static_cast<std::size_t>(j);
      problem.SetParameterLowerBound(v.xi[k].data(), ix::kU + j,
                                     params.limits.min[jj] / s.x(ix::kU + j));
      problem.SetParameterUpperBound(v.xi[k].data(), ix::kU + j,
                                     params.limits.max[jj] / s.x(ix::kU + j));
      problem.SetParameterLowerBound(v.eta[k].data(), j, -options.max_control_rate / s.w(j));
      problem.SetParameterUpperBound(v.eta[k].data(), j, options.max_control_rate / s.w(j));
    }
    problem.SetParameterLowerBound(v.xi[k].data(), ix::kTheta, -1.2 / s.x(ix::kTheta));
    problem.SetParameterUpperBound(v.xi[k].data(), ix::kTheta, 1.2 / s.x(ix::kTheta));
  }
  problem.SetParameterLowerBound(&v.tau, 0, options.min_duration / s.duration);
  problem.SetParameterUpperBound(&v.tau, 0, options.max_duration / s.duration);
}

// 1/2 |r|^2 of the objective's residual blocks: J / T (DurationCost, NodeQuadratureCost).
double objective_value(ceres::Problem& problem, const AugmentedLagrangian& al) {
  ceres::Problem::EvaluateOptions e;
  e.residual_blocks = al.objective_blocks();
  e.num_threads = 1;
  double cost = 0.0;
  problem.Evaluate(e, &cost, nullptr, nullptr, nullptr);
  return cost;
}

// Solves (31)-(33) on the grid g (in: warm start, out: solution), the end node constrained by
// (26l-26p) and, if asked, Delta chi = 0.
GridLevel solve_on_grid(const vehicle::VehicleParams& params, const ManeuverOptions& options,
                        const Scales& s, const RateVec& u_from, const RateVec& u_to, double psi_end,
                        Grid& g) {
  ScaledGrid v(g, s);
  // Two slots per node and midpoint: collisions stay rare.
  ModelCache cache(&params, options.environment, 4 * static_cast<std::size_t>(v.n) + 8);
  ceres::Problem problem;
  AugmentedLagrangian al(&problem);
  add_transcription(params, options, s, u_from, u_to, problem, al, v,
                    options.model_cache ? &cache : nullptr);
  add_boundary_conditions(options, s, psi_end, g, problem, al, v);
  add_bounds(params, options, s, problem, v);

  GridLevel level;
  level.elements = v.n;
  level.al = options.grid_solver ? options.grid_solver(problem, al, options.al)
                                 : al.solve(options.al, sparse_options(options.al));
  level.cost = s.duration * objective_value(problem, al);
  v.unscale(s, g);
  level.duration = g.duration;
  level.finer_defect =
      max_scaled_defect(params, options.environment, subdivide(params, options.environment, g), s);
  return level;
}

library::ManeuverSample sample_of(const vehicle::VehicleParams& params,
                                  const vehicle::Environment& env, const StateVec& x, double t,
                                  const kinematics::Vec3<double>& r0) {
  library::ManeuverSample m;
  m.t = t;
  m.r_local = x.segment<3>(ix::kR) - r0;
  m.v_body = x.segment<3>(ix::kV);
  m.omega_body = x.segment<3>(ix::kOmega);
  m.attitude = state_of(x.data()).attitude;
  m.controls = controls_of(x.data());
  m.load_factor = path_outputs(params, env, x, false).load_factor;
  return m;
}

// Delta t, Delta r (27), Delta R (28), Delta chi (29-30), the samples and the max load factor.
void describe(const vehicle::VehicleParams& params, const vehicle::Environment& env, const Grid& g,
              const library::Trim& from, const library::Trim& to, library::Maneuver* m) {
  const kinematics::Vec3<double> r0 = g.x.front().segment<3>(ix::kR);
  const StateVec& xe = g.x.back();
  m->duration = g.duration;
  m->delta_r_local = xe.segment<3>(ix::kR) - r0;
  m->delta_rotation = state_of(xe.data()).alpha() * from.alpha().transpose();
  m->delta_chi = kinematics::wrap_angle(xe(ix::kPsi) - to.attitude.psi);
  m->samples.clear();
  const double h = g.duration / g.elements();
  for (int k = 0; k < g.elements(); ++k) {
    const std::size_t i = static_cast<std::size_t>(k);
    m->samples.push_back(sample_of(params, env, g.x[i], k * h, r0));
    const StateVec xc = element_midpoint(params, env, g, k);
    m->samples.push_back(sample_of(params, env, xc, (k + 0.5) * h, r0));
  }
  m->samples.push_back(sample_of(params, env, xe, g.duration, r0));
  m->max_load_factor = 0.0;
  for (const library::ManeuverSample& s : m->samples)
    m->max_load_factor = std::max(m->max_load_factor, s.load_factor);
}

// What one maneuver's grid levels share.
struct ManeuverProblem {
  const vehicle::VehicleParams& params;
  const ManeuverOptions& options;
  const library::Trim& from;
  const library::Trim& to;
  Scales scales;
  RateVec u_from;
  RateVec u_to;
};

// Where the refinement ended: the final grid's level, whether the stopping rule accepted it and
// whether the maneuver's verification is that of the final grid.
struct RefinementEnd {
  std::size_t final_level = 0;
  bool accepted = false;
  bool verified = false;
};

RefinementOptions refinement_options(const ManeuverOptions& o) {
  return {o.max_elements, o.max_elements_verification, o.refinement_tolerance, o.duration_tolerance,
          o.verify};
}

// The describing quantities of g and its CVODE re-simulation, into m.
library::ManeuverVerification describe_and_verify(const ManeuverProblem& p, const Grid& g,
                                                  library::Maneuver& m) {
  describe(p.params, p.options.environment, g, p.from, p.to, &m);
  return verify_maneuver(p.params, p.options.environment, g, p.to, m, p.options.verification);
}

// The fall-back (refinement.hpp): the last grid that converged in tolerance replaces g if it
// verifies, else `end` stands.
RefinementEnd fall_back(const ManeuverProblem& p, const Grid& good, std::size_t good_level, Grid& g,
                        library::Maneuver& m, RefinementEnd end) {
  const library::ManeuverVerification check = describe_and_verify(p, good, m);
  if (!check.passed) return end;
  g = good;
  m.verification = check;
  return {good_level, true, true};
}

// The refinement (the paper's robustness procedure, section IV-A): solve, ask the stopping
// rule, verify, subdivide with a warm start, until the rule accepts, falls back or stops.
// Bounded by the rule (refinement.hpp): at most 7 grids with the default caps.
RefinementEnd refine(const ManeuverProblem& p, Grid& g, ManeuverSolution& out) {
  const RefinementOptions rule = refinement_options(p.options);
  library::Maneuver& m = out.maneuver;
  RefinementState state;
  Grid good;  // the last grid that converged with a finer defect in tolerance
  std::size_t good_level = 0;
  for (;;) {
    const GridLevel level =
        solve_on_grid(p.params, p.options, p.scales, p.u_from, p.u_to, p.to.attitude.psi, g);
    out.levels.push_back(level);
    m.report.iterations += level.al.inner_iterations;
    m.report.outer_iterations += level.al.outer_iterations;
    if (level.al.status == AlResult::Status::kStopped) {
      return {out.levels.size() - 1, false, false};
    }
    GridLevelResult result{level.elements, level.al.ok(), level.duration, level.finer_defect,
                           GridVerification::kNotRun};
    RefinementDecision decision = decide_refinement(result, state, rule);
    const bool verified = decision == RefinementDecision::kVerify;
    if (verified) {
      m.verification = describe_and_verify(p, g, m);
      result.verification =
          m.verification.passed ? GridVerification::kPassed : GridVerification::kFailed;
      decision = decide_refinement(result, state, rule);
    }
    const RefinementEnd here{out.levels.size() - 1, decision == RefinementDecision::kAccept,
                             verified};
    if (decision == RefinementDecision::kAccept || decision == RefinementDecision::kStop) {
      return here;
    }
    if (decision == RefinementDecision::kFallBack)
      return fall_back(p, good, good_level, g, m, here);
    if (converged_in_tolerance(result, rule)) {
      good = g;
      good_level = here.final_level;
      state.has_fallback = true;
    }
    state.has_previous = true;
    state.previous_duration = level.duration;
    g = subdivide(p.params, p.options.environment, g);
  }
}

// The status and its reason.
void explain(const ManeuverOptions& options, const GridLevel& last, const Grid& g, bool accepted,
             ManeuverSolution& out) {
  const library::ManeuverVerification& v = out.maneuver.verification;
  std::ostringstream why;
  if (last.al.status == AlResult::Status::kStopped) {
    out.status = ManeuverStatus::kStopped;
    why << last.al.reason << " on the " << g.elements() << "-element grid";
  } else if (!last.al.ok()) {
    out.status = ManeuverStatus::kNotConverged;
    why << last.al.reason;
  } else if (options.verify && !v.passed) {
    out.status = ManeuverStatus::kNotVerified;
    why << "re-simulation outside tolerances: speed " << v.speed_error << " m/s, attitude "
        << v.attitude_error << " rad, body rate " << v.body_rate_error << " rad/s, track "
        << v.track_error << " rad, position " << v.position_error << " m (grid " << g.elements()
        << " elements)";
  } else if (!accepted) {
    out.status = ManeuverStatus::kNotRefined;
    why << "grid refinement stopped at " << g.elements() << " elements: finer-grid defect "
        << last.finer_defect << " (tolerance " << options.refinement_tolerance << ")";
  } else {
    out.status = ManeuverStatus::kConverged;
  }
  out.reason = why.str();
}

// The solver report of the final grid, its describing quantities and verification, the status.
void finish(const ManeuverProblem& p, const Grid& g, const RefinementEnd& end,
            ManeuverSolution& out) {
  library::Maneuver& m = out.maneuver;
  const GridLevel& last = out.levels[end.final_level];
  m.report.grid_elements = g.elements();
  m.report.constraint_violation = last.al.violation;
  m.report.optimality = last.al.optimality;
  m.report.residual = max_scaled_defect(p.params, p.options.environment, g, p.scales);
  m.report.converged = last.al.ok() && end.accepted;
  out.cost = last.cost;
  describe(p.params, p.options.environment, g, p.from, p.to, &m);
  out.grid = g;
  if (p.options.verify && !end.verified && last.al.status != AlResult::Status::kStopped) {
    m.verification =
        verify_maneuver(p.params, p.options.environment, g, p.to, m, p.options.verification);
  }
  explain(p.options, last, g, end.accepted, out);
}

}  // namespace

ManeuverSolution solve_maneuver(const vehicle::VehicleParams& params, const library::Trim& from,
                                const library::Trim& to, const ManeuverOptions& options) {
  ManeuverSolution out;
  library::Maneuver& m = out.maneuver;
  m.name = from.name + "->" + to.name;
  m.from_trim = from.id;
  m.to_trim = to.id;
  m.n_max = options.n_max;
  if (from.load_factor > options.n_max || to.load_factor > options.n_max) {
    std::ostringstream why;
    why << "trim load factor " << std::max(from.load_factor, to.load_factor)
        << " exceeds the maneuver limit n_max " << options.n_max << " (infeasible at an end)";
    out.status = ManeuverStatus::kInvalidRequest;
    out.reason = why.str();
    return out;
  }
  const double altitude = from.condition.altitude;
  const double dt0 =
      options.initial_duration > 0.0 ? options.initial_duration : estimated_duration(from, to);
  const ManeuverProblem problem{params,
                                options,
                                from,
                                to,
                                make_scales(from, to, dt0),
                                controls_vec(from.controls),
                                controls_vec(to.controls)};
  Grid g = initial_grid(trim_state(from, altitude), trim_state(to, altitude), from, to,
                        std::max(1, options.initial_elements), dt0, options.max_control_rate);
  const RefinementEnd end = refine(problem, g, out);
  finish(problem, g, end, out);
  return out;
}

}  // namespace helix::primitives
