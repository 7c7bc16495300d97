// Bad input is rejected, counted and leaves no trace: an estimator fed a clean flight and one fed
// the same flight with bad samples mixed in end bit-identical, and the second counts each bad
// sample under its reason.
#include <gtest/gtest.h>

#include <cstring>
#include <limits>

#include "estimator_flight.hpp"

namespace helix::estimator {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

class BadInput : public ::testing::Test {
 protected:
  static const test::Recording& recording() {
    static const test::Recording r = test::record_flight(sim::SimConfig{}, EstimatorConfig{},
                                                         evaluation::manoeuvring_scenario(), 20.0);
    return r;
  }
  // Feeds the clean flight to `e`, calling `inject` after step k's samples.
  template <class Inject>
  static void fly(Estimator& e, Inject inject) {
    const auto& steps = recording().steps;
    for (std::size_t k = 0; k < steps.size(); ++k) {
      test::feed(e, steps[k]);
      inject(k, steps[k]);
    }
  }
  static void expect_same(const Estimator& a, const Estimator& b) {
    EXPECT_EQ(a.estimate().state.r_ned, b.estimate().state.r_ned);
    EXPECT_EQ(a.estimate().state.v_ned, b.estimate().state.v_ned);
    EXPECT_EQ(a.estimate().state.attitude.coeffs(), b.estimate().state.attitude.coeffs());
    EXPECT_EQ(a.estimate().state.accel_bias_body, b.estimate().state.accel_bias_body);
    EXPECT_TRUE(a.covariance() == b.covariance());
    EXPECT_EQ(a.status().status, b.status().status);
  }
  static std::uint64_t rejected(const Estimator& e, Stream s, Rejection r) {
    return e.counters(s).rejected[static_cast<int>(r)];
  }
};

TEST_F(BadInput, EachBadSampleIsRejectedCountedAndHarmless) {
  EstimatorConfig config;
  Estimator clean(config), dirty(config);
  fly(clean, [](std::size_t, const test::Step&) {});
  std::vector<std::string> reasons;
  const auto expect = [&reasons](const UpdateResult& r, Rejection why) {
    EXPECT_FALSE(r.ok());
    EXPECT_EQ(r.rejection, why) << r.reason.data();
    EXPECT_GT(std::strlen(r.reason.data()), 10u);
    reasons.emplace_back(r.reason.data());
  };
  fly(dirty, [&](std::size_t k, const test::Step& s) {
    if (k == 300 && s.imu) {  // 6 s, initialised: one of each bad IMU sample
      ImuSample bad = s.imu_sample;
      bad.header.sequence_number += 1000;
      bad.header.stamp += 0.001;
      ImuSample nan = bad;
      nan.omega_body.y() = kNaN;
      expect(dirty.update(nan), Rejection::kNonFinite);
      ImuSample inf = bad;
      inf.specific_force_body.z() = -kInf;
      expect(dirty.update(inf), Rejection::kNonFinite);
      ImuSample fast = bad;
      fast.omega_body.x() = 50.0;
      expect(dirty.update(fast), Rejection::kOutOfRange);
      ImuSample backwards = bad;
      backwards.header.stamp -= 0.5;
      expect(dirty.update(backwards), Rejection::kTimeBackwards);
      expect(dirty.update(s.imu_sample), Rejection::kDuplicate);  // same sequence number
      ImuSample same_stamp = s.imu_sample;
      same_stamp.header.sequence_number += 1;
      expect(dirty.update(same_stamp), Rejection::kDuplicate);
      ImuSample other = bad;
      std::strcpy(other.header.vehicle_id.data(), "lynx-2");
      expect(dirty.update(other), Rejection::kOtherVehicle);
      ImuSample version = bad;
      version.header.schema_version = 7;
      expect(dirty.update(version), Rejection::kSchemaVersion);
      ImuSample stamp = bad;
      stamp.header.stamp = kNaN;
      expect(dirty.update(stamp), Rejection::kNonFinite);
    }
    if (k == 405 && s.gnss) {  // 8.1 s: fixes arrive at steps 5, 15, 25, ...
      GnssSample bad = s.gnss_sample;
      bad.header.sequence_number += 1000;
      bad.header.stamp += 0.001;
      GnssSample nan = bad;
      nan.r_ned.x() = kNaN;
      expect(dirty.update(nan), Rejection::kNonFinite);
      GnssSample sigma = bad;
      sigma.v_ned_sigma.z() = kInf;
      expect(dirty.update(sigma), Rejection::kNonFinite);
      GnssSample far = bad;
      far.r_ned.y() = 2e6;
      expect(dirty.update(far), Rejection::kOutOfRange);
      GnssSample negative = bad;
      negative.r_ned_sigma.x() = -1.0;
      expect(dirty.update(negative), Rejection::kOutOfRange);
      GnssSample old = bad;
      old.header.stamp = s.gnss_sample.header.stamp - 0.5;
      expect(dirty.update(old), Rejection::kTimeBackwards);
      GnssSample other = bad;
      std::strcpy(other.header.vehicle_id.data(), "");
      expect(dirty.update(other), Rejection::kOtherVehicle);
      GnssSample version = bad;
      version.header.schema_version = 0;
      expect(dirty.update(version), Rejection::kSchemaVersion);
      GnssSample future = bad;
      future.header.stamp += 10.0;
      expect(dirty.update(future), Rejection::kOutOfRange);
    }
    if (k == 410 && s.heading) {
      HeadingSample bad = s.heading_sample;
      bad.header.sequence_number += 1000;
      bad.header.stamp += 0.001;
      HeadingSample wrapped = bad;
      wrapped.heading = 4.0;
      expect(dirty.update(wrapped), Rejection::kOutOfRange);
      HeadingSample nan = bad;
      nan.heading = kNaN;
      expect(dirty.update(nan), Rejection::kNonFinite);
      expect(dirty.update(s.heading_sample), Rejection::kDuplicate);
    }
    if (k == 421 && s.air_data) {  // air data arrive at odd steps
      AirDataSample bad = s.air_data_sample;
      bad.header.sequence_number += 1000;
      bad.header.stamp += 0.001;
      AirDataSample negative = bad;
      negative.airspeed = -3.0;
      expect(dirty.update(negative), Rejection::kOutOfRange);
      AirDataSample high = bad;
      high.baro_altitude = 1e5;
      expect(dirty.update(high), Rejection::kOutOfRange);
      AirDataSample inf = bad;
      inf.baro_altitude = kInf;
      expect(dirty.update(inf), Rejection::kNonFinite);
    }
  });
  expect_same(clean, dirty);
  EXPECT_EQ(rejected(dirty, Stream::kImu, Rejection::kNonFinite), 3u);
  EXPECT_EQ(rejected(dirty, Stream::kImu, Rejection::kOutOfRange), 1u);
  EXPECT_EQ(rejected(dirty, Stream::kImu, Rejection::kTimeBackwards), 1u);
  EXPECT_EQ(rejected(dirty, Stream::kImu, Rejection::kDuplicate), 2u);
  EXPECT_EQ(rejected(dirty, Stream::kImu, Rejection::kOtherVehicle), 1u);
  EXPECT_EQ(rejected(dirty, Stream::kImu, Rejection::kSchemaVersion), 1u);
  EXPECT_EQ(rejected(dirty, Stream::kGnss, Rejection::kNonFinite), 2u);
  EXPECT_EQ(rejected(dirty, Stream::kGnss, Rejection::kOutOfRange), 3u);
  EXPECT_EQ(rejected(dirty, Stream::kGnss, Rejection::kTimeBackwards), 1u);
  EXPECT_EQ(rejected(dirty, Stream::kGnss, Rejection::kOtherVehicle), 1u);
  EXPECT_EQ(rejected(dirty, Stream::kGnss, Rejection::kSchemaVersion), 1u);
  EXPECT_EQ(rejected(dirty, Stream::kHeading, Rejection::kOutOfRange), 1u);
  EXPECT_EQ(rejected(dirty, Stream::kHeading, Rejection::kNonFinite), 1u);
  EXPECT_EQ(rejected(dirty, Stream::kHeading, Rejection::kDuplicate), 1u);
  EXPECT_EQ(rejected(dirty, Stream::kAirData, Rejection::kOutOfRange), 2u);
  EXPECT_EQ(rejected(dirty, Stream::kAirData, Rejection::kNonFinite), 1u);
  for (int s = 0; s < kStreams; ++s) {
    EXPECT_EQ(dirty.counters(static_cast<Stream>(s)).accepted,
              clean.counters(static_cast<Stream>(s)).accepted);
  }
  for (const std::string& r : reasons) std::printf("  rejected: %s\n", r.c_str());
}

TEST_F(BadInput, DroppedSequenceNumbersAreCountedAsLost) {
  Estimator clean(EstimatorConfig{}), gapped(EstimatorConfig{});
  fly(clean, [](std::size_t, const test::Step&) {});
  const auto& steps = recording().steps;
  std::uint64_t shift = 0;
  for (std::size_t k = 0; k < steps.size(); ++k) {
    test::Step s = steps[k];
    if (k == 200 || k == 600) shift += 3;  // three IMU samples "lost" upstream, twice
    s.imu_sample.header.sequence_number += shift;
    test::feed(gapped, s);
  }
  EXPECT_EQ(gapped.counters(Stream::kImu).lost, 6u);
  EXPECT_EQ(clean.counters(Stream::kImu).lost, 0u);
  expect_same(clean, gapped);
}

TEST_F(BadInput, MeasurementsOlderThanTheHorizonAreTooLate) {
  Estimator e(EstimatorConfig{});
  const auto& steps = recording().steps;
  for (std::size_t k = 0; k < 600; ++k) {
    test::Step s = steps[k];
    s.gnss = s.gnss && k < 500;  // the GNSS stream goes quiet at 10 s
    test::feed(e, s);
  }
  // At 12 s a fix stamped 11.5 s: in order for its stream, older than the horizon.
  GnssSample late = steps[495].gnss_sample;
  late.header.stamp = 11.5;
  late.header.sequence_number += 1;
  const UpdateResult& r = e.update(late);
  EXPECT_EQ(r.rejection, Rejection::kTooLate) << r.reason.data();
  EXPECT_EQ(rejected(e, Stream::kGnss, Rejection::kTooLate), 1u);
}

// Three IMU samples missing: FAILED while the IMU is silent, then the gap (0.08 s <= max_gap) is
// bridged and the estimate carries on without re-initialisation.
TEST_F(BadInput, ShortImuGapIsBridged) {
  Estimator clean(EstimatorConfig{}), gapped(EstimatorConfig{});
  const auto& steps = recording().steps;
  bool failed = false;
  double worst = 0.0;
  for (std::size_t k = 0; k < steps.size(); ++k) {
    test::feed(clean, steps[k]);
    test::Step s = steps[k];
    s.imu = s.imu && (k < 500 || k > 502);
    test::feed(gapped, s);
    if (k >= 500 && k <= 502) failed = failed || gapped.status().status == Status::kFailed;
    if (k > 502) {
      EXPECT_EQ(gapped.status().status, Status::kOk) << k << ": " << gapped.status().reason.data();
      worst =
          std::max(worst, (gapped.estimate().state.r_ned - clean.estimate().state.r_ned).norm());
    }
  }
  EXPECT_TRUE(failed);
  std::printf("[ measured ] 3 IMU samples missing: largest position difference afterwards %.3f m\n",
              worst);
  EXPECT_LT(worst, 0.1);
  EXPECT_EQ(gapped.counters(Measurement::kHeading).dropped, 0u);
}

}  // namespace
}  // namespace helix::estimator
