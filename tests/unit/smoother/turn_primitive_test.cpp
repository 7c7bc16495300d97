// Primitive 1 in closed form: the symmetric 90 degree turn, the coasting time (36), the loop of
// (38), the solution (42) of the polygon closure (41), and the path A->D flown numerically.
#include <gtest/gtest.h>

#include <cmath>

#include "plan_checks.hpp"
#include "smoother/library_index.hpp"
#include "smoother/turn_primitive.hpp"

namespace helix::smoother::test {
namespace {

struct Fixture {
  const library::MotionLibrary& lib;
  LibraryIndex index;
  int level;
  explicit Fixture(bool zero, double speed)
      : lib(kinematic_library(zero)), index(lib), level(index.straight_level(speed)) {}
  // The fastest right (sense > 0) or left level turn at this speed.
  int fastest_turn(double sense) const {
    int best = -1;
    for (int j : index.level_turns(level)) {
      if (index.trim(j).turn_rate() * sense <= 0) continue;
      if (best < 0 ||
          std::abs(index.trim(j).turn_rate()) > std::abs(index.trim(best).turn_rate())) {
        best = j;
      }
    }
    return best;
  }
};

// Flies M_ij, T_j for t_Tj, M_jk from A numerically (maneuver histories, trim integrated).
Vec3d fly(const Fixture& f, const TurnCandidate& c, const Vec3d& a, double chi0) {
  PlannedPrimitive p;
  p.kind = PrimitiveKind::kManeuver;
  p.maneuver = c.m_ij;
  p.r_ned_entry = a;
  p.chi_entry = chi0;
  Vec3d b = exit_position(p);
  const library::Trim& tj = f.index.trim(c.trim_j);
  const double chi_b = chi0 + c.m_ij->delta_chi;
  const Vec3d cc = integrate_trim(tj, b, chi_b, c.coasting_time);
  p.maneuver = c.m_jk;
  p.r_ned_entry = cc;
  p.chi_entry = chi_b + tj.turn_rate() * c.coasting_time;
  return exit_position(p);
}

TEST(TurnPrimitive, Symmetric90DegreeTurnWithNullTrackChanges) {
  const Fixture f(true, 30.0);
  const int j = f.fastest_turn(+1);
  ASSERT_GE(j, 0);
  const Corner corner = make_corner(Vec3d::UnitX(), Vec3d::UnitY());
  TurnCandidate c;
  ASSERT_TRUE(evaluate_turn(corner, kinematics::kPi / 2, f.index.trim(j), j,
                            *f.index.maneuver(f.level, j), *f.index.maneuver(j, f.level), &c));
  EXPECT_EQ(c.m_ij->delta_chi, 0.0);
  EXPECT_EQ(c.m_jk->delta_chi, 0.0);
  // (36) with Δχ_ij = Δχ_jk = 0.
  EXPECT_NEAR(c.coasting_time, (kinematics::kPi / 2) / f.index.trim(j).turn_rate(), 1e-12);
  EXPECT_NEAR(c.transition_time, c.m_ij->duration + c.coasting_time + c.m_jk->duration, 1e-12);
  // M_jk is M_ij flown backwards: the path is symmetric about the bisector, xi = eta.
  EXPECT_NEAR(c.xi, c.eta, 1e-9 * c.xi);
  EXPECT_GT(c.xi, 0.0);
  EXPECT_FALSE(c.loop);
  // A = W - xi t_{r-1} flown through the primitives lands on D = W + eta t_r.
  const Vec3d w(1000.0, 0.0, -50.0);
  const Vec3d d = fly(f, c, w - c.xi * Vec3d::UnitX(), 0.0);
  EXPECT_LT((d - (w + c.eta * Vec3d::UnitY())).norm(), 1e-6);
}

TEST(TurnPrimitive, NonNullTrackChangesAndTheLoopOf38) {
  const Fixture f(false, 30.0);
  const int j = f.fastest_turn(-1);
  const library::Trim& tj = f.index.trim(j);
  const library::Maneuver& in = *f.index.maneuver(f.level, j);
  const library::Maneuver& out = *f.index.maneuver(j, f.level);
  // The blend's track change: Δt (omega_i + omega_j) / 2, here omega_i = 0.
  EXPECT_NEAR(in.delta_chi, 0.5 * tj.turn_rate() * in.duration, 1e-12);
  EXPECT_NEAR(out.delta_chi, 0.5 * tj.turn_rate() * out.duration, 1e-12);
  for (double turn_deg : {-120.0, -60.0}) {
    const double delta_chi = deg(turn_deg);
    const Vec3d t_next(std::cos(delta_chi), std::sin(delta_chi), 0.0);
    const Corner corner = make_corner(Vec3d::UnitX(), t_next);
    TurnCandidate c;
    ASSERT_TRUE(evaluate_turn(corner, delta_chi, tj, j, in, out, &c));
    EXPECT_FALSE(c.loop);
    EXPECT_NEAR(c.coasting_time, (delta_chi - in.delta_chi - out.delta_chi) / tj.turn_rate(),
                1e-12);
    const Vec3d w(0.0, 0.0, 0.0);
    const Vec3d d = fly(f, c, w - c.xi * Vec3d::UnitX(), 0.0);
    EXPECT_LT((d - (w + c.eta * t_next)).norm(), 1e-6) << turn_deg;
  }
  // A 5 degree left turn: the maneuvers alone turn more, (38) fails and a full loop is added.
  const double small = deg(-5.0);
  ASSERT_GT(std::abs(in.delta_chi + out.delta_chi), std::abs(small));
  const Corner corner = make_corner(Vec3d::UnitX(), Vec3d(std::cos(small), std::sin(small), 0.0));
  TurnCandidate c;
  ASSERT_TRUE(evaluate_turn(corner, small, tj, j, in, out, &c));
  EXPECT_TRUE(c.loop);
  EXPECT_NEAR(c.coasting_time,
              (small - kinematics::kTwoPi - in.delta_chi - out.delta_chi) / tj.turn_rate(), 1e-12);
  EXPECT_NEAR(c.delta_chi, small - kinematics::kTwoPi, 1e-12);
  // A right-turn trim is no candidate for a left turn.
  TurnCandidate wrong;
  const int right = f.fastest_turn(+1);
  EXPECT_FALSE(evaluate_turn(corner, small, f.index.trim(right), right,
                             *f.index.maneuver(f.level, right), *f.index.maneuver(right, f.level),
                             &wrong));
}

TEST(TurnPrimitive, XiEtaSolveThePolygonClosure) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 1000; ++i) {
    const double a = kinematics::kPi * u(rng);
    const double turn = deg(5.0 + 170.0 * std::abs(u(rng)));
    const double b = a + (u(rng) < 0 ? -turn : turn);
    const Vec3d t_prev(std::cos(a), std::sin(a), 0.0);
    const Vec3d t_next(std::cos(b), std::sin(b), 0.0);
    const Vec3d delta_r{500 * u(rng), 500 * u(rng), 0.0};
    double xi = 0.0;
    double eta = 0.0;
    solve_xi_eta(make_corner(t_prev, t_next), delta_r, &xi, &eta);
    EXPECT_LT((xi * t_prev + eta * t_next - delta_r).norm(), 1e-9);
  }
}

}  // namespace
}  // namespace helix::smoother::test
