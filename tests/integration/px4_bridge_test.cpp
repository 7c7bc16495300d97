// The contract test of helix-px4-bridge, the test playing PX4 (none is installable here): a
// participant with PX4's topic names (rt/[NS/]fmu/out|in/<topic>), PX4's DDS type names given as
// strings here (not taken from the generated code) and the QoS of PX4 v1.15's uXRCE-DDS agent,
// written for the test (tests/integration/data/px4-agent-qos.xml, not helix's profiles): its
// writers BEST_EFFORT, TRANSIENT_LOCAL, KEEP_LAST 1, its readers BEST_EFFORT, VOLATILE,
// KEEP_LAST 2 (16 for vehicle_command). A ground station
// publishes a straight plan (north at 10 m/s) on helix's contract. Checked against hand-computed
// cases: the odometry as helix's estimate (a 90 degree heading, body velocity), the setpoint at
// the closest point of the plan, the setpoint and proof-of-life rates, nothing before the user's
// request (made with `helix control`, as for helix-controller) or in shadow mode, vehicle_command
// only when configured, and the stream stopped at the plan's end and on lost odometry (domains
// 215-218).
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "controlPubSubTypes.h"
#include "executables.hpp"
#include "helix_dds/cli_options.hpp"
#include "helix_dds/endpoints.hpp"
#include "planningPubSubTypes.h"
#include "process.hpp"
#include "px4_msgsPubSubTypes.h"
#include "vehiclePubSubTypes.h"

using namespace std::chrono_literals;
using namespace helix::test::executables;
using helix::test::Process;
namespace msgs = px4_msgs::msg::dds_;

namespace {

constexpr double kPi = 3.14159265358979323846;

std::int64_t utc_us() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

template <class T>
struct Received {
  std::int64_t at_us;  // UTC when this test took it
  T sample;
};

// PX4 as its uXRCE-DDS agent shows it on DDS: odometry at 100 Hz of a vehicle the test places,
// vehicle_status at 2 Hz, and what PX4 would receive. Its QoS is tests/integration/data/
// px4-agent-qos.xml; each topic is first made with PX4's type name given here as a string, so
// the bridge's generated type, whose name must equal it, is refused otherwise (Participant).
class FakePx4 {
 public:
  FakePx4(int domain, const std::string& ns)
      : prefix_("rt/" + (ns.empty() ? "" : ns + "/")),
        participant_(options(domain)),
        odometry_writer_(
            participant_,
            make<msgs::VehicleOdometry_PubSubType>("out/vehicle_odometry", "VehicleOdometry_"),
            std::string("px4.agent.out.writer")),
        status_writer_(participant_,
                       make<msgs::VehicleStatus_PubSubType>("out/vehicle_status", "VehicleStatus_"),
                       std::string("px4.agent.out.writer")),
        setpoint_reader_(participant_,
                         make<msgs::TrajectorySetpoint_PubSubType>("in/trajectory_setpoint",
                                                                   "TrajectorySetpoint_"),
                         std::string("px4.agent.in.reader")),
        mode_reader_(participant_,
                     make<msgs::OffboardControlMode_PubSubType>("in/offboard_control_mode",
                                                                "OffboardControlMode_"),
                     std::string("px4.agent.in.reader")),
        command_reader_(
            participant_,
            make<msgs::VehicleCommand_PubSubType>("in/vehicle_command", "VehicleCommand_"),
            std::string("px4.agent.command.reader")) {
    thread_ = std::thread([this] { loop(); });
  }
  ~FakePx4() {
    stop_ = true;
    thread_.join();
  }

