// The simulator's sensor samples as the estimator receives them from the vehicle contract (what
// helix-sim publishes and services/convert converts: stamps, sequence numbers, the configured
// sigmas), fed in-process, and the simulator's truth in the estimator's state layout.
#pragma once

#include <cstdint>
#include <string>

#include "estimator/estimator.hpp"
#include "sim/simulator.hpp"

namespace helix::evaluation {

class SimFeed {
 public:
  // `config` is the estimator's (vehicle id, schema version stamped on the samples).
  SimFeed(const sim::SensorsConfig& sensors, const estimator::EstimatorConfig& config);

  // Feeds the samples released at this step in the order a lock-step service takes them: IMU
  // first, then heading, air data, GNSS. Returns how many were refused by the estimator.
  int feed(const sim::SensorFrame& frame, estimator::Estimator& estimator);

  estimator::ImuSample imu(const sim::ImuSample& s);
  estimator::GnssSample gnss(const sim::GnssSample& s);
  estimator::HeadingSample heading(const sim::HeadingSample& s);
  estimator::AirDataSample air_data(const sim::AirDataSample& s);

 private:
  estimator::SampleHeader header(std::uint64_t step, double time, std::uint64_t* sequence) const;

  sim::SensorsConfig sensors_;
  estimator::SampleHeader base_;
  std::uint64_t imu_seq_ = 0, gnss_seq_ = 0, heading_seq_ = 0, air_data_seq_ = 0;
};

// The truth in the estimator's layout: the simulator's state, its wind (horizontal, gust
// included) and the sensor errors the bias states estimate.
estimator::NominalState truth_state(const sim::Truth& truth, const sim::SensorErrors& errors);

}  // namespace helix::evaluation
