// condition_problem: every field's rule, named with its value; the envelope's edges are valid.
#include "vehicle/flight_condition.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <numbers>

namespace {

using helix::vehicle::condition_problem;
using helix::vehicle::FlightCondition;

TEST(FlightCondition, EveryRuleNamesTheFieldAndItsValue) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(condition_problem({20.0, 5.0, 0.1, 500.0, 0.0}), "");
  EXPECT_EQ(condition_problem({0.0, 0.0, 0.0, -500.0, 0.0}), "");    // hover, lowest
  EXPECT_EQ(condition_problem({5.0, -5.0, 0.0, 11000.0, 0.0}), "");  // vertical descent, highest
  const auto starts = [](const FlightCondition& c, const std::string& text) {
    EXPECT_EQ(condition_problem(c).rfind(text, 0), 0u) << condition_problem(c);
  };
  starts({nan, 0.0, 0.0, 0.0, 0.0}, "speed nan m/s: must be a finite number >= 0");
  starts({-1.0, 0.0, 0.0, 0.0, 0.0}, "speed -1 m/s");
  starts({inf, 0.0, 0.0, 0.0, 0.0}, "speed inf m/s");
  starts({10.0, 12.0, 0.0, 0.0, 0.0}, "climb_rate 12 m/s: exceeds speed 10 m/s");
  starts({10.0, nan, 0.0, 0.0, 0.0}, "climb_rate nan m/s: not finite");
  starts({10.0, 0.0, inf, 0.0, 0.0}, "turn_rate inf rad/s: not finite");
  starts({10.0, 0.0, 0.0, 20000.0, 0.0}, "altitude 20000 m: outside -500..11000 m");
  starts({10.0, 0.0, 0.0, -600.0, 0.0}, "altitude -600 m");
  starts({10.0, 0.0, 0.0, nan, 0.0}, "altitude nan m");
  starts({10.0, 0.0, 0.0, 0.0, std::numbers::pi / 2.0}, "sideslip 1.5708 rad");
  // Near the double range the value is printed short, never as hundreds of digits.
  EXPECT_LT(condition_problem({1e300, 2e300, 0.0, 0.0, 0.0}).size(), 100u);
}

}  // namespace
