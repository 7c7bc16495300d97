// helix-sim: the simulated helicopter on the vehicle contract (docs/vehicle-contract.md): libcore's
// Simulator stepped in real time (zero-order hold) or in lock-step with the ActuatorCommand loop,
// publishing truth, sensor samples, the clock and its health.
#include <chrono>
#include <cmath>
#include <ctime>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <thread>

#include "common_convert.hpp"
#include "controlPubSubTypes.h"
#include "helix_dds/cli_options.hpp"
#include "helix_dds/endpoints.hpp"
#include "helix_dds/health_reporter.hpp"
#include "helix_dds/service_main.hpp"
#include "helix_dds/shutdown.hpp"
#include "helix_dds/wall_clock.hpp"
#include "primitives/trim_solver.hpp"
#include "sim/simulator.hpp"
#include "simPubSubTypes.h"
#include "sim_convert.hpp"
#include "vehicle/vehicle_file.hpp"
#include "vehiclePubSubTypes.h"
#include "vehicle_convert.hpp"
#include "vehicle_writers.hpp"

namespace {

namespace hd = helix::dds;
namespace hc = helix::convert;
using Clock = std::chrono::steady_clock;

struct Options : hd::VehicleServiceOptions {
  std::string vehicle = std::string(HELIX_VEHICLE_DATA_DIR) + "/lynx.yaml";
  std::string config = std::string(HELIX_SIM_DEFAULT_CONFIG);
  helix::vehicle::FlightCondition condition;
  std::string mode = "realtime";
  double duration = 0.0;
  double lockstep_timeout = 10.0;
  std::string run_id;
};

std::string default_run_id(const std::string& vehicle_id) {
  const std::time_t now = std::time(nullptr);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return vehicle_id + "-" + buffer;
}

std::string seconds_text(double seconds) {
  std::ostringstream out;
  out << seconds;
  return out.str();
}

std::chrono::milliseconds to_ms(double seconds) {
  return std::chrono::milliseconds(static_cast<long long>(std::ceil(seconds * 1000.0)));
}

class SimService {
 public:
  SimService(const Options& options, const helix::vehicle::VehicleParams& params,
             const helix::sim::SimConfig& config, const helix::primitives::TrimSolution& trim)
      : options_(options),
        lock_step_(options.mode == "lockstep"),
        trim_(trim),
        sim_(std::make_unique<helix::sim::Simulator>(params, config)),
        participant_(hd::participant_options(options.dds, "helix-sim/" + options.vehicle_id)),
        health_(participant_, "helix-sim/" + options.vehicle_id, options.vehicle_id),
        vehicle_(participant_),
        clock_writer_(participant_, helix::TOPIC_SIM_CLOCK),
        command_reader_(participant_, helix::TOPIC_ACTUATOR_COMMAND) {}

  int run() {
    const double dt = sim_->step_period();
    const auto steps = static_cast<std::uint64_t>(std::llround(options_.duration / dt));
    std::cout << "helix-sim: '" << options_.vehicle_id << "' " << options_.mode << ", step " << dt
              << " s, trim " << options_.condition.speed << " m/s, climb "
              << options_.condition.climb_rate << " m/s, turn " << options_.condition.turn_rate
              << " rad/s, domain " << participant_.domain_id() << std::endl;
    if (lock_step_ && !wait_for_loop()) {
      if (stopping_) {
        std::cout << "stopped before the lock-step loop matched" << std::endl;
        return 0;
      }
      return fail("lock-step: no ActuatorCommand writer and SimClock reader matched within " +
                  seconds_text(options_.lockstep_timeout) + " s");
    }
    publish(sim_->reset(trim_.state(), trim_.trim.controls));  // Health leaves STARTING here
    std::cout << "running" << std::endl;
    helix::vehicle::Controls<double> command = trim_.trim.controls;
    const auto start = Clock::now();
    while (!hd::wait_for_shutdown(std::chrono::milliseconds(0))) {
      const std::uint64_t k = sim_->step_index();
      if (steps > 0 && k >= steps) {
        break;
      }
      if (lock_step_) {
        const auto answer = wait_command(k);
        if (!answer) {
          if (stopping_) {
            break;
          }
          return fail("lock-step: no ActuatorCommand for '" + options_.vehicle_id +
                      "' with sim_step = " + std::to_string(k) + " within " +
                      seconds_text(options_.lockstep_timeout) + " s");
        }
        command = applied(*answer, command);
      } else {
        std::this_thread::sleep_until(
            start + std::chrono::duration_cast<Clock::duration>(
                        std::chrono::duration<double>(static_cast<double>(k + 1) * dt)));
        helix::ActuatorCommand c;
        while (command_reader_.take(c)) {
          if (accept(c)) {
            command = applied(c, command);
            last_command_ = Clock::now();
          }
        }
      }
      publish(sim_->step(command));
    }
    finish();
    const double wall = std::chrono::duration<double>(Clock::now() - start).count();
    std::cout << "finished at step " << sim_->step_index() << " (" << sim_->time() << " s sim, "
              << wall << " s wall)" << std::endl;
    return 0;
  }

