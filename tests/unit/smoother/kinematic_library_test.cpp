// The kinematic library against independent references: coordinated-turn relations, the
// integral of the smooth-step blend, trapezoid quadrature of the sampled velocities, and the
// maneuvers' end states against their trims (26g)-(26p), (27)-(30).
#include <gtest/gtest.h>

#include <cmath>

#include "kinematics/euler.hpp"
#include "kinematics/rotation.hpp"
#include "test_support.hpp"

namespace helix::smoother::test {
namespace {

const library::Trim& trim_by_id(const library::MotionLibrary& lib, std::uint32_t id) {
  for (const auto& t : lib.trims) {
    if (t.id == id) return t;
  }
  throw std::runtime_error("no trim");
}

TEST(KinematicLibrary, TrimsAreCoordinated) {
  const auto& lib = kinematic_library(false);
  ASSERT_EQ(lib.trims.size(), 40u);  // 3 speeds x 13 + hover
  for (const library::Trim& t : lib.trims) {
    const Vec3d v = t.v_ned();
    EXPECT_NEAR(v.norm(), t.condition.speed, 1e-12) << t.name;
    EXPECT_NEAR(-v.z(), t.condition.climb_rate, 1e-12) << t.name;
    EXPECT_NEAR(v.y(), 0.0, 1e-12) << t.name << ": flying North";
    EXPECT_NEAR(t.v_body.y(), 0.0, 1e-15) << t.name << ": no side-slip";
    // (16)-(17): omega parallel to e3, omega_body = alpha^T omega_T e3.
    EXPECT_LT((t.alpha() * t.omega_body - Vec3d(0, 0, t.turn_rate())).norm(), 1e-14) << t.name;
    // Coordinated turn: tan(phi) = V_h omega / g, n = 1 / cos(phi) when level.
    const double v_h = std::hypot(v.x(), v.y());
    EXPECT_NEAR(std::tan(t.attitude.phi), v_h * t.turn_rate() / kGravity, 1e-12) << t.name;
    if (t.is_level()) {
      EXPECT_NEAR(t.load_factor, 1.0 / std::cos(t.attitude.phi), 1e-12);
    }
  }
}

TEST(KinematicLibrary, ManeuversJoinTheirTrims) {
  for (bool zero : {false, true}) {
    const auto& lib = kinematic_library(zero);
    ASSERT_GT(lib.maneuvers.size(), 100u);
    for (const library::Maneuver& m : lib.maneuvers) {
      const library::Trim& from = trim_by_id(lib, m.from_trim);
      const library::Trim& to = trim_by_id(lib, m.to_trim);
      const auto& first = m.samples.front();
      const auto& last = m.samples.back();
      EXPECT_EQ(first.t, 0.0);
      EXPECT_NEAR(last.t, m.duration, 1e-12);
      // (26g)-(26k): starts at the origin in T_i, heading North.
      EXPECT_EQ(first.r_local.norm(), 0.0);
      EXPECT_LT((first.v_body - from.v_body).norm(), 1e-9) << m.name;
      EXPECT_LT((first.omega_body - from.omega_body).norm(), 1e-6) << m.name;
      EXPECT_NEAR(first.attitude.theta, from.attitude.theta, 1e-12) << m.name;
      EXPECT_NEAR(first.attitude.phi, from.attitude.phi, 1e-12) << m.name;
      EXPECT_NEAR(first.controls.theta0_mr, from.controls.theta0_mr, 1e-6) << m.name;
      // (26l)-(26p): ends in T_j with the track Δχ_ij.
      EXPECT_LT((last.v_body - to.v_body).norm(), 1e-9) << m.name;
      EXPECT_LT((last.omega_body - to.omega_body).norm(), 1e-6) << m.name;
      EXPECT_NEAR(last.attitude.theta, to.attitude.theta, 1e-12) << m.name;
      EXPECT_NEAR(last.attitude.phi, to.attitude.phi, 1e-12) << m.name;
      EXPECT_NEAR(last.controls.a1, to.controls.a1, 1e-6) << m.name;
      EXPECT_NEAR(last.load_factor, to.load_factor, 1e-6) << m.name;
      // (28)-(29): alpha(Δt) = ΔR alpha_Ti = R(Δχ e3) alpha_Tj.
      const library::Mat3d alpha_end = kinematics::dcm_from_euler321(last.attitude);
      EXPECT_LT((alpha_end - m.delta_rotation * from.alpha()).norm(), 1e-12) << m.name;
      EXPECT_LT((alpha_end - kinematics::rotation_about_down(m.delta_chi) * to.alpha()).norm(),
                1e-12)
          << m.name;
      // (30): Δχ from the end velocity.
      const Vec3d v_end = alpha_end * last.v_body;
      if (v_end.norm() > 1e-6) {
        EXPECT_NEAR(kinematics::wrap_angle(std::atan2(v_end.y(), v_end.x()) - m.delta_chi), 0.0,
                    1e-12);
      }
      // The track change of the blend: ∫ (omega_i + (omega_j - omega_i) S) dt with ∫S = 1/2.
      const double blend = 0.5 * (from.turn_rate() + to.turn_rate()) * m.duration;
      EXPECT_NEAR(m.delta_chi, zero ? 0.0 : kinematics::wrap_angle(blend), 1e-12) << m.name;
      // (27): Δr against the end-corrected trapezoid of the sampled velocities (Euler-Maclaurin:
      // the h^2 term is -(h^2/12)(a(Δt) - a(0)), the trims' centripetal accelerations).
      Vec3d integral = Vec3d::Zero();
      for (std::size_t k = 1; k < m.samples.size(); ++k) {
        const auto& a = m.samples[k - 1];
        const auto& b = m.samples[k];
        integral += 0.5 * (b.t - a.t) *
                    (kinematics::dcm_from_euler321(a.attitude) * a.v_body +
                     kinematics::dcm_from_euler321(b.attitude) * b.v_body);
      }
      const double h = m.samples[1].t - m.samples[0].t;
      auto centripetal = [](double omega, const Vec3d& v) {
        return Vec3d(-omega * v.y(), omega * v.x(), 0.0);
      };
      const Vec3d v0 = kinematics::dcm_from_euler321(first.attitude) * first.v_body;
      integral -=
          h * h / 12.0 * (centripetal(to.turn_rate(), v_end) - centripetal(from.turn_rate(), v0));
      EXPECT_LT((integral - m.delta_r_local).norm(), 2e-4) << m.name;
      EXPECT_LT((last.r_local - m.delta_r_local).norm(), 1e-15);
    }
  }
}

TEST(KinematicLibrary, ConnectsWhatThePrimitivesNeed) {
  const auto& lib = kinematic_library(false);
  const library::Trim* level = lib.find_straight_level(30.0);
  ASSERT_NE(level, nullptr);
  int turns = 0;
  int climbs = 0;
  for (const library::Trim& t : lib.trims) {
    if (std::abs(t.speed() - 30.0) > 1e-9 || &t == level) continue;
    EXPECT_NE(lib.find_maneuver(level->id, t.id), nullptr) << t.name;
    EXPECT_NE(lib.find_maneuver(t.id, level->id), nullptr) << t.name;
    turns += t.is_level() && !t.is_straight();
    climbs += !t.is_level() && t.is_straight();
  }
  EXPECT_EQ(turns, 4);
  EXPECT_EQ(climbs, 4);
  EXPECT_NE(lib.find_maneuver(lib.find_straight_level(20.0)->id, level->id), nullptr);
  EXPECT_NE(lib.find_maneuver(lib.find_straight_level(0.0)->id, level->id), nullptr);
}

}  // namespace
}  // namespace helix::smoother::test
