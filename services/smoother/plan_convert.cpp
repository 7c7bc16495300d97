#include "plan_convert.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "common_convert.hpp"
#include "helix_dds/wall_clock.hpp"
#include "kinematics/track.hpp"

namespace helix::convert {

namespace {

helix::PlannedTrajectory echo(const helix::PathRequest& r) {
  helix::PlannedTrajectory out;
  out.schema_version(helix::SCHEMA_VERSION);
  out.vehicle_id(r.vehicle_id());
  out.requester(r.requester());
  out.request_id(r.request_id());
  out.stamp(helix::dds::wall_clock_now());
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

}  // namespace

smoother::Mission mission_from_idl(const helix::PathRequest& r, MissionBuffers& buffers) {
  buffers.waypoints.clear();
  buffers.speeds.clear();
  for (const auto& w : r.waypoints_ned()) {
    buffers.waypoints.push_back(from_idl(w));
  }
  buffers.speeds.assign(r.segment_speeds().begin(), r.segment_speeds().end());
  smoother::Mission mission;
  mission.waypoints_ned = buffers.waypoints;
  mission.speeds = buffers.speeds;
  if (r.initial_speed() >= 0.0) {
    mission.initial_speed = r.initial_speed();
  }
  if (r.final_speed() >= 0.0) {
    mission.final_speed = r.final_speed();
  }
  mission.hover_start = r.hover_at_start();
  mission.hover_end = r.hover_at_end();
  return mission;
}

smoother::PlanOptions options_from_idl(const helix::PathRequest& r) {
  smoother::PlanOptions options;
  options.strategy = r.strategy() == helix::SMOOTHING_STRATEGY_MIN_DEVIATION
                         ? smoother::Strategy::kMinimumDeviation
                         : smoother::Strategy::kMinimumTime;
  switch (r.planning_mode()) {
    case helix::PLANNING_MODE_INSTANT_SWITCH:
      options.mode = smoother::PlanningMode::kInstantSwitch;
      break;
    case helix::PLANNING_MODE_COSINE_INTERPOLATION:
      options.mode = smoother::PlanningMode::kCosineInterpolation;
      options.cosine_support = r.cosine_support();
      break;
    default:
      options.mode = smoother::PlanningMode::kCompatibilized;
  }
  options.sample_period = r.sample_period();
  options.sample = true;
  return options;
}

helix::PlannedTrajectory rejection(const helix::PathRequest& r, const std::string& reason) {
  auto out = echo(r);
  out.status(helix::PLAN_STATUS_REJECTED);
  out.reason(reason);
  return out;
}

helix::PlannedTrajectory plan_to_idl(const helix::PathRequest& r, const smoother::Smoother& s,
                                     const library::MotionLibrary& lib, double compute_time) {
  if (!s.status().ok()) {
    auto out = rejection(r, s.status().reason.data());
    out.library_id(lib.library_id);
    out.library_revision(lib.revision);
    out.compute_time(compute_time);
    return out;
  }
  auto out = echo(r);
  out.status(helix::PLAN_STATUS_ACCEPTED);
  out.library_id(lib.library_id);
  out.library_revision(lib.revision);
  out.compute_time(compute_time);
  out.total_duration(s.total_time());

  const auto samples = s.samples();
  const auto primitives = s.primitives();
  for (std::size_t i = 0; i < primitives.size(); ++i) {
    const auto& p = primitives[i];
    helix::PlannedPrimitive q;
    const bool trim = p.kind == smoother::PrimitiveKind::kTrim;
    q.primitive_kind(trim ? helix::PRIMITIVE_KIND_TRIM : helix::PRIMITIVE_KIND_MANEUVER);
    q.primitive_id(p.id);
    q.start_time(p.start_time);
    q.duration(p.duration);
    q.coasting_time(trim ? p.duration : 0.0);
    q.entry_r_ned(to_idl(p.r_ned_entry));
    q.entry_chi(p.chi_entry);
    if (i + 1 < primitives.size()) {
      q.exit_r_ned(to_idl(primitives[i + 1].r_ned_entry));
      q.exit_chi(primitives[i + 1].chi_entry);
    } else if (!samples.empty()) {
      q.exit_r_ned(to_idl(samples.back().r_ned));
      q.exit_chi(kinematics::track_angle(samples.back().v_ned));
    }
    q.waypoint_index(static_cast<uint32_t>(std::max(p.waypoint, 0)));
    std::string note = smoother::to_string(p.role);
    note += trim ? " trim " : " maneuver ";
    note += trim ? (p.trim != nullptr ? p.trim->name : "")
                 : (p.maneuver != nullptr ? p.maneuver->name : "");
    q.note(note);
    out.primitives().push_back(q);
  }

  const auto decisions = s.decisions();
  for (std::size_t w = 0; w < decisions.size(); ++w) {
    const auto& d = decisions[w];
    helix::WaypointDecision q;
    q.waypoint_index(static_cast<uint32_t>(w));
    q.action(action_of(d, r.planning_mode()));
    q.delta_chi(d.delta_chi_requested);
    q.applied_delta_chi(d.delta_chi_flown);
    q.xi(d.xi);
    q.eta(d.eta);
    q.duration(d.transition_time);
    q.cost(d.strategy == smoother::Strategy::kMinimumDeviation ? d.xi * d.xi + d.eta * d.eta
                                                               : d.transition_time);
    q.candidates_evaluated(static_cast<uint32_t>(d.candidates_evaluated));
    q.candidates_feasible(static_cast<uint32_t>(d.candidates_feasible));
    if (d.turn_trim != library::kNoId) {
      q.trim_ids().push_back(d.turn_trim);
    }
    if (d.second_trim != library::kNoId) {
      q.trim_ids().push_back(d.second_trim);
    }
    for (int k = 0; k < d.primitive_count; ++k) {
      const auto& p = primitives[static_cast<std::size_t>(d.first_primitive + k)];
      if (p.kind == smoother::PrimitiveKind::kManeuver) {
        q.maneuver_ids().push_back(p.id);
      } else {
        q.coasting_times().push_back(p.duration);
      }
    }
    q.first_primitive_index(static_cast<uint32_t>(std::max(d.first_primitive, 0)));
    q.primitive_count(static_cast<uint32_t>(d.primitive_count));
    q.note(std::string(smoother::to_string(d.action)) + ": " + smoother::to_string(d.why) + " (" +
           smoother::to_string(d.strategy) + ")");
    out.decisions().push_back(q);
  }
  const auto segments = s.segments();
  for (std::size_t g = 0; g < segments.size(); ++g) {
    const auto& seg = segments[g];
    if (seg.climb_trim == library::kNoId) {
      continue;
    }
    helix::WaypointDecision q;
    q.waypoint_index(static_cast<uint32_t>(g + 1));
    q.action(helix::SMOOTHING_ACTION_CLIMB);
    q.delta_z(seg.delta_z);
    q.duration(seg.climb_time);
    q.candidates_evaluated(static_cast<uint32_t>(seg.climb_candidates_evaluated));
    q.candidates_feasible(static_cast<uint32_t>(seg.climb_candidates_feasible));
    q.trim_ids().push_back(seg.climb_trim);
    q.note("climb on segment " + std::to_string(g) + " ending at W_" + std::to_string(g + 1));
    out.decisions().push_back(q);
  }

  double max_n = 0.0;
  out.samples().reserve(samples.size());
  for (const auto& g : samples) {
    helix::GoalSample q;
    q.t(g.t);
    q.r_ned(to_idl(g.r_ned));
    q.v_ned(to_idl(g.v_ned));
    q.v_body(to_idl(g.v_body));
    q.omega_body(to_idl(g.omega_body));
    q.attitude(to_idl(g.attitude));
    q.controls(to_idl(g.controls));
    q.load_factor(g.load_factor);
    q.primitive_index(static_cast<uint32_t>(std::max(g.primitive, 0)));
    max_n = std::max(max_n, g.load_factor);
    out.samples().push_back(q);
  }
  out.max_load_factor(max_n);
  return out;
}

}  // namespace helix::convert
