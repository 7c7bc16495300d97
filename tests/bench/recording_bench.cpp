// The recording (services/record): writing a VehicleState-sized sample into an MCAP chunk, and
// reading a recording back record by record, in samples per second and bytes per second. A run
// records 20 to 25 samples per 20 ms sim step (the vehicle, sensor, estimate, command, status and
// clock topics).
#include <benchmark/benchmark.h>

#include <unistd.h>
#include <filesystem>
#include <string>
#include <vector>

#include "recording_format.hpp"

namespace {

using helix::record::Record;
using helix::record::RecordingHeader;
using helix::record::RecordingReader;
using helix::record::RecordingWriter;

constexpr std::size_t kPayload = 276;  // a VehicleState's CDR bytes

RecordingHeader header() {
  RecordingHeader h;
  h.start_ns = 1'800'000'000'000'000'000;
  for (int i = 0; i < 17; ++i)
    h.topics.push_back({"helix/t" + std::to_string(i), "helix::T", 4, ""});
  return h;
}

std::string path(const char* name) {
  return (std::filesystem::temp_directory_path() /
          (std::string("helix-bench-") + name + "-" + std::to_string(getpid()) + ".mcap"))
      .string();
}

// Appends as the recorder does, a flush (a chunk) every 250 samples (0.2 s of a run).
void BM_RecordingAppend(benchmark::State& state) {
  const std::string file = path("append");
  const std::vector<std::uint8_t> payload(kPayload, 0x5A);
  RecordingWriter writer(file, header(), true);
  std::int64_t t = header().start_ns;
  std::uint64_t n = 0;
  for (auto _ : state) {
    writer.append(static_cast<std::uint32_t>(n % 17), t, t, payload);
    t += 800'000;
    if (++n % 250 == 0) writer.flush();
  }
  writer.close();
  state.SetItemsProcessed(static_cast<std::int64_t>(n));
  state.SetBytesProcessed(static_cast<std::int64_t>(n * kPayload));
  std::filesystem::remove(file);
}
BENCHMARK(BM_RecordingAppend);

void BM_RecordingRead(benchmark::State& state) {
  const std::string file = path("read");
  const std::vector<std::uint8_t> payload(kPayload, 0x5A);
  constexpr int kSamples = 50'000;
  {
    RecordingWriter writer(file, header(), true);
    for (int i = 0; i < kSamples; ++i) {
      writer.append(static_cast<std::uint32_t>(i % 17), i, i, payload);
      if (i % 250 == 249) writer.flush();
    }
  }
  std::int64_t n = 0;
  for (auto _ : state) {
    RecordingReader reader(file);
    Record r;
    while (reader.next(r)) ++n;
  }
  state.SetItemsProcessed(n);
  state.SetBytesProcessed(n * static_cast<std::int64_t>(kPayload));
  std::filesystem::remove(file);
}
BENCHMARK(BM_RecordingRead)->Unit(benchmark::kMillisecond);

}  // namespace
