// helix-view's model (view_model.hpp) against the samples it is given: the plan's samples and
// primitives in the plan event, the flown path one point per kPointSpacing of the state stamps
// (25 Hz states: one point every third state, closed form), only the new points in an update,
// the bound of kMaxPoints kept by halving, another vehicle's samples left out, the snapshot whole.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "view_model.hpp"

namespace helix::view {
namespace {

using nlohmann::json;

helix::Time stamp_ns(long long ns) {
  helix::Time t;
  t.sec(static_cast<int>(ns / 1000000000));
  t.nanosec(static_cast<unsigned>(ns % 1000000000));
  return t;
}

helix::VehicleState state(const std::string& id, long long ns, double north) {
  helix::VehicleState s;
  s.vehicle_id(id);
  s.stamp(stamp_ns(ns));
  s.r_ned().x(north);
  s.r_ned().z(-30.0);
  s.attitude_quaternion().w(1.0);
  s.v_ned().x(3.0);
  s.v_ned().y(4.0);
  return s;
}

helix::PlannedTrajectory plan(const std::string& id, int samples) {
  helix::PlannedTrajectory p;
  p.vehicle_id(id);
  p.request_id(7);
  p.planning_mode(helix::PLANNING_MODE_COMPATIBILIZED);
  helix::PlannedPrimitive trim, maneuver;
  trim.primitive_kind(helix::PRIMITIVE_KIND_TRIM);
  trim.primitive_id(3);
  maneuver.primitive_kind(helix::PRIMITIVE_KIND_MANEUVER);
  maneuver.primitive_id(41);
  maneuver.note("turn at W_1");
  p.primitives({trim, maneuver});
  for (int i = 0; i < samples; ++i) {
    helix::GoalSample g;
    g.t(0.02 * i);
    g.r_ned().x(20.0 * g.t());
    g.r_ned().y(-1.0 * i);
    g.load_factor(1.0 + 0.001 * i);
    p.samples().push_back(g);
  }
  p.waypoints_ned().resize(3);
  return p;
}

std::vector<json> events_named(const std::vector<ViewEvent>& events, const std::string& name) {
  std::vector<json> out;
  for (const auto& e : events) {
    if (e.name == name) out.push_back(json::parse(e.data));
  }
  return out;
}

constexpr long long kStep = 40000000;  // ns: 25 Hz states, a point every third one (0, 0.12, ...)

TEST(ViewModel, ThePlanEventCarriesEverySampleAndNamesThePrimitives) {
  ViewModel model("");
  model.take(plan("lynx-1", 500));
  const auto plans = events_named(model.updates(), "plan");
  ASSERT_EQ(plans.size(), 1u);
  const json& p = plans[0];
  EXPECT_EQ(model.vehicle_id(), "lynx-1");
  EXPECT_EQ(p.at("planning_mode"), "compatibilized");
  EXPECT_EQ(p.at("request_id"), 7);
  ASSERT_EQ(p.at("samples").at("t").size(), 500u);
  ASSERT_EQ(p.at("samples").at("r_ned").size(), 500u);
  EXPECT_DOUBLE_EQ(p.at("samples").at("r_ned")[499][0].get<double>(), 20.0 * 0.02 * 499);
  EXPECT_DOUBLE_EQ(p.at("samples").at("r_ned")[499][1].get<double>(), -499.0);
  EXPECT_DOUBLE_EQ(p.at("samples").at("load_factor")[250].get<double>(), 1.25);
  EXPECT_EQ(p.at("primitives")[0].at("name"), "trim 3");
  EXPECT_EQ(p.at("primitives")[1].at("name"), "maneuver 41");
  EXPECT_EQ(p.at("primitives")[1].at("note"), "turn at W_1");
  EXPECT_EQ(p.at("waypoints_ned").size(), 3u);
  EXPECT_TRUE(events_named(model.updates(), "plan").empty()) << "a plan is sent once";
}

TEST(ViewModel, TheFlownPathHasAPointPerTenthOfASecondAndUpdatesOnlyTheNewOnes) {
  ViewModel model("lynx-1");
  for (int k = 0; k < 30; ++k) model.take(state("lynx-1", k * kStep, k));
  auto s = events_named(model.updates(), "state");
  ASSERT_EQ(s.size(), 1u);
  ASSERT_EQ(s[0].at("flown").size(), 10u);  // states 0, 3, ..., 27
  EXPECT_DOUBLE_EQ(s[0].at("flown")[9][0].get<double>(), 27.0);
  EXPECT_DOUBLE_EQ(s[0].at("speed").get<double>(), 5.0);
  EXPECT_DOUBLE_EQ(s[0].at("r_ned")[0].get<double>(), 29.0);  // the pose is the last state's
  for (int k = 30; k < 36; ++k) model.take(state("lynx-1", k * kStep, k));
  s = events_named(model.updates(), "state");
  ASSERT_EQ(s.size(), 1u);
  EXPECT_FALSE(s[0].at("flown_reset").get<bool>());
  ASSERT_EQ(s[0].at("flown").size(), 2u);  // 30, 33
  EXPECT_DOUBLE_EQ(s[0].at("flown")[0][0].get<double>(), 30.0);
  EXPECT_TRUE(events_named(model.updates(), "state").empty()) << "nothing new, no event";
}

TEST(ViewModel, ALongFlightIsThinnedByHalvesWithinTheBound) {
  ViewModel model("lynx-1");
  const int states = 3 * static_cast<int>(kMaxPoints) + 1;  // one point more than the bound
  for (int k = 0; k < states; ++k) model.take(state("lynx-1", k * kStep, k));
  EXPECT_EQ(model.flown_points(), kMaxPoints / 2 + 1);
  const auto s = events_named(model.updates(), "state");
  ASSERT_EQ(s.size(), 1u);
  EXPECT_TRUE(s[0].at("flown_reset").get<bool>()) << "the page takes a thinned path whole";
  const auto& flown = s[0].at("flown");
  ASSERT_EQ(flown.size(), kMaxPoints / 2 + 1);
  for (std::size_t i = 0; i + 1 < flown.size(); ++i) {  // every other point: 6 states apart
    EXPECT_DOUBLE_EQ(flown[i][0].get<double>(), 6.0 * static_cast<double>(i)) << i;
  }
  EXPECT_DOUBLE_EQ(flown.back()[0].get<double>(), states - 1.0);
  // From now on a point per 0.2 s (twice the spacing): 5 more states give one.
  for (int k = states; k < states + 6; ++k) model.take(state("lynx-1", k * kStep, k));
  EXPECT_EQ(model.flown_points(), kMaxPoints / 2 + 2);
}

TEST(ViewModel, AnotherVehiclesSamplesAreLeftOut) {
  ViewModel model("");
  model.take(state("lynx-1", 0, 1.0));
  model.take(state("lynx-2", kStep * 3, 2.0));
  model.take(plan("lynx-2", 10));
  const auto events = model.updates();
  EXPECT_TRUE(events_named(events, "plan").empty());
  const auto s = events_named(events, "state");
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].at("vehicle_id"), "lynx-1");
  EXPECT_EQ(model.flown_points(), 1u);
}

