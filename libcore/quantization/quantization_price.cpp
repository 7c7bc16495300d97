// The compatibilized transition planned by the smoother on a two-segment mission, the continuous
// problem solved by the maneuver transcription with the end on the outgoing line, both timed to a
// common point.
#include "quantization/quantization_price.hpp"

#include <algorithm>
#include <sstream>
#include <vector>

#include "smoother/smoother.hpp"

namespace helix::quantization {
namespace {

// The first and last primitive the smoother planned for the task: the transition.
struct Transition {
  const smoother::PlannedPrimitive* first = nullptr;
  const smoother::PlannedPrimitive* last = nullptr;
};

Transition find_transition(std::span<const smoother::PlannedPrimitive> primitives, Task task) {
  const smoother::Role role = task == Task::kTurn ? smoother::Role::kTurn : smoother::Role::kClimb;
  const int waypoint = task == Task::kTurn ? 1 : 0;
  Transition t;
  for (const smoother::PlannedPrimitive& p : primitives) {
    if (p.role != role || p.waypoint != waypoint) continue;
    if (t.first == nullptr) t.first = &p;
    t.last = &p;
  }
  return t;
}

}  // namespace

CommonPointTimes common_point_times(double plan_duration, double plan_along,
                                    double continuous_duration, double continuous_along,
                                    double speed) {
  const double common = std::max(plan_along, continuous_along);
  return {plan_duration + (common - plan_along) / speed,
          continuous_duration + (common - continuous_along) / speed};
}

PriceResult price_of_quantization(const vehicle::VehicleParams& params,
                                  const library::MotionLibrary& library,
                                  const PriceRequest& request,
                                  const primitives::ManeuverOptions& base) {
  PriceResult out;
  const bool turn = request.task == Task::kTurn;
  if (turn && std::abs(std::abs(request.turn_angle) - M_PI_2) > 1e-12) {
    out.reason = "the turn must be +-90 degrees (its end line is one component of Delta r)";
    return out;
  }
  const library::Trim* level = library.find_straight_level(request.speed);
  if (level == nullptr) {
    out.reason =
        "the library has no straight-and-level trim at " + std::to_string(request.speed) + " m/s";
    return out;
  }
  // The two-segment mission of the task, flying North first.
  const double l = request.leg;
  const library::Vec3d w1 =
      turn ? library::Vec3d(l, 0.0, 0.0) : library::Vec3d(l, 0.0, -request.climb);
  const library::Vec3d out_direction =
      turn ? library::Vec3d(std::cos(request.turn_angle), std::sin(request.turn_angle), 0.0)
           : library::Vec3d::UnitX();
  const library::Vec3d w2 = w1 + l * out_direction;
  const std::vector<library::Vec3d> waypoints = {library::Vec3d::Zero(), w1, w2};
  const std::vector<double> speeds = {request.speed, request.speed};
  smoother::Mission mission;
  mission.waypoints_ned = waypoints;
  mission.speeds = speeds;
  smoother::PlanOptions plan_options;
  plan_options.sample = false;
  smoother::Smoother smoother(library);
  const smoother::PlanStatus& status = smoother.plan(mission, plan_options);
  if (!status.ok()) {
    out.reason = std::string("the smoother did not plan the task: ") + status.reason.data();
    return out;
  }
  const Transition t = find_transition(smoother.primitives(), request.task);
  if (t.first == nullptr || t.first->kind != smoother::PrimitiveKind::kManeuver) {
    out.reason = "the plan has no transition maneuver for the task";
    return out;
  }
  const library::Vec3d a = t.first->r_ned_entry;
  const library::Vec3d b = t.last->r_ned_exit;
  // Along the outgoing line from the start point: east (or west) after the turn, north on the
  // climb's line.
  const library::Vec3d along_axis =
      turn ? library::Vec3d(0.0, request.turn_angle > 0.0 ? 1.0 : -1.0, 0.0)
           : library::Vec3d::UnitX();
  out.plan_duration = t.last->start_time + t.last->duration - t.first->start_time;
  out.plan_along = along_axis.dot(b - a);

  // The continuous problem: from the level trim at the transition's start (heading North, the
  // local frame L is NED there) to the level trim on the outgoing line, same model and limits.
  library::Trim to = *level;
  to.attitude.psi = turn ? request.turn_angle : 0.0;
  primitives::ManeuverOptions o = base;
  o.n_max = t.first->maneuver->n_max;
  o.control_weight = 0.0;
  o.rate_weight = request.rate_weight;
  o.zero_track_change = true;
  o.zero_altitude_change = turn;
  o.zero_lateral_change = !turn;
  o.end_r_local = {};
  if (turn) {
    o.end_r_local[0] = w1.x() - a.x();
  } else {
    o.end_r_local[2] = b.z() - a.z();
  }
  o.initial_duration = out.plan_duration;
  const primitives::ManeuverSolution s = primitives::solve_maneuver(params, *level, to, o);
  out.continuous_duration = s.maneuver.duration;
  out.continuous_along = along_axis.dot(s.maneuver.delta_r_local);
  out.continuous_max_load_factor = s.maneuver.max_load_factor;
  out.continuous_elements = s.grid.elements();
  out.continuous_violation = s.maneuver.report.constraint_violation;
  out.continuous_optimality = s.maneuver.report.optimality;
  const CommonPointTimes times =
      common_point_times(out.plan_duration, out.plan_along, out.continuous_duration,
                         out.continuous_along, request.speed);
  out.plan_time = times.plan;
  out.continuous_time = times.continuous;
  out.excess = times.plan / times.continuous - 1.0;
  out.ok = s.ok();
  if (!s.ok()) out.reason = "the continuous problem: " + s.reason;
  return out;
}

}  // namespace helix::quantization
