// The channels Foxglove's 3-D panel draws without configuration, derived from helix's samples as
// the recorder takes them (schemas: idl/foxglove, Foxglove's own, names foxglove::Type):
//  - foxglove/tf, FrameTransforms per VehicleState: world -> ned (NED turned so that the display's
//    z is up: x east, y north, z up) and ned -> the vehicle id (r_ned and the attitude quaternion
//    alpha: the body frame, x forward, y right, z down);
//  - foxglove/planned_path, PosesInFrame in ned: per PlannedTrajectory, every goal sample's r* and
//    attitude;
//  - foxglove/flown_path, PosesInFrame in ned: the truth's pose every kFlownPathStride states,
//    published whole every kFlownPathPeriod of them; at most kFlownPathMaxPoses poses: when full,
//    every other pose is dropped and the stride and the period double, so a long flight's path
//    costs O(n log n) bytes in the file, not O(n^2).
// Timestamps are the receive times, the recording's log time, so Foxglove's playback time finds
// the transforms. With several vehicles the paths of each are published on the same channels
// (the panel shows the last one: record one vehicle with --vehicle-id).
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "recording_format.hpp"

namespace helix::record {

inline constexpr int kFlownPathStride = 10;   // states between poses of the flown path
inline constexpr int kFlownPathPeriod = 100;  // states between publications of it
inline constexpr std::size_t kFlownPathMaxPoses = 2000;

class FoxgloveChannels {
 public:
  // The derived channels, in the order their index is given to `emit`, with their schemas.
  static std::vector<RecordingTopic> topics();

  using Emit = std::function<void(std::size_t channel, const std::vector<std::uint8_t>& cdr)>;
  // One recorded sample (its topic's name, CDR bytes, receive time): calls `emit` for each
  // message it derives (none for other topics, or for bytes that do not decode).
  void take(std::string_view topic, std::span<const std::uint8_t> cdr, std::int64_t receive_ns,
            const Emit& emit);

 private:
  struct Pose {
    double r[3];
    double q[4];  // x, y, z, w
  };
  struct Flown {
    std::vector<Pose> poses;
    long long states = 0;  // seen
    long long stride = kFlownPathStride, period = kFlownPathPeriod;
  };
  std::map<std::string, Flown> flown_;  // per vehicle
};

}  // namespace helix::record
