#include "foxglove_channels.hpp"

#include <cmath>

#include "foxglovePubSubTypes.h"
#include "helix_dds/cdr.hpp"
#include "idl_schema.hpp"
#include "planningPubSubTypes.h"
#include "vehiclePubSubTypes.h"

namespace helix::record {

namespace {

constexpr const char* kNed = "ned";

foxglove::Time time_of(std::int64_t ns) {
  foxglove::Time t;
  t.sec(static_cast<std::uint32_t>(ns / 1000000000));
  t.nsec(static_cast<std::uint32_t>(ns % 1000000000));
  return t;
}

foxglove::Vector3 vector(double x, double y, double z) {
  foxglove::Vector3 v;
  v.x(x);
  v.y(y);
  v.z(z);
  return v;
}

foxglove::Quaternion quaternion(double x, double y, double z, double w) {
  foxglove::Quaternion q;
  q.x(x);
  q.y(y);
  q.z(z);
  q.w(w);
  return q;
}

// alpha of Euler 3-2-1 angles as a quaternion (x, y, z, w): q = q_z(psi) q_y(theta) q_x(phi).
void euler_quaternion(const helix::Euler321& e, double q[4]) {
  const double cf = std::cos(0.5 * e.phi()), sf = std::sin(0.5 * e.phi());
  const double ct = std::cos(0.5 * e.theta()), st = std::sin(0.5 * e.theta());
  const double cp = std::cos(0.5 * e.psi()), sp = std::sin(0.5 * e.psi());
  q[0] = sf * ct * cp - cf * st * sp;
  q[1] = cf * st * cp + sf * ct * sp;
  q[2] = cf * ct * sp - sf * st * cp;
  q[3] = cf * ct * cp + sf * st * sp;
}

template <class PubSubType>
std::vector<std::uint8_t> bytes_of(const typename PubSubType::type& message) {
  std::vector<std::uint8_t> out;
  dds::encode<PubSubType>(message, out);
  return out;
}

}  // namespace

std::vector<RecordingTopic> FoxgloveChannels::topics() {
  return {
      {"foxglove/tf", "foxglove::FrameTransforms", 0, idl_schema("foxglove::FrameTransforms")},
      {"foxglove/planned_path", "foxglove::PosesInFrame", 0, idl_schema("foxglove::PosesInFrame")},
      {"foxglove/flown_path", "foxglove::PosesInFrame", 0, idl_schema("foxglove::PosesInFrame")}};
}

void FoxgloveChannels::take(std::string_view topic, std::span<const std::uint8_t> cdr,
                            std::int64_t receive_ns, const Emit& emit) {
  auto poses = [&](const std::vector<Pose>& from) {
    foxglove::PosesInFrame m;
    m.timestamp(time_of(receive_ns));
    m.frame_id(kNed);
    for (const Pose& p : from) {
      foxglove::Pose pose;
      pose.position(vector(p.r[0], p.r[1], p.r[2]));
      pose.orientation(quaternion(p.q[0], p.q[1], p.q[2], p.q[3]));
      m.poses().push_back(pose);
    }
    return bytes_of<foxglove::PosesInFramePubSubType>(m);
  };
  if (topic == "helix/vehicle_state") {
    helix::VehicleState s;
    if (!dds::decode<helix::VehicleStatePubSubType>(cdr, s)) return;
    foxglove::FrameTransforms tf;
    // NED to the display's east-north-up: a half turn about (north + east) / sqrt(2). In every
    // message, so a viewer that seeks into the recording has it.
    foxglove::FrameTransform world;
    world.timestamp(time_of(receive_ns));
    world.parent_frame_id("world");
    world.child_frame_id(kNed);
    world.translation(vector(0, 0, 0));
    world.rotation(quaternion(std::sqrt(0.5), std::sqrt(0.5), 0, 0));
    tf.transforms().push_back(world);
    const auto& a = s.attitude_quaternion();
    const Pose pose{{s.r_ned().x(), s.r_ned().y(), s.r_ned().z()}, {a.x(), a.y(), a.z(), a.w()}};
    foxglove::FrameTransform body;
    body.timestamp(time_of(receive_ns));
    body.parent_frame_id(kNed);
    body.child_frame_id(s.vehicle_id().to_string());
    body.translation(vector(pose.r[0], pose.r[1], pose.r[2]));
    body.rotation(quaternion(pose.q[0], pose.q[1], pose.q[2], pose.q[3]));
    tf.transforms().push_back(body);
    emit(0, bytes_of<foxglove::FrameTransformsPubSubType>(tf));
    Flown& flown = flown_[s.vehicle_id().to_string()];
    const long long n = flown.states++;
    if (n % flown.stride == 0) {
      if (flown.poses.size() == kFlownPathMaxPoses) {
        std::size_t kept = 0;
        for (std::size_t i = 0; i < flown.poses.size(); i += 2)
          flown.poses[kept++] = flown.poses[i];
        flown.poses.resize(kept);
        flown.stride *= 2;
        flown.period *= 2;
      }
      if (n % flown.stride == 0) flown.poses.push_back(pose);
    }
    if (n % flown.period == 0) emit(2, poses(flown.poses));
  } else if (topic == "helix/planned_trajectory") {
    helix::PlannedTrajectory plan;
    if (!dds::decode<helix::PlannedTrajectoryPubSubType>(cdr, plan)) return;
    std::vector<Pose> goal;
    goal.reserve(plan.samples().size());
    for (const helix::GoalSample& g : plan.samples()) {
      Pose p{{g.r_ned().x(), g.r_ned().y(), g.r_ned().z()}, {}};
      euler_quaternion(g.attitude(), p.q);
      goal.push_back(p);
    }
    emit(1, poses(goal));
  }
}

}  // namespace helix::record
