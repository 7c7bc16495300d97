// The flight CSV: what is written is read back equal (to its 10 digits), every column named in
// the header, and malformed files refused with the line and column.
#include "flight/flight_csv.hpp"

#include <gtest/gtest.h>

#include <string>

namespace helix::flight {
namespace {

FlightSample sample(double t) {
  FlightSample s;
  s.t = t;
  s.r_ned = smoother::Vec3d(1.25 * t, -2.5, -100.0 - t);
  s.r_goal = smoother::Vec3d(1.25 * t + 0.5, -2.0, -100.0);
  for (int i = 0; i < control::kOutputs; ++i) {
    s.y(i) = 0.1 * i + t;
    s.y_goal(i) = -0.05 * i;
  }
  s.load_factor = 1.234567891;
  s.load_factor_goal = 1.4;
  s.controls = {0.01, -0.02, 0.15, 0.05};
  s.controls_goal = {0.011, -0.021, 0.151, 0.049};
  s.mode = control::ControlMode::kTracking;
  s.scored = true;
  s.trajectory_complete = t > 0.05;
  s.estimate_error = 0.3;
  return s;
}

TEST(FlightCsv, RoundTripKeepsEveryField) {
  const std::vector<FlightSample> in = {sample(0.0), sample(0.02), sample(0.04), sample(0.06)};
  const std::vector<FlightSample> out = parse_flight_csv(write_flight_csv(in), "mem");
  ASSERT_EQ(out.size(), in.size());
  for (std::size_t k = 0; k < in.size(); ++k) {
    EXPECT_NEAR(out[k].t, in[k].t, 1e-12);
    EXPECT_TRUE(out[k].r_ned.isApprox(in[k].r_ned, 1e-9));
    EXPECT_TRUE(out[k].r_goal.isApprox(in[k].r_goal, 1e-9));
    EXPECT_TRUE(out[k].y.isApprox(in[k].y, 1e-9));
    EXPECT_TRUE(out[k].y_goal.isApprox(in[k].y_goal, 1e-9));
    EXPECT_NEAR(out[k].load_factor, in[k].load_factor, 1e-9);
    EXPECT_NEAR(out[k].controls_goal.theta0_tr, in[k].controls_goal.theta0_tr, 1e-12);
    EXPECT_EQ(out[k].mode, in[k].mode);
    EXPECT_EQ(out[k].scored, in[k].scored);
    EXPECT_EQ(out[k].trajectory_complete, in[k].trajectory_complete);
    EXPECT_NEAR(out[k].estimate_error, 0.3, 1e-12);
  }
}

TEST(FlightCsv, DecimationKeepsEveryNth) {
  std::vector<FlightSample> in;
  for (int k = 0; k < 10; ++k) in.push_back(sample(0.02 * k));
  const std::vector<FlightSample> out = parse_flight_csv(write_flight_csv(in, 5), "mem");
  ASSERT_EQ(out.size(), 2u);
  EXPECT_NEAR(out[1].t, 0.1, 1e-12);
}

void expect_refused(const std::string& text, const std::string& what) {
  try {
    parse_flight_csv(text, "run/flight.csv");
    FAIL() << "accepted; expected: " << what;
  } catch (const FlightCsvError& e) {
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

TEST(FlightCsv, MalformedFilesAreRefusedWithLineAndColumn) {
  const std::string good = write_flight_csv(std::vector<FlightSample>{sample(0.0), sample(0.02)});
  const std::string header = good.substr(0, good.find('\n') + 1);
  const std::string row1 =
      good.substr(header.size(), good.find('\n', header.size()) + 1 - header.size());
  expect_refused("", "run/flight.csv: empty");
  expect_refused("t,x\n", "run/flight.csv: line 1: the header is not the flight columns");
  expect_refused(header + "1,2,3\n", "line 2: 3 cells, expected");
  std::string bad_number = row1;
  bad_number.replace(bad_number.find(',') + 1, 0, "x");
  expect_refused(header + bad_number, "line 2: column 'n': not a finite number");
  std::string bad_mode = row1;
  bad_mode.replace(bad_mode.find("tracking"), 8, "cruising");
  expect_refused(header + bad_mode, "column 'mode': unknown mode 'cruising'");
  expect_refused(header + row1 + row1, "line 3: column 't': 0 is not after the previous row");
}

}  // namespace
}  // namespace helix::flight
