// Smoothing primitive 3, eqs (54)-(62).
#include "smoother/spiral_primitive.hpp"

#include <cmath>

#include "kinematics/angle.hpp"
#include "kinematics/rotation.hpp"

namespace helix::smoother {

using kinematics::kTwoPi;
using kinematics::rotation_about_down;
using kinematics::rotation_integral_about_down;

bool evaluate_spiral(const Corner& corner, double delta_chi, double delta_z_down,
                     const library::Trim& trim_j, int trim_j_index, const library::Trim& trim_k,
                     int trim_k_index, const library::Maneuver& m_ij, const library::Maneuver& m_jk,
                     const library::Maneuver& m_kl, SpiralCandidate* out) {
  const Vec3d v_j = trim_j.v_ned();
  const double v_z = v_j.z();
  const double omega_j = trim_j.turn_rate();
  const double omega_k = trim_k.turn_rate();
  if (v_z == 0.0 || omega_j == 0.0 || omega_k == 0.0) return false;
  if ((v_z > 0.0) != (delta_z_down > 0.0)) return false;
  const double remaining_z =
      delta_z_down - m_ij.delta_r_local.z() - m_jk.delta_r_local.z() - m_kl.delta_r_local.z();
  const double t_j = remaining_z / v_z;  // (54)
  if (t_j < 0.0) return false;
  const double turned_j = omega_j * t_j;
  const double chi_tj = turned_j - std::floor(turned_j / kTwoPi) * kTwoPi;  // (56)
  // (58) with -Δχ_Tj, reduced into the sense of omega_Tk (60).
  double numerator = delta_chi - m_ij.delta_chi - chi_tj - m_jk.delta_chi - m_kl.delta_chi;
  numerator -= std::floor(numerator / kTwoPi) * kTwoPi;  // [0, 2 pi)
  if (numerator > kTwoPi - 1e-12) numerator = 0.0;
  if (omega_k < 0.0 && numerator > 1e-12) numerator -= kTwoPi;  // (-2 pi, 0]
  SpiralCandidate c;
  c.trim_j = trim_j_index;
  c.trim_k = trim_k_index;
  c.m_ij = &m_ij;
  c.m_jk = &m_jk;
  c.m_kl = &m_kl;
  c.coasting_time_j = t_j;
  c.coasting_time_k = std::max(numerator / omega_k, 0.0);
  const double turned_k = omega_k * c.coasting_time_k;
  c.delta_chi = m_ij.delta_chi + turned_j + m_jk.delta_chi + turned_k + m_kl.delta_chi;
  c.transition_time = m_ij.duration + t_j + m_jk.duration + c.coasting_time_k + m_kl.duration;
  // (62a)-(62e).
  const double chi_b = corner.chi0 + m_ij.delta_chi;
  const double chi_c = chi_b + turned_j;
  const double chi_d = chi_c + m_jk.delta_chi;
  const double chi_e = chi_d + turned_k;
  const Vec3d r_ab = rotation_about_down(corner.chi0) * m_ij.delta_r_local;
  const Vec3d r_bc =
      rotation_about_down(chi_b) * rotation_integral_about_down(turned_j) * v_j * t_j;
  const Vec3d r_cd = rotation_about_down(chi_c) * m_jk.delta_r_local;
  const Vec3d r_de = rotation_about_down(chi_d) * rotation_integral_about_down(turned_k) *
                     trim_k.v_ned() * c.coasting_time_k;
  const Vec3d r_ef = rotation_about_down(chi_e) * m_kl.delta_r_local;
  // (61): the horizontal part of ΣΔr - Δz e3 closes with xi t_{r-1} + eta t_r.
  solve_xi_eta(corner, r_ab + r_bc + r_cd + r_de + r_ef, &c.xi, &c.eta);
  *out = c;
  return true;
}

}  // namespace helix::smoother
