// Linearisation: A, B from autodiff equal finite differences of the non-linear model; the Lynx
// hover model agrees with a published linear model; hover and forward-flight modes are plausible.
#include "vehicle/linearize.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <complex>
#include <vector>

#include "test_support.hpp"

namespace helix::vehicle {
namespace {

Eigen::Matrix<double, 8, 1> rates(const VehicleParams& p, const State<double>& x,
                                  const Controls<double>& u) {
  const Derivative<double> d =
      evaluate(p, x, u, Environment{}, static_cast<Outputs<double>*>(nullptr));
  Eigen::Matrix<double, 8, 1> f;
  f << d.v_body_dot, d.omega_body_dot, d.attitude_dot.phi, d.attitude_dot.theta;
  return f;
}

void perturb_state(State<double>& x, int i, double h) {
  if (i < 3)
    x.v_body(i) += h;
  else if (i < 6)
    x.omega_body(i - 3) += h;
  else if (i == 6)
    x.attitude.phi += h;
  else
    x.attitude.theta += h;
}

void perturb_control(Controls<double>& u, int i, double h) {
  double* c[4] = {&u.a1, &u.b1, &u.theta0_mr, &u.theta0_tr};
  *c[i] += h;
}

void check_against_fd(const VehicleParams& p, const TrimResult& t) {
  const LinearModel lm = linearize(p, t);
  for (int j = 0; j < 12; ++j) {
    const double h = 1e-5;
    auto central = [&](double hh) {
      State<double> xp = t.state, xm = t.state;
      Controls<double> up = t.controls, um = t.controls;
      if (j < 8) {
        perturb_state(xp, j, hh);
        perturb_state(xm, j, -hh);
      } else {
        perturb_control(up, j - 8, hh);
        perturb_control(um, j - 8, -hh);
      }
      return ((rates(p, xp, up) - rates(p, xm, um)) / (2 * hh)).eval();
    };
    const Eigen::Matrix<double, 8, 1> fd = central(h);
    for (int i = 0; i < 8; ++i) {
      const double exact = j < 8 ? lm.a(i, j) : lm.b(i, j - 8);
      const double row = std::max(lm.a.row(i).cwiseAbs().maxCoeff(), 1e-9);
      EXPECT_NEAR(exact, fd(i), 1e-6 * std::max(std::abs(exact), 1e-2 * row))
          << "V " << t.condition.speed << " row " << i << " col " << j;
    }
  }
}

TEST(Linearize, MatricesEqualFiniteDifferences) {
  for (double v : {0.0, 20.0, 40.0, 70.0}) {
    const TrimResult t = trim(test::lynx(), FlightCondition{v, 0.0, 0.0, 0.0, 0.0});
    ASSERT_TRUE(t.ok());
    check_against_fd(test::lynx(), t);
  }
  const TrimResult turn = trim(test::lynx(), FlightCondition{30.0, 3.0, 0.2, 500.0, 0.0});
  ASSERT_TRUE(turn.ok());
  check_against_fd(test::lynx(), turn);
}

const Mode* find(const LinearModel& lm, const std::string& name) {
  for (const Mode& m : lm.modes) {
    if (m.name == name) return &m;
  }
  return nullptr;
}

TEST(Linearize, LynxHoverModes) {
  const VehicleParams& p = test::lynx();
  const TrimResult t = trim(p, FlightCondition{});
  const LinearModel lm = linearize(p, t);
  const Mode* roll = find(lm, "roll subsidence");
  const Mode* heave = find(lm, "heave subsidence");
  const Mode* pitch = find(lm, "pitch subsidence");
  ASSERT_TRUE(roll && heave && pitch);
  // Stiff hingeless rotor: fast roll subsidence, ~-10 /s order (Padfield's Lynx hover).
  EXPECT_LT(roll->eigenvalue.real(), -5.0);
  EXPECT_GT(roll->eigenvalue.real(), -20.0);
  // Heave subsidence ~ Z_w of hover momentum/blade-element theory:
  // Z_w = -rho A Omega R (2 s a lambda0 / (16 lambda0 + s a)) / m (Padfield ch. 4).
  const MainRotorParams& m = p.main_rotor;
  const double sa = m.solidity() * m.lift_slope;
  const double lam = t.outputs.lambda0_mr;
  const double zw =
      -1.225 * m.disc_area() * m.tip_speed() * (2 * sa * lam / (16 * lam + sa)) / p.mass;
  EXPECT_NEAR(heave->eigenvalue.real(), zw, 0.15 * std::abs(zw));
  EXPECT_NEAR(lm.a(2, 2), zw, 0.1 * std::abs(zw));
  // Hover oscillations: low frequency (0.2-1 rad/s), the pitch one unstable (Padfield ch. 4).
  const Mode* hp = find(lm, "hover pitch oscillation");
  const Mode* hr = find(lm, "hover roll oscillation");
  ASSERT_TRUE(hp && hr);
  EXPECT_GT(hp->eigenvalue.real(), 0.0);
  EXPECT_GT(std::abs(hp->eigenvalue.imag()), 0.2);
  EXPECT_LT(std::abs(hp->eigenvalue.imag()), 1.0);
  EXPECT_LT(std::abs(hr->eigenvalue.imag()), 1.0);
}

TEST(Linearize, LynxForwardFlightModes) {
  const VehicleParams& p = test::lynx();
  const LinearModel lm = linearize(p, trim(p, FlightCondition{40.0, 0.0, 0.0, 0.0, 0.0}));
  const Mode* dutch = find(lm, "dutch roll");
  const Mode* phugoid = find(lm, "phugoid");
  const Mode* roll = find(lm, "roll subsidence");
  const Mode* spiral = find(lm, "spiral");
  ASSERT_TRUE(dutch && phugoid && roll && spiral);
  EXPECT_LT(dutch->eigenvalue.real(), 0.0);
  EXPECT_GT(std::abs(dutch->eigenvalue.imag()), 1.0);
  // Phugoid: period of the order of 2 pi V / (sqrt(2) g) (Lanchester), long compared with 10 s.
  const double lanchester = std::sqrt(2.0) * 9.80665 / 40.0;
  EXPECT_NEAR(std::abs(phugoid->eigenvalue.imag()), lanchester, 0.5 * lanchester);
  EXPECT_LT(std::abs(spiral->eigenvalue.real()), 0.2);
  // Derivative signs: speed stability M_u > 0, pitch damping M_q < 0, yaw damping N_r < 0.
  EXPECT_GT(lm.a(4, 0), 0.0);
  EXPECT_LT(lm.a(4, 4), 0.0);
  EXPECT_LT(lm.a(5, 5), 0.0);
}

// Published linear model of the Lynx in hover: Skogestad & Postlethwaite, Multivariable Feedback
// Control (2nd ed., 2005), as transcribed in the Octave control package, WestlandLynx.m. States
// (theta, phi, p, q, r, u, v, w), velocities in ft/s.
Eigen::Matrix<double, 8, 8> published_lynx_hover() {
  Eigen::Matrix<double, 8, 8> a;
  a << 0, 0, 0, 0.99857378005981, 0.05338427424431, 0, 0, 0,    //
      0, 0, 1.0, -0.00318221934140, 0.05952465534210, 0, 0, 0,  //
      0, 0, -11.5704956054688, -2.54463768005371, -0.0636026263237, 0.10678052902222,
      -0.09491866827011, 0.00710757449269,  //
      0, 0, 0.43935656547546, -1.99818229675293, 0, 0.01665188372135, 0.01846204698086,
      -0.00118747074157,  //
      0, 0, -2.04089546203613, -0.4589991569519, -0.73502779006958, 0.01925575733185,
      -0.00459562242031, 0.00212036073208,  //
      -32.1036071777344, 0, -0.50335502624512, 2.29785919189453, 0, -0.0212158113718,
      -0.02116791903973, 0.01581159234047,  //
      0.10216116905212, 32.0578308105469, -2.34721755981445, -0.50361156463623, 0.83494758605957,
      0.02122657001019, -0.0378797352314, 0.00035400385968,  //
      -1.91097259521484, 1.71382904052734, -0.00400543212891, -0.05741119384766, 0,
      0.01398963481188, -0.00090675335377, -0.29051351547241;
  return a;
}

TEST(Linearize, LynxHoverMatchesThePublishedLinearModel) {
  const Eigen::Matrix<double, 8, 8> ref = published_lynx_hover();
  const double ft = 0.3048;
  const VehicleParams& p = test::lynx();
  const TrimResult t = trim(p, FlightCondition{});
  const LinearModel lm = linearize(p, t);
  // Trim attitude implied by the gravity terms: w_dot/theta = -g sin(theta), w_dot/phi =
  // -g cos(theta) sin(phi) (ft/s^2): theta = 3.4 deg, phi = -3.1 deg.
  EXPECT_NEAR(t.state.attitude.theta, std::asin(-ref(7, 0) / 32.174), 0.5 * M_PI / 180);
  EXPECT_NEAR(t.state.attitude.phi, std::asin(-ref(7, 1) / 32.174), 0.5 * M_PI / 180);
  // Rotor damping and cross-coupling derivatives (ours: rows/cols u v w p q r phi theta).
  EXPECT_NEAR(lm.a(3, 3), ref(2, 2), 0.15 * std::abs(ref(2, 2)));           // L_p
  EXPECT_NEAR(lm.a(3, 4), ref(2, 3), 0.15 * std::abs(ref(2, 3)));           // L_q
  EXPECT_NEAR(lm.a(4, 3), ref(3, 2), 0.15 * std::abs(ref(3, 2)));           // M_p
  EXPECT_NEAR(lm.a(4, 4), ref(3, 3), 0.15 * std::abs(ref(3, 3)));           // M_q
  EXPECT_NEAR(lm.a(2, 2), ref(7, 7), 0.10 * std::abs(ref(7, 7)));           // Z_w
  EXPECT_NEAR(lm.a(0, 0), ref(5, 5), 0.25 * std::abs(ref(5, 5)));           // X_u
  EXPECT_NEAR(lm.a(1, 1), ref(6, 6), 0.25 * std::abs(ref(6, 6)));           // Y_v
  EXPECT_NEAR(lm.a(4, 0), ref(3, 5) / ft, 0.4 * std::abs(ref(3, 5) / ft));  // M_u
  EXPECT_NEAR(lm.a(3, 1), ref(2, 6) / ft, 0.4 * std::abs(ref(2, 6) / ft));  // L_v
  // Eigenvalues: roll and pitch subsidence, heave; an unstable low-frequency oscillation.
  Eigen::EigenSolver<Eigen::Matrix<double, 8, 8>> es(ref);
  std::vector<std::complex<double>> r(es.eigenvalues().data(), es.eigenvalues().data() + 8);
  auto nearest = [&](double re) {
    std::complex<double> best = r[0];
    for (const auto& e : r) {
      if (std::abs(e.imag()) < 1e-9 && std::abs(e.real() - re) < std::abs(best.real() - re))
        best = e;
    }
    return best.real();
  };
  const Mode* roll = find(lm, "roll subsidence");
  const Mode* pitch = find(lm, "pitch subsidence");
  const Mode* heave = find(lm, "heave subsidence");
  ASSERT_TRUE(roll && pitch && heave);
  EXPECT_NEAR(roll->eigenvalue.real(), nearest(-11.5), 0.15 * 11.5);  // ref -11.50
  EXPECT_NEAR(pitch->eigenvalue.real(), nearest(-2.3), 0.2 * 2.3);    // ref -2.30
  EXPECT_NEAR(heave->eigenvalue.real(), nearest(-0.29), 0.1 * 0.29);  // ref -0.292
  double ref_unstable_freq = 0.0;
  for (const auto& e : r) {
    if (e.real() > 0.0) ref_unstable_freq = std::abs(e.imag());
  }
  const Mode* hp = find(lm, "hover pitch oscillation");
  ASSERT_TRUE(hp);
  EXPECT_GT(hp->eigenvalue.real(), 0.0);
  EXPECT_NEAR(std::abs(hp->eigenvalue.imag()), ref_unstable_freq, 0.3 * ref_unstable_freq);
}

}  // namespace
}  // namespace helix::vehicle
