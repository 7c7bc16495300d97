# The paper's experiment (section IV-C, issue 13) as five processes: the motion library served,
# the smoother, the simulated Lynx in lock-step with the controller, the estimator, and the
# tracking controller; then, as jobs, the reference mission sent as a path request and tracked.
#   helix launch deploy/experiment/system.yaml --domain 42 \
#       --var library=build/main/lynx-paper-KEY.helixlib --var gains=build/main/gains.yaml
# Schema: docs/launch.md. Executables are found on PATH (deploy/main.sh puts the build's there).
# Every log goes to RUN_DIR/logs/NAME.log.
#
# Every topic is recorded to RUN_DIR/run.mcap (helix record); `helix record export` gives the
# flight.csv `helix report` reads. The controller engages tracking by itself once the plan and a
# usable estimate are in (--engage tracking; the lock-step loop waits at step 0 for the plan).
name: experiment
stop_grace: 5
vars:
  library: ~                 # motion library file (helix library build), required
  gains: ~                   # LQR output gains file (helix controller gains), required
  mission: ${system_dir}/../missions/reference.yaml
  mode: compatibilized       # compatibilized | instant | cosine
  cosine_support: "2.0"      # s, support of (70)-(71) in cosine mode (main.sh: the largest)
  vehicle_id: lynx-1
  vehicle: ${system_dir}/../../libcore/vehicle/data/lynx.yaml
  sim_config: ${system_dir}/../sim/default.yaml   # ../sim/quiet.yaml: Fig. 10, no turbulence
  estimator_config: ${system_dir}/../estimator/default.yaml
  state_source: estimate     # estimate | truth: what the controller feeds back
  # The sim's initial trim: the plan's first (the compatibilized reference plan starts level at
  # its initial_speed; the instant and cosine baselines start in their first trim, climb_30).
  initial_speed: "20"        # m/s, |v|
  initial_climb_rate: "0"    # m/s, positive up
processes:
  - name: recorder           # every topic of the run, for the report (docs/recording.md)
    executable: helix
    args: [record, --out, "${run_dir}/run.mcap"]
    # OK once its readers exist: the services start after, so no first sample is missed and no
    # participant's creation overlaps the recorder's (a recorder died of SIGSEGV once while
    # creating its 17 secure readers as the library server's participant came up).
    ready: {health: "helix-record/all", timeout: 30}
  - name: library-server
    executable: helix-library-server
    args: [--library, "${library}", --vehicle, "${vehicle}"]
    depends_on: [recorder]
    ready: {health: "helix-library-server/*", timeout: 30}
  - name: smoother
    executable: helix-smoother
    depends_on: [library-server]
    ready: {health: helix-smoother, timeout: 30}   # OK once it holds the library
  - name: sim
    executable: helix-sim
    depends_on: [recorder]
    args: [--mode, lockstep, --vehicle-id, "${vehicle_id}", --vehicle, "${vehicle}",
           --config, "${sim_config}", --speed, "${initial_speed}", --climb-rate,
           "${initial_climb_rate}", --lockstep-timeout, "60"]
    # In lock-step the sim stays STARTING until the controller's commands arrive: its heartbeat
    # from this process is enough.
    ready: {health: "helix-sim/${vehicle_id}", states: [STARTING, OK, DEGRADED], timeout: 30}
  - name: estimator
    executable: helix-estimator
    args: [--vehicle-id, "${vehicle_id}", --config, "${estimator_config}"]
    depends_on: [sim]
    # STARTING until the first sensor samples, which flow once the loop steps.
    ready: {health: "helix-estimator/${vehicle_id}", states: [STARTING, OK, DEGRADED], timeout: 30}
  - name: controller
    executable: helix-controller
    args: [--vehicle-id, "${vehicle_id}", --gains, "${gains}", --state-source, "${state_source}",
           --lock-step, --engage, tracking]
    depends_on: [sim, estimator, smoother]
    ready: {health: "helix-controller/${vehicle_id}", states: [OK, DEGRADED], timeout: 60}
jobs:
  - name: plan
    executable: helix
    args: [plan, --remote, --mission, "${mission}", --mode, "${mode}", --cosine-support,
           "${cosine_support}", --vehicle-id, "${vehicle_id}", --timeout, "60", --out,
           "${run_dir}/plan.json"]
    timeout: 90
  - name: track              # until the plan is complete (FAILSAFE or the timeout: exit 1)
    executable: helix
    args: [control, wait, --vehicle-id, "${vehicle_id}", --timeout, "1200"]
    timeout: 1500
