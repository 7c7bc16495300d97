// Smoothing primitive 1, eqs (34)-(43).
#include "smoother/turn_primitive.hpp"

#include <cmath>

#include "kinematics/angle.hpp"
#include "kinematics/rotation.hpp"

namespace helix::smoother {

using kinematics::rotation_about_down;
using kinematics::rotation_integral_about_down;

Corner make_corner(const Vec3d& t_prev, const Vec3d& t_next) {
  Corner c;
  c.t_prev = t_prev;
  c.t_next = t_next;
  c.chi0 = std::atan2(t_prev.y(), t_prev.x());
  c.cos_gamma = t_prev.dot(t_next);
  const double sin_gamma = t_prev.x() * t_next.y() - t_prev.y() * t_next.x();
  c.sin_sq_gamma = sin_gamma * sin_gamma;
  return c;
}

void solve_xi_eta(const Corner& c, const Vec3d& delta_r_ned, double* xi, double* eta) {
  Vec3d d = delta_r_ned;
  d.z() = 0.0;
  *xi = (c.t_prev - c.cos_gamma * c.t_next).dot(d) / c.sin_sq_gamma;
  *eta = (-c.cos_gamma * c.t_prev + c.t_next).dot(d) / c.sin_sq_gamma;
}

bool evaluate_turn(const Corner& corner, double delta_chi, const library::Trim& trim_j,
                   int trim_j_index, const library::Maneuver& m_ij, const library::Maneuver& m_jk,
                   TurnCandidate* out) {
  const double omega = trim_j.turn_rate();
  if (omega == 0.0 || (omega > 0.0) != (delta_chi > 0.0)) return false;
  TurnCandidate c;
  c.trim_j = trim_j_index;
  c.m_ij = &m_ij;
  c.m_jk = &m_jk;
  // (36), (38): sign(omega_Tj) = sign(Δχ - Δχ_ij - Δχ_jk), otherwise a full loop.
  double numerator = delta_chi - m_ij.delta_chi - m_jk.delta_chi;
  if (numerator * omega < -1e-12) {
    numerator += std::copysign(kinematics::kTwoPi, omega);
    c.loop = true;
  }
  c.delta_chi = numerator + m_ij.delta_chi + m_jk.delta_chi;
  c.coasting_time = std::max(numerator / omega, 0.0);
  c.transition_time = m_ij.duration + c.coasting_time + m_jk.duration;  // (37)
  // (40a)-(40c), the displacements of A->B, B->C, C->D in NED.
  const double chi_b = corner.chi0 + m_ij.delta_chi;
  const double turned = omega * c.coasting_time;
  const Vec3d r_ab = rotation_about_down(corner.chi0) * m_ij.delta_r_local;
  const Vec3d r_bc = rotation_about_down(chi_b) * rotation_integral_about_down(turned) *
                     trim_j.v_ned() * c.coasting_time;
  const Vec3d r_cd = rotation_about_down(chi_b + turned) * m_jk.delta_r_local;
  solve_xi_eta(corner, r_ab + r_bc + r_cd, &c.xi, &c.eta);  // (41)-(42)
  *out = c;
  return true;
}

}  // namespace helix::smoother
