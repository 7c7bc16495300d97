// helix-view over real DDS (domains 225-226), read as a page reads it (GET /events, server-sent
// events, with cpp-httplib's client): a lock-step run of helix-sim driven by sim_driver reaches
// the page as state events whose last pose is the driver's last truth, double for double, with a
// flown-path point per 0.1 s of sim time; a page that connects afterwards gets the same path
// whole in its snapshot; SIGTERM ends the service within a second while a page is connected.
// Bad options are refused naming the file or the address. The page itself, in a browser:
// Experiment.TheCompatibilizedPlanIsTrackedAndTheInstantOneIsNot (tests/node/check_view.mjs).
#include <gtest/gtest.h>
#include <httplib.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "executables.hpp"
#include "process.hpp"

using helix::test::isolated_dds_env;
using helix::test::Process;
using namespace std::chrono_literals;
using namespace helix::test::executables;

namespace {

// The port helix-view printed ("... http://127.0.0.1:PORT/"), 0 if it did not.
int port_of(Process& view) {
  if (!view.wait_for_output("http://127.0.0.1:", 20s)) return 0;
  const std::string out = view.output();
  return std::atoi(out.c_str() + out.find("http://127.0.0.1:") + 17);
}

// A page: the event stream read in a thread, its events parsed as they arrive.
class Page {
 public:
  explicit Page(int port) : client_("127.0.0.1", port) {
    client_.set_read_timeout(30, 0);
    thread_ = std::thread([this] {
      client_.Get("/events", [this](const char* data, std::size_t size) {
        std::lock_guard<std::mutex> lock(mutex_);
        text_.append(data, size);
        return !closing_;
      });
      ended_ = true;
    });
  }
  ~Page() {
    closing_ = true;
    client_.stop();
    thread_.join();
  }
  // Every complete event so far: (name, data).
  std::vector<std::pair<std::string, nlohmann::json>> events() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<std::pair<std::string, nlohmann::json>> out;
    std::size_t at = 0;
    for (std::size_t end; (end = text_.find("\n\n", at)) != std::string::npos; at = end + 2) {
      const std::string block = text_.substr(at, end - at);
      if (block.rfind("event: ", 0) != 0) continue;  // a keep-alive comment
      const std::size_t data = block.find("\ndata: ");
      out.emplace_back(block.substr(7, data - 7), nlohmann::json::parse(block.substr(data + 7)));
    }
    return out;
  }
  bool has(const std::string& name) {
    for (const auto& [n, d] : events()) {
      if (n == name) return true;
    }
    return false;
  }
  bool ended() const { return ended_; }

 private:
  httplib::Client client_;
  std::thread thread_;
  std::mutex mutex_;
  std::string text_;
  std::atomic<bool> closing_ = false, ended_ = false;
};

// The flown path a page holds after its state events (a reset replaces it).
std::vector<nlohmann::json> flown_path(
    const std::vector<std::pair<std::string, nlohmann::json>>& events) {
  std::vector<nlohmann::json> path;
  for (const auto& [name, data] : events) {
    if (name != "state") continue;
    if (data.at("flown_reset").get<bool>()) path.clear();
    for (const auto& p : data.at("flown")) path.push_back(p);
  }
  return path;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream s(line);
  for (std::string f; std::getline(s, f, ',');) fields.push_back(f);
  return fields;
}

