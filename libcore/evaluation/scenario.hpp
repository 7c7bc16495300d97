// A scripted manoeuvring flight for the estimator's evaluation: a sequence of trims (speed,
// climb rate, turn rate) held for a while each, joined by cosine blends, so that the flight has
// turns, climbs and speed changes that make the biases observable. Until the paper's controller
// exists the TestPilot flies it; it is not the paper's reference mission.
#pragma once

#include <vector>

namespace helix::evaluation {

struct Leg {
  double speed = 20.0;      // m/s
  double climb_rate = 0.0;  // m/s, positive up
  double turn_rate = 0.0;   // rad/s, positive right
  double duration = 10.0;   // s
};

struct Scenario {
  double altitude = 150.0;  // m, of the initial trim
  double blend_time = 4.0;  // s, cosine blend (70) from one trim to the next at each leg start
  std::vector<Leg> legs;    // the first one is the initial trim
  double duration() const;
};

// 20 -> 30 m/s, a climb, right and left turns at 25 deg bank, a descent, a deceleration and a
// tighter turn: 120 s.
Scenario manoeuvring_scenario();

}  // namespace helix::evaluation
