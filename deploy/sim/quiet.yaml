# deploy/sim/default.yaml's setting without turbulence and wind: the paper's Fig. 10 case
# (section IV-C, "without noise"). The sensors keep their noise, so the estimator still runs;
# the experiment feeds the truth back in this case (state_source: truth), as the in-process
# `helix controller fly --quiet` does:
#   helix launch deploy/experiment/system.yaml --var sim_config=deploy/sim/quiet.yaml \
#       --var state_source=truth ...
wind_ned: [0.0, 0.0, 0.0]
turbulence:
  enabled: false
