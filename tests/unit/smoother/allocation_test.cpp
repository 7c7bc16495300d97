// plan() allocates nothing: a counting global operator new around planning and sampling, for
// the reference mission in every mode, random missions and rejections.
#include <gtest/gtest.h>

#include <cstdlib>
#include <random>

#include "allocation_counter.hpp"
#include "smoother/smoother.hpp"
#include "test_support.hpp"

namespace helix::smoother::test {
namespace {

TEST(SmootherAllocations, PlanAllocatesNothing) {
  const RandomMission reference = reference_mission();
  std::mt19937_64 rng(99);
  std::vector<RandomMission> missions;
  for (int i = 0; i < 200; ++i) missions.push_back(random_mission(rng));
  const Mission bad_mission{};
  Smoother smoother(kinematic_library(false));
  int planned = 0;
  const long before = helix::test::allocation_count();
  for (PlanningMode mode : {PlanningMode::kCompatibilized, PlanningMode::kInstantSwitch,
                            PlanningMode::kCosineInterpolation}) {
    PlanOptions options;
    options.mode = mode;
    planned += smoother.plan(reference.mission(), options).ok();
  }
  for (const RandomMission& m : missions) {
    PlanOptions options;
    options.strategy = planned % 2 ? Strategy::kMinimumDeviation : Strategy::kMinimumTime;
    planned += smoother.plan(m.mission(), options).ok();
  }
  smoother.plan(bad_mission);
  const long after = helix::test::allocation_count();
  EXPECT_EQ(after - before, 0);
  EXPECT_GT(planned, 100);
  // The counter works.
  auto* probe = new int(3);
  EXPECT_EQ(helix::test::allocation_count(), after + 1);
  delete probe;
}

}  // namespace
}  // namespace helix::smoother::test
