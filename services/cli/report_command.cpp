// `helix report RUN_DIR`: the paper's experiment (section IV-C) from a run folder's files alone:
// every RUN_DIR/<run>/flight.csv + run.json measured again (flight::measure_flight), the table of
// the runs, the figures to reach judged (flight::paper_criteria), written to
// RUN_DIR/report.md and RUN_DIR/metrics.json. The figures (PNG) come from deploy/report/figures.py.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "control/gain_schedule.hpp"
#include "flight/flight_csv.hpp"
#include "flight/paper_criteria.hpp"
#include "flight_json.hpp"
#include "text_format.hpp"

namespace helix::cli {
namespace {

namespace fs = std::filesystem;

struct Run {
  std::string name;
  RunDescription description;
  flight::FlightMetrics metrics;
};

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw CliError(path.string() + ": cannot open");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

Run measure_run(const fs::path& dir) {
  Run run;
  run.name = dir.filename().string();
  const fs::path json_path = dir / "run.json";
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(read_text(json_path));
  } catch (const nlohmann::json::parse_error& e) {
    throw CliError(json_path.string() + ": not JSON: " + e.what());
  }
  run.description = parse_run_json(j, json_path.string());
  std::vector<flight::FlightSample> samples;
  try {
    samples =
        flight::parse_flight_csv(read_text(dir / "flight.csv"), (dir / "flight.csv").string());
  } catch (const flight::FlightCsvError& e) {
    throw CliError(e.what());
  }
  flight::MetricsOptions options;
  options.n_max = run.description.n_max;
  if (!run.description.gains.empty()) {
    try {
      const control::GainSchedule gains = control::load_gain_schedule(run.description.gains);
      options.w_y = gains.design.weights.w_y;
      options.w_u = gains.design.weights.w_u;
    } catch (const control::GainScheduleError& e) {
      throw CliError(json_path.string() + ": gains: " + e.what());
    }
  }
  run.metrics = flight::measure_flight(samples, options);
  return run;
}

flight::PlanKind plan_kind(const std::string& plan) {
  if (plan == "instant") return flight::PlanKind::kInstant;
  if (plan == "cosine") return flight::PlanKind::kCosine;
  return flight::PlanKind::kCompatibilized;
}

std::string report_markdown(const std::vector<Run>& runs,
                            const std::vector<flight::Criterion>& criteria) {
  std::ostringstream md;
  md << "# helix: the paper's experiment (section IV-C)\n\n"
     << "Recomputed from the run folder's files alone (`helix report`): each run's flight.csv\n"
     << "(every control period: truth, closest-point goal, command) and run.json.\n\n"
     << "| run | plan | noise | feedback | source | diverged | max n | max n* | time n > n_max [s] "
        "| position RMS [m] | position max [m] | flight time [s] |";
  for (const char* name : control::kOutputNames) md << " RMS " << name << " |";
  md << "\n|---|---|---|---|---|---|---|---|---|---|---|---|";
  for (std::size_t i = 0; i < control::kOutputNames.size(); ++i) md << "---|";
  md << '\n';
  for (const Run& r : runs) {
    const flight::FlightMetrics& m = r.metrics;
    md << "| " << r.name << " | " << r.description.plan
       << (r.description.plan == "cosine"
               ? " (support " + fixed(r.description.cosine_support, 2) + " s)"
               : "")
       << " | " << (r.description.noise ? "on" : "off") << " | " << r.description.feedback << " | "
       << r.description.source << " | " << (m.diverged ? "**yes**: " + m.divergence : "no") << " | "
       << fixed(m.max_load_factor, 3) << " | " << fixed(m.max_load_factor_goal, 3) << " | "
       << fixed(m.time_above_n_max, 2) << " | " << fixed(m.rms_position_error, 2) << " | "
       << fixed(m.max_position_error, 2) << " | " << fixed(m.flight_time, 1) << " |";
    for (double e : m.rms_output_error) md << ' ' << fixed(e, 4) << " |";
    md << '\n';
  }
  md << "\nOutputs y (SI, rad): speed |v|, lateral velocity v_y, climb rate, roll and pitch rates "
        "p, q, turn rate Omega, roll and pitch angles. Divergence: position error > 50 m, "
        "|phi| > 60 deg, n > 3.5 or a controller failsafe; the run stops there.\n\n"
     << "## The figures to reach (issue 13, from the paper)\n\n"
     << "| criterion | paper | helix | met |\n|---|---|---|---|\n";
  for (const flight::Criterion& c : criteria) {
    md << "| " << c.what << " | " << c.paper << " | " << c.measured << " | "
       << (c.met ? "yes" : "**no**") << " |\n";
  }
  md << "\n## Figures\n\n";
  for (const char* f :
       {"fig7-path.png", "fig8-rate-errors.png", "fig9-yaw-rate-noise.png",
        "fig10-yaw-rate-quiet.png", "fig11-load-factor-noise.png", "fig12-load-factor-quiet.png"}) {
    md << "![" << f << "](" << f << ")\n";
  }
  return md.str();
}

void run_report(const std::string& run_dir) {
  if (!fs::is_directory(run_dir)) throw CliError(run_dir + ": not a folder");
  std::vector<fs::path> dirs;
  for (const auto& entry : fs::directory_iterator(run_dir)) {
    if (entry.is_directory() && fs::exists(entry.path() / "flight.csv")) dirs.push_back(entry);
  }
  std::sort(dirs.begin(), dirs.end());
  if (dirs.empty()) throw CliError(run_dir + ": no run folder with a flight.csv");
  std::vector<Run> runs;
  std::vector<flight::ExperimentRun> experiment;
  nlohmann::ordered_json all = nlohmann::ordered_json::object();
  for (const fs::path& d : dirs) {
    runs.push_back(measure_run(d));
    const Run& r = runs.back();
    experiment.push_back({plan_kind(r.description.plan), r.description.noise, r.metrics});
    nlohmann::ordered_json j = run_json(r.description);
    j["metrics"] = metrics_json(r.metrics, r.description.feedback == "estimate");
    all[r.name] = j;
  }
  const std::vector<flight::Criterion> criteria = flight::paper_criteria(experiment);
  const std::string md = report_markdown(runs, criteria);
  std::ofstream(fs::path(run_dir) / "report.md") << md;
  std::ofstream(fs::path(run_dir) / "metrics.json") << all.dump(1) << '\n';
  std::cout << md << "\nwrote " << (fs::path(run_dir) / "report.md").string() << '\n';
}

}  // namespace

void add_report_command(CLI::App& app) {
  auto* report = app.add_subcommand(
      "report", "The paper's experiment (section IV-C) from a run folder: report.md, metrics.json");
  auto dir = std::make_shared<std::string>();
  report
      ->add_option("RUN_DIR", *dir, "Run folder: one sub-folder per flight (flight.csv, run.json)")
      ->required();
  report->callback([dir] { run_report(*dir); });
}

}  // namespace helix::cli
