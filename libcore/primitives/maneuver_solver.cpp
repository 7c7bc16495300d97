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

// Solves (31)-(33) on the grid g (in: warm start, out: solution), the end node constrained by
// (26l-26p) and, if asked, Delta chi = 0.
GridLevel solve_on_grid(const vehicle::VehicleParams& params, const ManeuverOptions& options,
                        const Scales& s, const RateVec& u_from, const RateVec& u_to, double psi_end,
                        Grid& g) {
  const int n = g.elements();
  const std::size_t nodes = static_cast<std::size_t>(n) + 1;
  std::vector<StateVec> xi(nodes);
  std::vector<RateVec> eta(nodes);
  std::vector<RateVec> eta_c(nodes - 1);
  for (std::size_t k = 0; k < nodes; ++k) {
    xi[k] = g.x[k].cwiseQuotient(s.x);
    eta[k] = g.w[k].cwiseQuotient(s.w);
    if (k + 1 < nodes) eta_c[k] = g.wc[k].cwiseQuotient(s.w);
  }
  double tau = g.duration / s.duration;

  ceres::Problem problem;
  AugmentedLagrangian al(&problem);
  const vehicle::Environment& env = options.environment;
  for (std::size_t k = 0; k + 1 < nodes; ++k) {
    al.add_equality(
        new HermiteSimpsonDefect(&params, env, s, n),
        {xi[k].data(), eta[k].data(), xi[k + 1].data(), eta[k + 1].data(), eta_c[k].data(), &tau});
    // Simpson weight 4/6 of the rate term at the midpoint.
    problem.AddResidualBlock(
        new NodeQuadratureCost<kNu>(s.w, RateVec::Zero(), options.rate_reference,
                                    options.rate_weight * 2.0 / 3.0, n, 0),
        nullptr, eta_c[k].data(), &tau);
    for (int j = 0; j < kNu; ++j) {
      problem.SetParameterLowerBound(eta_c[k].data(), j, -options.max_control_rate / s.w(j));
      problem.SetParameterUpperBound(eta_c[k].data(), j, options.max_control_rate / s.w(j));
    }
  }
  problem.AddResidualBlock(new DurationCost, nullptr, &tau);
  for (std::size_t k = 0; k + 1 < nodes; ++k) {
    al.add_inequality(
        new MidpointPathConstraint(&params, env, s, n, options.n_max, options.power_margin),
        {xi[k].data(), eta[k].data(), xi[k + 1].data(), eta[k + 1].data(), &tau});
  }
  const RateVec u_scale = s.x.tail<kNu>();
  for (std::size_t k = 1; k + 1 < nodes; ++k) {
    const double f = static_cast<double>(k) / n;
    const RateVec u_ref = (1.0 - f) * u_from + f * u_to;
    problem.AddResidualBlock(new NodeQuadratureCost<kNz>(u_scale, u_ref, options.control_reference,
                                                         options.control_weight, n, ix::kU),
                             nullptr, xi[k].data(), &tau);
    problem.AddResidualBlock(
        new NodeQuadratureCost<kNu>(s.w, RateVec::Zero(), options.rate_reference,
                                    options.rate_weight / 3.0, n, 0),
        nullptr, eta[k].data(), &tau);
    al.add_inequality(new PathConstraint(&params, env, s, options.n_max, options.power_margin),
                      {xi[k].data()});
  }
  // (26g-26k): the start node and its rate are the start trim's; (26p): w(Delta t) = 0.
  problem.SetParameterBlockConstant(xi.front().data());
  problem.SetParameterBlockConstant(eta.front().data());
  problem.SetParameterBlockConstant(eta.back().data());
  // (26l-26p) fix the end node except its position and heading; Delta chi = 0 is an AL equality
  // on the end heading (fixing it outright makes the first coarse solves much less robust).
  std::vector<int> fixed;
  for (int i = 0; i < kNz; ++i) {
    const bool is_r = i >= ix::kR && i < ix::kR + 3;
    if (!is_r && i != ix::kPsi) fixed.push_back(i);
  }
  if (options.zero_track_change) {
    al.add_equality(new ComponentEquality(ix::kPsi, psi_end, s.x(ix::kPsi), s.x(ix::kPsi)),
                    {xi.back().data()});
  }
  if (options.zero_lateral_change) {
    const int y = ix::kR + 1;
    al.add_equality(new ComponentEquality(y, g.x.front()(y), s.x(y), s.x(y)), {xi.back().data()});
  }
  if (options.zero_altitude_change) {
    const int z = ix::kR + 2;
    al.add_equality(new ComponentEquality(z, g.x.front()(z), s.x(z), s.x(z)), {xi.back().data()});
  }
  problem.SetManifold(xi.back().data(), new ceres::SubsetManifold(kNz, fixed));
  // Bounds: controls and their rates (26f), pitch away from the Euler singularity, Delta t.
  for (std::size_t k = 1; k + 1 < nodes; ++k) {
    for (int j = 0; j < kNu; ++j) {
      const std::size_t jj = static_cast<std::size_t>(j);
      problem.SetParameterLowerBound(xi[k].data(), ix::kU + j,
                                     params.limits.min[jj] / s.x(ix::kU + j));
      problem.SetParameterUpperBound(xi[k].data(), ix::kU + j,
                                     params.limits.max[jj] / s.x(ix::kU + j));
      problem.SetParameterLowerBound(eta[k].data(), j, -options.max_control_rate / s.w(j));
      problem.SetParameterUpperBound(eta[k].data(), j, options.max_control_rate / s.w(j));
    }
    problem.SetParameterLowerBound(xi[k].data(), ix::kTheta, -1.2 / s.x(ix::kTheta));
    problem.SetParameterUpperBound(xi[k].data(), ix::kTheta, 1.2 / s.x(ix::kTheta));
  }
  problem.SetParameterLowerBound(&tau, 0, options.min_duration / s.duration);
  problem.SetParameterUpperBound(&tau, 0, options.max_duration / s.duration);

  GridLevel level;
  level.elements = n;
  level.al = al.solve(options.al, sparse_options(options.al));
  for (std::size_t k = 0; k < nodes; ++k) {
    g.x[k] = xi[k].cwiseProduct(s.x);
    g.w[k] = eta[k].cwiseProduct(s.w);
    if (k + 1 < nodes) g.wc[k] = eta_c[k].cwiseProduct(s.w);
  }
  g.duration = tau * s.duration;
  level.duration = g.duration;
  level.finer_defect = max_scaled_defect(params, env, subdivide(params, env, g), s);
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
    out.reason = why.str();
    return out;
  }
  const double altitude = from.condition.altitude;
  const double dt0 =
      options.initial_duration > 0.0 ? options.initial_duration : estimated_duration(from, to);
  const Scales s = make_scales(from, to, dt0);
  const StateVec x0 = trim_state(from, altitude);
  const StateVec x1 = trim_state(to, altitude);
  const RateVec u_from = controls_vec(from.controls);
  const RateVec u_to = controls_vec(to.controls);
  Grid g = initial_grid(x0, x1, from, to, std::max(1, options.initial_elements), dt0,
                        options.max_control_rate);

  // Refinement (the paper's robustness procedure): solve, subdivide, warm start, until the grid
  // is fine enough (AL converged, finer-grid defect <= tolerance, Delta t settled). The CVODE
  // re-simulation then judges the grid: a failed verification refines further while the cap
  // allows. At the cap a converged, settled solution whose finer-grid defect stays above the
  // tolerance (a steep model feature, e.g. the tail entering the rotor wake) is accepted only
  // if it verifies. A failed verification, or a converged solution whose Delta t has not
  // settled at the cap, may refine past max_elements, up to max_elements_verification. Bounded: at
  // most log2(max_elements_verification / initial_elements) + 1 grids.
  bool refined = false;
  bool verified = false;
  Grid good;  // the last grid that converged with a finer defect in tolerance
  std::size_t good_level = 0;
  bool have_good = false;
  for (;;) {
    const GridLevel level = solve_on_grid(params, options, s, u_from, u_to, to.attitude.psi, g);
    const bool duration_settled =
        !out.levels.empty() && std::abs(level.duration - out.levels.back().duration) <=
                                   options.duration_tolerance * level.duration;
    out.levels.push_back(level);
    m.report.iterations += level.al.inner_iterations;
    m.report.outer_iterations += level.al.outer_iterations;
    if (level.al.ok() && level.finer_defect <= options.refinement_tolerance) {
      good = g;
      good_level = out.levels.size() - 1;
      have_good = true;
    }
    const bool at_cap = 2 * g.elements() > options.max_elements;
    const bool fine_enough =
        level.al.ok() && duration_settled && level.finer_defect <= options.refinement_tolerance;
    const bool capped = at_cap && level.al.ok() && duration_settled;
    if (fine_enough || capped) {
      if (!options.verify) {
        refined = fine_enough;
        break;
      }
      describe(params, options.environment, g, from, to, &m);
      m.verification = verify_maneuver(params, options.environment, g, to, m, options.verification);
      verified = true;
      const bool verification_cap = 2 * g.elements() > options.max_elements_verification;
      if (m.verification.passed || verification_cap) {
        refined = m.verification.passed;
        break;
      }
      g = subdivide(params, options.environment, g);
      verified = false;
      continue;
    }
    // At the cap a converged solution not yet accepted (Delta t still moving) also gets the
    // refinements up to max_elements_verification.
    if (at_cap && (!level.al.ok() || 2 * g.elements() > options.max_elements_verification)) {
      break;
    }
    g = subdivide(params, options.environment, g);
    verified = false;
  }
  std::size_t final_level = out.levels.size() - 1;
  // A finer grid that did not converge (the solution changed character there, e.g. a path
  // constraint became active) falls back to the last grid that converged with its finer defect
  // in tolerance, if that one verifies: its Delta t may still move by more than 1 %.
  if (!refined && options.verify && have_good && !out.levels.back().al.ok()) {
    describe(params, options.environment, good, from, to, &m);
    const library::ManeuverVerification check =
        verify_maneuver(params, options.environment, good, to, m, options.verification);
    if (check.passed) {
      g = good;
      final_level = good_level;
      m.verification = check;
      verified = true;
      refined = true;
    }
  }
  const GridLevel& last = out.levels[final_level];
  m.report.grid_elements = g.elements();
  m.report.constraint_violation = last.al.violation;
  m.report.optimality = last.al.optimality;
  m.report.residual = max_scaled_defect(params, options.environment, g, s);
  m.report.converged = last.al.ok() && refined;
  describe(params, options.environment, g, from, to, &m);
  out.grid = g;
  if (options.verify && !verified) {
    m.verification = verify_maneuver(params, options.environment, g, to, m, options.verification);
  }
  std::ostringstream why;
  if (!last.al.ok()) {
    why << last.al.reason;
  } else if (options.verify && !m.verification.passed) {
    why << "re-simulation outside tolerances: speed " << m.verification.speed_error
        << " m/s, attitude " << m.verification.attitude_error << " rad, body rate "
        << m.verification.body_rate_error << " rad/s, track " << m.verification.track_error
        << " rad, position " << m.verification.position_error << " m (grid " << g.elements()
        << " elements)";
  } else if (!refined) {
    why << "grid refinement stopped at " << g.elements() << " elements: finer-grid defect "
        << last.finer_defect << " (tolerance " << options.refinement_tolerance << ")";
  }
  out.reason = why.str();
  out.ok = out.reason.empty();
  return out;
}

}  // namespace helix::primitives
