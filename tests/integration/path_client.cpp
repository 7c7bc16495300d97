// helix_path_client: publishes one PathRequest and waits for the PlanReply that answers it
// (same requester, same request id) and, when accepted, its PlannedTrajectory; prints what came
// back:
//   path_client --vehicle-id V --request-id N --waypoints "n,e,d;n,e,d;..." --speeds "s1,s2"
//               [--initial-speed V0] [--final-speed Vn]
//               [--mode compatibilized|instant|cosine] [--timeout-ms T]
//   path_client --request-id N --mission FILE     (the request made of a mission file)
// "status ACCEPTED primitives P samples S duration D max_step M max_load_factor L hover H" or
// "status REJECTED reason R"; max_step is the largest distance between consecutive goal samples
// divided by the sample period and the segment speed (about 1 when the samples are continuous);
// H is the time planned in hover trims; D and L to 17 digits. Exit 0 when an answer arrived, 3 on
// timeout.
//   ... --repeat K [--distinct-vehicles 1]
// sends K requests, MAX_OUTSTANDING_REQUESTS at a time, the next one on each reply (ids N ...
// N+K-1; vehicles V-1 ... V-K when distinct) and prints
// "replies R accepted A rejected J" and "first_rejection REASON" once every reply came (or the
// timeout passed: exit 3).
#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "helix_dds/endpoints.hpp"
#include "helix_dds/environment.hpp"
#include "helix_dds/shutdown.hpp"
#include "mission_convert.hpp"
#include "planningPubSubTypes.h"
#include "smoother/mission_file.hpp"

