#include "evaluation/scenario.hpp"

namespace helix::evaluation {

double Scenario::duration() const {
  double t = 0.0;
  for (const Leg& leg : legs) {
    t += leg.duration;
  }
  return t;
}

Scenario manoeuvring_scenario() {
  Scenario s;
  s.legs = {
      {20.0, 0.0, 0.0, 10.0},    // straight and level at 20 m/s (initialisation)
      {30.0, 0.0, 0.0, 12.0},    // accelerate to 30 m/s
      {30.0, 3.0, 0.0, 12.0},    // climb at 3 m/s
      {30.0, 0.0, 0.15, 14.0},   // right turn, ~25 deg bank
      {30.0, 0.0, 0.0, 10.0},    // straight and level
      {25.0, 0.0, -0.15, 14.0},  // decelerate into a left turn
      {25.0, -3.0, 0.0, 12.0},   // descend at 3 m/s
      {20.0, 0.0, 0.2, 14.0},    // decelerate into a tighter right turn
      {20.0, 0.0, 0.0, 22.0},    // straight and level to the end
  };
  return s;
}

}  // namespace helix::evaluation
