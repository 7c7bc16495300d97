// helix-library-server over real DDS: a late-joining process receives the served library
// identical to the file; a trim request comes back as a new revision containing it; an
// infeasible request comes back refused with its reason.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <nlohmann/json.hpp>

#include "executables.hpp"
#include "process.hpp"

using helix::test::isolated_dds_env;
using helix::test::Process;
using namespace std::chrono_literals;

using namespace helix::test::executables;

namespace {

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::string run(const std::vector<std::string>& args, int domain, int* status) {
  std::vector<std::string> argv{kHelix};
  argv.insert(argv.end(), args.begin(), args.end());
  Process p(argv, isolated_dds_env(domain));
  *status = p.wait(120s);
  return p.output();
}

class LibraryServer : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("helix-library-server-test-" + std::to_string(getpid()));
    std::filesystem::create_directories(dir_);
    library_ = (dir_ / "served.helixlib").string();
    int status = 0;
    const auto out = run({"library", "build", "--definition",
                          kSource + "/tests/integration/data/trims-only.yaml", "--out", library_},
                         kDomain, &status);
    ASSERT_EQ(status, 0) << out;
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  static constexpr int kDomain = 120;
  std::filesystem::path dir_;
  std::string library_;
};

TEST_F(LibraryServer, ServesGrowsAndRefuses) {
  Process server({kLibraryServer, "--library", library_, "--vehicle",
                  kSource + "/libcore/vehicle/data/lynx.yaml"},
                 isolated_dds_env(kDomain));
  ASSERT_TRUE(server.wait_for_output("serving 'test-trims' revision 1", 30s)) << server.output();

  // A process started later receives the library identical to the file.
  const std::string fetched = (dir_ / "fetched.helixlib").string();
  int status = 0;
  auto out =
      run({"library", "fetch", "--library-id", "test-trims", "--out", fetched}, kDomain, &status);
  ASSERT_EQ(status, 0) << out;
  EXPECT_EQ(read_bytes(fetched), read_bytes(library_)) << "served library differs from the file";

  // A new trim comes back as revision 2 containing it.
  out = run({"library", "request", "add-trim", "--library-id", "test-trims", "--speed", "25",
             "--name", "level_25", "--timeout", "60"},
            kDomain, &status);
  EXPECT_EQ(status, 0) << out;
  EXPECT_NE(out.find("DONE: primitive 4, library revision 2"), std::string::npos) << out;
  out = run({"library", "fetch", "--library-id", "test-trims", "--out", fetched}, kDomain, &status);
  ASSERT_EQ(status, 0) << out;
  EXPECT_NE(out.find("revision 2: 4 trims"), std::string::npos) << out;
  out = run({"library", "info", fetched, "--json"}, kDomain, &status);
  EXPECT_NE(out.find("\"level_25\""), std::string::npos) << out;

  // Defect 10: an on-demand maneuver bypassed the builder's rules. Between two straight and
  // level trims it now ends at the start altitude and on the start line, as a built one does.
  out = run({"library", "request", "add-maneuver", "--library-id", "test-trims", "--from", "1",
             "--to", "4", "--timeout", "240"},
            kDomain, &status);
  EXPECT_EQ(status, 0) << out;
  EXPECT_NE(out.find("DONE: primitive 1, library revision 3"), std::string::npos) << out;
  out = run({"library", "fetch", "--library-id", "test-trims", "--out", fetched}, kDomain, &status);
  ASSERT_EQ(status, 0) << out;
  out = run({"library", "info", fetched, "--json"}, kDomain, &status);
  {
    const auto info = nlohmann::json::parse(out.substr(out.find('{')));
    ASSERT_EQ(info["maneuvers"].size(), 1u) << out;
    const auto& dr = info["maneuvers"][0]["delta_r_local"];
    EXPECT_GT(dr[0].get<double>(), 10.0) << out;            // it flies forward
    EXPECT_LT(std::abs(dr[1].get<double>()), 1e-3) << out;  // Δr·e2 = 0
    EXPECT_LT(std::abs(dr[2].get<double>()), 1e-3) << out;  // Δz = 0
  }

  // Beyond the power available: refused with the reason, library unchanged.
  out = run({"library", "request", "add-trim", "--library-id", "test-trims", "--speed", "120",
             "--timeout", "60"},
            kDomain, &status);
  EXPECT_NE(status, 0) << out;
  EXPECT_NE(out.find("FAILED"), std::string::npos) << out;
  EXPECT_NE(out.find("revision 3"), std::string::npos) << out;

  // An unknown trim in a maneuver request is rejected before any solving.
  out = run({"library", "request", "add-maneuver", "--library-id", "test-trims", "--from", "1",
             "--to", "99"},
            kDomain, &status);
  EXPECT_NE(status, 0) << out;
  EXPECT_NE(out.find("REJECTED"), std::string::npos) << out;
  EXPECT_NE(out.find("arrival trim 99 is not in the library"), std::string::npos) << out;

  // Defects: an unknown library got no answer (the client waited its whole timeout), a NaN
  // n_max became the library's 1.5, the same condition twice became two trims.
  const auto started = std::chrono::steady_clock::now();
  out = run({"library", "request", "add-trim", "--library-id", "no-such-library", "--speed", "25",
             "--timeout", "60"},
            kDomain, &status);
  EXPECT_NE(status, 0) << out;
  EXPECT_NE(out.find("no helix-library-server serves library 'no-such-library' on domain 120 "
                     "(served: 'test-trims')"),
            std::string::npos)
      << out;
  EXPECT_LT(std::chrono::steady_clock::now() - started, 30s) << "waited for the timeout";
  out = run({"library", "request", "add-maneuver", "--library-id", "test-trims", "--from", "1",
             "--to", "2", "--n-max", "nan"},
            kDomain, &status);
  EXPECT_NE(status, 0) << out;
  EXPECT_NE(out.find("REJECTED"), std::string::npos) << out;
  EXPECT_NE(out.find("n_max nan: must be a load factor > 1"), std::string::npos) << out;
  out = run({"library", "request", "add-trim", "--library-id", "test-trims", "--speed", "25",
             "--name", "cruise_25"},
            kDomain, &status);
  EXPECT_EQ(status, 0) << out;
  EXPECT_NE(out.find("ALREADY_PRESENT: primitive 4, library revision 3"), std::string::npos) << out;
  out = run({"library", "request", "add-trim", "--library-id", "test-trims", "--speed", "25",
             "--altitude", "20000"},
            kDomain, &status);
  EXPECT_NE(status, 0) << out;
  EXPECT_NE(out.find("altitude 20000 m: outside -500..11000 m"), std::string::npos) << out;

  server.terminate();
  EXPECT_EQ(server.wait(20s), 0) << server.output();
}

