#include "estimate_convert.hpp"

#include <algorithm>
#include <cstring>

#include "common_convert.hpp"
#include "sim_convert.hpp"

namespace helix::convert {

namespace {

namespace est = helix::estimator;

template <class Sample>
est::SampleHeader header_of(const Sample& s) {
  est::SampleHeader h;
  const char* id = s.vehicle_id().c_str();
  const std::size_t n = std::min(std::strlen(id), h.vehicle_id.size() - 1);
  std::memcpy(h.vehicle_id.data(), id, n);  // the rest stays NUL
  h.schema_version = s.schema_version();
  h.stamp = from_idl_time(s.stamp());
  h.sim_step = s.sim_step();
  h.sequence_number = s.sequence_number();
  return h;
}

est::GnssFix fix_of(helix::GnssFixType t) {
  switch (t) {
    case helix::GNSS_FIX_TYPE_NONE:
      return est::GnssFix::kNone;
    case helix::GNSS_FIX_TYPE_2D:
      return est::GnssFix::k2d;
    case helix::GNSS_FIX_TYPE_3D:
      return est::GnssFix::k3d;
    case helix::GNSS_FIX_TYPE_DGNSS:
      return est::GnssFix::kDgnss;
    case helix::GNSS_FIX_TYPE_RTK_FLOAT:
      return est::GnssFix::kRtkFloat;
    case helix::GNSS_FIX_TYPE_RTK_FIXED:
      return est::GnssFix::kRtkFixed;
  }
  return est::GnssFix::kNone;
}

}  // namespace

est::ImuSample to_estimator(const helix::ImuSample& s) {
  est::ImuSample out;
  out.header = header_of(s);
  out.specific_force_body = from_idl(s.specific_force_body());
  out.omega_body = from_idl(s.omega_body());
  return out;
}

est::GnssSample to_estimator(const helix::GnssSample& s) {
  est::GnssSample out;
  out.header = header_of(s);
  out.fix = fix_of(s.fix_type());
  out.r_ned = from_idl(s.r_ned());
  out.v_ned = from_idl(s.v_ned());
  out.r_ned_sigma = from_idl(s.r_ned_sigma());
  out.v_ned_sigma = from_idl(s.v_ned_sigma());
  return out;
}

est::HeadingSample to_estimator(const helix::HeadingSample& s) {
  est::HeadingSample out;
  out.header = header_of(s);
  out.heading_valid = s.heading_valid();
  out.heading = s.heading();
  out.heading_sigma = s.heading_sigma();
  return out;
}

est::AirDataSample to_estimator(const helix::AirDataSample& s) {
  est::AirDataSample out;
  out.header = header_of(s);
  out.airspeed_valid = s.airspeed_valid();
  out.airspeed = s.airspeed();
  out.baro_altitude = s.baro_altitude();
  return out;
}

helix::EstimatorStatus to_idl(est::Status status) {
  switch (status) {
    case est::Status::kInitialising:
      return helix::ESTIMATOR_STATUS_INITIALIZING;
    case est::Status::kOk:
      return helix::ESTIMATOR_STATUS_VALID;
    case est::Status::kDegraded:
      return helix::ESTIMATOR_STATUS_DEGRADED;
    case est::Status::kFailed:
      return helix::ESTIMATOR_STATUS_INVALID;
  }
  return helix::ESTIMATOR_STATUS_INVALID;
}

void to_idl(const est::Estimator& e, const std::string& vehicle_id, std::uint64_t sim_step,
            std::uint64_t sequence, helix::StateEstimate& out) {
  const est::Estimate& x = e.estimate();
  out.schema_version(helix::SCHEMA_VERSION);
  out.vehicle_id(vehicle_id);
  out.stamp(to_idl_time(x.time));
  out.sim_step(sim_step);
  out.sequence_number(sequence);
  out.status(to_idl(e.status().status));
  out.r_ned(to_idl(x.state.r_ned));
  out.v_ned(to_idl(x.state.v_ned));
  out.v_body(to_idl(x.v_body));
  out.omega_body(to_idl(x.omega_body));
  out.attitude(to_idl(x.attitude_euler));
  est::Quaternion q = x.state.attitude;
  if (q.w() < 0.0) {
    q.coeffs() = -q.coeffs();  // the contract's w >= 0
  }
  helix::Quaternion quaternion;
  quaternion.w(q.w());
  quaternion.x(q.x());
  quaternion.y(q.y());
  quaternion.z(q.z());
  out.attitude_quaternion(quaternion);
  out.specific_force_body(to_idl(x.specific_force_body));
  out.load_factor(x.load_factor);
  out.gyro_bias_body(to_idl(x.state.gyro_bias_body));
  out.accel_bias_body(to_idl(x.state.accel_bias_body));
  out.wind_ned(to_idl(est::Vec3(x.state.wind_ne.x(), x.state.wind_ne.y(), 0.0)));
  out.baro_altitude_bias(x.state.baro_bias);
  out.heading_bias(x.state.heading_bias);
  out.gnss_position_bias_ned(to_idl(x.state.gnss_bias_ned));
  constexpr int n = est::kStates;
  out.n(n);
  out.covariance_labels().resize(n);
  for (int i = 0; i < n; ++i) {
    out.covariance_labels()[static_cast<std::size_t>(i)] =
        est::kCovarianceLabels[static_cast<std::size_t>(i)];
  }
  const est::Covariance p = est::euler_covariance(e.covariance(), x.state.attitude);
  out.covariance().resize(static_cast<std::size_t>(n) * n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      out.covariance()[static_cast<std::size_t>(i) * n + j] = p(i, j);
    }
  }
}

}  // namespace helix::convert
