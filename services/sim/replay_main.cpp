// helix-replay: plays a recording back onto its topics (--recording RUN.mcap: every recorded
// sample as it was, services/record/replayer.hpp), or a flight log (--log, flight_log.hpp) on the
// vehicle topics, as a real-vehicle bridge would: truth plus noise-free sensor samples; both with
// the vehicle contract's QoS.
#include <chrono>
#include <cmath>
#include <iostream>
#include <thread>

#include "common_convert.hpp"
#include "helix_dds/cli_options.hpp"
#include "helix_dds/endpoints.hpp"
#include "helix_dds/health_reporter.hpp"
#include "helix_dds/service_main.hpp"
#include "helix_dds/shutdown.hpp"
#include "replayer.hpp"
#include "sim/flight_log.hpp"
#include "vehicle/atmosphere.hpp"
#include "vehiclePubSubTypes.h"
#include "vehicle_convert.hpp"
#include "vehicle_writers.hpp"

namespace {

namespace hd = helix::dds;
namespace hc = helix::convert;
using Clock = std::chrono::steady_clock;

struct Options : hd::VehicleServiceOptions {
  std::string log;
  std::string recording;
  std::vector<std::string> topics;
  bool partial = false;
  double rate_factor = 1.0;
  double wait_for_reader = 0.0;
};

class Replay {
 public:
  Replay(const Options& options, std::vector<helix::sim::FlightLogRow> rows)
      : options_(options),
        rows_(std::move(rows)),
        participant_(hd::participant_options(options.dds, "helix-replay/" + options.vehicle_id)),
        health_(participant_, "helix-replay/" + options.vehicle_id, options.vehicle_id),
        vehicle_(participant_) {}

  int run() {
    if (options_.wait_for_reader > 0.0 &&
        !vehicle_.state.wait_for_matched(1, std::chrono::milliseconds(static_cast<long long>(
                                                std::ceil(options_.wait_for_reader * 1000.0))))) {
      std::cerr << "helix-replay: no VehicleState reader matched within "
                << options_.wait_for_reader << " s" << std::endl;
      return 1;
    }
    if (options_.wait_for_reader > 0.0) {
      // The reader matches the writer a moment after the writer matched it; a volatile reader
      // drops what arrived before.
      std::this_thread::sleep_for(std::chrono::milliseconds(250));
    }
    health_.set_state(helix::HEALTH_STATE_OK);
    std::cout << "replaying " << rows_.size() << " rows of '" << options_.log << "' as '"
              << options_.vehicle_id << "' on domain " << participant_.domain_id() << std::endl;
    const auto start = Clock::now();
    const double t0 = rows_.front().t;
    std::size_t sent = 0;
    for (std::size_t i = 0; i < rows_.size(); ++i) {
      if (hd::wait_for_shutdown(std::chrono::milliseconds(0))) {
        break;
      }
      const auto& row = rows_[i];
      std::this_thread::sleep_until(
          start + std::chrono::duration_cast<Clock::duration>(
                      std::chrono::duration<double>((row.t - t0) / options_.rate_factor)));
      publish(helix::sim::to_truth(row, i > 0 ? &rows_[i - 1] : nullptr, 0,
                                   helix::vehicle::kStandardGravity));
      ++sent;
    }
    vehicle_.state.wait_for_acknowledgments(std::chrono::seconds(2));
    std::cout << "replayed " << sent << " rows" << std::endl;
    return 0;
  }

