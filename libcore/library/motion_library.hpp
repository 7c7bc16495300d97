// The motion library of section II-D: trims T_i (eqs 10-20) and maneuvers M_ij (26-30)
// with their describing quantities and sampled histories, and the connectivity queries
// the smoother needs. Plain data: solvers fill it (libcore/primitives), the smoother
// reads it (libcore/smoother), validation.hpp checks it, library_codec.hpp and library_file.hpp
// store it.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "kinematics/euler.hpp"
#include "kinematics/types.hpp"
#include "vehicle/flight_condition.hpp"
#include "vehicle/model.hpp"

namespace helix::library {

using Vec3d = kinematics::Vec3<double>;
using Mat3d = kinematics::Mat3<double>;

// No trim / maneuver: ids start at 1 (idl NO_ID).
inline constexpr std::uint32_t kNoId = 0;

// How a primitive's solve went (both trims and maneuvers).
struct SolverReport {
  bool converged = false;
  int iterations = 0;        // total inner (Ceres / Newton) iterations
  int outer_iterations = 0;  // augmented-Lagrangian outer iterations (maneuvers), 0 for trims
  int grid_elements = 0;     // finite elements of the final grid (maneuvers), 0 for trims
  double residual = 0.0;     // trims: max |residual| of (24); maneuvers: max defect (32-33)
  double constraint_violation = 0.0;  // max violation of equalities and inequalities
  double optimality = 0.0;            // maneuvers: projected-gradient norm of the AL subproblem
  double solve_time = 0.0;            // s, wall clock (reported, never used in a decision)
  bool operator==(const SolverReport&) const = default;
};

// A trim T_i (section II-B): v_body, omega_body, u constant; computed flying North.
struct Trim {
  std::uint32_t id = kNoId;
  std::string name;  // e.g. "level_30", "turn_right_30"
  // The flight condition the trim was solved for (speed, climb rate, turn rate omega_T,
  // altitude, sideslip); the solver meets it, so condition.turn_rate is the trim's omega_T.
  vehicle::FlightCondition condition;
  Vec3d v_body = Vec3d::Zero();                    // m/s, body frame (24c)
  Vec3d omega_body = Vec3d::Zero();                // rad/s, body frame = alpha^T omega_T e3 (24d)
  kinematics::Euler321<double> attitude{0, 0, 0};  // rad, alpha_T (psi = 0: flying North)
  vehicle::Controls<double> controls;              // rad, u_T
  double power_required = 0.0;                     // W
  double load_factor = 1.0;                        // |s_aero| / (m g)
  SolverReport report;

  double turn_rate() const { return condition.turn_rate; }  // rad/s, omega_T, positive right
  double speed() const { return v_body.norm(); }
  Mat3d alpha() const { return kinematics::dcm_from_euler321(attitude); }
  Vec3d v_ned() const { return alpha() * v_body; }    // at psi = 0
  double climb_rate() const { return -v_ned().z(); }  // m/s, positive up
  bool is_straight() const { return turn_rate() == 0.0; }
  bool is_level() const { return condition.climb_rate == 0.0; }
  // The vehicle state flying this trim at `altitude`, over the origin with its heading psi.
  vehicle::State<double> state(double altitude) const;
  bool operator==(const Trim&) const = default;
};

// One sample of a maneuver's history, in the local frame L (start at the origin heading
// North in T_i).
struct ManeuverSample {
  double t = 0.0;                                  // s from the maneuver start
  Vec3d r_local = Vec3d::Zero();                   // m, CG position in L
  Vec3d v_body = Vec3d::Zero();                    // m/s
  Vec3d omega_body = Vec3d::Zero();                // rad/s
  kinematics::Euler321<double> attitude{0, 0, 0};  // rad, relative to L
  vehicle::Controls<double> controls;              // rad
  double load_factor = 1.0;
  bool operator==(const ManeuverSample&) const = default;
};

// The end state of a re-simulation of the maneuver (SUNDIALS CVODE from T_i with the
// solved control history) against the arrival trim T_j.
struct ManeuverVerification {
  bool passed = false;
  double speed_error = 0.0;      // m/s, | |v(Δt)| - |v_Tj| |
  double attitude_error = 0.0;   // rad, max of |φ - φ_Tj|, |θ - θ_Tj|
  double body_rate_error = 0.0;  // rad/s, |ω(Δt) - α(Δt)^T ω_Tj e3|
  double track_error = 0.0;      // rad, |χ(Δt) - Δχ_ij| (wrapped)
  double position_error = 0.0;   // m, |r(Δt) - Δr_ij|
  bool operator==(const ManeuverVerification&) const = default;
};

// A maneuver M_ij (section II-C): the finite-time transition from T_i to T_j.
struct Maneuver {
  std::uint32_t id = kNoId;
  std::string name;                          // e.g. "level_30->turn_right_30"
  std::uint32_t from_trim = kNoId;           // T_i
  std::uint32_t to_trim = kNoId;             // T_j
  double duration = 0.0;                     // s, Δt_ij
  Vec3d delta_r_local = Vec3d::Zero();       // m, Δr_ij in L (27)
  Mat3d delta_rotation = Mat3d::Identity();  // ΔR_ij: α(Δt) = ΔR_ij α_Ti (28)
  double delta_chi = 0.0;                    // rad, Δχ_ij: α(Δt) = R(Δχ_ij e3) α_Tj (29-30)
  double max_load_factor = 1.0;              // over the history
  double n_max = 1.5;                        // the load-factor limit it was solved with
  SolverReport report;
  ManeuverVerification verification;
  std::vector<ManeuverSample> samples;  // t = 0 ... Δt, first = T_i, last = T_j
  bool operator==(const Maneuver&) const = default;
};

// The library: trims and maneuvers of one vehicle. Ids are unique within their kind.
class MotionLibrary {
 public:
  std::string library_id;      // e.g. "lynx-default"
  std::string vehicle_name;    // from the vehicle data file
  std::uint64_t revision = 0;  // +1 on every change
  std::vector<Trim> trims;
  std::vector<Maneuver> maneuvers;

  // nullptr when absent; the first match in storage order when several match. Linear in the
  // library size (bounded; no allocation).
  const Trim* find_trim(std::uint32_t id) const;
  const Trim* find_trim(const std::string& name) const;
  const Maneuver* find_maneuver(std::uint32_t id) const;
  const Maneuver* find_maneuver(std::uint32_t from_trim, std::uint32_t to_trim) const;

  // The straight (turn_rate 0), level trim whose speed is within `tolerance` of `speed`; the
  // closest one when several are (the first on a tie).
  const Trim* find_straight_level(double speed, double tolerance = 1e-6) const;

  // max id + 1 (1 when empty); std::overflow_error when the max id is already UINT32_MAX.
  std::uint32_t next_trim_id() const;      // max id + 1
  std::uint32_t next_maneuver_id() const;  // max id + 1

  // Exact, field by field (double ==: -0.0 == 0.0; NaN is never stored, see validate_library).
  bool operator==(const MotionLibrary&) const = default;
};

}  // namespace helix::library
