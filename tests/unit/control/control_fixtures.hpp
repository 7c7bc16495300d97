// Shared fixtures of the control tests: the Lynx, a small set of its trims solved by the one trim
// solver, their gains, and a simulator without noise or turbulence.
#pragma once

#include <string>
#include <vector>

#include "control/gain_schedule.hpp"
#include "primitives/trim_solver.hpp"
#include "sim/simulator.hpp"
#include "smoother/plan.hpp"
#include "vehicle/vehicle_file.hpp"

namespace helix::control::test {

inline const vehicle::VehicleParams& lynx() {
  static const vehicle::VehicleParams p =
      vehicle::load_vehicle_file(std::string(HELIX_VEHICLE_DATA_DIR) + "/lynx.yaml");
  return p;
}

// Hover; 10, 20, 30 m/s level; 20 m/s climb and descent at 2.5 m/s; 20 and 30 m/s level turns
// both ways (0.2 rad/s); a 20 m/s climbing right turn. Altitude 100 m, ids from 1.
inline const library::MotionLibrary& trims() {
  static const library::MotionLibrary lib = [] {
    struct C {
      const char* name;
      double v, vz, w;
    };
    const C cases[] = {{"hover", 0, 0, 0},
                       {"level_10", 10, 0, 0},
                       {"level_20", 20, 0, 0},
                       {"level_30", 30, 0, 0},
                       {"climb_20", 20, 2.5, 0},
                       {"descent_20", 20, -2.5, 0},
                       {"turn_right_20", 20, 0, 0.2},
                       {"turn_left_20", 20, 0, -0.2},
                       {"turn_right_30", 30, 0, 0.2},
                       {"turn_left_30", 30, 0, -0.2},
                       {"climb_turn_right_20", 20, 2.5, 0.2}};
    library::MotionLibrary l;
    l.library_id = "control-test";
    l.vehicle_name = lynx().name;
    l.revision = 1;
    for (const C& c : cases) {
      primitives::TrimRequest r;
      r.name = c.name;
      r.condition = vehicle::FlightCondition{c.v, c.vz, c.w, 100.0, 0.0};
      primitives::TrimSolution s = primitives::solve_trim(lynx(), r);
      s.trim.id = static_cast<std::uint32_t>(l.trims.size() + 1);
      l.trims.push_back(s.trim);
    }
    return l;
  }();
  return lib;
}

inline const GainSchedule& gains() {
  static const GainSchedule g = design_gain_schedule(lynx(), trims());
  return g;
}

// A plan holding `t` for `seconds` from 100 m above the origin heading North, sampled at 0.1 s.
struct StraightPlan {
  std::vector<smoother::GoalSample> samples;
  std::vector<smoother::PlannedPrimitive> primitives;
};
inline StraightPlan straight_plan(const library::Trim& t, double seconds) {
  StraightPlan p;
  smoother::PlannedPrimitive prim;
  prim.kind = smoother::PrimitiveKind::kTrim;
  prim.id = t.id;
  prim.trim = &t;
  prim.duration = seconds;
  p.primitives.push_back(prim);
  for (int i = 0; i <= static_cast<int>(seconds * 10.0); ++i) {
    smoother::GoalSample g;
    g.t = 0.1 * i;
    g.v_ned = t.v_ned();
    g.r_ned = smoother::Vec3d(0, 0, -100.0) + g.v_ned * g.t;
    g.v_body = t.v_body;
    g.omega_body = t.omega_body;
    g.attitude = t.attitude;
    g.controls = t.controls;
    g.load_factor = t.load_factor;
    g.primitive = 0;
    p.samples.push_back(g);
  }
  return p;
}

// The sim without sensor noise, turbulence or wind (the servos and their delay kept).
inline sim::SimConfig quiet_sim() {
  sim::SimConfig c;
  c.turbulence.enabled = false;
  return c;
}

}  // namespace helix::control::test
