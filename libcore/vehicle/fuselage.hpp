// Fuselage loads (eq 7): force and moment coefficient tables vs incidence and side-slip,
// wind axes -> body axes, moments transferred to the CG (Padfield 3.2.3, Lynx data format).
#pragma once

#include <cmath>

#include "kinematics/types.hpp"
#include "vehicle/scalar.hpp"
#include "vehicle/vehicle_params.hpp"

namespace helix::vehicle {

template <class T>
struct FuselageLoads {
  kinematics::Vec3<T> force_body;
  kinematics::Vec3<T> moment_body;  // about the CG
  T incidence{};                    // rad, atan2(w, u) at the aerodynamic centre
  T sideslip{};                     // rad, atan2(v, sqrt(u^2 + w^2))
};

inline constexpr double kMinAirspeedSq = 1e-8;  // (m/s)^2: below it the airframe loads vanish

template <class T>
FuselageLoads<T> fuselage_loads(const FuselageParams& p, const T& density,
                                const kinematics::Vec3<T>& v_body,
                                const kinematics::Vec3<T>& omega_body) {
  using std::atan2;
  using std::cos;
  using std::sin;
  FuselageLoads<T> out;
  out.force_body.setZero();
  out.moment_body.setZero();
  out.incidence = T(0.0);
  out.sideslip = T(0.0);
  const kinematics::Vec3<T> r_ac = p.aero_centre_body.template cast<T>();
  const kinematics::Vec3<T> v = v_body + omega_body.cross(r_ac);
  const T v2 = v.squaredNorm();
  if (value_of(v2) < kMinAirspeedSq) return out;  // loads are O(V^2): zero value and slope
  const T uw2 = v.x() * v.x() + v.z() * v.z();
  if (value_of(uw2) > 1e-12) out.incidence = atan2(v.z(), v.x());
  out.sideslip = atan2(v.y(), safe_sqrt(uw2, 1e-6));
  const T q = 0.5 * density * v2;
  const T drag = q * p.plan_area *
                 (p.cd_alpha.interpolate(out.incidence) + p.cd_beta.interpolate(out.sideslip));
  const T side = q * p.side_area * p.cy_beta.interpolate(out.sideslip);
  const T lift = q * p.plan_area * p.cl_alpha.interpolate(out.incidence);
  const T roll = q * (p.side_area * p.length) * p.croll_beta.interpolate(out.sideslip);
  const T pitch = q * (p.plan_area * p.length) * p.cm_alpha.interpolate(out.incidence);
  const T yaw = q * (p.side_area * p.length) * p.cn_beta.interpolate(out.sideslip);
  const T ca = cos(out.incidence);
  const T sa = sin(out.incidence);
  const T cb = cos(out.sideslip);
  const T sb = sin(out.sideslip);
  kinematics::Mat3<T> body_from_wind;
  body_from_wind << ca * cb, -ca * sb, -sa, sb, cb, T(0.0), sa * cb, -sa * sb, ca;
  const kinematics::Vec3<T> f_wind(-drag, side, -lift);
  const kinematics::Vec3<T> m_wind(roll, pitch, yaw);
  out.force_body = body_from_wind * f_wind;
  out.moment_body = body_from_wind * m_wind + r_ac.cross(out.force_body);
  return out;
}

}  // namespace helix::vehicle
