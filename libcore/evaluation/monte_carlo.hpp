// The estimator's consistency and accuracy over Monte-Carlo runs (issue 11): each run flies the
// simulator (libcore, in-process, a different seed) over a Scenario with the TestPilot, feeds the
// sensor samples to a fresh Estimator and compares the estimate with the truth: NEES of the full
// error state and of each block against the chi^2 bounds for N runs, NIS per measurement, RMS
// and max errors, bias convergence and observability, and the GNSS-outage figures when the
// simulator's configuration has one. Pure computation (the caller times it).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "estimator/estimator.hpp"
#include "evaluation/chi_square.hpp"
#include "evaluation/scenario.hpp"
#include "sim/sim_config.hpp"
#include "vehicle/vehicle_params.hpp"

namespace helix::evaluation {

struct EvaluationOptions {
  int runs = 50;
  std::uint64_t seed = 1;  // run i uses simulator seed seed + i
  sim::SimConfig sim;
  estimator::EstimatorConfig estimator;
  Scenario scenario = manoeuvring_scenario();
  int record_every = 5;              // control steps between NEES samples (0.1 s at 50 Hz)
  int trace_run = 0;                 // run whose histories are kept (plots); -1: none
  double observability_time = 60.0;  // s: a bias is observable if sigma < |bias| / 2 by then
};

// Ensemble-average NEES (or NIS) of one block: at each sample time the average over the runs,
// against the 95 % bounds of that average; `mean` is the time average of the ensemble average.
struct ConsistencySeries {
  std::string name;
  int dim = 0;
  Bounds bounds;  // for the number of runs
  double mean = 0.0;
  double fraction_inside = 0.0;    // of the sample times, inside the bounds (95 % expected)
  int samples = 0;                 // sample times (NEES) or measurement instants (NIS)
  std::vector<double> t, average;  // NEES only: the ensemble average per time
  bool consistent() const { return bounds.contains(mean); }
};

struct ErrorFigure {
  std::string name;  // e.g. "position north", unit in `unit`
  std::string unit;
  double rms = 0.0;
  double max = 0.0;
};

struct BiasFigure {
  std::string name;       // e.g. "gyro_bias_body.x"
  double truth = 0.0;     // simulated value
  double estimate = 0.0;  // mean over runs at the end
  double sigma = 0.0;     // mean 1-sigma at the end
  double sigma_at_observability_time = 0.0;
  double within_3sigma = 0.0;  // fraction of the runs whose final error is within 3 sigma
  bool observable = false;     // sigma < |truth| / 2 at the observability time
};

struct OutageFigure {
  bool present = false;
  double start = 0.0, end = 0.0;          // s, of the GNSS outage (sim faults)
  double horizontal_error_end_rms = 0.0;  // m, at re-acquisition, over the runs
  double horizontal_error_end_max = 0.0;
  double horizontal_sigma_end = 0.0;  // m, mean filter 1-sigma there
  double nees_mean = 0.0;             // full NEES, ensemble average over the window
  double nees_fraction_inside = 0.0;
  double max_jump_sigma =
      0.0;  // max over runs and axes of |position jump| / prior sigma at re-acquisition
  bool degraded_during = false;  // every run reported DEGRADED during the outage
};

struct RunFigure {
  std::uint64_t seed = 0;
  std::string reason;             // why the run stopped early; empty when it completed
  double nees_full = 0.0;         // time average
  double nees_core = 0.0;         // 15 states
  double horizontal_rms = 0.0;    // m
  double attitude_rms_deg = 0.0;  // all three axes
  std::uint64_t gated = 0;        // measurements rejected by a gate
  std::uint64_t resets = 0;
  estimator::Status final_status = estimator::Status::kInitialising;
  bool ok() const { return reason.empty(); }
};

// One time sample of the traced run: error and 1-sigma of every state (attitude as Euler angles).
struct TraceSample {
  double t = 0.0;
  estimator::StateVector error = estimator::StateVector::Zero();
  estimator::StateVector sigma = estimator::StateVector::Zero();
  estimator::Status status = estimator::Status::kInitialising;
};

struct EvaluationResult {
  int runs = 0;
  int runs_ok = 0;
  double duration = 0.0;  // s of flight per run
  bool delayed_fusion = true;
  std::vector<ConsistencySeries> nees;  // full (22), core (15), then each block
  std::vector<ConsistencySeries> nis;   // per measurement
  std::vector<ErrorFigure> errors;
  std::vector<BiasFigure> biases;
  OutageFigure outage;
  std::vector<RunFigure> per_run;
  std::vector<TraceSample> trace;
  bool consistent() const;  // full and core NEES and every NIS mean inside the bounds
};

// Runs the Monte Carlo. Throws std::runtime_error if the scenario cannot be trimmed.
EvaluationResult evaluate(const vehicle::VehicleParams& params, const EvaluationOptions& options);

}  // namespace helix::evaluation
