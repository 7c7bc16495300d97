// `helix library fetch` and `helix library request ...`: a motion library served by
// helix-library-server, received over DDS (saved as a library file) and grown remotely.
#include <unistd.h>
#include <chrono>
#include <iostream>
#include <set>
#include <string>

#include "commands.hpp"
#include "helix_dds/cli_options.hpp"
#include "helix_dds/endpoints.hpp"
#include "library/library_file.hpp"
#include "libraryPubSubTypes.h"
#include "library_convert.hpp"

namespace helix::cli {

namespace {

namespace hd = helix::dds;

struct RemoteOptions {
  hd::DdsCliOptions dds;
  std::string library_id;
  std::string out;
  double timeout = 10.0;  // s
  std::string name;
  vehicle::FlightCondition condition;
  std::uint32_t from_trim = 0;
  std::uint32_t to_trim = 0;
  std::uint32_t primitive_id = 0;
  bool allow_track_change = false;
  double n_max = 0.0;
};

std::chrono::milliseconds timeout_of(const RemoteOptions& o) {
  if (!(o.timeout > 0.0) || o.timeout > 86400.0) {
    throw CliError("--timeout must be in (0, 86400] s");
  }
  return std::chrono::milliseconds(static_cast<long>(o.timeout * 1000.0));
}

void run_fetch(const RemoteOptions& o) {
  const auto timeout = timeout_of(o);
  hd::Participant participant(hd::participant_options(o.dds, "helix-cli/library-fetch"));
  hd::Reader<helix::MotionLibraryPubSubType> reader(participant, helix::TOPIC_MOTION_LIBRARY);
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  helix::MotionLibrary sample;
  while (std::chrono::steady_clock::now() < deadline) {
    if (reader.take(sample, std::chrono::milliseconds(100)) &&
        (o.library_id.empty() || sample.library_id().to_string() == o.library_id)) {
      const auto lib = helix::convert::from_idl(sample);
      library::save_library(lib, o.out);
      std::cout << "fetched '" << lib.library_id << "' revision " << lib.revision << ": "
                << lib.trims.size() << " trims, " << lib.maneuvers.size() << " maneuvers -> "
                << o.out << '\n';
      return;
    }
  }
  throw CliError("no motion library" + (o.library_id.empty() ? "" : " '" + o.library_id + "'") +
                 " received within " + std::to_string(o.timeout) + " s on domain " +
                 std::to_string(participant.domain_id()));
}

// Waits until the library `id` is served, or until every matched server's library arrived
// without it: then no server would answer the request (servers answer only for their own
// library), and the error lists what is served.
void expect_served(hd::Participant& participant, const std::string& id,
                   std::chrono::steady_clock::time_point deadline, double timeout) {
  hd::Reader<helix::MotionLibraryPubSubType> served(participant, helix::TOPIC_MOTION_LIBRARY);
  std::set<std::string> seen;
  helix::MotionLibrary sample;
  while (std::chrono::steady_clock::now() < deadline) {
    if (served.take(sample, std::chrono::milliseconds(100))) {
      if (sample.library_id().to_string() == id) return;
      seen.insert(sample.library_id().to_string());
    }
    const int servers = served.alive_writers();
    if (servers > 0 && seen.size() >= static_cast<std::size_t>(servers)) {
      std::string list;
      for (const auto& s : seen) list += (list.empty() ? "'" : ", '") + s + "'";
      throw CliError("no helix-library-server serves library '" + id + "' on domain " +
                     std::to_string(participant.domain_id()) + " (served: " + list + ")");
    }
  }
  throw CliError("no helix-library-server serving '" + id + "' on domain " +
                 std::to_string(participant.domain_id()) + " within " + std::to_string(timeout) +
                 " s");
}

const char* status_name(helix::PrimitiveReplyStatus s) {
  switch (s) {
    case helix::PRIMITIVE_REPLY_STATUS_IN_PROGRESS:
      return "IN_PROGRESS";
    case helix::PRIMITIVE_REPLY_STATUS_DONE:
      return "DONE";
    case helix::PRIMITIVE_REPLY_STATUS_ALREADY_PRESENT:
      return "ALREADY_PRESENT";
    case helix::PRIMITIVE_REPLY_STATUS_REJECTED:
      return "REJECTED";
    case helix::PRIMITIVE_REPLY_STATUS_FAILED:
      return "FAILED";
  }
  return "?";
}

void run_request(const RemoteOptions& o, helix::PrimitiveRequestKind kind) {
  const auto timeout = timeout_of(o);
  if (o.library_id.empty()) {
    throw CliError("--library-id is required");
  }
  hd::Participant participant(hd::participant_options(o.dds, "helix-cli/library-request"));
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  expect_served(participant, o.library_id, deadline, o.timeout);
  hd::Reader<helix::PrimitiveReplyPubSubType> replies(participant, helix::TOPIC_PRIMITIVE_REPLY);
  hd::Writer<helix::PrimitiveRequestPubSubType> requests(participant,
                                                         helix::TOPIC_PRIMITIVE_REQUEST);
  if (!requests.wait_for_matched(1, timeout) || !replies.wait_for_matched(1, timeout)) {
    throw CliError("no helix-library-server answered on domain " +
                   std::to_string(participant.domain_id()) + " within " +
                   std::to_string(o.timeout) + " s");
  }
  helix::PrimitiveRequest r;
  r.schema_version(helix::SCHEMA_VERSION);
  r.library_id(o.library_id);
  const std::string requester =
      "helix-cli/" + std::to_string(getpid()) + "/" +
      std::to_string(std::chrono::system_clock::now().time_since_epoch().count() % 1000000007);
  r.requester(requester);
  r.request_id(1);
  r.request_kind(kind);
  r.name(o.name);
  r.condition(helix::convert::to_idl(o.condition));
  r.from_trim_id(o.from_trim);
  r.to_trim_id(o.to_trim);
  r.zero_track_change(!o.allow_track_change);
  r.n_max(o.n_max);
  r.primitive_id(o.primitive_id);
  requests.write(r);
  helix::PrimitiveReply reply;
  while (std::chrono::steady_clock::now() < deadline) {
    if (!replies.take(reply, std::chrono::milliseconds(100)) ||
        reply.requester().to_string() != requester || reply.request_id() != 1) {
      continue;
    }
    std::cout << status_name(reply.status()) << ": primitive " << reply.primitive_id()
              << ", library revision " << reply.revision()
              << (reply.reason().empty() ? "" : ", " + reply.reason()) << std::endl;
    switch (reply.status()) {
      case helix::PRIMITIVE_REPLY_STATUS_IN_PROGRESS:
        continue;
      case helix::PRIMITIVE_REPLY_STATUS_DONE:
      case helix::PRIMITIVE_REPLY_STATUS_ALREADY_PRESENT:
        return;
      default:
        throw CliError(std::string("request ") + status_name(reply.status()) + ": " +
                       reply.reason());
    }
  }
  throw CliError("no final reply within " + std::to_string(o.timeout) + " s");
}

}  // namespace

void add_library_remote_commands(CLI::App& library) {
  auto o = std::make_shared<RemoteOptions>();
  auto* fetch = library.add_subcommand("fetch", "Receive the served library and save it");
  hd::add_dds_options(*fetch, o->dds);
  fetch->add_option("--library-id", o->library_id, "Library to wait for (default: any)");
  fetch->add_option("--out", o->out, "Library file to write")->required();
  fetch->add_option("--timeout", o->timeout, "Seconds to wait");
  fetch->callback([o] { run_fetch(*o); });

  auto* request = library.add_subcommand("request", "Ask helix-library-server to change it");
  request->require_subcommand(1);
  const auto common = [&](CLI::App* cmd) {
    hd::add_dds_options(*cmd, o->dds);
    cmd->add_option("--library-id", o->library_id, "Library to change")->required();
    cmd->add_option("--timeout", o->timeout, "Seconds to wait for the final reply");
  };
  auto* add_trim = request->add_subcommand("add-trim", "Solve and add a trim (24)");
  common(add_trim);
  add_trim->add_option("--name", o->name, "Name of the new trim (default: server's)");
  add_trim->add_option("--speed", o->condition.speed, "Speed [m/s]")->required();
  add_trim->add_option("--climb-rate", o->condition.climb_rate, "Climb rate, up + [m/s]");
  add_trim->add_option("--turn-rate", o->condition.turn_rate, "Turn rate, right + [rad/s]");
  add_trim->add_option("--altitude", o->condition.altitude, "Altitude [m]");
  add_trim->callback([o] { run_request(*o, helix::PRIMITIVE_REQUEST_KIND_ADD_TRIM); });
  auto* add_maneuver = request->add_subcommand("add-maneuver", "Solve and add a maneuver (26)");
  common(add_maneuver);
  add_maneuver->add_option("--name", o->name, "Name of the new maneuver");
  add_maneuver->add_option("--from", o->from_trim, "Departure trim id")->required();
  add_maneuver->add_option("--to", o->to_trim, "Arrival trim id")->required();
  add_maneuver->add_flag("--allow-track-change", o->allow_track_change,
                         "Do not impose a null track change");
  add_maneuver->add_option("--n-max", o->n_max, "Load-factor limit (default: the library's)");
  add_maneuver->callback([o] { run_request(*o, helix::PRIMITIVE_REQUEST_KIND_ADD_MANEUVER); });
  auto* remove = request->add_subcommand("remove-trim", "Remove a trim and its maneuvers");
  common(remove);
  remove->add_option("--id", o->primitive_id, "Trim id")->required();
  remove->callback([o] { run_request(*o, helix::PRIMITIVE_REQUEST_KIND_REMOVE_TRIM); });
}

}  // namespace helix::cli
