// Test probe for helix-controller over real DDS: measures, independently of the controller, the
// truth's distance to the planned path (brute force over every segment of the plan's goal
// samples) while the controller says TRACKING, until its status says trajectory_complete (and
// per period of tracking: the goal sample it starts from, as the controller's status says, and
// the distance at its start, its maximum, and how many steps it took to come within 3 m for good);
// then
// how many sim steps after the last StateEstimate the first FAILSAFE ActuatorCommand answers.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

#include "controlPubSubTypes.h"
#include "helix_dds/cli_options.hpp"
#include "helix_dds/endpoints.hpp"
#include "planningPubSubTypes.h"
#include "vehiclePubSubTypes.h"

namespace {

namespace hd = helix::dds;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

struct P {
  double x, y, z;
};

constexpr double kStepPeriod = 0.02;  // s, the simulator's default 50 Hz

double seconds(const helix::Time& t) { return t.sec() + 1e-9 * t.nanosec(); }

// Distance from `r` to the polyline through `path` (every segment tried).
double distance_to_path(const std::vector<P>& path, const P& r) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const P& a = path[i];
    const P& b = path[i + 1];
    const double dx = b.x - a.x, dy = b.y - a.y, dz = b.z - a.z;
    const double l2 = dx * dx + dy * dy + dz * dz;
    double s = l2 > 0.0 ? ((r.x - a.x) * dx + (r.y - a.y) * dy + (r.z - a.z) * dz) / l2 : 0.0;
    s = std::fmax(0.0, std::fmin(1.0, s));
    const double ex = a.x + s * dx - r.x, ey = a.y + s * dy - r.y, ez = a.z + s * dz - r.z;
    best = std::fmin(best, std::sqrt(ex * ex + ey * ey + ez * ez));
  }
  return best;
}

