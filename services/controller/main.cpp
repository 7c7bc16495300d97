// helix-controller: the tracking controller of section IV-B on the control contract
// (idl/control.idl, docs/control.md). Takes the motion library (durable; the controller is built
// once per revision, with gains that must match it), the vehicle's ACCEPTED planned trajectory
// (durable), the state fed back (helix/state_estimate, or the truth helix/vehicle_state) and mode
// requests; publishes helix/actuator_command, helix/tracking_status and its health (ERROR when the
// vehicle it commands is gone).
// Lock-step (a SimClock with lock_step): step k answered exactly once, with the state of step k,
// or after --lockstep-wait without it (then the stale state trips the failsafe and the simulator
// keeps stepping); free-running: each new state answered as it arrives (at most twice a control
// period), and a command every 1.5 periods without one.
#include <algorithm>
#include <chrono>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "common_convert.hpp"
#include "control/gain_schedule.hpp"
#include "control/lock_step.hpp"
#include "control/tracking_controller.hpp"
#include "controlPubSubTypes.h"
#include "control_convert.hpp"
#include "helix_dds/cli_options.hpp"
#include "helix_dds/endpoints.hpp"
#include "helix_dds/health_reporter.hpp"
#include "helix_dds/service_main.hpp"
#include "helix_dds/shutdown.hpp"
#include "helix_dds/wall_clock.hpp"
#include "libraryPubSubTypes.h"
#include "library_convert.hpp"
#include "plan_convert.hpp"
#include "planningPubSubTypes.h"
#include "simPubSubTypes.h"
#include "vehicle/vehicle_file.hpp"
#include "vehiclePubSubTypes.h"

namespace {

namespace hd = helix::dds;
namespace hc = helix::convert;
namespace ctl = helix::control;
using Clock = std::chrono::steady_clock;
constexpr auto kVehicleSilence = std::chrono::seconds(1);  // SimClock comes at least at 2 Hz

struct Options : hd::VehicleServiceOptions {
  std::string gains;
  std::string vehicle = HELIX_CONTROLLER_DEFAULT_VEHICLE;
  std::string state_source = "estimate";
  bool lock_step = false;       // answer SimClock steps (the lock-step protocol), never free-run
  double lockstep_wait = 0.1;   // wall s to wait for the state of step k after SimClock k
  std::string engage = "none";  // mode entered unattended once possible: none|trim_hold|tracking
};

double wall() { return std::chrono::duration<double>(Clock::now().time_since_epoch()).count(); }

class ControllerService {
 public:
  ControllerService(const Options& o, helix::vehicle::VehicleParams params, ctl::GainSchedule gains)
      : o_(o),
        params_(std::move(params)),
        gains_(std::move(gains)),
        schedule_(o.lockstep_wait),
        participant_(hd::participant_options(o.dds, "helix-controller/" + o.vehicle_id)),
        health_(participant_, "helix-controller/" + o.vehicle_id, o.vehicle_id),
        library_reader_(participant_, helix::TOPIC_MOTION_LIBRARY),
        plan_reader_(participant_, helix::TOPIC_PLANNED_TRAJECTORY),
        request_reader_(participant_, helix::TOPIC_CONTROL_MODE_REQUEST),
        clock_reader_(participant_, helix::TOPIC_SIM_CLOCK),
        command_writer_(participant_, helix::TOPIC_ACTUATOR_COMMAND),
        status_writer_(participant_, helix::TOPIC_TRACKING_STATUS) {
    if (o.state_source == "truth") {
      truth_reader_.emplace(participant_, helix::TOPIC_VEHICLE_STATE);
    } else {
      estimate_reader_.emplace(participant_, helix::TOPIC_STATE_ESTIMATE);
    }
    ctx_.vehicle_id = o.vehicle_id;
  }