TEST(View, ALockStepRunReachesEveryPageAndSigtermEndsIt) {
  constexpr int kDomain = 225;
  const auto dir =
      std::filesystem::temp_directory_path() / ("helix-view-test-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  Process view({kView, "--port", "0"}, isolated_dds_env(kDomain));
  const int port = port_of(view);
  ASSERT_GT(port, 0) << view.output();
  auto first = std::make_unique<Page>(port);
  for (int i = 0; i < 100 && !first->has("health"); ++i) std::this_thread::sleep_for(100ms);
  ASSERT_TRUE(first->has("health")) << "no heartbeat reached the page";

  const int steps = 200;  // 4 s of sim time at 50 Hz
  Process sim({kSim, "--mode", "lockstep", "--duration", std::to_string(steps * 0.02)},
              isolated_dds_env(kDomain));
  std::this_thread::sleep_for(3s);  // the view's reader matches the sim's writer
  const std::string truth_file = (dir / "truth.csv").string();
  Process driver({kSimDriver, "drive", "--steps", std::to_string(steps), "--out", truth_file},
                 isolated_dds_env(kDomain));
  ASSERT_EQ(driver.wait(60s), 0) << driver.output();
  ASSERT_EQ(sim.wait(20s), 0) << sim.output();
  std::this_thread::sleep_for(500ms);

  // The last pose is the driver's last truth, double for double (JSON keeps 17 digits).
  std::ifstream truth_in(truth_file);
  std::string header, line, last;
  std::getline(truth_in, header);
  while (std::getline(truth_in, line)) last = line;
  const auto columns = split(header), values = split(last);
  auto truth = [&](const std::string& name) {
    for (std::size_t i = 0; i < columns.size(); ++i) {
      if (columns[i] == name) return std::stod(values[i]);
    }
    ADD_FAILURE() << "no column " << name;
    return 0.0;
  };
  const auto events = first->events();
  nlohmann::json state;
  for (const auto& [name, data] : events) {
    if (name == "state") state = data;
  }
  ASSERT_FALSE(state.is_null()) << "no state event";
  EXPECT_EQ(state.at("r_ned")[0].get<double>(), truth("r_n"));
  EXPECT_EQ(state.at("r_ned")[1].get<double>(), truth("r_e"));
  EXPECT_EQ(state.at("r_ned")[2].get<double>(), truth("r_d"));
  // A point per 0.1 s of the 4 s: 0, 0.1, ..., 4.0.
  const auto path = flown_path(events);
  EXPECT_EQ(path.size(), 41u);
  EXPECT_EQ(path.back(), state.at("r_ned"));

  // A page that connects now: the same path, whole, in its snapshot.
  Page second(port);
  for (int i = 0; i < 50 && !second.has("state"); ++i) std::this_thread::sleep_for(100ms);
  const auto snapshot = second.events();
  ASSERT_FALSE(snapshot.empty());
  EXPECT_EQ(flown_path(snapshot), path);

  // SIGTERM with both pages connected: the service ends, and the pages' streams with it.
  const auto start = std::chrono::steady_clock::now();
  view.terminate();
  EXPECT_EQ(view.wait(10s), 0) << view.output();
  EXPECT_LT(std::chrono::steady_clock::now() - start, 1s);
  for (int i = 0; i < 50 && !first->ended(); ++i) std::this_thread::sleep_for(100ms);
  EXPECT_TRUE(first->ended()) << "the page's stream outlived the service";
  first.reset();
  std::filesystem::remove_all(dir);
}

TEST(View, BadOptionsAreRefusedNamingTheProblem) {
  constexpr int kDomain = 226;
  Process no_page({kView, "--port", "0", "--web", "/nonexistent/page"}, isolated_dds_env(kDomain));
  EXPECT_EQ(no_page.wait(20s), 1) << no_page.output();
  EXPECT_NE(no_page.output().find("/nonexistent/page/index.html is missing"), std::string::npos)
      << no_page.output();

  Process first({kView, "--port", "0"}, isolated_dds_env(kDomain));
  const int port = port_of(first);
  ASSERT_GT(port, 0) << first.output();
  Process taken({kView, "--port", std::to_string(port)}, isolated_dds_env(kDomain));
  EXPECT_EQ(taken.wait(20s), 1) << taken.output();
  EXPECT_NE(taken.output().find("cannot listen on 127.0.0.1:" + std::to_string(port)),
            std::string::npos)
      << taken.output();
  first.terminate();
  EXPECT_EQ(first.wait(10s), 0) << first.output();

  Process out_of_range({kView, "--port", "70000"}, isolated_dds_env(kDomain));
  EXPECT_NE(out_of_range.wait(20s), 0);
  EXPECT_NE(out_of_range.output().find("--port"), std::string::npos) << out_of_range.output();
}

}  // namespace
