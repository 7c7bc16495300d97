// Independent references of the conversion tests: the Euler 3-2-1 direction-cosine matrix and
// quaternion written out from their definitions (not from libcore/kinematics or Eigen).
#pragma once

#include <array>
#include <cmath>

#include "kinematics/euler.hpp"
#include "kinematics/types.hpp"

namespace helix::convert::test {

// alpha = R(psi e3) R(theta e2) R(phi e1), element by element.
inline kinematics::Mat3<double> alpha_321(const kinematics::Euler321<double>& e) {
  const double cf = std::cos(e.phi), sf = std::sin(e.phi);
  const double ct = std::cos(e.theta), st = std::sin(e.theta);
  const double cp = std::cos(e.psi), sp = std::sin(e.psi);
  kinematics::Mat3<double> r;
  r << cp * ct, cp * st * sf - sp * cf, cp * st * cf + sp * sf,  //
      sp * ct, sp * st * sf + cp * cf, sp * st * cf - cp * sf,   //
      -st, ct * sf, ct * cf;
  return r;
}

// The same rotation as the Hamilton quaternion q_z(psi) q_y(theta) q_x(phi), {w, x, y, z},
// with w >= 0.
inline std::array<double, 4> quaternion_321(const kinematics::Euler321<double>& e) {
  const double cf = std::cos(e.phi / 2), sf = std::sin(e.phi / 2);
  const double ct = std::cos(e.theta / 2), st = std::sin(e.theta / 2);
  const double cp = std::cos(e.psi / 2), sp = std::sin(e.psi / 2);
  std::array<double, 4> q = {cp * ct * cf + sp * st * sf, cp * ct * sf - sp * st * cf,
                             cp * st * cf + sp * ct * sf, sp * ct * cf - cp * st * sf};
  if (q[0] < 0.0) {
    for (double& c : q) c = -c;
  }
  return q;
}

}  // namespace helix::convert::test