  int run() {
    health_.set_state(helix::HEALTH_STATE_STARTING, "waiting for the motion library");
    std::cout << "helix-controller for '" << o_.vehicle_id << "' on domain "
              << participant_.domain_id() << ": gains of library '" << gains_.library_id
              << "' revision " << gains_.library_revision << ", state from " << o_.state_source
              << std::endl;
    while (!hd::wait_for_shutdown(std::chrono::milliseconds(0))) {
      poll(std::chrono::milliseconds(1));
      if (o_.lock_step) {
        const ctl::LockStepSchedule::Due due = schedule_.due(wall());
        // --engage tracking: the loop waits at its first step until a plan is held, so the
        // vehicle does not fly on unattended before there is anything to track.
        const bool await_plan = o_.engage == "tracking" && !engaged_ && controller_ &&
                                !controller_->has_plan() && !answered_any_;
        if (due.due && controller_ && !await_plan) {
          answered_any_ = true;
          answer(due.step, due.time);
          schedule_.answered(due.step);
        }
      } else if (controller_) {
        // Free-running: a new state is answered as it arrives (at most twice a control period),
        // so the command does not wait for a tick of its own; without one for 1.5 periods the
        // tick answers anyway, so a stale estimate still trips the failsafe and the vehicle
        // still hears from its controller. The step echoed is the state's (0 outside simulation).
        const auto wall_now = Clock::now();
        const auto period =
            std::chrono::microseconds(static_cast<long>(controller_->config().period * 1e6));
        if ((fresh_state_ && wall_now >= last_answer_ + period / 2) ||
            wall_now >= last_answer_ + period * 3 / 2) {
          answer(state_step_, now());
          fresh_state_ = false;
          last_answer_ = wall_now;
        }
      }
      report();
    }
    std::cout << "stopping after " << sequence_ << " commands" << std::endl;
    return 0;
  }

 private:
  // Blocks up to `timeout` on the state topic, then drains every topic.
  void poll(std::chrono::milliseconds timeout) {
    // The samples are members: their sequences keep their storage from one take to the next.
    if (estimate_reader_) {
      helix::StateEstimate& e = estimate_sample_;
      if (estimate_reader_->take(e, timeout)) on_state(e, hc::to_control(e));
      while (estimate_reader_->take(e)) on_state(e, hc::to_control(e));
    } else {
      helix::VehicleState& s = truth_sample_;
      if (truth_reader_->take(s, timeout)) on_state(s, hc::to_control(s));
      while (truth_reader_->take(s)) on_state(s, hc::to_control(s));
    }
    helix::SimClock clock;
    while (clock_reader_.take(clock)) on_clock(clock);
    helix::MotionLibrary library;
    while (library_reader_.take(library)) adopt(library);
    helix::PlannedTrajectory plan;
    while (plan_reader_.take(plan)) {
      if (plan.vehicle_id().to_string() != o_.vehicle_id) continue;
      plan_ = plan;
      take_plan();
    }
    helix::ControlModeRequest request;
    while (request_reader_.take(request)) {
      if (request.vehicle_id().to_string() == o_.vehicle_id) on_request(request);
    }
  }

  template <class Sample>
  void on_state(const Sample& s, const ctl::VehicleEstimate& e) {
    if (s.vehicle_id().to_string() != o_.vehicle_id ||
        s.schema_version() != helix::SCHEMA_VERSION) {
      return;
    }
    state_ = e;
    state_step_ = s.sim_step();
    fresh_state_ = true;
    schedule_.on_state(s.sim_step());
  }

