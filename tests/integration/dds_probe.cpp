// helix_dds_probe: one side of the DDS integration tests, run as its own process.
//   write-trajectory --points N [--hold-ms T]: publish a PlannedTrajectory (durable QoS),
//     print "written", then keep the writer alive T ms or until SIGTERM.
//   read-trajectory --points N [--timeout-ms T]: wait for the trajectory, compare every
//     field with the expected one; exit 0 when identical, 2 when different, 3 on timeout.
//   read-plan --vehicle-id V [--timeout-ms T]: join late and print the vehicle's current plan,
//     "plan of V: request R of Q, S samples, M ms after the reader was created, D datagrams
//     dropped" (D: what the kernel dropped on this process's full UDP sockets, /proc/net/udp);
//     exit 3 when none arrives within T ms.
//   write-malformed --vehicle-id V [--hold-ms T]: publish on helix/path_request a PathRequest
//     whose bytes are not a sample (the hover_at_start boolean byte is 2), print "written" once
//     a reader matched and acknowledged it, keep the writer T ms.
// Domain id, QoS file and security folder come from the DDS layer's usual sources
// (HELIX_DOMAIN_ID, HELIX_QOS_FILE, HELIX_SECURITY_DIR); --identity NAME is the security identity,
// --participant-profile P the participant profile (e.g. helix.participant.shm).
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "helix_dds/cdr.hpp"
#include "helix_dds/endpoints.hpp"
#include "helix_dds/environment.hpp"
#include "helix_dds/raw_writer.hpp"
#include "helix_dds/shutdown.hpp"
#include "planningPubSubTypes.h"
#include "sample_trajectory.hpp"