 private:
  bool accept(const helix::ActuatorCommand& c) const {
    return c.schema_version() == helix::SCHEMA_VERSION &&
           c.vehicle_id().to_string() == options_.vehicle_id;
  }

  // The controller's command writer and a clock reader matched; false on timeout or on a
  // shutdown asked meanwhile (stopping_).
  bool wait_for_loop() {
    const auto deadline = Clock::now() + to_ms(options_.lockstep_timeout);
    while (command_reader_.matched() < 1 || clock_writer_.matched() < 1) {
      if (hd::wait_for_shutdown(std::chrono::milliseconds(10))) {
        stopping_ = true;
        return false;
      }
      if (Clock::now() >= deadline) return false;
    }
    return true;
  }

  // The controls a command asks for: an IDLE controller commands nothing (the contract: the
  // vehicle holds its last controls), so `held` stays.
  static helix::vehicle::Controls<double> applied(const helix::ActuatorCommand& c,
                                                  const helix::vehicle::Controls<double>& held) {
    return c.control_mode() == helix::CONTROL_MODE_IDLE ? held : hc::from_idl(c.controls());
  }

  // The command answering step k; older ones are discarded. Empty on timeout or shutdown.
  std::optional<helix::ActuatorCommand> wait_command(std::uint64_t k) {
    const auto deadline = Clock::now() + to_ms(options_.lockstep_timeout);
    helix::ActuatorCommand c;
    auto resend = Clock::now() + std::chrono::milliseconds(500);
    while (Clock::now() < deadline) {
      // SimClock k again every 0.5 s until it is answered: a reader matched after it was written
      // would never hear it, and the loop would stall: the controller's at step 0 (discovered
      // later than the estimator's under load), a restarted controller's at any step.
      if (Clock::now() >= resend) {
        clock_writer_.write(last_clock_);
        resend += std::chrono::milliseconds(500);
      }
      // Shutdown is checked on every pass, a stream of other samples included: <= 100 ms.
      if (hd::wait_for_shutdown(std::chrono::milliseconds(0))) {
        stopping_ = true;
        return std::nullopt;
      }
      if (command_reader_.take(c, std::chrono::milliseconds(100)) && accept(c) &&
          c.sim_step() == k) {
        return c;
      }
    }
    return std::nullopt;
  }

  void publish(const helix::sim::StepOutput& out) {
    const std::string& id = options_.vehicle_id;
    const auto& sensors = sim_->config().sensors;
    vehicle_.state.write(hc::to_idl(out.truth, id));
    if (out.sensors.imu.valid) {
      vehicle_.imu.write(hc::to_idl(out.sensors.imu, id, imu_seq_++));
    }
    if (out.sensors.gnss.valid) {
      vehicle_.gnss.write(hc::to_idl(out.sensors.gnss, id, gnss_seq_++, sensors.gnss, origin_));
    }
    if (out.sensors.heading.valid) {
      vehicle_.heading.write(hc::to_idl(out.sensors.heading, id, heading_seq_++, sensors.heading));
    }
    if (out.sensors.air_data.valid) {
      vehicle_.air_data.write(hc::to_idl(out.sensors.air_data, id, air_data_seq_++,
                                         sim_->config().environment.temperature_offset));
    }
    last_clock_ = hc::to_idl_clock(out, run_id(), sim_->step_period(), lock_step_,
                                   helix::SIM_RUN_STATE_RUNNING, hd::wall_clock_now());
    clock_writer_.write(last_clock_);
    report(out);
  }

  // Health (hc::health_of); a changed reason is sent at most once a second (the beat itself
  // runs at 1 Hz).
  void report(const helix::sim::StepOutput& out) {
    hc::SimHealth health = hc::health_of(out);
    // Real time: the command stream's deadline (the stream QoS's 200 ms) missed after commands
    // came is the lost controller; the failsafe is to hold the last controls, said on health.
    if (!lock_step_ && last_command_ && health.state == helix::HEALTH_STATE_OK) {
      const double silent = std::chrono::duration<double>(Clock::now() - *last_command_).count();
      if (silent > kCommandStreamTimeout) {
        std::ostringstream reason;
        reason.precision(2);
        reason << std::fixed << "command stream lost: no ActuatorCommand for " << silent
               << " s, holding the last controls";
        health = {helix::HEALTH_STATE_DEGRADED, reason.str()};
      }
    }
    if (health_.update(health.state, health.reason) && !health.reason.empty()) {
      std::cerr << "helix-sim: " << health.reason << std::endl;
    }
  }

