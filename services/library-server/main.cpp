// helix-library-server: serves a motion library (section II) on TOPIC_MOTION_LIBRARY
// (durable: late joiners get the current revision) and grows it on request: trims and
// maneuvers asked for on TOPIC_PRIMITIVE_REQUEST are solved on a worker thread, so solving
// never blocks publishing or heartbeats; each outcome is answered on TOPIC_PRIMITIVE_REPLY,
// within --solve-timeout of the request's arrival (a maneuver not solved by then: FAILED).
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>

#include "builder/library_build.hpp"
#include "builder/library_definition.hpp"
#include "builder/library_edit.hpp"
#include "common_convert.hpp"
#include "helix_dds/cli_options.hpp"
#include "helix_dds/endpoints.hpp"
#include "helix_dds/health_reporter.hpp"
#include "helix_dds/service_main.hpp"
#include "helix_dds/shutdown.hpp"
#include "library/library_file.hpp"
#include "libraryPubSubTypes.h"
#include "library_convert.hpp"
#include "library_runner.hpp"
#include "request_check.hpp"
#include "vehicle/vehicle_file.hpp"

namespace {

namespace hb = helix::builder;
namespace hd = helix::dds;
using Status = hb::EditOutcome::Status;

struct Options {
  hd::DdsCliOptions dds;
  std::string library_file;
  std::string definition;
  std::string vehicle;
  bool save = false;
  int threads = 0;
  double solve_timeout = 300.0;  // s from a request's arrival to its answer, queue included
};

// A request taken off the wire, and the solver's answer to it.
struct Job {
  helix::PrimitiveRequest request;
  helix::library::Trim from;  // copies of the maneuver's trims, taken when accepted
  helix::library::Trim to;
  double n_max = 0.0;  // the request's load-factor limit, else DEFAULT_N_MAX (the library's)
  std::optional<helix::primitives::TrimSolution> trim;
  std::optional<helix::primitives::ManeuverSolution> maneuver;
  double solve_time = 0.0;
  std::chrono::steady_clock::time_point deadline;  // its answer is due (--solve-timeout)
  std::string late;  // why it was answered FAILED for the time limit, "" when it was not
};

std::string number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

std::string seconds(double s) { return number(s) + " s"; }

helix::PrimitiveReplyStatus to_reply_status(Status s) {
  switch (s) {
    case Status::kDone:
      return helix::PRIMITIVE_REPLY_STATUS_DONE;
    case Status::kAlreadyPresent:
      return helix::PRIMITIVE_REPLY_STATUS_ALREADY_PRESENT;
    case Status::kRejected:
      return helix::PRIMITIVE_REPLY_STATUS_REJECTED;
    case Status::kFailed:
      return helix::PRIMITIVE_REPLY_STATUS_FAILED;
  }
  return helix::PRIMITIVE_REPLY_STATUS_FAILED;
}

class LibraryServer {
 public:
  LibraryServer(const Options& options, helix::library::MotionLibrary library,
                helix::vehicle::VehicleParams params)
      : options_(options),
        library_(std::move(library)),
        params_(std::move(params)),
        participant_(hd::participant_options(options.dds, "helix-library-server")),
        health_(participant_, "helix-library-server/" + library_.library_id, ""),
        library_writer_(participant_, helix::TOPIC_MOTION_LIBRARY),
        request_reader_(participant_, helix::TOPIC_PRIMITIVE_REQUEST),
        reply_writer_(participant_, helix::TOPIC_PRIMITIVE_REPLY) {}

  int run() {
    publish();
    health_.set_state(helix::HEALTH_STATE_OK);
    std::cout << "serving '" << library_.library_id << "' revision " << library_.revision << " ("
              << library_.trims.size() << " trims, " << library_.maneuvers.size()
              << " maneuvers) on domain " << participant_.domain_id() << std::endl;
    std::thread worker([this] { solve_loop(); });
    helix::PrimitiveRequest request;
    while (!hd::wait_for_shutdown(std::chrono::milliseconds(20))) {
      while (request_reader_.take(request)) {
        accept(request);
      }
      finish_solved();
    }
    {
      std::lock_guard lock(mutex_);
      stopping_ = true;
    }
    stop_solving_ = true;  // a solve under way ends at its next iteration
    wake_.notify_all();
    worker.join();
    return 0;
  }

 private:
  void publish() { library_writer_.write(helix::convert::to_idl(library_)); }

  void reply(const helix::PrimitiveRequest& r, helix::PrimitiveReplyStatus status, std::uint32_t id,
             const std::string& reason, const helix::library::SolverReport* report = nullptr) {
    helix::PrimitiveReply out;
    out.schema_version(helix::SCHEMA_VERSION);
    out.library_id(r.library_id());
    out.requester(r.requester());
    out.request_id(r.request_id());
    out.status(status);
    out.primitive_kind(r.request_kind() == helix::PRIMITIVE_REQUEST_KIND_ADD_TRIM ||
                               r.request_kind() == helix::PRIMITIVE_REQUEST_KIND_REMOVE_TRIM
                           ? helix::PRIMITIVE_KIND_TRIM
                           : helix::PRIMITIVE_KIND_MANEUVER);
    out.primitive_id(id);
    out.revision(library_.revision);
    out.reason(reason);
    if (report != nullptr) {
      out.solver(helix::convert::to_idl(*report));
    }
    reply_writer_.write(out);
  }

