#include "control/gain_design.hpp"

#include <ceres/jet.h>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include "control/lqr.hpp"
#include "control/lyapunov.hpp"
#include "vehicle/linearize.hpp"

namespace helix::control {
namespace {

constexpr int kRigid = vehicle::kLinearStates;  // 8

std::vector<std::complex<double>> eigenvalues(const Eigen::MatrixXd& a) {
  const Eigen::EigenSolver<Eigen::MatrixXd> es(a, false);
  std::vector<std::complex<double>> out;
  for (Eigen::Index i = 0; i < a.rows(); ++i) out.push_back(es.eigenvalues()(i));
  return out;
}

}  // namespace

Eigen::Matrix<double, kOutputs, 8> output_jacobian(const library::Trim& trim) {
  using Jet = ceres::Jet<double, kRigid>;
  const kinematics::Vec3<double> d = speed_direction(trim.v_body);
  kinematics::Vec3<Jet> v, w;
  for (int i = 0; i < 3; ++i) {
    v(i) = Jet(trim.v_body(i), i);
    w(i) = Jet(trim.omega_body(i), 3 + i);
  }
  const kinematics::Euler321<Jet> att{Jet(trim.attitude.psi), Jet(trim.attitude.theta, 7),
                                      Jet(trim.attitude.phi, 6)};
  const Eigen::Matrix<Jet, kOutputs, 1> y = tracking_outputs(v, w, att, d);
  Eigen::Matrix<double, kOutputs, 8> c;
  for (int i = 0; i < kOutputs; ++i) c.row(i) = y(i).v.transpose();
  return c;
}

DesignModel design_model(const vehicle::VehicleParams& params, const library::Trim& trim,
                         const GainDesignOptions& options) {
  const vehicle::LinearModel lm = vehicle::linearize(params, trim.state(trim.condition.altitude),
                                                     trim.controls, options.environment);
  const double tau = options.actuator_time_constant;
  DesignModel m;
  m.a = Eigen::MatrixXd::Zero(kDesignStates, kDesignStates);
  m.a.topLeftCorner(kRigid, kRigid) = lm.a;
  m.a.topRightCorner(kRigid, kControls) = lm.b;
  m.a.bottomRightCorner(kControls, kControls) = -Eigen::MatrixXd::Identity(4, 4) / tau;
  m.b = Eigen::MatrixXd::Zero(kDesignStates, kControls);
  m.b.bottomRows(kControls) = Eigen::MatrixXd::Identity(4, 4) / tau;
  m.c = Eigen::MatrixXd::Zero(kOutputs, kDesignStates);
  m.c.leftCols(kRigid) = output_jacobian(trim);
  const Eigen::Map<const Eigen::Matrix<double, kOutputs, 1>> w_y(options.weights.w_y.data());
  const Eigen::Map<const Eigen::Matrix<double, kControls, 1>> w_u(options.weights.w_u.data());
  m.q = m.c.transpose() * w_y.asDiagonal() * m.c;
  m.r = w_u.asDiagonal();
  Eigen::Matrix<double, kDesignStates, 1> sd;
  sd << Eigen::Vector3d::Constant(options.sd_velocity), Eigen::Vector3d::Constant(options.sd_rate),
      Eigen::Vector2d::Constant(options.sd_angle), Eigen::Vector4d::Constant(options.sd_servo);
  m.x0 = sd.array().square().matrix().asDiagonal();
  return m;
}

TrimGain design_trim_gain(const vehicle::VehicleParams& params, const library::Trim& trim,
                          const GainDesignOptions& options) {
  TrimGain g;
  g.trim_id = trim.id;
  const DesignModel m = design_model(params, trim, options);
  g.open_loop = eigenvalues(m.a);
  const LqrResult full = lqr(m.a, m.b, m.q, m.r);
  if (!full.ok()) {
    g.reason = "trim " + trim.name + ": " + full.reason;
    return g;
  }
  g.lqr_cost = (full.p * m.x0).trace();
  // Start 1: the LQR gain through C's pseudo-inverse (drops the servo-state feedback).
  const Eigen::MatrixXd c_pinv = m.c.completeOrthogonalDecomposition().pseudoInverse();
  Eigen::MatrixXd k0 = full.k * c_pinv;
  if (!is_hurwitz(m.a - m.b * k0 * m.c)) {
    // Start 2: the LQR gain of the model without servos, where C is square.
    const Eigen::MatrixXd a8 = m.a.topLeftCorner(kRigid, kRigid);
    const Eigen::MatrixXd b8 = m.a.topRightCorner(kRigid, kControls);
    const Eigen::MatrixXd c8 = m.c.leftCols(kRigid);
    const LqrResult rigid = lqr(a8, b8, m.q.topLeftCorner(kRigid, kRigid), m.r);
    if (rigid.ok()) k0 = rigid.k * c8.completeOrthogonalDecomposition().pseudoInverse();
  }
  const OutputFeedbackResult of =
      solve_output_feedback(m.a, m.b, m.c, m.q, m.r, m.x0, k0, options.output_feedback);
  g.status = of.status;
  g.iterations = of.iterations;
  g.cost = of.cost;
  g.closed_loop = of.closed_loop_eigenvalues;
  if (!of.ok()) {
    g.reason = "trim " + trim.name + ": " + of.reason;
    return g;
  }
  g.k = of.k;
  return g;
}

}  // namespace helix::control
