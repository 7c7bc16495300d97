// The flight log and the truth rebuilt from it. The specific force (eq 4) from the kinematics,
// f_body = alpha^T (a_ned - g e3), against the coordinated-turn closed form and free fall; the
// truth rebuilt from a logged run against the simulator's own aerodynamic specific force, within
// the first-order error of the logged velocity's backward difference; the CSV read back exactly
// and its errors naming the line.
#include "sim/flight_log.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "kinematics/euler.hpp"
#include "sim/simulator.hpp"
#include "sim_test_support.hpp"

namespace helix::sim {
namespace {

constexpr double kG = vehicle::kStandardGravity;

kinematics::Mat3<double> alpha_of(double phi, double theta, double psi) {
  return kinematics::dcm_from_euler321(kinematics::Euler321<double>{psi, theta, phi});
}

TEST(FlightLog, SpecificForceOfACoordinatedTurnIsGOverCosPhiUp) {
  // Level turn at bank phi, speed V: omega = g tan(phi) / V, centripetal a = omega V to the right
  // of the velocity; the specific force is -g / cos(phi) along b3, the load factor 1 / cos(phi).
  for (double phi : {-0.6, 0.2, 0.45}) {
    for (double psi : {-2.8, 0.0, 1.1}) {
      const double v = 25.0;
      const double omega = kG * std::tan(phi) / v;
      const Vec3 accel = omega * v * Vec3(-std::sin(psi), std::cos(psi), 0.0);
      const Vec3 f = specific_force_body(alpha_of(phi, 0.0, psi), accel, kG);
      EXPECT_LT((f - Vec3(0.0, 0.0, -kG / std::cos(phi))).norm(), 1e-12) << phi << ", " << psi;
      EXPECT_NEAR(f.norm() / kG, 1.0 / std::cos(phi), 1e-14);
    }
  }
}

TEST(FlightLog, SpecificForceInFreeFallIsZero) {
  const Vec3 f = specific_force_body(alpha_of(0.3, -0.7, 2.0), Vec3(0.0, 0.0, kG), kG);
  EXPECT_LT(f.norm(), 1e-15);
}

// The Lynx from its 20 m/s trim with collective and cyclic stepped (ideal actuators, 50 Hz):
// every step's truth logged and rebuilt from the row and the row before.
TEST(FlightLog, RebuiltSpecificForceFollowsTheSimulatorsAerodynamics) {
  Simulator sim(test::lynx(), ideal_config());
  const helix::test::TrimPoint& trim = test::level_trim();
  std::vector<Truth> truths = {sim.reset(trim.state, trim.controls).truth};
  vehicle::Controls<double> command = trim.controls;
  command.theta0_mr += 0.02;
  command.b1 += 0.01;
  for (int k = 0; k < 100; ++k) {
    const StepOutput& out = sim.step(command);
    ASSERT_TRUE(out.ok()) << out.reason;
    truths.push_back(out.truth);
  }
  auto accel = [&](const Truth& t) -> Vec3 {
    return t.state.alpha() * t.specific_force_body + Vec3(0.0, 0.0, kG);
  };
  double worst_change = 0.0;
  for (std::size_t k = 2; k < truths.size(); ++k) {
    const FlightLogRow before = to_log_row(truths[k - 1]);
    const Truth rebuilt = to_truth(to_log_row(truths[k]), &before, k, kG);
    const double change = (accel(truths[k]) - accel(truths[k - 1])).norm();
    const double error = (rebuilt.specific_force_body - truths[k].specific_force_body).norm();
    // The backward difference is the mean acceleration over the step: off by dt/2 |da/dt|.
    EXPECT_LE(error, 0.75 * change + 1e-4) << "step " << k;
    EXPECT_NEAR(rebuilt.load_factor, rebuilt.specific_force_body.norm() / kG, 1e-15);
    worst_change = std::max(worst_change, change);
  }
  EXPECT_GT(worst_change, 1e-2);  // the vehicle does manoeuvre
  const FlightLogRow first = to_log_row(truths[0]);
  const Truth at_rest = to_truth(first, nullptr, 0, kG);  // no row before: gravity only
  const Vec3 expected =
      kinematics::dcm_from_euler321(first.attitude).transpose() * Vec3(0.0, 0.0, -kG);
  EXPECT_LT((at_rest.specific_force_body - expected).norm(), 1e-12);
}

TEST(FlightLog, RebuiltTruthKeepsTheLoggedState) {
  Simulator sim(test::lynx(), ideal_config());
  const Truth truth = sim.reset(test::turn_trim().state, test::turn_trim().controls).truth;
  const FlightLogRow row = to_log_row(truth);
  const Truth back = to_truth(row, nullptr, 7, kG);
  EXPECT_EQ(back.step, 7u);
  EXPECT_EQ(back.time, truth.time);
  EXPECT_EQ(back.state.r_ned, truth.state.r_ned);
  EXPECT_EQ(back.state.omega_body, truth.state.omega_body);
  EXPECT_EQ(back.velocity_ned, truth.velocity_ned);
  EXPECT_LT((back.state.v_body - truth.state.v_body).norm(), 1e-12);  // alpha^T v_ned
  EXPECT_EQ(back.actuators.theta0_mr, truth.actuators.theta0_mr);
}

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("helix-flight-log-" + std::to_string(::getpid()) + "-" + name))
      .string();
}

