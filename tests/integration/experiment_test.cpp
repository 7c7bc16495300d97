// The paper's experiment as the user runs it (deploy/experiment/system.yaml, issue 13): helix
// launch starts the recorder and the five services, the mission goes out as a path request and
// is tracked to its end, and the flight is judged from the recording alone (helix record
// export). On the reference mission and the Ceres-built subset of the paper's library it uses
// (the ctest fixture subset_library: the same trims and maneuvers), the truth stays within stated
// bounds of the compatibilized plan — measured against the plan's own samples, not against the
// controller's closest point — and the non-compatibilized plan (instant switches) is flown with
// clearly larger errors. A service killed mid-flight ends the launch naming it, with nothing left.
// Every flight's recording passes the reference MCAP readers' checks; the compatibilized one's plan
// decodes to the samples `helix plan --json` printed, and Foxglove's planned path is those samples.

#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "executables.hpp"
#include "flight/flight_csv.hpp"
#include "launch_output.hpp"
#include "process.hpp"

using namespace helix::test;
using namespace helix::test::executables;
using namespace std::chrono_literals;
namespace fs = std::filesystem;

namespace {

const std::string kSystem = kSource + "/deploy/experiment/system.yaml";

std::map<std::string, std::string> launch_env(int domain) {
  return helix::test::launch_env(domain, kServicePath);
}

std::string read(const fs::path& path) { return helix::test::read_text(path.string()); }

// The plan's first trim, where the sim starts (as in-process flights start on the first sample):
// {speed |v|, climb rate}, from the same library planned here.
std::pair<double, double> first_trim(const std::string& mode, int domain) {
  Process plan({kHelix, "plan", "--library", kSubsetDir + "/subset.helixlib", "--mission",
                kSource + "/deploy/missions/reference.yaml", "--mode", mode, "--json"},
               helix::test::isolated_dds_env(domain));
  EXPECT_EQ(plan.wait(60s), 0) << plan.output();
  const std::string out = plan.output();
  const auto json = nlohmann::json::parse(out.substr(out.find('{')));
  const auto& v = json.at("samples").at(0).at("v_ned");
  const Eigen::Vector3d v_ned(v[0].get<double>(), v[1].get<double>(), v[2].get<double>());
  return {v_ned.norm(), -v_ned.z()};
}

std::vector<std::string> launch_args(const fs::path& run, int domain, const std::string& mode,
                                     const std::string& security_dir = "") {
  const auto [speed, climb_rate] = first_trim(mode, domain);
  std::vector<std::string> args{kHelix,
                                "launch",
                                kSystem,
                                "--run-dir",
                                run.string(),
                                "--domain",
                                std::to_string(domain),
                                "--var",
                                "library=" + kSubsetDir + "/subset.helixlib",
                                "--var",
                                "gains=" + kSubsetDir + "/subset.gains.yaml",
                                "--var",
                                "mode=" + mode,
                                "--var",
                                "initial_speed=" + std::to_string(speed),
                                "--var",
                                "initial_climb_rate=" + std::to_string(climb_rate)};
  if (!security_dir.empty()) {
    args.insert(args.end(), {"--security", security_dir});
  }
  return args;
}

// Distance from p to the polyline through the plan's samples.
double distance_to_plan(const Eigen::Vector3d& p, const std::vector<Eigen::Vector3d>& path) {
  double best = (p - path.front()).norm();
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Eigen::Vector3d ab = path[i + 1] - path[i];
    const double length2 = ab.squaredNorm();
    const double s = length2 > 0.0 ? std::clamp((p - path[i]).dot(ab) / length2, 0.0, 1.0) : 0.0;
    best = std::min(best, (p - (path[i] + s * ab)).norm());
  }
  return best;
}

struct Flown {
  double rms = 0.0;    // m, RMS distance of the truth to the plan over the scored rows
  double max = 0.0;    // m
  double n_max = 0.0;  // maximum load factor over the scored rows
  std::size_t scored = 0;
  bool complete = false;
  bool failsafe = false;  // the flight ended in the controller's FAILSAFE
  double wall = 0.0;      // s, the launch from start to end
};

