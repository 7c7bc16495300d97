#include "library_convert.hpp"

#include <stdexcept>
#include <string>
#include <vector>

#include "common_convert.hpp"
#include "library/validation.hpp"

namespace helix::convert {

namespace {

// The overloads below would hide those of helix::convert (common_convert.hpp, the header).
using convert::from_idl;
using convert::to_idl;

helix::ManeuverVerification to_idl(const library::ManeuverVerification& v) {
  helix::ManeuverVerification out;
  out.passed(v.passed);
  out.speed_error(v.speed_error);
  out.attitude_error(v.attitude_error);
  out.body_rate_error(v.body_rate_error);
  out.track_error(v.track_error);
  out.position_error(v.position_error);
  return out;
}

library::ManeuverVerification from_idl(const helix::ManeuverVerification& v) {
  library::ManeuverVerification out;
  out.passed = v.passed();
  out.speed_error = v.speed_error();
  out.attitude_error = v.attitude_error();
  out.body_rate_error = v.body_rate_error();
  out.track_error = v.track_error();
  out.position_error = v.position_error();
  return out;
}

helix::TrimPrimitive to_idl(const library::Trim& t) {
  helix::TrimPrimitive out;
  out.id(t.id);
  out.name(t.name);
  out.condition(to_idl(t.condition));
  out.v_body(to_idl(t.v_body));
  out.omega_body(to_idl(t.omega_body));
  out.v_ned(to_idl(t.v_ned()));
  out.attitude(to_idl(t.attitude));
  out.controls(to_idl(t.controls));
  out.power_required(t.power_required);
  out.load_factor(t.load_factor);
  out.solver(to_idl(t.report));
  return out;
}

library::Trim from_idl(const helix::TrimPrimitive& t) {
  library::Trim out;
  out.id = t.id();
  out.name = t.name().to_string();
  out.condition = from_idl(t.condition());
  out.v_body = from_idl(t.v_body());
  out.omega_body = from_idl(t.omega_body());
  out.attitude = from_idl(t.attitude());
  out.controls = from_idl(t.controls());
  out.power_required = t.power_required();
  out.load_factor = t.load_factor();
  out.report = from_idl(t.solver());
  return out;
}

helix::ManeuverSample to_idl(const library::ManeuverSample& s) {
  helix::ManeuverSample out;
  out.t(s.t);
  out.r_local(to_idl(s.r_local));
  out.v_body(to_idl(s.v_body));
  out.omega_body(to_idl(s.omega_body));
  out.attitude(to_idl(s.attitude));
  out.controls(to_idl(s.controls));
  out.load_factor(s.load_factor);
  return out;
}

library::ManeuverSample from_idl(const helix::ManeuverSample& s) {
  library::ManeuverSample out;
  out.t = s.t();
  out.r_local = from_idl(s.r_local());
  out.v_body = from_idl(s.v_body());
  out.omega_body = from_idl(s.omega_body());
  out.attitude = from_idl(s.attitude());
  out.controls = from_idl(s.controls());
  out.load_factor = s.load_factor();
  return out;
}

helix::ManeuverPrimitive to_idl(const library::Maneuver& m) {
  helix::ManeuverPrimitive out;
  out.id(m.id);
  out.name(m.name);
  out.from_trim_id(m.from_trim);
  out.to_trim_id(m.to_trim);
  out.duration(m.duration);
  out.delta_r_local(to_idl(m.delta_r_local));
  out.delta_rotation(to_idl(m.delta_rotation));
  out.delta_chi(m.delta_chi);
  out.n_max(m.n_max);
  out.max_load_factor(m.max_load_factor);
  out.solver(to_idl(m.report));
  out.verification(to_idl(m.verification));
  out.samples().reserve(m.samples.size());
  for (const auto& s : m.samples) {
    out.samples().push_back(to_idl(s));
  }
  return out;
}

library::Maneuver from_idl(const helix::ManeuverPrimitive& m) {
  library::Maneuver out;
  out.id = m.id();
  out.name = m.name().to_string();
  out.from_trim = m.from_trim_id();
  out.to_trim = m.to_trim_id();
  out.duration = m.duration();
  out.delta_r_local = from_idl(m.delta_r_local());
  out.delta_rotation = from_idl(m.delta_rotation());
  out.delta_chi = m.delta_chi();
  out.n_max = m.n_max();
  out.max_load_factor = m.max_load_factor();
  out.report = from_idl(m.solver());
  out.verification = from_idl(m.verification());
  out.samples.reserve(m.samples().size());
  for (const auto& s : m.samples()) {
    out.samples.push_back(from_idl(s));
  }
  return out;
}

}  // namespace

helix::FlightCondition to_idl(const vehicle::FlightCondition& c) {
  helix::FlightCondition out;
  out.speed(c.speed);
  out.climb_rate(c.climb_rate);
  out.turn_rate(c.turn_rate);
  out.sideslip(c.sideslip);
  out.altitude(c.altitude);
  return out;
}

vehicle::FlightCondition from_idl(const helix::FlightCondition& c) {
  vehicle::FlightCondition out;
  out.speed = c.speed();
  out.climb_rate = c.climb_rate();
  out.turn_rate = c.turn_rate();
  out.sideslip = c.sideslip();
  out.altitude = c.altitude();
  return out;
}

helix::SolverReport to_idl(const library::SolverReport& r) {
  helix::SolverReport out;
  out.converged(r.converged);
  out.iterations(static_cast<uint32_t>(r.iterations));
  out.outer_iterations(static_cast<uint32_t>(r.outer_iterations));
  out.residual(r.residual);
  out.constraint_violation(r.constraint_violation);
  out.optimality(r.optimality);
  out.grid_elements(static_cast<uint32_t>(r.grid_elements));
  out.solve_time(r.solve_time);
  return out;
}

library::SolverReport from_idl(const helix::SolverReport& r) {
  library::SolverReport out;
  out.converged = r.converged();
  out.iterations = static_cast<int>(r.iterations());
  out.outer_iterations = static_cast<int>(r.outer_iterations());
  out.residual = r.residual();
  out.constraint_violation = r.constraint_violation();
  out.optimality = r.optimality();
  out.grid_elements = static_cast<int>(r.grid_elements());
  out.solve_time = r.solve_time();
  return out;
}

helix::MotionLibrary to_idl(const library::MotionLibrary& lib) {
  helix::MotionLibrary out;
  out.schema_version(helix::SCHEMA_VERSION);
  out.library_id(lib.library_id);
  out.revision(lib.revision);
  out.vehicle_name(lib.vehicle_name);
  out.n_max(helix::DEFAULT_N_MAX);
  out.trims().reserve(lib.trims.size());
  for (const auto& t : lib.trims) {
    out.trims().push_back(to_idl(t));
  }
  out.maneuvers().reserve(lib.maneuvers.size());
  for (const auto& m : lib.maneuvers) {
    out.maneuvers().push_back(to_idl(m));
  }
  return out;
}

library::MotionLibrary from_idl(const helix::MotionLibrary& msg) {
  if (msg.schema_version() != helix::SCHEMA_VERSION) {
    throw std::invalid_argument("motion library sample has schema version " +
                                std::to_string(msg.schema_version()) + ", this build reads " +
                                std::to_string(helix::SCHEMA_VERSION));
  }
  library::MotionLibrary out;
  out.library_id = msg.library_id().to_string();
  out.revision = msg.revision();
  out.vehicle_name = msg.vehicle_name().to_string();
  for (const auto& t : msg.trims()) {
    out.trims.push_back(from_idl(t));
  }
  for (const auto& m : msg.maneuvers()) {
    out.maneuvers.push_back(from_idl(m));
  }
  const std::vector<std::string> problems = library::validate_library(out);
  if (!problems.empty()) {
    throw std::invalid_argument("motion library sample: invalid library: " +
                                library::summarize_problems(problems));
  }
  return out;
}

}  // namespace helix::convert