  // The vehicle's NED position, velocity and attitude quaternion (w, x, y, z) from now on.
  void place(std::array<float, 3> r_ned, std::array<float, 3> v_ned,
             std::array<float, 4> q = {1, 0, 0, 0}, std::array<float, 3> omega = {0, 0, 0}) {
    std::lock_guard<std::mutex> lock(mutex_);
    r_ned_ = r_ned;
    v_ned_ = v_ned;
    q_ = q;
    omega_ = omega;
  }
  void silence(bool silent) { silent_ = silent; }
  // PX4's commander publishes vehicle_status on change and at least at 2 Hz: so does this.
  void set_status(std::uint8_t nav_state, std::uint8_t arming_state) {
    nav_state_ = nav_state;
    arming_state_ = arming_state;
  }

  std::vector<Received<msgs::TrajectorySetpoint_>> setpoints() { return copy(setpoints_); }
  std::vector<Received<msgs::OffboardControlMode_>> modes() { return copy(modes_); }
  std::vector<Received<msgs::VehicleCommand_>> commands() { return copy(commands_); }
  std::size_t received() {
    std::lock_guard<std::mutex> lock(mutex_);
    return setpoints_.size() + modes_.size() + commands_.size();
  }

 private:
  static helix::dds::ParticipantOptions options(int domain) {
    helix::dds::ParticipantOptions o;
    o.domain_id = domain;
    o.qos_file = kSource + "/tests/integration/data/px4-agent-qos.xml";
    o.profile = "px4.agent";
    o.name = "px4_micro_xrce_dds";
    return o;
  }
  // Registers PX4's type name for the topic rt/[NS/]fmu/<name>; returns the topic's name.
  template <class PubSub>
  std::string make(const std::string& name, const std::string& type) {
    auto* pubsub = new PubSub();
    pubsub->setName(("px4_msgs::msg::dds_::" + type).c_str());
    participant_.topic_for(prefix_ + "fmu/" + name, eprosima::fastdds::dds::TypeSupport(pubsub));
    return prefix_ + "fmu/" + name;
  }
  template <class T>
  std::vector<T> copy(const std::vector<T>& v) {
    std::lock_guard<std::mutex> lock(mutex_);
    return v;
  }
  template <class Reader, class T>
  void drain(Reader& reader, std::vector<Received<T>>& into) {
    T sample;
    while (reader.take(sample)) into.push_back({utc_us(), sample});
  }
  void loop() {
    auto next = std::chrono::steady_clock::now();
    while (!stop_) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        drain(setpoint_reader_, setpoints_);
        drain(mode_reader_, modes_);
        drain(command_reader_, commands_);
      }
      if (std::chrono::steady_clock::now() >= next) {
        next += 10ms;
        if (!silent_) publish_odometry();
        if (++ticks_ % 50 == 0 && nav_state_ != 255) publish_status();
      }
      std::this_thread::sleep_for(1ms);
    }
  }
  void publish_status() {
    msgs::VehicleStatus_ s;
    s.timestamp(static_cast<std::uint64_t>(utc_us()));
    s.nav_state(nav_state_);
    s.arming_state(arming_state_);
    status_writer_.write(s);
  }
  void publish_odometry() {
    msgs::VehicleOdometry_ o;
    const auto now = static_cast<std::uint64_t>(utc_us());
    o.timestamp(now);
    o.timestamp_sample(now);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      o.position(r_ned_);
      o.velocity(v_ned_);
      o.q(q_);
      o.angular_velocity(omega_);
    }
    o.pose_frame(1);      // NED
    o.velocity_frame(1);  // NED
    o.position_variance({0.01F, 0.01F, 0.04F});
    o.velocity_variance({0.0025F, 0.0025F, 0.01F});
    odometry_writer_.write(o);
  }

  std::string prefix_;
  helix::dds::Participant participant_;
  helix::dds::Writer<msgs::VehicleOdometry_PubSubType> odometry_writer_;
  helix::dds::Writer<msgs::VehicleStatus_PubSubType> status_writer_;
  helix::dds::Reader<msgs::TrajectorySetpoint_PubSubType> setpoint_reader_;
  helix::dds::Reader<msgs::OffboardControlMode_PubSubType> mode_reader_;
  helix::dds::Reader<msgs::VehicleCommand_PubSubType> command_reader_;
  std::mutex mutex_;
  std::array<float, 3> r_ned_{0, 0, -50}, v_ned_{0, 0, 0}, omega_{0, 0, 0};
  std::array<float, 4> q_{1, 0, 0, 0};
  std::vector<Received<msgs::TrajectorySetpoint_>> setpoints_;
  std::vector<Received<msgs::OffboardControlMode_>> modes_;
  std::vector<Received<msgs::VehicleCommand_>> commands_;
  std::atomic<bool> stop_{false}, silent_{false};
  std::atomic<std::uint8_t> nav_state_{255}, arming_state_{1};  // 255: no status published
  int ticks_ = 0;
  std::thread thread_;
};

