// The model cache changes nothing: one combined evaluation is bit for bit what rhs() and
// path_outputs() give, the cache answers what the model answers (also when two states collide
// in one slot) while evaluating each state once, and a maneuver solved with and without it has
// the same grid to the last bit. That it saves evaluations is measured here too; its speed is
// the benchmark's (BM_ManeuverLevelToTurn30).
#include "primitives/model_cache.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "primitives/maneuver_solver.hpp"
#include "test_support.hpp"

namespace helix::primitives {
namespace model_cache_test {

using test::lynx;
using test::request;

template <class A, class B>
bool same_bits(const A& a, const B& b) {
  static_assert(sizeof(a) == sizeof(b));
  return std::memcmp(&a, &b, sizeof(a)) == 0;
}

bool same_bits(const PathOutputs& a, const PathOutputs& b) {
  return same_bits(a.load_factor, b.load_factor) && same_bits(a.power_ratio, b.power_ratio) &&
         same_bits(a.d_load_factor, b.d_load_factor) && same_bits(a.d_power_ratio, b.d_power_ratio);
}

// The trim of level flight at 30 m/s as a transcription state, and random states around it.
std::vector<StateVec> states() {
  const TrimSolution trim = solve_trim(lynx(), request(30.0, 0.0, 0.0));
  EXPECT_TRUE(trim.ok()) << trim.reason;
  StateVec z = StateVec::Zero();
  z.segment<3>(ix::kV) = trim.trim.v_body;
  z(ix::kPhi) = trim.trim.attitude.phi;
  z(ix::kTheta) = trim.trim.attitude.theta;
  z(ix::kU + 0) = trim.trim.controls.a1;
  z(ix::kU + 1) = trim.trim.controls.b1;
  z(ix::kU + 2) = trim.trim.controls.theta0_mr;
  z(ix::kU + 3) = trim.trim.controls.theta0_tr;
  std::vector<StateVec> out{z};
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 0.02);
  for (int i = 0; i < 20; ++i) {
    StateVec d;
    for (int k = 0; k < kNz; ++k) d(k) = noise(rng);
    out.push_back(z + d.cwiseProduct(z.cwiseAbs() + StateVec::Ones()));
  }
  return out;
}

TEST(ModelCache, OneEvaluationIsBitForBitTheModelsRhsAndPathOutputs) {
  const vehicle::Environment env;
  for (const StateVec& z : states()) {
    RhsJacobian a;
    const RhsVec f_jet = rhs(lynx(), env, z, &a);
    const RhsVec f = rhs(lynx(), env, z, nullptr);
    const ModelEvaluation with = evaluate_model(lynx(), env, z, true);
    const ModelEvaluation without = evaluate_model(lynx(), env, z, false);
    EXPECT_TRUE(same_bits(with.f, f_jet));
    EXPECT_TRUE(same_bits(with.jacobian, a));
    EXPECT_TRUE(same_bits(with.path, path_outputs(lynx(), env, z, true)));
    EXPECT_TRUE(same_bits(without.f, f));
    EXPECT_TRUE(same_bits(without.path, path_outputs(lynx(), env, z, false)));
  }
}

TEST(ModelCache, AnswersWhatTheModelAnswersEvaluatingEachStateOnce) {
  const vehicle::Environment env;
  const std::vector<StateVec> zs = states();
  for (std::size_t slots : {std::size_t{1}, std::size_t{4096}}) {
    ModelCache cache(&lynx(), env, slots);
    for (int round = 0; round < 3; ++round) {
      for (const StateVec& z : zs) {
        RhsJacobian a, expected_a;
        const RhsVec f = cache.rhs(z, &a);
        EXPECT_TRUE(same_bits(f, rhs(lynx(), env, z, &expected_a)));
        EXPECT_TRUE(same_bits(a, expected_a));
        EXPECT_TRUE(same_bits(cache.path_outputs(z, true), path_outputs(lynx(), env, z, true)));
        EXPECT_TRUE(same_bits(cache.rhs(z, nullptr), rhs(lynx(), env, z, nullptr)));
        EXPECT_TRUE(same_bits(cache.path_outputs(z, false), path_outputs(lynx(), env, z, false)));
      }
    }
    EXPECT_EQ(cache.requests(), 3 * 4 * static_cast<std::int64_t>(zs.size()));
    if (slots == 1) {
      // Each new state replaces the last: every state is evaluated again in every round, once
      // per kind (the rhs and the path outputs of a state share one evaluation).
      EXPECT_EQ(cache.evaluations(), 3 * 2 * static_cast<std::int64_t>(zs.size()));
    } else {
      // Room for all (these 21 states fall in distinct slots): once per kind, in the first round.
      EXPECT_EQ(cache.evaluations(), 2 * static_cast<std::int64_t>(zs.size()));
    }
  }
}

TEST(ModelCache, AManeuverSolvedWithAndWithoutItIsBitIdentical) {
  TrimRequest from = request(30.0, 0.0, 0.0), to = request(30.0, 0.0, 0.2);
  from.name = "level_30";
  to.name = "turn_right_30";
  const TrimSolution a = solve_trim(lynx(), from), b = solve_trim(lynx(), to);
  ASSERT_TRUE(a.ok() && b.ok());
  ManeuverOptions o;
  o.max_elements = 16;
  o.max_elements_verification = 16;
  o.refinement_tolerance = 0.5;
  o.verify = false;
  const ManeuverSolution cached = solve_maneuver(lynx(), a.trim, b.trim, o);
  o.model_cache = false;
  const ManeuverSolution plain = solve_maneuver(lynx(), a.trim, b.trim, o);
  ASSERT_EQ(cached.grid.x.size(), plain.grid.x.size());
  EXPECT_GE(cached.grid.elements(), 8);
  EXPECT_TRUE(same_bits(cached.grid.duration, plain.grid.duration));
  for (std::size_t k = 0; k < plain.grid.x.size(); ++k) {
    EXPECT_TRUE(same_bits(cached.grid.x[k], plain.grid.x[k])) << "node " << k;
    EXPECT_TRUE(same_bits(cached.grid.w[k], plain.grid.w[k])) << "node " << k;
    if (k < plain.grid.wc.size()) {
      EXPECT_TRUE(same_bits(cached.grid.wc[k], plain.grid.wc[k])) << "element " << k;
    }
  }
  ASSERT_EQ(cached.levels.size(), plain.levels.size());
  for (std::size_t i = 0; i < plain.levels.size(); ++i) {
    EXPECT_EQ(cached.levels[i].al.inner_iterations, plain.levels[i].al.inner_iterations);
    EXPECT_TRUE(same_bits(cached.levels[i].al.violation, plain.levels[i].al.violation));
    EXPECT_TRUE(same_bits(cached.levels[i].al.optimality, plain.levels[i].al.optimality))
        << "level " << i << ": " << cached.levels[i].al.optimality << " vs "
        << plain.levels[i].al.optimality;
  }
  EXPECT_EQ(cached.status, plain.status);
}

}  // namespace model_cache_test
}  // namespace helix::primitives