namespace {

std::string g_identity = "helix-cli";
std::string g_profile = std::string(helix::dds::kParticipantProfile);

helix::dds::ParticipantOptions options(const char* name) {
  helix::dds::ParticipantOptions o;
  o.domain_id = helix::dds::resolve_domain_id(std::nullopt);
  o.qos_file = helix::dds::resolve_qos_file("");
  o.profile = g_profile;
  o.name = name;
  o.security = {helix::dds::resolve_security_dir(""), g_identity};
  return o;
}

int write_trajectory(std::size_t points, long hold_ms) {
  helix::dds::Participant participant(options("helix_dds_probe.writer"));
  helix::dds::Writer<helix::PlannedTrajectoryPubSubType> writer(participant,
                                                                helix::TOPIC_PLANNED_TRAJECTORY);
  writer.write(helix::test::sample_trajectory(points));
  std::cout << "written " << points << " samples" << std::endl;
  helix::dds::wait_for_shutdown(std::chrono::milliseconds(hold_ms));
  return 0;
}

int read_trajectory(std::size_t points, long timeout_ms) {
  helix::dds::Participant participant(options("helix_dds_probe.reader"));
  helix::dds::Reader<helix::PlannedTrajectoryPubSubType> reader(participant,
                                                                helix::TOPIC_PLANNED_TRAJECTORY);
  helix::PlannedTrajectory received;
  const auto start = std::chrono::steady_clock::now();
  if (!reader.take(received, std::chrono::milliseconds(timeout_ms))) {
    std::cout << "no trajectory within " << timeout_ms << " ms" << std::endl;
    return 3;
  }
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  if (!(received == helix::test::sample_trajectory(points))) {
    std::cout << "received trajectory differs from the one written (" << received.samples().size()
              << " samples)" << std::endl;
    return 2;
  }
  std::cout << "received identical trajectory, " << received.samples().size() << " samples, " << ms
            << " ms after the reader was created" << std::endl;
  return 0;
}

// Datagrams the kernel dropped because one of this process's UDP sockets was full: the "drops"
// column of /proc/self/net/udp for the sockets among /proc/self/fd.
unsigned long long udp_drops() {
  std::set<std::string> inodes;
  for (const auto& fd : std::filesystem::directory_iterator("/proc/self/fd")) {
    std::error_code error;
    const std::string target = std::filesystem::read_symlink(fd.path(), error).string();
    if (!error && target.rfind("socket:[", 0) == 0) {
      inodes.insert(target.substr(8, target.size() - 9));
    }
  }
  std::ifstream table("/proc/self/net/udp");
  std::string line;
  std::getline(table, line);  // the header
  unsigned long long drops = 0;
  while (std::getline(table, line)) {
    std::istringstream fields(line);
    std::vector<std::string> f;
    for (std::string field; fields >> field;) f.push_back(field);
    if (f.size() >= 13 && inodes.count(f[9]) != 0) drops += std::stoull(f[12]);
  }
  return drops;
}

int read_plan(const std::string& vehicle_id, long timeout_ms) {
  helix::dds::Participant participant(options("helix_dds_probe.plan"));
  helix::dds::Reader<helix::PlannedTrajectoryPubSubType> reader(participant,
                                                                helix::TOPIC_PLANNED_TRAJECTORY);
  const auto start = std::chrono::steady_clock::now();
  const auto deadline = start + std::chrono::milliseconds(timeout_ms);
  helix::PlannedTrajectory plan;
  while (std::chrono::steady_clock::now() < deadline) {
    if (reader.take(plan, std::chrono::milliseconds(100)) &&
        plan.vehicle_id().to_string() == vehicle_id) {
      const double ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
              .count();
      std::cout << "plan of " << vehicle_id << ": request " << plan.request_id() << " of "
                << plan.requester().to_string() << ", " << plan.samples().size() << " samples, "
                << ms << " ms after the reader was created, " << udp_drops() << " datagrams dropped"
                << std::endl;
      return 0;
    }
  }
  std::cout << "no plan of " << vehicle_id << " within " << timeout_ms << " ms" << std::endl;
  return 3;
}

int write_malformed(const std::string& vehicle_id, long hold_ms) {
  helix::PathRequest request;
  request.schema_version(helix::SCHEMA_VERSION);
  request.vehicle_id(vehicle_id);
  request.requester("helix_dds_probe");
  request.request_id(1);
  std::vector<std::uint8_t> with_false;
  std::vector<std::uint8_t> bytes;
  request.hover_at_start(false);
  helix::dds::encode<helix::PathRequestPubSubType>(request, with_false);
  request.hover_at_start(true);
  helix::dds::encode<helix::PathRequestPubSubType>(request, bytes);
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    if (bytes[i] != with_false[i]) bytes[i] = 2;  // hover_at_start: neither false nor true
  }
  helix::dds::Participant participant(options("helix_dds_probe.malformed"));
  const auto profile =
      helix::dds::writer_profile(helix::dds::topic_info(helix::TOPIC_PATH_REQUEST).topic_class);
  helix::dds::RawWriter<helix::PathRequestPubSubType> writer(
      participant, std::string(helix::TOPIC_PATH_REQUEST), profile, request);
  if (!writer.wait_for_matched(1, std::chrono::seconds(20))) {
    throw helix::dds::DdsError("no reader of helix/path_request");
  }
  writer.write(bytes);
  writer.wait_for_acknowledgments(std::chrono::seconds(10));
  std::cout << "written a malformed PathRequest of " << bytes.size() << " bytes" << std::endl;
  helix::dds::wait_for_shutdown(std::chrono::milliseconds(hold_ms));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  helix::dds::block_shutdown_signals();
  try {
    if (argc < 2) {
      throw helix::dds::DdsError(
          "usage: helix_dds_probe write-trajectory|read-trajectory|read-plan|write-malformed ...");
    }
    const std::string mode = argv[1];
    std::size_t points = 2000;
    long ms = 10000;
    std::string vehicle_id = "lynx-1";
    for (int i = 2; i + 1 < argc; i += 2) {
      const std::string flag = argv[i];
      if (flag == "--points") {
        points = std::stoul(argv[i + 1]);
      } else if (flag == "--hold-ms" || flag == "--timeout-ms") {
        ms = std::stol(argv[i + 1]);
      } else if (flag == "--vehicle-id") {
        vehicle_id = argv[i + 1];
      } else if (flag == "--identity") {
        g_identity = argv[i + 1];
      } else if (flag == "--participant-profile") {
        g_profile = argv[i + 1];
      } else {
        throw helix::dds::DdsError("unknown option " + flag);
      }
    }
    if (mode == "write-trajectory") {
      return write_trajectory(points, ms);
    }
    if (mode == "read-trajectory") {
      return read_trajectory(points, ms);
    }
    if (mode == "read-plan") {
      return read_plan(vehicle_id, ms);
    }
    if (mode == "write-malformed") {
      return write_malformed(vehicle_id, ms);
    }
    throw helix::dds::DdsError("unknown mode " + mode);
  } catch (const std::exception& e) {
    std::cerr << "helix_dds_probe: " << e.what() << std::endl;
    return 1;
  }
}
