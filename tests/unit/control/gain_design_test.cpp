// The per-trim LQR gains (66): every test trim of the Lynx gets a converged, stabilising
// Moerder-Calise output gain whose cost is not below the full-state LQR bound; the output
// Jacobian C equals central differences of the outputs; the gains file round-trips and refuses
// another library's gains.
#include "control/gain_design.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "control/gain_schedule.hpp"
#include "control/lyapunov.hpp"
#include "control_fixtures.hpp"

namespace helix::control {
namespace {

TEST(GainDesign, EveryTestTrimHasAStabilisingOutputGain) {
  const GainSchedule& s = test::gains();
  ASSERT_EQ(s.gains.size(), test::trims().trims.size());
  for (std::size_t i = 0; i < s.gains.size(); ++i) {
    const TrimGain& g = s.gains[i];
    const library::Trim& t = test::trims().trims[i];
    ASSERT_TRUE(g.ok()) << t.name << ": " << g.reason;
    for (const auto& l : g.closed_loop) EXPECT_LT(l.real(), 0.0) << t.name;
    // The full-state LQR cost bounds the output-feedback cost from below.
    EXPECT_GE(g.cost, g.lqr_cost * (1.0 - 1e-9)) << t.name;
    // The closed loop recomputed from the design model and K is Hurwitz.
    const DesignModel m = design_model(test::lynx(), t, s.design);
    EXPECT_TRUE(is_hurwitz(m.a - m.b * g.k * m.c)) << t.name;
    // The open-loop Lynx is unstable at every trim (the hover and the phugoid oscillations).
    bool unstable = false;
    for (const auto& l : g.open_loop) unstable = unstable || l.real() > 0.0;
    EXPECT_TRUE(unstable) << t.name;
  }
}

TEST(GainDesign, OutputJacobianEqualsCentralDifferences) {
  for (const library::Trim& t : test::trims().trims) {
    const Eigen::Matrix<double, kOutputs, 8> c = output_jacobian(t);
    const kinematics::Vec3<double> d = speed_direction(t.v_body);
    for (int j = 0; j < 8; ++j) {
      auto y_at = [&](double h) {
        kinematics::Vec3<double> v = t.v_body, w = t.omega_body;
        kinematics::Euler321<double> a = t.attitude;
        if (j < 3)
          v(j) += h;
        else if (j < 6)
          w(j - 3) += h;
        else if (j == 6)
          a.phi += h;
        else
          a.theta += h;
        return tracking_outputs(v, w, a, d);
      };
      const double h = 1e-6;
      const OutputVector fd = (y_at(h) - y_at(-h)) / (2 * h);
      for (int i = 0; i < kOutputs; ++i) EXPECT_NEAR(c(i, j), fd(i), 1e-8) << t.name;
    }
  }
}

TEST(GainDesign, GainsFileRoundTripsAndIsBoundToItsLibrary) {
  const GainSchedule& s = test::gains();
  const std::string path = ::testing::TempDir() + "/gains_roundtrip.yaml";
  save_gain_schedule(s, path);
  const GainSchedule back = load_gain_schedule(path);
  EXPECT_EQ(back.library_id, s.library_id);
  EXPECT_EQ(back.library_revision, s.library_revision);
  EXPECT_EQ(back.design.weights, s.design.weights);
  EXPECT_EQ(back.compensator, s.compensator);
  ASSERT_EQ(back.gains.size(), s.gains.size());
  for (std::size_t i = 0; i < s.gains.size(); ++i) {
    EXPECT_EQ(back.gains[i].trim_id, s.gains[i].trim_id);
    EXPECT_EQ(back.gains[i].status, s.gains[i].status);
    EXPECT_EQ(back.gains[i].k, s.gains[i].k);  // 17 digits: bit for bit
    EXPECT_EQ(back.gains[i].cost, s.gains[i].cost);
  }
  EXPECT_NO_THROW(check_gains_match(back, test::trims()));
  library::MotionLibrary other = test::trims();
  other.revision = 2;
  try {
    check_gains_match(back, other);
    FAIL() << "gains of revision 1 accepted for revision 2";
  } catch (const GainScheduleError& e) {
    EXPECT_NE(std::string(e.what()).find("revision 1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("revision 2"), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
}

TEST(GainDesign, BadGainsFileNamesTheField) {
  const std::string path = ::testing::TempDir() + "/gains_bad.yaml";
  save_gain_schedule(test::gains(), path);
  std::string text;
  {
    std::ifstream f(path);
    text.assign(std::istreambuf_iterator<char>(f), {});
  }
  const std::size_t at = text.find("kp_heading:");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 11, "kp_headinx:");
  {
    std::ofstream f(path);
    f << text;
  }
  try {
    load_gain_schedule(path);
    FAIL() << "a gains file without kp_heading loaded";
  } catch (const GainScheduleError& e) {
    EXPECT_NE(std::string(e.what()).find("compensator.kp_heading: missing field"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(load_gain_schedule(path + ".absent"), GainScheduleError);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace helix::control
