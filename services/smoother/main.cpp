// helix-smoother: compatibilizes way-point paths (section III) in hard real time. It takes
// the motion library from helix-library-server (durable topic: the current revision arrives
// whenever the server runs), answers every PathRequest with a PlanReply (ACCEPTED, or REJECTED
// with the reason), publishes each accepted plan as the vehicle's PlannedTrajectory (durable,
// keyed by vehicle, at most MAX_VEHICLES vehicles) and publishes its heartbeat. With
// --plan-store, accepted plans are also stored on disk and republished at start, so a restart
// (kill -9 included) does not lose the plan a vehicle flies.
#include <chrono>
#include <iostream>
#include <memory>
#include <optional>
#include <set>
#include <string>

#include "config/atomic_file.hpp"
#include "helix_dds/cli_options.hpp"
#include "helix_dds/endpoints.hpp"
#include "helix_dds/health_reporter.hpp"
#include "helix_dds/service_main.hpp"
#include "helix_dds/shutdown.hpp"
#include "helix_dds/wall_clock.hpp"
#include "libraryPubSubTypes.h"
#include "library_convert.hpp"
#include "mission_convert.hpp"
#include "plan_convert.hpp"
#include "plan_store.hpp"
#include "planningPubSubTypes.h"

namespace {

namespace hd = helix::dds;
namespace hc = helix::convert;

struct Options {
  hd::DdsCliOptions dds;
  std::string library_id;  // empty: the first library received
  std::string plan_store;  // folder of the stored plans; empty: none
  helix::smoother::Capacities capacities;
};

class SmootherService {
 public:
  explicit SmootherService(const Options& options)
      : options_(options),
        participant_(hd::participant_options(options.dds, "helix-smoother")),
        health_(participant_, "helix-smoother", ""),
        library_reader_(participant_, helix::TOPIC_MOTION_LIBRARY),
        request_reader_(participant_, helix::TOPIC_PATH_REQUEST),
        plan_writer_(participant_, helix::TOPIC_PLANNED_TRAJECTORY),
        reply_writer_(participant_, helix::TOPIC_PLAN_REPLY) {
    if (!options.plan_store.empty()) store_.emplace(options.plan_store);
  }

  int run() {
    if (store_) republish();
    health_.set_state(helix::HEALTH_STATE_DEGRADED, "waiting for a motion library");
    std::cout << "helix-smoother on domain " << participant_.domain_id()
              << ": waiting for a motion library" << std::endl;
    helix::MotionLibrary library_sample;
    helix::PathRequest request;
    while (!hd::wait_for_shutdown(std::chrono::milliseconds(10))) {
      while (library_reader_.take(library_sample)) {
        adopt(library_sample);
      }
      while (request_reader_.take(request)) {
        answer(request);
      }
    }
    return 0;
  }

 private:
  // A new library (or revision): index it and preallocate, outside the real-time path.
  void adopt(const helix::MotionLibrary& sample) {
    if (!options_.library_id.empty() && sample.library_id().to_string() != options_.library_id) {
      return;
    }
    try {
      auto library = std::make_unique<helix::library::MotionLibrary>(hc::from_idl(sample));
      auto smoother = std::make_unique<helix::smoother::Smoother>(*library, options_.capacities);
      smoother_ = std::move(smoother);
      library_ = std::move(library);
      health_.set_state(helix::HEALTH_STATE_OK);
      std::cout << "using library '" << library_->library_id << "' revision " << library_->revision
                << " (" << library_->trims.size() << " trims, " << library_->maneuvers.size()
                << " maneuvers)" << std::endl;
    } catch (const std::exception& error) {
      health_.set_state(library_ ? helix::HEALTH_STATE_OK : helix::HEALTH_STATE_DEGRADED,
                        std::string("motion library refused: ") + error.what());
    }
  }

