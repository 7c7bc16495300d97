// `helix library crosscheck`: every maneuver of a definition solved twice through the same
// refinement, once by the augmented Lagrangian around Ceres (the production path) and once by
// IPOPT on the same NLP (libcore/crosscheck), with J, Delta t, violation and time of each side by
// side (issue 16).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>

#include "builder/library_build.hpp"
#include "builder/library_definition.hpp"
#include "commands.hpp"
#include "vehicle/vehicle_file.hpp"
#ifdef HELIX_WITH_IPOPT
#include "crosscheck/ipopt_grid_solver.hpp"
#endif

namespace helix::cli {
// Named, not anonymous: the unity build compiles it with library_command.cpp.
namespace crosscheck_command {

struct CrosscheckOptions {
  std::string definition;
  std::string maneuver;  // "from->to"; empty: all
  bool json = false;
  bool markdown = false;
};

#ifdef HELIX_WITH_IPOPT

// One solver's answer.
struct Side {
  bool ok = false;
  std::string reason;
  int elements = 0;
  double cost = 0.0;       // s, J
  double duration = 0.0;   // s, Delta t
  double delta_chi = 0.0;  // rad (29)-(30): 0 unless the Delta chi = 0 retry left it free
  double violation = 0.0;
  double optimality = 0.0;
  int iterations = 0;
  double time = 0.0;                                // s, wall, one thread
  nlohmann::json levels = nlohmann::json::array();  // each grid of the refinement
};

Side solve(const vehicle::VehicleParams& params, const builder::LibraryDefinition& def,
           const builder::ManeuverSpec& spec, const std::vector<library::Trim>& trims,
           const primitives::GridNlpSolver& solver) {
  const auto find = [&](const std::string& name) -> const library::Trim& {
    for (const library::Trim& t : trims) {
      if (t.name == name) return t;
    }
    throw CliError("trim '" + name + "' is not solved");
  };
  primitives::ManeuverOptions base;
  base.grid_solver = solver;
  const auto t0 = std::chrono::steady_clock::now();
  const primitives::ManeuverSolution s =
      builder::solve_maneuver_spec(params, def, find(spec.from), find(spec.to), base);
  Side out;
  out.time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.ok = s.ok();
  out.reason = s.reason;
  out.elements = s.grid.elements();
  out.cost = s.cost;
  out.duration = s.maneuver.duration;
  out.delta_chi = s.maneuver.delta_chi;
  out.violation = s.maneuver.report.constraint_violation;
  out.optimality = s.maneuver.report.optimality;
  out.iterations = s.maneuver.report.iterations;
  for (const primitives::GridLevel& l : s.levels) {
    out.levels.push_back({{"elements", l.elements},
                          {"converged", l.al.ok()},
                          {"outer_iterations", l.al.outer_iterations},
                          {"inner_iterations", l.al.inner_iterations},
                          {"cost", l.cost},
                          {"duration", l.duration},
                          {"violation", l.al.violation},
                          {"optimality", l.al.optimality}});
  }
  return out;
}

nlohmann::json to_json(const Side& s) {
  return {{"ok", s.ok},
          {"reason", s.reason},
          {"elements", s.elements},
          {"cost", s.cost},
          {"duration", s.duration},
          {"delta_chi", s.delta_chi},
          {"violation", s.violation},
          {"optimality", s.optimality},
          {"iterations", s.iterations},
          {"time", s.time},
          {"levels", s.levels}};
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

constexpr double kDeg = 180.0 / M_PI;

void print_row(const CrosscheckOptions& o, const std::string& name, const Side& a, const Side& b) {
  const double rel = (a.cost - b.cost) / b.cost;
  const char* fmt = o.markdown
                        ? "| %s | %d / %d | %.4f | %.4f | %+.3f | %.4f | %.4f | %.1f / %.1f | "
                          "%.0e / %.0e | %.2f | %.2f | %s |\n"
                        : "%-40s %3d/%-3d J %9.4f %9.4f (%+7.3f %%) dt %8.4f %8.4f dchi "
                          "%6.1f %6.1f deg viol %.0e/%.0e time %7.2f %7.2f s %s\n";
  const std::string status = a.ok && b.ok ? "both ok"
                             : a.ok       ? "IPOPT: " + b.reason
                             : b.ok       ? "AL: " + a.reason
                                          : "neither";
  std::printf(fmt, name.c_str(), a.elements, b.elements, a.cost, b.cost, 100.0 * rel, a.duration,
              b.duration, a.delta_chi * kDeg, b.delta_chi * kDeg, a.violation, b.violation, a.time,
              b.time, status.c_str());
  std::fflush(stdout);
}

void run(const CrosscheckOptions& o) {
  const builder::LibraryDefinition def = builder::load_definition(o.definition);
  const vehicle::VehicleParams params = vehicle::load_vehicle_file(def.vehicle_file);
  std::vector<library::Trim> trims;
  for (std::size_t i = 0; i < def.trims.size(); ++i) {
    primitives::TrimSolution t = builder::solve_trim_spec(params, def, i);
    if (!t.ok()) continue;
    t.trim.name = def.trims[i].name;
    trims.push_back(t.trim);
  }
  std::vector<builder::ManeuverSpec> specs = builder::maneuver_specs(def, trims);
  if (!o.maneuver.empty()) {
    std::erase_if(
        specs, [&](const builder::ManeuverSpec& s) { return s.from + "->" + s.to != o.maneuver; });
    if (specs.empty()) {
      throw CliError("no maneuver '" + o.maneuver + "' in '" + o.definition +
                     "' (names are from->to, as `helix library info` lists them)");
    }
  }
  if (o.markdown) {
    std::printf(
        "| maneuver | N (AL / IPOPT) | J AL (s) | J IPOPT (s) | ΔJ (%%) | Δt AL (s) | "
        "Δt IPOPT (s) | Δχ (°) | violation | time AL (s) | time IPOPT (s) | |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  }
  nlohmann::json rows = nlohmann::json::array();
  std::vector<double> time_al;
  std::vector<double> time_ipopt;
  int within = 0;
  int both = 0;
  double worst = 0.0;
  for (const builder::ManeuverSpec& spec : specs) {
    const std::string name = spec.from + "->" + spec.to;
    const Side a = solve(params, def, spec, trims, {});
    const Side b = solve(params, def, spec, trims, crosscheck::ipopt_grid_solver());
    time_al.push_back(a.time);
    time_ipopt.push_back(b.time);
    if (a.ok && b.ok) {
      ++both;
      const double rel = std::abs(a.cost - b.cost) / b.cost;
      worst = std::max(worst, rel);
      if (rel <= 0.005) ++within;
    }
    if (o.json) {
      rows.push_back({{"maneuver", name}, {"al", to_json(a)}, {"ipopt", to_json(b)}});
    } else {
      print_row(o, name, a, b);
    }
  }
  if (o.json) {
    std::cout << nlohmann::json{{"maneuvers", rows}}.dump(2) << '\n';
    return;
  }
  std::printf(
      "\n%zu maneuvers, %d solved by both; J within 0.5 %%: %d (worst %.3f %%); median "
      "time AL %.2f s, IPOPT %.2f s\n",
      specs.size(), both, within, 100.0 * worst, median(time_al), median(time_ipopt));
}

#endif

}  // namespace crosscheck_command

void add_library_crosscheck_command(CLI::App& library) {
  using namespace crosscheck_command;
  auto o = std::make_shared<CrosscheckOptions>();
  auto* c = library.add_subcommand(
      "crosscheck",
      "Solve each maneuver with the augmented Lagrangian and with IPOPT on the same NLP, and "
      "compare J, duration, violation and time");
  c->add_option("--definition", o->definition, "Library definition file (YAML)")
      ->required()
      ->check(CLI::ExistingFile);
  c->add_option("--maneuver", o->maneuver, "Only this maneuver (from->to); default: all");
  c->add_flag("--json", o->json, "JSON output");
  c->add_flag("--markdown", o->markdown, "A Markdown table (docs/primitives.md)");
  c->callback([o] {
#ifdef HELIX_WITH_IPOPT
    run(*o);
#else
    throw CliError(
        "this helix was built without IPOPT: apt-get install coinor-libipopt-dev and "
        "reconfigure (HELIX_WITH_IPOPT)");
#endif
  });
}

}  // namespace helix::cli
