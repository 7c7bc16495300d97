// `helix estimator evaluate`: the state estimator's Monte-Carlo evaluation (issue 11): the
// simulator and the estimator in-process (libcore only, no DDS) over a manoeuvring flight, NEES
// and NIS against their chi^2 bounds, RMS errors, biases, the GNSS outage figures, and a plot of
// each error of one run against its 3-sigma bound (gnuplot).
#include <unistd.h>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "commands.hpp"
#include "estimator/estimator_config.hpp"
#include "evaluation/monte_carlo.hpp"
#include "sim/sim_config.hpp"
#include "text_format.hpp"
#include "vehicle/vehicle_file.hpp"

namespace helix::cli {

namespace {

namespace ev = helix::evaluation;
namespace est = helix::estimator;

struct EvaluateOptions {
  int runs = 50;
  std::uint64_t seed = 1;
  std::string sim_config;
  std::string estimator_config;
  std::string vehicle = std::string(HELIX_VEHICLE_DATA_DIR) + "/lynx.yaml";
  bool on_arrival = false;
  int trace_run = 0;
  bool json = false;
  std::string plot;
};

void print_table(const ev::EvaluationResult& r, const EvaluateOptions& o, double wall) {
  std::cout << "estimator evaluation: " << r.runs << " runs (" << r.runs_ok << " complete) of "
            << r.duration << " s, seeds " << o.seed << ".." << o.seed + r.runs - 1 << ", "
            << (r.delayed_fusion ? "delayed fusion (retrodiction)" : "fusion on arrival") << ", "
            << fixed(wall, 1) << " s wall\n\n";
  std::cout << "NEES (ensemble average over the runs, time-averaged; 95 % bounds for " << r.runs
            << " runs)\n";
  std::cout << "  block            dim    mean   bounds            inside  verdict\n";
  const auto row = [](const ev::ConsistencySeries& s) {
    std::cout << "  " << std::left << std::setw(16) << s.name << std::right << std::setw(4) << s.dim
              << std::setw(8) << fixed(s.mean, 2) << "   [" << std::setw(5)
              << fixed(s.bounds.lower, 2) << ", " << std::setw(5) << fixed(s.bounds.upper, 2)
              << "]  " << std::setw(5) << fixed(100.0 * s.fraction_inside, 0) << " %  "
              << (s.consistent() ? "consistent"
                                 : (s.mean < s.bounds.lower ? "pessimistic" : "optimistic"))
              << "\n";
  };
  for (const auto& s : r.nees) {
    row(s);
  }
  std::cout << "\nNIS (ensemble average per measurement instant, averaged over the instants)\n";
  std::cout << "  measurement      dim    mean   bounds            inside  verdict\n";
  for (const auto& s : r.nis) {
    if (s.samples > 0) {
      row(s);
    }
  }
  std::cout << "\nErrors against the truth (all runs, every 0.1 s after initialisation)\n";
  for (const auto& e : r.errors) {
    std::cout << "  " << std::left << std::setw(20) << e.name << std::right << " RMS "
              << std::setw(8) << fixed(e.rms, 3) << " " << std::setw(4) << e.unit << "   max "
              << std::setw(8) << fixed(e.max, 3) << " " << e.unit << "\n";
  }
  std::cout << "\nBiases at the end (mean over runs)      simulated    estimate       sigma  "
               "within 3 sigma  sigma(60 s)  observable\n";
  for (const auto& b : r.biases) {
    std::cout << "  " << std::left << std::setw(20) << b.name << std::right << std::setw(24)
              << std::setprecision(4) << std::scientific << b.truth << std::setw(12) << b.estimate
              << std::setw(12) << b.sigma << std::fixed << std::setw(12)
              << fixed(100.0 * b.within_3sigma, 0) + " %" << std::scientific << std::setw(13)
              << b.sigma_at_observability_time << std::defaultfloat << "  "
              << (b.observable ? "yes" : "no") << "\n";
  }
  if (r.outage.present) {
    const ev::OutageFigure& f = r.outage;
    std::cout << "\nGNSS outage " << f.start << " .. " << f.end << " s: horizontal error at "
              << "re-acquisition RMS " << fixed(f.horizontal_error_end_rms, 2) << " m (max "
              << fixed(f.horizontal_error_end_max, 2) << " m, filter sigma "
              << fixed(f.horizontal_sigma_end, 2) << " m), full NEES in the outage "
              << fixed(f.nees_mean, 2) << " (" << fixed(100.0 * f.nees_fraction_inside, 0)
              << " % inside), largest jump at re-acquisition " << fixed(f.max_jump_sigma, 2)
              << " sigma, DEGRADED during the outage: " << (f.degraded_during ? "yes" : "no")
              << "\n";
  }
  std::cout << "\nPer run (time averages)   NEES full  NEES core  horizontal RMS  attitude RMS  "
               "gated  resets  final status\n";
  for (const auto& run : r.per_run) {
    std::cout << "  seed " << std::left << std::setw(6) << run.seed << std::right << std::setw(16)
              << fixed(run.nees_full, 2) << std::setw(11) << fixed(run.nees_core, 2)
              << std::setw(13) << fixed(run.horizontal_rms, 3) << " m" << std::setw(10)
              << fixed(run.attitude_rms_deg, 3) << " deg" << std::setw(7) << run.gated
              << std::setw(8) << run.resets << "  " << est::to_string(run.final_status)
              << (run.ok() ? "" : "  (stopped: " + run.reason + ")") << "\n";
  }
  std::cout << "\nverdict: " << (r.consistent() ? "consistent" : "NOT consistent")
            << " (full and core NEES and every NIS inside their bounds)\n";
}

nlohmann::ordered_json series_json(const ev::ConsistencySeries& s) {
  return {{"name", s.name},          {"dim", s.dim},
          {"mean", s.mean},          {"lower", s.bounds.lower},
          {"upper", s.bounds.upper}, {"fraction_inside", s.fraction_inside},
          {"samples", s.samples},    {"consistent", s.consistent()}};
}

nlohmann::ordered_json result_json(const ev::EvaluationResult& r, const EvaluateOptions& o,
                                   double wall) {
  nlohmann::ordered_json j;
  j["runs"] = r.runs;
  j["runs_ok"] = r.runs_ok;
  j["seed"] = o.seed;
  j["duration"] = r.duration;
  j["delayed_fusion"] = r.delayed_fusion;
  j["wall_time"] = wall;
  j["consistent"] = r.consistent();
  for (const auto& s : r.nees) {
    nlohmann::ordered_json series = series_json(s);
    series["t"] = s.t;
    series["average"] = s.average;
    j["nees"].push_back(series);
  }
  for (const auto& s : r.nis) {
    j["nis"].push_back(series_json(s));
  }
  for (const auto& e : r.errors) {
    j["errors"].push_back({{"name", e.name}, {"unit", e.unit}, {"rms", e.rms}, {"max", e.max}});
  }
  for (const auto& b : r.biases) {
    j["biases"].push_back({{"name", b.name},
                           {"truth", b.truth},
                           {"estimate", b.estimate},
                           {"sigma", b.sigma},
                           {"sigma_at_observability_time", b.sigma_at_observability_time},
                           {"within_3sigma", b.within_3sigma},
                           {"observable", b.observable}});
  }
  if (r.outage.present) {
    const ev::OutageFigure& f = r.outage;
    j["outage"] = {{"start", f.start},
                   {"end", f.end},
                   {"horizontal_error_end_rms", f.horizontal_error_end_rms},
                   {"horizontal_error_end_max", f.horizontal_error_end_max},
                   {"horizontal_sigma_end", f.horizontal_sigma_end},
                   {"nees_mean", f.nees_mean},
                   {"nees_fraction_inside", f.nees_fraction_inside},
                   {"max_jump_sigma", f.max_jump_sigma},
                   {"degraded_during", f.degraded_during}};
  }
  for (const auto& run : r.per_run) {
    j["per_run"].push_back({{"seed", run.seed},
                            {"ok", run.ok()},
                            {"reason", run.reason},
                            {"nees_full", run.nees_full},
                            {"nees_core", run.nees_core},
                            {"horizontal_rms", run.horizontal_rms},
                            {"attitude_rms_deg", run.attitude_rms_deg},
                            {"gated", run.gated},
                            {"resets", run.resets},
                            {"final_status", est::to_string(run.final_status)}});
  }
  return j;
}

// The traced run's errors against +-3 sigma, one panel per state block axis (gnuplot, PNG).
void plot(const ev::EvaluationResult& r, const std::string& png) {
  if (r.trace.empty()) {
    throw CliError("--plot: no traced run (check --trace-run)");
  }
  const auto dir = std::filesystem::temp_directory_path() /
                   ("helix-estimator-plot-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string data = (dir / "trace.dat").string();
  {
    std::ofstream out(data);
    for (const ev::TraceSample& s : r.trace) {
      out << s.t;
      for (int i = 0; i < est::kStates; ++i) {
        out << ' ' << s.error(i) << ' ' << s.sigma(i);
      }
      out << '\n';
    }
  }
  struct Panel {
    int index;
    const char* title;
    double scale;
  };
  const double deg = 180.0 / M_PI;
  const Panel panels[] = {{0, "position north [m]", 1},
                          {1, "position east [m]", 1},
                          {2, "position down [m]", 1},
                          {3, "velocity north [m/s]", 1},
                          {4, "velocity east [m/s]", 1},
                          {5, "velocity down [m/s]", 1},
                          {6, "roll [deg]", deg},
                          {7, "pitch [deg]", deg},
                          {8, "yaw [deg]", deg},
                          {9, "gyro bias x [deg/h]", deg * 3600},
                          {10, "gyro bias y [deg/h]", deg * 3600},
                          {11, "gyro bias z [deg/h]", deg * 3600},
                          {12, "accel bias x [mg]", 1000 / 9.80665},
                          {13, "accel bias y [mg]", 1000 / 9.80665},
                          {14, "accel bias z [mg]", 1000 / 9.80665},
                          {15, "wind north [m/s]", 1},
                          {17, "baro bias [m]", 1},
                          {18, "heading bias [deg]", deg}};
  const std::string script = (dir / "plot.gp").string();
  {
    std::ofstream gp(script);
    gp << "set terminal pngcairo size 1500,1800 font ',9'\nset output '" << png << "'\n"
       << "set multiplot layout 6,3 title 'helix estimator: error (blue) and +-3 sigma (red), run "
          "0, "
       << (r.delayed_fusion ? "delayed fusion" : "fusion on arrival") << "'\n"
       << "set grid\nunset key\nset xlabel 't [s]'\n";
    for (const Panel& p : panels) {
      const int e = 2 + 2 * p.index;
      gp << "set title '" << p.title << "'\nplot '" << data << "' u 1:($" << e << "*" << p.scale
         << ") w l lc rgb '#1f77b4', '' u 1:(3*$" << e + 1 << "*" << p.scale
         << ") w l lc rgb '#d62728', '' u 1:(-3*$" << e + 1 << "*" << p.scale
         << ") w l lc rgb '#d62728'\n";
    }
    gp << "unset multiplot\n";
  }
  const std::string command = "gnuplot '" + script + "'";
  if (std::system(command.c_str()) != 0) {
    throw CliError("--plot: gnuplot failed (" + command + ")");
  }
  std::filesystem::remove_all(dir);
}

void run_evaluate(const EvaluateOptions& o) {
  if (o.runs < 1 || o.runs > 10000) {
    throw CliError("--runs must be in 1..10000");
  }
  ev::EvaluationOptions options;
  options.runs = o.runs;
  options.seed = o.seed;
  options.trace_run = o.trace_run;
  try {
    options.sim = o.sim_config.empty() ? sim::SimConfig{} : sim::load_sim_config(o.sim_config);
    if (!o.estimator_config.empty()) {
      options.estimator = est::load_estimator_config(o.estimator_config);
    }
  } catch (const std::exception& e) {
    throw CliError(e.what());
  }
  options.estimator.delayed_fusion = options.estimator.delayed_fusion && !o.on_arrival;
  vehicle::VehicleParams params;
  try {
    params = vehicle::load_vehicle_file(o.vehicle);
  } catch (const std::exception& e) {
    throw CliError(e.what());
  }
  const auto start = std::chrono::steady_clock::now();
  const ev::EvaluationResult r = ev::evaluate(params, options);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (o.json) {
    std::cout << result_json(r, o, wall).dump(2) << "\n";
  } else {
    print_table(r, o, wall);
  }
  if (!o.plot.empty()) {
    plot(r, o.plot);
    if (!o.json) {
      std::cout << "plot: " << o.plot << "\n";
    }
  }
}

}  // namespace

void add_estimator_command(CLI::App& app) {
  auto* estimator = app.add_subcommand("estimator", "The state estimator (EKF, section IV-B)");
  estimator->require_subcommand(1);
  auto o = std::make_shared<EvaluateOptions>();
  auto* evaluate = estimator->add_subcommand(
      "evaluate",
      "Monte-Carlo consistency and accuracy against the simulator's truth (in-process, no DDS)");
  evaluate->add_option("--runs", o->runs, "Monte-Carlo runs")->capture_default_str();
  evaluate->add_option("--seed", o->seed, "Seed of run 0 (run i: seed + i)")->capture_default_str();
  evaluate->add_option("--config", o->sim_config,
                       "Simulator YAML (sensors, noise, faults; default: the built-in defaults "
                       "= deploy/sim/default.yaml)");
  evaluate->add_option("--estimator-config", o->estimator_config,
                       "Estimator YAML (deploy/estimator/default.yaml documents it)");
  evaluate->add_option("--vehicle", o->vehicle, "Vehicle data file")->capture_default_str();
  evaluate->add_flag("--on-arrival", o->on_arrival,
                     "Fuse every measurement on arrival, ignoring its stamp (the comparison)");
  evaluate->add_option("--trace-run", o->trace_run, "Run whose errors are plotted")
      ->capture_default_str();
  evaluate->add_flag("--json", o->json, "Print the figures as JSON");
  evaluate->add_option("--plot", o->plot, "Write the traced run's errors and 3-sigma bounds (PNG)");
  evaluate->callback([o] { run_evaluate(*o); });
}

}  // namespace helix::cli
