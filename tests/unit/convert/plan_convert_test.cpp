// Plans (planning.idl PlannedTrajectory) from the smoother's result: every primitive, decision
// and goal sample field against the smoother's own, the request echoed, and the trajectory's
// invariants checked on the IDL alone (primitives contiguous in time and space, the last exit at
// W_n, max_load_factor the maximum of the samples' load factors); the actions of the three
// planning modes; the replies, rejections with their reasons.
#include "plan_convert.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "common_convert.hpp"
#include "distinct.hpp"
#include "mission_convert.hpp"
#include "smoother/kinematic_library.hpp"
#include "smoother/mission_file.hpp"

namespace helix::convert::test {
namespace {

namespace sm = helix::smoother;

const library::MotionLibrary& kinematic() {
  static const library::MotionLibrary lib = [] {
    library::MotionLibrary l = sm::build_kinematic_library({});
    l.library_id = "kinematic";
    l.revision = 17;
    return l;
  }();
  return lib;
}

sm::MissionFile mission(const std::string& file) {
  return sm::load_mission_file(std::string(HELIX_MISSIONS_DIR) + "/" + file);
}

helix::PathRequest request_of(const sm::MissionFile& m) {
  helix::PathRequest r = to_idl(m);
  r.vehicle_id("lynx-1");
  r.requester("plan_convert_test");
  r.request_id(31);
  return r;
}

const sm::Capacities kCapacities;

struct Planned {
  helix::PathRequest request;
  sm::Smoother smoother{kinematic(), kCapacities};
  helix::PlannedTrajectory plan;
};

void plan(Planned& p, const sm::MissionFile& m) {
  p.request = request_of(m);
  const MissionRequest asked = mission_from_idl(p.request);
  ASSERT_TRUE(asked.ok()) << asked.reason;
  if (p.smoother.plan(asked.mission.mission(), asked.mission.options).ok()) {
    p.plan = plan_to_idl(p.request, p.smoother, kinematic(), 0.125, to_idl_time(99.5));
  }
}

TEST(PlanConvert, EveryFieldComesFromTheSmoothersResult) {
  Planned p;
  plan(p, mission("reference.yaml"));
  const sm::Smoother& s = p.smoother;
  const helix::PlannedTrajectory& out = p.plan;
  ASSERT_TRUE(s.status().ok()) << s.status().reason.data();
  EXPECT_EQ(out.schema_version(), helix::SCHEMA_VERSION);
  EXPECT_EQ(out.vehicle_id().to_string(), "lynx-1");
  EXPECT_EQ(out.requester().to_string(), "plan_convert_test");
  EXPECT_EQ(out.request_id(), 31u);
  EXPECT_EQ(from_idl_time(out.stamp()), 99.5);
  EXPECT_EQ(out.library_id().to_string(), "kinematic");
  EXPECT_EQ(out.library_revision(), 17u);
  EXPECT_EQ(out.compute_time(), 0.125);
  EXPECT_EQ(out.waypoints_ned(), p.request.waypoints_ned());
  EXPECT_EQ(out.segment_speeds(), p.request.segment_speeds());
  EXPECT_EQ(out.sample_period(), p.request.sample_period());
  EXPECT_EQ(out.cosine_support(), 0.0);  // not the cosine mode
  EXPECT_EQ(out.total_duration(), s.total_time());
  EXPECT_EQ(out.max_load_factor(), s.max_load_factor());

  ASSERT_EQ(out.primitives().size(), s.primitives().size());
  for (std::size_t k = 0; k < s.primitives().size(); ++k) {
    const sm::PlannedPrimitive& a = s.primitives()[k];
    const helix::PlannedPrimitive& b = out.primitives()[k];
    const bool trim = a.kind == sm::PrimitiveKind::kTrim;
    EXPECT_EQ(b.primitive_kind(),
              trim ? helix::PRIMITIVE_KIND_TRIM : helix::PRIMITIVE_KIND_MANEUVER);
    EXPECT_EQ(b.primitive_id(), a.id);
    EXPECT_EQ(b.start_time(), a.start_time);
    EXPECT_EQ(b.duration(), a.duration);
    EXPECT_EQ(b.coasting_time(), trim ? a.duration : 0.0);
    expect_same(from_idl(b.entry_r_ned()), a.r_ned_entry, "entry_r_ned");
    EXPECT_EQ(b.entry_chi(), a.chi_entry);
    expect_same(from_idl(b.exit_r_ned()), a.r_ned_exit, "exit_r_ned");
    EXPECT_EQ(b.exit_chi(), a.chi_exit);
    EXPECT_EQ(b.waypoint_index(), static_cast<std::uint32_t>(std::max(a.waypoint, 0)));
    const std::string& name = trim ? a.trim->name : a.maneuver->name;
    EXPECT_NE(b.note().find(name), std::string::npos) << b.note();
  }
  std::size_t climbs = 0;
  for (const sm::SegmentDecision& g : s.segments()) climbs += g.climb_trim != library::kNoId;
  ASSERT_EQ(out.decisions().size(), s.decisions().size() + climbs);
  for (std::size_t r = 0; r < s.decisions().size(); ++r) {
    const sm::WaypointDecision& a = s.decisions()[r];
    const helix::WaypointDecision& b = out.decisions()[r];
    EXPECT_EQ(b.waypoint_index(), r);
    EXPECT_EQ(b.delta_chi(), a.delta_chi_requested);
    EXPECT_EQ(b.applied_delta_chi(), a.delta_chi_flown);
    EXPECT_EQ(b.xi(), a.xi);
    EXPECT_EQ(b.eta(), a.eta);
    EXPECT_EQ(b.duration(), a.transition_time);
    EXPECT_EQ(b.cost(), a.cost());
    EXPECT_EQ(b.candidates_evaluated(), static_cast<std::uint32_t>(a.candidates_evaluated));
    EXPECT_EQ(b.candidates_feasible(), static_cast<std::uint32_t>(a.candidates_feasible));
    EXPECT_EQ(b.first_primitive_index(),
              static_cast<std::uint32_t>(std::max(a.first_primitive, 0)));
    EXPECT_EQ(b.primitive_count(), static_cast<std::uint32_t>(a.primitive_count));
    EXPECT_EQ(b.maneuver_ids().size() + b.coasting_times().size(),
              static_cast<std::size_t>(a.primitive_count));
  }
  ASSERT_EQ(out.samples().size(), s.samples().size());
  for (std::size_t k = 0; k < s.samples().size(); ++k) {
    const sm::GoalSample& a = s.samples()[k];
    const helix::GoalSample& b = out.samples()[k];
    EXPECT_EQ(b.t(), a.t);
    expect_same(from_idl(b.r_ned()), a.r_ned, "r_ned");
    expect_same(from_idl(b.v_ned()), a.v_ned, "v_ned");
    expect_same(from_idl(b.v_body()), a.v_body, "v_body");
    expect_same(from_idl(b.omega_body()), a.omega_body, "omega_body");
    expect_same(from_idl(b.attitude()), a.attitude, "attitude");
    expect_same(from_idl(b.controls()), a.controls, "controls");
    EXPECT_EQ(b.load_factor(), a.load_factor);
    EXPECT_EQ(b.primitive_index(), static_cast<std::uint32_t>(a.primitive));
  }
}

// What a tracker may rely on, checked on the IDL alone.
void check_trajectory(const helix::PlannedTrajectory& out) {
  const auto& prims = out.primitives();
  ASSERT_FALSE(prims.empty());
  for (std::size_t k = 0; k + 1 < prims.size(); ++k) {
    EXPECT_NEAR(prims[k + 1].start_time(), prims[k].start_time() + prims[k].duration(), 1e-9);
    EXPECT_TRUE(prims[k].exit_r_ned() == prims[k + 1].entry_r_ned()) << "primitive " << k;
    EXPECT_EQ(prims[k].exit_chi(), prims[k + 1].entry_chi()) << "primitive " << k;
  }
  EXPECT_NEAR(prims.back().start_time() + prims.back().duration(), out.total_duration(), 1e-9);
  double n_max = 0.0;
  for (const helix::GoalSample& g : out.samples()) n_max = std::max(n_max, g.load_factor());
  EXPECT_EQ(out.max_load_factor(), n_max);
  EXPECT_NEAR(out.samples().back().t(), out.total_duration(), 1e-9);
}

TEST(PlanConvert, TheActionsOfTheThreeModes) {
  sm::MissionFile m = mission("reference.yaml");
  Planned compatibilized;
  plan(compatibilized, m);
  check_trajectory(compatibilized.plan);
  const auto& last = compatibilized.plan.primitives().back();
  EXPECT_LT((from_idl(last.exit_r_ned()) - m.waypoints_ned.back()).norm(), 1e-3);
  const auto& d = compatibilized.plan.decisions();
  EXPECT_EQ(d[0].action(), helix::SMOOTHING_ACTION_NONE);
  EXPECT_EQ(d[1].action(), helix::SMOOTHING_ACTION_TURN);
  EXPECT_EQ(d[2].action(), helix::SMOOTHING_ACTION_TURN);
  EXPECT_EQ(d[3].action(), helix::SMOOTHING_ACTION_NONE);
  ASSERT_EQ(d.size(), 6u);  // the climb on segment 0 and the descent on segment 2
  EXPECT_EQ(d[4].action(), helix::SMOOTHING_ACTION_CLIMB);
  EXPECT_EQ(d[4].waypoint_index(), 1u);
  EXPECT_EQ(d[4].delta_z(), -30.0);
  EXPECT_EQ(d[5].action(), helix::SMOOTHING_ACTION_CLIMB);
  EXPECT_EQ(d[5].waypoint_index(), 3u);
  EXPECT_EQ(d[5].delta_z(), 30.0);

  for (auto [mode, action] :
       {std::pair{sm::PlanningMode::kInstantSwitch, helix::SMOOTHING_ACTION_INSTANT_SWITCH},
        std::pair{sm::PlanningMode::kCosineInterpolation, helix::SMOOTHING_ACTION_COSINE_BLEND}}) {
    m.options.mode = mode;
    Planned baseline;
    plan(baseline, m);
    check_trajectory(baseline.plan);
    EXPECT_EQ(baseline.plan.decisions()[1].action(), action);
    EXPECT_EQ(baseline.plan.cosine_support(),
              mode == sm::PlanningMode::kCosineInterpolation ? m.options.cosine_support : 0.0);
  }

  Planned reversed;
  plan(reversed, mission("close-waypoints.yaml"));
  check_trajectory(reversed.plan);
  EXPECT_EQ(reversed.plan.decisions()[1].action(), helix::SMOOTHING_ACTION_TURN_REVERSED);
}

// A failed plan is never converted to a trajectory; its reply carries the smoother's reason. An
// accepted plan's reply summarises exactly the published trajectory.
TEST(PlanConvert, RepliesCarryTheReasonOrThePlansSummary) {
  sm::MissionFile m = mission("reference.yaml");
  m.speeds[1] = 27.0;  // no such trim
  Planned p;
  plan(p, m);
  ASSERT_FALSE(p.smoother.status().ok());
  EXPECT_THROW(plan_to_idl(p.request, p.smoother, kinematic(), 0.1, to_idl_time(1.0)),
               std::invalid_argument);
  const helix::PlanReply no =
      rejected_reply(p.request, p.smoother.status().reason.data(), 0.25, to_idl_time(5.0));
  EXPECT_EQ(no.schema_version(), helix::SCHEMA_VERSION);
  EXPECT_EQ(no.status(), helix::PLAN_STATUS_REJECTED);
  EXPECT_NE(no.reason().find("27"), std::string::npos) << no.reason();
  EXPECT_EQ(no.request_id(), 31u);
  EXPECT_EQ(no.requester().to_string(), "plan_convert_test");
  EXPECT_EQ(no.vehicle_id().to_string(), "lynx-1");
  EXPECT_EQ(from_idl_time(no.stamp()), 5.0);
  EXPECT_EQ(no.compute_time(), 0.25);
  EXPECT_EQ(no.sample_count(), 0u);

  Planned ok;
  plan(ok, mission("reference.yaml"));
  const helix::PlanReply yes = accepted_reply(ok.plan, to_idl_time(7.0));
  EXPECT_EQ(yes.status(), helix::PLAN_STATUS_ACCEPTED);
  EXPECT_TRUE(yes.reason().empty());
  EXPECT_EQ(yes.request_id(), 31u);
  EXPECT_EQ(yes.requester().to_string(), "plan_convert_test");
  EXPECT_EQ(yes.library_id().to_string(), "kinematic");
  EXPECT_EQ(yes.library_revision(), 17u);
  EXPECT_EQ(yes.total_duration(), ok.smoother.total_time());
  EXPECT_EQ(yes.max_load_factor(), ok.smoother.max_load_factor());
  EXPECT_EQ(yes.compute_time(), 0.125);
  EXPECT_EQ(yes.sample_count(), ok.smoother.samples().size());
  EXPECT_EQ(yes.primitive_count(), ok.smoother.primitives().size());
}

// The plan the controller tracks, back from the IDL: every sample and primitive equal to the
// smoother's own, the primitives resolved in the library; refused when of another schema or
// library revision, or naming a primitive or index the library / plan lacks.
TEST(PlanConvert, TheTrackedPlanComesBackBitForBit) {
  Planned p;
  plan(p, mission("reference.yaml"));
  const TrackablePlan t = plan_from_idl(p.plan, kinematic());
  const auto samples = p.smoother.samples();
  const auto primitives = p.smoother.primitives();
  ASSERT_EQ(t.samples.size(), samples.size());
  ASSERT_EQ(t.primitives.size(), primitives.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    EXPECT_TRUE(t.samples[i] == samples[i]) << "sample " << i;  // the defaulted ==: every field
  }
  for (std::size_t k = 0; k < primitives.size(); ++k) {
    const sm::PlannedPrimitive& a = primitives[k];
    const sm::PlannedPrimitive& b = t.primitives[k];
    EXPECT_EQ(b.kind, a.kind);
    EXPECT_EQ(b.id, a.id);
    EXPECT_EQ(b.trim, a.trim);
    EXPECT_EQ(b.maneuver, a.maneuver);
    EXPECT_EQ(b.start_time, a.start_time);
    EXPECT_EQ(b.duration, a.duration);
    expect_same(b.r_ned_entry, a.r_ned_entry, "r_ned_entry");
    expect_same(b.r_ned_exit, a.r_ned_exit, "r_ned_exit");
    EXPECT_EQ(b.chi_entry, a.chi_entry);
    EXPECT_EQ(b.chi_exit, a.chi_exit);
    EXPECT_EQ(b.waypoint, std::max(a.waypoint, 0));
  }

  const auto refused = [](const helix::PlannedTrajectory& plan, const library::MotionLibrary& lib,
                          const std::string& names) {
    try {
      plan_from_idl(plan, lib);
      ADD_FAILURE() << "accepted a plan that should name " << names;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(names), std::string::npos) << e.what();
    }
  };
  library::MotionLibrary newer = kinematic();
  newer.revision = 18;
  refused(p.plan, newer, "revision 17");
  helix::PlannedTrajectory bad = p.plan;
  bad.samples().back().primitive_index(static_cast<std::uint32_t>(primitives.size()));
  refused(bad, kinematic(), "primitive_index");
  bad = p.plan;
  bad.primitives()[0].primitive_id(999999);
  refused(bad, kinematic(), "999999");
  bad = p.plan;
  bad.schema_version(helix::SCHEMA_VERSION - 1);
  refused(bad, kinematic(), "schema_version " + std::to_string(helix::SCHEMA_VERSION - 1));
}

}  // namespace
}  // namespace helix::convert::test
