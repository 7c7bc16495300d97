// `helix model trim | linearize | sweep`: trims of the flight-dynamics model (eq 24, the one trim
// solver primitives::solve_trim), the linearised model about a trim with its named modes, and a
// speed sweep with warm starts.
#include <cmath>
#include <complex>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "commands.hpp"
#include "primitives/trim_solver.hpp"
#include "vehicle/linearize.hpp"
#include "vehicle/vehicle_file.hpp"

namespace helix::cli {

namespace {

namespace v = helix::vehicle;
namespace pr = helix::primitives;
constexpr double kDeg = 180.0 / M_PI;

struct ModelOptions {
  std::string vehicle;
  double speed = 0.0;
  double climb_rate = 0.0;
  double turn_rate = 0.0;
  double altitude = 0.0;
  double from = 0.0;
  double to = 70.0;
  double step = 5.0;
  bool json = false;
};

v::VehicleParams load(const ModelOptions& o) {
  try {
    return v::load_vehicle_file(o.vehicle);
  } catch (const v::VehicleFileError& e) {
    throw CliError(e.what());
  }
}

v::FlightCondition condition_of(const ModelOptions& o) {
  const v::FlightCondition c{o.speed, o.climb_rate, o.turn_rate, o.altitude, 0.0};
  if (const std::string problem = v::condition_problem(c); !problem.empty()) {
    throw CliError("flight condition (--speed, --climb-rate, --turn-rate, --altitude): " + problem);
  }
  return c;
}

// A trim that was solved (feasible, or outside the envelope: then printed with the limits it
// breaks); a trim that did not converge or an invalid condition is an error.
pr::TrimSolution solve_trim(const v::VehicleParams& p, const v::FlightCondition& fc) {
  pr::TrimSolution t = pr::solve_trim(p, pr::TrimRequest{"", fc});
  if (!t.ok() && t.status != pr::TrimStatus::kInfeasible) throw CliError(t.reason);
  return t;
}

nlohmann::ordered_json trim_json(const pr::TrimSolution& t) {
  const v::State<double> x = t.state();
  const auto& u = t.trim.controls;
  const auto& o = t.outputs;
  const auto& c = t.trim.condition;
  return {
      {"condition",
       {{"speed", c.speed},
        {"climb_rate", c.climb_rate},
        {"turn_rate", c.turn_rate},
        {"altitude", c.altitude},
        {"sideslip", c.sideslip}}},
      {"attitude", {{"phi", x.attitude.phi}, {"theta", x.attitude.theta}, {"psi", x.attitude.psi}}},
      {"v_body", {x.v_body.x(), x.v_body.y(), x.v_body.z()}},
      {"omega_body", {x.omega_body.x(), x.omega_body.y(), x.omega_body.z()}},
      {"controls",
       {{"A1", u.a1}, {"B1", u.b1}, {"theta0_mr", u.theta0_mr}, {"theta0_tr", u.theta0_tr}}},
      {"power",
       {{"required", o.power_required},
        {"available", o.power_available},
        {"main_rotor", o.power_mr},
        {"tail_rotor", o.power_tr}}},
      {"main_rotor",
       {{"thrust", o.thrust_mr},
        {"ct", o.ct_mr},
        {"inflow", o.lambda0_mr},
        {"advance_ratio", o.advance_ratio},
        {"torque", o.torque_mr},
        {"coning", o.beta0},
        {"beta1c", o.beta1c},
        {"beta1s", o.beta1s}}},
      {"tail_rotor", {{"thrust", o.thrust_tr}, {"inflow", o.lambda0_tr}, {"torque", o.torque_tr}}},
      {"load_factor", o.load_factor},
      {"incidence", o.incidence},
      {"sideslip", o.sideslip},
      {"density", o.density},
      {"residual_norm", t.trim.report.residual},
      {"iterations", t.trim.report.iterations},
      {"status", pr::to_string(t.status)},
      {"limits_exceeded", t.status == pr::TrimStatus::kInfeasible ? t.reason : ""},
      {"units", "SI: m/s, rad, rad/s, N, N m, W, kg/m^3"}};
}

void print_trim(const v::VehicleParams& p, const pr::TrimSolution& t) {
  const v::State<double> x = t.state();
  const auto& u = t.trim.controls;
  const auto& o = t.outputs;
  const auto& c = t.trim.condition;
  std::cout << std::fixed << std::setprecision(3);
  std::cout << p.name << " trim: V " << c.speed << " m/s, climb " << c.climb_rate << " m/s, turn "
            << c.turn_rate << " rad/s, alt " << c.altitude << " m (" << t.trim.report.iterations
            << " iterations, residual " << std::scientific << std::setprecision(1)
            << t.trim.report.residual << ")\n"
            << std::fixed << std::setprecision(3);
  std::cout << "  attitude     phi " << x.attitude.phi * kDeg << " deg  theta "
            << x.attitude.theta * kDeg << " deg  psi " << x.attitude.psi * kDeg << " deg\n";
  std::cout << "  controls     A1 " << u.a1 * kDeg << " deg  B1 " << u.b1 * kDeg
            << " deg  theta0_mr " << u.theta0_mr * kDeg << " deg  theta0_tr " << u.theta0_tr * kDeg
            << " deg\n";
  std::cout << "  power        required " << o.power_required / 1e3 << " kW  available "
            << o.power_available / 1e3 << " kW  (main " << o.power_mr / 1e3 << ", tail "
            << o.power_tr / 1e3 << " kW)\n";
  std::cout << "  main rotor   thrust " << o.thrust_mr / 1e3 << " kN  CT " << std::setprecision(5)
            << o.ct_mr << "  inflow " << o.lambda0_mr << "  mu " << o.advance_ratio
            << std::setprecision(3) << "\n";
  std::cout << "  flapping     coning " << o.beta0 * kDeg << " deg  beta1c " << o.beta1c * kDeg
            << " deg  beta1s " << o.beta1s * kDeg << " deg\n";
  std::cout << "  tail rotor   thrust " << o.thrust_tr / 1e3 << " kN  inflow "
            << std::setprecision(5) << o.lambda0_tr << std::setprecision(3) << "\n";
  std::cout << "  load factor  " << o.load_factor << "  incidence " << o.incidence * kDeg
            << " deg  sideslip " << o.sideslip * kDeg << " deg\n";
  if (t.status == pr::TrimStatus::kInfeasible) {
    std::cout << "  warning: outside the envelope: " << t.reason << "\n";
  }
}

void run_trim(const ModelOptions& o) {
  const v::VehicleParams p = load(o);
  const pr::TrimSolution t = solve_trim(p, condition_of(o));
  if (o.json) {
    std::cout << trim_json(t).dump(2) << '\n';
  } else {
    print_trim(p, t);
  }
}

void run_linearize(const ModelOptions& o) {
  const v::VehicleParams p = load(o);
  const pr::TrimSolution t = solve_trim(p, condition_of(o));
  const v::LinearModel lm = v::linearize(p, t.state(), t.trim.controls);
  if (o.json) {
    nlohmann::ordered_json a = nlohmann::ordered_json::array();
    nlohmann::ordered_json b = nlohmann::ordered_json::array();
    for (int i = 0; i < v::kLinearStates; ++i) {
      nlohmann::ordered_json ra = nlohmann::ordered_json::array();
      nlohmann::ordered_json rb = nlohmann::ordered_json::array();
      for (int j = 0; j < v::kLinearStates; ++j) ra.push_back(lm.a(i, j));
      for (int j = 0; j < v::kLinearControls; ++j) rb.push_back(lm.b(i, j));
      a.push_back(ra);
      b.push_back(rb);
    }
    nlohmann::ordered_json eig = nlohmann::ordered_json::array();
    for (const auto& m : lm.modes) {
      eig.push_back({{"re", m.eigenvalue.real()}, {"im", m.eigenvalue.imag()}, {"mode", m.name}});
    }
    nlohmann::ordered_json out = {{"trim", trim_json(t)},
                                  {"state_names", v::kLinearStateNames},
                                  {"control_names", v::kLinearControlNames},
                                  {"A", a},
                                  {"B", b},
                                  {"eigenvalues", eig}};
    std::cout << out.dump(2) << '\n';
    return;
  }
  print_trim(p, t);
  std::cout << "\nA (states u v w [m/s] p q r [rad/s] phi theta [rad]):\n"
            << std::scientific << std::setprecision(4);
  for (int i = 0; i < v::kLinearStates; ++i) {
    std::cout << std::setw(6) << v::kLinearStateNames[static_cast<std::size_t>(i)];
    for (int j = 0; j < v::kLinearStates; ++j) std::cout << std::setw(12) << lm.a(i, j);
    std::cout << '\n';
  }
  std::cout << "\nB (controls A1 B1 theta0_mr theta0_tr [rad]):\n";
  for (int i = 0; i < v::kLinearStates; ++i) {
    std::cout << std::setw(6) << v::kLinearStateNames[static_cast<std::size_t>(i)];
    for (int j = 0; j < v::kLinearControls; ++j) std::cout << std::setw(12) << lm.b(i, j);
    std::cout << '\n';
  }
  std::cout << "\neigenvalues [1/s]:\n" << std::fixed << std::setprecision(4);
  for (const auto& m : lm.modes) {
    std::cout << std::setw(10) << m.eigenvalue.real() << std::showpos << std::setw(10)
              << m.eigenvalue.imag() << std::noshowpos << "i  " << m.name << '\n';
  }
}

void run_sweep(const ModelOptions& o) {
  const v::VehicleParams p = load(o);
  if (!(o.step > 0.0) || !(o.to >= o.from) || o.from < 0.0 || (o.to - o.from) / o.step > 1000) {
    throw CliError("sweep needs 0 <= --from <= --to, --step > 0 and at most 1000 points");
  }
  ModelOptions base = o;
  base.speed = std::max(o.from, std::abs(o.climb_rate));
  const v::FlightCondition fc = condition_of(base);
  const auto sweep = pr::solve_trim_sweep(p, pr::TrimRequest{"", fc}, o.from, o.to, o.step);
  if (o.json) {
    nlohmann::ordered_json arr = nlohmann::ordered_json::array();
    for (const auto& t : sweep) {
      nlohmann::ordered_json j = trim_json(t);
      j["converged"] = t.status != pr::TrimStatus::kNotConverged;
      if (!t.ok()) j["reason"] = t.reason;
      arr.push_back(j);
    }
    std::cout << nlohmann::ordered_json{{"vehicle", p.name}, {"trims", arr}}.dump(2) << '\n';
    return;
  }
  std::cout << "| V [m/s] | theta [deg] | phi [deg] | A1 [deg] | B1 [deg] | theta0_mr [deg] | "
               "theta0_tr [deg] | P req [kW] | beta0 [deg] | beta1c [deg] | beta1s [deg] | "
               "lambda0 |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  std::cout << std::fixed;
  for (const auto& t : sweep) {
    const auto& tr = t.trim;
    if (t.status == pr::TrimStatus::kNotConverged || t.status == pr::TrimStatus::kInvalidRequest) {
      std::cout << "| " << std::setprecision(1) << tr.condition.speed
                << " | not converged: " << t.reason << " |\n";
      continue;
    }
    std::cout << "| " << std::setprecision(1) << tr.condition.speed << std::setprecision(2) << " | "
              << tr.attitude.theta * kDeg << " | " << tr.attitude.phi * kDeg << " | "
              << tr.controls.a1 * kDeg << " | " << tr.controls.b1 * kDeg << " | "
              << tr.controls.theta0_mr * kDeg << " | " << tr.controls.theta0_tr * kDeg << " | "
              << std::setprecision(1) << t.outputs.power_required / 1e3 << std::setprecision(2)
              << " | " << t.outputs.beta0 * kDeg << " | " << t.outputs.beta1c * kDeg << " | "
              << t.outputs.beta1s * kDeg << " | " << std::setprecision(4) << t.outputs.lambda0_mr
              << " |\n";
  }
}

void add_condition_options(CLI::App* sub, ModelOptions& o, bool with_speed) {
  sub->add_option("--vehicle", o.vehicle, "vehicle data file (YAML)")->required();
  if (with_speed) sub->add_option("--speed", o.speed, "airspeed |v| [m/s]")->required();
  sub->add_option("--climb-rate", o.climb_rate, "climb rate, positive up [m/s]");
  sub->add_option("--turn-rate", o.turn_rate, "turn rate about the vertical, + right [rad/s]");
  sub->add_option("--altitude", o.altitude, "altitude, ISA [m]");
  sub->add_flag("--json", o.json, "print JSON");
}

}  // namespace

void add_model_command(CLI::App& app) {
  auto* model = app.add_subcommand("model", "helicopter flight-dynamics model: trim, linearise");
  model->require_subcommand(1);
  auto opts = std::make_shared<ModelOptions>();

  auto* trim = model->add_subcommand("trim", "trim (eq 24) at a flight condition");
  add_condition_options(trim, *opts, true);
  trim->callback([opts] { run_trim(*opts); });

  auto* lin = model->add_subcommand("linearize", "linearised model and modes about a trim");
  add_condition_options(lin, *opts, true);
  lin->callback([opts] { run_linearize(*opts); });

  auto* sweep = model->add_subcommand("sweep", "trims over a range of speeds (continuation)");
  add_condition_options(sweep, *opts, false);
  sweep->add_option("--from", opts->from, "first speed [m/s]")->capture_default_str();
  sweep->add_option("--to", opts->to, "last speed [m/s]")->capture_default_str();
  sweep->add_option("--step", opts->step, "speed step [m/s]")->capture_default_str();
  sweep->callback([opts] { run_sweep(*opts); });
}

}  // namespace helix::cli
