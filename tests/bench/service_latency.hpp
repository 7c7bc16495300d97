// What the service latency benchmarks share: the isolated domain, the DDS participant of the
// benchmark process on it, the sample count argument and the percentiles of the latencies.
#pragma once

#include <algorithm>
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "helix_dds/cli_options.hpp"
#include "helix_dds/environment.hpp"
#include "helix_dds/participant.hpp"
#include "process.hpp"

namespace helix::bench {

// A benchmark of one service: its sample count (the first argument, else `default_count`) and
// the environment of its isolated domain, applied to this process as well (process.hpp), so that
// the benchmark's participants and the service it starts meet on that domain alone. A benchmark
// holds several participants (one per role): Fast DDS 2.9's intraprocess delivery deadlocks their
// liveliness protocol (helix_dds/environment.hpp), so it is turned off before the first.
struct ServiceBench {
  ServiceBench(int argc, char** argv, std::size_t default_count, int domain_id)
      : count(argc > 1 ? std::stoul(argv[1]) : default_count),
        domain(domain_id),
        env(test::isolated_dds_env(domain_id)) {
    test::adopt_env(env);
    dds::disable_intraprocess_delivery();
  }
  std::size_t count;
  int domain;
  std::map<std::string, std::string> env;
};

// A participant on `domain` with the shipped QoS profiles (the environment already isolated);
// with `security_dir`, secure as the identity its name starts with ("helix-sim/bench").
inline dds::Participant participant_on(int domain, const std::string& name,
                                       const std::string& security_dir = "") {
  dds::DdsCliOptions options;
  options.domain = domain;
  options.security_dir = security_dir;
  return dds::Participant(dds::participant_options(options, name));
}

struct Percentiles {
  std::size_t count = 0;
  double p50 = 0.0, p99 = 0.0, max = 0.0;
};

// The nearest-rank percentiles of `samples` (not empty).
inline Percentiles percentiles(std::vector<double> samples) {
  std::sort(samples.begin(), samples.end());
  const auto at = [&samples](double q) {
    return samples[std::min(samples.size() - 1, static_cast<std::size_t>(q * samples.size()))];
  };
  return {samples.size(), at(0.5), at(0.99), samples.back()};
}

}  // namespace helix::bench
