// `helix plan`: compatibilizes a mission's way-point path with a motion library (section III of
// the paper: primitives 1-3, eqs 34-62) or plans a section IV-C baseline (instant switching,
// cosine interpolation 70-71), and prints the plan and the sampled goal trajectory; with --remote,
// asks helix-smoother over DDS instead (plan_remote_command.cpp).
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>

#include "commands.hpp"
#include "library/library_file.hpp"
#include "plan_remote.hpp"
#include "smoother/kinematic_library.hpp"
#include "smoother/mission_file.hpp"
#include "smoother/smoother.hpp"
#include "text_format.hpp"

namespace helix::cli {

namespace {

namespace sm = helix::smoother;
namespace hd = helix::dds;

struct PlanCommandOptions {
  std::string library_path;
  bool kinematic_library = false;
  bool kinematic_track_changes = false;
  std::string mission_path;
  std::string mode;
  std::string strategy;
  std::optional<double> sample_period;
  std::optional<double> cosine_support;
  bool json = false;
  bool remote = false;
  RemotePlanOptions remote_options;
};

double deg(double rad) { return rad * 180.0 / kinematics::kPi; }

nlohmann::json plan_json(const sm::Smoother& smoother, const sm::MissionFile& file,
                         const sm::PlanOptions& options, const library::MotionLibrary& lib) {
  nlohmann::json decisions = nlohmann::json::array();
  for (std::size_t r = 0; r < smoother.decisions().size(); ++r) {
    const sm::WaypointDecision& d = smoother.decisions()[r];
    const library::Trim* tj = lib.find_trim(d.turn_trim);
    const library::Trim* tk = lib.find_trim(d.second_trim);
    decisions.push_back({{"waypoint", r},
                         {"action", sm::to_string(d.action)},
                         {"strategy", sm::to_string(d.strategy)},
                         {"why", sm::to_string(d.why)},
                         {"turn_trim", tj ? tj->name : ""},
                         {"second_trim", tk ? tk->name : ""},
                         {"delta_chi_requested", d.delta_chi_requested},
                         {"delta_chi_flown", d.delta_chi_flown},
                         {"xi", d.xi},
                         {"eta", d.eta},
                         {"transition_time", d.transition_time},
                         {"loop", d.loop},
                         {"candidates_evaluated", d.candidates_evaluated},
                         {"candidates_feasible", d.candidates_feasible},
                         {"first_primitive", d.first_primitive},
                         {"primitive_count", d.primitive_count}});
  }
  nlohmann::json segments = nlohmann::json::array();
  for (const sm::SegmentDecision& s : smoother.segments()) {
    const library::Trim* climb = lib.find_trim(s.climb_trim);
    segments.push_back({{"length", s.length},
                        {"track", s.track},
                        {"delta_z", s.delta_z},
                        {"speed", s.speed},
                        {"speed_change_length", s.speed_change_length},
                        {"climb_trim", climb ? climb->name : ""},
                        {"climb_length", s.climb_length},
                        {"climb_time", s.climb_time},
                        {"coasting_time", s.coasting_time}});
  }
  nlohmann::json primitives = nlohmann::json::array();
  for (const sm::PlannedPrimitive& p : smoother.primitives()) {
    const bool trim = p.kind == sm::PrimitiveKind::kTrim;
    primitives.push_back({{"kind", trim ? "trim" : "maneuver"},
                          {"role", sm::to_string(p.role)},
                          {"id", p.id},
                          {"name", trim ? p.trim->name : p.maneuver->name},
                          {"start_time", p.start_time},
                          {"duration", p.duration},
                          {"coasting_time", trim ? p.duration : 0.0},
                          {"r_ned_entry", vec(p.r_ned_entry)},
                          {"chi_entry", p.chi_entry},
                          {"waypoint", p.waypoint}});
  }
  nlohmann::json samples = nlohmann::json::array();
  for (const sm::GoalSample& s : smoother.samples()) {
    samples.push_back(
        {{"t", s.t},
         {"r_ned", vec(s.r_ned)},
         {"v_ned", vec(s.v_ned)},
         {"v_body", vec(s.v_body)},
         {"omega_body", vec(s.omega_body)},
         {"attitude", {s.attitude.psi, s.attitude.theta, s.attitude.phi}},
         {"controls", {s.controls.a1, s.controls.b1, s.controls.theta0_mr, s.controls.theta0_tr}},
         {"load_factor", s.load_factor},
         {"primitive", s.primitive}});
  }
  return {{"mission", file.name},
          {"library", lib.library_id},
          {"mode", sm::to_string(options.mode)},
          {"strategy", sm::to_string(options.strategy)},
          {"ok", true},
          {"total_time", smoother.total_time()},
          {"max_load_factor", smoother.max_load_factor()},
          {"decisions", decisions},
          {"segments", segments},
          {"primitives", primitives},
          {"sample_fields",
           "t s; r_ned, v_ned m, m/s; v_body m/s; omega_body rad/s; attitude [psi, theta, phi] "
           "rad (Euler 3-2-1); controls [a1, b1, theta0_mr, theta0_tr] rad"},
          {"samples", samples}};
}

void print_text(const sm::Smoother& smoother, const sm::MissionFile& file,
                const sm::PlanOptions& options, const library::MotionLibrary& lib) {
  std::cout << "mission " << (file.name.empty() ? "(unnamed)" : file.name) << ": "
            << sm::to_string(options.mode) << ", " << sm::to_string(options.strategy) << ", "
            << smoother.primitives().size() << " primitives, " << std::fixed << std::setprecision(2)
            << smoother.total_time() << " s, library " << lib.library_id << "\n\nway-points\n";
  for (std::size_t r = 0; r < smoother.decisions().size(); ++r) {
    const sm::WaypointDecision& d = smoother.decisions()[r];
    std::cout << "  W" << r << "  " << std::setw(8) << sm::to_string(d.action);
    if (d.action == sm::Action::kTurn || d.action == sm::Action::kSpiral ||
        d.action == sm::Action::kInstant) {
      const library::Trim* tj = lib.find_trim(d.turn_trim);
      std::cout << "  dchi " << std::setw(7) << deg(d.delta_chi_requested) << " deg, flown "
                << std::setw(7) << deg(d.delta_chi_flown) << " deg, xi " << std::setw(8) << d.xi
                << " m, eta " << std::setw(8) << d.eta << " m, t " << d.transition_time
                << " s, T_j " << (tj ? tj->name : "-");
      if (const library::Trim* tk = lib.find_trim(d.second_trim)) std::cout << ", T_k " << tk->name;
      std::cout << ", candidates " << d.candidates_feasible << "/" << d.candidates_evaluated
                << (d.loop ? ", loop (38)" : "") << "\n        " << sm::to_string(d.why);
    }
    std::cout << '\n';
  }
  std::cout << "\nprimitives\n      start[s]   dur[s]  role          north[m]   east[m]   down[m]"
               "  track[deg]  name\n";
  for (const sm::PlannedPrimitive& p : smoother.primitives()) {
    const bool trim = p.kind == sm::PrimitiveKind::kTrim;
    std::cout << "  " << std::setw(12) << p.start_time << std::setw(9) << p.duration << "  "
              << std::left << std::setw(12) << sm::to_string(p.role) << std::right << std::setw(10)
              << p.r_ned_entry.x() << std::setw(10) << p.r_ned_entry.y() << std::setw(10)
              << p.r_ned_entry.z() << std::setw(12) << deg(kinematics::wrap_angle(p.chi_entry))
              << "  " << (trim ? p.trim->name : p.maneuver->name) << '\n';
  }
  std::cout << "\n"
            << smoother.samples().size() << " goal samples every " << options.sample_period
            << " s; max load factor " << smoother.max_load_factor() << "\n";
}

// The mission file with the command line's options over its own.
sm::MissionFile mission_of(const PlanCommandOptions& o) {
  sm::MissionFile file;
  try {
    file = sm::load_mission_file(o.mission_path);
  } catch (const sm::MissionFileError& e) {
    throw CliError(e.what());
  }
  sm::PlanOptions& options = file.options;
  try {
    if (!o.mode.empty()) options.mode = sm::parse_mode(o.mode);
    if (!o.strategy.empty()) options.strategy = sm::parse_strategy(o.strategy);
  } catch (const sm::MissionFileError& e) {
    throw CliError(std::string("--") + e.what());
  }
  if (o.sample_period) options.sample_period = *o.sample_period;
  if (o.cosine_support) options.cosine_support = *o.cosine_support;
  return file;
}

void run_plan(const PlanCommandOptions& o) {
  library::MotionLibrary lib;
  if (!o.library_path.empty() && o.kinematic_library) {
    throw CliError("give either --library or --kinematic-library, not both");
  }
  if (!o.library_path.empty()) {
    lib = library::load_library(o.library_path);
  } else if (o.kinematic_library) {
    sm::KinematicLibraryOptions k;
    k.zero_track_change = !o.kinematic_track_changes;
    lib = sm::build_kinematic_library(k);
  } else {
    throw CliError("a motion library is needed: --library FILE or --kinematic-library");
  }
  const sm::MissionFile file = mission_of(o);
  const sm::PlanOptions& options = file.options;
  const sm::Mission mission = file.mission();
  const std::size_t n = file.waypoints_ned.size();
  sm::Capacities capacities;
  capacities.max_waypoints = std::max<std::size_t>(n, 2);
  capacities.max_primitives = 12 * n + 16;
  capacities.max_samples = 1;
  // Plan once without samples to size the goal-trajectory buffer, then plan and sample.
  sm::PlanOptions first = options;
  first.sample = false;
  auto sizing = std::make_unique<sm::Smoother>(lib, capacities);
  const sm::PlanStatus& status = sizing->plan(mission, first);
  if (!status.ok()) throw CliError(std::string("plan rejected: ") + status.reason.data());
  if (!(options.sample_period > 0.0) || sizing->total_time() / options.sample_period > 5e6) {
    std::ostringstream why;
    why << "the plan of " << file.name << " lasts " << sizing->total_time()
        << " s: " << sizing->total_time() / options.sample_period
        << " goal samples at sample_period " << options.sample_period
        << " s, more than 5e+06; shorten the mission or raise "
        << (o.sample_period ? "--sample-period" : "the mission's sample_period");
    throw CliError(why.str());
  }
  capacities.max_samples =
      static_cast<std::size_t>(std::ceil(sizing->total_time() / options.sample_period)) + 4;
  sm::Smoother smoother(lib, capacities);
  const sm::PlanStatus& sampled = smoother.plan(mission, options);
  if (!sampled.ok()) throw CliError(std::string("plan rejected: ") + sampled.reason.data());
  if (o.json) {
    std::cout << plan_json(smoother, file, options, lib).dump(1) << '\n';
  } else {
    print_text(smoother, file, options, lib);
  }
}

}  // namespace

void add_plan_command(CLI::App& app) {
  auto options = std::make_shared<PlanCommandOptions>();
  CLI::App* plan = app.add_subcommand(
      "plan", "Smooth a mission's way-point path with the motion library (paper section III)");
  plan->add_option("--library", options->library_path, "Motion library file (helix_library)");
  plan->add_flag("--kinematic-library", options->kinematic_library,
                 "Use the synthetic kinematic library (null track change maneuvers)");
  plan->add_flag("--kinematic-track-changes", options->kinematic_track_changes,
                 "With --kinematic-library: maneuvers keep their track change (eq 38)");
  plan->add_option("--mission", options->mission_path, "Mission file (YAML)")
      ->required()
      ->check(CLI::ExistingFile);
  plan->add_option("--mode", options->mode, "compatibilized | instant | cosine (default: file)")
      ->check(CLI::IsMember({"compatibilized", "instant", "cosine"}));
  plan->add_option("--strategy", options->strategy, "time | deviation (default: file)")
      ->check(CLI::IsMember({"time", "deviation"}));
  plan->add_option("--sample-period", options->sample_period, "Goal trajectory step [s]");
  plan->add_option("--cosine-support", options->cosine_support, "Support of (70)-(71) [s]");
  plan->add_flag("--json", options->json, "Print the plan and the sampled trajectory as JSON");
  plan->add_flag("--remote", options->remote,
                 "Ask helix-smoother over DDS (its library) instead of planning here");
  hd::add_dds_options(*plan, options->remote_options.dds);
  plan->add_option("--vehicle-id", options->remote_options.vehicle_id, "With --remote: vehicle")
      ->capture_default_str();
  plan->add_option("--library-id", options->remote_options.library_id,
                   "With --remote: library to plan with (default: the smoother's)");
  plan->add_option("--timeout", options->remote_options.timeout,
                   "With --remote: seconds to wait for the smoother and its answer")
      ->capture_default_str();
  plan->add_option("--out", options->remote_options.out, "With --remote: write the reply as JSON");
  plan->callback([options, plan] {
    if (!options->remote) {
      for (const char* remote_only : {"--domain", "--qos-file", "--participant-profile",
                                      "--vehicle-id", "--library-id", "--timeout", "--out"}) {
        if (plan->count(remote_only) > 0) {
          throw CliError(std::string(remote_only) + " goes with --remote (a plan over DDS)");
        }
      }
      run_plan(*options);
      return;
    }
    if (!options->library_path.empty() || options->kinematic_library) {
      throw CliError(
          "--remote plans with helix-smoother's library: no --library or "
          "--kinematic-library");
    }
    options->remote_options.json = options->json;
    run_remote_plan(mission_of(*options), options->remote_options);
  });
}

}  // namespace helix::cli
