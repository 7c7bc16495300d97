// Ceres trim (24)-(25): residual functors over the templated model, LM solve, continuation,
// envelope check.
#include "primitives/trim_solver.hpp"

#include <ceres/ceres.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "kinematics/euler.hpp"
#include "vehicle/atmosphere.hpp"
#include "vehicle/scalar.hpp"

namespace helix::primitives {
namespace {

// Unknowns z = (v_body 3, omega_body 3, psi, theta, phi, u 4).
constexpr int kUnknowns = 13;
using Unknowns = std::array<double, kUnknowns>;
constexpr double kHoverSpeed = 1e-3;  // m/s: below it (24e) becomes psi = heading

struct Target {
  kinematics::Vec3<double> v_ned;  // (24c), flying North
  double turn_rate;                // (24d)
};

Target target_of(const vehicle::FlightCondition& fc) {
  const double vh = std::sqrt(std::max(fc.speed * fc.speed - fc.climb_rate * fc.climb_rate, 0.0));
  return Target{kinematics::Vec3<double>(vh, 0.0, -fc.climb_rate), fc.turn_rate};
}

template <class T>
struct TrimPoint {
  vehicle::State<T> x;
  vehicle::Controls<T> u;
  kinematics::Mat3<T> alpha;
};

template <class T>
TrimPoint<T> point_of(const T* z, double altitude) {
  TrimPoint<T> p;
  p.x.v_body = kinematics::Vec3<T>(z[0], z[1], z[2]);
  p.x.omega_body = kinematics::Vec3<T>(z[3], z[4], z[5]);
  p.x.attitude = kinematics::Euler321<T>{z[6], z[7], z[8]};
  p.x.r_ned = kinematics::Vec3<T>(T(0.0), T(0.0), T(-altitude));
  p.u = vehicle::Controls<T>{z[9], z[10], z[11], z[12]};
  p.alpha = p.x.alpha();
  return p;
}

// (24a-d): body accelerations (6) and the kinematic conditions (6).
template <class T>
void dynamics_residuals(const vehicle::VehicleParams& params, const vehicle::Environment& env,
                        const Target& target, const TrimPoint<T>& p, T* r,
                        vehicle::Outputs<T>* out) {
  const vehicle::Derivative<T> d = vehicle::evaluate(params, p.x, p.u, env, out);
  const kinematics::Vec3<T> dv = p.alpha * p.x.v_body - target.v_ned.cast<T>();
  const kinematics::Vec3<T> dw =
      p.alpha * p.x.omega_body - kinematics::Vec3<T>(T(0.0), T(0.0), T(target.turn_rate));
  for (int i = 0; i < 3; ++i) {
    r[i] = d.v_body_dot(i);
    r[3 + i] = d.omega_body_dot(i);
    r[6 + i] = dv(i);
    r[9 + i] = dw(i);
  }
}

struct SquareTrimResidual {
  const vehicle::VehicleParams* params;
  vehicle::Environment env;
  TrimRequest request;
  Target target;
  bool hover;