  void finish() {
    clock_writer_.write(hc::to_idl_clock(sim_->output(), run_id(), sim_->step_period(), lock_step_,
                                         helix::SIM_RUN_STATE_FINISHED, hd::wall_clock_now()));
    clock_writer_.wait_for_acknowledgments(std::chrono::seconds(2));
    vehicle_.state.wait_for_acknowledgments(std::chrono::seconds(2));
  }

  int fail(const std::string& reason) {
    health_.set_state(helix::HEALTH_STATE_ERROR, reason);
    finish();
    std::cerr << "helix-sim: " << reason << std::endl;
    return 1;
  }

  const std::string& run_id() const { return options_.run_id; }

  Options options_;
  bool lock_step_;
  helix::primitives::TrimSolution trim_;
  std::unique_ptr<helix::sim::Simulator> sim_;
  hd::Participant participant_;
  hd::HealthReporter health_;
  std::optional<Clock::time_point> last_command_;  // real time: when a command was last accepted
  static constexpr double kCommandStreamTimeout = 0.2;  // s, the stream QoS's deadline
  helix::services::VehicleWriters vehicle_;
  hd::Writer<helix::SimClockPubSubType> clock_writer_;
  helix::SimClock last_clock_;  // the last step published
  hd::Reader<helix::ActuatorCommandPubSubType> command_reader_;
  helix::GeodeticPoint origin_;
  std::uint64_t imu_seq_ = 0, gnss_seq_ = 0, heading_seq_ = 0, air_data_seq_ = 0;
  bool stopping_ = false;
};

void declare_options(CLI::App& app, Options& options) {
  hd::add_vehicle_service_options(app, options, "Vehicle id on the topics");
  app.add_option("--vehicle", options.vehicle, "Vehicle data file")->capture_default_str();
  app.add_option("--config", options.config,
                 "Simulator YAML (deploy/sim/default.yaml documents it)")
      ->capture_default_str();
  app.add_option("--speed", options.condition.speed, "Initial trim: speed, m/s")
      ->capture_default_str();
  app.add_option("--climb-rate", options.condition.climb_rate,
                 "Initial trim: climb rate, m/s, positive up")
      ->capture_default_str();
  app.add_option("--turn-rate", options.condition.turn_rate,
                 "Initial trim: turn rate, rad/s, positive right")
      ->capture_default_str();
  app.add_option("--altitude", options.condition.altitude, "Initial trim: altitude, m")
      ->capture_default_str();
  app.add_option("--mode", options.mode, "Timing: realtime (wall clock) or lockstep")
      ->check(CLI::IsMember({"realtime", "lockstep"}))
      ->capture_default_str();
  app.add_option("--duration", options.duration, "Sim seconds to run; 0 = until SIGTERM")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--lockstep-timeout", options.lockstep_timeout,
                 "Lock-step: seconds to wait for a step's command before giving up")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--run-id", options.run_id, "SimClock run id (default: <vehicle-id>-<UTC time>)");
}

int run(Options& options) {
  if (options.run_id.empty()) {
    options.run_id = default_run_id(options.vehicle_id);
  }
  hc::check_bounded(options.run_id, "--run-id");
  const auto params = helix::vehicle::load_vehicle_file(options.vehicle);
  const auto config = helix::sim::load_sim_config(options.config);
  helix::vehicle::Environment env = config.environment;
  helix::primitives::TrimSolverOptions trim_options;
  trim_options.environment = env;
  const auto trim = helix::primitives::solve_trim(
      params, helix::primitives::TrimRequest{"initial", options.condition}, trim_options);
  if (trim.status == helix::primitives::TrimStatus::kNotConverged ||
      trim.status == helix::primitives::TrimStatus::kInvalidRequest) {
    throw std::invalid_argument("initial trim refused: " + trim.reason);
  }
  if (!trim.ok())
    std::cerr << "helix-sim: initial trim outside the envelope: " << trim.reason << std::endl;
  SimService service(options, params, config, trim);
  return service.run();
}

}  // namespace

int main(int argc, char** argv) {
  return hd::service_main<Options>(
      argc, argv, "helix-sim",
      "helix-sim: the simulated helicopter on the vehicle topics (real time or lock-step)",
      declare_options, run);
}
