// `helix library quantization`: the price of quantization (issue 16) on a built library: the
// compatibilized 90 degree turn and climb of the reference mission against the continuous
// minimum-time problems of the same tasks (libcore/quantization).
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "library/library_file.hpp"
#include "quantization/quantization_price.hpp"
#include "vehicle/vehicle_file.hpp"
#ifdef HELIX_WITH_IPOPT
#include "crosscheck/ipopt_grid_solver.hpp"
#endif

namespace helix::cli {
// Named, not anonymous: the unity build compiles it with the other library commands.
namespace quantization_command {

struct QuantizationOptions {
  std::string library;
  std::string vehicle = std::string(HELIX_VEHICLE_DATA_DIR) + "/lynx.yaml";
  double speed = 30.0;
  double climb = 30.0;
#ifdef HELIX_WITH_IPOPT
  std::string solver = "ipopt";
#else
  std::string solver = "al";
#endif
  bool json = false;
};

nlohmann::json to_json(const quantization::PriceResult& r) {
  return {{"ok", r.ok},
          {"reason", r.reason},
          {"plan_duration", r.plan_duration},
          {"plan_along", r.plan_along},
          {"continuous_duration", r.continuous_duration},
          {"continuous_along", r.continuous_along},
          {"continuous_max_load_factor", r.continuous_max_load_factor},
          {"continuous_elements", r.continuous_elements},
          {"continuous_violation", r.continuous_violation},
          {"continuous_optimality", r.continuous_optimality},
          {"plan_time", r.plan_time},
          {"continuous_time", r.continuous_time},
          {"excess", r.excess}};
}

void run(const QuantizationOptions& o) {
  const library::MotionLibrary lib = library::load_library(o.library);
  const vehicle::VehicleParams params = vehicle::load_vehicle_file(o.vehicle);
  struct Case {
    const char* name = "";
    quantization::PriceRequest request;
  };
  std::vector<Case> cases(2);
  cases[0].name = "90 deg right turn";
  cases[0].request.task = quantization::Task::kTurn;
  cases[0].request.speed = o.speed;
  cases[1].name = "climb";
  cases[1].request.task = quantization::Task::kClimb;
  cases[1].request.speed = o.speed;
  cases[1].request.climb = o.climb;
  primitives::ManeuverOptions base;
  if (o.solver == "ipopt") {
#ifdef HELIX_WITH_IPOPT
    base.grid_solver = crosscheck::ipopt_grid_solver();
#else
    throw CliError(
        "this helix was built without IPOPT: --solver al, or install "
        "coinor-libipopt-dev and reconfigure (HELIX_WITH_IPOPT)");
#endif
  }
  nlohmann::json out = nlohmann::json::object();
  bool all_ok = true;
  for (const Case& c : cases) {
    const quantization::PriceResult r =
        quantization::price_of_quantization(params, lib, c.request, base);
    all_ok = all_ok && r.ok;
    if (o.json) {
      out[c.name] = to_json(r);
      continue;
    }
    std::printf(
        "%s at %.0f m/s: compatibilized %.3f s (joins the line at %.1f m), continuous %.3f s "
        "(%.1f m, n max %.3f, %d elements); to the common point %.3f s against %.3f s: %+.1f "
        "%%%s%s\n",
        c.name, o.speed, r.plan_duration, r.plan_along, r.continuous_duration, r.continuous_along,
        r.continuous_max_load_factor, r.continuous_elements, r.plan_time, r.continuous_time,
        100.0 * r.excess, r.ok ? "" : "; NOT OK: ", r.reason.c_str());
  }
  if (o.json) std::cout << out.dump(2) << '\n';
  if (!all_ok) throw CliError("a price could not be measured (reasons above)");
}

}  // namespace quantization_command

void add_library_quantization_command(CLI::App& library) {
  using namespace quantization_command;
  auto o = std::make_shared<QuantizationOptions>();
  auto* c = library.add_subcommand(
      "quantization",
      "The price of quantization: the compatibilized turn and climb against the continuous "
      "minimum-time problems of the same tasks");
  c->add_option("library", o->library, "Library file")->required()->check(CLI::ExistingFile);
  c->add_option("--vehicle", o->vehicle, "Vehicle data file the library was built for")
      ->check(CLI::ExistingFile);
  c->add_option("--speed", o->speed, "Speed of both legs, m/s");
  c->add_option("--climb", o->climb, "Altitude gained by the climb, m");
  c->add_option("--solver", o->solver,
                "Solver of the continuous problem: ipopt (the default when built with it; the "
                "minimum-time problem is where the augmented Lagrangian is weakest, "
                "docs/primitives.md) or al")
      ->check(CLI::IsMember({"ipopt", "al"}));
  c->add_flag("--json", o->json, "JSON output");
  c->callback([o] { run(*o); });
}

}  // namespace helix::cli
