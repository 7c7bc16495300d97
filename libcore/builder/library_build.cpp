#include "builder/library_build.hpp"

#include <cmath>
#include <set>
#include <utility>

namespace helix::builder {

namespace {

constexpr double kSameSpeed = 1e-6;  // m/s

bool is_straight_level(const library::Trim& t) {
  return t.condition.speed > 0.0 && t.condition.turn_rate == 0.0 && t.condition.climb_rate == 0.0;
}

bool same_speed(const library::Trim& a, const library::Trim& b) {
  return std::abs(a.condition.speed - b.condition.speed) < kSameSpeed;
}

primitives::TrimSolverOptions trim_options(double n_max) {
  primitives::TrimSolverOptions options;
  options.limits.n_max = n_max;
  return options;
}

}  // namespace

primitives::TrimSolution solve_trim_spec(const vehicle::VehicleParams& params,
                                         const LibraryDefinition& def, std::size_t index) {
  const TrimSpec& spec = def.trims.at(index);
  primitives::TrimRequest request;
  request.name = spec.name;
  request.condition = spec.condition;
  if (spec.fastest_turn == FastestTurn::kNone) {
    return primitives::solve_trim(params, request, trim_options(def.n_max));
  }
  primitives::TrimSolution invalid;
  if (spec.condition.speed <= 0.0) {
    invalid.status = primitives::TrimStatus::kInvalidRequest;
    invalid.reason = "trim '" + spec.name + "': a fastest turn needs a speed > 0";
    return invalid;
  }
  const double sign = spec.fastest_turn == FastestTurn::kRight ? 1.0 : -1.0;
  const double bank = std::acos(1.0 / def.turn_n_max);
  const double g = vehicle::kStandardGravity;
  double feasible_rate = 0.0;
  double infeasible_rate = 1.05 * g * std::tan(bank) / spec.condition.speed;
  const auto options = trim_options(def.turn_n_max);
  primitives::TrimSolution best;
  best.status = primitives::TrimStatus::kInfeasible;
  best.reason = "trim '" + spec.name + "': no turn rate is feasible";
  for (int step = 0; step < kFastestTurnSteps; ++step) {
    const double rate = 0.5 * (feasible_rate + infeasible_rate);
    request.condition.turn_rate = sign * rate;
    auto solution =
        primitives::solve_trim(params, request, options, best.ok() ? &best.trim : nullptr);
    if (solution.ok()) {
      feasible_rate = rate;
      best = std::move(solution);
    } else {
      infeasible_rate = rate;
    }
  }
  return best;
}

std::vector<ManeuverSpec> maneuver_specs(const LibraryDefinition& def,
                                         const std::vector<library::Trim>& trims) {
  std::vector<ManeuverSpec> specs;
  std::set<std::pair<std::string, std::string>> seen;
  const auto add = [&](const library::Trim& from, const library::Trim& to) {
    if (from.name != to.name && seen.emplace(from.name, to.name).second) {
      specs.push_back({from.name, to.name});
    }
  };
  for (const auto rule : def.rules) {
    for (const auto& a : trims) {
      for (const auto& b : trims) {
        switch (rule) {
          case ManeuverRule::kLevelToSameSpeed:
            if (is_straight_level(a) && same_speed(a, b) && b.condition.speed > 0.0) {
              add(a, b);
              add(b, a);
            }
            break;
          case ManeuverRule::kLevelSpeedChanges:
            if (is_straight_level(a) && is_straight_level(b) && !same_speed(a, b)) {
              add(a, b);
            }
            break;
          case ManeuverRule::kClimbTurnToLevelTurn:
            if (a.condition.turn_rate != 0.0 && a.condition.climb_rate != 0.0 &&
                b.condition.climb_rate == 0.0 && same_speed(a, b) &&
                a.turn_rate() * b.turn_rate() > 0.0) {
              add(a, b);
            }
            break;
        }
      }
    }
  }
  std::set<std::string> solved;
  for (const auto& t : trims) {
    solved.insert(t.name);
  }
  for (const auto& m : def.maneuvers) {
    if (solved.count(m.from) != 0 && solved.count(m.to) != 0 && seen.emplace(m.from, m.to).second) {
      specs.push_back(m);
    }
  }
  return specs;
}

primitives::ManeuverSolution solve_maneuver_spec(const vehicle::VehicleParams& params,
                                                 const LibraryDefinition& def,
                                                 const library::Trim& from, const library::Trim& to,
                                                 const primitives::ManeuverOptions& base) {
  primitives::ManeuverOptions options = base;
  options.n_max = def.n_max;
  // Between two turning trims the track keeps turning through the maneuver, so Δχ = 0 would
  // force a turn reversal: Δχ is left free there and the smoother accounts for it (38), (56).
  const bool both_turning = from.turn_rate() != 0.0 && to.turn_rate() != 0.0;
  options.zero_track_change = def.zero_track_change && !both_turning;
  // Between two level trims the maneuver keeps the altitude: the smoother closes turns and speed
  // changes in the horizontal plane (39)-(42), so a climbing turn entry would miss the way-point.
  // Between two straight trims it ends on its start line: a straight segment (a speed change,
  // primitive 2's climb entry and exit) cannot absorb a lateral offset.
  options.zero_lateral_change =
      def.zero_lateral_change && from.turn_rate() == 0.0 && to.turn_rate() == 0.0;
  options.zero_altitude_change = def.zero_altitude_change && from.condition.climb_rate == 0.0 &&
                                 to.condition.climb_rate == 0.0;
  auto solution = primitives::solve_maneuver(params, from, to, options);
  // Δχ = 0 out of a turn asks for a turn reversal within the maneuver; where that does not
  // solve, Δχ is left free (the smoother's (36), (38) and (58) carry any Δχ_ij).
  if (!solution.ok() && solution.status != primitives::ManeuverStatus::kStopped &&
      options.zero_track_change && from.turn_rate() != 0.0) {
    primitives::ManeuverOptions free_track = options;
    free_track.zero_track_change = false;
    auto retry = primitives::solve_maneuver(params, from, to, free_track);
    if (retry.ok()) {
      retry.maneuver.report.iterations += solution.maneuver.report.iterations;
      retry.maneuver.report.outer_iterations += solution.maneuver.report.outer_iterations;
      solution = std::move(retry);
    }
  }
  solution.maneuver.name = from.name + "->" + to.name;
  return solution;
}

library::MotionLibrary assemble_library(const LibraryDefinition& def,
                                        const std::string& vehicle_name,
                                        std::vector<library::Trim> trims,
                                        // By value: its maneuvers are moved into the library.
                                        // NOLINTNEXTLINE(performance-unnecessary-value-param)
                                        std::vector<SolvedManeuver> maneuvers) {
  library::MotionLibrary lib;
  lib.library_id = def.library_id;
  lib.vehicle_name = vehicle_name;
  lib.revision = 1;
  std::uint32_t id = 1;
  for (auto& t : trims) {
    t.id = id++;
    lib.trims.push_back(std::move(t));
  }
  id = 1;
  for (auto& [spec, m] : maneuvers) {
    const auto* from = lib.find_trim(spec.from);
    const auto* to = lib.find_trim(spec.to);
    if (from == nullptr || to == nullptr) {
      throw DefinitionError("maneuver " + spec.from + "->" + spec.to +
                            " joins a trim that is not in the library");
    }
    m.id = id++;
    m.from_trim = from->id;
    m.to_trim = to->id;
    lib.maneuvers.push_back(std::move(m));
  }
  return lib;
}

}  // namespace helix::builder
