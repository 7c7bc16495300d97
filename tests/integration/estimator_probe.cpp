// Test probe for helix-estimator over real DDS, standing in for the controller of the lock-step
// loop: answers SimClock step k only once the StateEstimate of step k has arrived, with the
// command of the evaluation's test pilot (libcore/evaluation, flown on the received truth) over
// the manoeuvring scenario; compares every estimate with the truth of its step against its own
// covariance (found by label); then stops answering and times the estimator's health.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <string>
#include <thread>

#include "common_convert.hpp"
#include "controlPubSubTypes.h"
#include "evaluation/test_pilot.hpp"
#include "healthPubSubTypes.h"
#include "helix_dds/cli_options.hpp"
#include "helix_dds/endpoints.hpp"
#include "simPubSubTypes.h"
#include "vehicle/vehicle_file.hpp"
#include "vehiclePubSubTypes.h"

namespace {

namespace hd = helix::dds;
namespace hc = helix::convert;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

struct Options : hd::VehicleServiceOptions {
  std::uint64_t steps = 3000;
  double timeout = 30.0;      // s without progress
  double watch_health = 0.0;  // s to watch the estimator's health after the last answer
};

double seconds(const helix::Time& t) { return t.sec() + t.nanosec() * 1e-9; }
double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

helix::sim::Truth truth_of(const helix::VehicleState& s) {
  helix::sim::Truth t;
  t.time = seconds(s.stamp());
  t.state.v_body = hc::from_idl(s.v_body());
  t.state.omega_body = hc::from_idl(s.omega_body());
  t.state.attitude = hc::from_idl(s.attitude());
  t.state.r_ned = hc::from_idl(s.r_ned());
  return t;
}

// Error / sigma of the labelled states, per label.
struct Axis {
  const char* label;
  int within = 0;
  int count = 0;
  double worst = 0.0;  // in sigmas
};

double value_of(const helix::VehicleState& t, const helix::StateEstimate& e, const std::string& l,
                double* estimate) {
  const auto pick = [&](const helix::Vec3& a, const helix::Vec3& b, char c) {
    *estimate = c == 'x' ? b.x() : c == 'y' ? b.y() : b.z();
    return c == 'x' ? a.x() : c == 'y' ? a.y() : a.z();
  };
  if (l.rfind("r_ned.", 0) == 0) return pick(t.r_ned(), e.r_ned(), l.back());
  if (l.rfind("v_ned.", 0) == 0) return pick(t.v_ned(), e.v_ned(), l.back());
  const auto angle = [&](double a, double b) {
    *estimate = b;
    return a;
  };
  if (l == "attitude.phi") return angle(t.attitude().phi(), e.attitude().phi());
  if (l == "attitude.theta") return angle(t.attitude().theta(), e.attitude().theta());
  return angle(t.attitude().psi(), e.attitude().psi());
}

int run(const Options& o) {
  const auto params =
      helix::vehicle::load_vehicle_file(std::string(HELIX_VEHICLE_DATA_DIR) + "/lynx.yaml");
  const helix::evaluation::TestPilot pilot(params, helix::evaluation::manoeuvring_scenario(), 0.02);
  hd::Participant participant(hd::participant_options(o.dds, "estimator-probe"));
  hd::Reader<helix::SimClockPubSubType> clocks(participant, helix::TOPIC_SIM_CLOCK);
  hd::Reader<helix::VehicleStatePubSubType> states(participant, helix::TOPIC_VEHICLE_STATE);
  hd::Reader<helix::StateEstimatePubSubType> estimates(participant, helix::TOPIC_STATE_ESTIMATE);
  hd::Reader<helix::HealthPubSubType> health(participant, helix::TOPIC_HEALTH);
  if (!clocks.wait_for_matched(1, 30s) || !states.wait_for_matched(1, 30s) ||
      !estimates.wait_for_matched(1, 30s)) {
    std::cerr << "estimator-probe: no helix-sim and helix-estimator within 30 s" << std::endl;
    return 1;
  }
  std::this_thread::sleep_for(200ms);
  hd::Writer<helix::ActuatorCommandPubSubType> commands(participant, helix::TOPIC_ACTUATOR_COMMAND);
  std::cout << "probe ready" << std::endl;
  std::map<std::uint64_t, helix::VehicleState> truth;
  std::map<std::uint64_t, helix::StateEstimate> estimate;
  std::map<std::uint64_t, bool> ticks;
  std::uint64_t next = 0;
  auto last_progress = Clock::now();
  const auto started = Clock::now();
  helix::SimClock clock;
  helix::VehicleState s;
  helix::StateEstimate e;
  while (next < o.steps) {
    // Block on what step `next` still lacks (its estimate comes last).
    if (ticks.count(next) && truth.count(next)) {
      if (estimates.take(e, 1ms) && e.vehicle_id().to_string() == o.vehicle_id) {
        estimate[e.sim_step()] = e;
      }
    } else if (clocks.take(clock, 1ms) && clock.state() == helix::SIM_RUN_STATE_RUNNING) {
      ticks[clock.step()] = true;
    }
    while (clocks.take(clock)) {
      if (clock.state() == helix::SIM_RUN_STATE_RUNNING) ticks[clock.step()] = true;
    }
    while (states.take(s)) {
      if (s.vehicle_id().to_string() == o.vehicle_id) truth[s.sim_step()] = s;
    }
    while (estimates.take(e)) {
      if (e.vehicle_id().to_string() == o.vehicle_id) estimate[e.sim_step()] = e;
    }
    if (ticks.count(next) && truth.count(next) && estimate.count(next)) {
      const helix::sim::Truth t = truth_of(truth[next]);
      const auto u = pilot.command(t.time, t);
      helix::ActuatorCommand c;
      c.schema_version(helix::SCHEMA_VERSION);
      c.vehicle_id(o.vehicle_id);
      c.stamp(truth[next].stamp());
      c.sequence_number(next);
      c.sim_step(next);
      c.estimate_stamp(estimate[next].stamp());
      c.control_mode(helix::CONTROL_MODE_TRACKING);
      c.controls(hc::to_idl(u));
      commands.write(c);
      ++next;
      last_progress = Clock::now();
    }
    if (since(last_progress) > o.timeout) {
      std::cerr << "estimator-probe: no progress for " << o.timeout << " s at step " << next
                << " (truth " << truth.size() << ", estimates " << estimate.size() << ")"
                << std::endl;
      return 1;
    }
  }
  const double wall = since(started);
  std::printf(
      "lock-step with the estimator in the loop: %llu steps in %.2f s wall (%.0f steps/s)\n",
      static_cast<unsigned long long>(next), wall, next / wall);
  // Estimate against truth, per labelled axis, over the steps the estimate was usable.
  Axis axes[] = {{"r_ned.x"}, {"r_ned.y"},      {"r_ned.z"},        {"v_ned.x"},     {"v_ned.y"},
                 {"v_ned.z"}, {"attitude.phi"}, {"attitude.theta"}, {"attitude.psi"}};
  int usable = 0, initialising = 0;
  for (const auto& [k, est] : estimate) {
    if (!truth.count(k)) continue;
    if (est.status() != helix::ESTIMATOR_STATUS_VALID &&
        est.status() != helix::ESTIMATOR_STATUS_DEGRADED) {
      ++initialising;
      continue;
    }
    ++usable;
    const int n = static_cast<int>(est.n());
    for (Axis& a : axes) {
      int i = 0;
      while (i < n && est.covariance_labels()[static_cast<std::size_t>(i)].to_string() != a.label)
        ++i;
      if (i == n) {
        std::printf("label %s missing\n", a.label);
        return 1;
      }
      double guess = 0.0;
      double err = value_of(truth[k], est, a.label, &guess) - guess;
      if (a.label[0] == 'a') err = std::remainder(err, 2 * M_PI);
      const double sigma = std::sqrt(est.covariance()[static_cast<std::size_t>(i * n + i)]);
      const double ratio = std::abs(err) / sigma;
      a.within += ratio <= 3.0;
      ++a.count;
      a.worst = std::max(a.worst, ratio);
    }
  }
  std::printf("estimates: %d usable, %d initialising\n", usable, initialising);
  for (const Axis& a : axes) {
    std::printf("  %-15s within 3 sigma %6.2f %%, worst %.2f sigma\n", a.label,
                100.0 * a.within / std::max(a.count, 1), a.worst);
  }
  if (o.watch_health <= 0.0) return 0;
  // Stop answering: the sim waits, the sensor streams stop; then the test kills it.
  std::cout << "stopped answering" << std::endl;
  const auto stopped = Clock::now();
  const std::string service = "helix-estimator/" + o.vehicle_id;
  double degraded = -1.0, error = -1.0;
  helix::Health h;
  while (since(stopped) < o.watch_health && (degraded < 0 || error < 0)) {
    if (!health.take(h, 20ms) || h.service().to_string() != service) continue;
    if (h.state() == helix::HEALTH_STATE_DEGRADED && degraded < 0) {
      degraded = since(stopped);
      std::printf("health DEGRADED %.2f s after the last sample: %s\n", degraded,
                  h.last_error().c_str());
    }
    if (h.state() == helix::HEALTH_STATE_ERROR && error < 0) {
      error = since(stopped);
      std::printf("health ERROR %.2f s after the last sample: %s\n", error, h.last_error().c_str());
    }
  }
  std::cout << "watch done" << std::endl;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"estimator-probe: the controller's seat in a lock-step loop with helix-estimator"};
  Options o;
  hd::add_vehicle_service_options(app, o, "Vehicle whose estimates are checked");
  app.add_option("--steps", o.steps, "Steps to answer");
  app.add_option("--timeout", o.timeout, "s without progress");
  app.add_option("--watch-health", o.watch_health, "s to time the estimator's health afterwards");
  try {
    app.parse(argc, argv);
    return run(o);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "estimator-probe: " << e.what() << std::endl;
    return 1;
  }
}
