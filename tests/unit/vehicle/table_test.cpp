// The lift table's rounded stall corner against its closed form: the plain linear table outside
// +-corner, a parabola inside, value and slope continuous at both ends (C1), and the Jet
// derivative equal to the analytic slope.
#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <cmath>

#include "vehicle/table.hpp"

namespace helix::vehicle {
namespace {

// A lift curve: slope 2 to a stall at 0.3 rad (C_L 0.6), then -1.5 to 0.5 rad.
Table stall_table(double corner) {
  Table t;
  const double x[] = {-0.5, -0.3, 0.0, 0.3, 0.5};
  const double y[] = {-0.3, -0.6, 0.0, 0.6, 0.3};
  for (std::size_t i = 0; i < 5; ++i) {
    t.x[i] = x[i];
    t.y[i] = y[i];
  }
  t.size = 5;
  t.finalize(false, corner);
  return t;
}

double linear(double a) {
  if (a <= -0.3) return -0.6 - 1.5 * (a + 0.3);
  if (a <= 0.3) return 2.0 * a;
  return 0.6 - 1.5 * (a - 0.3);
}

TEST(Table, LinearOutsideTheCornerWindows) {
  const Table t = stall_table(0.05);
  for (double a : {-0.45, -0.36, -0.2, 0.0, 0.1, 0.24, 0.36, 0.49}) {
    EXPECT_NEAR(t(a), linear(a), 1e-15) << a;
  }
  const Table sharp = stall_table(0.0);
  for (double a = -0.5; a <= 0.5; a += 0.01) EXPECT_NEAR(sharp(a), linear(a), 1e-15) << a;
}

TEST(Table, StallCornerIsTheParabolaAndC1) {
  const double c = 0.05;
  const Table t = stall_table(c);
  // At the breakpoint the parabola lies (d1 - d0) c / 4 below the corner.
  EXPECT_NEAR(t(0.3), 0.6 + (-1.5 - 2.0) * c / 4.0, 1e-15);
  // Value and slope match at both window edges (one-sided differences, step 1e-7).
  const double h = 1e-7;
  for (double edge : {0.3 - c, 0.3 + c}) {
    EXPECT_NEAR(t(edge - 1e-12), t(edge + 1e-12), 1e-11);
    const double left = (t(edge) - t(edge - h)) / h;
    const double right = (t(edge + h) - t(edge)) / h;
    EXPECT_NEAR(left, right, 1e-5) << edge;
  }
  // Inside, the Jet slope is the parabola's d0 + (d1 - d0)(s + c)/(2c).
  for (double s : {-0.04, -0.01, 0.0, 0.02, 0.049}) {
    const ceres::Jet<double, 1> a(0.3 + s, 0);
    const ceres::Jet<double, 1> v = t.interpolate(a);
    EXPECT_NEAR(v.v[0], 2.0 + (-3.5) * (s + c) / (2.0 * c), 1e-12) << s;
  }
}

TEST(Table, CornerNeverOverlapsTheNextBreakpoint) {
  // A corner wider than the segments is limited to 0.45 of the shorter neighbour.
  const Table t = stall_table(1.0);
  EXPECT_NEAR(t.corner[3], 0.45 * 0.2, 1e-15);
  EXPECT_NEAR(t(0.0), 0.0, 1e-15);  // no kink at 0: the parabola degenerates to the line
  EXPECT_NEAR(t(-0.5), -0.3, 1e-15);
  EXPECT_NEAR(t(0.5), 0.3, 1e-15);
}

}  // namespace
}  // namespace helix::vehicle