  template <class T>
  bool operator()(const T* z, T* r) const {
    const TrimPoint<T> p = point_of(z, request.condition.altitude);
    dynamics_residuals<T>(*params, env, target, p, r, nullptr);
    if (hover || request.piloting == PilotingCondition::kHeading) {
      r[12] = p.x.attitude.psi - T(request.heading);
    } else if (request.piloting == PilotingCondition::kRoll) {
      r[12] = p.x.attitude.phi - T(request.roll);
    } else {
      const T b2_dot_v = p.x.v_body(1);  // v_body . b2 (24e)
      r[12] = b2_dot_v - T(request.condition.speed * std::sin(request.condition.sideslip));
    }
    return true;
  }
};

// What the residuals of (25) evaluate the model with: the vehicle, its environment, the
// altitude and the flight condition's target (24).
struct TrimTerm {
  const vehicle::VehicleParams* params = nullptr;
  vehicle::Environment env;
  double altitude = 0.0;
  Target target;
};

// (25): the 12 equalities, scaled as (24).
struct EqualityResidual : TrimTerm {
  template <class T>
  bool operator()(const T* z, T* r) const {
    dynamics_residuals<T>(*params, env, target, point_of(z, altitude), r, nullptr);
    return true;
  }
};

// (25f) g <= 0: load factor, power, flapping (scaled to O(1) near the limit).
struct EnvelopeResidual : TrimTerm {
  EnvelopeLimits limits;
  template <class T>
  bool operator()(const T* z, T* g) const {
    T r[12];
    vehicle::Outputs<T> out;
    dynamics_residuals<T>(*params, env, target, point_of(z, altitude), r, &out);
    g[0] = (out.load_factor - T(limits.n_max)) / 0.1;
    g[1] = out.power_required / (out.power_available * (1.0 - limits.power_margin)) - T(1.0);
    const T tilt = vehicle::safe_sqrt(out.beta1c * out.beta1c + out.beta1s * out.beta1s, 1e-6);
    g[2] = (tilt - T(limits.max_flapping)) / 0.1;
    return true;
  }
};

// The objective of (25) as a residual: r = P_req / P_avail (minimising r^2 = minimising P > 0).
struct PowerResidual {
  const vehicle::VehicleParams* params = nullptr;
  vehicle::Environment env;
  double altitude = 0.0;
  double weight = 0.0;
  template <class T>
  bool operator()(const T* z, T* r) const {
    const TrimPoint<T> p = point_of(z, altitude);
    vehicle::Outputs<T> out;
    vehicle::evaluate(*params, p.x, p.u, env, &out);
    r[0] = weight * out.power_required / out.power_available;
    return true;
  }
};

// psi = heading: fixes the free heading of the hover in (25).
struct HeadingResidual {
  double heading;
  template <class T>
  bool operator()(const T* z, T* r) const {
    r[0] = z[6] - T(heading);
    return true;
  }
};

Unknowns hover_guess(const vehicle::VehicleParams& p, const vehicle::FlightCondition& fc,
                     const vehicle::Environment& env) {
  const vehicle::MainRotorParams& m = p.main_rotor;
  const double rho = vehicle::isa_density(fc.altitude, env.temperature_offset);
  const double ct = p.mass * env.gravity / (rho * m.disc_area() * m.tip_speed() * m.tip_speed());
  Unknowns z{};
  const Target t = target_of(fc);
  z[0] = t.v_ned.x();
  z[2] = t.v_ned.z();
  z[5] = fc.turn_rate;
  z[11] = 6.0 * ct / (m.solidity() * m.lift_slope) + 1.5 * std::sqrt(ct / 2.0) - 0.75 * m.twist;
  z[12] = 0.1;
  return z;
}

Unknowns unknowns_of(const library::Trim& t) {
  return Unknowns{t.v_body.x(),        t.v_body.y(),     t.v_body.z(),   t.omega_body.x(),
                  t.omega_body.y(),    t.omega_body.z(), t.attitude.psi, t.attitude.theta,
                  t.attitude.phi,      t.controls.a1,    t.controls.b1,  t.controls.theta0_mr,
                  t.controls.theta0_tr};
}

ceres::Solver::Options dense_options(int max_iterations) {
  ceres::Solver::Options o;
  o.linear_solver_type = ceres::DENSE_QR;
  o.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  o.max_num_iterations = max_iterations;
  o.function_tolerance = 1e-16;
  o.gradient_tolerance = 1e-16;
  o.parameter_tolerance = 1e-16;
  o.num_threads = 1;
  o.logging_type = ceres::SILENT;
  return o;
}

struct SquareSolve {
  Unknowns z{};
  double residual = INFINITY;
  int iterations = 0;
};

SquareSolve solve_square(const vehicle::VehicleParams& params, const TrimRequest& request,
                         const TrimSolverOptions& options, Unknowns z) {
  SquareTrimResidual functor{&params, options.environment, request, target_of(request.condition),
                             request.condition.speed < kHoverSpeed};
  ceres::Problem::Options po;
  po.cost_function_ownership = ceres::TAKE_OWNERSHIP;
  ceres::Problem problem(po);
  problem.AddResidualBlock(
      new ceres::AutoDiffCostFunction<SquareTrimResidual, kUnknowns, kUnknowns>(
          new SquareTrimResidual(functor)),
      nullptr, z.data());
  ceres::Solver::Summary summary;
  ceres::Solve(dense_options(options.max_iterations), &problem, &summary);
  std::array<double, kUnknowns> r{};
  functor(z.data(), r.data());
  SquareSolve s;
  s.z = z;
  s.iterations = static_cast<int>(summary.iterations.size());
  s.residual = 0.0;
  for (const double v : r)
    s.residual = std::isfinite(v) ? std::max(s.residual, std::abs(v)) : INFINITY;
  return s;
}

// Fills the solution from the unknowns, evaluates the outputs and runs the envelope check.
TrimSolution finish(const vehicle::VehicleParams& params, const TrimRequest& request,
                    const TrimSolverOptions& options, const Unknowns& z, double residual,
                    double violation, int iterations, int outer) {
  TrimSolution s;
  const TrimPoint<double> p = point_of(z.data(), request.condition.altitude);
  vehicle::evaluate(params, p.x, p.u, options.environment, &s.outputs);
  library::Trim& t = s.trim;
  t.name = request.name;
  t.condition = request.condition;
  t.v_body = p.x.v_body;
  t.omega_body = p.x.omega_body;
  t.attitude = p.x.attitude;
  t.controls = p.u;
  t.power_required = s.outputs.power_required;
  t.load_factor = s.outputs.load_factor;
  t.report.iterations = iterations;
  t.report.outer_iterations = outer;
  t.report.residual = residual;
  t.report.constraint_violation = violation;
  t.report.converged = residual <= options.tolerance;
  if (!t.report.converged) {
    std::ostringstream m;
    m << "trim not converged: max residual " << residual << " > " << options.tolerance;
    s.status = TrimStatus::kNotConverged;
    s.reason = m.str();
    return s;
  }
  const std::vector<std::string> why = envelope_violations(params, p.u, s.outputs, options.limits);
  if (!why.empty()) {
    s.status = TrimStatus::kInfeasible;
    for (std::size_t i = 0; i < why.size(); ++i) s.reason += (i ? "; " : "") + why[i];
    return s;
  }
  s.status = TrimStatus::kFeasible;
  return s;
}

bool valid_request(const TrimRequest& r, std::string* why) {
  const std::string problem = vehicle::condition_problem(r.condition);
  if (!problem.empty()) {
    *why = "invalid flight condition: " + problem;
    return false;
  }
  return true;
}

}  // namespace

const char* to_string(TrimStatus s) {
  switch (s) {
    case TrimStatus::kFeasible:
      return "feasible";
    case TrimStatus::kNotConverged:
      return "not converged";
    case TrimStatus::kInfeasible:
      return "infeasible";
    case TrimStatus::kInvalidRequest:
      return "invalid request";
  }
  return "?";
}

TrimSolution solve_trim(const vehicle::VehicleParams& params, const TrimRequest& request,
                        const TrimSolverOptions& options, const library::Trim* warm_start) {
  std::string why;
  if (!valid_request(request, &why)) {
    TrimSolution s;
    s.status = TrimStatus::kInvalidRequest;
    s.reason = why;
    return s;
  }
  const Unknowns z0 = warm_start != nullptr
                          ? unknowns_of(*warm_start)
                          : hover_guess(params, request.condition, options.environment);
  SquareSolve best = solve_square(params, request, options, z0);
  int iterations = best.iterations;
  if (best.residual > options.tolerance && request.condition.speed > 10.0) {
    // Continuation from hover: speed, climb and turn rate scaled together in 10 m/s steps.
    const int steps = static_cast<int>(std::ceil(request.condition.speed / 10.0));
    Unknowns z = hover_guess(params, request.condition, options.environment);
    SquareSolve last;
    for (int k = 1; k <= steps; ++k) {
      const double f = static_cast<double>(k) / steps;
      TrimRequest step = request;
      step.condition.speed *= f;
      step.condition.climb_rate *= f;
      step.condition.turn_rate *= f;
      last = solve_square(params, step, options, z);
      iterations += last.iterations;
      if (!(last.residual <= options.tolerance)) break;
      z = last.z;
    }
    if (last.residual < best.residual) best = last;
  }
  return finish(params, request, options, best.z, best.residual, best.residual, iterations, 0);
}

std::vector<TrimSolution> solve_trim_sweep(const vehicle::VehicleParams& params,
                                           const TrimRequest& base, double from, double to,
                                           double step, const TrimSolverOptions& options) {
  std::vector<TrimSolution> out;
  if (!(step > 0.0)) return out;
  const int n = static_cast<int>(std::floor((to - from) / step + 1e-9)) + 1;
  out.reserve(static_cast<std::size_t>(std::max(n, 0)));  // `previous` points into `out`
  const library::Trim* previous = nullptr;
  for (int i = 0; i < n; ++i) {
    TrimRequest request = base;
    request.condition.speed = from + i * step;
    TrimSolution s = solve_trim(params, request, options, previous);
    if (s.status == TrimStatus::kNotConverged && previous != nullptr) {
      s = solve_trim(params, request, options, nullptr);
    }
    out.push_back(s);
    previous = s.status == TrimStatus::kNotConverged ? nullptr : &out.back().trim;
  }
  return out;
}

TrimSolution solve_min_power_trim(const vehicle::VehicleParams& params, const TrimRequest& request,
                                  const TrimSolverOptions& options) {
  TrimSolution square = solve_trim(params, request, options);
  if (square.status == TrimStatus::kInvalidRequest || square.status == TrimStatus::kNotConverged)
    return square;
  Unknowns z = unknowns_of(square.trim);
  const double altitude = request.condition.altitude;
  const Target target = target_of(request.condition);
  ceres::Problem::Options po;
  po.cost_function_ownership = ceres::TAKE_OWNERSHIP;
  ceres::Problem problem(po);
  problem.AddResidualBlock(new ceres::AutoDiffCostFunction<PowerResidual, 1, kUnknowns>(
                               new PowerResidual{&params, options.environment, altitude, 1.0}),
                           nullptr, z.data());
  AugmentedLagrangian al(&problem);
  al.add_equality(new ceres::AutoDiffCostFunction<EqualityResidual, 12, kUnknowns>(
                      new EqualityResidual{{&params, options.environment, altitude, target}}),
                  {z.data()});
  al.add_inequality(
      new ceres::AutoDiffCostFunction<EnvelopeResidual, 3, kUnknowns>(
          new EnvelopeResidual{{&params, options.environment, altitude, target}, options.limits}),
      {z.data()});
  if (request.condition.speed < kHoverSpeed) {
    al.add_equality(new ceres::AutoDiffCostFunction<HeadingResidual, 1, kUnknowns>(
                        new HeadingResidual{request.heading}),
                    {z.data()});
  }
  for (int i = 0; i < 4; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    const double m = options.limits.control_margin * (params.limits.max[k] - params.limits.min[k]);
    problem.SetParameterLowerBound(z.data(), 9 + i, params.limits.min[k] + m);
    problem.SetParameterUpperBound(z.data(), 9 + i, params.limits.max[k] - m);
  }
  AlOptions al_options = options.al;
  al_options.constraint_tolerance = std::min(al_options.constraint_tolerance, options.tolerance);
  ceres::Solver::Options inner = dense_options(options.max_iterations);
  inner.function_tolerance = 1e-14;
  inner.gradient_tolerance = 1e-14;
  inner.parameter_tolerance = 1e-14;
  const AlResult res = al.solve(al_options, inner);
  TrimSolution s = finish(params, request, options, z, al.equality_violation(), res.violation,
                          res.inner_iterations, res.outer_iterations);
  s.trim.report.optimality = res.optimality;
  s.trim.report.converged = s.trim.report.converged && res.ok();
  if (s.ok() && !res.ok()) {
    s.status = TrimStatus::kNotConverged;
    s.reason = res.reason;
  }
  return s;
}

}  // namespace helix::primitives
