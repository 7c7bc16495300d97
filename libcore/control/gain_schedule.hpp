// The gains of a whole motion library (one TrimGain per trim, eq 66), bound to the library's id
// and revision, and the versioned gains file that stores them with the weights they came from.
// Offline: built once per library revision; the controller only reads it.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "control/gain_design.hpp"
#include "library/motion_library.hpp"
#include "vehicle/vehicle_params.hpp"

namespace helix::control {

// The drift and heading compensator (67)-(68): PI on the body-frame position error through B1
// (along b1), A1 (b2) and theta0_mr (b3), and on the track error through theta0_tr, at 1 Hz.
struct CompensatorGains {
  double period = 1.0;  // s, the outer loop's update period
  // Proportional [rad/m], integral [rad/(m s)] and derivative [rad/(m/s)] gains along b1, b2,
  // b3. The derivative term is not in (67): the lateral drift acts through bank and track (a
  // double integrator) and a PI alone cannot damp it. The heading gains are small: at speed
  // the tail rotor mostly makes side-slip, which drifts the vehicle (docs/control.md).
  std::array<double, 3> kp{0.004, 0.004, 0.01};
  std::array<double, 3> ki{0.0005, 0.0002, 0.002};
  std::array<double, 3> kd{0.0, 0.03, 0.0};
  double kp_heading = 0.02;  // rad/rad
  double ki_heading = 0.0;   // rad/(rad s)
  // Bound of each correction (B1, A1, theta0_mr, theta0_tr) [rad]: the anti-windup limit.
  std::array<double, 4> max_correction{0.03, 0.03, 0.03, 0.05};
  bool operator==(const CompensatorGains&) const = default;
};

class GainScheduleError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct GainSchedule {
  std::string library_id;
  std::uint64_t library_revision = 0;
  GainDesignOptions design;      // the weights and design model the gains came from
  CompensatorGains compensator;  // the outer loop's gains, tuned with the weights
  std::vector<TrimGain> gains;   // one per library trim, in library order

  // nullptr when the trim has no entry or no converged gain.
  const TrimGain* find(std::uint32_t trim_id) const;
  int converged() const;
};

// Designs the gain of every trim of `library` (status and reason for those that fail).
GainSchedule design_gain_schedule(const vehicle::VehicleParams& params,
                                  const library::MotionLibrary& library,
                                  const GainDesignOptions& design = {},
                                  const CompensatorGains& compensator = {});

// Gains file (YAML, docs/control.md): format version, library id and revision, weights, design
// options, compensator gains, and per trim its id, status, reason, K, J and J_LQR.
inline constexpr int kGainsFormatVersion = 1;
void save_gain_schedule(const GainSchedule& schedule, const std::string& path);
// Throws GainScheduleError naming the file and field of any problem.
GainSchedule load_gain_schedule(const std::string& path);
// Throws GainScheduleError naming both libraries when `schedule` was made for another
// library id or revision, or a trim of `library` is missing from it.
void check_gains_match(const GainSchedule& schedule, const library::MotionLibrary& library);

}  // namespace helix::control