  // Validates on the main thread; solving goes to the worker, edits are applied at once.
  void accept(const helix::PrimitiveRequest& r) {
    if (r.schema_version() != helix::SCHEMA_VERSION) {
      reply(r, helix::PRIMITIVE_REPLY_STATUS_REJECTED, helix::library::kNoId,
            "schema version " + std::to_string(r.schema_version()) + ", this server speaks " +
                std::to_string(helix::SCHEMA_VERSION));
      return;
    }
    if (r.library_id().to_string() != library_.library_id) {
      return;  // another server's library (keyed topic): not ours to answer
    }
    if (r.request_kind() == helix::PRIMITIVE_REQUEST_KIND_REMOVE_TRIM) {
      apply_now(r, hb::remove_trim(library_, r.primitive_id()));
      return;
    }
    if (r.request_kind() == helix::PRIMITIVE_REQUEST_KIND_REMOVE_MANEUVER) {
      apply_now(r, hb::remove_maneuver(library_, r.primitive_id()));
      return;
    }
    const auto check = helix::library_server::check_request(r, library_);
    if (check.status != Status::kDone) {
      reply(r, to_reply_status(check.status), check.primitive_id, check.reason);
      return;
    }
    reply(r, helix::PRIMITIVE_REPLY_STATUS_IN_PROGRESS, helix::library::kNoId, "solving");
    Job job;
    job.request = r;
    if (const auto* t = library_.find_trim(r.from_trim_id())) {
      job.from = *t;
    }
    if (const auto* t = library_.find_trim(r.to_trim_id())) {
      job.to = *t;
    }
    job.n_max = r.n_max() > 0.0 ? r.n_max() : helix::DEFAULT_N_MAX;  // the library's, published
    job.deadline = std::chrono::steady_clock::now() +
                   std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                       std::chrono::duration<double>(options_.solve_timeout));
    {
      std::lock_guard lock(mutex_);
      pending_.push_back(std::move(job));
    }
    wake_.notify_all();
  }

  void apply_now(const helix::PrimitiveRequest& r, const hb::EditOutcome& outcome) {
    if (outcome.status == Status::kDone) {
      changed();
    }
    reply(r, to_reply_status(outcome.status), outcome.primitive_id, outcome.reason);
  }

  void changed() {
    if (options_.save && !options_.library_file.empty()) {
      helix::library::save_library(library_, options_.library_file);
    }
    publish();
  }

  // Worker thread: solves one job at a time; it reads nothing but the job.
  void solve_loop() {
    for (;;) {
      Job job;
      {
        std::unique_lock lock(mutex_);
        wake_.wait(lock, [this] { return stopping_ || !pending_.empty(); });
        if (stopping_) {
          return;
        }
        job = std::move(pending_.front());
        pending_.pop_front();
      }
      const auto start = std::chrono::steady_clock::now();
      if (start >= job.deadline) {
        job.late = "not started within the server's time limit of " +
                   seconds(options_.solve_timeout) +
                   " (--solve-timeout): it waited behind other requests";
        std::lock_guard lock(mutex_);
        solved_.push_back(std::move(job));
        continue;
      }
      try {
        if (job.request.request_kind() == helix::PRIMITIVE_REQUEST_KIND_ADD_TRIM) {
          helix::primitives::TrimRequest request;
          request.name = job.request.name().to_string();
          request.condition = helix::convert::from_idl(job.request.condition());
          job.trim = helix::primitives::solve_trim(params_, request);
        } else {
          // The builder's rules for this pair of trims (Δz = 0 between level trims, Δr·e2 = 0
          // between straight ones, the Δχ retry out of a turn): one code path for both, so an
          // added maneuver keeps the smoother's closure as a built one does.
          hb::LibraryDefinition rules;
          rules.n_max = job.n_max;
          rules.zero_track_change = job.request.zero_track_change();
          helix::primitives::ManeuverOptions base;
          if (job.request.duration_guess() > 0.0) {
            base.initial_duration = job.request.duration_guess();
          }
          if (job.request.max_grid_elements() > 0) {
            base.max_elements = static_cast<int>(job.request.max_grid_elements());
          }
          // Polled before every Ceres iteration: the time limit, and shutdown.
          base.al.stop = [this, deadline = job.deadline] {
            return stop_solving_ || std::chrono::steady_clock::now() >= deadline;
          };
          job.maneuver = hb::solve_maneuver_spec(params_, rules, job.from, job.to, base);
          if (job.maneuver->status == helix::primitives::ManeuverStatus::kStopped &&
              !stop_solving_) {
            job.late = "not solved within the server's time limit of " +
                       seconds(options_.solve_timeout) +
                       " (--solve-timeout): " + job.maneuver->reason;
          }
        }
      } catch (const std::exception& error) {
        helix::primitives::TrimSolution failed;
        failed.status = helix::primitives::TrimStatus::kNotConverged;
        failed.reason = std::string("solver error: ") + error.what();
        job.trim = failed;
        job.maneuver.reset();
      }
      job.solve_time =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::lock_guard lock(mutex_);
      solved_.push_back(std::move(job));
    }
  }