// The recording read by the reference readers (tests/node/check_mcap.mjs): the plan decodes, with
// the schema the recording carries, to the samples `helix plan --json` printed, double for
// double; Foxglove's planned path is one pose per sample, at its r*.
void expect_recording_holds_the_plan(const fs::path& run, const nlohmann::json& plan) {
  ASSERT_FALSE(kNode.empty()) << "node not found: deploy/setup.sh installs Node.js";
  auto dump = [&](const std::string& topic) {
    Process p({kNode, kCheckMcap, (run / "run.mcap").string(), "--dump", topic}, {});
    EXPECT_EQ(p.wait(120s), 0) << p.output().substr(0, 2000);
    return nlohmann::json::parse(p.output());
  };
  const auto plans = dump("helix/planned_trajectory");
  const auto paths = dump("foxglove/planned_path");
  ASSERT_FALSE(plans.empty());
  ASSERT_EQ(paths.size(), plans.size());
  const auto& recorded = plans.back().at("samples");
  const auto& poses = paths.back().at("poses");
  const auto& printed = plan.at("samples");
  ASSERT_EQ(recorded.size(), printed.size());
  ASSERT_EQ(poses.size(), printed.size());
  for (std::size_t i = 0; i < printed.size(); ++i) {
    EXPECT_EQ(recorded[i].at("t").get<double>(), printed[i].at("t").get<double>()) << i;
    for (int k = 0; k < 3; ++k) {
      const char* axis = k == 0 ? "x" : k == 1 ? "y" : "z";
      const double r = printed[i].at("r_ned")[static_cast<std::size_t>(k)].get<double>();
      EXPECT_EQ(recorded[i].at("r_ned").at(axis).get<double>(), r) << i << axis;
      EXPECT_EQ(poses[i].at("position").at(axis).get<double>(), r) << i << axis;
    }
  }
}

// The live view, in a real browser (tests/node/check_view.mjs): the recording replayed into
// helix-view as it was recorded, the page in headless chromium draws the plan (a vertex per goal
// sample), the flown path and the plots (a point per 0.1 s of the recorded stamps) and every
// service's health; the screenshot is kViewScreenshot.
void expect_the_view_draws_it(const fs::path& run) {
  constexpr int kViewDomain = 193;
  ASSERT_FALSE(kNode.empty()) << "node not found: deploy/setup.sh installs Node.js";
  fs::create_directories(fs::path(kViewScreenshot).parent_path());
  Process check({kNode, kCheckView, "--view", kView, "--replay", kReplay, "--recording",
                 (run / "run.mcap").string(), "--domain", std::to_string(kViewDomain),
                 "--screenshot", kViewScreenshot},
                helix::test::isolated_dds_env(kViewDomain));
  EXPECT_EQ(check.wait(180s), 0) << check.output().substr(0, 4000);
}

// One launch of the system file, to its end; the figures from its recording and its plan.
Flown fly(const std::string& name, int domain, const std::string& mode, bool allow_failsafe,
          const std::string& security_dir = "") {
  const fs::path run =
      fs::temp_directory_path() / ("helix-experiment-" + name + "-" + std::to_string(getpid()));
  fs::remove_all(run);
  Flown f;
  {
    const auto args = launch_args(run, domain, mode, security_dir);
    const auto start = std::chrono::steady_clock::now();
    Process launch(args, launch_env(domain));
    const int status = launch.wait(240s);
    f.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const std::string out = launch.output();
    // A controller FAILSAFE (tracking error beyond 50 m) ends the track job: a divergence, a
    // result for the non-compatibilized plan; anything else failing is a defect.
    f.failsafe = status == 1 && out.find("FAILSAFE at sim step") != std::string::npos;
    EXPECT_TRUE(status == 0 || (allow_failsafe && f.failsafe)) << out;
    expect_nothing_left(launched_pids(out));
    if (status != 0 && !f.failsafe) return f;
  }
  Process exported(
      {kHelix, "record", "export", (run / "run.mcap").string(), "--out", (run / "export").string()},
      helix::test::isolated_dds_env(domain));
  EXPECT_EQ(exported.wait(60s), 0) << exported.output();
  const auto plan = nlohmann::json::parse(read(run / "plan.json"));
  EXPECT_TRUE(plan.at("ok").get<bool>());
  if (!kNode.empty()) {  // every flight's recording passes the reference readers' checks
    Process check({kNode, kCheckMcap, (run / "run.mcap").string()}, {});
    EXPECT_EQ(check.wait(120s), 0) << check.output().substr(0, 2000);
  }
  if (name == "compatibilized") {
    expect_recording_holds_the_plan(run, plan);
    expect_the_view_draws_it(run);
  }
  std::vector<Eigen::Vector3d> path;
  for (const auto& s : plan.at("samples")) {
    const auto& r = s.at("r_ned");
    path.emplace_back(r[0].get<double>(), r[1].get<double>(), r[2].get<double>());
  }
  const std::string csv_file = (run / "export" / "flight.csv").string();
  const auto samples = helix::flight::parse_flight_csv(read(csv_file), csv_file);
  double sum2 = 0.0;
  for (const auto& s : samples) {
    f.complete = f.complete || s.trajectory_complete;
    if (!s.scored) continue;
    const double d = distance_to_plan(s.r_ned, path);
    sum2 += d * d;
    f.max = std::max(f.max, d);
    f.n_max = std::max(f.n_max, s.load_factor);
    ++f.scored;
  }
  f.rms = f.scored > 0 ? std::sqrt(sum2 / static_cast<double>(f.scored)) : 0.0;
  fs::remove_all(run);
  return f;
}

}  // namespace

