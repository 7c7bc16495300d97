// helix record over real DDS (domains 175-177): a lock-step run of helix-sim driven by sim_driver
// is recorded whole (one sample per step and topic, counted by `helix record info`), and the
// exported truth equals, bit for bit, the truth the driver received; SIGINT stops the recorder
// cleanly with only the topics asked for; the recorder says when it has matched a topic's writers
// (the tests start a run then); a recorder killed with SIGKILL leaves a file that still
// reads up to its last flush. Every recording is also read by the reference MCAP readers
// (tests/node/check_mcap.mjs), which must count the same messages per topic. helix-replay plays
// a recording back onto the topics (domains 231-232): recorded again, it is the same samples,
// byte for byte, in the same order.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "executables.hpp"
#include "process.hpp"
#include "recording_format.hpp"

using helix::test::isolated_dds_env;
using helix::test::Process;
using namespace std::chrono_literals;

using namespace helix::test::executables;

namespace {

constexpr int kDomain = 175;

struct Csv {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
  std::size_t column(const std::string& name) const {
    for (std::size_t i = 0; i < columns.size(); ++i) {
      if (columns[i] == name) return i;
    }
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
  double at(std::size_t row, const std::string& name) const {
    return std::stod(rows[row][column(name)]);
  }
};

Csv read_csv(const std::string& path) {
  Csv csv;
  std::ifstream in(path);
  std::string line;
  auto split = [](const std::string& l) {
    std::vector<std::string> fields;
    std::stringstream s(l);
    std::string f;
    while (std::getline(s, f, ',')) fields.push_back(f);
    return fields;
  };
  if (std::getline(in, line)) csv.columns = split(line);
  while (std::getline(in, line)) csv.rows.push_back(split(line));
  return csv;
}

// Sample counts per topic from `helix record info`'s table.
std::map<std::string, long> info_counts(const std::string& out) {
  std::map<std::string, long> counts;
  std::stringstream s(out);
  std::string line;
  while (std::getline(s, line)) {
    char topic[128], type[128];
    unsigned schema = 0;
    long count = 0;
    if (std::sscanf(line.c_str(), "| %127s | %127s | %u | %ld |", topic, type, &schema, &count) ==
        4) {
      counts[topic] = count;
    }
  }
  return counts;
}

// What the reference readers (tests/node/check_mcap.mjs: @mcap/core, Foxglove's omgidl decoder)
// make of a recording: every message's count per topic, -1 for a topic whose messages did not
// all decode; "complete" is 1 when the file parsed to its end.
std::map<std::string, long> reference_counts(const std::string& file, bool killed) {
  std::map<std::string, long> counts;
  if (kNode.empty()) {
    ADD_FAILURE() << "node not found: deploy/setup.sh installs Node.js and tests/node";
    return counts;
  }
  std::vector<std::string> argv{kNode, kCheckMcap, file};
  if (killed) argv.emplace_back("--killed");
  Process check(argv, {});
  EXPECT_EQ(check.wait(120s), 0) << check.output();
  std::stringstream s(check.output());
  std::string line, topic;
  while (std::getline(s, line)) {
    const std::size_t quote = line.find('"');
    if (line.rfind("  \"", 0) == 0 && line.back() == '{') {  // a channel: "  \"topic\": {"
      topic = line.substr(quote + 1, line.find('"', quote + 1) - quote - 1);
    }
    long n = 0;
    if (std::sscanf(line.c_str(), " \"count\": %ld", &n) == 1) counts[topic] = n;
    if (std::sscanf(line.c_str(), " \"decoded\": %ld", &n) == 1 && counts[topic] != n) {
      counts[topic] = -1;
    }
    if (line.find("\"complete\": true") != std::string::npos) counts["complete"] = 1;
  }
  return counts;
}

class Record : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("helix-record-test-" + std::to_string(getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
    ideal_ = path("ideal.yaml");
    std::ofstream(ideal_) << "turbulence: {enabled: false}\n";
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  std::string run_cli(const std::vector<std::string>& args, int expected_status = 0) {
    std::vector<std::string> argv{kHelix};
    argv.insert(argv.end(), args.begin(), args.end());
    Process p(argv, isolated_dds_env(kDomain));
    EXPECT_EQ(p.wait(60s), expected_status) << p.output();
    return p.output();
  }

  std::filesystem::path dir_;
  std::string ideal_;
};

TEST_F(Record, LockStepRunIsRecordedWholeAndExportsTheTruthTheDriverSaw) {
  const std::string file = path("run.mcap");
  Process recorder({kHelix, "record", "--out", file}, isolated_dds_env(kDomain));
  ASSERT_TRUE(recorder.wait_for_output("recording 17 topics to", 30s)) << recorder.output();
  const int steps = 200;  // 4 s at 50 Hz, default configuration (turbulence, sensors)
  Process sim({kSim, "--mode", "lockstep", "--duration", std::to_string(steps * 0.02), "--run-id",
               "record-test"},
              isolated_dds_env(kDomain));
  // The run starts once the recorder has matched the sim's writers (a fast lock-step run can be
  // over before a late discovery completes).
  ASSERT_TRUE(recorder.wait_for_output("writers on helix/vehicle_state: 1", 30s))
      << recorder.output();
  ASSERT_TRUE(recorder.wait_for_output("writers on helix/sim_clock: 1", 30s)) << recorder.output();
  // And the recorder's command reader has matched the driver's writer (the sim's is the other).
  Process driver({kSimDriver, "drive", "--steps", std::to_string(steps), "--out", path("truth.csv"),
                  "--command-readers", "2"},
                 isolated_dds_env(kDomain));
  ASSERT_EQ(driver.wait(60s), 0) << driver.output();
  ASSERT_EQ(sim.wait(20s), 0) << sim.output();
  std::this_thread::sleep_for(500ms);
  recorder.terminate();
  ASSERT_EQ(recorder.wait(20s), 0) << recorder.output();
  EXPECT_NE(recorder.output().find("recorded "), std::string::npos) << recorder.output();

  // Every step: 201 states (steps 0..200), 200 commands (0..199), an IMU sample per state.
  const std::string info = run_cli({"record", "info", file});
  std::printf("%s", info.c_str());
  const auto counts = info_counts(info);
  EXPECT_EQ(counts.at("helix/vehicle_state"), steps + 1) << info;
  EXPECT_EQ(counts.at("helix/actuator_command"), steps) << info;
  EXPECT_EQ(counts.at("helix/imu"), steps + 1) << info;
  EXPECT_GE(counts.at("helix/sim_clock"), steps + 1) << info;
  EXPECT_GE(counts.at("helix/health"), 1) << info;
  EXPECT_EQ(info.find("warning"), std::string::npos) << info;
  // Readers nobody here wrote: every record parses, the summary and indexes agree with the
  // records, and every message decodes with its schema, as many per topic as helix counted.
  auto reference = reference_counts(file, false);
  EXPECT_EQ(reference["complete"], 1);
  reference.erase("complete");
  EXPECT_EQ(reference.size(), 20u);
  for (const auto& [topic, n] : reference) {
    EXPECT_EQ(n, counts.at(topic)) << topic;
  }
  // Foxglove's channels: a pose per state; the flown path at states 0, 100 and 200; no plan.
  EXPECT_EQ(counts.at("foxglove/tf"), steps + 1) << info;
  EXPECT_EQ(counts.at("foxglove/flown_path"), 3) << info;
  EXPECT_EQ(counts.at("foxglove/planned_path"), 0) << info;

  const std::string out = path("csv");
  const std::string exported = run_cli({"record", "export", file, "--out", out});
  EXPECT_NE(exported.find("exported vehicle lynx-1"), std::string::npos) << exported;
  const Csv states = read_csv(out + "/vehicle_state.csv");
  const Csv truth = read_csv(path("truth.csv"));  // the driver's: t,r_n,...,theta0_tr (%.17g)
  ASSERT_EQ(states.rows.size(), static_cast<std::size_t>(steps + 1));
  ASSERT_EQ(truth.rows.size(), states.rows.size());
  const std::vector<std::pair<std::string, std::string>> same = {{"r_n", "n"},
                                                                 {"r_e", "e"},
                                                                 {"r_d", "d"},
                                                                 {"v_n", "v_n"},
                                                                 {"v_e", "v_e"},
                                                                 {"v_d", "v_d"},
                                                                 {"phi", "phi"},
                                                                 {"theta", "theta"},
                                                                 {"psi", "psi"},
                                                                 {"p", "p"},
                                                                 {"q", "q"},
                                                                 {"r", "r"},
                                                                 {"a1", "a1"},
                                                                 {"b1", "b1"},
                                                                 {"theta0_mr", "theta0_mr"},
                                                                 {"theta0_tr", "theta0_tr"}};
  for (std::size_t i = 0; i < states.rows.size(); ++i) {
    // One row per step, in order, at sim time k * 0.02 s.
    EXPECT_EQ(states.at(i, "sim_step"), static_cast<double>(i)) << "row " << i;
    EXPECT_NEAR(states.at(i, "t"), 0.02 * static_cast<double>(i), 1e-9) << "row " << i;
    EXPECT_NEAR(states.at(i, "t"), truth.at(i, "t"), 1e-9) << "row " << i;
    for (const auto& [driver_column, export_column] : same) {
      EXPECT_EQ(states.at(i, export_column), truth.at(i, driver_column))
          << "row " << i << ": " << export_column;
    }
  }
  // The commands: one per step 0..199, all the driver's trim (the step-0 controls).
  const Csv commands = read_csv(out + "/actuator_command.csv");
  ASSERT_EQ(commands.rows.size(), static_cast<std::size_t>(steps));
  for (std::size_t i = 0; i < commands.rows.size(); ++i) {
    EXPECT_EQ(commands.at(i, "sim_step"), static_cast<double>(i));
    EXPECT_EQ(commands.rows[i][commands.column("mode")], "trim_hold");
    EXPECT_EQ(commands.at(i, "a1"), truth.at(0, "a1"));
    EXPECT_EQ(commands.at(i, "theta0_mr"), truth.at(0, "theta0_mr"));
  }
  // No controller ran: no tracking status, so flight.csv has its header and no row.
  const Csv flight = read_csv(out + "/flight.csv");
  EXPECT_EQ(flight.rows.size(), 0u);
  EXPECT_EQ(flight.columns.front(), "t");
  EXPECT_EQ(flight.columns.at(33), "mode");
}

TEST_F(Record, SigintStopsCleanlyWithTheTopicsAskedFor) {
  const std::string file = path("two.mcap");
  Process recorder({kHelix, "record", "--out", file, "--topics", "vehicle_state,helix/sim_clock"},
                   isolated_dds_env(kDomain + 1));
  ASSERT_TRUE(recorder.wait_for_output("recording 2 topics to", 30s)) << recorder.output();
  Process sim({kSim, "--mode", "lockstep", "--duration", "1", "--config", ideal_},
              isolated_dds_env(kDomain + 1));
  ASSERT_TRUE(recorder.wait_for_output("writers on helix/vehicle_state: 1", 30s))
      << recorder.output();
  Process driver({kSimDriver, "drive", "--steps", "50"}, isolated_dds_env(kDomain + 1));
  ASSERT_EQ(driver.wait(60s), 0) << driver.output();
  ASSERT_EQ(sim.wait(30s), 0) << sim.output();
  std::this_thread::sleep_for(300ms);
  recorder.signal(SIGINT);
  ASSERT_EQ(recorder.wait(20s), 0) << recorder.output();
  const std::string info = run_cli({"record", "info", file});
  const auto counts = info_counts(info);
  ASSERT_EQ(counts.size(), 2u) << info;
  // 50 lock-step steps: the states of steps 0..50, a tick per step and the last one.
  EXPECT_EQ(counts.at("helix/vehicle_state"), 51) << info;
  EXPECT_GE(counts.at("helix/sim_clock"), 51) << info;

  const std::string bad = run_cli({"record", "--out", path("x.mcap"), "--topics", "nope"}, 1);
  EXPECT_NE(bad.find("unknown topic 'helix/nope'"), std::string::npos) << bad;
}

TEST_F(Record, AKilledRecorderLeavesAReadableFile) {
  const std::string file = path("killed.mcap");
  Process recorder({kHelix, "record", "--out", file}, isolated_dds_env(kDomain + 2));
  ASSERT_TRUE(recorder.wait_for_output("recording", 30s)) << recorder.output();
  Process sim({kSim, "--config", ideal_, "--duration", "3"}, isolated_dds_env(kDomain + 2));
  ASSERT_TRUE(recorder.wait_for_output("writers on helix/vehicle_state: 1", 30s))
      << recorder.output();
  std::this_thread::sleep_for(1500ms);
  recorder.signal(SIGKILL);
  EXPECT_EQ(recorder.wait(20s), 128 + SIGKILL);
  const std::string info = run_cli({"record", "info", file});
  std::printf("%s", info.c_str());
  // Flushed every 0.2 s: at least the first second of 50 Hz states is there.
  EXPECT_GE(info_counts(info).at("helix/vehicle_state"), 40) << info;
  EXPECT_NE(info.find("without its data end and summary"), std::string::npos) << info;
  // The reference stream reader reads the same chunks (its indexed reader needs the summary).
  const auto reference = reference_counts(file, true);
  for (const auto& [topic, n] : info_counts(info)) {
    EXPECT_EQ(reference.at(topic), n) << topic;
  }
  const std::string exported = run_cli({"record", "export", file, "--out", path("csv")});
  const Csv states = read_csv(path("csv") + "/vehicle_state.csv");
  ASSERT_GE(states.rows.size(), 40u);
  for (std::size_t i = 1; i < states.rows.size(); ++i) {
    EXPECT_GT(states.at(i, "t"), states.at(i - 1, "t")) << "row " << i;
  }
  sim.wait(30s);
}

// The payloads of each topic of a recording, in file order.
std::map<std::string, std::vector<std::vector<std::uint8_t>>> payloads(const std::string& file) {
  helix::record::RecordingReader reader(file);
  EXPECT_TRUE(reader.ok()) << reader.reason;
  std::map<std::string, std::vector<std::vector<std::uint8_t>>> out;
  for (helix::record::Record r; reader.next(r);) {
    out[reader.header().topics[r.topic].name].push_back(r.payload);
  }
  EXPECT_TRUE(reader.warning.empty()) << reader.warning;
  return out;
}

TEST_F(Record, AReplayedRecordingIsTheRunOnTheWire) {
  const std::string topics = "vehicle_state,imu,actuator_command,sim_clock";
  const std::string run = path("run.mcap");
  {
    Process recorder({kHelix, "record", "--out", run, "--topics", topics}, isolated_dds_env(231));
    ASSERT_TRUE(recorder.wait_for_output("recording 4 topics to", 30s)) << recorder.output();
    Process sim({kSim, "--mode", "lockstep", "--duration", "2"}, isolated_dds_env(231));
    ASSERT_TRUE(recorder.wait_for_output("writers on helix/vehicle_state: 1", 30s))
        << recorder.output();
    ASSERT_TRUE(recorder.wait_for_output("writers on helix/sim_clock: 1", 30s))
        << recorder.output();
    Process driver({kSimDriver, "drive", "--steps", "100", "--command-readers", "2"},
                   isolated_dds_env(231));
    ASSERT_EQ(driver.wait(60s), 0) << driver.output();
    ASSERT_EQ(sim.wait(30s), 0) << sim.output();
    std::this_thread::sleep_for(300ms);
    recorder.signal(SIGINT);
    ASSERT_EQ(recorder.wait(20s), 0) << recorder.output();
  }
  const std::string again = path("again.mcap");
  Process recorder({kHelix, "record", "--out", again, "--topics", topics}, isolated_dds_env(232));
  ASSERT_TRUE(recorder.wait_for_output("recording 4 topics to", 30s)) << recorder.output();
  Process replay({kReplay, "--recording", run, "--rate-factor", "4", "--wait-for-reader", "20"},
                 isolated_dds_env(232));
  ASSERT_EQ(replay.wait(60s), 0) << replay.output();
  std::this_thread::sleep_for(300ms);
  recorder.signal(SIGINT);
  ASSERT_EQ(recorder.wait(20s), 0) << recorder.output();
  const auto recorded = payloads(run);
  const auto replayed = payloads(again);
  ASSERT_EQ(recorded.at("helix/vehicle_state").size(), 101u);
  ASSERT_EQ(recorded.at("helix/actuator_command").size(), 100u);
  for (const auto& [topic, samples] : recorded) {
    if (topic.rfind("foxglove/", 0) == 0) continue;  // derived by each recorder, at its times
    ASSERT_EQ(replayed.count(topic), 1u) << topic;
    ASSERT_EQ(replayed.at(topic).size(), samples.size()) << topic;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      EXPECT_EQ(replayed.at(topic)[i], samples[i]) << topic << " sample " << i;
    }
  }

  // A cut recording is refused naming the byte, unless --partial.
  const auto size = std::filesystem::file_size(run);
  std::filesystem::resize_file(run, size / 2);
  Process refused({kReplay, "--recording", run}, isolated_dds_env(232));
  EXPECT_EQ(refused.wait(30s), 1) << refused.output();
  EXPECT_NE(refused.output().find("helix-replay: " + run + ": truncated record"), std::string::npos)
      << refused.output();
  EXPECT_NE(refused.output().find("(--partial plays the samples before it)"), std::string::npos)
      << refused.output();
  Process partial({kReplay, "--recording", run, "--partial", "--rate-factor", "50"},
                  isolated_dds_env(232));
  EXPECT_EQ(partial.wait(30s), 0) << partial.output();
  EXPECT_NE(partial.output().find("playing the "), std::string::npos) << partial.output();
}

}  // namespace
