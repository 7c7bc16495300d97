// Sensors: statistics of a long run (200 s) against the configured noise, bias, random walk and
// rate; delays exact to the step, standalone and inside the simulator.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/sensors.hpp"
#include "sim/simulator.hpp"
#include "sim_test_support.hpp"

namespace helix::sim {
namespace {

using test::kStep;

Truth constant_truth(std::uint64_t k) {
  Truth t;
  t.step = k;
  t.time = k * kStep;
  t.state.omega_body = Vec3(0.01, -0.02, 0.03);
  t.state.attitude.psi = 0.5;
  t.state.r_ned = Vec3(100.0, -50.0, -120.0);
  t.velocity_ned = Vec3(20.0, 1.0, -0.5);
  t.specific_force_body = Vec3(0.3, -0.1, -9.8);
  t.airspeed = 20.0;
  return t;
}

struct Stats {
  std::vector<double> values;
  double mean() const {
    double s = 0.0;
    for (double v : values) s += v;
    return s / values.size();
  }
  double sd() const {
    const double m = mean();
    double s = 0.0;
    for (double v : values) s += (v - m) * (v - m);
    return std::sqrt(s / (values.size() - 1));
  }
};

SensorsConfig test_config() {
  SensorsConfig c;
  c.imu.timing = {true, 50.0, 0};
  c.imu.angular_rate = {Vec3(1e-3, 2e-3, 3e-3), Vec3(1e-4, -2e-4, 5e-4), Vec3::Zero()};
  c.imu.specific_force = {Vec3::Constant(0.05), Vec3(0.02, 0.0, -0.03), Vec3::Zero()};
  c.gnss.timing = {true, 5.0, 0};
  c.gnss.position = {Vec3(1.5, 1.5, 3.0), Vec3(0.5, -0.5, 1.0), Vec3::Zero()};
  c.gnss.velocity = {Vec3::Zero(), Vec3::Zero(), Vec3(0.02, 0.02, 0.02)};
  c.heading.timing = {true, 10.0, 0};
  c.heading.heading = {0.01, 0.005, 0.0};
  c.air_data.timing = {true, 25.0, 0};
  c.air_data.airspeed = {0.5, 0.2, 0.0};
  c.air_data.altitude = {0.3, 1.0, 0.0};
  return c;
}

TEST(Sensors, LongRunStatisticsMatchTheConfiguration) {
  const SensorsConfig c = test_config();
  Sensors sensors(c, kStep, 7);
  const int steps = 10000;  // 200 s
  Stats gyro_x, gyro_z, accel_z, pos_n, pos_d, heading, airspeed, baro;
  std::vector<Vec3> vel;
  int imu_count = 0, gnss_count = 0, heading_count = 0, air_count = 0;
  double last_gnss_time = -1.0;
  for (int k = 0; k < steps; ++k) {
    const SensorFrame& f = sensors.update(constant_truth(k));
    const Truth t = constant_truth(k);
    if (f.imu.valid) {
      ++imu_count;
      gyro_x.values.push_back(f.imu.angular_rate_body.x() - t.state.omega_body.x());
      gyro_z.values.push_back(f.imu.angular_rate_body.z() - t.state.omega_body.z());
      accel_z.values.push_back(f.imu.specific_force_body.z() - t.specific_force_body.z());
    }
    if (f.gnss.valid) {
      ++gnss_count;
      if (last_gnss_time >= 0.0) {
        EXPECT_NEAR(f.gnss.time - last_gnss_time, 0.2, 1e-12);
      }
      last_gnss_time = f.gnss.time;
      pos_n.values.push_back(f.gnss.position_ned.x() - t.state.r_ned.x());
      pos_d.values.push_back(f.gnss.position_ned.z() - t.state.r_ned.z());
      vel.push_back(f.gnss.velocity_ned - t.velocity_ned);
    }
    if (f.heading.valid) {
      ++heading_count;
      heading.values.push_back(f.heading.heading - t.state.attitude.psi);
    }
    if (f.air_data.valid) {
      ++air_count;
      airspeed.values.push_back(f.air_data.airspeed - t.airspeed);
      baro.values.push_back(f.air_data.baro_altitude + t.state.r_ned.z());
    }
  }
  EXPECT_EQ(imu_count, 10000);
  EXPECT_EQ(gnss_count, 1000);
  EXPECT_EQ(heading_count, 2000);
  EXPECT_EQ(air_count, 5000);
  // Mean within 4 standard errors, sd within 4 standard errors of a sample sd (sd / sqrt(2n)).
  const auto check = [](const Stats& s, double bias, double sd) {
    const double n = static_cast<double>(s.values.size());
    EXPECT_NEAR(s.mean(), bias, 4.0 * sd / std::sqrt(n));
    EXPECT_NEAR(s.sd(), sd, 4.0 * sd / std::sqrt(2.0 * n));
  };
  check(gyro_x, 1e-4, 1e-3);
  check(gyro_z, 5e-4, 3e-3);
  check(accel_z, -0.03, 0.05);
  check(pos_n, 0.5, 1.5);
  check(pos_d, 1.0, 3.0);
  check(heading, 0.005, 0.01);
  check(airspeed, 0.2, 0.5);
  check(baro, 1.0, 0.3);
  // Velocity: random walk only; its increments over 0.2 s have sd bias_walk sqrt(0.2).
  Stats increments;
  for (std::size_t i = 1; i < vel.size(); ++i)
    increments.values.push_back(vel[i].x() - vel[i - 1].x());
  check(increments, 0.0, 0.02 * std::sqrt(0.2));
  std::printf(
      "[ measured ] gyro x bias %.3e sd %.3e; gnss N bias %.3f sd %.3f; baro bias %.3f sd "
      "%.3f\n",
      gyro_x.mean(), gyro_x.sd(), pos_n.mean(), pos_n.sd(), baro.mean(), baro.sd());
}

TEST(Sensors, DelayIsExactToTheStep) {
  SensorsConfig c = test_config();
  c.imu.timing = {true, 50.0, 3};
  c.gnss.timing = {true, 10.0, 7};  // period 5 steps, delay 7 steps
  c.imu.angular_rate = VectorNoise{};
  c.gnss.position = VectorNoise{};
  Sensors sensors(c, kStep, 1);
  const int jump = 20;  // truth steps at k = 20
  for (int k = 0; k < 60; ++k) {
    Truth t = constant_truth(k);
    if (k >= jump) {
      t.state.omega_body.x() = 1.0;
      t.state.r_ned.x() = 500.0;
    }
    const SensorFrame& f = sensors.update(t);
    if (k < 3) {
      EXPECT_FALSE(f.imu.valid);
    }
    if (k >= 3) {
      ASSERT_TRUE(f.imu.valid) << k;
      EXPECT_NEAR(f.imu.time, (k - 3) * kStep, 1e-12);
      EXPECT_EQ(f.imu.step, static_cast<std::uint64_t>(k - 3));
      EXPECT_EQ(f.imu.angular_rate_body.x(), k >= jump + 3 ? 1.0 : 0.01) << k;
    }
    const bool gnss_due = k >= 7 && (k - 7) % 5 == 0;
    EXPECT_EQ(f.gnss.valid, gnss_due) << k;
    if (gnss_due) {
      EXPECT_EQ(f.gnss.position_ned.x(), k - 7 >= jump ? 500.0 : 100.0) << k;
    }
  }
}

// Injected faults: no GNSS fix in the outage window, one offset fix at the jump, every fix
// offset from the offset time on, the IMU repeating its values while frozen. The sensor errors
// reported are the configured biases plus the walks of the last sample.
TEST(Sensors, InjectedFaultsAndErrors) {
  SensorsConfig c = test_config();
  c.gnss.position = {Vec3::Zero(), Vec3(0.5, 0.0, 0.0), Vec3::Zero()};
  c.faults.gnss_outage_start = 2.0;
  c.faults.gnss_outage_duration = 1.0;
  c.faults.gnss_jump_time = 4.0;
  c.faults.gnss_jump = Vec3(50.0, 0.0, 0.0);
  c.faults.gnss_offset_time = 6.0;
  c.faults.gnss_offset = Vec3(0.0, 20.0, 0.0);
  c.faults.imu_freeze_start = 8.0;
  c.faults.imu_freeze_duration = 0.5;
  Sensors sensors(c, kStep, 3);
  int fixes_in_outage = 0, jumps = 0, offset = 0, frozen = 0;
  ImuSample previous;
  for (std::uint64_t k = 0; k < 500; ++k) {
    const SensorFrame& f = sensors.update(constant_truth(k));
    const double t = k * kStep;
    if (f.gnss.valid) {
      const Vec3 e = f.gnss.position_ned - constant_truth(k).state.r_ned - c.gnss.position.bias;
      fixes_in_outage += t >= 2.0 && t < 3.0;
      jumps += std::abs(e.x() - 50.0) < 1e-9;
      offset += t >= 6.0 && std::abs(e.y() - 20.0) < 1e-9;
      EXPECT_LT(std::abs(e.y()), t >= 6.0 ? 20.0 + 1e-9 : 1e-9);
    }
    if (f.imu.valid && k > 0) {
      const bool same = f.imu.angular_rate_body == previous.angular_rate_body &&
                        f.imu.specific_force_body == previous.specific_force_body;
      EXPECT_EQ(same, t >= 8.0 && t < 8.5) << t;
      frozen += same;
      previous = f.imu;
    } else if (f.imu.valid) {
      previous = f.imu;
    }
  }
  EXPECT_EQ(fixes_in_outage, 0);
  EXPECT_EQ(jumps, 1);
  EXPECT_EQ(offset, 20);  // 6.0 .. 9.8 s at 5 Hz
  EXPECT_EQ(frozen, 25);
  const SensorErrors errors = sensors.errors();
  EXPECT_EQ(errors.angular_rate, c.imu.angular_rate.bias);
  EXPECT_EQ(errors.gnss_position, c.gnss.position.bias);
  EXPECT_EQ(errors.heading, c.heading.heading.bias);
  EXPECT_EQ(errors.baro_altitude, c.air_data.altitude.bias);
}

TEST(Sensors, RateMustDivideTheControlRate) {
  EXPECT_EQ(period_steps(50.0, 0.02), 1);
  EXPECT_EQ(period_steps(5.0, 0.02), 10);
  EXPECT_EQ(period_steps(30.0, 0.02), 0);
  EXPECT_EQ(period_steps(100.0, 0.02), 0);
}

TEST(Sensors, SimulatorGnssLagsTheTruthByItsDelay) {
  SimConfig config = ideal_config();
  config.sensors.gnss.timing = {true, 10.0, 4};
  Simulator sim(test::lynx(), config);
  const helix::test::TrimPoint& trim = test::level_trim();
  std::vector<Vec3> truth{sim.reset(trim.state, trim.controls).truth.state.r_ned};
  for (int k = 1; k <= 100; ++k) {
    const StepOutput& out = sim.step(trim.controls);
    truth.push_back(out.truth.state.r_ned);
    const bool due = k >= 4 && (k - 4) % 5 == 0;
    ASSERT_EQ(out.sensors.gnss.valid, due) << k;
    if (due) {
      EXPECT_EQ(out.sensors.gnss.position_ned, truth[k - 4]) << k;
      EXPECT_DOUBLE_EQ(out.sensors.gnss.time, (k - 4) * sim.step_period());
    }
  }
}

}  // namespace
}  // namespace helix::sim