  void on_clock(const helix::SimClock& c) {
    if (c.schema_version() != helix::SCHEMA_VERSION) return;
    if (c.run_id().to_string() != run_id_) {
      // A new run starts its time base again, and so does the first run after commands made on
      // UTC (a real-time controller started before the sim): UTC is far ahead of sim time, and
      // the controller refuses an estimate older than its last update.
      if (!run_id_.empty() || sequence_ > 0) {
        std::cout << "new run '" << c.run_id().to_string() << "': controller reset" << std::endl;
        schedule_.reset();
        build();
      }
      run_id_ = c.run_id().to_string();
    }
    if (c.lock_step() != o_.lock_step && !warned_) {
      std::cout << "warning: the simulator runs " << (c.lock_step() ? "lock-step" : "free")
                << ", the controller " << (o_.lock_step ? "lock-step" : "free (50 Hz)")
                << ": start it with" << (o_.lock_step ? "out" : "") << " --lock-step" << std::endl;
      warned_ = true;
    }
    run_finished_ = c.state() == helix::SIM_RUN_STATE_FINISHED;
    clock_running_ = c.state() == helix::SIM_RUN_STATE_RUNNING;
    clock_time_ = hc::from_idl_time(c.stamp());
    clock_arrived_ = Clock::now();
    have_clock_ = true;
    if (o_.lock_step && c.state() == helix::SIM_RUN_STATE_RUNNING) {
      schedule_.on_clock(c.step(), clock_time_, wall());
    }
  }

  // The stamps' time base: sim time in simulation, UTC otherwise (as helix-estimator).
  double now() const {
    if (!have_clock_) return hc::from_idl_time(hd::wall_clock_now());
    return clock_time_ + std::chrono::duration<double>(Clock::now() - clock_arrived_).count();
  }

  // A library (or revision): the controller is rebuilt for it, if the gains were made for it.
  void adopt(const helix::MotionLibrary& sample) {
    try {
      auto library = std::make_unique<helix::library::MotionLibrary>(hc::from_idl(sample));
      if (library_ && library->library_id == library_->library_id &&
          library->revision == library_->revision) {
        return;
      }
      ctl::check_gains_match(gains_, *library);
      library_ = std::move(library);
      library_error_.clear();
      build();
      std::cout << "using library '" << library_->library_id << "' revision " << library_->revision
                << std::endl;
    } catch (const std::exception& e) {
      library_error_ = std::string("motion library refused: ") + e.what();
      std::cout << library_error_ << std::endl;
    }
  }

  void build() {
    if (!library_) return;
    controller_ = std::make_unique<ctl::TrackingController>(params_, *library_, gains_,
                                                            ctl::ControllerConfig{});
    engaged_ = o_.engage == "none";
    ctx_.trajectory_request_id = helix::NO_ID;
    take_plan();
  }

  // The stored plan to the controller, when it is of the current library revision.
  void take_plan() {
    if (!controller_ || !plan_) return;
    try {
      const hc::TrackablePlan p = hc::plan_from_idl(*plan_, *library_);
      const ctl::ControlStatus s = controller_->set_plan(p.samples, p.primitives);
      if (!s.ok()) throw std::invalid_argument(s.reason.data());
      ctx_.trajectory_request_id = plan_->request_id();
      plan_error_.clear();
      std::cout << "plan " << plan_->request_id() << ": " << p.samples.size() << " samples, "
                << p.primitives.size() << " primitives" << std::endl;
    } catch (const std::exception& e) {
      plan_error_ = "plan " + std::to_string(plan_->request_id()) + " refused: " + e.what();
      std::cout << plan_error_ << std::endl;
    }
  }

