// The state estimator of section IV-B ("an extended Kalman filter reconstructs the states from
// the sensors"): an error-state (multiplicative) EKF on 22 states driven by the IMU, fusing GNSS
// position and velocity, heading, airspeed and barometric altitude at the instant each refers to
// (exact retrodiction over a fusion horizon of buffered IMU samples and states), with innovation
// gates, a GNSS reset rule, bad-input rejection and a state machine (docs/estimator.md).
//
// Hard real time like the smoother: every buffer is allocated by the constructor; update() and
// check() never allocate or throw. Work per call is bounded: an IMU sample costs one prediction
// (plus the pending measurements it releases, at most kPendingCapacity); a measurement stamped
// k IMU periods in the past costs k predictions and the re-fusion of the at most
// kSlotMeasurements measurements stored per period, with k <= delay_max * imu.rate_hz * 1.5 + 2.
//
// IMU silent for more than imu.stale_periods periods (check()) or frozen (bit-identical samples):
// FAILED at once; a gap up to imu.max_gap is then bridged by one prediction and the status
// recovers, a longer one re-initialises the filter at the next GNSS fix.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "estimator/error_state.hpp"
#include "estimator/estimator_config.hpp"
#include "estimator/samples.hpp"
#include "kinematics/euler.hpp"

namespace helix::estimator {

enum class Status : std::uint8_t {
  kInitialising,  // no estimate yet (waiting for IMU, a GNSS fix and a heading): do not use
  kOk,            // every aiding sensor in use, covariance within the OK bounds
  kDegraded,      // usable, but an aiding sensor is missing (e.g. GNSS lost: dead reckoning)
  kFailed,        // IMU stale/frozen, covariance or innovations diverged: do not use
};

// The four sensor streams of the contract.
enum class Stream : std::uint8_t { kImu, kGnss, kHeading, kAirData };
inline constexpr int kStreams = 4;

// The measurements fused (a GNSS sample carries two, an air-data sample two).
enum class Measurement : std::uint8_t {
  kGnssPosition,
  kGnssVelocity,
  kHeading,
  kAirspeed,
  kBaroAltitude
};
inline constexpr int kMeasurements = 5;

enum class Rejection : std::uint8_t {
  kNone,
  kOtherVehicle,    // vehicle_id is not the configured one
  kSchemaVersion,   // another contract version
  kNonFinite,       // NaN or infinite value
  kOutOfRange,      // beyond the sensor's physical range
  kTimeBackwards,   // stamp older than the stream's last sample
  kDuplicate,       // sequence number or stamp repeated
  kTooLate,         // stamp older than the fusion horizon
  kNoImu,           // no IMU sample near the stamp to fuse at
  kBufferFull,      // too many measurements for one IMU period (capacity)
  kNotUsable,       // no fix / invalid flag / below the pitot's minimum speed
  kNotInitialised,  // not fused before initialisation
  kFrozen,          // IMU sample identical to the last ones (stuck sensor)
  kInnovation,      // innovation beyond the gate
};
inline constexpr int kRejections = 14;

const char* to_string(Status status);
const char* to_string(Stream stream);
const char* to_string(Measurement measurement);
const char* to_string(Rejection rejection);

using Reason = std::array<char, 192>;  // NUL-terminated, empty when ok

// Outcome of one update(): ok() when the sample was used (fused, buffered, or consumed by
// initialisation); otherwise the first reason it was not.
struct UpdateResult {
  Rejection rejection = Rejection::kNone;
  Reason reason{};
  bool ok() const { return rejection == Rejection::kNone; }
};

struct StatusReport {
  Status status = Status::kInitialising;
  Reason reason{};
  bool ok() const { return status == Status::kOk; }
};

struct StreamCounters {
  std::uint64_t received = 0;
  std::uint64_t accepted = 0;  // passed the input checks (then fused, gated or initialised)
  std::uint64_t lost = 0;      // missing sequence numbers (drops upstream)
  std::array<std::uint64_t, kRejections> rejected{};
  std::uint64_t rejected_total() const;
};

// The innovation of one measurement at its first fusion, against the prior that held every
// measurement stamped before it.
struct Innovation {
  bool valid = false;                  // a measurement of this kind was tested since reset()
  double stamp = 0.0;                  // s
  int size = 0;                        // 1 or 3 (2 for a 2-D fix)
  std::array<double, 3> innovation{};  // z - h(x)
  std::array<double, 3> variance{};    // diagonal of S = H P H^T + R
  double nis = 0.0;                    // innovation^T S^-1 innovation
  double test_ratio = 0.0;             // max_i innovation_i^2 / (gate^2 S_ii); > 1 rejects
  bool accepted = false;
  bool reset = false;  // this measurement triggered the reset rule
};

struct MeasurementCounters {
  std::uint64_t fused = 0;
  std::uint64_t gated = 0;    // rejected by the innovation gate
  std::uint64_t resets = 0;   // reset rule applications
  std::uint64_t dropped = 0;  // waited for the IMU, which then skipped its instant
  Innovation last;
};

struct Estimate {
  double time = 0.0;           // s, stamp of the newest IMU sample
  std::uint64_t sim_step = 0;  // sim_step of the newest sensor sample used
  Status status = Status::kInitialising;
  NominalState state;
  kinematics::Euler321<double> attitude_euler{};
  Vec3 v_body = Vec3::Zero();               // alpha^T v_ned
  Vec3 omega_body = Vec3::Zero();           // gyro - bias
  Vec3 specific_force_body = Vec3::Zero();  // accelerometer - bias
  double load_factor = 0.0;                 // |specific force| / g0
};

// The covariance with its attitude rows and columns as Euler 3-2-1 angles (phi, theta, psi), the
// layout of StateEstimate.covariance (labels kCovarianceLabels): P_E = T P T^T.
Covariance euler_covariance(const Covariance& p, const Quaternion& attitude);

class Estimator {
 public:
  static constexpr int kSlotMeasurements = 8;
  static constexpr int kPendingCapacity = 8;
  static constexpr int kInitHistory = 8;