// The ground station: a plan north at 10 m/s, 50 m up, 0.02 s samples from (0, 0) to (200, 0),
// and the user's requests.
class Ground {
 public:
  explicit Ground(int domain)
      : participant_(make(domain)),
        plan_writer_(participant_, helix::TOPIC_PLANNED_TRAJECTORY),
        request_writer_(participant_, helix::TOPIC_CONTROL_MODE_REQUEST),
        estimate_reader_(participant_, helix::TOPIC_STATE_ESTIMATE) {}

  void publish_plan(std::uint32_t request_id) {
    helix::PlannedTrajectory plan;
    plan.schema_version(helix::SCHEMA_VERSION);
    plan.vehicle_id("lynx-1");
    plan.requester("px4-test");
    plan.request_id(request_id);
    plan.sample_period(0.02);
    plan.total_duration(20.0);
    for (int k = 0; k <= 1000; ++k) {
      helix::GoalSample g;
      g.t(k * 0.02);
      helix::Vec3 r, v;
      r.x(0.2 * k);
      r.z(-50.0);
      v.x(10.0);
      g.r_ned(r);
      g.v_ned(v);
      g.v_body(v);
      g.load_factor(1.0);
      plan.samples().push_back(g);
    }
    plan_writer_.write(plan);
  }
  void request(std::uint32_t id, helix::ControlMode mode) {
    helix::ControlModeRequest r;
    r.schema_version(helix::SCHEMA_VERSION);
    r.vehicle_id("lynx-1");
    r.requester("px4-test");
    r.request_id(id);
    r.control_mode(mode);
    r.trajectory_request_id(helix::NO_ID);
    request_writer_.write(r);
  }
  bool estimate(helix::StateEstimate& e) { return estimate_reader_.take(e, 2000ms); }
  // The bridge holds PX4's odometry (it publishes it as the estimate): a request is not refused.
  bool bridge_has_odometry() {
    helix::StateEstimate e;
    for (int i = 0; i < 10; ++i) {
      if (estimate(e)) return true;
    }
    return false;
  }
  bool plan_matched() { return plan_writer_.wait_for_matched(1, 10s); }
  bool request_matched() { return request_writer_.wait_for_matched(1, 10s); }

 private:
  static helix::dds::ParticipantOptions make(int domain) {
    helix::dds::DdsCliOptions o;
    o.domain = domain;
    o.qos_file = kSource + "/deploy/qos/helix-qos.xml";
    return helix::dds::participant_options(o, "px4-test/ground");
  }
  helix::dds::Participant participant_;
  helix::dds::Writer<helix::PlannedTrajectoryPubSubType> plan_writer_;
  helix::dds::Writer<helix::ControlModeRequestPubSubType> request_writer_;
  helix::dds::Reader<helix::StateEstimatePubSubType> estimate_reader_;
};

// Rate [Hz] of the samples received in [from_us, to_us).
template <class T>
double rate(const std::vector<Received<T>>& v, std::int64_t from_us, std::int64_t to_us) {
  int n = 0;
  for (const auto& r : v) n += r.at_us >= from_us && r.at_us < to_us;
  return n / ((to_us - from_us) * 1e-6);
}