  void answer(const helix::PathRequest& request) {
    const auto start = std::chrono::steady_clock::now();
    const auto elapsed = [&start] {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    const auto asked =
        hc::mission_from_idl(request, library_.get(), options_.capacities.max_waypoints);
    helix::PlanReply reply;
    if (!asked.ok()) {
      reply = hc::rejected_reply(request, asked.reason, elapsed(), hd::wall_clock_now());
    } else if (!smoother_->plan(asked.mission.mission(), asked.mission.options).ok()) {
      reply = hc::rejected_reply(request, smoother_->status().reason.data(), elapsed(),
                                 hd::wall_clock_now());
    } else {
      reply = publish(request, elapsed());
    }
    try {
      reply_writer_.write(reply);
    } catch (const hd::DdsError& error) {
      health_.set_state(helix::HEALTH_STATE_DEGRADED, error.what());
    }
    std::cout << "request " << request.request_id() << " of '" << request.requester().to_string()
              << "' for '" << request.vehicle_id().to_string()
              << "': " << (reply.status() == helix::PLAN_STATUS_ACCEPTED ? "accepted" : "rejected")
              << (reply.reason().empty() ? "" : " (" + reply.reason() + ")") << ", "
              << reply.sample_count() << " samples" << std::endl;
  }

  // The stored plans, again the vehicles' durable samples (before any request is answered).
  void republish() {
    std::vector<std::string> problems;
    std::size_t count = 0;
    for (const auto& plan : store_->load(problems)) {
      if (vehicles_.size() >= helix::MAX_VEHICLES) {
        problems.push_back(store_->path_of(plan.vehicle_id().to_string()) +
                           ": beyond MAX_VEHICLES stored plans, not republished");
        continue;
      }
      plan_writer_.write(plan);
      vehicles_.insert(plan.vehicle_id().to_string());
      ++count;
    }
    for (const auto& problem : problems) {
      std::cerr << "helix-smoother: plan store: " << problem << std::endl;
    }
    std::cout << "republished " << count << " stored plan" << (count == 1 ? "" : "s") << " from "
              << store_->folder() << std::endl;
  }

  // The accepted plan as the vehicle's durable sample, unless that would exceed the vehicles
  // the writer holds (a full history is an answered rejection, not an exit).
  helix::PlanReply publish(const helix::PathRequest& request, double compute_time) {
    const std::string vehicle = request.vehicle_id().to_string();
    if (!vehicles_.contains(vehicle) && vehicles_.size() >= helix::MAX_VEHICLES) {
      return hc::rejected_reply(
          request,
          "helix-smoother holds the plans of " + std::to_string(helix::MAX_VEHICLES) +
              " vehicles (MAX_VEHICLES): no room for vehicle '" + vehicle + "'",
          compute_time, hd::wall_clock_now());
    }
    const auto plan =
        hc::plan_to_idl(request, *smoother_, *library_, compute_time, hd::wall_clock_now());
    try {
      plan_writer_.write(plan);
    } catch (const hd::DdsError& error) {
      return hc::rejected_reply(request, std::string("the plan was not published: ") + error.what(),
                                compute_time, hd::wall_clock_now());
    }
    vehicles_.insert(vehicle);
    if (store_) {
      try {
        store_->save(plan);
      } catch (const helix::config::FileError& error) {
        // Published, so flown; only a restart would lose it: said on health, not refused.
        health_.set_state(helix::HEALTH_STATE_DEGRADED, std::string("plan store: ") + error.what());
        std::cerr << "helix-smoother: plan store: " << error.what() << std::endl;
      }
    }
    return hc::accepted_reply(plan, hd::wall_clock_now());
  }

  Options options_;
  hd::Participant participant_;
  hd::HealthReporter health_;
  hd::Reader<helix::MotionLibraryPubSubType> library_reader_;
  hd::Reader<helix::PathRequestPubSubType> request_reader_;
  hd::Writer<helix::PlannedTrajectoryPubSubType> plan_writer_;
  hd::Writer<helix::PlanReplyPubSubType> reply_writer_;
  std::set<std::string> vehicles_;  // those with a plan in plan_writer_'s history
  std::optional<helix::smoother_service::PlanStore> store_;
  std::unique_ptr<helix::library::MotionLibrary> library_;
  std::unique_ptr<helix::smoother::Smoother> smoother_;
};

void declare_options(CLI::App& app, Options& options) {
  hd::add_dds_options(app, options.dds);
  app.add_option("--library-id", options.library_id, "Library to plan with (default: any)");
  app.add_option("--plan-store", options.plan_store,
                 "Folder where accepted plans are kept and republished from at start");
  app.add_option("--max-waypoints", options.capacities.max_waypoints, "Capacity: way-points");
  app.add_option("--max-samples", options.capacities.max_samples, "Capacity: goal samples");
}

int run(Options& options) {
  SmootherService service(options);
  return service.run();
}

}  // namespace

int main(int argc, char** argv) {
  return hd::service_main<Options>(
      argc, argv, "helix-smoother",
      "helix-smoother: way-point paths compatibilized with the motion library", declare_options,
      run);
}
