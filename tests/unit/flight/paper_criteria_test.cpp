// The figures judged on hand-made metrics: each criterion met and missed at its bound,
// divergence counted for the instant plan and against the others, a missing run never met.
#include "flight/paper_criteria.hpp"

#include <gtest/gtest.h>

namespace helix::flight {
namespace {

ExperimentRun run(PlanKind plan, bool noise, double n, double rms, double max) {
  ExperimentRun r;
  r.plan = plan;
  r.noise = noise;
  r.metrics.max_load_factor = n;
  r.metrics.rms_position_error = rms;
  r.metrics.max_position_error = max;
  return r;
}

std::vector<bool> met(const std::vector<ExperimentRun>& runs) {
  std::vector<bool> m;
  for (const Criterion& c : paper_criteria(runs)) m.push_back(c.met);
  return m;
}

TEST(PaperCriteria, ThePapersOutcomeMeetsEveryOne) {
  std::vector<ExperimentRun> runs = {run(PlanKind::kCompatibilized, true, 1.59, 0.9, 2.9),
                                     run(PlanKind::kInstant, true, 2.8, 10, 30),
                                     run(PlanKind::kInstant, false, 1.0, 10, 30),
                                     run(PlanKind::kCosine, true, 2.2, 5, 15)};
  runs[2].metrics.diverged = true;  // instant without noise: diverged
  runs[2].metrics.divergence = "position error [m] 51 at t = 80 s";
  const std::vector<bool> m = met(runs);
  ASSERT_EQ(m.size(), 7u);
  for (std::size_t i = 0; i < m.size(); ++i) EXPECT_TRUE(m[i]) << i;
  EXPECT_NE(paper_criteria(runs)[5].measured.find("diverged: position error"), std::string::npos);
}

TEST(PaperCriteria, EachBoundMissedJustPastIt) {
  const std::vector<ExperimentRun> runs = {run(PlanKind::kCompatibilized, true, 1.61, 1.01, 3.01),
                                           run(PlanKind::kInstant, true, 2.49, 10, 30),
                                           run(PlanKind::kInstant, false, 2.49, 10, 30),
                                           run(PlanKind::kCosine, true, 2.6, 5, 15)};
  const std::vector<bool> m = met(runs);
  ASSERT_EQ(m.size(), 7u);
  EXPECT_TRUE(m[0]);                                                   // no divergence
  for (std::size_t i = 1; i < m.size(); ++i) EXPECT_FALSE(m[i]) << i;  // cosine above instant
}

TEST(PaperCriteria, ADivergedCompatibilizedRunAndMissingRunsMeetNothing) {
  std::vector<ExperimentRun> runs = {run(PlanKind::kCompatibilized, true, 1.2, 0.1, 0.2)};
  runs[0].metrics.diverged = true;
  const std::vector<Criterion> c = paper_criteria(runs);
  for (const Criterion& x : c) EXPECT_FALSE(x.met) << x.what;
  EXPECT_EQ(c.back().measured, "no run");
}

}  // namespace
}  // namespace helix::flight
