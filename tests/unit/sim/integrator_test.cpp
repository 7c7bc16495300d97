// CVODE against fixed small-step RK4 (an independent integrator of the same ODE) on a control
// history: a 2 s longitudinal-cyclic doublet from the 20 m/s level trim.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "sim/simulator.hpp"
#include "sim_test_support.hpp"

namespace helix::sim {
namespace {

// B1 doublet: +delta for 1 s, -delta for 1 s, then the trim controls; 4 s in all.
vehicle::Controls<double> doublet(const vehicle::Controls<double>& trim, double t) {
  vehicle::Controls<double> u = trim;
  constexpr double kDelta = 0.01;  // rad, 0.57 deg
  if (t < 1.0) {
    u.b1 += kDelta;
  } else if (t < 2.0) {
    u.b1 -= kDelta;
  }
  return u;
}

// rtol sets CVODE's relative tolerance; the absolute ones scale with it from their defaults
// (rtol 1e-7), so that every state group is held to the tolerance asked for.
std::vector<StateVector> fly(IntegratorMethod method, int rk4_substeps, double rtol) {
  SimConfig config = ideal_config();
  config.integrator.method = method;
  config.integrator.rk4_substeps = rk4_substeps;
  config.integrator.relative_tolerance = rtol;
  const double scale = rtol / 1e-7;
  config.integrator.abs_tol_velocity *= scale;
  config.integrator.abs_tol_rate *= scale;
  config.integrator.abs_tol_angle *= scale;
  config.integrator.abs_tol_position *= scale;
  Simulator sim(test::lynx(), config);
  const vehicle::TrimResult& trim = test::level_trim();
  sim.reset(trim.state, trim.controls);
  std::vector<StateVector> history;
  for (int k = 0; k < 200; ++k) {
    const StepOutput& out = sim.step(doublet(trim.controls, sim.time()));
    EXPECT_TRUE(out.ok()) << out.reason;
    history.push_back(pack(out.truth.state));
  }
  return history;
}

// Max over the run of the error per group (velocity, rate, angle, position).
std::array<double, 4> max_error(const std::vector<StateVector>& a,
                                const std::vector<StateVector>& b) {
  std::array<double, 4> e{};
  for (std::size_t k = 0; k < a.size(); ++k) {
    for (int i = 0; i < kStateSize; ++i) e[i / 3] = std::max(e[i / 3], std::abs(a[k][i] - b[k][i]));
  }
  return e;
}

TEST(Integrator, CvodeAgreesWithSmallStepRk4OnADoublet) {
  // RK4 at h = 1.25 ms (16 substeps): global error ~h^4, far below CVODE's tolerance.
  const std::vector<StateVector> reference = fly(IntegratorMethod::kRk4, 16, 1e-7);
  const std::vector<StateVector> rk4_half = fly(IntegratorMethod::kRk4, 8, 1e-7);
  const std::array<double, 4> rk4_self = max_error(reference, rk4_half);
  for (const IntegratorMethod m : {IntegratorMethod::kCvodeBdf, IntegratorMethod::kCvodeAdams}) {
    const std::array<double, 4> e = max_error(reference, fly(m, 1, 1e-7));
    std::printf(
        "[ measured ] %s vs RK4: velocity %.2e m/s, rate %.2e rad/s, angle %.2e rad, "
        "position %.2e m (RK4 h vs h/2: %.1e, %.1e, %.1e, %.1e)\n",
        m == IntegratorMethod::kCvodeBdf ? "BDF" : "Adams", e[0], e[1], e[2], e[3], rk4_self[0],
        rk4_self[1], rk4_self[2], rk4_self[3]);
    // Measured (BDF): 5.2e-6 m/s, 1.9e-6 rad/s, 2.2e-7 rad, 6.5e-6 m; bounds 4-15x that.
    EXPECT_LT(e[0], 2e-5);
    EXPECT_LT(e[1], 1e-5);
    EXPECT_LT(e[2], 3e-6);
    EXPECT_LT(e[3], 1e-4);
  }
}

TEST(Integrator, CvodeErrorShrinksWithTheTolerance) {
  const std::vector<StateVector> reference = fly(IntegratorMethod::kRk4, 16, 1e-7);
  const std::array<double, 4> loose =
      max_error(reference, fly(IntegratorMethod::kCvodeBdf, 1, 1e-5));
  const std::array<double, 4> tight =
      max_error(reference, fly(IntegratorMethod::kCvodeBdf, 1, 1e-8));
  // Three decades of tolerance: every error group at least ten times smaller.
  for (std::size_t g = 0; g < 4; ++g) EXPECT_LT(10.0 * tight[g], loose[g]) << "group " << g;
}

}  // namespace
}  // namespace helix::sim