  // Main thread: applies finished jobs to the library, republishes, replies.
  void finish_solved() {
    std::deque<Job> done;
    {
      std::lock_guard lock(mutex_);
      done.swap(solved_);
    }
    for (auto& job : done) {
      if (!job.late.empty()) {
        health_.set_state(
            helix::HEALTH_STATE_OK,
            "request " + std::to_string(job.request.request_id()) + " failed: " + job.late);
        reply(job.request, helix::PRIMITIVE_REPLY_STATUS_FAILED, helix::library::kNoId, job.late);
        continue;
      }
      hb::EditOutcome outcome;
      helix::library::SolverReport report;
      if (job.maneuver) {
        job.maneuver->maneuver.report.solve_time = job.solve_time;
        report = job.maneuver->maneuver.report;
        job.maneuver->maneuver.name = job.request.name().to_string();
        job.maneuver->maneuver.from_trim = job.from.id;
        job.maneuver->maneuver.to_trim = job.to.id;
        outcome = hb::add_maneuver(library_, *job.maneuver);
      } else {
        job.trim->trim.report.solve_time = job.solve_time;
        report = job.trim->trim.report;
        outcome = hb::add_trim(library_, *job.trim, job.request.name().to_string());
      }
      if (outcome.status == Status::kDone) {
        changed();
      } else {
        health_.set_state(
            helix::HEALTH_STATE_OK,
            "request " + std::to_string(job.request.request_id()) + " refused: " + outcome.reason);
      }
      reply(job.request, to_reply_status(outcome.status), outcome.primitive_id, outcome.reason,
            &report);
    }
  }

  Options options_;
  helix::library::MotionLibrary library_;
  helix::vehicle::VehicleParams params_;
  hd::Participant participant_;
  hd::HealthReporter health_;
  hd::Writer<helix::MotionLibraryPubSubType> library_writer_;
  hd::Reader<helix::PrimitiveRequestPubSubType> request_reader_;
  hd::Writer<helix::PrimitiveReplyPubSubType> reply_writer_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<Job> pending_;
  std::deque<Job> solved_;
  bool stopping_ = false;
  std::atomic<bool> stop_solving_{false};
};

void declare_options(CLI::App& app, Options& options) {
  hd::add_dds_options(app, options.dds);
  app.add_option("--library", options.library_file, "Library file to serve")->required();
  app.add_option("--definition", options.definition,
                 "Library definition: build the library file from it when it does not exist")
      ->check(CLI::ExistingFile);
  app.add_option("--vehicle", options.vehicle,
                 "Vehicle data file for new primitives (default: the definition's)")
      ->check(CLI::ExistingFile);
  app.add_flag("--save", options.save, "Write the library file after every change");
  app.add_option("--threads", options.threads, "Threads for a build (default: one per core)");
  app.add_option("--solve-timeout", options.solve_timeout,
                 "Seconds from a request's arrival to its answer; a maneuver not solved by then "
                 "is answered FAILED")
      ->check(CLI::Validator(
          [](const std::string& text) {
            const double v = std::strtod(text.c_str(), nullptr);
            return std::isfinite(v) && v > 0.0
                       ? std::string()
                       : std::string("must be a positive number of seconds");
          },
          "S > 0"))
      ->capture_default_str();
}

int run(Options& options) {
  std::optional<hb::LibraryDefinition> definition;
  if (!options.definition.empty()) {
    definition = hb::load_definition(options.definition);
  }
  const std::string vehicle_file = !options.vehicle.empty()
                                       ? options.vehicle
                                       : (definition ? definition->vehicle_file : std::string());
  if (vehicle_file.empty()) {
    throw std::invalid_argument("--vehicle (or --definition) is needed to solve new primitives");
  }
  auto params = helix::vehicle::load_vehicle_file(vehicle_file);
  helix::library::MotionLibrary library;
  if (std::filesystem::exists(options.library_file)) {
    library = helix::library::load_library(options.library_file);
  } else if (definition) {
    std::cout << "building " << options.library_file << " from " << options.definition << std::endl;
    library =
        helix::services::build_library(*definition, params, params.name, options.threads, nullptr)
            .library;
    helix::library::save_library(library, options.library_file);
  } else {
    throw std::invalid_argument("library file '" + options.library_file +
                                "' does not exist and no --definition was given to build it");
  }
  LibraryServer server(options, std::move(library), std::move(params));
  return server.run();
}

}  // namespace

int main(int argc, char** argv) {
  return hd::service_main<Options>(
      argc, argv, "helix-library-server",
      "helix-library-server: serves a motion library over DDS and grows it on request",
      declare_options, run);
}
