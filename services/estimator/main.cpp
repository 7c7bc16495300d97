// helix-estimator: the state estimator of section IV-B on the vehicle contract (docs/estimator.md,
// docs/vehicle-contract.md): takes one vehicle's IMU, GNSS, heading and air-data topics, runs
// libcore's Estimator, publishes helix/state_estimate and its health. Lock-step (a SimClock with
// lock_step): the estimate of sim step k as soon as the samples of step k are in (IMU sample k
// fused), or after a short grace if it does not come, so the loop never stalls; real time: one
// estimate per IMU sample.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>

#include "common_convert.hpp"
#include "estimate_convert.hpp"
#include "estimator/estimator.hpp"
#include "helix_dds/cli_options.hpp"
#include "helix_dds/endpoints.hpp"
#include "helix_dds/health_reporter.hpp"
#include "helix_dds/service_main.hpp"
#include "helix_dds/shutdown.hpp"
#include "helix_dds/wall_clock.hpp"
#include "simPubSubTypes.h"
#include "sim_convert.hpp"
#include "vehiclePubSubTypes.h"

namespace {

namespace hd = helix::dds;
namespace hc = helix::convert;
namespace est = helix::estimator;
using Clock = std::chrono::steady_clock;

struct Options : hd::VehicleServiceOptions {
  std::string config = std::string(HELIX_ESTIMATOR_DEFAULT_CONFIG);
  double silence_timeout = 1.0;  // s of wall time without an IMU sample: health DEGRADED
  double lockstep_grace = 0.05;  // s to wait for IMU sample k after SimClock k
};

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

class EstimatorService {
 public:
  EstimatorService(const Options& options, const est::EstimatorConfig& config)
      : options_(options),
        estimator_(config),
        participant_(hd::participant_options(options.dds, "helix-estimator/" + options.vehicle_id)),
        health_(participant_, "helix-estimator/" + options.vehicle_id, options.vehicle_id),
        imu_reader_(participant_, helix::TOPIC_IMU),
        gnss_reader_(participant_, helix::TOPIC_GNSS),
        heading_reader_(participant_, helix::TOPIC_HEADING),
        air_data_reader_(participant_, helix::TOPIC_AIR_DATA),
        clock_reader_(participant_, helix::TOPIC_SIM_CLOCK),
        estimate_writer_(participant_, helix::TOPIC_STATE_ESTIMATE) {}

  int run() {
    health_.set_state(helix::HEALTH_STATE_STARTING, "waiting for sensor samples");
    std::cout << "helix-estimator for '" << options_.vehicle_id << "' on domain "
              << participant_.domain_id() << ": " << estimator_.horizon_capacity()
              << " IMU periods of fusion horizon" << std::endl;
    started_ = Clock::now();
    helix::ImuSample imu;
    helix::SimClock clock;
    while (!hd::wait_for_shutdown(std::chrono::milliseconds(0))) {
      // Block on what comes next: in lock-step, once IMU sample k is in, SimClock k.
      if (lock_step_ && imu_step_ > answered_step_ && !clock_pending_) {
        if (clock_reader_.take(clock, std::chrono::milliseconds(2))) {
          on_clock(clock);
        }
      } else if (imu_reader_.take(imu, std::chrono::milliseconds(2))) {
        on_imu(imu);
      }
      drain();
      estimator_.check(now());
      if (lock_step_ && clock_pending_ &&
          (imu_step_ >= clock_step_ || seconds_since(clock_arrived_) > options_.lockstep_grace)) {
        publish(clock_step_);
        answered_step_ = clock_step_;
        clock_pending_ = false;
      }
      report();
    }
    std::cout << "stopping after " << published_ << " estimates" << std::endl;
    return 0;
  }

 private:
  void drain() {
    helix::ImuSample imu;
    while (imu_reader_.take(imu)) {
      on_imu(imu);
    }
    helix::SimClock clock;
    while (clock_reader_.take(clock)) {
      on_clock(clock);
    }
    helix::HeadingSample heading;
    while (heading_reader_.take(heading)) {
      note(estimator_.update(hc::to_estimator(heading)));
    }
    helix::AirDataSample air_data;
    while (air_data_reader_.take(air_data)) {
      note(estimator_.update(hc::to_estimator(air_data)));
    }
    helix::GnssSample gnss;
    while (gnss_reader_.take(gnss)) {
      note(estimator_.update(hc::to_estimator(gnss)));
    }
  }

  void on_imu(const helix::ImuSample& s) {
    last_imu_ = Clock::now();
    any_imu_ = true;
    const est::UpdateResult& r = estimator_.update(hc::to_estimator(s));
    note(r);
    if (r.ok()) {
      imu_step_ = std::max(imu_step_, s.sim_step());
    }
    if (!lock_step_) {
      publish(estimator_.estimate().sim_step);
    }
  }