// Every request is answered within --solve-timeout of its arrival: a maneuver the solver cannot
// finish by then is stopped and answered FAILED naming the limit, the library stays as it was and
// the server goes on answering (domain 123).
TEST_F(LibraryServer, AManeuverNotSolvedWithinTheTimeLimitIsAnsweredFailed) {
  constexpr int kTimed = 123;
  Process server({kLibraryServer, "--library", library_, "--vehicle",
                  kSource + "/libcore/vehicle/data/lynx.yaml", "--solve-timeout", "0.5"},
                 isolated_dds_env(kTimed));
  ASSERT_TRUE(server.wait_for_output("serving 'test-trims' revision 1", 30s)) << server.output();
  int status = 0;
  const auto start = std::chrono::steady_clock::now();
  auto out = run({"library", "request", "add-maneuver", "--library-id", "test-trims", "--from", "1",
                  "--to", "2", "--timeout", "120"},
                 kTimed, &status);
  const double answered =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_NE(status, 0) << out;
  EXPECT_NE(out.find("FAILED"), std::string::npos) << out;
  EXPECT_NE(out.find("not solved within the server's time limit of 0.5 s (--solve-timeout)"),
            std::string::npos)
      << out;
  std::printf("answered FAILED %.2f s after the request (limit 0.5 s)\n", answered);
  out = run({"library", "request", "add-trim", "--library-id", "test-trims", "--speed", "25",
             "--name", "level_25", "--timeout", "60"},
            kTimed, &status);
  EXPECT_EQ(status, 0) << out;
  EXPECT_NE(out.find("DONE: primitive 4, library revision 2"), std::string::npos) << out;
}

TEST(LibraryServerBadInput, MissingLibraryWithoutDefinitionIsNamed) {
  Process server({kLibraryServer, "--library", "/nonexistent/x.helixlib", "--vehicle",
                  kSource + "/libcore/vehicle/data/lynx.yaml"},
                 isolated_dds_env(121));
  EXPECT_EQ(server.wait(30s), 1) << server.output();
  EXPECT_NE(server.output().find("'/nonexistent/x.helixlib' does not exist"), std::string::npos)
      << server.output();
}

TEST(LibraryServerBadInput, CorruptLibraryFileIsNamed) {
  const auto path = std::filesystem::temp_directory_path() / "helix-corrupt.helixlib";
  std::ofstream(path) << "HELIXLIB but not really";
  Process server({kLibraryServer, "--library", path.string(), "--vehicle",
                  kSource + "/libcore/vehicle/data/lynx.yaml"},
                 isolated_dds_env(122));
  EXPECT_EQ(server.wait(30s), 1) << server.output();
  EXPECT_NE(server.output().find(path.string()), std::string::npos) << server.output();
  std::filesystem::remove(path);
}

}  // namespace
