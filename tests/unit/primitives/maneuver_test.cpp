// Maneuvers (26) against independent references: the model re-evaluated on the samples (load
// factor), the trims' own states (boundary conditions), rotation algebra (28)-(30), and CVODE
// (an independent integrator) for the transcription error under grid refinement.
#include "primitives/maneuver_solver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "kinematics/rotation.hpp"
#include "test_support.hpp"

namespace helix::primitives {
namespace {

using test::lynx;
using test::request;

library::Trim trim_or_die(double speed, double climb, double turn, const char* name) {
  TrimRequest r = request(speed, climb, turn);
  r.name = name;
  const TrimSolution s = solve_trim(lynx(), r);
  EXPECT_TRUE(s.ok()) << s.reason;
  return s.trim;
}

const library::Trim& level30() {
  static const library::Trim t = trim_or_die(30.0, 0.0, 0.0, "level_30");
  return t;
}
const library::Trim& turn30() {
  static const library::Trim t = trim_or_die(30.0, 0.0, 0.2, "turn_right_30");
  return t;
}

// Coarse grids keep the test binary fast: refinement stops at 16 elements.
ManeuverOptions coarse() {
  ManeuverOptions o;
  o.max_elements = 16;
  o.max_elements_verification = 16;
  o.refinement_tolerance = 0.5;
  return o;
}

// The level -> turn maneuver, solved once for several tests.
const ManeuverSolution& level_to_turn() {
  static const ManeuverSolution s = solve_maneuver(lynx(), level30(), turn30(), coarse());
  return s;
}

double model_load_factor(const library::ManeuverSample& m) {
  vehicle::State<double> x;
  x.v_body = m.v_body;
  x.omega_body = m.omega_body;
  x.attitude = m.attitude;
  x.r_ned = m.r_local;  // the test trims are at sea level: the maneuver starts at r = 0
  vehicle::Outputs<double> out;
  vehicle::evaluate(lynx(), x, m.controls, vehicle::Environment{}, &out);
  return out.load_factor;
}

TEST(Maneuver, TrimToItselfIsTrivial) {
  const ManeuverSolution s = solve_maneuver(lynx(), level30(), level30(), coarse());
  ASSERT_TRUE(s.ok()) << s.reason;
  EXPECT_LE(s.maneuver.duration, coarse().min_duration + 1e-6);
  for (const library::ManeuverSample& m : s.maneuver.samples) {
    EXPECT_NEAR(m.controls.a1, level30().controls.a1, 1e-6);
    EXPECT_NEAR(m.controls.b1, level30().controls.b1, 1e-6);
    EXPECT_NEAR(m.controls.theta0_mr, level30().controls.theta0_mr, 1e-6);
    EXPECT_NEAR(m.controls.theta0_tr, level30().controls.theta0_tr, 1e-6);
  }
  EXPECT_NEAR(s.maneuver.delta_r_local.x(), 30.0 * s.maneuver.duration, 1e-4);
}

TEST(Maneuver, LevelToTurnConvergesWithNullTrackChange) {
  const ManeuverSolution& s = level_to_turn();
  const library::Maneuver& m = s.maneuver;
  std::printf("level->turn: ok %d dt %.4f s N %d outer %d inner %d viol %.2e opt %.2e n_max %.3f\n",
              s.ok(), m.duration, m.report.grid_elements, m.report.outer_iterations,
              m.report.iterations, m.report.constraint_violation, m.report.optimality,
              m.max_load_factor);
  for (const GridLevel& l : s.levels)
    std::printf("  N %2d dt %.4f finer defect %.3e outer %d inner %d viol %.2e\n", l.elements,
                l.duration, l.finer_defect, l.al.outer_iterations, l.al.inner_iterations,
                l.al.violation);
  std::printf("  verification: speed %.3e attitude %.3e rate %.3e track %.3e position %.3e\n",
              m.verification.speed_error, m.verification.attitude_error,
              m.verification.body_rate_error, m.verification.track_error,
              m.verification.position_error);
  ASSERT_TRUE(s.levels.back().al.ok()) << s.reason;
  EXPECT_LT(m.report.constraint_violation, 1e-6);
  // Delta chi = 0: alpha(Delta t) = alpha_Tj (29-30) with the end attitude of the samples.
  // AL equality on the end heading: |c| <= 1e-6 in units of its 0.1 rad scale.
  EXPECT_NEAR(m.delta_chi, 0.0, 1e-7);
  const library::ManeuverSample& end = m.samples.back();
  EXPECT_NEAR(end.attitude.psi, turn30().attitude.psi, 1e-7);
  // (28): Delta R alpha_Ti = alpha(Delta t).
  const kinematics::Mat3<double> alpha_end = kinematics::dcm_from_euler321(end.attitude);
  EXPECT_LT((m.delta_rotation * level30().alpha() - alpha_end).norm(), 1e-9);
  // Boundary conditions (26g-26p) against the trims.
  EXPECT_LT((m.samples.front().v_body - level30().v_body).norm(), 1e-9);
  EXPECT_LT((end.v_body - turn30().v_body).norm(), 1e-9);
  EXPECT_LT((end.omega_body - turn30().omega_body).norm(), 1e-9);
  EXPECT_NEAR(end.controls.a1, turn30().controls.a1, 1e-9);
  EXPECT_GT(m.duration, 0.5);
}

TEST(Maneuver, LoadFactorStaysBelowTheLimitOnTheSamples) {
  const library::Maneuver& m = level_to_turn().maneuver;
  ASSERT_FALSE(m.samples.empty());
  double worst = 0.0;
  for (const library::ManeuverSample& s : m.samples) worst = std::max(worst, model_load_factor(s));
  EXPECT_LE(worst, m.n_max + 1e-6);  // imposed at the nodes and the midpoints
}

TEST(Maneuver, ActiveLoadFactorLimitHoldsOnTheSamples) {
  // The deceleration 30 -> 20 m/s flares to n ~ 1.35 between two n = 1 trims: with n_max = 1.25
  // the path constraint is active; the model, re-evaluated on every sample (nodes and
  // midpoints), must stay below it.
  const library::Trim level20 = trim_or_die(20.0, 0.0, 0.0, "level_20");
  const ManeuverSolution free = solve_maneuver(lynx(), level30(), level20, coarse());
  ManeuverOptions o = coarse();
  o.n_max = 1.25;
  const ManeuverSolution limited = solve_maneuver(lynx(), level30(), level20, o);
  ASSERT_TRUE(free.levels.back().al.ok()) << free.reason;
  ASSERT_TRUE(limited.levels.back().al.ok()) << limited.reason;
  double peak_free = 0.0, peak_limited = 0.0;
  for (const library::ManeuverSample& m : free.maneuver.samples)
    peak_free = std::max(peak_free, model_load_factor(m));
  for (const library::ManeuverSample& m : limited.maneuver.samples)
    peak_limited = std::max(peak_limited, model_load_factor(m));
  std::printf("decel: n peak free %.3f (dt %.3f s), limited %.3f (dt %.3f s)\n", peak_free,
              free.maneuver.duration, peak_limited, limited.maneuver.duration);
  EXPECT_GT(peak_free, 1.3);
  EXPECT_LE(peak_limited, 1.25 + 1e-6);
}

TEST(Maneuver, LoadFactorLimitBelowAnEndTrimIsRefused) {
  // The 0.2 rad/s turn at 30 m/s needs n = sqrt(1 + (V w / g)^2) = 1.17 > 1.1.
  ManeuverOptions o = coarse();
  o.n_max = 1.1;
  const ManeuverSolution s = solve_maneuver(lynx(), level30(), turn30(), o);
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(s.status, ManeuverStatus::kInvalidRequest);
  EXPECT_NE(s.reason.find("load factor"), std::string::npos) << s.reason;
}

// A stop request (a service's time limit) ends the refinement on the grid it is solving: no
// answer, status kStopped with the reason, nothing verified; its polls are bounded.
TEST(Maneuver, AStopRequestEndsTheSolveWithoutAnAnswer) {
  ManeuverOptions o = coarse();
  int polls = 0;
  o.al.stop = [&polls] { return ++polls > 20; };
  const ManeuverSolution s = solve_maneuver(lynx(), level30(), turn30(), o);
  EXPECT_EQ(s.status, ManeuverStatus::kStopped);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.reason.find("stopped by the caller"), std::string::npos) << s.reason;
  EXPECT_NE(s.reason.find("-element grid"), std::string::npos) << s.reason;
  EXPECT_FALSE(s.maneuver.report.converged);
  EXPECT_FALSE(s.maneuver.verification.passed);
  EXPECT_LE(s.levels.size(), 2u);
  EXPECT_LE(polls, 22);  // polled once more per Ceres solve after the stop, no further work
}

TEST(Maneuver, RefiningTheGridReducesTheTranscriptionError) {
  // CVODE (independent of the collocation) re-simulates the solved controls: the end-state
  // position error must shrink from the 4- to the 8-element solution.
  ManeuverOptions o4 = coarse();
  o4.max_elements = 8;
  o4.max_elements_verification = 8;
  o4.refinement_tolerance = 0.0;  // stop on max_elements
  ManeuverOptions o8 = o4;
  o8.max_elements = 16;
  o8.max_elements_verification = 16;
  const ManeuverSolution s4 = solve_maneuver(lynx(), level30(), turn30(), o4);
  const ManeuverSolution s8 = solve_maneuver(lynx(), level30(), turn30(), o8);
  ASSERT_EQ(s4.grid.elements(), 8);
  ASSERT_EQ(s8.grid.elements(), 16);
  const auto err = [](const library::ManeuverVerification& v) {
    return v.position_error + 10.0 * v.speed_error + 10.0 * v.attitude_error;
  };
  std::printf("refinement: N8 %.3e  N16 %.3e\n", err(s4.maneuver.verification),
              err(s8.maneuver.verification));
  EXPECT_LT(err(s8.maneuver.verification), err(s4.maneuver.verification));
}

TEST(Maneuver, DefaultGridReSimulationMatchesTheArrivalTrim) {
  // The default refinement (up to 128 elements): CVODE from T_i with the solved controls ends
  // in T_j within the stated tolerances, and at the stored Delta r.
  const ManeuverSolution s = solve_maneuver(lynx(), level30(), turn30());
  const library::ManeuverVerification& v = s.maneuver.verification;
  std::printf(
      "default: ok %d N %d dt %.4f outer %d inner %d viol %.2e | speed %.3e att %.3e "
      "rate %.3e track %.3e pos %.3e\n",
      s.ok(), s.grid.elements(), s.maneuver.duration, s.maneuver.report.outer_iterations,
      s.maneuver.report.iterations, s.maneuver.report.constraint_violation, v.speed_error,
      v.attitude_error, v.body_rate_error, v.track_error, v.position_error);
  ASSERT_TRUE(s.ok()) << s.reason;
  const VerificationTolerances tol;
  EXPECT_LE(v.speed_error, tol.speed);
  EXPECT_LE(v.attitude_error, tol.attitude);
  EXPECT_LE(v.body_rate_error, tol.body_rate);
  EXPECT_LE(v.track_error, tol.track);
  EXPECT_LE(v.position_error, tol.position);
}

TEST(Maneuver, FreeTrackChangeIsConsistentWithTheEndAttitude) {
  // Without Delta chi = 0 the end heading is free; (29-30): alpha(Delta t) = R(Delta chi e3)
  // alpha_Tj, checked with the rotation tensor of (13).
  ManeuverOptions o = coarse();
  o.zero_track_change = false;
  const ManeuverSolution s = solve_maneuver(lynx(), level30(), turn30(), o);
  ASSERT_TRUE(s.levels.back().al.ok()) << s.reason;
  EXPECT_GT(std::abs(s.maneuver.delta_chi), 1e-3);
  const kinematics::Mat3<double> alpha_end =
      kinematics::dcm_from_euler321(s.maneuver.samples.back().attitude);
  const kinematics::Mat3<double> predicted =
      kinematics::rotation_about_down(s.maneuver.delta_chi) * turn30().alpha();
  EXPECT_LT((alpha_end - predicted).norm(), 1e-9);
}

}  // namespace
}  // namespace helix::primitives
