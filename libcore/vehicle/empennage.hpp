// Horizontal tailplane and vertical fin loads (eq 7): lift and drag curves with stall from
// tables, local incidence including the main-rotor downwash at the tailplane (Padfield 3.2.4).
#pragma once

#include <cmath>

#include "kinematics/types.hpp"
#include "vehicle/scalar.hpp"
#include "vehicle/vehicle_params.hpp"

namespace helix::vehicle {

template <class T>
struct SurfaceLoads {
  kinematics::Vec3<T> force_body;
  kinematics::Vec3<T> moment_body;  // about the CG
  T angle{};                        // rad, local incidence (tailplane) or side-slip (fin)
};

// Fraction of the tailplane inside the skewed main-rotor wake: the wake behind a hub at depth h
// above the surface is displaced aft by h mu_x / lambda (tan of the wake skew angle), and the
// surface at aft distance l is immersed while |l - h mu_x / lambda| < R (smoothed edges).
template <class T>
T wake_immersion(const MainRotorParams& rotor, const DownwashParams& dw,
                 const Eigen::Vector3d& surface_body, const T& mu_x, const T& lambda_total) {
  const double l = rotor.hub_body.x() - surface_body.x();
  const double h = surface_body.z() - rotor.hub_body.z();
  if (h <= 0.0 || value_of(lambda_total) <= 1e-6 || dw.transition <= 0.0) return T(0.0);
  const T d = h * mu_x / lambda_total;
  const double r = rotor.radius;
  return smoothstep((d - (l - r)) / dw.transition) * smoothstep(((l + r) - d) / dw.transition);
}

// A surface's loads with no air on it: no force, no moment, the angle its incidence.
template <class T>
SurfaceLoads<T> unloaded(const SurfaceParams& p) {
  SurfaceLoads<T> out;
  out.force_body.setZero();
  out.moment_body.setZero();
  out.angle = T(p.incidence);
  return out;
}

// Tailplane: lift in the x-z plane; downwash w_down [m/s] is the air moving down at the surface.
template <class T>
SurfaceLoads<T> tailplane_loads(const SurfaceParams& p, const T& density,
                                const kinematics::Vec3<T>& v_body,
                                const kinematics::Vec3<T>& omega_body, const T& w_down) {
  using std::atan2;
  using std::sqrt;
  SurfaceLoads<T> out = unloaded<T>(p);
  const kinematics::Vec3<T> r = p.position_body.template cast<T>();
  const kinematics::Vec3<T> v = v_body + omega_body.cross(r);
  const T& u = v.x();
  const T w = v.z() - w_down;
  const T v2 = u * u + w * w;
  if (value_of(v2) < 1e-8) return out;
  const T a = atan2(w, u);
  out.angle = a + T(p.incidence);
  const T cl = p.lift.interpolate(out.angle);
  const T cd = p.drag.interpolate(out.angle);
  const T k = 0.5 * density * p.area * sqrt(v2);
  out.force_body = kinematics::Vec3<T>(k * (cl * w - cd * u), T(0.0), k * (-cl * u - cd * w));
  out.moment_body = r.cross(out.force_body);
  return out;
}

// Fin: side force in the x-y plane from the local side-slip.
template <class T>
SurfaceLoads<T> fin_loads(const SurfaceParams& p, const T& density,
                          const kinematics::Vec3<T>& v_body,
                          const kinematics::Vec3<T>& omega_body) {
  using std::atan2;
  using std::sqrt;
  SurfaceLoads<T> out = unloaded<T>(p);
  const kinematics::Vec3<T> r = p.position_body.template cast<T>();
  const kinematics::Vec3<T> v = v_body + omega_body.cross(r);
  const T& u = v.x();
  const T& s = v.y();
  const T v2 = u * u + s * s;
  if (value_of(v2) < 1e-8) return out;
  out.angle = atan2(s, u) + T(p.incidence);
  const T cl = p.lift.interpolate(out.angle);
  const T cd = p.drag.interpolate(out.angle);
  const T k = 0.5 * density * p.area * sqrt(v2);
  out.force_body = kinematics::Vec3<T>(k * (cl * s - cd * u), k * (-cl * u - cd * s), T(0.0));
  out.moment_body = r.cross(out.force_body);
  return out;
}

}  // namespace helix::vehicle