  void on_clock(const helix::SimClock& c) {
    if (c.schema_version() != helix::SCHEMA_VERSION) {
      return;
    }
    if (c.run_id().to_string() != run_id_) {
      if (!run_id_.empty()) {
        std::cout << "new run '" << c.run_id().to_string() << "': estimator reset" << std::endl;
        estimator_.reset();
        imu_step_ = 0;
        answered_step_ = 0;
      }
      run_id_ = c.run_id().to_string();
    }
    lock_step_ = c.lock_step();
    clock_time_ = hc::from_idl_time(c.stamp());
    clock_arrived_ = Clock::now();
    have_clock_ = true;
    if (lock_step_ && c.state() == helix::SIM_RUN_STATE_RUNNING) {
      clock_step_ = c.step();
      clock_pending_ = true;
    }
  }

  // The time base of the stamps: sim time in simulation (advancing with the wall clock between
  // ticks of a real-time run), UTC otherwise.
  double now() const {
    if (!have_clock_) {
      return hc::from_idl_time(hd::wall_clock_now());
    }
    return lock_step_ ? clock_time_ : clock_time_ + seconds_since(clock_arrived_);
  }

  // Every estimate is published, INITIALIZING and INVALID ones too (status says what it is worth).
  void publish(std::uint64_t sim_step) {
    hc::to_idl(estimator_, options_.vehicle_id, sim_step, published_++, estimate_);
    estimate_writer_.write(estimate_);
  }

  // Rejected samples: one line a second at most, with the counts so far.
  void note(const est::UpdateResult& r) {
    if (r.ok()) {
      return;
    }
    ++rejected_;
    if (seconds_since(last_note_) >= 1.0) {
      std::cout << "rejected (" << rejected_ << " so far): " << r.reason.data() << std::endl;
      last_note_ = Clock::now();
    }
  }

  // Health from the estimator's status, and from the stream itself: no IMU sample for
  // silence_timeout (the vehicle stopped publishing), no live IMU writer (it is gone).
  void report() {
    const est::StatusReport& s = estimator_.status();
    helix::HealthState state = helix::HEALTH_STATE_OK;
    std::string reason = s.reason.data();
    switch (s.status) {
      case est::Status::kInitialising:
        state = helix::HEALTH_STATE_STARTING;
        break;
      case est::Status::kOk:
        state = helix::HEALTH_STATE_OK;
        break;
      case est::Status::kDegraded:
        state = helix::HEALTH_STATE_DEGRADED;
        break;
      case est::Status::kFailed:
        state = helix::HEALTH_STATE_ERROR;
        break;
    }
    if (any_imu_ && imu_reader_.alive_writers() == 0) {
      state = helix::HEALTH_STATE_ERROR;
      reason = "no live IMU writer: the vehicle is gone";
    } else if (any_imu_ && seconds_since(last_imu_) > options_.silence_timeout &&
               state != helix::HEALTH_STATE_ERROR) {
      state = helix::HEALTH_STATE_DEGRADED;
      char text[96];
      std::snprintf(text, sizeof text, "no IMU sample for %.1f s (the vehicle is silent)",
                    options_.silence_timeout);
      reason = text;
    }
    if (health_.update(state, reason)) {
      std::cout << "health " << static_cast<int>(state) << ": " << reason << std::endl;
    }
  }

  Options options_;
  est::Estimator estimator_;
  hd::Participant participant_;
  hd::HealthReporter health_;
  hd::Reader<helix::ImuSamplePubSubType> imu_reader_;
  hd::Reader<helix::GnssSamplePubSubType> gnss_reader_;
  hd::Reader<helix::HeadingSamplePubSubType> heading_reader_;
  hd::Reader<helix::AirDataSamplePubSubType> air_data_reader_;
  hd::Reader<helix::SimClockPubSubType> clock_reader_;
  hd::Writer<helix::StateEstimatePubSubType> estimate_writer_;
  helix::StateEstimate estimate_;
  Clock::time_point started_{}, last_imu_{}, clock_arrived_{}, last_note_{};
  bool any_imu_ = false, have_clock_ = false, lock_step_ = false, clock_pending_ = false;
  std::uint64_t imu_step_ = 0, clock_step_ = 0, answered_step_ = 0, published_ = 0, rejected_ = 0;
  double clock_time_ = 0.0;
  std::string run_id_;
};
void declare_options(CLI::App& app, Options& options) {
  hd::add_vehicle_service_options(app, options, "Vehicle whose sensors are fused");
  app.add_option("--config", options.config,
                 "Estimator YAML (deploy/estimator/default.yaml documents it)")
      ->capture_default_str();
  app.add_option("--silence-timeout", options.silence_timeout,
                 "Wall seconds without an IMU sample before the health says DEGRADED")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--lockstep-grace", options.lockstep_grace,
                 "Lock-step: seconds to wait for IMU sample k after SimClock k")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
}

int run(Options& options) {
  est::EstimatorConfig config = est::load_estimator_config(options.config);
  config.vehicle_id = options.vehicle_id;
  config.schema_version = helix::SCHEMA_VERSION;
  EstimatorService service(options, config);
  return service.run();
}

}  // namespace

int main(int argc, char** argv) {
  return hd::service_main<Options>(
      argc, argv, "helix-estimator",
      "helix-estimator: the state estimate (EKF, section IV-B) from the vehicle's sensors",
      declare_options, run);
}
