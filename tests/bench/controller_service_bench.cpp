// StateEstimate -> ActuatorCommand latency of helix-controller over DDS on loopback, in the
// lock-step protocol: this process plays the motion library (the control-test trims, gains
// designed here), the simulator's clock and the estimator; for each step k it publishes SimClock
// k, then the StateEstimate of step k (level_20 flown north, slightly perturbed) and times that
// write to the arrival of the ActuatorCommand answering step k, one step in flight at a time.
// The controller holds the trim (--engage trim_hold). Prints p50, p99 and the maximum.
// With --security DIR (deploy/security/make-security.sh) every participant is secure, each role
// as its own identity: the price of DDS-Security on the control loop's latency.
// Run: helix_bench_controller_service [steps] [--security DIR] (default 3000, plain).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "common_convert.hpp"
#include "controlPubSubTypes.h"
#include "control_convert.hpp"
#include "control_fixtures.hpp"
#include "helix_dds/endpoints.hpp"
#include "helix_dds/wall_clock.hpp"
#include "libraryPubSubTypes.h"
#include "library_convert.hpp"
#include "process.hpp"
#include "service_latency.hpp"
#include "simPubSubTypes.h"
#include "vehiclePubSubTypes.h"

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;
namespace hc = helix::convert;
namespace hd = helix::dds;

int main(int argc, char** argv) {
  const helix::bench::ServiceBench bench(argc, argv, 3000, 171);
  const std::string security = argc > 3 && std::string(argv[2]) == "--security" ? argv[3] : "";
  auto env = bench.env;
  if (!security.empty()) env["HELIX_SECURITY_DIR"] = security;
  const auto& lib = helix::control::test::trims();
  const std::string gains = (std::filesystem::temp_directory_path() /
                             ("helix-controller-bench-" + std::to_string(getpid()) + ".gains.yaml"))
                                .string();
  helix::control::save_gain_schedule(helix::control::test::gains(), gains);
  const helix::library::Trim* trim = nullptr;
  for (const auto& t : lib.trims) {
    if (t.name == "level_20") trim = &t;
  }
  helix::test::Process controller({HELIX_CONTROLLER_PATH, "--gains", gains, "--lock-step",
                                   "--engage", "trim_hold", "--lockstep-wait", "1"},
                                  env);
  // One participant per role, so that each runs as its own identity when secure.
  hd::Participant server =
      helix::bench::participant_on(bench.domain, "helix-library-server/controller-bench", security);
  hd::Participant sim =
      helix::bench::participant_on(bench.domain, "helix-sim/controller-bench", security);
  hd::Participant estimator =
      helix::bench::participant_on(bench.domain, "helix-estimator/controller-bench", security);
  hd::Writer<helix::MotionLibraryPubSubType> library(server, helix::TOPIC_MOTION_LIBRARY);
  hd::Writer<helix::SimClockPubSubType> clock(sim, helix::TOPIC_SIM_CLOCK);
  hd::Writer<helix::StateEstimatePubSubType> estimates(estimator, helix::TOPIC_STATE_ESTIMATE);
  hd::Reader<helix::ActuatorCommandPubSubType> commands(sim, helix::TOPIC_ACTUATOR_COMMAND);
  library.write(hc::to_idl(lib));
  if (!clock.wait_for_matched(1, 30s) || !estimates.wait_for_matched(1, 30s) ||
      !commands.wait_for_matched(1, 30s) || !controller.wait_for_output("using library", 30s)) {
    std::printf("helix_bench_controller_service: helix-controller did not match\n%s",
                controller.output().c_str());
    return 1;
  }
  std::this_thread::sleep_for(300ms);
  std::vector<double> latency;
  helix::ActuatorCommand command;
  helix::control::ControlMode last_mode{};
  for (std::uint64_t k = 0; k < bench.count; ++k) {
    const double t = 0.02 * static_cast<double>(k);
    helix::SimClock c;
    c.schema_version(helix::SCHEMA_VERSION);
    c.run_id("controller-bench");
    c.step(k);
    c.stamp(hc::to_idl_time(t));
    c.step_period(0.02);
    c.lock_step(true);
    c.state(helix::SIM_RUN_STATE_RUNNING);
    c.wall_stamp(hd::wall_clock_now());
    clock.write(c);
    helix::StateEstimate e;
    e.schema_version(helix::SCHEMA_VERSION);
    e.vehicle_id("lynx-1");
    e.stamp(hc::to_idl_time(t));
    e.sim_step(k);
    e.sequence_number(k);
    e.status(helix::ESTIMATOR_STATUS_VALID);
    const helix::kinematics::Vec3<double> v = trim->v_ned();
    e.r_ned(hc::to_idl(helix::kinematics::Vec3<double>(v * t)));
    e.v_ned(hc::to_idl(v));
    e.v_body(hc::to_idl(trim->v_body));
    e.omega_body(hc::to_idl(trim->omega_body));
    auto attitude = trim->attitude;
    attitude.phi += 0.01 * std::sin(t);
    e.attitude(hc::to_idl(attitude));
    e.load_factor(1.0);
    const auto start = Clock::now();
    estimates.write(e);
    bool answered = false;
    while (!answered && Clock::now() - start < 5s) {
      answered = commands.take(command, 100ms) && command.sim_step() == k;
    }
    if (!answered) {
      std::printf("no command for step %llu\n%s", static_cast<unsigned long long>(k),
                  controller.output().c_str());
      return 1;
    }
    latency.push_back(std::chrono::duration<double>(Clock::now() - start).count() * 1e6);
    last_mode = hc::from_idl(command.control_mode());
  }
  const helix::bench::Percentiles p = helix::bench::percentiles(latency);
  std::printf(
      "StateEstimate -> ActuatorCommand over DDS (%s, loopback, lock-step, %zu steps, last mode "
      "%s): p50 %.0f us, p99 %.0f us, max %.0f us\n",
      security.empty() ? "plain" : "DDS-Security", p.count, helix::control::to_string(last_mode),
      p.p50, p.p99, p.max);
  controller.terminate();
  std::filesystem::remove(gains);
  return controller.wait(10s) == 0 ? 0 : 1;
}
