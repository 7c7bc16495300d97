// Model checks against independent references: hover and axial-climb momentum theory, the
// closed-form hover blade-element/momentum solution, rotational equivariance of the isolated
// rotor, mirror symmetry of the airframe, and finiteness over the flight envelope.
#include "vehicle/model.hpp"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "test_support.hpp"
#include "vehicle/trim.hpp"

namespace helix::vehicle {
namespace {

using V3 = Eigen::Vector3d;

TEST(Model, HoverTrimMatchesMomentumTheory) {
  const VehicleParams& p = test::lynx();
  const TrimResult t = trim(p, FlightCondition{});
  ASSERT_TRUE(t.ok()) << t.reason;
  const MainRotorParams& m = p.main_rotor;
  const double rho = 1.225;
  const double area = M_PI * m.radius * m.radius;
  const double w = p.mass * 9.80665;
  // Thrust balances the weight (no download modelled; small tilt of the thrust vector).
  EXPECT_NEAR(t.outputs.thrust_mr, w, 0.05 * w);
  const double thrust = t.outputs.thrust_mr;
  const double v_i = std::sqrt(thrust / (2 * rho * area));
  EXPECT_NEAR(t.outputs.lambda0_mr * m.tip_speed(), v_i, 0.05 * v_i);
  // Power = induced (T v_i) + profile (rho A (Omega R)^3 sigma delta / 8).
  const double sigma = m.blades * m.chord / (M_PI * m.radius);
  const double ct = thrust / (rho * area * std::pow(m.tip_speed(), 2));
  const double delta = m.delta0 + m.delta2 * ct * ct;
  const double p_ref = thrust * v_i + rho * area * std::pow(m.tip_speed(), 3) * sigma * delta / 8;
  EXPECT_NEAR(t.outputs.power_mr, p_ref, 0.05 * p_ref);
}

// Isolated main rotor, no shaft tilt, hub at the CG.
MainRotorParams bare_rotor() {
  MainRotorParams m = test::lynx().main_rotor;
  m.shaft_tilt = 0.0;
  m.hub_body.setZero();
  return m;
}

TEST(Model, HoverBladeElementMomentumClosedForm) {
  // CT = (s a / 2)(th0/3 + tw/4 - lambda/2) = 2 lambda^2, solved as a quadratic.
  const MainRotorParams m = bare_rotor();
  const double sa = m.solidity() * m.lift_slope;
  for (double th0 : {0.15, 0.2, 0.3}) {
    const MainRotorLoads<double> r =
        main_rotor_loads(m, 1.225, V3::Zero().eval(), V3::Zero().eval(), 0.0, 0.0, th0);
    const double ts = th0 / 3 + m.twist / 4;
    const double lambda = (-sa / 2 + std::sqrt(sa * sa / 4 + 16 * sa * ts)) / 8;
    EXPECT_NEAR(r.lambda0, lambda, 1e-10);
    EXPECT_NEAR(r.ct, 2 * lambda * lambda, 1e-10);
    // Coning (Padfield): beta0 = gamma / (8 lb2) (th0 + 4/5 tw - 4/3 lambda).
    const double g = m.lock_number(1.225);
    const double b0 = g / (8 * m.flap_frequency_sq()) * (th0 + 0.8 * m.twist - 4.0 / 3.0 * lambda);
    EXPECT_NEAR(r.beta0, b0, 1e-10);
    EXPECT_NEAR(r.beta1c, 0.0, 1e-14);
    EXPECT_NEAR(r.beta1s, 0.0, 1e-14);
  }
}

TEST(Model, AxialClimbAndDescentFollowMomentumTheory) {
  const MainRotorParams m = bare_rotor();
  const double area = M_PI * m.radius * m.radius;
  for (double vc : {10.0, 5.0, -3.0, -6.0}) {  // positive climbing
    const MainRotorLoads<double> r =
        main_rotor_loads(m, 1.225, V3(0, 0, -vc), V3::Zero().eval(), 0.0, 0.0, 0.2);
    const double vi = r.lambda0 * m.tip_speed();
    // Momentum: T = 2 rho A v_i (v_i + V_c), on the normal working-state branch.
    EXPECT_NEAR(2 * 1.225 * area * vi * (vi + vc), r.thrust, 1e-8 * r.thrust) << vc;
    EXPECT_GT(vi + vc, 0.0);
  }
}

TEST(Model, ForwardFlightInflowSatisfiesGlauert) {
  const MainRotorParams m = bare_rotor();
  const double area = M_PI * m.radius * m.radius;
  for (double u : {10.0, 40.0, 80.0}) {
    const V3 v(u, 2.0, 1.5);
    const MainRotorLoads<double> r =
        main_rotor_loads(m, 1.0, v, V3(0.05, -0.02, 0.1), 0.01, 0.03, 0.18);
    // The yaw rate 0.1 rad/s slows the rotor relative to the air: tip speed (Omega - r) R.
    const double vi = r.lambda0 * (m.omega - 0.1) * m.radius;
    const double vtot = std::sqrt(u * u + 4.0 + std::pow(vi - 1.5, 2));
    EXPECT_NEAR(2 * 1.0 * area * vi * vtot, r.thrust, 1e-8 * std::abs(r.thrust)) << u;
  }
}

TEST(Model, IsolatedRotorIsEquivariantUnderRotationAboutTheShaft) {
  // Turning velocity, rates and cyclic by d about the shaft turns the disc tilt and the in-plane
  // loads by d and leaves thrust and torque unchanged (no shaft tilt, hub at the origin).
  const MainRotorParams m = bare_rotor();
  const V3 v(25.0, 4.0, 2.0);
  const V3 w(0.1, -0.05, 0.0);
  const double a1 = 0.02, b1 = 0.05, th0 = 0.2;
  const MainRotorLoads<double> r0 = main_rotor_loads(m, 1.225, v, w, a1, b1, th0);
  for (double d : {0.3, 1.7, -2.5}) {
    const Eigen::Matrix3d rz = Eigen::AngleAxisd(d, V3::UnitZ()).toRotationMatrix();
    // Cyclic (th1c, th1s) = (-a1, -b1) transforms as th1c' = th1c cos d + th1s sin d, ...
    const double th1c = -a1 * std::cos(d) - b1 * std::sin(d);
    const double th1s = -b1 * std::cos(d) + a1 * std::sin(d);
    const MainRotorLoads<double> r =
        main_rotor_loads(m, 1.225, (rz * v).eval(), (rz * w).eval(), -th1c, -th1s, th0);
    EXPECT_NEAR(r.thrust, r0.thrust, 1e-9 * r0.thrust);
    EXPECT_NEAR(r.torque, r0.torque, 1e-9 * r0.torque);
    EXPECT_NEAR(r.beta0, r0.beta0, 1e-12);
    EXPECT_NEAR(r.beta1c, r0.beta1c * std::cos(d) + r0.beta1s * std::sin(d), 1e-12);
    EXPECT_NEAR(r.beta1s, r0.beta1s * std::cos(d) - r0.beta1c * std::sin(d), 1e-12);
    const V3 f = rz * r0.force_body;
    const V3 mo = rz * r0.moment_body;
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(r.force_body(i), f(i), 1e-8 * r0.thrust);
      EXPECT_NEAR(r.moment_body(i), mo(i), 1e-8 * r0.torque);
    }
  }
}

TEST(Model, AirframeIsMirrorSymmetric) {
  // Fuselage, tailplane and fin of the Lynx are symmetric about the x-z plane: (v, p, r) ->
  // -(v, p, r) flips Y, L, N and keeps X, Z, M.
  const VehicleParams& p = test::lynx();
  const V3 v(30.0, 6.0, 3.0);
  const V3 w(0.2, 0.1, -0.15);
  const V3 vm(v.x(), -v.y(), v.z());
  const V3 wm(-w.x(), w.y(), -w.z());
  auto total = [&](const V3& vv, const V3& ww, V3& f, V3& mo) {
    const FuselageLoads<double> fu = fuselage_loads(p.fuselage, 1.225, vv, ww);
    const SurfaceLoads<double> tp = tailplane_loads(p.tailplane, 1.225, vv, ww, 2.0);
    const SurfaceLoads<double> fn = fin_loads(p.fin, 1.225, vv, ww);
    f = fu.force_body + tp.force_body + fn.force_body;
    mo = fu.moment_body + tp.moment_body + fn.moment_body;
  };
  V3 f, mo, fm, mm;
  total(v, w, f, mo);
  total(vm, wm, fm, mm);
  const double sf = f.norm(), sm = mo.norm();
  EXPECT_GT(std::abs(f.y()), 1.0);
  EXPECT_NEAR(fm.x(), f.x(), 1e-10 * sf);
  EXPECT_NEAR(fm.y(), -f.y(), 1e-10 * sf);
  EXPECT_NEAR(fm.z(), f.z(), 1e-10 * sf);
  EXPECT_NEAR(mm.x(), -mo.x(), 1e-10 * sm);
  EXPECT_NEAR(mm.y(), mo.y(), 1e-10 * sm);
  EXPECT_NEAR(mm.z(), -mo.z(), 1e-10 * sm);
}

TEST(Model, TailRotorDelta3ReducesThrustSensitivity) {
  // With k3 < 0, flap-up reduces pitch: thrust per unit collective is lower than without it.
  TailRotorParams t = test::lynx().tail_rotor;
  const V3 z = V3::Zero();
  auto slope = [&](const TailRotorParams& tp) {
    const double h = 1e-4;
    return (tail_rotor_loads(tp, 35.63, 1.225, z, z, 0.15 + h).thrust -
            tail_rotor_loads(tp, 35.63, 1.225, z, z, 0.15 - h).thrust) /
           (2 * h);
  };
  const double with = slope(t);
  t.k3 = 0.0;
  const double without = slope(t);
  EXPECT_GT(with, 0.0);
  EXPECT_LT(with, without);
}

TEST(Model, IsaDensity) {
  EXPECT_NEAR(isa_density(0.0), 1.225, 1e-12);
  EXPECT_NEAR(isa_density(1000.0), 1.1117, 1e-3);  // ISA table
  EXPECT_NEAR(isa_density(3000.0), 0.9091, 1e-3);
}

template <class T>
bool all_finite(const Derivative<T>& d, const Outputs<T>& o) {
  auto fin = [](const T& x) {
    if constexpr (std::is_same_v<T, double>) {
      return std::isfinite(x);
    } else {
      return ceres::isfinite(x);
    }
  };
  bool ok = true;
  for (int i = 0; i < 3; ++i) {
    ok = ok && fin(d.v_body_dot(i)) && fin(d.omega_body_dot(i)) && fin(d.r_ned_dot(i));
  }
  ok = ok && fin(d.attitude_dot.phi) && fin(d.attitude_dot.theta) && fin(d.attitude_dot.psi);
  ok = ok && fin(o.load_factor) && fin(o.power_required) && fin(o.lambda0_mr) && fin(o.beta1c) &&
       fin(o.sideslip) && fin(o.incidence) && fin(o.advance_ratio);
  return ok;
}

TEST(Model, FiniteOverTheEnvelope) {
  // Speed 0-80 m/s, climb +-10 m/s, turn rate +-0.3 rad/s, every control at its limits, with
  // value and derivatives (Jet) finite; both vehicles.
  using Jet = ceres::Jet<double, 4>;
  int count = 0;
  for (const VehicleParams* p : {&test::lynx(), &test::uh60a()}) {
    for (double speed = 0.0; speed <= 80.0; speed += 10.0) {
      for (double climb : {-10.0, 0.0, 10.0}) {
        for (double turn : {-0.3, 0.0, 0.3}) {
          for (int corner = 0; corner < 16; ++corner) {
            State<Jet> x;
            const double vh = std::sqrt(std::max(speed * speed - climb * climb, 0.0));
            x.v_body = Eigen::Matrix<Jet, 3, 1>(Jet(vh), Jet(0.0), Jet(-climb));
            x.omega_body = Eigen::Matrix<Jet, 3, 1>(Jet(0.0), Jet(0.0), Jet(turn));
            x.attitude.theta = Jet(-0.05);
            x.attitude.phi = Jet(turn * 0.5);
            x.r_ned.z() = Jet(-500.0);
            Controls<Jet> u;
            const auto& lim = p->limits;
            auto pick = [&](int i) {
              return Jet((corner >> i) & 1 ? lim.max[static_cast<std::size_t>(i)]
                                           : lim.min[static_cast<std::size_t>(i)],
                         i);
            };
            u.a1 = pick(0);
            u.b1 = pick(1);
            u.theta0_mr = pick(2);
            u.theta0_tr = pick(3);
            Outputs<Jet> o;
            const Derivative<Jet> d = evaluate(*p, x, u, Environment{}, &o);
            EXPECT_TRUE(all_finite(d, o)) << p->name << " V " << speed << " climb " << climb
                                          << " turn " << turn << " corner " << corner;
            ++count;
          }
        }
      }
    }
  }
  EXPECT_EQ(count, 2 * 9 * 3 * 3 * 16);
}

}  // namespace
}  // namespace helix::vehicle
