// CVODE (SUNDIALS 6.4) re-simulation of a maneuver with the transcription's control history.
#include "primitives/verification.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>

#include "kinematics/angle.hpp"
#include "kinematics/euler.hpp"
#include "kinematics/track.hpp"
#include "primitives/dynamics_jacobian.hpp"

namespace helix::primitives {
namespace {

struct Rhs {
  const vehicle::VehicleParams* params;
  vehicle::Environment env;
  const Grid* grid;
};

int cvode_rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* user) {
  const Rhs& r = *static_cast<const Rhs*>(user);
  StateVec z;
  const sunrealtype* yv = N_VGetArrayPointer(y);
  for (int i = 0; i < kNx; ++i) z(i) = yv[i];
  const vehicle::Controls<double> u = control_at(*r.grid, t);
  z(ix::kU) = u.a1;
  z(ix::kU + 1) = u.b1;
  z(ix::kU + 2) = u.theta0_mr;
  z(ix::kU + 3) = u.theta0_tr;
  const RhsVec f = primitives::rhs(*r.params, r.env, z, nullptr);
  sunrealtype* d = N_VGetArrayPointer(ydot);
  for (int i = 0; i < kNx; ++i) d[i] = f(i);
  return f.allFinite() ? 0 : 1;
}

// Owns the SUNDIALS objects of one integration.
class Integrator {
 public:
  Integrator() { SUNContext_Create(nullptr, &ctx_); }
  ~Integrator() {
    if (mem_ != nullptr) CVodeFree(&mem_);
    if (ls_ != nullptr) SUNLinSolFree(ls_);
    if (a_ != nullptr) SUNMatDestroy(a_);
    if (y_ != nullptr) N_VDestroy(y_);
    SUNContext_Free(&ctx_);
  }
  Integrator(const Integrator&) = delete;
  Integrator& operator=(const Integrator&) = delete;

  // Integrates from y0 over [0, t_end]; false on a CVODE failure.
  bool run(Rhs* rhs, const Eigen::Matrix<double, kNx, 1>& y0, double t_end, double rtol,
           double atol, Eigen::Matrix<double, kNx, 1>* y_end) {
    y_ = N_VNew_Serial(kNx, ctx_);
    for (int i = 0; i < kNx; ++i) NV_Ith_S(y_, i) = y0(i);
    mem_ = CVodeCreate(CV_BDF, ctx_);
    if (mem_ == nullptr || CVodeInit(mem_, cvode_rhs, 0.0, y_) != CV_SUCCESS) return false;
    CVodeSStolerances(mem_, rtol, atol);
    CVodeSetUserData(mem_, rhs);
    CVodeSetMaxNumSteps(mem_, 200000);
    CVodeSetStopTime(mem_, t_end);
    a_ = SUNDenseMatrix(kNx, kNx, ctx_);
    ls_ = SUNLinSol_Dense(y_, a_, ctx_);
    if (CVodeSetLinearSolver(mem_, ls_, a_) != CV_SUCCESS) return false;
    sunrealtype t = 0.0;
    if (CVode(mem_, t_end, y_, &t, CV_NORMAL) < 0) return false;
    for (int i = 0; i < kNx; ++i) (*y_end)(i) = NV_Ith_S(y_, i);
    return true;
  }

 private:
  SUNContext ctx_ = nullptr;
  void* mem_ = nullptr;
  N_Vector y_ = nullptr;
  SUNMatrix a_ = nullptr;
  SUNLinearSolver ls_ = nullptr;
};

}  // namespace

library::ManeuverVerification verify_maneuver(const vehicle::VehicleParams& params,
                                              const vehicle::Environment& env, const Grid& grid,
                                              const library::Trim& to,
                                              const library::Maneuver& maneuver,
                                              const VerificationOptions& options,
                                              Eigen::Matrix<double, kNx, 1>* end_state) {
  library::ManeuverVerification v;
  Rhs rhs{&params, env, &grid};
  const Eigen::Matrix<double, kNx, 1> y0 = grid.x.front().head<kNx>();
  Eigen::Matrix<double, kNx, 1> y = y0;
  Integrator integrator;
  if (!integrator.run(&rhs, y0, grid.duration, options.relative_tolerance,
                      options.absolute_tolerance, &y)) {
    v.passed = false;
    v.speed_error = v.attitude_error = v.body_rate_error = v.track_error = v.position_error =
        INFINITY;
    return v;
  }
  if (end_state != nullptr) *end_state = y;
  const vehicle::State<double> end = vehicle::unpack_state(y.data());
  const kinematics::Vec3<double>& vb = end.v_body;
  const kinematics::Vec3<double>& wb = end.omega_body;
  const kinematics::Mat3<double> alpha = end.alpha();
  v.speed_error = std::abs(vb.norm() - to.v_body.norm());
  v.attitude_error = std::max(std::abs(end.attitude.phi - to.attitude.phi),
                              std::abs(end.attitude.theta - to.attitude.theta));
  // (26m): omega(Delta t) = alpha(Delta t)^T omega_Tj e3.
  v.body_rate_error =
      (wb - alpha.transpose() * kinematics::Vec3<double>(0, 0, to.turn_rate())).norm();
  const kinematics::Vec3<double> v_ned = alpha * vb;
  const kinematics::Vec3<double> v_to = to.v_ned();
  const bool has_track =
      std::hypot(v_ned.x(), v_ned.y()) > 1.0 && std::hypot(v_to.x(), v_to.y()) > 1.0;
  // The arrival trim flies North (chi_Tj = 0), so chi(Delta t) should equal Delta chi (29-30).
  v.track_error =
      has_track
          ? std::abs(kinematics::wrap_angle(kinematics::track_angle(v_ned) -
                                            kinematics::track_angle(v_to) - maneuver.delta_chi))
          : 0.0;
  const kinematics::Vec3<double> r0 = y0.segment<3>(ix::kR);
  v.position_error = (y.segment<3>(ix::kR) - r0 - maneuver.delta_r_local).norm();
  const VerificationTolerances& tol = options.tolerances;
  v.passed = v.speed_error <= tol.speed && v.attitude_error <= tol.attitude &&
             v.body_rate_error <= tol.body_rate && v.track_error <= tol.track &&
             v.position_error <= tol.position;
  return v;
}

}  // namespace helix::primitives