TEST(Experiment, TheCompatibilizedPlanIsTrackedAndTheInstantOneIsNot) {
  const Flown compatibilized = fly("compatibilized", 190, "compatibilized", false);
  const Flown instant = fly("instant", 190, "instant", true);
  if (::testing::Test::HasFailure()) return;
  // With turbulence and the estimate fed back (the system file's defaults). In process, the same
  // flights give RMS / max 0.74 / 1.57 m, n 1.50 (compatibilized) and 11.5 / 34.8 m, n 2.38
  // (instant), the latter on the first sample's trim after a 10 s lead-in; here, from the start
  // and with no lead-in, the instant plan is flown at 15.4 / 46.5 m, n 2.29 (just inside the
  // controller's 50 m failsafe bound, which would end it as a divergence). 50 Hz rows over the
  // plan's 135 s, most of them scored.
  EXPECT_GT(compatibilized.scored, 50u * 120u);
  EXPECT_TRUE(compatibilized.complete);
  EXPECT_TRUE(instant.complete || instant.failsafe);
  EXPECT_LT(compatibilized.rms, 1.0) << "max " << compatibilized.max;
  EXPECT_LT(compatibilized.max, 3.0);
  EXPECT_LT(compatibilized.n_max, 1.6);
  EXPECT_GT(instant.rms, 5.0 * compatibilized.rms)
      << "instant RMS " << instant.rms << " m, compatibilized " << compatibilized.rms << " m";
  EXPECT_GT(instant.n_max, compatibilized.n_max);
  std::cout << "distance to the plan, RMS / max [m]: compatibilized " << compatibilized.rms << " / "
            << compatibilized.max << ", instant " << instant.rms << " / " << instant.max
            << "; load factor " << compatibilized.n_max << " / " << instant.n_max
            << "; compatibilized launch " << compatibilized.wall << " s wall\n";
}

// The same flight with DDS-Security on every participant (helix launch --security, the files of
// deploy/security/make-security.sh): it flies within the same bounds; the wall time of the launch
// against the plain one above is the pipeline's price of security.
TEST(Experiment, TheSecurePipelineFliesTheCompatibilizedPlan) {
  const fs::path security =
      fs::temp_directory_path() / ("helix-experiment-security-" + std::to_string(getpid()));
  fs::remove_all(security);
  Process make({"/bin/bash", kSource + "/deploy/security/make-security.sh", security.string(),
                "--helix", kHelix},
               {});
  ASSERT_EQ(make.wait(120s), 0) << make.output();
  const Flown secure = fly("secure", 192, "compatibilized", false, security.string());
  fs::remove_all(security);
  EXPECT_GT(secure.scored, 50u * 120u);
  EXPECT_TRUE(secure.complete);
  EXPECT_LT(secure.rms, 1.0) << "max " << secure.max;
  EXPECT_LT(secure.max, 3.0);
  EXPECT_LT(secure.n_max, 1.6);
  std::cout << "secure: distance to the plan, RMS / max [m] " << secure.rms << " / " << secure.max
            << ", load factor " << secure.n_max << "; launch " << secure.wall << " s wall\n";
}

TEST(Experiment, AServiceKilledInFlightEndsTheLaunchNamingItAndLeavesNothing) {
  constexpr int kDomain = 191;
  const fs::path run =
      fs::temp_directory_path() / ("helix-experiment-kill-" + std::to_string(getpid()));
  fs::remove_all(run);
  Process launch(launch_args(run, kDomain, "compatibilized"), launch_env(kDomain));
  ASSERT_TRUE(launch.wait_for_output("job track (pid", 120s)) << launch.output();
  const auto pids = launched_pids(launch.output());
  ASSERT_EQ(pids.count("estimator"), 1u) << launch.output();
  const int estimator = pids.at("estimator");
  ASSERT_EQ(kill(estimator, SIGKILL), 0);
  EXPECT_EQ(launch.wait(60s), 1) << launch.output();
  const std::string out = launch.output();
  EXPECT_NE(out.find("helix launch: process 'estimator' (helix-estimator, pid " +
                     std::to_string(estimator) + ") killed by signal 9 (SIGKILL)"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("last lines of " + run.string() + "/logs/estimator.log:\n"), std::string::npos)
      << out;
  expect_nothing_left(launched_pids(out));
  fs::remove_all(run);
}
