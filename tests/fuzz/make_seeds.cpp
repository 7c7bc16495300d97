// helix_fuzz_seeds OUT: the seed corpora that are not files of the repository: CDR samples written
// as the DDS layer writes them (encode), and a library file. OUT/library_file (a small kinematic
// library), OUT/path_request (the shipped missions as requests on the
// kinematic library), OUT/primitive_request (one request of each kind), OUT/motion_library (a
// small kinematic library), OUT/sensor_samples (two seconds of a vehicle at rest, 100 Hz IMU,
// 10 Hz GNSS, heading and air data, in the record format of sensor_samples_fuzz.cpp).
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

#include "common_convert.hpp"
#include "fuzz_input.hpp"
#include "helix_dds/cdr.hpp"
#include "library/library_codec.hpp"
#include "libraryPubSubTypes.h"
#include "library_convert.hpp"
#include "mission_convert.hpp"
#include "planningPubSubTypes.h"
#include "recording_format.hpp"
#include "smoother/kinematic_library.hpp"
#include "smoother/mission_file.hpp"
#include "vehiclePubSubTypes.h"

namespace fs = std::filesystem;
using Bytes = std::vector<std::uint8_t>;

namespace {

void write_file(const fs::path& path, const Bytes& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
}

template <class PubSubType>
Bytes encoded(const typename PubSubType::type& sample) {
  Bytes bytes;
  if (!helix::dds::encode<PubSubType>(sample, bytes)) throw std::runtime_error("encode failed");
  return bytes;
}

void path_requests(const fs::path& out) {
  for (const auto& entry : fs::directory_iterator(helix::fuzz::kSourceDir + "/deploy/missions")) {
    auto request = helix::convert::to_idl(helix::smoother::load_mission_file(entry.path()));
    request.vehicle_id("lynx-1");
    request.requester("fuzz");
    request.request_id(1);
    request.library_id("kinematic");
    write_file(out / entry.path().stem(), encoded<helix::PathRequestPubSubType>(request));
  }
}

void primitive_requests(const fs::path& out) {
  helix::PrimitiveRequest r;
  r.schema_version(helix::SCHEMA_VERSION);
  r.library_id("kinematic");
  r.requester("fuzz");
  r.request_id(1);
  r.request_kind(helix::PRIMITIVE_REQUEST_KIND_ADD_TRIM);
  r.name("level-25");
  r.condition().speed(25.0);
  write_file(out / "add_trim", encoded<helix::PrimitiveRequestPubSubType>(r));
  r.request_kind(helix::PRIMITIVE_REQUEST_KIND_ADD_MANEUVER);
  r.from_trim_id(0);
  r.to_trim_id(1);
  r.n_max(1.5);
  write_file(out / "add_maneuver", encoded<helix::PrimitiveRequestPubSubType>(r));
  r.request_kind(helix::PRIMITIVE_REQUEST_KIND_REMOVE_TRIM);
  r.primitive_id(1);
  write_file(out / "remove_trim", encoded<helix::PrimitiveRequestPubSubType>(r));
  r.request_kind(helix::PRIMITIVE_REQUEST_KIND_REMOVE_MANEUVER);
  write_file(out / "remove_maneuver", encoded<helix::PrimitiveRequestPubSubType>(r));
}

helix::library::MotionLibrary small_library() {
  helix::smoother::KinematicLibraryOptions o;
  o.speeds = {20.0};
  o.turn_banks = {0.26179938779914941};
  o.climb_rates = {};
  o.spiral_climb_rates = {};
  o.hover = false;
  o.sample_period = 0.5;
  return helix::smoother::build_kinematic_library(o);
}

void motion_library(const fs::path& out) {
  write_file(out / "small",
             encoded<helix::MotionLibraryPubSubType>(helix::convert::to_idl(small_library())));
}

void library_file(const fs::path& out) {
  write_file(out / "small.helixlib", helix::library::encode_library(small_library()));
}

template <class PubSubType>
void append(Bytes& stream, std::uint8_t kind, const typename PubSubType::type& sample) {
  const auto bytes = encoded<PubSubType>(sample);
  stream.push_back(kind);
  stream.push_back(static_cast<std::uint8_t>(bytes.size() & 0xff));
  stream.push_back(static_cast<std::uint8_t>(bytes.size() >> 8));
  stream.insert(stream.end(), bytes.begin(), bytes.end());
}

// The header every sensor sample carries: vehicle lynx-1 at sim step k (0.01 s each).
template <class Sample>
Sample at_step(int k, std::uint64_t sequence) {
  Sample s;
  s.schema_version(helix::SCHEMA_VERSION);
  s.vehicle_id("lynx-1");
  s.stamp(helix::convert::to_idl_time(0.01 * k));
  s.sim_step(static_cast<std::uint64_t>(k));
  s.sequence_number(sequence);
  return s;
}

void sensor_samples(const fs::path& out) {
  Bytes stream;
  for (int k = 0; k < 200; ++k) {
    auto imu = at_step<helix::ImuSample>(k, static_cast<std::uint64_t>(k));
    imu.specific_force_body().z(-9.80665);
    append<helix::ImuSamplePubSubType>(stream, 0, imu);
    if (k % 10 != 0) continue;
    const auto sequence = static_cast<std::uint64_t>(k / 10);
    auto gnss = at_step<helix::GnssSample>(k, sequence);
    gnss.fix_type(helix::GNSS_FIX_TYPE_3D);
    gnss.satellites(9);
    gnss.r_ned_sigma().x(1.0);
    gnss.r_ned_sigma().y(1.0);
    gnss.r_ned_sigma().z(2.0);
    gnss.v_ned_sigma().x(0.1);
    gnss.v_ned_sigma().y(0.1);
    gnss.v_ned_sigma().z(0.2);
    append<helix::GnssSamplePubSubType>(stream, 1, gnss);
    auto heading = at_step<helix::HeadingSample>(k, sequence);
    heading.heading_valid(true);
    heading.heading_sigma(0.02);
    append<helix::HeadingSamplePubSubType>(stream, 2, heading);
    auto air = at_step<helix::AirDataSample>(k, sequence);
    air.baro_altitude(100.0);
    air.static_pressure(100129.0);
    air.temperature(287.5);
    append<helix::AirDataSamplePubSubType>(stream, 3, air);
  }
  write_file(out / "at_rest", stream);
}

// A recording of two chunks (three topics, one of them with a schema text) and one cut in its
// second chunk, as a kill leaves it.
void recording_file(const fs::path& out) {
  helix::record::RecordingHeader header;
  header.start_ns = 1'800'000'000'000'000'000;
  header.domain_id = 3;
  header.topics = {{"helix/vehicle_state", "helix::VehicleState", helix::SCHEMA_VERSION,
                    "module helix { struct VehicleState { unsigned long schema_version; }; };"},
                   {"helix/imu", "helix::ImuSample", helix::SCHEMA_VERSION, ""},
                   {"foxglove/tf", "foxglove::FrameTransforms", 0, ""}};
  const fs::path full = out / "two_chunks.mcap";
  fs::remove(full);
  {
    helix::record::RecordingWriter writer(full.string(), header);
    for (std::uint32_t i = 0; i < 6; ++i) {
      const Bytes payload(8 + 5 * i, static_cast<std::uint8_t>(i));
      writer.append(i % 3, header.start_ns + i, header.start_ns + i, payload);
      if (i == 2) writer.flush();
    }
  }
  std::ifstream in(full, std::ios::binary);
  const Bytes bytes{std::istreambuf_iterator<char>(in), {}};
  write_file(out / "cut", Bytes(bytes.begin(),
                                bytes.begin() + static_cast<std::ptrdiff_t>(bytes.size() * 3 / 4)));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: helix_fuzz_seeds OUT" << std::endl;
    return 2;
  }
  try {
    const fs::path out = argv[1];
    const std::vector<std::pair<std::string, void (*)(const fs::path&)>> corpora{
        {"path_request", path_requests},    {"primitive_request", primitive_requests},
        {"motion_library", motion_library}, {"library_file", library_file},
        {"sensor_samples", sensor_samples}, {"recording_file", recording_file}};
    for (const auto& [name, make] : corpora) {
      fs::create_directories(out / name);
      make(out / name);
    }
  } catch (const std::exception& e) {
    std::cerr << "helix_fuzz_seeds: " << e.what() << std::endl;
    return 1;
  }
  return 0;
}