  // Throws EstimatorConfigError if the configuration is invalid (validate()).
  explicit Estimator(const EstimatorConfig& config);

  // Back to INITIALISING with every buffer and counter cleared.
  void reset();

  const UpdateResult& update(const ImuSample& sample);
  const UpdateResult& update(const GnssSample& sample);
  const UpdateResult& update(const HeadingSample& sample);
  const UpdateResult& update(const AirDataSample& sample);

  // The watchdog: `now` on the samples' time base (SimClock time in simulation, the clock in real
  // time). An IMU silent for imu.stale_periods periods makes the status FAILED.
  const StatusReport& check(double now);

  const StatusReport& status() const { return status_; }
  bool initialised() const { return initialised_; }
  const Estimate& estimate() const { return estimate_; }
  const Covariance& covariance() const { return p_; }
  const StreamCounters& counters(Stream s) const { return streams_[index(s)]; }
  const MeasurementCounters& counters(Measurement m) const { return measurements_[index(m)]; }
  const EstimatorConfig& config() const { return config_; }
  int horizon_capacity() const { return static_cast<int>(slots_.size()); }

 private:
  enum class Decision : std::uint8_t { kFused, kRejected, kReset };
  struct Stored {
    Measurement kind = Measurement::kGnssPosition;
    Decision decision = Decision::kFused;
    int size = 1;
    std::array<bool, 3> axis{true, true, true};
    Vec3 z = Vec3::Zero();
    Vec3 sd = Vec3::Zero();
    double stamp = 0.0;
  };
  struct Slot {
    double time = 0.0;
    std::uint64_t sim_step = 0;
    Vec3 omega_raw = Vec3::Zero();
    Vec3 f_raw = Vec3::Zero();
    bool has_state = false;
    NominalState x;  // prior at `time`: before the measurements of this slot
    Covariance p = Covariance::Zero();
    std::array<Stored, kSlotMeasurements> measurements{};
    int n_measurements = 0;
  };
  struct Heard {
    double stamp = 0.0;
    double value = 0.0;
    double sd = 0.0;
  };
  struct StreamClock {
    bool any = false;
    double stamp = 0.0;
    std::uint64_t sequence = 0;
  };

  static int index(Stream s) { return static_cast<int>(s); }
  static int index(Measurement m) { return static_cast<int>(m); }

  const UpdateResult& reject(Stream stream, Rejection why, const char* format, ...);
  const UpdateResult& accept(Stream stream, std::uint64_t sim_step);
  bool check_header(Stream stream, const SampleHeader& header);
  void advance_clock(Stream stream, const SampleHeader& header);

  Slot& slot(int i) { return slots_[static_cast<std::size_t>((oldest_ + i) % slots_.size())]; }
  Slot& newest() { return slot(count_ - 1); }
  int find_slot(double stamp);
  void push_slot(const ImuSample& s);

  const UpdateResult& measure(Stream stream, const Stored* group, int n, std::uint64_t sim_step);
  void place(int slot_index, const Stored* group, int n);
  void replay_from(int first, int first_new);
  void predict(const Slot& from, Slot& to, NominalState& x, Covariance& p);
  void apply(Stored& m, const Slot& at, NominalState& x, Covariance& p, bool first);
  bool fuse_group(Stored& m, const Slot& at, NominalState& x, Covariance& p, bool first);
  void reset_to(const Stored& m, const Slot& at, NominalState& x, Covariance& p);
  void release_pending();
  bool initialise(const GnssSample& g, std::uint64_t sim_step);
  void deinitialise();
  void evaluate_status(double now);
  void refresh_estimate();
  void set_status(Status status, const char* format, ...);

  EstimatorConfig config_;
  double imu_period_;
  Vec3 gravity_ned_;
  std::vector<Slot> slots_;
  int oldest_ = 0;
  int count_ = 0;
  std::array<Stored, kPendingCapacity> pending_{};
  int n_pending_ = 0;
  std::array<Heard, kInitHistory> headings_{};
  std::array<Heard, kInitHistory> altitudes_{};
  int n_headings_ = 0, n_altitudes_ = 0;

  bool initialised_ = false;
  NominalState x_;
  Covariance p_ = Covariance::Zero();
  Estimate estimate_;
  StatusReport status_;
  UpdateResult result_;
  std::array<StreamClock, kStreams> clocks_{};
  std::array<StreamCounters, kStreams> streams_{};
  std::array<MeasurementCounters, kMeasurements> measurements_{};
  std::array<double, kMeasurements> last_fused_{};
  std::array<double, kMeasurements> rejecting_since_{};
  int velocity_resets_in_a_row_ = 0;
  int imu_repeats_ = 0;
  bool imu_frozen_ = false;
  bool imu_stale_ = false;
  bool diverged_ = false;
  Reason fault_{};      // why the filter was de-initialised (FAILED until re-initialised)
  Reason imu_fault_{};  // the IMU stale or frozen (FAILED while it lasts)
  std::uint64_t newest_sim_step_ = 0;
  double latest_time_ = 0.0;
};

}  // namespace helix::estimator
