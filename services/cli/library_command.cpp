// `helix library build`: solves the trims and maneuvers of a definition file in parallel
// and writes the library file; `helix library info`: lists every primitive with its
// describing quantities (section II), convergence figures and verification errors.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "builder/library_definition.hpp"
#include "commands.hpp"
#include "library/library_file.hpp"
#include "library_runner.hpp"
#include "smoother/kinematic_library.hpp"
#include "text_format.hpp"
#include "vehicle/vehicle_file.hpp"

namespace helix::cli {

namespace {

struct BuildOptions {
  std::string definition;
  std::string vehicle;  // overrides the definition's vehicle file
  std::string out;
  int threads = 0;
  bool quiet = false;
};

std::string describe(const services::BuildEvent& e) {
  char line[512];
  const char* kind = e.kind == services::BuildEvent::Kind::kTrim ? "trim" : "maneuver";
  if (!e.ok()) {
    std::snprintf(line, sizeof line, "[%3zu/%3zu] %-8s %-40s FAILED after %.2f s: %s", e.index,
                  e.total, kind, e.name.c_str(), e.report.solve_time, e.reason.c_str());
    return line;
  }
  if (e.kind == services::BuildEvent::Kind::kTrim) {
    std::snprintf(line, sizeof line,
                  "[%3zu/%3zu] %-8s %-40s converged: %d it, residual %.1e, %.3f s", e.index,
                  e.total, kind, e.name.c_str(), e.report.iterations, e.report.residual,
                  e.report.solve_time);
  } else {
    std::snprintf(line, sizeof line,
                  "[%3zu/%3zu] %-8s %-40s converged: %d outer / %d inner it, violation %.1e, "
                  "%d elements, %.1f s; verified %s (pos %.2f m, speed %.3f m/s)",
                  e.index, e.total, kind, e.name.c_str(), e.report.outer_iterations,
                  e.report.iterations, e.report.constraint_violation, e.report.grid_elements,
                  e.report.solve_time, e.verification.passed ? "yes" : "NO",
                  e.verification.position_error, e.verification.speed_error);
  }
  return line;
}

void run_build(const BuildOptions& o) {
  auto definition = builder::load_definition(o.definition);
  if (!o.vehicle.empty()) {
    definition.vehicle_file = o.vehicle;
  }
  const auto params = vehicle::load_vehicle_file(definition.vehicle_file);
  std::cout << "building '" << definition.library_id << "' for " << params.name << " ("
            << definition.trims.size() << " trims, then the maneuvers the rules ask for)\n";
  const auto summary = services::build_library(definition, params, params.name, o.threads,
                                               [&](const services::BuildEvent& e) {
                                                 if (!o.quiet || !e.ok()) {
                                                   std::cout << describe(e) << std::endl;
                                                 }
                                               });
  library::save_library(summary.library, o.out);
  std::cout << "wrote " << o.out << ": " << summary.library.trims.size() << " trims, "
            << summary.library.maneuvers.size() << " maneuvers (" << summary.trims_failed
            << " trims and " << summary.maneuvers_failed << " maneuvers failed) in "
            << summary.wall_time << " s\n";
  if (summary.library.trims.empty()) {
    throw CliError("no trim of '" + o.definition + "' could be solved");
  }
}

nlohmann::json to_json(const library::SolverReport& r) {
  return {{"converged", r.converged},
          {"iterations", r.iterations},
          {"outer_iterations", r.outer_iterations},
          {"grid_elements", r.grid_elements},
          {"residual", r.residual},
          {"constraint_violation", r.constraint_violation},
          {"optimality", r.optimality},
          {"solve_time", r.solve_time}};
}

nlohmann::json info_json(const library::MotionLibrary& lib) {
  nlohmann::json out = {{"library_id", lib.library_id},
                        {"vehicle", lib.vehicle_name},
                        {"revision", lib.revision},
                        {"trims", nlohmann::json::array()},
                        {"maneuvers", nlohmann::json::array()}};
  for (const auto& t : lib.trims) {
    out["trims"].push_back({{"id", t.id},
                            {"name", t.name},
                            {"speed", t.speed()},
                            {"climb_rate", t.climb_rate()},
                            {"turn_rate", t.turn_rate()},
                            {"v_body", vec(t.v_body)},
                            {"omega_body", vec(t.omega_body)},
                            {"attitude", {{"phi", t.attitude.phi}, {"theta", t.attitude.theta}}},
                            {"controls",
                             {{"a1", t.controls.a1},
                              {"b1", t.controls.b1},
                              {"theta0_mr", t.controls.theta0_mr},
                              {"theta0_tr", t.controls.theta0_tr}}},
                            {"power_required", t.power_required},
                            {"load_factor", t.load_factor},
                            {"solver", to_json(t.report)}});
  }
  for (const auto& m : lib.maneuvers) {
    out["maneuvers"].push_back({{"id", m.id},
                                {"name", m.name},
                                {"from_trim", m.from_trim},
                                {"to_trim", m.to_trim},
                                {"duration", m.duration},
                                {"delta_r_local", vec(m.delta_r_local)},
                                {"delta_chi", m.delta_chi},
                                {"max_load_factor", m.max_load_factor},
                                {"n_max", m.n_max},
                                {"samples", m.samples.size()},
                                {"solver", to_json(m.report)},
                                {"verification",
                                 {{"passed", m.verification.passed},
                                  {"speed_error", m.verification.speed_error},
                                  {"attitude_error", m.verification.attitude_error},
                                  {"body_rate_error", m.verification.body_rate_error},
                                  {"track_error", m.verification.track_error},
                                  {"position_error", m.verification.position_error}}}});
  }
  return out;
}

void run_info(const std::string& path, bool json) {
  const auto lib = library::load_library(path);
  if (json) {
    std::cout << info_json(lib).dump(2) << '\n';
    return;
  }
  constexpr double kDeg = 180.0 / M_PI;
  std::printf("library '%s' for %s, revision %llu: %zu trims, %zu maneuvers\n\n",
              lib.library_id.c_str(), lib.vehicle_name.c_str(),
              static_cast<unsigned long long>(lib.revision), lib.trims.size(),
              lib.maneuvers.size());
  std::printf("%4s %-24s %7s %7s %8s %7s %7s %8s %8s %8s %8s %7s %5s %8s\n", "id", "trim", "V",
              "Vclimb", "turn", "phi", "theta", "A1", "B1", "th0MR", "th0TR", "P", "n", "residual");
  std::printf("%4s %-24s %7s %7s %8s %7s %7s %8s %8s %8s %8s %7s %5s %8s\n", "", "", "m/s", "m/s",
              "deg/s", "deg", "deg", "deg", "deg", "deg", "deg", "kW", "", "");
  for (const auto& t : lib.trims) {
    std::printf(
        "%4u %-24s %7.2f %7.2f %8.3f %7.2f %7.2f %8.3f %8.3f %8.3f %8.3f %7.0f %5.3f %8.1e\n", t.id,
        t.name.c_str(), t.speed(), t.climb_rate(), t.turn_rate() * kDeg, t.attitude.phi * kDeg,
        t.attitude.theta * kDeg, t.controls.a1 * kDeg, t.controls.b1 * kDeg,
        t.controls.theta0_mr * kDeg, t.controls.theta0_tr * kDeg, t.power_required / 1000.0,
        t.load_factor, t.report.residual);
  }
  std::printf("\n%4s %-40s %6s %8s %8s %8s %8s %5s %4s %4s %8s %5s %7s %7s\n", "id", "maneuver",
              "dt", "dx", "dy", "dz", "dchi", "n", "AL", "N", "viol", "ok", "pos_err", "spd_err");
  std::printf("%4s %-40s %6s %8s %8s %8s %8s %5s %4s %4s %8s %5s %7s %7s\n", "", "", "s", "m", "m",
              "m", "deg", "max", "it", "el", "", "verif", "m", "m/s");
  for (const auto& m : lib.maneuvers) {
    std::printf("%4u %-40s %6.2f %8.2f %8.2f %8.2f %8.3f %5.3f %4d %4d %8.1e %5s %7.3f %7.3f\n",
                m.id, m.name.c_str(), m.duration, m.delta_r_local.x(), m.delta_r_local.y(),
                m.delta_r_local.z(), m.delta_chi * kDeg, m.max_load_factor,
                m.report.outer_iterations, m.report.grid_elements, m.report.constraint_violation,
                m.verification.passed ? "yes" : "NO", m.verification.position_error,
                m.verification.speed_error);
  }
}

}  // namespace

void add_library_command(CLI::App& app) {
  auto* lib = app.add_subcommand("library", "Build and inspect motion libraries (section II)");
  lib->require_subcommand(1);
  auto build = std::make_shared<BuildOptions>();
  auto* b = lib->add_subcommand("build", "Solve a library definition's trims and maneuvers");
  b->add_option("--definition", build->definition, "Library definition file (YAML)")
      ->required()
      ->check(CLI::ExistingFile);
  b->add_option("--vehicle", build->vehicle, "Vehicle data file (default: the definition's)")
      ->check(CLI::ExistingFile);
  b->add_option("--out", build->out, "Library file to write")->required();
  b->add_option("--threads", build->threads, "Worker threads (default: one per core)");
  b->add_flag("--quiet", build->quiet, "Only report failures");
  b->callback([build] { run_build(*build); });

  auto path = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  auto* info = lib->add_subcommand("info", "List a library's trims and maneuvers");
  info->add_option("library", *path, "Library file")->required()->check(CLI::ExistingFile);
  info->add_flag("--json", *json, "JSON output");
  info->callback([path, json] { run_info(*path, *json); });
  auto out = std::make_shared<std::string>();
  auto* kinematic = lib->add_subcommand(
      "kinematic", "Write the synthetic kinematic library (exactly consistent, for tests/demos)");
  kinematic->add_option("--out", *out, "Library file to write")->required();
  kinematic->callback([out] {
    const auto library = smoother::build_kinematic_library();
    library::save_library(library, *out);
    std::cout << "wrote " << *out << ": " << library.trims.size() << " trims, "
              << library.maneuvers.size() << " maneuvers (kinematic)\n";
  });
  add_library_remote_commands(*lib);
  add_library_crosscheck_command(*lib);
  add_library_quantization_command(*lib);
}

}  // namespace helix::cli