  // Applied or refused, the request's id is echoed in the status; a refusal's reason goes to the
  // health topic at once ("request N (MODE) refused: ...").
  void on_request(const helix::ControlModeRequest& r) {
    std::string refused;
    try {
      const ctl::ModeRequest m = hc::from_idl(r);
      if (!controller_) {
        refused = library_error_.empty() ? "no motion library yet" : library_error_;
      } else if (m.mode == ctl::ControlMode::kTracking &&
                 r.trajectory_request_id() != helix::NO_ID &&
                 r.trajectory_request_id() != ctx_.trajectory_request_id) {
        refused = "plan " + std::to_string(r.trajectory_request_id()) + " is not the plan held";
      } else if (const ctl::ControlStatus s = controller_->request(m); !s.ok()) {
        refused = s.reason.data();
      }
    } catch (const std::exception& e) {
      refused = e.what();
    }
    ctx_.mode_request_id = r.request_id();
    request_error_.clear();
    if (!refused.empty()) {
      request_error_ = "request " + std::to_string(r.request_id()) + " refused: " + refused;
      health_.set_state(helix::HEALTH_STATE_DEGRADED, request_error_);
    }
    std::cout << "request " << r.request_id() << " from '" << r.requester().to_string()
              << "': " << (refused.empty() ? "applied" : request_error_) << std::endl;
    if (controller_) publish_status(controller_->output());
  }

  void answer(std::uint64_t step, double t) {
    if (!engaged_) engage(t);
    const ctl::ControlOutput& out = controller_->update(state_, t);
    ctx_.stamp = t;
    ctx_.sim_step = step;
    ctx_.estimate_stamp = state_.t;
    hc::to_idl(out, ctx_, sequence_++, command_);
    command_writer_.write(command_);
    publish_status(out);
  }

  // --engage: the mode asked for, once, as soon as the controller accepts it (the last period's
  // estimate usable, for tracking a plan too).
  void engage(double t) {
    if (controller_->mode() != ctl::ControlMode::kIdle) return;
    const bool track = o_.engage == "tracking";
    if (track && !controller_->has_plan()) return;
    const ctl::ControlStatus s =
        track ? controller_->request_tracking() : controller_->request_trim_hold(helix::NO_ID);
    if (!s.ok()) return;
    engaged_ = true;
    std::cout << "engaged " << o_.engage << " at t = " << t << " s" << std::endl;
  }

  void publish_status(const ctl::ControlOutput& out) {
    hc::to_idl(out, ctx_, status_);
    status_writer_.write(status_);
  }

  // The vehicle (simulator or bridge) gone while its run is on: its SimClock writer dropped, or
  // nobody reads the commands any more (DDS drops a dead peer after the participant lease, 5 s).
  // Nothing after a run that FINISHED.
  const char* vehicle_gone() {
    const int command_readers = command_writer_.matched();
    had_command_reader_ = had_command_reader_ || command_readers > 0;
    if (run_finished_) return nullptr;
    if (have_clock_ && clock_reader_.alive_writers() == 0) {
      return "the vehicle is gone: no live SimClock writer";
    }
    if (had_command_reader_ && command_readers == 0) {
      return "the vehicle is gone: no reader of helix/actuator_command";
    }
    return nullptr;
  }

  // The running simulator silent for kVehicleSilence: it sends a SimClock every step, and every
  // 0.5 s while it waits for a lock-step answer.
  bool vehicle_silent() const {
    return have_clock_ && clock_running_ && Clock::now() - clock_arrived_ > kVehicleSilence;
  }

  // ERROR with the vehicle gone, in failsafe or with gains that do not fit the library; DEGRADED
  // with the vehicle silent, while a request or a plan was refused or nothing can be flown yet;
  // OK otherwise.
  void report() {
    helix::HealthState state = helix::HEALTH_STATE_OK;
    std::string reason;
    if (!controller_) {
      state = library_error_.empty() ? helix::HEALTH_STATE_STARTING : helix::HEALTH_STATE_ERROR;
      reason = library_error_.empty() ? "waiting for the motion library" : library_error_;
    } else if (const char* gone = vehicle_gone()) {
      state = helix::HEALTH_STATE_ERROR;
      reason = gone;
    } else if (controller_->mode() == ctl::ControlMode::kFailsafe) {
      state = helix::HEALTH_STATE_ERROR;
      reason = std::string("FAILSAFE: ") + controller_->output().status.reason.data();
    } else if (vehicle_silent()) {
      state = helix::HEALTH_STATE_DEGRADED;
      reason = "no SimClock for 1 s: the vehicle is silent";
    } else if (!request_error_.empty() || !plan_error_.empty()) {
      state = helix::HEALTH_STATE_DEGRADED;
      reason = !request_error_.empty() ? request_error_ : plan_error_;
    }
    if (health_.update(state, reason)) {
      std::cout << "health " << static_cast<int>(state) << ": " << reason << std::endl;
    }
  }

