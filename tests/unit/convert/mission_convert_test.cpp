// Missions (planning.idl PathRequest) both ways: a mission file's every field through a request
// and back, a request's mission fields through libcore and back, the refusals with their
// reasons, and the point of it all: every shipped mission, in every mode and strategy, planned
// from its file and from the request made of it gives the same plan, bit for bit.
#include "mission_convert.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>

#include "common_convert.hpp"
#include "distinct.hpp"
#include "smoother/kinematic_library.hpp"
#include "smoother/smoother.hpp"

namespace helix::convert::test {
namespace {

using test::expect_same;  // the field helpers of distinct.hpp, beside the overloads below

namespace sm = helix::smoother;

// Equal, or both NaN (libcore's "not given").
bool same(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

sm::MissionFile distinct_mission(sm::Strategy strategy, sm::PlanningMode mode) {
  Distinct d;
  sm::MissionFile m;
  m.name = "distinct mission";
  m.waypoints_ned = {d.vec3(), d.vec3(), d.vec3(), d.vec3()};
  m.speeds = {d.positive(), d.positive(), d.positive()};
  m.initial_speed = d.positive();
  m.final_speed = d.positive();
  m.hover_start = true;
  m.hover_end = true;
  m.hover_time = d.positive();
  m.options.strategy = strategy;
  m.options.mode = mode;
  m.options.cosine_support = d.positive();
  m.options.sample_period = d.positive();
  return m;
}

void expect_same(const sm::MissionFile& a, const sm::MissionFile& b) {
  EXPECT_EQ(a.name, b.name);
  ASSERT_EQ(a.waypoints_ned.size(), b.waypoints_ned.size());
  for (std::size_t r = 0; r < a.waypoints_ned.size(); ++r) {
    expect_same(a.waypoints_ned[r], b.waypoints_ned[r], "waypoints_ned");
  }
  EXPECT_EQ(a.speeds, b.speeds);
  EXPECT_TRUE(same(a.initial_speed, b.initial_speed)) << a.initial_speed << " " << b.initial_speed;
  EXPECT_TRUE(same(a.final_speed, b.final_speed)) << a.final_speed << " " << b.final_speed;
  EXPECT_EQ(a.hover_start, b.hover_start);
  EXPECT_EQ(a.hover_end, b.hover_end);
  EXPECT_EQ(a.hover_time, b.hover_time);
  EXPECT_TRUE(a.options == b.options);
}

sm::MissionFile through_request(const sm::MissionFile& m) {
  const MissionRequest back = mission_from_idl(to_idl(m));
  EXPECT_TRUE(back.ok()) << back.reason;
  return back.mission;
}

TEST(MissionConvert, MissionFileToRequestToMissionFileGivesEveryFieldBack) {
  for (sm::Strategy strategy : {sm::Strategy::kMinimumTime, sm::Strategy::kMinimumDeviation}) {
    for (sm::PlanningMode mode :
         {sm::PlanningMode::kCompatibilized, sm::PlanningMode::kInstantSwitch,
          sm::PlanningMode::kCosineInterpolation}) {
      const sm::MissionFile m = distinct_mission(strategy, mode);
      expect_same(through_request(m), m);
    }
  }
  sm::MissionFile unset =
      distinct_mission(sm::Strategy::kMinimumTime, sm::PlanningMode::kCompatibilized);
  unset.initial_speed = std::numeric_limits<double>::quiet_NaN();  // "not given"
  unset.final_speed = std::numeric_limits<double>::quiet_NaN();
  unset.hover_start = false;
  unset.name = "";
  const helix::PathRequest request = to_idl(unset);
  EXPECT_LT(request.initial_speed(), 0.0);
  EXPECT_LT(request.final_speed(), 0.0);
  expect_same(through_request(unset), unset);
}

TEST(MissionConvert, RequestToMissionToRequestGivesTheMissionFieldsBack) {
  helix::PathRequest r = to_idl(
      distinct_mission(sm::Strategy::kMinimumDeviation, sm::PlanningMode::kCosineInterpolation));
  r.final_speed(-1.0);  // "not given"
  // The request carries more than the mission: who asks, for which vehicle and library, when,
  // from which state. These are the caller's; to_idl leaves them for the caller to set.
  r.vehicle_id("lynx-7");
  r.requester("mission-tool");
  r.request_id(4242);
  r.stamp(to_idl_time(1234.5));
  r.library_id("lynx-paper");
  const MissionRequest m = mission_from_idl(r);
  ASSERT_TRUE(m.ok()) << m.reason;
  helix::PathRequest again = to_idl(m.mission);
  EXPECT_EQ(again.vehicle_id().to_string(), "");
  again.vehicle_id(r.vehicle_id());
  again.requester(r.requester());
  again.request_id(r.request_id());
  again.stamp(r.stamp());
  again.library_id(r.library_id());
  EXPECT_TRUE(again == r);
  EXPECT_EQ(again.hover_time(), r.hover_time());
  EXPECT_EQ(again.mission_name(), r.mission_name());
}

TEST(MissionConvert, WhatARequestCannotSayIsAnError) {
  sm::MissionFile m =
      distinct_mission(sm::Strategy::kMinimumTime, sm::PlanningMode::kCompatibilized);
  m.initial_speed = -3.0;
  try {
    to_idl(m);
    FAIL() << "a negative initial speed became a request";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("initial_speed"), std::string::npos) << e.what();
  }
  m.initial_speed = 20.0;
  m.name = std::string(65, 'm');
  EXPECT_THROW(to_idl(m), std::invalid_argument);
}

TEST(MissionConvert, RequestsTheSmootherCannotTakeAreRefusedWithTheReason) {
  library::MotionLibrary served;
  served.library_id = "lynx-paper";
  const helix::PathRequest good =
      to_idl(distinct_mission(sm::Strategy::kMinimumTime, sm::PlanningMode::kCompatibilized));
  EXPECT_TRUE(mission_from_idl(good, &served, 4).ok());
  EXPECT_EQ(mission_from_idl(good, nullptr, 4).reason, "no motion library received yet");
  EXPECT_EQ(mission_from_idl(good, &served, 3).reason, "4 way-points, at most 3");
  helix::PathRequest other = good;
  other.library_id("lynx-other");
  EXPECT_EQ(mission_from_idl(other, &served, 4).reason,
            "library 'lynx-other' is not the one served ('lynx-paper')");
  helix::PathRequest old = good;
  old.schema_version(helix::SCHEMA_VERSION + 1);
  EXPECT_EQ(mission_from_idl(old, &served, 4).reason,
            "schema version " + std::to_string(helix::SCHEMA_VERSION + 1) +
                ", this smoother speaks " + std::to_string(helix::SCHEMA_VERSION));
  EXPECT_EQ(mission_from_idl(old, nullptr, 4).reason, mission_from_idl(old).reason);
  helix::PathRequest strategy = good;
  strategy.strategy(static_cast<helix::SmoothingStrategy>(7));
  EXPECT_EQ(mission_from_idl(strategy).reason, "unknown smoothing strategy 7");
  helix::PathRequest mode = good;
  mode.planning_mode(static_cast<helix::PlanningMode>(9));
  EXPECT_EQ(mission_from_idl(mode).reason, "unknown planning mode 9");
}

// Every result of two plans compared exactly (same library, so the same trim pointers).
void expect_identical(const sm::Smoother& a, const sm::Smoother& b) {
  EXPECT_EQ(a.status().error, b.status().error);
  EXPECT_EQ(std::string(a.status().reason.data()), std::string(b.status().reason.data()));
  EXPECT_EQ(a.total_time(), b.total_time());
  EXPECT_TRUE(same(a.max_load_factor(), b.max_load_factor()));
  ASSERT_EQ(a.primitives().size(), b.primitives().size());
  for (std::size_t k = 0; k < a.primitives().size(); ++k) {
    const sm::PlannedPrimitive& p = a.primitives()[k];
    const sm::PlannedPrimitive& q = b.primitives()[k];
    EXPECT_TRUE(p.kind == q.kind && p.role == q.role && p.trim == q.trim &&
                p.maneuver == q.maneuver && p.id == q.id && p.start_time == q.start_time &&
                p.duration == q.duration && p.r_ned_entry == q.r_ned_entry &&
                p.chi_entry == q.chi_entry && p.r_ned_exit == q.r_ned_exit &&
                p.chi_exit == q.chi_exit && p.waypoint == q.waypoint)
        << "primitive " << k;
  }
  ASSERT_EQ(a.decisions().size(), b.decisions().size());
  for (std::size_t r = 0; r < a.decisions().size(); ++r) {
    const sm::WaypointDecision& d = a.decisions()[r];
    const sm::WaypointDecision& e = b.decisions()[r];
    EXPECT_TRUE(d.action == e.action && d.why == e.why && d.strategy == e.strategy &&
                d.turn_trim == e.turn_trim && d.second_trim == e.second_trim &&
                d.delta_chi_requested == e.delta_chi_requested &&
                d.delta_chi_flown == e.delta_chi_flown && d.xi == e.xi && d.eta == e.eta &&
                d.transition_time == e.transition_time && d.loop == e.loop &&
                d.candidates_evaluated == e.candidates_evaluated &&
                d.candidates_feasible == e.candidates_feasible &&
                d.first_primitive == e.first_primitive && d.primitive_count == e.primitive_count)
        << "decision " << r;
  }
  ASSERT_EQ(a.segments().size(), b.segments().size());
  for (std::size_t g = 0; g < a.segments().size(); ++g) {
    const sm::SegmentDecision& s = a.segments()[g];
    const sm::SegmentDecision& t = b.segments()[g];
    EXPECT_TRUE(s.length == t.length && s.track == t.track && s.delta_z == t.delta_z &&
                s.speed == t.speed && s.speed_change_length == t.speed_change_length &&
                s.climb_trim == t.climb_trim && s.climb_length == t.climb_length &&
                s.climb_time == t.climb_time &&
                s.climb_candidates_evaluated == t.climb_candidates_evaluated &&
                s.climb_candidates_feasible == t.climb_candidates_feasible &&
                s.coasting_time == t.coasting_time)
        << "segment " << g;
  }
  ASSERT_EQ(a.samples().size(), b.samples().size());
  for (std::size_t k = 0; k < a.samples().size(); ++k) {
    const sm::GoalSample& s = a.samples()[k];
    const sm::GoalSample& t = b.samples()[k];
    EXPECT_TRUE(s.t == t.t && s.r_ned == t.r_ned && s.v_ned == t.v_ned && s.v_body == t.v_body &&
                s.omega_body == t.omega_body && s.attitude.psi == t.attitude.psi &&
                s.attitude.theta == t.attitude.theta && s.attitude.phi == t.attitude.phi &&
                s.controls.a1 == t.controls.a1 && s.controls.b1 == t.controls.b1 &&
                s.controls.theta0_mr == t.controls.theta0_mr &&
                s.controls.theta0_tr == t.controls.theta0_tr && s.load_factor == t.load_factor &&
                s.primitive == t.primitive)
        << "sample " << k;
  }
}

TEST(MissionConvert, AMissionPlansTheSameFromItsFileAndFromItsRequest) {
  const library::MotionLibrary lib = sm::build_kinematic_library({});
  sm::Capacities capacities;
  capacities.max_samples = 100000;
  sm::Smoother from_file(lib, capacities);
  sm::Smoother from_request(lib, capacities);
  int files = 0;
  int accepted = 0;
  int hovers = 0;
  for (const auto& entry : std::filesystem::directory_iterator(HELIX_MISSIONS_DIR)) {
    if (entry.path().extension() != ".yaml") continue;
    ++files;
    const sm::MissionFile file = sm::load_mission_file(entry.path().string());
    for (sm::Strategy strategy : {sm::Strategy::kMinimumTime, sm::Strategy::kMinimumDeviation}) {
      for (sm::PlanningMode mode :
           {sm::PlanningMode::kCompatibilized, sm::PlanningMode::kInstantSwitch,
            sm::PlanningMode::kCosineInterpolation}) {
        sm::MissionFile variant = file;
        variant.options.strategy = strategy;
        variant.options.mode = mode;
        SCOPED_TRACE(entry.path().filename().string() + " " + sm::to_string(mode) + " " +
                     sm::to_string(strategy));
        const MissionRequest request = mission_from_idl(to_idl(variant));
        ASSERT_TRUE(request.ok()) << request.reason;
        from_file.plan(variant.mission(), variant.options);
        from_request.plan(request.mission.mission(), request.mission.options);
        expect_identical(from_file, from_request);
        accepted += from_file.status().ok();
        for (const sm::PlannedPrimitive& p : from_request.primitives()) {
          if (p.role == sm::Role::kHover) {
            EXPECT_EQ(p.duration, file.hover_time);
            ++hovers;
          }
        }
      }
    }
  }
  EXPECT_GE(files, 4);
  EXPECT_GE(accepted, 4 * 4);
  EXPECT_GE(hovers, 2);  // hover-ends.yaml holds its hovers through the request too
}

}  // namespace
}  // namespace helix::convert::test