 private:
  // Sensors without noise or delay, sampled from the logged state (a bridge would pass its own).
  void publish(const helix::sim::Truth& truth) {
    const std::string& id = options_.vehicle_id;
    const double t = truth.time;
    vehicle_.state.write(hc::to_idl(truth, id));
    vehicle_.imu.write(hc::to_idl(
        helix::sim::ImuSample{{0, t, true}, truth.specific_force_body, truth.state.omega_body}, id,
        seq_));
    vehicle_.gnss.write(
        hc::to_idl(helix::sim::GnssSample{{0, t, true}, truth.state.r_ned, truth.velocity_ned}, id,
                   seq_, helix::sim::GnssConfig{}, helix::GeodeticPoint{}));
    vehicle_.heading.write(
        hc::to_idl(helix::sim::HeadingSample{{0, t, true}, truth.state.attitude.psi}, id, seq_,
                   helix::sim::HeadingConfig{}));
    vehicle_.air_data.write(
        hc::to_idl(helix::sim::AirDataSample{{0, t, true}, truth.airspeed, -truth.state.r_ned.z()},
                   id, seq_, 0.0));
    ++seq_;
  }

  Options options_;
  std::vector<helix::sim::FlightLogRow> rows_;
  hd::Participant participant_;
  hd::HealthReporter health_;
  helix::services::VehicleWriters vehicle_;
  std::uint64_t seq_ = 0;
};

void declare_options(CLI::App& app, Options& options) {
  hd::add_vehicle_service_options(app, options, "Vehicle id on the topics");
  auto* log = app.add_option("--log", options.log,
                             "Flight log (CSV, as written by helix-sim --record) to play as the "
                             "vehicle --vehicle-id");
  auto* recording = app.add_option("--recording", options.recording,
                                   "Recording (MCAP, as written by helix record) to play back "
                                   "onto its topics, every sample as recorded");
  log->excludes(recording);
  app.add_option("--topics", options.topics,
                 "With --recording: the topics to play (names, comma-separated; default: all)")
      ->delimiter(',');
  app.add_flag("--partial", options.partial,
               "With --recording: play the samples before a cut or corrupt part of the file");
  app.add_option("--rate-factor", options.rate_factor,
                 "Playback speed: logged seconds per wall second")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--wait-for-reader", options.wait_for_reader,
                 "Seconds to wait for a reader (of VehicleState; with --recording, on every "
                 "replayed topic) before playing (0 = do not wait)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
}

int replay_recording(const Options& options) {
  helix::record::ReplayOptions ro;
  ro.participant = hd::participant_options(options.dds, "helix-replay/recording");
  ro.recording = options.recording;
  ro.topics = options.topics;
  ro.rate_factor = options.rate_factor;
  ro.wait_for_reader = options.wait_for_reader;
  ro.partial = options.partial;
  const helix::record::ReplayResult r = helix::record::replay_recording(ro, std::cout);
  if (!r.ok()) {
    std::cerr << "helix-replay: " << r.reason << std::endl;
    return 1;
  }
  std::uint64_t total = 0;
  for (std::size_t i = 0; i < r.topics.size(); ++i) {
    std::cout << "  " << r.topics[i] << ": " << r.counts[i] << std::endl;
    total += r.counts[i];
  }
  std::cout << "replayed " << total << " samples";
  if (r.undecodable > 0) std::cout << " (" << r.undecodable << " not decodable, skipped)";
  std::cout << std::endl;
  return 0;
}

int run(Options& options) {
  if (options.log.empty() == options.recording.empty()) {
    std::cerr << "helix-replay: give --recording RUN.mcap or --log FLIGHT.csv" << std::endl;
    return 2;
  }
  if (!options.recording.empty()) {
    return replay_recording(options);
  }
  auto log = helix::sim::read_flight_log(options.log);
  if (!log.dropped.empty()) {
    std::cerr << "helix-replay: " << options.log << ": " << log.rows.size()
              << " complete rows played, dropped " << log.dropped << std::endl;
  }
  Replay replay(options, std::move(log.rows));
  return replay.run();
}

}  // namespace

int main(int argc, char** argv) {
  return hd::service_main<Options>(
      argc, argv, "helix-replay",
      "helix-replay: plays a recording back onto its topics, or a flight log on the vehicle topics",
      declare_options, run);
}
