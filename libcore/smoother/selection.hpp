// Pass 2's choice among the candidates of a way-point (section III-A): the first candidate of
// smallest metric among those that fit the room checks (44), (51). The metric is the strategy's,
// the transition time t_AD (37), (50) / t_AF (59) or J_dist = xi^2 + eta^2, or eta when the
// way-point is decided for the room of the next one.
#pragma once

#include <cstddef>
#include <limits>
#include <optional>
#include <span>

#include "smoother/plan.hpp"

namespace helix::smoother {

// How the candidates of a way-point are ranked.
struct Ranking {
  Strategy strategy = Strategy::kMinimumTime;
  bool least_eta = false;  // decided for the room of the next way-point (44)

  double metric(double eta, double transition_time, double deviation) const {
    return least_eta ? eta : strategy == Strategy::kMinimumTime ? transition_time : deviation;
  }
  // Why a turn in the requested sense was picked by this ranking.
  Why why() const {
    return least_eta                            ? Why::kRoomForNext
           : strategy == Strategy::kMinimumTime ? Why::kMinimumTime
                                                : Why::kMinimumDeviation;
  }
};

struct Pick {
  int index = -1;     // into the candidates, -1 when none fits
  int evaluated = 0;  // candidates looked at
  int feasible = 0;   // candidates that fit
};

// One pass over `candidates`, no allocation: metric(candidate) is std::nullopt when the
// candidate does not fit, else its metric. Ties keep the earlier candidate; a NaN or infinite
// metric is never picked.
template <class Candidate, class Metric>
Pick pick_best(std::span<const Candidate> candidates, Metric&& metric) {
  Pick pick;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    ++pick.evaluated;
    const std::optional<double> m = metric(candidates[i]);
    if (!m) continue;
    ++pick.feasible;
    if (*m < best) {
      best = *m;
      pick.index = static_cast<int>(i);
    }
  }
  return pick;
}

}  // namespace helix::smoother