TEST(FlightLog, WrittenRowsReadBackExactly) {
  const std::string path = temp_path("rows.csv");
  std::vector<FlightLogRow> rows(3);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const double s = 1.0 + 1.0 / std::sqrt(3.0 + static_cast<double>(i));
    FlightLogRow& r = rows[i];
    r.t = 0.02 * static_cast<double>(i) + s * 1e-3;
    r.r_ned = Vec3(s, -2 * s, 3 * s);
    r.v_ned = Vec3(4 * s, -5 * s, 6 * s);
    r.attitude = {0.3 * s, -0.2 * s, 0.1 * s};  // psi, theta, phi
    r.omega_body = Vec3(7 * s, -8 * s, 9 * s);
    r.controls = {0.01 * s, -0.02 * s, 0.03 * s, -0.04 * s};
  }
  {
    FlightLogWriter writer(path);
    for (const FlightLogRow& r : rows) writer.write(r);
  }
  const std::vector<FlightLogRow> back = read_flight_log(path).rows;
  ASSERT_EQ(back.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(back[i].t, rows[i].t);
    EXPECT_EQ(back[i].r_ned, rows[i].r_ned);
    EXPECT_EQ(back[i].v_ned, rows[i].v_ned);
    EXPECT_EQ(back[i].attitude.phi, rows[i].attitude.phi);
    EXPECT_EQ(back[i].attitude.theta, rows[i].attitude.theta);
    EXPECT_EQ(back[i].attitude.psi, rows[i].attitude.psi);
    EXPECT_EQ(back[i].omega_body, rows[i].omega_body);
    EXPECT_EQ(back[i].controls.a1, rows[i].controls.a1);
    EXPECT_EQ(back[i].controls.b1, rows[i].controls.b1);
    EXPECT_EQ(back[i].controls.theta0_mr, rows[i].controls.theta0_mr);
    EXPECT_EQ(back[i].controls.theta0_tr, rows[i].controls.theta0_tr);
  }
  std::filesystem::remove(path);
}

void expect_log_error(const std::string& text, const std::string& words) {
  const std::string path = temp_path("bad.csv");
  {
    std::ofstream out(path);
    out << text;
  }
  try {
    read_flight_log(path);
    ADD_FAILURE() << "accepted: " << text;
  } catch (const FlightLogError& e) {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

TEST(FlightLog, ErrorsNameTheLine) {
  const std::string header = std::string(kFlightLogHeader) + "\n";
  const std::string row = "0,1,2,3,4,5,6,0.1,0.2,0.3,0.01,0.02,0.03,0,0,0.2,0.1\n";
  expect_log_error("t,x\n" + row, "line 1: header");
  expect_log_error(header + "0,1,2\n", "line 2: 3 fields, expected 17");
  expect_log_error(header + "0,1,2,3,4,5,6,0.1,0.2,nan,0.01,0.02,0.03,0,0,0.2,0.1\n",
                   "line 2: field 10 'nan'");
  expect_log_error(header + row + row, "line 3: t must increase");
  expect_log_error(header, "no rows");
  expect_log_error(header + "0,1,2", "no rows, line 2 (5 bytes without an end of line");
  // A device never ends: refused before reading.
  EXPECT_THROW(
      {
        try {
          read_flight_log("/dev/zero");
        } catch (const FlightLogError& e) {
          EXPECT_NE(std::string(e.what()).find("'/dev/zero': not a regular file"),
                    std::string::npos)
              << e.what();
          throw;
        }
      },
      FlightLogError);
}

// Defect: a log cut by kill -9 (its last row partial) was refused whole. Now the complete rows
// play and the partial one is named; a cut that still parses as numbers is dropped as well.
TEST(FlightLog, APartialLastRowIsDroppedAndNamed) {
  const std::string path = temp_path("cut.csv");
  const std::string row = "0,1,2,3,4,5,6,0.1,0.2,0.3,0.01,0.02,0.03,0,0,0.2,0.1\n";
  const std::string next = "0.02,1,2,3,4,5,6,0.1,0.2,0.3,0.01,0.02,0.03,0,0,0.2,0.1";
  for (const std::size_t cut : {std::size_t{7}, next.size() - 2}) {  // mid-row; mid-last-number
    std::ofstream(path) << kFlightLogHeader << '\n' << row << next.substr(0, cut);
    const FlightLog log = read_flight_log(path);
    EXPECT_EQ(log.rows.size(), 1u);
    EXPECT_EQ(log.rows[0].t, 0.0);
    EXPECT_NE(log.dropped.find("line 3 (" + std::to_string(cut) + " bytes without an end of line"),
              std::string::npos)
        << log.dropped;
  }
  std::ofstream(path) << kFlightLogHeader << '\n' << row;
  EXPECT_TRUE(read_flight_log(path).dropped.empty());
  std::filesystem::remove(path);
}

// Defect: --record overwrote an existing log without a word.
TEST(FlightLog, AnExistingLogIsNotOverwrittenUnlessAsked) {
  const std::string path = temp_path("kept.csv");
  std::ofstream(path) << "earlier flight\n";
  try {
    FlightLogWriter writer(path);
    ADD_FAILURE() << "opened an existing log for writing";
  } catch (const FlightLogError& e) {
    EXPECT_NE(std::string(e.what()).find("already exists, not overwritten"), std::string::npos)
        << e.what();
  }
  std::ifstream kept(path);
  std::string first;
  std::getline(kept, first);
  EXPECT_EQ(first, "earlier flight");
  { FlightLogWriter replaced(path, true); }
  std::ifstream fresh(path);
  std::getline(fresh, first);
  EXPECT_EQ(first, kFlightLogHeader);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace helix::sim
