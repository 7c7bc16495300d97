#include "estimator/estimator.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>

#include "estimator/alignment.hpp"
#include "estimator/measurement_models.hpp"
#include "estimator/strapdown.hpp"

namespace helix::estimator {

namespace {

constexpr double kStandardGravity = 9.80665;  // load factor normalisation (idl/common.idl)

double sq(double v) { return v * v; }

// A reported 1-sigma if usable (positive), floored; otherwise the configured value.
double pick_sd(double reported, double floor, double configured) {
  return reported > 0.0 ? std::max(reported, floor) : configured;
}

void vformat(Reason& reason, const char* format, va_list args) {
  std::vsnprintf(reason.data(), reason.size(), format, args);
}

bool finite(const Vec3& v) { return v.allFinite(); }

// Ring of the last N samples; `n` counts up to 2N - 1 and stays in [N, 2N) once full.
template <class T, std::size_t N>
void remember(std::array<T, N>& ring, int& n, const T& value) {
  ring[static_cast<std::size_t>(n) % N] = value;
  if (++n >= static_cast<int>(2 * N)) {
    n -= static_cast<int>(N);
  }
}

}  // namespace

const char* to_string(Status status) {
  switch (status) {
    case Status::kInitialising:
      return "INITIALISING";
    case Status::kOk:
      return "OK";
    case Status::kDegraded:
      return "DEGRADED";
    case Status::kFailed:
      return "FAILED";
  }
  return "?";
}

const char* to_string(Stream stream) {
  switch (stream) {
    case Stream::kImu:
      return "imu";
    case Stream::kGnss:
      return "gnss";
    case Stream::kHeading:
      return "heading";
    case Stream::kAirData:
      return "air_data";
  }
  return "?";
}

const char* to_string(Measurement m) {
  switch (m) {
    case Measurement::kGnssPosition:
      return "gnss_position";
    case Measurement::kGnssVelocity:
      return "gnss_velocity";
    case Measurement::kHeading:
      return "heading";
    case Measurement::kAirspeed:
      return "airspeed";
    case Measurement::kBaroAltitude:
      return "baro_altitude";
  }
  return "?";
}

const char* to_string(Rejection r) {
  switch (r) {
    case Rejection::kNone:
      return "none";
    case Rejection::kOtherVehicle:
      return "other_vehicle";
    case Rejection::kSchemaVersion:
      return "schema_version";
    case Rejection::kNonFinite:
      return "non_finite";
    case Rejection::kOutOfRange:
      return "out_of_range";
    case Rejection::kTimeBackwards:
      return "time_backwards";
    case Rejection::kDuplicate:
      return "duplicate";
    case Rejection::kTooLate:
      return "too_late";
    case Rejection::kNoImu:
      return "no_imu";
    case Rejection::kBufferFull:
      return "buffer_full";
    case Rejection::kNotUsable:
      return "not_usable";
    case Rejection::kNotInitialised:
      return "not_initialised";
    case Rejection::kFrozen:
      return "frozen";
    case Rejection::kInnovation:
      return "innovation";
  }
  return "?";
}

std::uint64_t StreamCounters::rejected_total() const {
  std::uint64_t total = 0;
  for (std::uint64_t r : rejected) {
    total += r;
  }
  return total;
}

Covariance euler_covariance(const Covariance& p, const Quaternion& attitude) {
  const Mat3 alpha = attitude.toRotationMatrix();
  const kinematics::Euler321<double> e = kinematics::euler321_from_dcm(alpha);
  // (psi, theta, phi)' = M omega_body and dtheta_body = alpha^T dtheta (NED-axes error).
  const Mat3 m = kinematics::euler321_rates_from_body_rates(e.theta, e.phi) * alpha.transpose();
  Mat3 j;
  j.row(0) = m.row(2);  // phi
  j.row(1) = m.row(1);  // theta
  j.row(2) = m.row(0);  // psi
  Covariance out = p;
  out.middleRows<3>(kAttitude) = j * p.middleRows<3>(kAttitude);
  out.middleCols<3>(kAttitude) = out.middleCols<3>(kAttitude) * j.transpose();
  return out;
}

Estimator::Estimator(const EstimatorConfig& config)
    : config_((validate(config), config)),
      imu_period_(1.0 / config.imu.rate_hz),
      gravity_ned_(0.0, 0.0, config.gravity),
      slots_(static_cast<std::size_t>(std::ceil(config.delay_max * config.imu.rate_hz * 1.5)) + 2) {
  reset();
}

void Estimator::reset() {
  oldest_ = 0;
  count_ = 0;
  n_pending_ = 0;
  n_headings_ = 0;
  n_altitudes_ = 0;
  initialised_ = false;
  x_ = NominalState{};
  p_.setZero();
  estimate_ = Estimate{};
  result_ = UpdateResult{};
  clocks_.fill(StreamClock{});
  streams_.fill(StreamCounters{});
  measurements_.fill(MeasurementCounters{});
  last_fused_.fill(0.0);
  rejecting_since_.fill(-1.0);
  velocity_resets_in_a_row_ = 0;
  imu_repeats_ = 0;
  imu_frozen_ = false;
  imu_stale_ = false;
  diverged_ = false;
  fault_[0] = '\0';
  imu_fault_[0] = '\0';
  newest_sim_step_ = 0;
  latest_time_ = 0.0;
  evaluate_status(0.0);
}

// ---------------------------------------------------------------- results and input checks

const UpdateResult& Estimator::reject(Stream stream, Rejection why, const char* format, ...) {
  ++streams_[index(stream)].rejected[static_cast<int>(why)];
  result_.rejection = why;
  va_list args;
  va_start(args, format);
  vformat(result_.reason, format, args);
  va_end(args);
  return result_;
}

const UpdateResult& Estimator::accept(Stream stream, std::uint64_t sim_step) {
  ++streams_[index(stream)].accepted;
  newest_sim_step_ = std::max(newest_sim_step_, sim_step);
  result_.rejection = Rejection::kNone;
  result_.reason[0] = '\0';
  return result_;
}

bool Estimator::check_header(Stream stream, const SampleHeader& h) {
  const char* name = to_string(stream);
  if (h.vehicle_id.back() != '\0' ||
      std::strncmp(h.vehicle_id.data(), config_.vehicle_id.c_str(), h.vehicle_id.size()) != 0) {
    reject(stream, Rejection::kOtherVehicle,
           "%s sample of vehicle '%.64s', this estimator is for '%s'", name, h.vehicle_id.data(),
           config_.vehicle_id.c_str());
    return false;
  }
  if (h.schema_version != config_.schema_version) {
    reject(stream, Rejection::kSchemaVersion, "%s sample of schema version %u, expected %u", name,
           h.schema_version, config_.schema_version);
    return false;
  }
  if (!std::isfinite(h.stamp)) {
    reject(stream, Rejection::kNonFinite, "%s sample with a non-finite stamp", name);
    return false;
  }
  StreamClock& clock = clocks_[index(stream)];
  if (clock.any) {
    if (h.sequence_number == clock.sequence) {
      reject(stream, Rejection::kDuplicate, "%s sequence number %llu repeated", name,
             static_cast<unsigned long long>(h.sequence_number));
      return false;
    }
    if (h.stamp < clock.stamp) {
      reject(stream, Rejection::kTimeBackwards, "%s stamp %.6f s is before the last one, %.6f s",
             name, h.stamp, clock.stamp);
      return false;
    }
    if (h.stamp == clock.stamp) {
      reject(stream, Rejection::kDuplicate, "%s stamp %.6f s repeated", name, h.stamp);
      return false;
    }
  }
  return true;
}

// Called once the sample passed every check: advances the stream's clock, counts drops.
void Estimator::advance_clock(Stream stream, const SampleHeader& h) {
  StreamClock& clock = clocks_[index(stream)];
  if (clock.any && h.sequence_number > clock.sequence + 1) {
    streams_[index(stream)].lost += h.sequence_number - clock.sequence - 1;
  }
  clock = StreamClock{true, h.stamp, h.sequence_number};
}

// ---------------------------------------------------------------- the horizon buffer

int Estimator::find_slot(double stamp) {
  int best = -1;
  double best_gap = imu_period_ + 1e-6;  // the nearest IMU instant, also across a dropped sample
  for (int i = count_ - 1; i >= 0; --i) {
    const double gap = std::abs(slot(i).time - stamp);
    if (gap <= best_gap) {
      best = i;
      best_gap = gap;
    }
    if (slot(i).time < stamp - imu_period_) {
      break;
    }
  }
  return best;
}

void Estimator::push_slot(const ImuSample& s) {
  const std::size_t capacity = slots_.size();  // >= 2 (constructor)
  if (capacity > 0 && static_cast<std::size_t>(count_) == capacity) {
    oldest_ = (oldest_ + 1) % static_cast<int>(capacity);
    --count_;
  }
  Slot* previous = count_ > 0 ? &newest() : nullptr;
  ++count_;
  Slot& next = newest();
  next.time = s.header.stamp;
  next.sim_step = s.header.sim_step;
  next.omega_raw = s.omega_body;
  next.f_raw = s.specific_force_body;
  next.n_measurements = 0;
  next.has_state = false;
  if (initialised_ && previous != nullptr && previous->has_state) {
    predict(*previous, next, x_, p_);
    next.x = x_;
    next.p = p_;
    next.has_state = true;
  }
}

void Estimator::predict(const Slot& from, Slot& to, NominalState& x, Covariance& p) {
  const double dt = to.time - from.time;
  const ImuInterval u = interval(from.omega_raw, from.f_raw, to.omega_raw, to.f_raw, dt, x);
  const double tau = config_.wind.correlation_time;
  const double decay = tau > 0.0 ? std::exp(-dt / tau) : 1.0;
  const Mat3 alpha = x.alpha();  // at the start of the interval, for Q
  propagate_covariance(p, predict_nominal(x, u, gravity_ned_, decay));
  // Process noise: white IMU noise as densities (sd^2 / rate), the quadrature error of the
  // point-sampled specific force (half the change between the samples: the force jumps with ZOH
  // commands and gusts; the body rate is a continuous state), bias and receiver random walks,
  // the Gauss-Markov wind.
  const ImuModel& imu = config_.imu;
  const double c = 0.5 * imu.sample_change_factor;
  const Vec3 accel_q = imu.specific_force_sd.cwiseAbs2() / imu.rate_hz * dt +
                       (c * dt * (to.f_raw - from.f_raw)).cwiseAbs2();
  const Vec3 gyro_q = imu.angular_rate_sd.cwiseAbs2() / imu.rate_hz * dt;
  p.block<3, 3>(kVelocity, kVelocity) += alpha * accel_q.asDiagonal() * alpha.transpose();
  p.block<3, 3>(kAttitude, kAttitude) += alpha * gyro_q.asDiagonal() * alpha.transpose();
  for (int i = 0; i < 3; ++i) {
    p(kGyroBias + i, kGyroBias + i) += sq(imu.gyro_bias_walk[i]) * dt;
    p(kAccelBias + i, kAccelBias + i) += sq(imu.accel_bias_walk[i]) * dt;
    p(kGnssBias + i, kGnssBias + i) += sq(config_.gnss.position_walk[i]) * dt;
  }
  const double wind_q =
      tau > 0.0 ? sq(config_.wind.sd) * (1.0 - decay * decay) : sq(config_.wind.sd) * dt;
  p(kWind, kWind) += wind_q;
  p(kWind + 1, kWind + 1) += wind_q;
  p(kBaroBias, kBaroBias) += sq(config_.air_data.baro_bias_walk) * dt;
  p(kHeadingBias, kHeadingBias) += sq(config_.heading.bias_walk) * dt;
  for (int i = 0; i < kStates; ++i) {  // the row and column passes round differently
    for (int j = i + 1; j < kStates; ++j) {
      p(i, j) = p(j, i) = 0.5 * (p(i, j) + p(j, i));
    }
  }
}

// ---------------------------------------------------------------- fusion

namespace {

// The predicted measurement and its Jacobian rows for the kind.
struct Model {
  Vec3 z_hat = Vec3::Zero();
  Jacobian3 h = Jacobian3::Zero();
};

Model model_of(Measurement kind, const NominalState& x, const Vec3& omega_corrected,
               const EstimatorConfig& c) {
  Model m;
  switch (kind) {
    case Measurement::kGnssPosition:
      m.z_hat = gnss_position(x, c.gnss.antenna_body);
      m.h = gnss_position_jacobian(x, c.gnss.antenna_body);
      break;
    case Measurement::kGnssVelocity:
      m.z_hat = gnss_velocity(x, omega_corrected, c.gnss.antenna_body);
      m.h = gnss_velocity_jacobian(x, omega_corrected, c.gnss.antenna_body);
      break;
    case Measurement::kHeading:
      m.z_hat.x() = heading(x);
      m.h.row(0) = heading_jacobian(x);
      break;
    case Measurement::kAirspeed:
      m.z_hat.x() = airspeed(x);
      m.h.row(0) = airspeed_jacobian(x);
      break;
    case Measurement::kBaroAltitude:
      m.z_hat.x() = baro_altitude(x);
      m.h.row(0) = baro_altitude_jacobian();
      break;
  }
  return m;
}

double gate_of(Measurement kind, const EstimatorConfig& c) {
  switch (kind) {
    case Measurement::kGnssPosition:
      return c.gnss.position_gate;
    case Measurement::kGnssVelocity:
      return c.gnss.velocity_gate;
    case Measurement::kHeading:
      return c.heading.gate;
    case Measurement::kAirspeed:
      return c.air_data.airspeed_gate;
    case Measurement::kBaroAltitude:
      return c.air_data.baro_gate;
  }
  return 0.0;
}

double innovation_of(Measurement kind, double z, double z_hat) {
  return kind == Measurement::kHeading ? kinematics::wrap_angle(z - z_hat) : z - z_hat;
}

}  // namespace

bool Estimator::fuse_group(Stored& m, const Slot& at, NominalState& x, Covariance& p, bool first) {
  const int k = index(m.kind);
  if (first) {
    const Model prior = model_of(m.kind, x, at.omega_raw - x.gyro_bias_body, config_);
    Innovation& record = measurements_[k].last;
    record = Innovation{};
    record.valid = true;
    record.stamp = m.stamp;
    // Active axes: the innovation vector, S = H P H^T + R, NIS and per-axis test ratios.
    int n = 0;
    std::array<int, 3> axes{};
    for (int i = 0; i < m.size; ++i) {
      if (m.axis[static_cast<std::size_t>(i)]) {
        axes[static_cast<std::size_t>(n++)] = i;
      }
    }
    Eigen::Matrix3d s = Eigen::Matrix3d::Identity();
    Eigen::Vector3d nu = Eigen::Vector3d::Zero();
    const double gate = gate_of(m.kind, config_);
    for (int a = 0; a < n; ++a) {
      const int i = axes[static_cast<std::size_t>(a)];
      nu[a] = innovation_of(m.kind, m.z[i], prior.z_hat[i]);
      for (int b = 0; b < n; ++b) {
        const int j = axes[static_cast<std::size_t>(b)];
        s(a, b) = prior.h.row(i) * p * prior.h.row(j).transpose();
      }
      s(a, a) += sq(m.sd[i]);
      record.innovation[static_cast<std::size_t>(a)] = nu[a];
      record.variance[static_cast<std::size_t>(a)] = s(a, a);
      record.test_ratio = std::max(record.test_ratio, sq(nu[a]) / (sq(gate) * s(a, a)));
    }
    record.size = n;
    record.nis = nu.head(n).dot(s.topLeftCorner(n, n).ldlt().solve(nu.head(n)));
    record.accepted = record.test_ratio <= 1.0 && std::isfinite(record.test_ratio);
    const bool gnss = m.kind == Measurement::kGnssPosition || m.kind == Measurement::kGnssVelocity;
    if (!record.accepted) {
      if (gnss) {
        if (rejecting_since_[static_cast<std::size_t>(k)] < 0.0) {
          rejecting_since_[static_cast<std::size_t>(k)] = m.stamp;
        }
        if (m.stamp - rejecting_since_[static_cast<std::size_t>(k)] >= config_.gnss.reset_after) {
          m.decision = Decision::kReset;
          record.reset = true;
          ++measurements_[static_cast<std::size_t>(k)].resets;
          rejecting_since_[static_cast<std::size_t>(k)] = -1.0;
          if (m.kind == Measurement::kGnssVelocity && ++velocity_resets_in_a_row_ >= 2) {
            diverged_ = true;
          }
          last_fused_[static_cast<std::size_t>(k)] =
              std::max(last_fused_[static_cast<std::size_t>(k)], m.stamp);
          reset_to(m, at, x, p);
          return true;
        }
      }
      m.decision = Decision::kRejected;
      ++measurements_[static_cast<std::size_t>(k)].gated;
      return false;
    }
    rejecting_since_[static_cast<std::size_t>(k)] = -1.0;
    if (m.kind == Measurement::kGnssVelocity) {
      velocity_resets_in_a_row_ = 0;
    }
    m.decision = Decision::kFused;
    ++measurements_[static_cast<std::size_t>(k)].fused;
    last_fused_[static_cast<std::size_t>(k)] =
        std::max(last_fused_[static_cast<std::size_t>(k)], m.stamp);
  }
  // Sequential scalar updates (R diagonal: the same as the vector update), each linearised at
  // the state the previous one left, the error injected into the nominal state at once.
  for (int i = 0; i < m.size; ++i) {
    if (!m.axis[static_cast<std::size_t>(i)]) {
      continue;
    }
    const Model now = model_of(m.kind, x, at.omega_raw - x.gyro_bias_body, config_);
    const Row h = now.h.row(i);
    const StateVector ph = p * h.transpose();
    const double s = h.dot(ph) + sq(m.sd[i]);
    const double nu = innovation_of(m.kind, m.z[i], now.z_hat[i]);
    inject(x, ph * (nu / s));
    p -= ph * (ph.transpose() / s);
  }
  return true;
}

void Estimator::reset_to(const Stored& m, const Slot& at, NominalState& x, Covariance& p) {
  const Mat3 alpha = x.alpha();
  const auto clear = [&p](int i, double variance) {
    p.row(i).setZero();
    p.col(i).setZero();
    p(i, i) = variance;
  };
  const bool position = m.kind == Measurement::kGnssPosition;
  const Vec3 omega = at.omega_raw - x.gyro_bias_body;
  const Vec3 value = position ? Vec3(m.z - alpha * config_.gnss.antenna_body)
                              : Vec3(m.z - alpha * omega.cross(config_.gnss.antenna_body));
  for (int i = 0; i < 3; ++i) {
    if (!m.axis[static_cast<std::size_t>(i)]) {
      continue;
    }
    if (position) {
      x.r_ned[i] = value[i];
      x.gnss_bias_ned[i] = 0.0;
      clear(kPosition + i, sq(m.sd[i]));
      clear(kGnssBias + i, sq(config_.gnss.position_bias_sd));
    } else {
      x.v_ned[i] = value[i];
      clear(kVelocity + i, sq(m.sd[i]));
    }
  }
}

void Estimator::apply(Stored& m, const Slot& at, NominalState& x, Covariance& p, bool first) {
  if (first) {
    fuse_group(m, at, x, p, true);
    return;
  }
  switch (m.decision) {
    case Decision::kFused:
      fuse_group(m, at, x, p, false);
      break;
    case Decision::kReset:
      reset_to(m, at, x, p);
      break;
    case Decision::kRejected:
      break;
  }
}

// From slot `first`'s prior: its measurements (those from `first_new` on tested for the first
// time), then forward through the buffered IMU samples, re-fusing what was fused after it.
void Estimator::replay_from(int first, int first_new) {
  Slot& start = slot(first);
  x_ = start.x;
  p_ = start.p;
  for (int m = 0; m < start.n_measurements; ++m) {
    apply(start.measurements[static_cast<std::size_t>(m)], start, x_, p_, m >= first_new);
  }
  for (int i = first + 1; i < count_; ++i) {
    Slot& next = slot(i);
    predict(slot(i - 1), next, x_, p_);
    next.x = x_;
    next.p = p_;
    next.has_state = true;
    for (int m = 0; m < next.n_measurements; ++m) {
      apply(next.measurements[static_cast<std::size_t>(m)], next, x_, p_, false);
    }
  }
}

const UpdateResult& Estimator::measure(Stream stream, const Stored* group, int n,
                                       std::uint64_t sim_step) {
  const double stamp = group[0].stamp;
  const char* name = to_string(stream);
  if (count_ == 0) {
    return reject(stream, Rejection::kNoImu, "%s stamp %.6f s: no IMU sample buffered", name,
                  stamp);
  }
  if (config_.delayed_fusion && stamp > newest().time + 0.5 * imu_period_) {
    if (n_pending_ + n > kPendingCapacity) {
      return reject(stream, Rejection::kBufferFull,
                    "%s stamp %.6f s ahead of the IMU and %d measurements already wait", name,
                    stamp, n_pending_);
    }
    for (int i = 0; i < n; ++i) {
      pending_[static_cast<std::size_t>(n_pending_++)] = group[i];
    }
    return accept(stream, sim_step);
  }
  const int j = config_.delayed_fusion ? find_slot(stamp) : count_ - 1;
  if (j < 0) {
    if (stamp < slot(0).time) {
      return reject(stream, Rejection::kTooLate,
                    "%s stamp %.6f s is older than the fusion horizon (%.6f s)", name, stamp,
                    slot(0).time);
    }
    return reject(stream, Rejection::kNoImu, "%s stamp %.6f s: no IMU sample within %.4f s", name,
                  stamp, imu_period_);
  }
  if (!slot(j).has_state) {
    return reject(stream, Rejection::kNotInitialised,
                  "%s stamp %.6f s is before the initialisation", name, stamp);
  }
  if (slot(j).n_measurements + n > kSlotMeasurements) {
    return reject(stream, Rejection::kBufferFull,
                  "%s stamp %.6f s: %d measurements already at %.6f s", name, stamp,
                  slot(j).n_measurements, slot(j).time);
  }
  place(j, group, n);
  return accept(stream, sim_step);
}

void Estimator::place(int j, const Stored* group, int n) {
  Slot& at = slot(j);
  const int first_new = at.n_measurements;
  for (int i = 0; i < n; ++i) {
    at.measurements[static_cast<std::size_t>(at.n_measurements++)] = group[i];
  }
  if (j == count_ - 1) {
    for (int i = first_new; i < at.n_measurements; ++i) {
      apply(at.measurements[static_cast<std::size_t>(i)], at, x_, p_, true);
    }
    return;
  }
  replay_from(j, first_new);  // retrodiction: the measurement at its own instant
}

// Measurements that arrived ahead of the IMU, placed once the IMU reached their instant (those
// whose instant the IMU skipped are dropped, as are those with no room left).
void Estimator::release_pending() {
  int kept = 0;
  for (int i = 0; i < n_pending_; ++i) {
    const Stored& m = pending_[static_cast<std::size_t>(i)];
    if (m.stamp > newest().time + 0.5 * imu_period_) {
      pending_[static_cast<std::size_t>(kept++)] = m;
      continue;
    }
    const int j = find_slot(m.stamp);
    if (j >= 0 && slot(j).has_state && slot(j).n_measurements < kSlotMeasurements) {
      place(j, &m, 1);
    } else {
      ++measurements_[index(m.kind)].dropped;
    }
  }
  n_pending_ = kept;
}

// ---------------------------------------------------------------- updates

const UpdateResult& Estimator::update(const ImuSample& s) {
  ++streams_[index(Stream::kImu)].received;
  if (!check_header(Stream::kImu, s.header)) {
    return result_;
  }
  if (!finite(s.specific_force_body) || !finite(s.omega_body)) {
    return reject(Stream::kImu, Rejection::kNonFinite, "imu sample at %.6f s is not finite",
                  s.header.stamp);
  }
  if (s.omega_body.cwiseAbs().maxCoeff() > config_.imu.max_angular_rate) {
    return reject(Stream::kImu, Rejection::kOutOfRange,
                  "imu angular rate %.4g rad/s beyond the range %.4g rad/s",
                  s.omega_body.cwiseAbs().maxCoeff(), config_.imu.max_angular_rate);
  }
  if (s.specific_force_body.cwiseAbs().maxCoeff() > config_.imu.max_specific_force) {
    return reject(Stream::kImu, Rejection::kOutOfRange,
                  "imu specific force %.4g m/s^2 beyond the range %.4g m/s^2",
                  s.specific_force_body.cwiseAbs().maxCoeff(), config_.imu.max_specific_force);
  }
  advance_clock(Stream::kImu, s.header);
  latest_time_ = std::max(latest_time_, s.header.stamp);
  const bool same =
      count_ > 0 && s.specific_force_body == newest().f_raw && s.omega_body == newest().omega_raw;
  imu_repeats_ = same ? imu_repeats_ + 1 : 0;
  if (config_.imu.frozen_samples > 0 && imu_repeats_ >= config_.imu.frozen_samples) {
    if (!imu_frozen_) {
      imu_frozen_ = true;
      std::snprintf(imu_fault_.data(), imu_fault_.size(),
                    "IMU frozen: %d samples identical to the one at %.3f s", imu_repeats_,
                    newest().time);
    }
    evaluate_status(s.header.stamp);
    refresh_estimate();
    return reject(Stream::kImu, Rejection::kFrozen, "imu sample at %.6f s repeats the last %d",
                  s.header.stamp, imu_repeats_);
  }
  imu_frozen_ = false;
  imu_stale_ = false;
  if (count_ > 0 && s.header.stamp - newest().time > config_.imu.max_gap) {
    const double gap = s.header.stamp - newest().time;
    if (initialised_) {
      std::snprintf(fault_.data(), fault_.size(), "IMU gap of %.3f s (%.1f periods)", gap,
                    gap / imu_period_);
      deinitialise();
    }
    count_ = 0;  // the chain is broken: start over
  }
  push_slot(s);
  if (initialised_) {
    release_pending();
  }
  accept(Stream::kImu, s.header.sim_step);
  evaluate_status(s.header.stamp);
  refresh_estimate();
  return result_;
}

const UpdateResult& Estimator::update(const GnssSample& s) {
  ++streams_[index(Stream::kGnss)].received;
  if (!check_header(Stream::kGnss, s.header)) {
    return result_;
  }
  if (!finite(s.r_ned) || !finite(s.v_ned) || !finite(s.r_ned_sigma) || !finite(s.v_ned_sigma)) {
    return reject(Stream::kGnss, Rejection::kNonFinite, "gnss sample at %.6f s is not finite",
                  s.header.stamp);
  }
  if (s.r_ned.cwiseAbs().maxCoeff() > config_.gnss.max_position ||
      s.v_ned.cwiseAbs().maxCoeff() > config_.gnss.max_velocity || s.r_ned_sigma.minCoeff() < 0.0 ||
      s.v_ned_sigma.minCoeff() < 0.0) {
    return reject(Stream::kGnss, Rejection::kOutOfRange,
                  "gnss sample at %.6f s out of range (|r| %.4g m, |v| %.4g m/s, sigmas >= 0)",
                  s.header.stamp, s.r_ned.cwiseAbs().maxCoeff(), s.v_ned.cwiseAbs().maxCoeff());
  }
  if (s.header.stamp > latest_time_ + config_.delay_max && count_ > 0) {
    return reject(Stream::kGnss, Rejection::kOutOfRange,
                  "gnss stamp %.6f s is ahead of the newest IMU sample (%.6f s)", s.header.stamp,
                  latest_time_);
  }
  advance_clock(Stream::kGnss, s.header);
  if (s.fix == GnssFix::kNone) {
    return reject(Stream::kGnss, Rejection::kNotUsable, "gnss sample at %.6f s has no fix",
                  s.header.stamp);
  }
  const bool three_d = s.fix != GnssFix::k2d;
  if (!initialised_) {
    if (!three_d) {
      return reject(Stream::kGnss, Rejection::kNotInitialised,
                    "gnss 2-D fix at %.6f s: initialisation needs a 3-D fix", s.header.stamp);
    }
    if (!initialise(s, s.header.sim_step)) {
      return result_;
    }
    accept(Stream::kGnss, s.header.sim_step);
    evaluate_status(latest_time_);
    refresh_estimate();
    return result_;
  }
  std::array<Stored, 2> group{};
  for (int g = 0; g < 2; ++g) {
    Stored& m = group[static_cast<std::size_t>(g)];
    m.kind = g == 0 ? Measurement::kGnssPosition : Measurement::kGnssVelocity;
    m.size = 3;
    m.axis = {true, true, three_d};
    m.stamp = s.header.stamp;
    m.z = g == 0 ? s.r_ned : s.v_ned;
    for (int i = 0; i < 3; ++i) {
      m.sd[i] = g == 0 ? pick_sd(s.r_ned_sigma[i], config_.gnss.min_position_sd,
                                 config_.gnss.position_sd[i])
                       : pick_sd(s.v_ned_sigma[i], config_.gnss.min_velocity_sd,
                                 config_.gnss.velocity_sd[i]);
    }
  }
  measure(Stream::kGnss, group.data(), 2, s.header.sim_step);
  evaluate_status(latest_time_);
  refresh_estimate();
  return result_;
}

const UpdateResult& Estimator::update(const HeadingSample& s) {
  ++streams_[index(Stream::kHeading)].received;
  if (!check_header(Stream::kHeading, s.header)) {
    return result_;
  }
  if (!std::isfinite(s.heading) || !std::isfinite(s.heading_sigma)) {
    return reject(Stream::kHeading, Rejection::kNonFinite, "heading sample at %.6f s is not finite",
                  s.header.stamp);
  }
  if (std::abs(s.heading) > kinematics::kPi + 1e-9 || s.heading_sigma < 0.0) {
    return reject(Stream::kHeading, Rejection::kOutOfRange,
                  "heading %.6g rad at %.6f s outside [-pi, pi] (or negative sigma)", s.heading,
                  s.header.stamp);
  }
  if (count_ > 0 && s.header.stamp > latest_time_ + config_.delay_max) {
    return reject(Stream::kHeading, Rejection::kOutOfRange,
                  "heading stamp %.6f s is ahead of the newest IMU sample (%.6f s)", s.header.stamp,
                  latest_time_);
  }
  advance_clock(Stream::kHeading, s.header);
  if (!s.heading_valid) {
    return reject(Stream::kHeading, Rejection::kNotUsable,
                  "heading sample at %.6f s carries no heading (heading_valid false)",
                  s.header.stamp);
  }
  const double sd = pick_sd(s.heading_sigma, config_.heading.min_sd, config_.heading.sd);
  remember(headings_, n_headings_, Heard{s.header.stamp, s.heading, sd});
  if (!initialised_) {
    return reject(Stream::kHeading, Rejection::kNotInitialised,
                  "heading at %.6f s kept for the initialisation", s.header.stamp);
  }
  Stored m;
  m.kind = Measurement::kHeading;
  m.size = 1;
  m.axis = {true, false, false};
  m.stamp = s.header.stamp;
  m.z.x() = s.heading;
  m.sd.x() = sd;
  measure(Stream::kHeading, &m, 1, s.header.sim_step);
  evaluate_status(latest_time_);
  refresh_estimate();
  return result_;
}

const UpdateResult& Estimator::update(const AirDataSample& s) {
  ++streams_[index(Stream::kAirData)].received;
  if (!check_header(Stream::kAirData, s.header)) {
    return result_;
  }
  if (!std::isfinite(s.baro_altitude) || (s.airspeed_valid && !std::isfinite(s.airspeed))) {
    return reject(Stream::kAirData, Rejection::kNonFinite,
                  "air data sample at %.6f s is not finite", s.header.stamp);
  }
  const AirDataModel& a = config_.air_data;
  if (s.baro_altitude < a.min_altitude || s.baro_altitude > a.max_altitude ||
      (s.airspeed_valid && (s.airspeed < 0.0 || s.airspeed > a.max_airspeed))) {
    return reject(Stream::kAirData, Rejection::kOutOfRange,
                  "air data at %.6f s out of range (altitude %.6g m in [%g, %g], airspeed %.6g "
                  "m/s in [0, %g])",
                  s.header.stamp, s.baro_altitude, a.min_altitude, a.max_altitude, s.airspeed,
                  a.max_airspeed);
  }
  if (count_ > 0 && s.header.stamp > latest_time_ + config_.delay_max) {
    return reject(Stream::kAirData, Rejection::kOutOfRange,
                  "air data stamp %.6f s is ahead of the newest IMU sample (%.6f s)",
                  s.header.stamp, latest_time_);
  }
  advance_clock(Stream::kAirData, s.header);
  remember(altitudes_, n_altitudes_, Heard{s.header.stamp, s.baro_altitude, a.baro_sd});
  if (!initialised_) {
    return reject(Stream::kAirData, Rejection::kNotInitialised,
                  "air data at %.6f s kept for the initialisation", s.header.stamp);
  }
  std::array<Stored, 2> group{};
  int n = 0;
  Stored& baro = group[static_cast<std::size_t>(n++)];
  baro.kind = Measurement::kBaroAltitude;
  baro.size = 1;
  baro.axis = {true, false, false};
  baro.stamp = s.header.stamp;
  baro.z.x() = s.baro_altitude;
  baro.sd.x() = a.baro_sd;
  if (s.airspeed_valid && s.airspeed >= a.min_airspeed) {
    Stored& tas = group[static_cast<std::size_t>(n++)];
    tas = baro;
    tas.kind = Measurement::kAirspeed;
    tas.z.x() = s.airspeed;
    tas.sd.x() = a.airspeed_sd;
  }
  measure(Stream::kAirData, group.data(), n, s.header.sim_step);
  evaluate_status(latest_time_);
  refresh_estimate();
  return result_;
}

// ---------------------------------------------------------------- initialisation and status

bool Estimator::initialise(const GnssSample& g, std::uint64_t sim_step) {
  (void)sim_step;
  const double stamp = g.header.stamp;
  const int j = count_ > 0 ? find_slot(stamp) : -1;
  if (j < 0) {
    reject(Stream::kGnss, Rejection::kNotInitialised,
           "gnss fix at %.6f s: no buffered IMU sample at its instant yet", stamp);
    return false;
  }
  const Heard* heading = nullptr;
  const Heard* altitude = nullptr;
  const double max_age = config_.init.max_sample_age;
  for (int i = 0; i < std::min(n_headings_, kInitHistory); ++i) {
    const Heard& h = headings_[static_cast<std::size_t>(i)];
    if (std::abs(h.stamp - stamp) <= max_age &&
        (heading == nullptr || std::abs(h.stamp - stamp) < std::abs(heading->stamp - stamp))) {
      heading = &h;
    }
  }
  for (int i = 0; i < std::min(n_altitudes_, kInitHistory); ++i) {
    const Heard& h = altitudes_[static_cast<std::size_t>(i)];
    if (std::abs(h.stamp - stamp) <= max_age &&
        (altitude == nullptr || std::abs(h.stamp - stamp) < std::abs(altitude->stamp - stamp))) {
      altitude = &h;
    }
  }
  if (heading == nullptr) {
    reject(Stream::kGnss, Rejection::kNotInitialised,
           "gnss fix at %.6f s: no heading within %.2f s for the initialisation", stamp, max_age);
    return false;
  }
  Slot& at = slot(j);
  const Alignment align = align_in_trim(at.omega_raw, at.f_raw, g.v_ned, heading->value,
                                        at.time - heading->stamp, gravity_ned_);
  if (!align.ok()) {
    reject(Stream::kGnss, Rejection::kNotInitialised, "gnss fix at %.6f s: %s", stamp,
           align.reason.data());
    return false;
  }
  const bool two_d = g.fix == GnssFix::k2d;
  (void)two_d;
  NominalState x;
  x.attitude = align.attitude;
  const Mat3 alpha = x.alpha();
  x.r_ned = g.r_ned - alpha * config_.gnss.antenna_body;
  x.v_ned = g.v_ned - alpha * at.omega_raw.cross(config_.gnss.antenna_body);
  Covariance p = Covariance::Zero();
  Vec3 r_sd, v_sd;
  for (int i = 0; i < 3; ++i) {
    r_sd[i] = pick_sd(g.r_ned_sigma[i], config_.gnss.min_position_sd, config_.gnss.position_sd[i]);
    v_sd[i] = pick_sd(g.v_ned_sigma[i], config_.gnss.min_velocity_sd, config_.gnss.velocity_sd[i]);
    p(kPosition + i, kPosition + i) = sq(r_sd[i]);
    p(kVelocity + i, kVelocity + i) = sq(v_sd[i]);
    p(kGyroBias + i, kGyroBias + i) = sq(config_.imu.gyro_bias_sd[i]);
    p(kAccelBias + i, kAccelBias + i) = sq(config_.imu.accel_bias_sd[i]);
    p(kGnssBias + i, kGnssBias + i) = sq(config_.gnss.position_bias_sd);
  }
  // Attitude: tilt about the horizontal axes from the specific force, yaw from the heading:
  // dpsi = -(b_psi + noise) with b_psi's prior, hence the negative yaw/bias covariance.
  const double bias_var = sq(config_.heading.bias_sd);
  p(kAttitude, kAttitude) = sq(config_.init.tilt_sd);
  p(kAttitude + 1, kAttitude + 1) = sq(config_.init.tilt_sd);
  p(kAttitude + 2, kAttitude + 2) = sq(heading->sd) + bias_var;
  p(kHeadingBias, kHeadingBias) = bias_var;
  p(kAttitude + 2, kHeadingBias) = p(kHeadingBias, kAttitude + 2) = -bias_var;
  p(kWind, kWind) = p(kWind + 1, kWind + 1) = sq(config_.wind.sd);
  // Baro bias from the altitude against the fix: shares the fix's vertical error.
  if (altitude != nullptr) {
    x.baro_bias = altitude->value + x.r_ned.z();
    p(kBaroBias, kBaroBias) = sq(altitude->sd) + sq(r_sd.z());
    p(kPosition + 2, kBaroBias) = p(kBaroBias, kPosition + 2) = sq(r_sd.z());
  } else {
    p(kBaroBias, kBaroBias) = sq(config_.air_data.baro_bias_sd);
  }
  for (int i = 0; i < count_; ++i) {
    slot(i).has_state = false;
    slot(i).n_measurements = 0;
  }
  at.x = x;
  at.p = p;
  at.has_state = true;
  initialised_ = true;
  fault_[0] = '\0';
  diverged_ = false;
  velocity_resets_in_a_row_ = 0;
  n_pending_ = 0;
  rejecting_since_.fill(-1.0);
  last_fused_[index(Measurement::kGnssPosition)] = stamp;
  last_fused_[index(Measurement::kGnssVelocity)] = stamp;
  last_fused_[index(Measurement::kHeading)] = heading->stamp;
  last_fused_[index(Measurement::kBaroAltitude)] = altitude != nullptr ? altitude->stamp : stamp;
  last_fused_[index(Measurement::kAirspeed)] = stamp;
  replay_from(j, 0);
  return true;
}

void Estimator::deinitialise() {
  initialised_ = false;
  n_pending_ = 0;
  for (int i = 0; i < count_; ++i) {
    slot(i).has_state = false;
    slot(i).n_measurements = 0;
  }
}

const StatusReport& Estimator::check(double now) {
  const StreamClock& imu = clocks_[index(Stream::kImu)];
  if (std::isfinite(now) && imu.any && !imu_stale_ &&
      now - imu.stamp > config_.imu.stale_periods * imu_period_) {
    imu_stale_ = true;
    std::snprintf(imu_fault_.data(), imu_fault_.size(),
                  "IMU stale: no sample since %.3f s (%.1f periods)", imu.stamp,
                  (now - imu.stamp) / imu_period_);
  }
  evaluate_status(std::isfinite(now) ? std::max(now, latest_time_) : latest_time_);
  estimate_.status = status_.status;
  return status_;
}

void Estimator::set_status(Status status, const char* format, ...) {
  status_.status = status;
  va_list args;
  va_start(args, format);
  vformat(status_.reason, format, args);
  va_end(args);
}

void Estimator::evaluate_status(double now) {
  if (imu_frozen_ || imu_stale_) {
    set_status(Status::kFailed, "%s", imu_fault_.data());
    return;
  }
  if (initialised_) {
    const Eigen::Matrix<double, kStates, 1> d = p_.diagonal();
    if (!d.allFinite() || d.minCoeff() < 0.0) {
      std::snprintf(fault_.data(), fault_.size(), "covariance lost positive definiteness");
      deinitialise();
    } else if (diverged_) {
      std::snprintf(fault_.data(), fault_.size(),
                    "GNSS velocity rejected again after a velocity reset: inertial solution "
                    "diverged");
      deinitialise();
    } else {
      const StatusThresholds& t = config_.status;
      const double pos = std::sqrt(std::max(d(kPosition), d(kPosition + 1)));
      const double vel = std::sqrt(d.segment<3>(kVelocity).maxCoeff());
      const double att = std::sqrt(d.segment<3>(kAttitude).maxCoeff());
      if (pos > t.fail_position_sd || vel > t.fail_velocity_sd || att > t.fail_attitude_sd) {
        std::snprintf(fault_.data(), fault_.size(),
                      "covariance beyond the FAILED bounds (sigma position %.3g m, velocity %.3g "
                      "m/s, attitude %.3g rad)",
                      pos, vel, att);
        deinitialise();
      }
    }
  }
  if (!initialised_) {
    if (fault_[0] != '\0') {
      set_status(Status::kFailed, "%s; re-initialising at the next GNSS fix", fault_.data());
    } else if (!clocks_[index(Stream::kImu)].any) {
      set_status(Status::kInitialising, "waiting for IMU samples");
    } else if (n_headings_ == 0) {
      set_status(Status::kInitialising, "waiting for a heading");
    } else {
      set_status(Status::kInitialising, "waiting for a 3-D GNSS fix");
    }
    return;
  }
  const Eigen::Matrix<double, kStates, 1> d = p_.diagonal();
  const StatusThresholds& t = config_.status;
  const double pos = std::sqrt(std::max(d(kPosition), d(kPosition + 1)));
  const double vel = std::sqrt(d.segment<3>(kVelocity).maxCoeff());
  const double att = std::sqrt(d.segment<3>(kAttitude).maxCoeff());
  const double gnss_age = now - std::max(last_fused_[index(Measurement::kGnssPosition)],
                                         last_fused_[index(Measurement::kGnssVelocity)]);
  const double heading_age = now - last_fused_[index(Measurement::kHeading)];
  const double baro_age = now - last_fused_[index(Measurement::kBaroAltitude)];
  if (gnss_age > config_.gnss.timeout) {
    set_status(Status::kDegraded, "GNSS: nothing fused for %.2f s (dead reckoning)", gnss_age);
  } else if (heading_age > config_.heading.timeout) {
    set_status(Status::kDegraded, "heading: nothing fused for %.2f s", heading_age);
  } else if (baro_age > config_.air_data.timeout) {
    set_status(Status::kDegraded, "baro altitude: nothing fused for %.2f s", baro_age);
  } else if (pos > t.ok_position_sd || vel > t.ok_velocity_sd || att > t.ok_attitude_sd) {
    set_status(Status::kDegraded,
               "covariance above the OK bounds (sigma position %.3g m, velocity %.3g m/s, "
               "attitude %.3g rad)",
               pos, vel, att);
  } else {
    set_status(Status::kOk, "");
  }
}

void Estimator::refresh_estimate() {
  estimate_.status = status_.status;
  estimate_.sim_step = newest_sim_step_;
  estimate_.time = clocks_[index(Stream::kImu)].stamp;
  if (!initialised_ || count_ == 0) {
    return;
  }
  const Slot& s = newest();
  estimate_.state = x_;
  const Mat3 alpha = x_.alpha();
  estimate_.attitude_euler = kinematics::euler321_from_dcm(alpha);
  estimate_.v_body = alpha.transpose() * x_.v_ned;
  estimate_.omega_body = s.omega_raw - x_.gyro_bias_body;
  estimate_.specific_force_body = s.f_raw - x_.accel_bias_body;
  estimate_.load_factor = estimate_.specific_force_body.norm() / kStandardGravity;
}

}  // namespace helix::estimator
