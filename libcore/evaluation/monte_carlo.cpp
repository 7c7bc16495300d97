#include "evaluation/monte_carlo.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <memory>

#include "evaluation/sim_feed.hpp"
#include "evaluation/test_pilot.hpp"
#include "sim/simulator.hpp"

namespace helix::evaluation {

namespace {

namespace est = helix::estimator;

constexpr double kDeg = 180.0 / M_PI;
constexpr int kFull = 0, kCore = 1, kFirstBlock = 2;
constexpr int kSeries = kFirstBlock + static_cast<int>(est::kBlocks.size());
constexpr int kCoreStates = 15;

double nees_of(const est::StateVector& e, const est::Covariance& p, int offset, int size) {
  const Eigen::MatrixXd block = p.block(offset, offset, size, size);
  const Eigen::VectorXd x = e.segment(offset, size);
  return x.dot(block.ldlt().solve(x));
}

// Error of the estimate with the attitude rows as Euler 3-2-1 angles (phi, theta, psi), and the
// matching 1-sigma bounds (for tables and plots; NEES uses the rotation-vector error).
void euler_rows(const est::NominalState& truth, const est::Estimate& e, const est::Covariance& p,
                est::StateVector* error, est::StateVector* sigma) {
  const kinematics::Euler321<double> t = kinematics::euler321_from_dcm(truth.alpha());
  const kinematics::Euler321<double> x = e.attitude_euler;
  (*error)(est::kAttitude + 0) = kinematics::wrap_angle(t.phi - x.phi);
  (*error)(est::kAttitude + 1) = t.theta - x.theta;
  (*error)(est::kAttitude + 2) = kinematics::wrap_angle(t.psi - x.psi);
  const est::Covariance pe = est::euler_covariance(p, e.state.attitude);
  *sigma = pe.diagonal().cwiseMax(0.0).cwiseSqrt();
}

struct Innovations {
  std::uint64_t seen = 0;
  std::vector<std::pair<double, est::Innovation>> records;
};

struct RunData {
  RunFigure figure;
  std::vector<double> t;
  std::vector<std::array<double, kSeries>> nees;
  std::vector<est::StateVector> error, sigma;  // Euler attitude rows
  std::vector<est::Status> status;
  std::array<Innovations, est::kMeasurements> innovations;
  est::StateVector final_error = est::StateVector::Zero();
  est::StateVector final_sigma = est::StateVector::Zero();
  est::StateVector sigma_at_observability = est::StateVector::Zero();
  est::NominalState final_truth;
  bool outage_seen = false;
  double outage_error_h = 0.0, outage_sigma_h = 0.0, outage_jump_sigma = 0.0;
  bool outage_degraded = false;
};

std::uint64_t tested(const est::MeasurementCounters& c) { return c.fused + c.gated + c.resets; }

RunData fly(const vehicle::VehicleParams& params, const EvaluationOptions& o,
            const TestPilot& pilot, int run) {
  RunData d;
  sim::SimConfig config = o.sim;
  config.seed = o.seed + static_cast<std::uint64_t>(run);
  d.figure.seed = config.seed;
  auto simulator = std::make_unique<sim::Simulator>(params, config);
  est::Estimator estimator(o.estimator);
  SimFeed feed(config.sensors, o.estimator);
  const sim::StepOutput* out =
      &simulator->reset(pilot.initial_state(), pilot.initial_trim().controls);
  feed.feed(out->sensors, estimator);
  estimator.check(out->time);
  const double dt = simulator->step_period();
  const auto steps = static_cast<std::uint64_t>(std::llround(o.scenario.duration() / dt));
  const sim::SensorFaults& faults = config.sensors.faults;
  const double outage_end = faults.gnss_outage_start + faults.gnss_outage_duration;
  est::Estimate previous = estimator.estimate();
  est::Covariance previous_p = estimator.covariance();
  est::NominalState previous_truth = truth_state(out->truth, simulator->sensor_errors());
  double rms_h = 0.0, rms_att = 0.0;
  int n_rms = 0;
  bool observed = false;
  for (std::uint64_t k = 0; k < steps; ++k) {
    out = &simulator->step(pilot.command(out->time, out->truth));
    if (!out->ok()) {
      d.figure.reason = out->reason;
      break;
    }
    feed.feed(out->sensors, estimator);
    estimator.check(out->time);
    for (int m = 0; m < est::kMeasurements; ++m) {
      const est::MeasurementCounters& c = estimator.counters(static_cast<est::Measurement>(m));
      if (tested(c) > d.innovations[static_cast<std::size_t>(m)].seen) {
        d.innovations[static_cast<std::size_t>(m)].seen = tested(c);
        d.innovations[static_cast<std::size_t>(m)].records.emplace_back(c.last.stamp, c.last);
      }
    }
    const est::Estimate& e = estimator.estimate();
    const est::Covariance& p = estimator.covariance();
    const est::NominalState truth = truth_state(out->truth, simulator->sensor_errors());
    // GNSS outage: the error when the first fix after it is fused, and the jump that fusion made.
    if (faults.gnss_outage_duration > 0.0 && estimator.initialised()) {
      const double t = out->time;
      if (t >= faults.gnss_outage_start && t < outage_end && e.status == est::Status::kDegraded) {
        d.outage_degraded = true;
      }
      const est::MeasurementCounters& c = estimator.counters(est::Measurement::kGnssPosition);
      if (!d.outage_seen && t > outage_end && c.last.stamp >= outage_end && c.last.accepted) {
        d.outage_seen = true;
        const est::StateVector before = est::difference(previous_truth, previous.state);
        d.outage_error_h = std::hypot(before(0), before(1));
        d.outage_sigma_h = std::sqrt(0.5 * (previous_p(0, 0) + previous_p(1, 1)));
        const est::Vec3 predicted = previous.state.r_ned + previous.state.v_ned * dt;
        for (int i = 0; i < 3; ++i) {
          const double jump = std::abs(e.state.r_ned[i] - predicted[i]);
          d.outage_jump_sigma = std::max(d.outage_jump_sigma, jump / std::sqrt(previous_p(i, i)));
        }
      }
    }
    previous = e;
    previous_p = p;
    previous_truth = truth;
    if (!estimator.initialised() || k % static_cast<std::uint64_t>(o.record_every) != 0) {
      continue;
    }
    const est::StateVector error = est::difference(truth, e.state);
    std::array<double, kSeries> nees{};
    nees[kFull] = nees_of(error, p, 0, est::kStates);
    nees[kCore] = nees_of(error, p, 0, kCoreStates);
    for (std::size_t b = 0; b < est::kBlocks.size(); ++b) {
      nees[kFirstBlock + b] = nees_of(error, p, est::kBlocks[b].offset, est::kBlocks[b].size);
    }
    est::StateVector euler_error = error, sigma;
    euler_rows(truth, e, p, &euler_error, &sigma);
    d.t.push_back(out->time);
    d.nees.push_back(nees);
    d.error.push_back(euler_error);
    d.sigma.push_back(sigma);
    d.status.push_back(e.status);
    d.figure.nees_full += nees[kFull];
    d.figure.nees_core += nees[kCore];
    rms_h += error(0) * error(0) + error(1) * error(1);
    rms_att += euler_error.segment<3>(est::kAttitude).squaredNorm() / 3.0;
    ++n_rms;
    if (!observed && out->time >= o.observability_time) {
      d.sigma_at_observability = p.diagonal().cwiseMax(0.0).cwiseSqrt();
      observed = true;
    }
    d.final_error = error;
    d.final_sigma = p.diagonal().cwiseMax(0.0).cwiseSqrt();
    d.final_truth = truth;
  }
  if (n_rms > 0) {
    d.figure.nees_full /= n_rms;
    d.figure.nees_core /= n_rms;
    d.figure.horizontal_rms = std::sqrt(rms_h / n_rms);
    d.figure.attitude_rms_deg = std::sqrt(rms_att / n_rms) * kDeg;
  }
  for (int m = 0; m < est::kMeasurements; ++m) {
    const est::MeasurementCounters& c = estimator.counters(static_cast<est::Measurement>(m));
    d.figure.gated += c.gated;
    d.figure.resets += c.resets;
  }
  d.figure.final_status = estimator.status().status;
  return d;
}

const char* series_name(int s) {
  if (s == kFull) {
    return "full";
  }
  if (s == kCore) {
    return "core15";
  }
  return est::kBlocks[static_cast<std::size_t>(s - kFirstBlock)].name;
}

int series_dim(int s) {
  if (s == kFull) {
    return est::kStates;
  }
  if (s == kCore) {
    return kCoreStates;
  }
  return est::kBlocks[static_cast<std::size_t>(s - kFirstBlock)].size;
}

}  // namespace

bool EvaluationResult::consistent() const {
  if (nees.size() < 2) {
    return false;
  }
  if (!nees[0].consistent() || !nees[1].consistent()) {
    return false;
  }
  for (const ConsistencySeries& s : nis) {
    if (s.samples > 0 && !s.consistent()) {
      return false;
    }
  }
  return true;
}

EvaluationResult evaluate(const vehicle::VehicleParams& params, const EvaluationOptions& o) {
  sim::validate(o.sim, "evaluation sim config");
  estimator::validate(o.estimator, "evaluation estimator config");
  const TestPilot pilot(params, o.scenario, 1.0 / o.sim.control_rate_hz, o.sim.environment);
  std::vector<RunData> runs;
  runs.reserve(static_cast<std::size_t>(o.runs));
  for (int i = 0; i < o.runs; ++i) {
    runs.push_back(fly(params, o, pilot, i));
  }

  EvaluationResult r;
  r.runs = o.runs;
  r.duration = o.scenario.duration();
  r.delayed_fusion = o.estimator.delayed_fusion;
  for (const RunData& d : runs) {
    r.runs_ok += d.figure.ok();
    r.per_run.push_back(d.figure);
  }
  // NEES: ensemble average at each sample time over the runs that reached it.
  std::size_t samples = 0;
  for (const RunData& d : runs) {
    samples = std::max(samples, d.t.size());
  }
  for (int s = 0; s < kSeries; ++s) {
    ConsistencySeries c;
    c.name = series_name(s);
    c.dim = series_dim(s);
    c.bounds = average_chi_square_bounds(c.dim, o.runs);
    int inside = 0;
    for (std::size_t i = 0; i < samples; ++i) {
      double sum = 0.0;
      int n = 0;
      double t = 0.0;
      for (const RunData& d : runs) {
        if (i < d.nees.size()) {
          sum += d.nees[i][static_cast<std::size_t>(s)];
          t = d.t[i];
          ++n;
        }
      }
      const double average = sum / n;
      c.t.push_back(t);
      c.average.push_back(average);
      c.mean += average;
      inside += average_chi_square_bounds(c.dim, n).contains(average);
    }
    c.samples = static_cast<int>(samples);
    if (samples > 0) {
      c.mean /= static_cast<double>(samples);
      c.fraction_inside = static_cast<double>(inside) / static_cast<double>(samples);
    }
    r.nees.push_back(std::move(c));
  }
  // NIS per measurement: ensemble average per measurement instant.
  for (int m = 0; m < est::kMeasurements; ++m) {
    std::map<long long, std::pair<double, int>> by_stamp;
    int dim = 0;
    for (const RunData& d : runs) {
      for (const auto& [stamp, rec] : d.innovations[static_cast<std::size_t>(m)].records) {
        auto& acc = by_stamp[std::llround(stamp * 1e6)];
        acc.first += rec.nis;
        ++acc.second;
        dim = std::max(dim, rec.size);
      }
    }
    ConsistencySeries c;
    c.name = est::to_string(static_cast<est::Measurement>(m));
    c.dim = dim;
    c.bounds = dim > 0 ? average_chi_square_bounds(dim, o.runs) : Bounds{};
    int inside = 0;
    for (const auto& [key, acc] : by_stamp) {
      const double average = acc.first / acc.second;
      c.mean += average;
      inside += average_chi_square_bounds(dim, acc.second).contains(average);
    }
    c.samples = static_cast<int>(by_stamp.size());
    if (c.samples > 0) {
      c.mean /= c.samples;
      c.fraction_inside = static_cast<double>(inside) / c.samples;
    }
    r.nis.push_back(std::move(c));
  }
  // RMS and max errors over every run and sample.
  struct Axis {
    const char* name;
    const char* unit;
    int index;
    double scale;
  };
  const std::array<Axis, 9> axes{{{"position north", "m", 0, 1.0},
                                  {"position east", "m", 1, 1.0},
                                  {"position down", "m", 2, 1.0},
                                  {"velocity north", "m/s", 3, 1.0},
                                  {"velocity east", "m/s", 4, 1.0},
                                  {"velocity down", "m/s", 5, 1.0},
                                  {"roll", "deg", 6, kDeg},
                                  {"pitch", "deg", 7, kDeg},
                                  {"yaw", "deg", 8, kDeg}}};
  ErrorFigure horizontal{"position horizontal", "m", 0.0, 0.0};
  std::size_t count = 0;
  std::array<ErrorFigure, 9> figures;
  for (std::size_t a = 0; a < axes.size(); ++a) {
    figures[a] = {axes[a].name, axes[a].unit, 0.0, 0.0};
  }
  for (const RunData& d : runs) {
    for (const est::StateVector& e : d.error) {
      for (std::size_t a = 0; a < axes.size(); ++a) {
        const double v = e(axes[a].index) * axes[a].scale;
        figures[a].rms += v * v;
        figures[a].max = std::max(figures[a].max, std::abs(v));
      }
      const double h_sq = e(0) * e(0) + e(1) * e(1);
      horizontal.rms += h_sq;
      horizontal.max = std::max(horizontal.max, std::sqrt(h_sq));
      ++count;
    }
  }
  if (count > 0) {
    for (ErrorFigure& f : figures) {
      f.rms = std::sqrt(f.rms / static_cast<double>(count));
    }
    horizontal.rms = std::sqrt(horizontal.rms / static_cast<double>(count));
  }
  r.errors.push_back(horizontal);
  r.errors.insert(r.errors.end(), figures.begin(), figures.end());
  // Biases: at the end of each run, and their sigma at the observability time.
  const std::array<std::pair<const char*, int>, 9> biases{
      {{"gyro_bias_body.x", est::kGyroBias},
       {"gyro_bias_body.y", est::kGyroBias + 1},
       {"gyro_bias_body.z", est::kGyroBias + 2},
       {"accel_bias_body.x", est::kAccelBias},
       {"accel_bias_body.y", est::kAccelBias + 1},
       {"accel_bias_body.z", est::kAccelBias + 2},
       {"baro_altitude_bias", est::kBaroBias},
       {"heading_bias", est::kHeadingBias},
       {"wind_ned.x", est::kWind}}};
  for (const auto& [name, index] : biases) {
    if (index == est::kWind) {
      continue;
    }
    BiasFigure f;
    f.name = name;
    int n = 0, within = 0;
    for (const RunData& d : runs) {
      if (d.t.empty()) {
        continue;
      }
      est::StateVector truth_vector = est::StateVector::Zero();
      truth_vector.segment<3>(est::kGyroBias) = d.final_truth.gyro_bias_body;
      truth_vector.segment<3>(est::kAccelBias) = d.final_truth.accel_bias_body;
      truth_vector(est::kBaroBias) = d.final_truth.baro_bias;
      truth_vector(est::kHeadingBias) = d.final_truth.heading_bias;
      f.truth = truth_vector(index);
      f.estimate += truth_vector(index) - d.final_error(index);
      f.sigma += d.final_sigma(index);
      f.sigma_at_observability_time += d.sigma_at_observability(index);
      within += std::abs(d.final_error(index)) <= 3.0 * d.final_sigma(index);
      ++n;
    }
    if (n > 0) {
      f.estimate /= n;
      f.sigma /= n;
      f.sigma_at_observability_time /= n;
      f.within_3sigma = static_cast<double>(within) / n;
    }
    f.observable = f.sigma_at_observability_time < 0.5 * std::abs(f.truth);
    r.biases.push_back(f);
  }
  // GNSS outage.
  const sim::SensorFaults& faults = o.sim.sensors.faults;
  if (faults.gnss_outage_duration > 0.0) {
    OutageFigure& f = r.outage;
    f.present = true;
    f.start = faults.gnss_outage_start;
    f.end = faults.gnss_outage_start + faults.gnss_outage_duration;
    f.degraded_during = true;
    int n = 0;
    for (const RunData& d : runs) {
      f.degraded_during = f.degraded_during && d.outage_degraded;
      if (!d.outage_seen) {
        continue;
      }
      f.horizontal_error_end_rms += d.outage_error_h * d.outage_error_h;
      f.horizontal_error_end_max = std::max(f.horizontal_error_end_max, d.outage_error_h);
      f.horizontal_sigma_end += d.outage_sigma_h;
      f.max_jump_sigma = std::max(f.max_jump_sigma, d.outage_jump_sigma);
      ++n;
    }
    if (n > 0) {
      f.horizontal_error_end_rms = std::sqrt(f.horizontal_error_end_rms / n);
      f.horizontal_sigma_end /= n;
    }
    const ConsistencySeries& full = r.nees[kFull];
    int in_window = 0, inside = 0;
    for (std::size_t i = 0; i < full.t.size(); ++i) {
      if (full.t[i] < f.start || full.t[i] >= f.end) {
        continue;
      }
      f.nees_mean += full.average[i];
      inside += full.bounds.contains(full.average[i]);
      ++in_window;
    }
    if (in_window > 0) {
      f.nees_mean /= in_window;
      f.nees_fraction_inside = static_cast<double>(inside) / in_window;
    }
  }
  // The traced run.
  if (o.trace_run >= 0 && o.trace_run < o.runs) {
    const RunData& d = runs[static_cast<std::size_t>(o.trace_run)];
    for (std::size_t i = 0; i < d.t.size(); ++i) {
      r.trace.push_back(TraceSample{d.t[i], d.error[i], d.sigma[i], d.status[i]});
    }
  }
  return r;
}

}  // namespace helix::evaluation
