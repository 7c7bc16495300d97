# Hover at both ends: hold a hover for 5 s at W_0, accelerate to 20 m/s, turn 60 degrees right at
# W_1, then decelerate to a hover held for 5 s at W_2; 20 m above the NED origin throughout.
name: hover-ends
waypoints:
  - [0, 0, -20]
  - [800, 0, -20]
  - [1200, 692.82032302755092, -20]
speeds: [20, 20]
hover_start: true
hover_end: true
hover_time: 5
strategy: deviation
mode: compatibilized
sample_period: 0.05
