#include "plan_convert.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

#include "common_convert.hpp"

namespace helix::convert {

namespace {

// The overloads below would hide those of helix::convert (common_convert.hpp).
using convert::to_idl;

helix::PlannedTrajectory echo(const helix::PathRequest& r, const helix::Time& stamp) {
  helix::PlannedTrajectory out;
  out.schema_version(helix::SCHEMA_VERSION);
  out.vehicle_id(r.vehicle_id());
  out.requester(r.requester());
  out.request_id(r.request_id());
  out.stamp(stamp);
  out.library_id(r.library_id());
  out.strategy(r.strategy());
  out.planning_mode(r.planning_mode());
  out.cosine_support(
      r.planning_mode() == helix::PLANNING_MODE_COSINE_INTERPOLATION ? r.cosine_support() : 0.0);
  out.waypoints_ned(r.waypoints_ned());
  out.segment_speeds(r.segment_speeds());
  out.sample_period(r.sample_period());
  return out;
}

helix::SmoothingAction action_of(const smoother::WaypointDecision& d, helix::PlanningMode mode) {
  switch (d.action) {
    case smoother::Action::kTurn:
      if (d.loop) {
        return helix::SMOOTHING_ACTION_TURN_LOOP;
      }
      return d.why == smoother::Why::kOppositeTurn ? helix::SMOOTHING_ACTION_TURN_REVERSED
                                                   : helix::SMOOTHING_ACTION_TURN;
    case smoother::Action::kSpiral:
      return helix::SMOOTHING_ACTION_SPIRAL_TURN;
    case smoother::Action::kInstant:
      return mode == helix::PLANNING_MODE_COSINE_INTERPOLATION
                 ? helix::SMOOTHING_ACTION_COSINE_BLEND
                 : helix::SMOOTHING_ACTION_INSTANT_SWITCH;
    case smoother::Action::kStart:
    case smoother::Action::kEnd:
    case smoother::Action::kStraight:
      return helix::SMOOTHING_ACTION_NONE;
  }
  return helix::SMOOTHING_ACTION_NONE;
}

helix::PlannedPrimitive to_idl(const smoother::PlannedPrimitive& p) {
  helix::PlannedPrimitive out;
  const bool trim = p.kind == smoother::PrimitiveKind::kTrim;
  out.primitive_kind(trim ? helix::PRIMITIVE_KIND_TRIM : helix::PRIMITIVE_KIND_MANEUVER);
  out.primitive_id(p.id);
  out.start_time(p.start_time);
  out.duration(p.duration);
  out.coasting_time(trim ? p.duration : 0.0);
  out.entry_r_ned(to_idl(p.r_ned_entry));
  out.entry_chi(p.chi_entry);
  out.exit_r_ned(to_idl(p.r_ned_exit));
  out.exit_chi(p.chi_exit);
  out.waypoint_index(static_cast<uint32_t>(std::max(p.waypoint, 0)));
  std::string note = smoother::to_string(p.role);
  note += trim ? " trim " : " maneuver ";
  note += trim ? (p.trim != nullptr ? p.trim->name : "")
               : (p.maneuver != nullptr ? p.maneuver->name : "");
  out.note(note);
  return out;
}

// The decision at way-point w: its trims, then per primitive a maneuver id or a coasting time.
helix::WaypointDecision to_idl(const smoother::WaypointDecision& d, std::size_t w,
                               std::span<const smoother::PlannedPrimitive> primitives,
                               helix::PlanningMode mode) {
  helix::WaypointDecision out;
  out.waypoint_index(static_cast<uint32_t>(w));
  out.action(action_of(d, mode));
  out.delta_chi(d.delta_chi_requested);
  out.applied_delta_chi(d.delta_chi_flown);
  out.xi(d.xi);
  out.eta(d.eta);
  out.duration(d.transition_time);
  out.cost(d.cost());
  out.candidates_evaluated(static_cast<uint32_t>(d.candidates_evaluated));
  out.candidates_feasible(static_cast<uint32_t>(d.candidates_feasible));
  for (std::uint32_t id : {d.turn_trim, d.second_trim}) {
    if (id != library::kNoId) {
      out.trim_ids().push_back(id);
    }
  }
  const auto first = static_cast<std::size_t>(std::max(d.first_primitive, 0));
  for (std::size_t k = 0; k < static_cast<std::size_t>(d.primitive_count); ++k) {
    const auto& p = primitives[first + k];
    if (p.kind == smoother::PrimitiveKind::kManeuver) {
      out.maneuver_ids().push_back(p.id);
    } else {
      out.coasting_times().push_back(p.duration);
    }
  }
  out.first_primitive_index(static_cast<uint32_t>(std::max(d.first_primitive, 0)));
  out.primitive_count(static_cast<uint32_t>(d.primitive_count));
  out.note(std::string(smoother::to_string(d.action)) + ": " + smoother::to_string(d.why) + " (" +
           smoother::to_string(d.strategy) + ")");
  return out;
}

// Primitive 2 on segment g (W_g -> W_{g+1}) as a CLIMB decision at its end way-point.
helix::WaypointDecision climb_to_idl(const smoother::SegmentDecision& s, std::size_t g) {
  helix::WaypointDecision out;
  out.waypoint_index(static_cast<uint32_t>(g + 1));
  out.action(helix::SMOOTHING_ACTION_CLIMB);
  out.delta_z(s.delta_z);
  out.duration(s.climb_time);
  out.candidates_evaluated(static_cast<uint32_t>(s.climb_candidates_evaluated));
  out.candidates_feasible(static_cast<uint32_t>(s.climb_candidates_feasible));
  out.trim_ids().push_back(s.climb_trim);
  out.note("climb on segment " + std::to_string(g) + " ending at W_" + std::to_string(g + 1));
  return out;
}

helix::GoalSample to_idl(const smoother::GoalSample& g) {
  helix::GoalSample out;
  out.t(g.t);
  out.r_ned(to_idl(g.r_ned));
  out.v_ned(to_idl(g.v_ned));
  out.v_body(to_idl(g.v_body));
  out.omega_body(to_idl(g.omega_body));
  out.attitude(to_idl(g.attitude));
  out.controls(to_idl(g.controls));
  out.load_factor(g.load_factor);
  out.primitive_index(static_cast<uint32_t>(std::max(g.primitive, 0)));
  return out;
}

// A reply addressed as `source` (the request, or the plan echoing it) is.
template <class Source>
helix::PlanReply addressed(const Source& source, helix::PlanStatus status,
                           const helix::Time& stamp) {
  helix::PlanReply out;
  out.schema_version(helix::SCHEMA_VERSION);
  out.vehicle_id(source.vehicle_id());
  out.requester(source.requester());
  out.request_id(source.request_id());
  out.stamp(stamp);
  out.status(status);
  return out;
}
}  // namespace

helix::PlanReply rejected_reply(const helix::PathRequest& r, const std::string& reason,
                                double compute_time, const helix::Time& stamp) {
  helix::PlanReply out = addressed(r, helix::PLAN_STATUS_REJECTED, stamp);
  out.reason(reason);
  out.compute_time(compute_time);
  return out;
}

helix::PlanReply accepted_reply(const helix::PlannedTrajectory& plan, const helix::Time& stamp) {
  helix::PlanReply out = addressed(plan, helix::PLAN_STATUS_ACCEPTED, stamp);
  out.library_id(plan.library_id());
  out.library_revision(plan.library_revision());
  out.total_duration(plan.total_duration());
  out.max_load_factor(plan.max_load_factor());
  out.compute_time(plan.compute_time());
  out.primitive_count(static_cast<uint32_t>(plan.primitives().size()));
  out.sample_count(static_cast<uint32_t>(plan.samples().size()));
  return out;
}

helix::PlannedTrajectory plan_to_idl(const helix::PathRequest& r, const smoother::Smoother& s,
                                     const library::MotionLibrary& lib, double compute_time,
                                     const helix::Time& stamp) {
  if (!s.status().ok()) {
    throw std::invalid_argument(std::string("plan_to_idl: the smoother's last plan failed (") +
                                s.status().reason.data() + ")");
  }
  auto out = echo(r, stamp);
  out.library_id(lib.library_id);
  out.library_revision(lib.revision);
  out.compute_time(compute_time);
  out.total_duration(s.total_time());
  const auto primitives = s.primitives();
  for (const auto& p : primitives) {
    out.primitives().push_back(to_idl(p));
  }
  const auto decisions = s.decisions();
  for (std::size_t w = 0; w < decisions.size(); ++w) {
    out.decisions().push_back(to_idl(decisions[w], w, primitives, r.planning_mode()));
  }
  const auto segments = s.segments();
  for (std::size_t g = 0; g < segments.size(); ++g) {
    if (segments[g].climb_trim != library::kNoId) {
      out.decisions().push_back(climb_to_idl(segments[g], g));
    }
  }
  out.samples().reserve(s.samples().size());
  for (const auto& g : s.samples()) {
    out.samples().push_back(to_idl(g));
  }
  out.max_load_factor(s.max_load_factor());
  return out;
}

std::vector<smoother::GoalSample> goal_samples_from_idl(const helix::PlannedTrajectory& plan) {
  if (plan.schema_version() != helix::SCHEMA_VERSION) {
    throw std::invalid_argument("planned trajectory: schema_version " +
                                std::to_string(plan.schema_version()) + ", expected " +
                                std::to_string(helix::SCHEMA_VERSION));
  }
  std::vector<smoother::GoalSample> samples;
  samples.reserve(plan.samples().size());
  for (const helix::GoalSample& g : plan.samples()) {
    smoother::GoalSample s;
    s.t = g.t();
    s.r_ned = from_idl(g.r_ned());
    s.v_ned = from_idl(g.v_ned());
    s.v_body = from_idl(g.v_body());
    s.omega_body = from_idl(g.omega_body());
    s.attitude = from_idl(g.attitude());
    s.controls = from_idl(g.controls());
    s.load_factor = g.load_factor();
    s.primitive = static_cast<int>(
        std::min<std::uint32_t>(g.primitive_index(), std::numeric_limits<int>::max()));
    samples.push_back(s);
  }
  return samples;
}

TrackablePlan plan_from_idl(const helix::PlannedTrajectory& plan,
                            const library::MotionLibrary& library) {
  const auto bad = [](const std::string& what) {
    throw std::invalid_argument("planned trajectory: " + what);
  };
  if (plan.schema_version() != helix::SCHEMA_VERSION) {
    bad("schema_version " + std::to_string(plan.schema_version()) + ", expected " +
        std::to_string(helix::SCHEMA_VERSION));
  }
  if (plan.library_id().to_string() != library.library_id ||
      plan.library_revision() != library.revision) {
    bad("of library " + plan.library_id().to_string() + " revision " +
        std::to_string(plan.library_revision()) + ", not of " + library.library_id + " revision " +
        std::to_string(library.revision));
  }
  TrackablePlan out;
  out.primitives.reserve(plan.primitives().size());
  for (std::size_t i = 0; i < plan.primitives().size(); ++i) {
    const helix::PlannedPrimitive& p = plan.primitives()[i];
    smoother::PlannedPrimitive q;
    q.id = p.primitive_id();
    if (p.primitive_kind() == helix::PRIMITIVE_KIND_TRIM) {
      q.kind = smoother::PrimitiveKind::kTrim;
      q.trim = library.find_trim(q.id);
      if (q.trim == nullptr)
        bad("primitives[" + std::to_string(i) + "]: unknown trim " + std::to_string(q.id));
    } else {
      q.kind = smoother::PrimitiveKind::kManeuver;
      q.maneuver = library.find_maneuver(q.id);
      if (q.maneuver == nullptr) {
        bad("primitives[" + std::to_string(i) + "]: unknown maneuver " + std::to_string(q.id));
      }
    }
    q.start_time = p.start_time();
    q.duration = p.duration();
    q.r_ned_entry = from_idl(p.entry_r_ned());
    q.chi_entry = p.entry_chi();
    q.r_ned_exit = from_idl(p.exit_r_ned());
    q.chi_exit = p.exit_chi();
    q.waypoint = static_cast<int>(p.waypoint_index());
    out.primitives.push_back(q);
  }
  out.samples = goal_samples_from_idl(plan);
  for (std::size_t i = 0; i < out.samples.size(); ++i) {
    if (static_cast<std::size_t>(out.samples[i].primitive) >= out.primitives.size()) {
      bad("samples[" + std::to_string(i) + "]: primitive_index " +
          std::to_string(plan.samples()[i].primitive_index()) + " beyond the " +
          std::to_string(out.primitives.size()) + " primitives");
    }
  }
  return out;
}

}  // namespace helix::convert
