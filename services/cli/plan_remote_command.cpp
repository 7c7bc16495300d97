// `helix plan --remote`: a mission file sent as a path request to helix-smoother over DDS (the
// request made by mission_convert, so it plans exactly as `helix plan` plans the file with the
// same library), the PlanReply answering it awaited, then the accepted PlannedTrajectory, and
// summarised.
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "commands.hpp"
#include "helix_dds/endpoints.hpp"
#include "helix_dds/wall_clock.hpp"
#include "mission_convert.hpp"
#include "plan_remote.hpp"
#include "planningPubSubTypes.h"
#include "text_format.hpp"

namespace helix::cli {

namespace {

namespace hd = helix::dds;

std::string seconds(double s) {
  std::ostringstream out;
  out << s << " s";
  return out.str();
}

bool is_trim(const helix::PlannedPrimitive& p) {
  return p.primitive_kind() == helix::PRIMITIVE_KIND_TRIM;
}

// The reply and its plan (empty when rejected) under the keys of `helix plan --json`
// (deploy/plot_plan.py reads either).
nlohmann::json reply_json(const helix::PlanReply& reply, const helix::PlannedTrajectory& plan,
                          const smoother::MissionFile& m) {
  const bool ok = reply.status() == helix::PLAN_STATUS_ACCEPTED;
  nlohmann::json primitives = nlohmann::json::array();
  for (const helix::PlannedPrimitive& p : plan.primitives()) {
    primitives.push_back({{"kind", is_trim(p) ? "trim" : "maneuver"},
                          {"id", p.primitive_id()},
                          {"start_time", p.start_time()},
                          {"duration", p.duration()},
                          {"coasting_time", p.coasting_time()},
                          {"r_ned_entry", vec(p.entry_r_ned())},
                          {"chi_entry", p.entry_chi()},
                          {"waypoint", p.waypoint_index()},
                          {"note", p.note()}});
  }
  nlohmann::json samples = nlohmann::json::array();
  for (const helix::GoalSample& s : plan.samples()) {
    samples.push_back({{"t", s.t()},
                       {"r_ned", vec(s.r_ned())},
                       {"v_ned", vec(s.v_ned())},
                       {"v_body", vec(s.v_body())},
                       {"omega_body", vec(s.omega_body())},
                       {"attitude", {s.attitude().psi(), s.attitude().theta(), s.attitude().phi()}},
                       {"controls",
                        {s.controls().a1(), s.controls().b1(), s.controls().theta0_mr(),
                         s.controls().theta0_tr()}},
                       {"load_factor", s.load_factor()},
                       {"primitive", s.primitive_index()}});
  }
  return {{"mission", m.name},
          {"library", reply.library_id().to_string()},
          {"library_revision", reply.library_revision()},
          {"mode", smoother::to_string(m.options.mode)},
          {"strategy", smoother::to_string(m.options.strategy)},
          {"ok", ok},
          {"reason", reply.reason()},
          {"vehicle_id", reply.vehicle_id().to_string()},
          {"request_id", reply.request_id()},
          {"total_time", reply.total_duration()},
          {"cosine_support", plan.cosine_support()},
          {"max_load_factor", reply.max_load_factor()},
          {"compute_time", reply.compute_time()},
          {"sample_period", plan.sample_period()},
          {"primitives", primitives},
          {"sample_fields",
           "t s; r_ned, v_ned m, m/s; v_body m/s; omega_body rad/s; attitude [psi, theta, phi] "
           "rad (Euler 3-2-1); controls [a1, b1, theta0_mr, theta0_tr] rad"},
          {"samples", samples}};
}

void print_summary(const helix::PlanReply& reply, const helix::PlannedTrajectory& plan,
                   const smoother::MissionFile& m) {
  const bool ok = reply.status() == helix::PLAN_STATUS_ACCEPTED;
  std::cout << (ok ? "ACCEPTED" : "REJECTED") << ": mission "
            << (m.name.empty() ? "(unnamed)" : m.name) << " for '" << reply.vehicle_id().to_string()
            << "', " << smoother::to_string(m.options.mode) << ", request " << reply.request_id()
            << '\n';
  std::cout << "reason: " << (reply.reason().empty() ? "(none)" : reply.reason()) << '\n';
  if (!ok) return;
  std::size_t maneuvers = 0;
  for (const helix::PlannedPrimitive& p : plan.primitives()) maneuvers += is_trim(p) ? 0 : 1;
  std::cout << std::fixed << std::setprecision(2) << "plan: " << plan.total_duration() << " s, "
            << plan.primitives().size() << " primitives (" << plan.primitives().size() - maneuvers
            << " trims, " << maneuvers << " maneuvers), max load factor " << std::setprecision(3)
            << plan.max_load_factor() << ", " << plan.samples().size() << " goal samples every "
            << plan.sample_period() << " s\n"
            << "library '" << plan.library_id().to_string() << "' revision "
            << plan.library_revision() << ", planned in " << std::setprecision(2)
            << plan.compute_time() * 1e3 << " ms\n"
            << "primitives\n      start[s]   dur[s]  kind       id  note\n";
  for (const helix::PlannedPrimitive& p : plan.primitives()) {
    std::cout << "  " << std::setw(12) << p.start_time() << std::setw(9) << p.duration() << "  "
              << std::left << std::setw(9) << (is_trim(p) ? "trim" : "maneuver") << std::right
              << std::setw(4) << p.primitive_id() << "  " << p.note() << '\n';
  }
}

}  // namespace

void run_remote_plan(const smoother::MissionFile& mission, const RemotePlanOptions& o) {
  if (!(o.timeout > 0.0) || o.timeout > 86400.0)
    throw CliError("--timeout must be in (0, 86400] s");
  const auto timeout = std::chrono::milliseconds(static_cast<long>(o.timeout * 1000.0));
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  helix::PathRequest request;
  try {
    request = helix::convert::to_idl(mission);
  } catch (const std::invalid_argument& e) {
    throw CliError(e.what());
  }
  // A requester of its own, so neither an earlier plan (the topic is durable) nor another
  // client's answer is taken for this one.
  const std::string requester =
      "helix-plan/" + std::to_string(getpid()) + "/" +
      std::to_string(std::chrono::system_clock::now().time_since_epoch().count() % 1000000007);
  request.vehicle_id(o.vehicle_id);
  request.requester(requester);
  request.request_id(1);
  request.library_id(o.library_id);
  request.stamp(hd::wall_clock_now());
  hd::Participant participant(hd::participant_options(o.dds, "helix-cli/plan"));
  hd::Reader<helix::PlanReplyPubSubType> replies(participant, helix::TOPIC_PLAN_REPLY);
  hd::Reader<helix::PlannedTrajectoryPubSubType> plans(participant,
                                                       helix::TOPIC_PLANNED_TRAJECTORY);
  hd::Writer<helix::PathRequestPubSubType> requests(participant, helix::TOPIC_PATH_REQUEST);
  if (!requests.wait_for_matched(1, timeout)) {
    throw CliError("no helix-smoother matched on domain " +
                   std::to_string(participant.domain_id()) + " within " + seconds(o.timeout));
  }
  // The smoother is the only writer of plan replies: wait for it too (another reader of path
  // requests, e.g. a recorder, may be the one matched first).
  if (!replies.wait_for_matched(1, timeout)) {
    throw CliError("no helix-smoother's plan replies on domain " +
                   std::to_string(participant.domain_id()) + " within " + seconds(o.timeout));
  }
  const auto ours = [&requester](const auto& answer) {
    return answer.requester().to_string() == requester && answer.request_id() == 1;
  };
  const auto timed_out = [&](const std::string& what) {
    return CliError("no " + what + " for request 1 of '" + requester + "' within " +
                    seconds(o.timeout) + " on domain " + std::to_string(participant.domain_id()));
  };
  requests.write(request);
  // Until the reply: the request again every 2 s (its reader may have been matched after the
  // first write; a request is volatile). The smoother answers each; the first answer is taken.
  auto resend = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  helix::PlanReply reply;
  for (;;) {
    const auto now = std::chrono::steady_clock::now();
    if (now >= resend) {
      requests.write(request);
      resend = now + std::chrono::seconds(2);
    }
    if (now >= deadline) throw timed_out("plan reply");
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - now);
    if (replies.take(reply, std::min(left, std::chrono::milliseconds(100))) && ours(reply)) break;
  }
  // An accepted request's plan is the vehicle's durable sample: it arrives even if its reader
  // matched late, unless a later accepted request for the vehicle replaced it first.
  helix::PlannedTrajectory plan;
  if (reply.status() == helix::PLAN_STATUS_ACCEPTED) {
    for (;;) {
      const auto now = std::chrono::steady_clock::now();
      if (now >= deadline) throw timed_out("planned trajectory (accepted; replaced since?)");
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - now);
      if (plans.take(plan, std::min(left, std::chrono::milliseconds(100))) && ours(plan)) break;
    }
  }
  const nlohmann::json json = reply_json(reply, plan, mission);
  if (!o.out.empty()) {
    std::ofstream out(o.out);
    out << json.dump(1) << '\n';
    if (!out) throw CliError("cannot write " + o.out);
  }
  if (o.json) {
    std::cout << json.dump(1) << '\n';
  } else {
    print_summary(reply, plan, mission);
  }
  if (reply.status() != helix::PLAN_STATUS_ACCEPTED) {
    throw CliError("plan rejected by helix-smoother: " + reply.reason());
  }
}

}  // namespace helix::cli
