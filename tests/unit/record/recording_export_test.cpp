// `helix record export` on a recording made here of encoded samples: flight.csv joins truth,
// estimate and tracking status per sim step, with r* = r_estimate - (r - r*) when the controller
// flew on the estimate (its y is the estimate's) and r_truth - (r - r*) when it flew on the truth
// (no estimate that step, or its y is the truth's), y from the truth by the
// closed forms of section IV-B, y* and u from the status; samples of another schema version or
// vehicle are skipped and counted; two vehicles without --vehicle-id are refused naming both.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "controlPubSubTypes.h"
#include "helix_dds/cdr.hpp"
#include "recording_export.hpp"
#include "vehiclePubSubTypes.h"

namespace helix::record {
namespace {

helix::Vec3 vec(double x, double y, double z) {
  helix::Vec3 v;
  v.x(x);
  v.y(y);
  v.z(z);
  return v;
}

helix::Time stamp(std::uint64_t step) {
  helix::Time t;
  t.sec(static_cast<std::int32_t>(step / 50));
  t.nanosec(static_cast<std::uint32_t>((step % 50) * 20000000));
  return t;
}

// Level-pitched flight: v_body = (10, 1, 0) m/s, theta = 0.1 rad, omega = (0.01, 0.02, 0.2).
helix::VehicleState truth(std::uint64_t step, const std::string& vehicle = "lynx-1") {
  helix::VehicleState s;
  s.schema_version(helix::SCHEMA_VERSION);
  s.vehicle_id(vehicle);
  s.stamp(stamp(step));
  s.sim_step(step);
  s.r_ned(vec(100.0 + step, -20.0, -50.0));
  s.v_body(vec(10.0, 1.0, 0.0));
  s.omega_body(vec(0.01, 0.02, 0.2));
  helix::Euler321 a;
  a.phi(0.0);
  a.theta(0.1);
  a.psi(0.3);
  s.attitude(a);
  s.load_factor(1.25);
  return s;
}

helix::StateEstimate estimate(std::uint64_t step) {
  helix::StateEstimate e;
  e.schema_version(helix::SCHEMA_VERSION);
  e.vehicle_id("lynx-1");
  e.stamp(stamp(step));
  e.sim_step(step);
  e.r_ned(vec(100.5 + step, -20.0, -51.0));  // 0.5 m north and 1 m above the truth
  return e;
}

// The controller's y: the estimate's (zero rates and angles) or the truth's p, q, phi, theta.
helix::TrackingStatus status(std::uint64_t step, bool on_truth) {
  helix::TrackingStatus s;
  helix::TrackingOutputs y;
  if (on_truth) {
    y.p(0.01);
    y.q(0.02);
    y.theta(0.1);
  }
  s.outputs(y);
  s.schema_version(helix::SCHEMA_VERSION);
  s.vehicle_id("lynx-1");
  s.stamp(stamp(step));
  s.sim_step(step);
  s.control_mode(helix::CONTROL_MODE_TRACKING);
  s.r_ned_error(vec(0.25, -0.5, 2.0));
  helix::TrackingOutputs g;
  g.speed(10.0);
  g.turn_rate(0.19);
  s.outputs_goal(g);
  s.load_factor_goal(1.2);
  helix::Controls u, u_goal;
  u.a1(0.01);
  u.b1(0.02);
  u.theta0_mr(0.2);
  u.theta0_tr(0.1);
  u_goal.a1(0.011);
  s.controls(u);
  s.controls_goal(u_goal);
  return s;
}

class RecordingExport : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("helix-export-test-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
    header_.start_ns = 1000000000;
    header_.topics = {
        {helix::TOPIC_VEHICLE_STATE, "helix::VehicleState", helix::SCHEMA_VERSION, ""},
        {helix::TOPIC_STATE_ESTIMATE, "helix::StateEstimate", helix::SCHEMA_VERSION, ""},
        {helix::TOPIC_TRACKING_STATUS, "helix::TrackingStatus", helix::SCHEMA_VERSION, ""}};
    file_ = (dir_ / "r.mcap").string();
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  template <class PubSubType>
  void append(RecordingWriter& w, std::uint32_t topic, const typename PubSubType::type& s) {
    std::vector<std::uint8_t> cdr;
    ASSERT_TRUE(dds::encode<PubSubType>(s, cdr));
    ASSERT_TRUE(w.append(topic, header_.start_ns + 1000, 0, cdr)) << w.reason;
  }

  std::vector<std::vector<std::string>> flight_rows(std::vector<std::string>* columns) const {
    std::ifstream in((dir_ / "csv" / "flight.csv").string());
    std::string line;
    std::vector<std::vector<std::string>> rows;
    bool first = true;
    while (std::getline(in, line)) {
      std::vector<std::string> f;
      std::stringstream s(line);
      std::string x;
      while (std::getline(s, x, ',')) f.push_back(x);
      if (first) {
        *columns = f;
        first = false;
      } else {
        rows.push_back(f);
      }
    }
    return rows;
  }

  std::filesystem::path dir_;
  RecordingHeader header_;
  std::string file_;
};

TEST_F(RecordingExport, FlightCsvJoinsTruthEstimateAndStatusPerStep) {
  {
    RecordingWriter w(file_, header_);
    // Steps 0 and 2 on the estimate, 1 without an estimate, 3 with one but flown on the truth.
    for (std::uint64_t k = 0; k < 4; ++k) {
      append<helix::VehicleStatePubSubType>(w, 0, truth(k));
      if (k != 1) append<helix::StateEstimatePubSubType>(w, 1, estimate(k));
      append<helix::TrackingStatusPubSubType>(w, 2, status(k, k == 1 || k == 3));
    }
    helix::VehicleState other = truth(4);
    other.schema_version(helix::SCHEMA_VERSION + 1);
    append<helix::VehicleStatePubSubType>(w, 0, other);
  }
  const ExportResult r = export_recording(file_, (dir_ / "csv").string(), "");
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_EQ(r.vehicle_id, "lynx-1");
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_EQ(r.warnings[0], "helix/vehicle_state: 1 samples of another schema version skipped");
  std::vector<std::string> columns;
  const auto rows = flight_rows(&columns);
  ASSERT_EQ(rows.size(), 4u);
  auto col = [&columns](const std::string& name) {
    return static_cast<std::size_t>(std::find(columns.begin(), columns.end(), name) -
                                    columns.begin());
  };
  for (std::size_t k = 0; k < 4; ++k) {
    const auto& row = rows[k];
    const bool on_truth = k == 1 || k == 3;
    auto at = [&](const std::string& name) { return std::stod(row.at(col(name))); };
    EXPECT_NEAR(at("t"), 0.02 * static_cast<double>(k), 1e-12);
    EXPECT_EQ(at("n"), 100.0 + static_cast<double>(k));
    // r* = r_feedback - (r - r*).
    const double north = on_truth ? 100.0 + k : 100.5 + k;
    const double down = on_truth ? -50.0 : -51.0;
    EXPECT_NEAR(at("n_goal"), north - 0.25, 1e-12);
    EXPECT_NEAR(at("e_goal"), -20.0 + 0.5, 1e-12);
    EXPECT_NEAR(at("d_goal"), down - 2.0, 1e-12);
    // y from the truth: |v| = sqrt(101); climb = -(alpha v).e3 = 10 sin(theta) (phi = 0);
    // Omega = (alpha omega).e3 = -sin(theta) p + cos(theta) r.
    EXPECT_NEAR(at("speed"), std::sqrt(101.0), 1e-12);
    EXPECT_NEAR(at("v_body_y"), 1.0, 1e-15);
    EXPECT_NEAR(at("climb_rate"), 10.0 * std::sin(0.1), 1e-12);
    EXPECT_NEAR(at("p"), 0.01, 1e-15);
    EXPECT_NEAR(at("q"), 0.02, 1e-15);
    EXPECT_NEAR(at("turn_rate"), -std::sin(0.1) * 0.01 + std::cos(0.1) * 0.2, 1e-12);
    EXPECT_NEAR(at("theta"), 0.1, 1e-15);
    EXPECT_EQ(at("speed_goal"), 10.0);
    EXPECT_EQ(at("turn_rate_goal"), 0.19);
    EXPECT_EQ(at("load_factor"), 1.25);
    EXPECT_EQ(at("load_factor_goal"), 1.2);
    EXPECT_EQ(at("theta0_mr"), 0.2);
    EXPECT_EQ(at("a1_goal"), 0.011);
    EXPECT_EQ(row.at(col("mode")), "tracking");
    // The estimate 0.5 m north and 1 m above the truth where it was fed back; 0 on the truth
    // (step 1: none recorded; step 3: recorded but not the feedback), as in-process.
    EXPECT_NEAR(at("estimate_error"), on_truth ? 0.0 : std::sqrt(0.25 + 1.0), 1e-12);
  }
}

TEST_F(RecordingExport, SeveralVehiclesNeedAChoice) {
  {
    RecordingWriter w(file_, header_);
    append<helix::VehicleStatePubSubType>(w, 0, truth(0, "lynx-1"));
    append<helix::VehicleStatePubSubType>(w, 0, truth(0, "lynx-2"));
    append<helix::VehicleStatePubSubType>(w, 0, truth(1, "lynx-2"));
  }
  const ExportResult refused = export_recording(file_, (dir_ / "csv").string(), "");
  EXPECT_FALSE(refused.ok());
  EXPECT_NE(refused.reason.find("several vehicles (lynx-1, lynx-2): choose one with --vehicle-id"),
            std::string::npos)
      << refused.reason;
  const ExportResult two = export_recording(file_, (dir_ / "csv").string(), "lynx-2");
  ASSERT_TRUE(two.ok()) << two.reason;
  EXPECT_EQ(two.files.at(0).rows, 2u);  // vehicle_state.csv
}

}  // namespace
}  // namespace helix::record