struct BridgeRun {
  std::map<std::string, std::string> env;
  std::unique_ptr<FakePx4> px4;
  std::unique_ptr<Ground> ground;
  std::unique_ptr<Process> bridge;
};

BridgeRun start(int domain, std::vector<std::string> options, const std::string& ns = "") {
  BridgeRun run;
  run.env = helix::test::isolated_dds_env(domain);
  helix::test::adopt_env(run.env);
  run.px4 = std::make_unique<FakePx4>(domain, ns);
  run.ground = std::make_unique<Ground>(domain);
  options.insert(options.begin(), kPx4Bridge);
  run.bridge = std::make_unique<Process>(options, run.env);
  return run;
}

TEST(Px4Bridge, PX4sOdometryBecomesHelixsEstimateInItsNamespace) {
  BridgeRun run = start(215, {"--px4-namespace", "px4_1"}, "px4_1");
  // Heading east (90 degrees about NED z), flying east at 5 m/s: 5 m/s forward in the body.
  const float c = static_cast<float>(std::cos(kPi / 4)), s = static_cast<float>(std::sin(kPi / 4));
  run.px4->place({10, 20, -30}, {0, 5, 0}, {c, 0, 0, s}, {0.1F, 0.2F, 0.3F});
  helix::StateEstimate e;
  const auto deadline = std::chrono::steady_clock::now() + 20s;
  bool got = false;
  while (!got && std::chrono::steady_clock::now() < deadline) {
    got = run.ground->estimate(e) && std::abs(e.r_ned().y() - 20.0) < 1e-6;
  }
  ASSERT_TRUE(got) << run.bridge->output();
  EXPECT_EQ(e.status(), helix::ESTIMATOR_STATUS_VALID);
  EXPECT_NEAR(e.r_ned().x(), 10.0, 1e-6);
  EXPECT_NEAR(e.r_ned().z(), -30.0, 1e-6);
  EXPECT_NEAR(e.attitude().psi(), kPi / 2, 1e-6);
  EXPECT_NEAR(e.attitude().theta(), 0.0, 1e-6);
  EXPECT_NEAR(e.v_body().x(), 5.0, 1e-5);
  EXPECT_NEAR(e.v_body().y(), 0.0, 1e-5);
  EXPECT_NEAR(e.omega_body().z(), 0.3, 1e-6);
  // Stamped with PX4's timestamp_sample (the agent host's UTC): within the last second here.
  const double age = utc_us() * 1e-6 - (e.stamp().sec() + e.stamp().nanosec() * 1e-9);
  EXPECT_GE(age, 0.0);
  EXPECT_LT(age, 1.0);
  ASSERT_EQ(e.n(), 6U);
  EXPECT_EQ(e.covariance_labels()[2].to_string(), "r_ned.z");
  EXPECT_NEAR(e.covariance()[2 * 7], 0.04, 1e-7);
  EXPECT_NEAR(e.covariance()[5 * 7], 0.01, 1e-7);
  // PX4 silent while nothing is flown: the health says so before anyone asks.
  run.px4->silence(true);
  EXPECT_TRUE(run.bridge->wait_for_output("health 2: no odometry from PX4 for", 5s))
      << run.bridge->output();
}