  Options o_;
  helix::vehicle::VehicleParams params_;
  ctl::GainSchedule gains_;
  ctl::LockStepSchedule schedule_;
  hd::Participant participant_;
  hd::HealthReporter health_;
  hd::Reader<helix::MotionLibraryPubSubType> library_reader_;
  hd::Reader<helix::PlannedTrajectoryPubSubType> plan_reader_;
  hd::Reader<helix::ControlModeRequestPubSubType> request_reader_;
  hd::Reader<helix::SimClockPubSubType> clock_reader_;
  std::optional<hd::Reader<helix::StateEstimatePubSubType>> estimate_reader_;
  std::optional<hd::Reader<helix::VehicleStatePubSubType>> truth_reader_;
  hd::Writer<helix::ActuatorCommandPubSubType> command_writer_;
  hd::Writer<helix::TrackingStatusPubSubType> status_writer_;
  std::unique_ptr<helix::library::MotionLibrary> library_;
  std::unique_ptr<ctl::TrackingController> controller_;
  std::optional<helix::PlannedTrajectory> plan_;
  ctl::VehicleEstimate state_;
  hc::ControlContext ctx_;
  helix::StateEstimate estimate_sample_;
  helix::VehicleState truth_sample_;
  helix::ActuatorCommand command_;
  helix::TrackingStatus status_;
  std::string library_error_, plan_error_, request_error_, run_id_;
  bool have_clock_ = false, warned_ = false, engaged_ = true;
  std::uint64_t state_step_ = 0;  // SimClock.step of the state held
  bool fresh_state_ = false;      // a state arrived since the last answer (free-running)
  Clock::time_point last_answer_{};
  bool answered_any_ = false;                          // lock-step: a step was answered in this run
  bool had_command_reader_ = false;                    // a reader of the commands was matched once
  bool run_finished_ = false, clock_running_ = false;  // the last SimClock's run state
  double clock_time_ = 0.0;
  Clock::time_point clock_arrived_{};
  std::uint64_t sequence_ = 0;
};
void declare_options(CLI::App& app, Options& o) {
  hd::add_vehicle_service_options(app, o, "Vehicle controlled");
  app.add_option("--gains", o.gains, "Gains file of the library (helix controller gains --out)")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--vehicle", o.vehicle, "Vehicle data file (YAML)")->capture_default_str();
  app.add_option("--state-source", o.state_source,
                 "estimate (helix/state_estimate) | truth (helix/vehicle_state, for tests)")
      ->check(CLI::IsMember({"estimate", "truth"}))
      ->capture_default_str();
  app.add_flag("--lock-step", o.lock_step,
               "Answer each SimClock step once (idl/control.idl), with the state of that step");
  app.add_option("--engage", o.engage,
                 "Mode to enter unattended once possible (none | trim_hold | tracking)")
      ->check(CLI::IsMember({"none", "trim_hold", "tracking"}))
      ->capture_default_str();
  app.add_option("--lockstep-wait", o.lockstep_wait,
                 "Lock-step: wall seconds to wait for the state of step k after SimClock k")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
}

int run(Options& o) {
  ControllerService service(o, helix::vehicle::load_vehicle_file(o.vehicle),
                            ctl::load_gain_schedule(o.gains));
  return service.run();
}

}  // namespace

int main(int argc, char** argv) {
  return hd::service_main<Options>(
      argc, argv, "helix-controller",
      "helix-controller: the tracking controller (section IV-B) of one vehicle", declare_options,
      run);
}
