// helix-replay: plays a recording (helix record's MCAP, services/record/replayer.hpp) back onto
// its topics, every recorded sample as it was, with the vehicle contract's QoS: the replay bridge
// of docs/vehicle-contract.md. One recording format, the one helix record writes and Foxglove
// reads.
#include <iostream>

#include "helix_dds/cli_options.hpp"
#include "helix_dds/service_main.hpp"
#include "replayer.hpp"

namespace {

namespace hd = helix::dds;

struct Options {
  hd::DdsCliOptions dds;
  std::string recording;
  std::vector<std::string> topics;
  bool partial = false;
  double rate_factor = 1.0;
  double wait_for_reader = 0.0;
};

void declare_options(CLI::App& app, Options& options) {
  hd::add_dds_options(app, options.dds);
  app.add_option("--recording", options.recording,
                 "Recording (MCAP, as written by helix record) to play back onto its topics, "
                 "every sample as recorded")
      ->required();
  app.add_option("--topics", options.topics,
                 "The topics to play (names, comma-separated; default: every catalog topic)")
      ->delimiter(',');
  app.add_flag("--partial", options.partial,
               "Play the samples before a cut or corrupt part of the file");
  app.add_option("--rate-factor", options.rate_factor,
                 "Playback speed: recorded seconds per wall second")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--wait-for-reader", options.wait_for_reader,
                 "Seconds to wait for a reader on every replayed topic before playing (0 = do "
                 "not wait)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
}

int run(Options& options) {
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

}  // namespace

int main(int argc, char** argv) {
  return hd::service_main<Options>(argc, argv, "helix-replay",
                                   "helix-replay: plays a recording back onto its topics",
                                   declare_options, run);
}