TEST(Px4Bridge, SetpointsFollowThePlanOnlyAfterTheRequestAndStopAtItsEnd) {
  BridgeRun run = start(216, {});
  // 3 m right of the plan, a quarter of the way from sample 250 (50 m) to 251 (50.2 m).
  run.px4->place({50.05F, 3, -50}, {10, 0, 0});
  run.px4->set_status(2, 2);  // POSCTL, armed
  ASSERT_TRUE(run.ground->plan_matched());
  run.ground->publish_plan(7);
  ASSERT_TRUE(run.bridge->wait_for_output("plan 7: 1001 samples", 20s)) << run.bridge->output();
  std::this_thread::sleep_for(1500ms);
  EXPECT_EQ(run.px4->received(), 0U) << "sent before the user asked";

  // The user asks with helix's CLI, as for helix-controller.
  ASSERT_TRUE(run.ground->bridge_has_odometry()) << run.bridge->output();
  Process track({kHelix, "control", "track", "--vehicle-id", "lynx-1"}, run.env);
  ASSERT_EQ(track.wait(20s), 0) << track.output() << run.bridge->output();
  EXPECT_NE(track.output().find("mode TRACKING"), std::string::npos) << track.output();
  ASSERT_TRUE(run.bridge->wait_for_output("bridge STREAMING", 10s)) << run.bridge->output();
  const std::int64_t from = utc_us() + 200000;
  std::this_thread::sleep_for(2200ms);
  const std::int64_t to = utc_us();
  const auto setpoints = run.px4->setpoints();
  const auto modes = run.px4->modes();
  const double setpoint_hz = rate(setpoints, from, to), mode_hz = rate(modes, from, to);
  std::printf("setpoints %.1f Hz, proof of life %.1f Hz over %.1f s\n", setpoint_hz, mode_hz,
              (to - from) * 1e-6);
  EXPECT_NEAR(setpoint_hz, 50.0, 5.0);
  EXPECT_GE(mode_hz, 2.0);
  EXPECT_NEAR(mode_hz, 10.0, 1.5);
  ASSERT_FALSE(setpoints.empty());
  const msgs::TrajectorySetpoint_& sp = setpoints.back().sample;
  EXPECT_NEAR(sp.position()[0], 50.05, 1e-4);
  EXPECT_NEAR(sp.position()[1], 0.0, 1e-6);
  EXPECT_NEAR(sp.position()[2], -50.0, 1e-6);
  EXPECT_NEAR(sp.velocity()[0], 10.0, 1e-5);
  EXPECT_NEAR(sp.acceleration()[0], 0.0, 1e-4);
  EXPECT_NEAR(sp.yaw(), 0.0, 1e-6);
  EXPECT_TRUE(std::isnan(sp.jerk()[0]));
  // Stamped in UTC microseconds (what PX4 converts back with UXRCE_DDS_SYNCT=1), just now.
  const double lag = (setpoints.back().at_us - static_cast<std::int64_t>(sp.timestamp())) * 1e-6;
  EXPECT_GE(lag, -0.001);
  EXPECT_LT(lag, 0.1);
  const msgs::OffboardControlMode_& m = modes.back().sample;
  EXPECT_TRUE(m.position() && m.velocity() && m.acceleration());
  EXPECT_FALSE(m.attitude() || m.body_rate() || m.thrust_and_torque() || m.direct_actuator());
  EXPECT_TRUE(run.px4->commands().empty()) << "vehicle_command without --switch-to-offboard";
  EXPECT_TRUE(run.bridge->wait_for_output("not OFFBOARD", 5s)) << run.bridge->output();

  // Past the plan's end: the proof of life stops, and stays stopped.
  const std::int64_t moved = utc_us();
  run.px4->place({201, 0, -50}, {10, 0, 0});
  ASSERT_TRUE(run.bridge->wait_for_output("bridge PLAN_ENDED", 5s)) << run.bridge->output();
  std::this_thread::sleep_for(1000ms);
  const auto after = run.px4->modes();
  const double stop_s = (after.back().at_us - moved) * 1e-6;
  std::printf("plan end: last proof of life at %+.3f s from the vehicle passing the end\n", stop_s);
  EXPECT_LT(stop_s, 0.2);
  EXPECT_TRUE(run.bridge->wait_for_output("COM_OF_LOSS_T", 5s)) << run.bridge->output();
}

