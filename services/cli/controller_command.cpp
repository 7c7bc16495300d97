// `helix controller gains | fly`: the LQR gains of every library trim (eq 66, Moerder-Calise)
// with their report and gains file, and the closed loop of section IV-B flown in-process on a
// mission (libcore sim + controller, lock-step, no DDS) with the figures of section IV-C.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "commands.hpp"
#include "control/gain_schedule.hpp"
#include "flight/closed_loop.hpp"
#include "flight/flight_csv.hpp"
#include "flight/gain_tuning.hpp"
#include "flight_json.hpp"
#include "library/library_file.hpp"
#include "sim/sim_config.hpp"
#include "smoother/baselines.hpp"
#include "smoother/mission_file.hpp"
#include "smoother/sized_plan.hpp"
#include "vehicle/vehicle_file.hpp"

namespace helix::cli {
namespace {

namespace ct = helix::control;
namespace sm = helix::smoother;

struct ControllerOptions {
  std::string library;
  std::string vehicle = std::string(HELIX_VEHICLE_DATA_DIR) + "/lynx.yaml";
  std::string gains;
  std::string out;
  std::string mission;
  std::string mode;
  std::string sim_config = HELIX_SIM_DEFAULT_CONFIG;
  std::string scheduling = "arrival";
  bool quiet_sim = false;
  bool no_compensator = false;
  bool json = false;
  std::string feedback = "truth";
  double settle_time = -1.0;  // < 0: 10 s with the estimator, 0 on the truth
  std::string estimator_config;
  std::string run_dir;
  std::string cosine_support;       // s, or "largest"; empty: the mission file's
  std::vector<double> compensator;  // kp x y z heading, ki x y z heading
  int flights = 40;                 // tune: closed-loop flights allowed
  std::string design_from;          // gains: a gains file whose design options are reused
};

vehicle::VehicleParams load_vehicle(const std::string& path) {
  try {
    return vehicle::load_vehicle_file(path);
  } catch (const vehicle::VehicleFileError& e) {
    throw CliError(e.what());
  }
}

library::MotionLibrary load_library(const std::string& path) {
  try {
    return library::load_library(path);
  } catch (const std::exception& e) {
    throw CliError(e.what());
  }
}

double max_real(const std::vector<std::complex<double>>& l) {
  double m = -INFINITY;
  for (const auto& x : l) m = std::max(m, x.real());
  return m;
}

void run_gains(const ControllerOptions& o) {
  const vehicle::VehicleParams params = load_vehicle(o.vehicle);
  const library::MotionLibrary lib = load_library(o.library);
  ct::GainDesignOptions design;
  ct::CompensatorGains compensator;
  if (!o.design_from.empty()) {
    try {
      const ct::GainSchedule from = ct::load_gain_schedule(o.design_from);
      design = from.design;
      compensator = from.compensator;
    } catch (const ct::GainScheduleError& e) {
      throw CliError(e.what());
    }
  }
  const ct::GainSchedule s = ct::design_gain_schedule(params, lib, design, compensator);
  if (o.json) {
    nlohmann::ordered_json trims = nlohmann::ordered_json::array();
    for (std::size_t i = 0; i < s.gains.size(); ++i) {
      const ct::TrimGain& g = s.gains[i];
      trims.push_back({{"trim_id", g.trim_id},
                       {"name", lib.trims[i].name},
                       {"converged", g.ok()},
                       {"reason", g.reason},
                       {"iterations", g.iterations},
                       {"cost", g.cost},
                       {"lqr_cost", g.lqr_cost},
                       {"open_loop_max_real", max_real(g.open_loop)},
                       {"closed_loop_max_real", max_real(g.closed_loop)}});
    }
    std::cout << nlohmann::ordered_json{{"library_id", s.library_id},
                                        {"library_revision", s.library_revision},
                                        {"converged", s.converged()},
                                        {"trims", trims}}
                     .dump(1)
              << '\n';
  } else {
    std::cout << "| trim | gain | iterations | J | J LQR (bound) | max Re open loop [1/s] | "
                 "max Re closed loop [1/s] |\n|---|---|---|---|---|---|---|\n";
    for (std::size_t i = 0; i < s.gains.size(); ++i) {
      const ct::TrimGain& g = s.gains[i];
      std::cout << "| " << lib.trims[i].name << " | "
                << (g.ok() ? "converged" : "none: " + g.reason) << " | " << g.iterations << " | "
                << std::setprecision(5) << g.cost << " | " << g.lqr_cost << " | "
                << std::setprecision(3) << max_real(g.open_loop) << " | " << max_real(g.closed_loop)
                << " |\n";
    }
    std::cout << s.converged() << " of " << s.gains.size()
              << " trims have a converged, stabilising output gain\n";
  }
  if (!o.out.empty()) {
    try {
      ct::save_gain_schedule(s, o.out);
    } catch (const ct::GainScheduleError& e) {
      throw CliError(e.what());
    }
    if (!o.json) std::cout << "gains written to " << o.out << '\n';
  }
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream f(path);
  f << text;
  if (!f) throw CliError(path + ": cannot write");
}

// Everything a flight needs, from the command's options: vehicle, library, gains, plan, sim,
// controller and flight options. Not copied or moved: the plan refers to the library.
struct FlightSetup {
  vehicle::VehicleParams params;
  library::MotionLibrary lib;
  ct::GainSchedule gains;
  sm::PlanOptions options;
  sm::SizedPlan plan;
  sim::SimConfig sim_config;
  ct::ControllerConfig controller;
  flight::FlightOptions flight;
};

std::unique_ptr<FlightSetup> setup_flight(const ControllerOptions& o) {
  auto owned = std::make_unique<FlightSetup>();
  FlightSetup& f = *owned;
  f.params = load_vehicle(o.vehicle);
  f.lib = load_library(o.library);
  ct::GainSchedule& gains = f.gains;
  const library::MotionLibrary& lib = f.lib;
  const vehicle::VehicleParams& params = f.params;
  try {
    gains =
        o.gains.empty() ? ct::design_gain_schedule(params, f.lib) : ct::load_gain_schedule(o.gains);
    ct::check_gains_match(gains, lib);
  } catch (const ct::GainScheduleError& e) {
    throw CliError(e.what());
  }
  if (!o.compensator.empty()) {
    if (o.compensator.size() != 11) throw CliError("--compensator takes 11 gains");
    ct::CompensatorGains& c = gains.compensator;
    c.kp = {o.compensator[0], o.compensator[1], o.compensator[2]};
    c.kp_heading = o.compensator[3];
    c.ki = {o.compensator[4], o.compensator[5], o.compensator[6]};
    c.ki_heading = o.compensator[7];
    c.kd = {o.compensator[8], o.compensator[9], o.compensator[10]};
  }
  sm::MissionFile file;
  try {
    file = sm::load_mission_file(o.mission);
  } catch (const sm::MissionFileError& e) {
    throw CliError(e.what());
  }
  sm::PlanOptions& options = f.options;
  options = file.options;
  if (!o.mode.empty()) options.mode = sm::parse_mode(o.mode);
  if (o.cosine_support == "largest") {
    // The instant sequence's shortest hold: the paper's largest support (4.48 s there).
    sm::PlanOptions instant = options;
    instant.mode = sm::PlanningMode::kInstantSwitch;
    const sm::SizedPlan p = sm::plan_sized(lib, file.mission(), instant);
    if (!p.ok()) throw CliError(std::string("plan rejected: ") + p.status.reason.data());
    options.cosine_support = sm::largest_cosine_support(p.smoother->primitives());
  } else if (!o.cosine_support.empty()) {
    char* end = nullptr;
    options.cosine_support = std::strtod(o.cosine_support.c_str(), &end);
    if (*end != '\0' || !(options.cosine_support > 0.0)) {
      throw CliError("--cosine-support: expected a positive number of seconds or 'largest', got '" +
                     o.cosine_support + "'");
    }
  }
  f.plan = sm::plan_sized(lib, file.mission(), options);
  if (!f.plan.ok()) throw CliError(std::string("plan rejected: ") + f.plan.status.reason.data());
  sim::SimConfig& sim_config = f.sim_config;
  try {
    sim_config = sim::load_sim_config(o.sim_config);
  } catch (const sim::SimConfigError& e) {
    throw CliError(e.what());
  }
  if (o.quiet_sim) {
    sim_config.turbulence.enabled = false;
    sim_config.wind_ned.setZero();
  }
  ct::ControllerConfig& cc = f.controller;
  cc.scheduling = o.scheduling == "interpolated" ? ct::GainScheduling::kInterpolated
                                                 : ct::GainScheduling::kArrivalTrim;
  cc.compensator = !o.no_compensator;
  flight::FlightOptions& fo = f.flight;
  fo.use_estimator = o.feedback == "estimate";
  fo.settle_time = o.settle_time >= 0.0 ? o.settle_time : (fo.use_estimator ? 10.0 : 0.0);
  if (!o.estimator_config.empty()) {
    try {
      fo.estimator = estimator::load_estimator_config(o.estimator_config);
    } catch (const std::exception& e) {
      throw CliError(e.what());
    }
  }
  return owned;
}

void run_fly(const ControllerOptions& o) {
  const std::unique_ptr<FlightSetup> setup = setup_flight(o);
  const FlightSetup& f = *setup;
  const sm::SizedPlan& plan = f.plan;
  const sm::PlanOptions& options = f.options;
  const flight::FlightOptions& fo = f.flight;
  const flight::FlightResult r =
      flight::fly_plan(f.params, f.lib, f.gains, f.sim_config, f.controller,
                       plan.smoother->samples(), plan.smoother->primitives(), fo);
  if (!r.ok()) throw CliError(r.reason);
  RunDescription run;
  run.plan = sm::to_string(options.mode);
  run.noise = !o.quiet_sim;
  run.feedback = o.feedback;
  run.cosine_support =
      options.mode == sm::PlanningMode::kCosineInterpolation ? options.cosine_support : 0.0;
  run.n_max = fo.n_max;
  run.plan_time = plan.smoother->total_time();
  run.gains = o.gains;
  run.source = "in-process lock-step";
  nlohmann::ordered_json j = run_json(run);
  j["metrics"] = metrics_json(r.metrics, fo.use_estimator);
  if (!o.run_dir.empty()) {
    std::filesystem::create_directories(o.run_dir);
    write_text(o.run_dir + "/flight.csv", flight::write_flight_csv(r.samples));
    write_text(o.run_dir + "/run.json", j.dump(1) + "\n");
  }
  std::cout << (o.json ? j.dump(1) : j.dump(2)) << '\n';
}

// The weights of (63) tuned on the compatibilized plan of the mission (gain_tuning.hpp), then the
// gains designed with them written to --out.
void run_tune(const ControllerOptions& o) {
  ControllerOptions compatibilized = o;
  compatibilized.mode = "compatibilized";
  const std::unique_ptr<FlightSetup> setup = setup_flight(compatibilized);
  const FlightSetup& f = *setup;
  flight::TuningOptions options;
  options.max_flights = o.flights;
  options.flight = f.flight;
  const flight::TuningResult t = flight::tune_weights(
      f.params, f.lib, f.gains.design, f.gains.compensator, f.sim_config, f.controller,
      f.plan.smoother->samples(), f.plan.smoother->primitives(), options);
  ct::GainDesignOptions design = f.gains.design;
  design.weights = t.weights;
  const ct::GainSchedule tuned =
      ct::design_gain_schedule(f.params, f.lib, design, f.gains.compensator);
  nlohmann::ordered_json trials = nlohmann::ordered_json::array();
  for (const flight::TuningTrial& trial : t.trials) {
    trials.push_back({{"log10_multipliers", trial.log_multiplier}, {"objective", trial.objective}});
  }
  const nlohmann::ordered_json j = {{"flights", t.flights},
                                    {"converged", t.converged},
                                    {"groups", flight::kTuningGroupNames},
                                    {"w_y_before", f.gains.design.weights.w_y},
                                    {"w_y_after", t.weights.w_y},
                                    {"w_u", t.weights.w_u},
                                    {"objective_before", t.objective_before},
                                    {"objective_after", t.objective_after},
                                    {"before", metrics_json(t.before, f.flight.use_estimator)},
                                    {"after", metrics_json(t.after, f.flight.use_estimator)},
                                    {"trims_with_gains", tuned.converged()},
                                    {"trials", trials}};
  if (!o.out.empty()) {
    try {
      ct::save_gain_schedule(tuned, o.out);
    } catch (const ct::GainScheduleError& e) {
      throw CliError(e.what());
    }
  }
  std::cout << (o.json ? j.dump(1) : j.dump(2)) << '\n';
}

}  // namespace

void add_controller_command(CLI::App& app) {
  auto* controller = app.add_subcommand(
      "controller", "tracking controller (section IV-B): gains per trim, in-process flights");
  controller->require_subcommand(1);
  auto o = std::make_shared<ControllerOptions>();
  auto common = [&](CLI::App* sub) {
    sub->add_option("--library", o->library, "Motion library file")->required();
    sub->add_option("--vehicle", o->vehicle, "Vehicle data file (YAML)")->capture_default_str();
    sub->add_flag("--json", o->json, "Print JSON");
  };
  auto* gains = controller->add_subcommand("gains", "LQR output gains of every trim (eq 66)");
  common(gains);
  gains->add_option("--out", o->out, "Write the gains file here");
  gains->add_option("--design-from", o->design_from,
                    "Take the weights, design model and compensator of this gains file (e.g. "
                    "tuned for another revision of the library)");
  gains->callback([o] { run_gains(*o); });
  auto* fly = controller->add_subcommand(
      "fly", "Fly a mission's plan in-process: sim + controller on the truth, lock-step");
  common(fly);
  fly->add_option("--gains", o->gains, "Gains file (default: designed now)");
  fly->add_option("--mission", o->mission, "Mission file (YAML)")->required();
  fly->add_option("--mode", o->mode, "compatibilized | instant | cosine (default: the file's)")
      ->check(CLI::IsMember({"compatibilized", "instant", "cosine"}));
  fly->add_option("--sim-config", o->sim_config, "Simulator configuration")->capture_default_str();
  fly->add_flag("--quiet", o->quiet_sim, "No turbulence or wind (the paper's Fig. 10 case)");
  fly->add_option("--scheduling", o->scheduling, "arrival | interpolated gains on maneuvers")
      ->check(CLI::IsMember({"arrival", "interpolated"}));
  fly->add_flag("--no-compensator", o->no_compensator, "Without the drift/heading PI (67)-(68)");
  fly->add_option("--feedback", o->feedback, "truth | estimate (the EKF on the sim's sensors)")
      ->check(CLI::IsMember({"truth", "estimate"}));
  fly->add_option("--estimator-config", o->estimator_config, "Estimator configuration (YAML)");
  fly->add_option("--settle-time", o->settle_time,
                  "Seconds flown in trim hold before the plan (default 10 with the estimator)");
  fly->add_option("--run-dir", o->run_dir,
                  "Write the flight here: flight.csv (every control period) and run.json");
  fly->add_option("--cosine-support", o->cosine_support,
                  "Support of (70)-(71) [s], or 'largest' (the shortest trim hold)");
  fly->add_option("--compensator", o->compensator,
                  "PI gains (67)-(68): kp along b1, b2, b3, heading, ki the same, kd b1, b2, b3")
      ->delimiter(',')
      ->expected(11);
  fly->callback([o] { run_fly(*o); });

  auto* tune = controller->add_subcommand(
      "tune", "Tune W_y of (63) on the mission's compatibilized plan (Nelder-Mead, in-process)");
  common(tune);
  tune->add_option("--gains", o->gains, "Starting gains file (default: the built-in weights)");
  tune->add_option("--mission", o->mission, "Mission file (YAML)")->required();
  tune->add_option("--sim-config", o->sim_config, "Simulator configuration")->capture_default_str();
  tune->add_flag("--quiet", o->quiet_sim, "Tune without turbulence or wind");
  tune->add_option("--feedback", o->feedback, "truth | estimate")
      ->check(CLI::IsMember({"truth", "estimate"}));
  tune->add_option("--flights", o->flights, "Closed-loop flights allowed")->capture_default_str();
  tune->add_option("--out", o->out, "Write the tuned gains file here");
  tune->callback([o] { run_tune(*o); });
}

}  // namespace helix::cli
