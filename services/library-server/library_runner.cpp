#include "library_runner.hpp"

#include <atomic>
#include <chrono>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "builder/library_build.hpp"

namespace helix::services {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Runs task(i) for i in [0, count) on `threads` threads.
void parallel_for(std::size_t count, int threads, const std::function<void(std::size_t)>& task) {
  std::atomic<std::size_t> next{0};
  const auto worker = [&] {
    for (std::size_t i = next++; i < count; i = next++) {
      task(i);
    }
  };
  std::vector<std::thread> pool;
  const auto n = static_cast<std::size_t>(threads);
  for (std::size_t t = 1; t < n && t < count; ++t) {
    pool.emplace_back(worker);
  }
  worker();
  for (auto& t : pool) {
    t.join();
  }
}

BuildEvent event(BuildEvent::Kind kind, std::size_t index, std::size_t total, std::string name) {
  BuildEvent e;
  e.kind = kind;
  e.index = index;
  e.total = total;
  e.name = std::move(name);
  return e;
}

// Solves one task: `solve` timed into the solution's report, an exception from it a
// kNotConverged solution with its message; the event of the task filled from the solution.
template <class Solution, class Solve>
Solution solve_task(BuildEvent& e, Solve&& solve) {
  Solution solution;
  try {
    solution = solve();
  } catch (const std::exception& error) {
    solution.status = decltype(solution.status)::kNotConverged;
    solution.reason = error.what();
  }
  e.reason = solution.reason;
  return solution;
}

}  // namespace

BuildSummary build_library(const builder::LibraryDefinition& definition,
                           const vehicle::VehicleParams& params, const std::string& vehicle_name,
                           int threads, const std::function<void(const BuildEvent&)>& progress) {
  if (threads <= 0) {
    threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  }
  const auto start = Clock::now();
  std::mutex report_mutex;
  const auto report = [&](const BuildEvent& e) {
    std::lock_guard lock(report_mutex);
    if (progress) {
      progress(e);
    }
  };

  const std::size_t trim_count = definition.trims.size();
  std::vector<std::optional<library::Trim>> trims(trim_count);
  parallel_for(trim_count, threads, [&](std::size_t i) {
    BuildEvent e = event(BuildEvent::Kind::kTrim, i + 1, trim_count, definition.trims[i].name);
    const auto t0 = Clock::now();
    auto solution = solve_task<primitives::TrimSolution>(
        e, [&] { return builder::solve_trim_spec(params, definition, i); });
    solution.trim.report.solve_time = seconds_since(t0);
    e.report = solution.trim.report;
    if (solution.ok()) {
      solution.trim.name = definition.trims[i].name;
      trims[i] = std::move(solution.trim);
    }
    report(e);
  });

  BuildSummary summary;
  std::vector<library::Trim> solved;
  for (auto& t : trims) {
    if (t) {
      solved.push_back(*t);
    } else {
      ++summary.trims_failed;
    }
  }
  const auto find = [&](const std::string& name) -> const library::Trim& {
    for (const auto& t : solved) {
      if (t.name == name) {
        return t;
      }
    }
    throw builder::DefinitionError("trim '" + name + "' is not solved");
  };

  const auto specs = builder::maneuver_specs(definition, solved);
  std::vector<std::optional<library::Maneuver>> maneuvers(specs.size());
  parallel_for(specs.size(), threads, [&](std::size_t i) {
    BuildEvent e =
        event(BuildEvent::Kind::kManeuver, i + 1, specs.size(), specs[i].from + "->" + specs[i].to);
    const auto t0 = Clock::now();
    auto solution = solve_task<primitives::ManeuverSolution>(e, [&] {
      return builder::solve_maneuver_spec(params, definition, find(specs[i].from),
                                          find(specs[i].to));
    });
    solution.maneuver.report.solve_time = seconds_since(t0);
    e.report = solution.maneuver.report;
    e.verification = solution.maneuver.verification;
    if (solution.ok()) {
      maneuvers[i] = std::move(solution.maneuver);
    }
    report(e);
  });

  std::vector<builder::SolvedManeuver> solved_maneuvers;
  for (std::size_t i = 0; i < specs.size(); ++i) {
    if (maneuvers[i]) {
      solved_maneuvers.push_back({specs[i], std::move(*maneuvers[i])});
    } else {
      ++summary.maneuvers_failed;
    }
  }
  summary.library = builder::assemble_library(definition, vehicle_name, std::move(solved),
                                              std::move(solved_maneuvers));
  summary.wall_time = seconds_since(start);
  return summary;
}

}  // namespace helix::services
