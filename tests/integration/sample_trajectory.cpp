#include "sample_trajectory.hpp"

#include <cmath>
#include <string>

namespace helix::test {

namespace {
// Values with full 52-bit mantissas, so any lossy conversion would show.
double value(std::size_t i, int field) {
  return std::sin(0.37 * static_cast<double>(i) + 1.3 * field) * 1234.567 + field / 7.0;
}

helix::Vec3 vec(std::size_t i, int field) {
  helix::Vec3 v;
  v.x(value(i, field));
  v.y(value(i, field + 1));
  v.z(value(i, field + 2));
  return v;
}
}  // namespace

helix::PlannedTrajectory sample_trajectory(std::size_t goal_samples) {
  helix::PlannedTrajectory plan;
  plan.schema_version(helix::SCHEMA_VERSION);
  plan.vehicle_id("lynx-1");
  plan.requester("integration-test");
  plan.request_id(4242);
  plan.stamp().sec(1700000000);
  plan.stamp().nanosec(123456789);
  plan.start_stamp().sec(1700000005);
  plan.start_stamp().nanosec(5);
  plan.library_id("lynx-default");
  plan.library_revision(7);
  plan.strategy(helix::SMOOTHING_STRATEGY_MIN_DEVIATION);
  plan.planning_mode(helix::PLANNING_MODE_COSINE_INTERPOLATION);
  plan.cosine_support(4.48);
  for (std::size_t w = 0; w < 8; ++w) {
    plan.waypoints_ned().push_back(vec(w, 10));
    plan.segment_speeds().push_back(20.0 + static_cast<double>(w) * 1.25);
  }
  for (std::size_t p = 0; p < 21; ++p) {
    helix::PlannedPrimitive prim;
    prim.primitive_kind(p % 2 == 0 ? helix::PRIMITIVE_KIND_TRIM : helix::PRIMITIVE_KIND_MANEUVER);
    prim.primitive_id(static_cast<uint32_t>(100 + p));
    prim.start_time(value(p, 20));
    prim.duration(value(p, 21));
    prim.coasting_time(value(p, 22));
    prim.entry_r_ned(vec(p, 23));
    prim.entry_chi(value(p, 26));
    prim.exit_r_ned(vec(p, 27));
    prim.exit_chi(value(p, 30));
    prim.waypoint_index(static_cast<uint32_t>(p / 3));
    prim.note("primitive " + std::to_string(p) + ": min time, largest |turn_rate| that fits");
    plan.primitives().push_back(prim);
  }
  for (std::size_t d = 0; d < 7; ++d) {
    helix::WaypointDecision dec;
    dec.waypoint_index(static_cast<uint32_t>(d + 1));
    dec.action(d % 2 == 0 ? helix::SMOOTHING_ACTION_TURN : helix::SMOOTHING_ACTION_CLIMB);
    dec.delta_chi(value(d, 40));
    dec.applied_delta_chi(value(d, 41));
    dec.delta_z(value(d, 42));
    dec.xi(value(d, 43));
    dec.eta(value(d, 44));
    dec.duration(value(d, 45));
    dec.cost(value(d, 46));
    dec.candidates_evaluated(static_cast<uint32_t>(12 + d));
    dec.candidates_feasible(static_cast<uint32_t>(3 + d));
    dec.trim_ids({1, static_cast<uint32_t>(2 + d), 3});
    dec.maneuver_ids({static_cast<uint32_t>(10 + d), static_cast<uint32_t>(20 + d)});
    dec.coasting_times({value(d, 47)});
    dec.first_primitive_index(static_cast<uint32_t>(3 * d));
    dec.primitive_count(3);
    dec.note("decision " + std::to_string(d));
    plan.decisions().push_back(dec);
  }
  plan.sample_period(0.02);
  plan.total_duration(0.02 * static_cast<double>(goal_samples));
  plan.max_load_factor(1.4987654321);
  plan.compute_time(1.25e-5);
  for (std::size_t i = 0; i < goal_samples; ++i) {
    helix::GoalSample s;
    s.t(0.02 * static_cast<double>(i));
    s.r_ned(vec(i, 50));
    s.v_ned(vec(i, 53));
    s.v_body(vec(i, 56));
    s.omega_body(vec(i, 59));
    s.attitude().phi(value(i, 62));
    s.attitude().theta(value(i, 63));
    s.attitude().psi(value(i, 64));
    s.controls().a1(value(i, 65));
    s.controls().b1(value(i, 66));
    s.controls().theta0_mr(value(i, 67));
    s.controls().theta0_tr(value(i, 68));
    s.load_factor(value(i, 69));
    s.primitive_index(static_cast<uint32_t>(i % 21));
    plan.samples().push_back(s);
  }
  return plan;
}

}  // namespace helix::test