TEST(Px4Bridge, LostOdometryStopsTheProofOfLifeAndASwitchIsAskedOnlyWhenConfigured) {
  BridgeRun run = start(217, {"--switch-to-offboard"});
  run.px4->place({20, 0, -50}, {10, 0, 0});
  ASSERT_TRUE(run.ground->plan_matched());
  run.ground->publish_plan(3);
  ASSERT_TRUE(run.bridge->wait_for_output("plan 3: 1001 samples", 20s)) << run.bridge->output();
  ASSERT_TRUE(run.ground->request_matched());
  ASSERT_TRUE(run.ground->bridge_has_odometry()) << run.bridge->output();
  run.ground->request(1, helix::CONTROL_MODE_TRACKING);
  ASSERT_TRUE(run.bridge->wait_for_output("asked PX4 for command 400", 10s))
      << run.bridge->output();
  std::this_thread::sleep_for(200ms);
  const auto commands = run.px4->commands();
  ASSERT_EQ(commands.size(), 2U);
  EXPECT_EQ(commands[0].sample.command(), 176U);  // DO_SET_MODE
  EXPECT_EQ(commands[0].sample.param1(), 1.0F);   // custom mode
  EXPECT_EQ(commands[0].sample.param2(), 6.0F);   // PX4_CUSTOM_MAIN_MODE_OFFBOARD
  EXPECT_EQ(commands[1].sample.command(), 400U);  // COMPONENT_ARM_DISARM
  EXPECT_EQ(commands[1].sample.param1(), 1.0F);   // arm
  EXPECT_EQ(commands[1].sample.target_system(), 1);
  EXPECT_TRUE(commands[1].sample.from_external());
  // PX4 accepts offboard only with setpoints already streaming: the first came >= 1 s before.
  const auto setpoints = run.px4->setpoints();
  ASSERT_FALSE(setpoints.empty());
  EXPECT_GT((commands[0].at_us - setpoints.front().at_us) * 1e-6, 0.9);

  run.px4->set_status(14, 2);  // OFFBOARD, armed
  const std::int64_t silent = utc_us();
  run.px4->silence(true);
  ASSERT_TRUE(run.bridge->wait_for_output("bridge ODOMETRY_LOST", 5s)) << run.bridge->output();
  std::this_thread::sleep_for(500ms);
  const double stop_s = (run.px4->modes().back().at_us - silent) * 1e-6;
  std::printf("odometry lost: last proof of life %.3f s after the last odometry\n", stop_s);
  EXPECT_LT(stop_s, 0.45);  // the 0.3 s timeout plus one 0.1 s proof-of-life period
  EXPECT_TRUE(run.bridge->wait_for_output("health 3: proof of life stopped", 5s))
      << run.bridge->output();
}

TEST(Px4Bridge, ShadowModeSendsNothingToPX4) {
  BridgeRun run = start(218, {"--shadow", "--switch-to-offboard"});
  run.px4->place({20, 0, -50}, {10, 0, 0});
  ASSERT_TRUE(run.ground->plan_matched());
  run.ground->publish_plan(4);
  ASSERT_TRUE(run.bridge->wait_for_output("plan 4: 1001 samples", 20s)) << run.bridge->output();
  ASSERT_TRUE(run.ground->request_matched());
  ASSERT_TRUE(run.ground->bridge_has_odometry()) << run.bridge->output();
  // PX4 holds by itself: a TRIM_HOLD is refused, with the reason, by the CLI too.
  Process hold({kHelix, "control", "hold", "--vehicle-id", "lynx-1"}, run.env);
  EXPECT_NE(hold.wait(20s), 0) << hold.output();
  EXPECT_NE(hold.output().find("PX4 flies its own loops"), std::string::npos) << hold.output();
  run.ground->request(1, helix::CONTROL_MODE_TRACKING);
  ASSERT_TRUE(run.bridge->wait_for_output("shadow setpoint r_ned (", 10s)) << run.bridge->output();
  std::this_thread::sleep_for(1500ms);
  EXPECT_EQ(run.px4->received(), 0U);
  EXPECT_EQ(run.bridge->output().find("asked PX4"), std::string::npos) << run.bridge->output();
}

}  // namespace
