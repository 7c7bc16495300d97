// Measurement error of one sensor channel: white noise, constant bias and an optional random-walk
// bias (b_{k+1} = b_k + bias_walk sqrt(T) n_k at sample period T), the usual IMU/GNSS error model
// (Groves, Principles of GNSS, Inertial and Multisensor Integrated Navigation Systems, 2013, §4.4).
#pragma once

#include <cmath>

#include "sim/dynamics.hpp"
#include "sim/random.hpp"

namespace helix::sim {

struct ScalarNoise {
  double noise_sd = 0.0;   // white noise standard deviation per sample
  double bias = 0.0;       // constant bias
  double bias_walk = 0.0;  // random-walk bias intensity, units per sqrt(s)
};

struct VectorNoise {
  Vec3 noise_sd = Vec3::Zero();
  Vec3 bias = Vec3::Zero();
  Vec3 bias_walk = Vec3::Zero();
};

// Bias-walk state of a channel and its error draw.
class ScalarError {
 public:
  double measure(const ScalarNoise& noise, double truth, double period, Rng& rng) {
    const double value = truth + noise.bias + walk_ + noise.noise_sd * rng.normal();
    last_walk_ = walk_;
    if (noise.bias_walk > 0.0) walk_ += noise.bias_walk * std::sqrt(period) * rng.normal();
    return value;
  }
  void reset() {
    walk_ = 0.0;
    last_walk_ = 0.0;
  }
  // The random-walk part of the last measurement.
  double last_walk() const { return last_walk_; }

 private:
  double walk_ = 0.0;
  double last_walk_ = 0.0;
};

class VectorError {
 public:
  Vec3 measure(const VectorNoise& noise, const Vec3& truth, double period, Rng& rng) {
    Vec3 value;
    for (int i = 0; i < 3; ++i) {
      const ScalarNoise axis{noise.noise_sd[i], noise.bias[i], noise.bias_walk[i]};
      value[i] = axes_[i].measure(axis, truth[i], period, rng);
    }
    return value;
  }
  void reset() {
    for (ScalarError& a : axes_) a.reset();
  }
  Vec3 last_walk() const {
    return Vec3(axes_[0].last_walk(), axes_[1].last_walk(), axes_[2].last_walk());
  }

 private:
  ScalarError axes_[3];
};

}  // namespace helix::sim
