# The part of the paper's library (deploy/library/lynx-paper.yaml) that the reference mission
# of section IV-C uses: solved with Ceres and verified with CVODE by the test, then planned.
library_id: reference-subset
vehicle: ../../../libcore/vehicle/data/lynx.yaml
n_max: 1.5
turn_n_max: 1.4
trims:
  - {name: level_20, speed: 20}
  - {name: level_30, speed: 30}
  - {name: climb_30, speed: 30, climb_rate: 3}
  - {name: descent_30, speed: 30, climb_rate: -3}
  - {name: turn_right_30, speed: 30, turn_rate: fastest_right}
maneuvers:
  - {from: level_20, to: level_30}
  - {from: level_30, to: level_20}
  - {from: level_30, to: climb_30}
  - {from: climb_30, to: level_30}
  - {from: level_30, to: descent_30}
  - {from: descent_30, to: level_30}
  - {from: level_30, to: turn_right_30}
  - {from: turn_right_30, to: level_30}