int run(const std::string& vehicle_id, double timeout) {
  // Domain, QoS file and participant profile from the environment, as every service.
  hd::Participant participant(hd::participant_options(hd::DdsCliOptions{}, "controller-probe"));
  hd::Reader<helix::PlannedTrajectoryPubSubType> plans(participant,
                                                       helix::TOPIC_PLANNED_TRAJECTORY);
  hd::Reader<helix::TrackingStatusPubSubType> statuses(participant, helix::TOPIC_TRACKING_STATUS);
  hd::Reader<helix::VehicleStatePubSubType> truths(participant, helix::TOPIC_VEHICLE_STATE);
  hd::Reader<helix::StateEstimatePubSubType> estimates(participant, helix::TOPIC_STATE_ESTIMATE);
  hd::Reader<helix::ActuatorCommandPubSubType> commands(participant, helix::TOPIC_ACTUATOR_COMMAND);
  std::cout << "probe ready" << std::endl;
  const auto deadline = Clock::now() + std::chrono::milliseconds(static_cast<long>(timeout * 1e3));
  std::vector<P> path;
  bool tracking = false, complete = false;
  double max_error = 0.0, sum2 = 0.0;
  std::size_t n = 0;
  std::uint64_t complete_step = 0, last_estimate = 0;
  // The period of tracking under way: from the step its request was echoed at; its first
  // update's closest point, its distances at the start and at most, and the last step the truth
  // was 3 m or more off the plan (from the next on it stayed within).
  constexpr double kWithin = 3.0;  // m
  std::uint64_t period_step = 0, last_off = 0;
  bool period_open = false, period_reported = false, period_first = true;
  double period_start = 0.0, period_max = 0.0;
  const auto close_period = [&](std::uint64_t step) {
    if (!period_open) return;
    period_open = false;
    std::printf(
        "tracking steps %llu-%llu: distance to the plan %.3f m at the start, max %.3f m, "
        "within %.0f m from %llu steps on\n",
        static_cast<unsigned long long>(period_step), static_cast<unsigned long long>(step),
        period_start, period_max, kWithin,
        static_cast<unsigned long long>(last_off > period_step ? last_off + 1 - period_step : 0));
    std::fflush(stdout);
  };
  helix::PlannedTrajectory plan;
  helix::TrackingStatus status;
  helix::VehicleState truth;
  helix::StateEstimate estimate;
  helix::ActuatorCommand command;
  while (Clock::now() < deadline) {
    if (plans.take(plan) && plan.vehicle_id().to_string() == vehicle_id) {
      path.clear();
      for (const auto& g : plan.samples())
        path.push_back({g.r_ned().x(), g.r_ned().y(), g.r_ned().z()});
    }
    while (statuses.take(status)) {
      if (status.vehicle_id().to_string() != vehicle_id) continue;
      const bool was_tracking = tracking;
      tracking = status.control_mode() == helix::CONTROL_MODE_TRACKING;
      if (tracking && !was_tracking) {
        period_open = true;
        period_reported = false;
        period_first = true;
        period_step = status.sim_step();
        period_max = 0.0;
        last_off = 0;
      } else if (!tracking && was_tracking) {
        close_period(status.sim_step());
      }
      // The echo of the request carries the last period's closest point: the first update after
      // it says where tracking starts.
      if (tracking && !period_reported && status.sim_step() > period_step) {
        period_reported = true;
        std::printf("tracking from goal sample %lu (goal t %.2f s) at step %llu\n",
                    static_cast<unsigned long>(status.closest_index()), status.goal_t(),
                    static_cast<unsigned long long>(status.sim_step()));
        std::fflush(stdout);
      }
      if (status.trajectory_complete() && !complete) {
        complete = true;
        complete_step = status.sim_step();
        close_period(complete_step);
        std::printf(
            "trajectory complete at step %llu: distance to the plan max %.3f m, rms %.3f m "
            "over %zu truth samples\n",
            static_cast<unsigned long long>(complete_step), max_error,
            n > 0 ? std::sqrt(sum2 / static_cast<double>(n)) : -1.0, n);
        std::fflush(stdout);
      }
    }
    while (truths.take(truth)) {
      if (truth.vehicle_id().to_string() != vehicle_id || !tracking || complete || path.empty()) {
        continue;
      }
      const double d =
          distance_to_path(path, {truth.r_ned().x(), truth.r_ned().y(), truth.r_ned().z()});
      max_error = std::fmax(max_error, d);
      sum2 += d * d;
      ++n;
      if (period_first) period_start = d;
      period_first = false;
      period_max = std::fmax(period_max, d);
      if (d >= kWithin) last_off = truth.sim_step();
    }
    while (estimates.take(estimate)) {
      if (estimate.vehicle_id().to_string() == vehicle_id) {
        last_estimate = std::max(last_estimate, estimate.sim_step());
      }
    }
    if (commands.take(command, 2ms) && complete && command.vehicle_id().to_string() == vehicle_id &&
        command.control_mode() == helix::CONTROL_MODE_FAILSAFE) {
      while (estimates.take(estimate)) {
        if (estimate.vehicle_id().to_string() == vehicle_id) {
          last_estimate = std::max(last_estimate, estimate.sim_step());
        }
      }
      // The estimate the controller held, from the command's own stamps (50 Hz steps): the probe
      // may not have received the last estimate sent before the estimator was killed.
      const double held =
          std::round((seconds(command.stamp()) - seconds(command.estimate_stamp())) / kStepPeriod);
      std::printf(
          "failsafe at step %llu, %llu steps after the last estimate (step %llu), %.0f after the "
          "one the controller held\n",
          static_cast<unsigned long long>(command.sim_step()),
          static_cast<unsigned long long>(command.sim_step() - last_estimate),
          static_cast<unsigned long long>(last_estimate), held);
      return 0;
    }
  }
  std::cerr << "controller-probe: timed out (" << (complete ? "no failsafe" : "not complete") << ")"
            << std::endl;
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc > 1 ? argv[1] : "lynx-1", argc > 2 ? std::stod(argv[2]) : 60.0);
  } catch (const std::exception& e) {
    std::cerr << "controller-probe: " << e.what() << std::endl;
    return 1;
  }
}
