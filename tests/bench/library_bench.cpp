// Google Benchmark of the motion-library file (docs/library-format.md): encode and decode of a
// library of 60 maneuvers x 300 samples (section II-D's library at a realistic size), and CRC-32.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "library/library_codec.hpp"
#include "library/validation.hpp"

namespace helix::library {
namespace {

MotionLibrary bench_library() {
  MotionLibrary lib;
  lib.library_id = "bench";
  lib.vehicle_name = "Lynx";
  for (std::uint32_t i = 1; i <= 16; ++i) {
    Trim t;
    t.id = i;
    t.name = "trim_" + std::to_string(i);
    t.condition.speed = 2.0 * i;
    t.v_body = Vec3d(2.0 * i, 0.01 * i, -0.1 * i);
    t.omega_body = Vec3d(0.001 * i, 0.002, 0.1 / i);
    t.attitude = {0.0, 0.01 * i, -0.02 * i};
    t.controls = {0.01, 0.02 * i, 0.2, 0.1};
    lib.trims.push_back(t);
  }
  for (std::uint32_t i = 1; i <= 60; ++i) {
    Maneuver m;
    m.id = i;
    m.name = "maneuver_" + std::to_string(i);
    m.from_trim = 1 + i % 16;
    m.to_trim = 1 + (i * 7) % 16;
    m.duration = 5.0 + 0.1 * i;
    m.delta_r_local = Vec3d(100.0 + i, 0.5 * i, -0.2 * i);
    const double a = 0.01 * i;
    m.delta_rotation << std::cos(a), -std::sin(a), 0.0, std::sin(a), std::cos(a), 0.0, 0.0, 0.0,
        1.0;
    for (int k = 0; k < 300; ++k) {
      const double s = k / 299.0;
      ManeuverSample x;
      x.t = s * m.duration;
      x.r_local = Vec3d(100.0 * s, s * s, -s);
      x.v_body = Vec3d(20.0 + s, 0.1 * s, -0.3 * s);
      x.omega_body = Vec3d(0.01 * s, -0.02 * s, 0.03 * s);
      x.attitude = {a * s, 0.02 * s, -0.05 * s};
      x.controls = {0.01 * s, 0.03 + 0.01 * s, 0.2 + 0.02 * s, 0.1 - 0.01 * s};
      x.load_factor = 1.0 + 0.3 * s;
      m.samples.push_back(x);
    }
    lib.maneuvers.push_back(m);
  }
  return lib;
}

void BM_EncodeLibrary(benchmark::State& state) {
  const MotionLibrary lib = bench_library();
  std::size_t size = 0;
  for (auto _ : state) {
    std::vector<std::uint8_t> bytes = encode_library(lib);
    size = bytes.size();
    benchmark::DoNotOptimize(bytes.data());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * size));
  state.counters["file_bytes"] = static_cast<double>(size);
}
BENCHMARK(BM_EncodeLibrary)->Unit(benchmark::kMillisecond);

void BM_DecodeLibrary(benchmark::State& state) {
  const std::vector<std::uint8_t> bytes = encode_library(bench_library());
  for (auto _ : state) {
    MotionLibrary lib = decode_library(bytes);
    benchmark::DoNotOptimize(lib.maneuvers.data());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes.size()));
}
BENCHMARK(BM_DecodeLibrary)->Unit(benchmark::kMillisecond);

void BM_ValidateLibrary(benchmark::State& state) {
  const MotionLibrary lib = bench_library();
  for (auto _ : state) {
    std::vector<std::string> problems = validate_library(lib);
    benchmark::DoNotOptimize(problems.data());
  }
}
BENCHMARK(BM_ValidateLibrary)->Unit(benchmark::kMillisecond);

void BM_Crc32(benchmark::State& state) {
  const std::vector<std::uint8_t> bytes(static_cast<std::size_t>(state.range(0)), 0x5A);
  for (auto _ : state) benchmark::DoNotOptimize(crc32(bytes));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes.size()));
}
BENCHMARK(BM_Crc32)->Arg(1 << 20);

}  // namespace
}  // namespace helix::library
