// The Monte-Carlo consistency test of issue 11 at N = 10: average NEES (full 22 states and the
// 15 core states) and every sensor's average NIS inside their 95 % chi^2 bounds for 10 runs, the
// accuracy figures, the biases within 3 sigma. The same test fails an optimistic and a
// pessimistic filter. The chi^2 quantiles against published tables.
#include <gtest/gtest.h>

#include <cmath>

#include "estimator_flight.hpp"
#include "evaluation/chi_square.hpp"
#include "evaluation/monte_carlo.hpp"

namespace helix::evaluation {
namespace {

TEST(ChiSquare, QuantilesMatchPublishedTables) {
  // Abramowitz & Stegun Table 26.8 / NIST e-Handbook 1.3.6.7.4.
  EXPECT_NEAR(chi_square_quantile(0.95, 1), 3.841, 5e-4);
  EXPECT_NEAR(chi_square_quantile(0.975, 10), 20.483, 5e-4);
  EXPECT_NEAR(chi_square_quantile(0.025, 10), 3.247, 5e-4);
  EXPECT_NEAR(chi_square_quantile(0.975, 100), 129.561, 5e-4);
  EXPECT_NEAR(chi_square_quantile(0.025, 100), 74.222, 5e-4);
  EXPECT_NEAR(chi_square_quantile(0.5, 2), 2.0 * std::log(2.0), 1e-9);  // closed form for 2 dof
  // The bounds quoted in the issue and platform notes (Bar-Shalom et al. 2001, §5.4).
  const Bounds b15_50 = average_chi_square_bounds(15, 50);
  EXPECT_NEAR(b15_50.lower, 13.5, 0.05);
  EXPECT_NEAR(b15_50.upper, 16.6, 0.05);
  const Bounds b15_10 = average_chi_square_bounds(15, 10);
  EXPECT_NEAR(b15_10.lower, 11.8, 0.05);
  EXPECT_NEAR(b15_10.upper, 18.6, 0.05);
  const Bounds b3_50 = average_chi_square_bounds(3, 50);
  EXPECT_NEAR(b3_50.lower, 2.36, 0.005);
  EXPECT_NEAR(b3_50.upper, 3.72, 0.005);
  const Bounds b1_50 = average_chi_square_bounds(1, 50);
  EXPECT_NEAR(b1_50.lower, 0.65, 0.005);
  EXPECT_NEAR(b1_50.upper, 1.43, 0.005);
}

const ConsistencySeries& series(const std::vector<ConsistencySeries>& all,
                                const std::string& name) {
  for (const auto& s : all) {
    if (s.name == name) return s;
  }
  throw std::runtime_error("no series " + name);
}

const ErrorFigure& error(const EvaluationResult& r, const std::string& name) {
  for (const auto& e : r.errors) {
    if (e.name == name) return e;
  }
  throw std::runtime_error("no error figure " + name);
}

void print(const EvaluationResult& r, const char* what) {
  std::printf("[ measured ] %s, %d runs:", what, r.runs);
  for (const auto& s : r.nees) {
    std::printf(" NEES %s %.2f [%.2f, %.2f] %.0f%%;", s.name.c_str(), s.mean, s.bounds.lower,
                s.bounds.upper, 100 * s.fraction_inside);
  }
  for (const auto& s : r.nis) {
    std::printf(" NIS %s %.2f [%.2f, %.2f] %.0f%%;", s.name.c_str(), s.mean, s.bounds.lower,
                s.bounds.upper, 100 * s.fraction_inside);
  }
  std::printf("\n");
}

EvaluationResult runs_of(int runs, const estimator::EstimatorConfig& config = {}) {
  EvaluationOptions o;
  o.runs = runs;
  o.seed = 1;
  o.trace_run = -1;
  o.estimator = config;
  return evaluate(estimator::test::lynx(), o);
}

// (One test: ctest runs each test in its own process.)
TEST(Consistency, TenRunsAreInsideTheChiSquareBoundsAndAccurate) {
  const EvaluationResult r = runs_of(10);
  print(r, "default configuration");
  ASSERT_EQ(r.runs_ok, 10);
  EXPECT_TRUE(series(r.nees, "full").consistent());
  EXPECT_TRUE(series(r.nees, "core15").consistent());
  for (const auto& s : r.nis) {
    EXPECT_GT(s.samples, 100) << s.name;
    EXPECT_TRUE(s.consistent()) << s.name;
  }
  EXPECT_TRUE(r.consistent());
  const double h = error(r, "position horizontal").rms;
  const double roll = error(r, "roll").rms, pitch = error(r, "pitch").rms,
               yaw = error(r, "yaw").rms;
  std::printf(
      "[ measured ] RMS horizontal position %.3f m (GNSS sigma 1.5 m), roll %.3f, pitch "
      "%.3f, yaw %.3f deg\n",
      h, roll, pitch, yaw);
  EXPECT_LT(h, 1.5);
  EXPECT_LE(roll, 0.3);
  EXPECT_LE(pitch, 0.3);
  EXPECT_LE(yaw, 0.3);
  for (const BiasFigure& b : r.biases) {
    std::printf(
        "[ measured ] %-20s simulated %+.3e estimated %+.3e sigma %.2e, within 3 sigma in "
        "%.0f%% of the runs, sigma(60 s) %.2e: %s\n",
        b.name.c_str(), b.truth, b.estimate, b.sigma, 100 * b.within_3sigma,
        b.sigma_at_observability_time, b.observable ? "observable" : "not observable");
    EXPECT_GE(b.within_3sigma, 0.9) << b.name;
  }
}

// The test has teeth: 5 of the runs with the air-data noise the filter assumes divided
// (optimistic) or multiplied (pessimistic) by 3 fail it.
TEST(Consistency, MistunedFiltersFailIt) {
  for (double factor : {1.0 / 3.0, 3.0}) {
    estimator::EstimatorConfig config;
    config.air_data.baro_sd *= factor;
    config.air_data.airspeed_sd *= factor;
    const EvaluationResult r = runs_of(5, config);
    print(r, factor < 1 ? "air-data noise assumed 3x smaller" : "air-data noise assumed 3x larger");
    EXPECT_FALSE(r.consistent()) << "factor " << factor;
  }
}

TEST(TestPilot, FliesTheManoeuvringScenario) {
  const Scenario scenario = manoeuvring_scenario();
  const sim::SimConfig config;
  const TestPilot pilot(estimator::test::lynx(), scenario, 0.02);
  auto sim = std::make_unique<sim::Simulator>(estimator::test::lynx(), config);
  const sim::StepOutput* out = &sim->reset(pilot.initial_state(), pilot.initial_trim().controls);
  double t_leg_end = 0.0;
  for (const Leg& leg : scenario.legs) {
    t_leg_end += leg.duration;
    while (out->time < t_leg_end - 1e-9) {
      out = &sim->step(pilot.command(out->time, out->truth));
      ASSERT_TRUE(out->ok()) << out->reason;
    }
    // At the end of each leg: its speed and climb rate held (turbulence: within 1.5 m/s).
    EXPECT_NEAR(out->truth.velocity_ned.norm(), leg.speed, 1.5) << "leg ending at " << t_leg_end;
    EXPECT_NEAR(-out->truth.velocity_ned.z(), leg.climb_rate, 1.5) << "leg ending at " << t_leg_end;
  }
}

}  // namespace
}  // namespace helix::evaluation