namespace {

std::vector<double> numbers(const std::string& text, char sep) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, sep)) {
    out.push_back(std::stod(item));
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    std::string vehicle = "lynx-1";
    std::string waypoints;
    std::string speeds;
    std::string mode = "compatibilized";
    std::string mission;
    double initial_speed = -1.0;
    double final_speed = -1.0;
    unsigned request_id = 1;
    long timeout_ms = 20000;
    unsigned repeat = 1;
    bool distinct_vehicles = false;
    for (int i = 1; i + 1 < argc; i += 2) {
      const std::string flag = argv[i];
      const std::string value = argv[i + 1];
      if (flag == "--vehicle-id") {
        vehicle = value;
      } else if (flag == "--request-id") {
        request_id = static_cast<unsigned>(std::stoul(value));
      } else if (flag == "--waypoints") {
        waypoints = value;
      } else if (flag == "--speeds") {
        speeds = value;
      } else if (flag == "--initial-speed") {
        initial_speed = std::stod(value);
      } else if (flag == "--final-speed") {
        final_speed = std::stod(value);
      } else if (flag == "--mode") {
        mode = value;
      } else if (flag == "--mission") {
        mission = value;
      } else if (flag == "--timeout-ms") {
        timeout_ms = std::stol(value);
      } else if (flag == "--repeat") {
        repeat = static_cast<unsigned>(std::stoul(value));
      } else if (flag == "--distinct-vehicles") {
        distinct_vehicles = value == "1";
      } else {
        throw std::invalid_argument("unknown option " + flag);
      }
    }
    helix::PathRequest request;
    if (!mission.empty()) {
      request = helix::convert::to_idl(helix::smoother::load_mission_file(mission));
    } else {
      request.schema_version(helix::SCHEMA_VERSION);
      std::stringstream ws(waypoints);
      std::string point;
      while (std::getline(ws, point, ';')) {
        const auto xyz = numbers(point, ',');
        helix::Vec3 w;
        w.x(xyz.at(0));
        w.y(xyz.at(1));
        w.z(xyz.at(2));
        request.waypoints_ned().push_back(w);
      }
      request.segment_speeds(numbers(speeds, ','));
      request.initial_speed(initial_speed);
      request.final_speed(final_speed);
      request.strategy(helix::SMOOTHING_STRATEGY_MIN_TIME);
      request.planning_mode(mode == "instant"  ? helix::PLANNING_MODE_INSTANT_SWITCH
                            : mode == "cosine" ? helix::PLANNING_MODE_COSINE_INTERPOLATION
                                               : helix::PLANNING_MODE_COMPATIBILIZED);
      request.cosine_support(2.0);
      request.sample_period(0.02);
    }
    request.vehicle_id(vehicle);
    request.requester("helix_path_client");
    request.request_id(request_id);

    helix::dds::ParticipantOptions o;
    o.domain_id = helix::dds::resolve_domain_id(std::nullopt);
    o.qos_file = helix::dds::resolve_qos_file("");
    o.name = "helix_path_client";
    helix::dds::Participant participant(o);
    helix::dds::Reader<helix::PlanReplyPubSubType> replies(participant, helix::TOPIC_PLAN_REPLY);
    helix::dds::Reader<helix::PlannedTrajectoryPubSubType> plans(participant,
                                                                 helix::TOPIC_PLANNED_TRAJECTORY);
    helix::dds::Writer<helix::PathRequestPubSubType> requests(participant,
                                                              helix::TOPIC_PATH_REQUEST);
    if (!requests.wait_for_matched(1, std::chrono::milliseconds(timeout_ms)) ||
        !replies.wait_for_matched(1, std::chrono::milliseconds(timeout_ms))) {
      std::cout << "no helix-smoother matched" << std::endl;
      return 3;
    }
    unsigned sent = 0;
    const auto send = [&] {
      request.request_id(request_id + sent);
      if (distinct_vehicles) request.vehicle_id(vehicle + "-" + std::to_string(sent + 1));
      requests.write(request);
      ++sent;
    };
    // The contract's window: at most MAX_OUTSTANDING_REQUESTS without a reply.
    while (sent < repeat && sent < helix::MAX_OUTSTANDING_REQUESTS) send();
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
    const auto ours = [&](const auto& answer) {
      return answer.requester().to_string() == "helix_path_client" &&
             answer.request_id() >= request_id && answer.request_id() < request_id + repeat;
    };
    helix::PlanReply reply;
    if (repeat > 1) {
      std::vector<bool> seen(repeat, false);
      unsigned count = 0, accepted = 0;
      std::string first_rejection;
      while (count < repeat && std::chrono::steady_clock::now() < deadline) {
        if (!replies.take(reply, std::chrono::milliseconds(100)) || !ours(reply) ||
            seen[reply.request_id() - request_id]) {
          continue;
        }
        seen[reply.request_id() - request_id] = true;
        ++count;
        if (sent < repeat) send();
        if (reply.status() == helix::PLAN_STATUS_ACCEPTED) {
          ++accepted;
        } else if (first_rejection.empty()) {
          first_rejection = reply.reason();
        }
      }
      std::cout << "replies " << count << " accepted " << accepted << " rejected "
                << count - accepted << "\nfirst_rejection " << first_rejection << std::endl;
      return count == repeat ? 0 : 3;
    }
    helix::PlannedTrajectory plan;
    while (std::chrono::steady_clock::now() < deadline) {
      if (!replies.take(reply, std::chrono::milliseconds(100)) || !ours(reply)) continue;
      if (reply.status() == helix::PLAN_STATUS_REJECTED) {
        std::cout << "status REJECTED reason " << reply.reason() << std::endl;
        return 0;
      }
      break;
    }
    while (std::chrono::steady_clock::now() < deadline) {
      if (!plans.take(plan, std::chrono::milliseconds(100)) || !ours(plan)) {
        continue;
      }
      double max_step = 0.0;
      for (std::size_t i = 1; i < plan.samples().size(); ++i) {
        const auto& a = plan.samples()[i - 1];
        const auto& b = plan.samples()[i];
        const double dx = b.r_ned().x() - a.r_ned().x();
        const double dy = b.r_ned().y() - a.r_ned().y();
        const double dz = b.r_ned().z() - a.r_ned().z();
        const double v = std::sqrt(a.v_ned().x() * a.v_ned().x() + a.v_ned().y() * a.v_ned().y() +
                                   a.v_ned().z() * a.v_ned().z());
        const double dt = b.t() - a.t();
        if (v > 1.0 && dt > 0.0) {
          max_step = std::max(max_step, std::sqrt(dx * dx + dy * dy + dz * dz) / (v * dt));
        }
      }
      double hover = 0.0;
      for (const auto& p : plan.primitives()) {
        if (p.note().rfind("hover", 0) == 0) {
          hover += p.duration();
        }
      }
      std::cout << std::setprecision(17) << "status ACCEPTED primitives "
                << plan.primitives().size() << " samples " << plan.samples().size() << " duration "
                << plan.total_duration() << " max_step " << max_step << " max_load_factor "
                << plan.max_load_factor() << " hover " << hover << std::endl;
      return 0;
    }
    std::cout << "no planned trajectory within " << timeout_ms << " ms" << std::endl;
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "helix_path_client: " << e.what() << std::endl;
    return 1;
  }
}
