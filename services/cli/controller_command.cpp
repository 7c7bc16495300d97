// `helix controller gains | fly`: the LQR gains of every library trim (eq 66, Moerder-Calise)
// with their report and gains file, and the closed loop of section IV-B flown in-process on a
// mission (libcore sim + controller, lock-step, no DDS) with the figures of section IV-C.
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "commands.hpp"
#include "control/gain_schedule.hpp"
#include "flight/closed_loop.hpp"
#include "flight_csv.hpp"
#include "library/library_file.hpp"
#include "sim/sim_config.hpp"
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
  std::string trace;
  std::vector<double> compensator;  // kp x y z heading, ki x y z heading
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
  const ct::GainSchedule s = ct::design_gain_schedule(params, lib);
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

// One row per trace sample in the flight CSV (services/record/flight_csv.hpp): t, r, r*, y, y*,
// n, n*, u, mode (SI, rad).
void write_trace(const std::vector<flight::TraceSample>& trace, const std::string& path) {
  std::ofstream f(path);
  if (!f) throw CliError(path + ": cannot open for writing");
  record::write_flight_header(f);
  f << '\n' << std::setprecision(10);
  for (const flight::TraceSample& s : trace) {
    record::write_flight_row(f, {s.t, s.r_ned, s.r_goal, s.y, s.y_goal, s.load_factor,
                                 s.load_factor_goal, s.controls, ct::to_string(s.mode)});
    f << '\n';
  }
}

void run_fly(const ControllerOptions& o) {
  const vehicle::VehicleParams params = load_vehicle(o.vehicle);
  const library::MotionLibrary lib = load_library(o.library);
  ct::GainSchedule gains;
  try {
    gains =
        o.gains.empty() ? ct::design_gain_schedule(params, lib) : ct::load_gain_schedule(o.gains);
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
  sm::PlanOptions options = file.options;
  if (!o.mode.empty()) options.mode = sm::parse_mode(o.mode);
  const sm::SizedPlan plan = sm::plan_sized(lib, file.mission(), options);
  if (!plan.ok()) throw CliError(std::string("plan rejected: ") + plan.status.reason.data());
  sim::SimConfig sim_config;
  try {
    sim_config = sim::load_sim_config(o.sim_config);
  } catch (const sim::SimConfigError& e) {
    throw CliError(e.what());
  }
  if (o.quiet_sim) {
    sim_config.turbulence.enabled = false;
    sim_config.wind_ned.setZero();
  }
  ct::ControllerConfig cc;
  cc.scheduling = o.scheduling == "interpolated" ? ct::GainScheduling::kInterpolated
                                                 : ct::GainScheduling::kArrivalTrim;
  cc.compensator = !o.no_compensator;
  flight::FlightOptions fo;
  fo.trace_decimation = o.trace.empty() ? 0 : 5;
  fo.use_estimator = o.feedback == "estimate";
  fo.settle_time = o.settle_time >= 0.0 ? o.settle_time : (fo.use_estimator ? 10.0 : 0.0);
  if (!o.estimator_config.empty()) {
    try {
      fo.estimator = estimator::load_estimator_config(o.estimator_config);
    } catch (const std::exception& e) {
      throw CliError(e.what());
    }
  }
  const flight::FlightResult r =
      flight::fly_plan(params, lib, gains, sim_config, cc, plan.smoother->samples(),
                       plan.smoother->primitives(), fo);
  if (!r.ok()) throw CliError(r.reason);
  if (!o.trace.empty()) write_trace(r.trace, o.trace);
  const flight::FlightMetrics& m = r.metrics;
  nlohmann::ordered_json rms = nlohmann::ordered_json::object();
  for (int i = 0; i < ct::kOutputs; ++i) {
    rms[ct::kOutputNames[static_cast<std::size_t>(i)]] =
        m.rms_output_error[static_cast<std::size_t>(i)];
  }
  const nlohmann::ordered_json j = {
      {"mode", sm::to_string(options.mode)},
      {"completed", m.completed},
      {"diverged", m.diverged},
      {"divergence", m.divergence},
      {"flight_time", m.flight_time},
      {"plan_time", plan.smoother->total_time()},
      {"max_load_factor", m.max_load_factor},
      {"max_load_factor_goal", m.max_load_factor_goal},
      {"time_above_n_max", m.time_above_n_max},
      {"rms_position_error", m.rms_position_error},
      {"max_position_error", m.max_position_error},
      {"rms_output_error", rms},
      {"cost", m.cost},
      {"feedback", o.feedback},
      {"rms_estimate_position_error", fo.use_estimator ? m.rms_estimate_position_error : 0.0}};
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
  fly->add_option("--trace", o->trace, "Write the flight's trace (CSV, every 0.1 s) here");
  fly->add_option("--compensator", o->compensator,
                  "PI gains (67)-(68): kp along b1, b2, b3, heading, ki the same, kd b1, b2, b3")
      ->delimiter(',')
      ->expected(11);
  fly->callback([o] { run_fly(*o); });
}

}  // namespace helix::cli