TEST(ViewModel, TrackingSeriesAndHealthReachThePage) {
  ViewModel model("lynx-1");
  model.take(plan("lynx-1", 5));
  for (int k = 0; k < 9; ++k) {
    helix::TrackingStatus t;
    t.vehicle_id("lynx-1");
    t.stamp(stamp_ns(k * kStep));
    t.control_mode(helix::CONTROL_MODE_TRACKING);
    t.primitive_index(1);
    t.load_factor(1.0 + 0.1 * k);
    t.load_factor_goal(1.2);
    t.r_ned_error().x(3.0);
    t.r_ned_error().y(4.0);
    t.r_body_error().y(-0.5);
    model.take(t);
  }
  helix::Health h;
  h.service("helix-sim/lynx-1");
  h.state(helix::HEALTH_STATE_DEGRADED);
  h.last_error("no command for 0.2 s");
  model.take(h);
  const auto events = model.updates();
  const auto k = events_named(events, "tracking");
  ASSERT_EQ(k.size(), 1u);
  EXPECT_EQ(k[0].at("mode"), "TRACKING");
  EXPECT_EQ(k[0].at("primitive"), "maneuver 41");
  const auto& series = k[0].at("series");
  ASSERT_EQ(series.at("t").size(), 3u);  // statuses 0, 3, 6
  EXPECT_DOUBLE_EQ(series.at("load_factor")[2].get<double>(), 1.6);
  EXPECT_DOUBLE_EQ(series.at("load_factor_goal")[2].get<double>(), 1.2);
  EXPECT_DOUBLE_EQ(series.at("position_error")[0].get<double>(), 5.0);
  EXPECT_DOUBLE_EQ(series.at("r_body_error")[1][1].get<double>(), -0.5);
  const auto health = events_named(events, "health");
  ASSERT_EQ(health.size(), 1u);
  EXPECT_EQ(health[0].at("service"), "helix-sim/lynx-1");
  EXPECT_EQ(health[0].at("state"), "DEGRADED");
  EXPECT_EQ(health[0].at("last_error"), "no command for 0.2 s");

  // A page that connects now gets everything at once.
  const auto snapshot = model.snapshot();
  EXPECT_EQ(events_named(snapshot, "plan").size(), 1u);
  EXPECT_EQ(events_named(snapshot, "health").size(), 1u);
  const auto whole = events_named(snapshot, "tracking");
  ASSERT_EQ(whole.size(), 1u);
  EXPECT_TRUE(whole[0].at("series_reset").get<bool>());
  EXPECT_EQ(whole[0].at("series").at("t").size(), 3u);
}

}  // namespace
}  // namespace helix::view
