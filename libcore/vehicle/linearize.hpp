// Linearised model about any state and controls (a library trim: trim.state(altitude),
// trim.controls): x_dot = A x + B u for the rigid-body states (u, v, w, p, q, r, phi, theta) and
// controls (A1, B1, theta0_mr, theta0_tr), Jacobians exact from ceres::Jet; eigenvalues and a
// mode classifier by eigenvector content (Padfield ch. 4 names).
#pragma once

#include <Eigen/Core>
#include <array>
#include <complex>
#include <string>
#include <vector>

#include "vehicle/model.hpp"
#include "vehicle/vehicle_params.hpp"

namespace helix::vehicle {

inline constexpr int kLinearStates = 8;
inline constexpr int kLinearControls = 4;

inline constexpr std::array<const char*, kLinearStates> kLinearStateNames = {
    "u", "v", "w", "p", "q", "r", "phi", "theta"};
inline constexpr std::array<const char*, kLinearControls> kLinearControlNames = {
    "A1", "B1", "theta0_mr", "theta0_tr"};

struct Mode {
  std::complex<double> eigenvalue;
  std::string name;
  Eigen::Matrix<std::complex<double>, kLinearStates, 1> vector;
  // Participation factors |v_i w_i| (right x left eigenvector), normalised to sum 1: unit-free.
  Eigen::Matrix<double, kLinearStates, 1> participation;
};

struct LinearModel {
  Eigen::Matrix<double, kLinearStates, kLinearStates> a;
  Eigen::Matrix<double, kLinearStates, kLinearControls> b;
  std::vector<Mode> modes;  // eigenvalues sorted by real part, conjugate pairs adjacent
};

// (u,v,w,p,q,r,phi,theta) of a state.
Eigen::Matrix<double, kLinearStates, 1> linear_state_of(const State<double>& x);

// A = d x_dot / d x, B = d x_dot / d u at (x, u) (psi and position decouple: no wind); the modes
// are named for the flight speed |v_body|. Away from a trim x_dot(x, u) != 0 and A, B are the
// local Jacobians.
LinearModel linearize(const VehicleParams& params, const State<double>& state,
                      const Controls<double>& controls, const Environment& env = {});

// Names a mode from its state participation factors (unit-free) and the flight speed: real
// modes by their dominant state, oscillations by longitudinal vs lateral content.
std::string classify_mode(const std::complex<double>& eigenvalue,
                          const Eigen::Matrix<double, kLinearStates, 1>& participation,
                          double speed);

}  // namespace helix::vehicle
