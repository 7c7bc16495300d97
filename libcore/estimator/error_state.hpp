// The states of the error-state (multiplicative) extended Kalman filter: the nominal state
// (attitude as a unit quaternion) and the 22-component error state it is corrected by, with the
// attitude error a rotation vector in NED axes: alpha_true = exp([dtheta]x) alpha
// (docs/estimator.md).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

#include "kinematics/angle.hpp"
#include "kinematics/rotation.hpp"
#include "kinematics/types.hpp"

namespace helix::estimator {

using Vec3 = kinematics::Vec3<double>;
using Mat3 = kinematics::Mat3<double>;
using Vec2 = Eigen::Vector2d;
using Quaternion = Eigen::Quaterniond;

inline constexpr int kStates = 22;
using StateVector = Eigen::Matrix<double, kStates, 1>;
using Covariance = Eigen::Matrix<double, kStates, kStates>;
using Row = Eigen::Matrix<double, 1, kStates>;

// Offsets of the blocks in the error state.
inline constexpr int kPosition = 0;      // dr_ned, m
inline constexpr int kVelocity = 3;      // dv_ned, m/s
inline constexpr int kAttitude = 6;      // dtheta (NED axes), rad
inline constexpr int kGyroBias = 9;      // d gyro bias, body, rad/s
inline constexpr int kAccelBias = 12;    // d accelerometer bias, body, m/s^2
inline constexpr int kWind = 15;         // d wind north, east, m/s
inline constexpr int kBaroBias = 17;     // d barometric altitude bias, m
inline constexpr int kHeadingBias = 18;  // d heading bias, rad
inline constexpr int kGnssBias = 19;     // d GNSS position error (random walk), NED, m

struct Block {
  const char* name;
  int offset;
  int size;
};
inline constexpr std::array<Block, 9> kBlocks{{{"position", kPosition, 3},
                                               {"velocity", kVelocity, 3},
                                               {"attitude", kAttitude, 3},
                                               {"gyro_bias", kGyroBias, 3},
                                               {"accel_bias", kAccelBias, 3},
                                               {"wind", kWind, 2},
                                               {"baro_bias", kBaroBias, 1},
                                               {"heading_bias", kHeadingBias, 1},
                                               {"gnss_bias", kGnssBias, 3}}};

// Labels of the published covariance (idl/vehicle.idl StateEstimate: "<field>.<component>"),
// whose attitude rows are Euler 3-2-1 angles (euler_covariance()).
inline constexpr std::array<const char*, kStates> kCovarianceLabels{"r_ned.x",
                                                                    "r_ned.y",
                                                                    "r_ned.z",
                                                                    "v_ned.x",
                                                                    "v_ned.y",
                                                                    "v_ned.z",
                                                                    "attitude.phi",
                                                                    "attitude.theta",
                                                                    "attitude.psi",
                                                                    "gyro_bias_body.x",
                                                                    "gyro_bias_body.y",
                                                                    "gyro_bias_body.z",
                                                                    "accel_bias_body.x",
                                                                    "accel_bias_body.y",
                                                                    "accel_bias_body.z",
                                                                    "wind_ned.x",
                                                                    "wind_ned.y",
                                                                    "baro_altitude_bias",
                                                                    "heading_bias",
                                                                    "gnss_position_bias_ned.x",
                                                                    "gnss_position_bias_ned.y",
                                                                    "gnss_position_bias_ned.z"};

struct NominalState {
  Vec3 r_ned = Vec3::Zero();
  Vec3 v_ned = Vec3::Zero();
  Quaternion attitude = Quaternion::Identity();  // alpha = R_{E<-B}, Hamilton, a_E = q a_B q*
  Vec3 gyro_bias_body = Vec3::Zero();
  Vec3 accel_bias_body = Vec3::Zero();
  Vec2 wind_ne = Vec2::Zero();        // horizontal wind (air velocity w.r.t. ground), NED
  double baro_bias = 0.0;             // baro altitude - true altitude, m
  double heading_bias = 0.0;          // measured - true heading, rad
  Vec3 gnss_bias_ned = Vec3::Zero();  // GNSS position - true antenna position, m

  Mat3 alpha() const { return attitude.toRotationMatrix(); }
};

// Unit quaternion of the rotation vector phi: exp(phi/2) (series near 0, smooth).
inline Quaternion quaternion_from_rotation_vector(const Vec3& phi) {
  const double half_sq = 0.25 * phi.squaredNorm();
  const double c = std::cos(std::sqrt(half_sq));
  const Vec3 v = 0.5 * kinematics::sin_phi_over_phi(half_sq) * phi;  // sin(|phi|/2) phi / |phi|
  return Quaternion(c, v.x(), v.y(), v.z());
}

// The rotation vector of a unit quaternion (|angle| <= pi).
inline Vec3 rotation_vector_from_quaternion(Quaternion q) {
  if (q.w() < 0.0) {
    q.coeffs() = -q.coeffs();
  }
  const Vec3 v = q.vec();
  const double s = v.norm();
  if (s < 1e-9) {
    return 2.0 * v / q.w();  // atan2(s, w) / s = 1/w + O(s^2)
  }
  return 2.0 * std::atan2(s, q.w()) / s * v;
}

// x (+) dx: the nominal state corrected by an error-state estimate.
inline void inject(NominalState& x, const StateVector& dx) {
  x.r_ned += dx.segment<3>(kPosition);
  x.v_ned += dx.segment<3>(kVelocity);
  x.attitude =
      (quaternion_from_rotation_vector(dx.segment<3>(kAttitude)) * x.attitude).normalized();
  x.gyro_bias_body += dx.segment<3>(kGyroBias);
  x.accel_bias_body += dx.segment<3>(kAccelBias);
  x.wind_ne += dx.segment<2>(kWind);
  x.baro_bias += dx(kBaroBias);
  x.heading_bias += dx(kHeadingBias);
  x.gnss_bias_ned += dx.segment<3>(kGnssBias);
}

// truth (-) estimate: the error state that takes `estimate` to `truth` (for NEES).
inline StateVector difference(const NominalState& truth, const NominalState& estimate) {
  StateVector dx;
  dx.segment<3>(kPosition) = truth.r_ned - estimate.r_ned;
  dx.segment<3>(kVelocity) = truth.v_ned - estimate.v_ned;
  dx.segment<3>(kAttitude) =
      rotation_vector_from_quaternion(truth.attitude * estimate.attitude.conjugate());
  dx.segment<3>(kGyroBias) = truth.gyro_bias_body - estimate.gyro_bias_body;
  dx.segment<3>(kAccelBias) = truth.accel_bias_body - estimate.accel_bias_body;
  dx.segment<2>(kWind) = truth.wind_ne - estimate.wind_ne;
  dx(kBaroBias) = truth.baro_bias - estimate.baro_bias;
  dx(kHeadingBias) = kinematics::wrap_angle(truth.heading_bias - estimate.heading_bias);
  dx.segment<3>(kGnssBias) = truth.gnss_bias_ned - estimate.gnss_bias_ned;
  return dx;
}

}  // namespace helix::estimator
