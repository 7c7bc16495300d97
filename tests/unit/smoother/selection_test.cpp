// Pass 2's choice rule (selection.hpp), on which identical plans depend: the first candidate of
// smallest metric among those that fit, never a NaN or infinite metric; the three metrics.
#include "smoother/selection.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <vector>

namespace helix::smoother {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Candidates are their metric; a negative one does not fit.
Pick pick(const std::vector<double>& metrics) {
  return pick_best(std::span<const double>(metrics), [](double m) -> std::optional<double> {
    if (m < 0.0) return std::nullopt;
    return m;
  });
}

TEST(Selection, TiesKeepTheEarlierCandidate) {
  const Pick p = pick({3.0, 1.0, 2.0, 1.0});
  EXPECT_EQ(p.index, 1);
  EXPECT_EQ(p.evaluated, 4);
  EXPECT_EQ(p.feasible, 4);
}

TEST(Selection, CandidatesThatDoNotFitAreCountedButNeverPicked) {
  const Pick p = pick({-1.0, 5.0, -0.5, 4.0});
  EXPECT_EQ(p.index, 3);
  EXPECT_EQ(p.evaluated, 4);
  EXPECT_EQ(p.feasible, 2);
  EXPECT_EQ(pick({-1.0, -2.0}).index, -1);
  const Pick none = pick({});
  EXPECT_EQ(none.index, -1);
  EXPECT_EQ(none.evaluated, 0);
}

TEST(Selection, NaNOrInfiniteMetricsAreNeverPicked) {
  EXPECT_EQ(pick({kNaN, kInf, 7.0, kNaN}).index, 2);
  const Pick p = pick({kNaN, kInf});
  EXPECT_EQ(p.index, -1);
  EXPECT_EQ(p.feasible, 2);
}

TEST(Selection, RankingMetricsAndReasons) {
  const double eta = 1.0, time = 2.0, deviation = 3.0;
  const Ranking time_ranking{Strategy::kMinimumTime, false};
  const Ranking deviation_ranking{Strategy::kMinimumDeviation, false};
  const Ranking room{Strategy::kMinimumDeviation, true};
  EXPECT_EQ(time_ranking.metric(eta, time, deviation), time);
  EXPECT_EQ(deviation_ranking.metric(eta, time, deviation), deviation);
  EXPECT_EQ(room.metric(eta, time, deviation), eta);
  EXPECT_EQ(time_ranking.why(), Why::kMinimumTime);
  EXPECT_EQ(deviation_ranking.why(), Why::kMinimumDeviation);
  EXPECT_EQ(room.why(), Why::kRoomForNext);
}

}  // namespace
}  // namespace helix::smoother
