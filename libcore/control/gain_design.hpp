// The LQR gains of eq (66), one per library trim: the model linearised at the trim
// (vehicle::linearize), augmented with the servo lag, the outputs y of section IV-B, the cost
// (63) with diagonal W_y, W_u, and the optimal static output feedback of Moerder & Calise from a
// stabilising start. Offline: computed once per library revision (gain_schedule.hpp).
#pragma once

#include <Eigen/Core>
#include <array>
#include <complex>
#include <cstdint>
#include <string>
#include <vector>

#include "control/output_feedback.hpp"
#include "control/tracking_outputs.hpp"
#include "library/motion_library.hpp"
#include "vehicle/model.hpp"
#include "vehicle/vehicle_params.hpp"

namespace helix::control {

inline constexpr int kControls = 4;  // A1, B1, theta0_mr, theta0_tr
// Design-model state: (u, v, w, p, q, r, phi, theta) and the 4 servo positions.
inline constexpr int kDesignStates = 12;
using OutputGain = Eigen::Matrix<double, kControls, kOutputs>;  // u = u* - K (y - y*)

// Diagonal weights of (63): J = int (y - y*)^T W_y (y - y*) + (u - u*)^T W_u (u - u*) dt.
struct TrackingWeights {
  std::array<double, kOutputs> w_y{1.0, 1.0, 1.0, 100.0, 100.0, 400.0, 400.0, 400.0};
  std::array<double, kControls> w_u{2500.0, 2500.0, 2500.0, 2500.0};
  bool operator==(const TrackingWeights&) const = default;
};

struct GainDesignOptions {
  TrackingWeights weights;
  // First-order lag of the design model's servos [s]: the sim's servo time constant 0.05 s plus
  // its one-step transport delay 0.02 s and half the zero-order hold 0.01 s.
  double actuator_time_constant = 0.08;
  // Standard deviations of the initial error over which J is averaged (X = diag(sd^2)):
  // velocities [m/s], rates [rad/s], angles [rad], servo positions [rad].
  double sd_velocity = 1.0, sd_rate = 0.05, sd_angle = 0.05, sd_servo = 0.01;
  vehicle::Environment environment;
  OutputFeedbackOptions output_feedback;
};

struct TrimGain {
  std::uint32_t trim_id = library::kNoId;
  OutputFeedbackResult::Status status = OutputFeedbackResult::Status::kBadInput;
  std::string reason;  // empty when ok()
  OutputGain k = OutputGain::Zero();
  double cost = 0.0;      // J(K) = tr(P X) of the output feedback
  double lqr_cost = 0.0;  // J of full-state LQR on the design model: the lower bound
  int iterations = 0;     // Moerder-Calise iterations
  std::vector<std::complex<double>> open_loop;    // eigenvalues of the design model
  std::vector<std::complex<double>> closed_loop;  // of A - B K C
  bool ok() const { return status == OutputFeedbackResult::Status::kConverged; }
};

// The design model at a trim: A (12 x 12), B (12 x 4), C (8 x 12), Q = C^T W_y C, R = W_u, X.
struct DesignModel {
  Eigen::MatrixXd a, b, c, q, r, x0;
};
DesignModel design_model(const vehicle::VehicleParams& params, const library::Trim& trim,
                         const GainDesignOptions& options);

// C = dy/dx at the trim (8 x 8 in (u, v, w, p, q, r, phi, theta)), exact (ceres::Jet).
Eigen::Matrix<double, kOutputs, 8> output_jacobian(const library::Trim& trim);

// The gain of one trim: LQR on the design model, its gain mapped through C's pseudo-inverse as
// the start (else the LQR gain of the model without servos), then Moerder-Calise. A trim
// without a converged, stabilising output gain gets status and reason and no gain.
TrimGain design_trim_gain(const vehicle::VehicleParams& params, const library::Trim& trim,
                          const GainDesignOptions& options = {});

}  // namespace helix::control
