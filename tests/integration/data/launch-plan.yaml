# helix launch in the integration tests (launch_test.cpp): the library server and the smoother,
# ready when their heartbeats say OK, then `helix plan --remote` as the job and a job that holds
# the system up for ${hold} s (a shell with a background child: the launcher stops the group).
name: launch-plan
stop_grace: 5
vars:
  library: ${run_dir}/kinematic.helixlib
  vehicle: ${system_dir}/../../../libcore/vehicle/data/lynx.yaml
  mission: ${system_dir}/../../../deploy/missions/reference.yaml
  mode: compatibilized
  hold: "0"
processes:
  - name: library-server
    executable: helix-library-server
    args: [--library, "${library}", --vehicle, "${vehicle}"]
    ready: {health: "helix-library-server/*", timeout: 20}
  - name: smoother
    executable: helix-smoother
    depends_on: [library-server]
    ready: {health: helix-smoother, timeout: 20}
jobs:
  - name: plan
    executable: helix
    args: [plan, --remote, --mission, "${mission}", --mode, "${mode}", --timeout, "15",
           --out, "${run_dir}/plan.json"]
    timeout: 30
  - name: hold
    executable: bash
    args: [-c, "sleep ${hold} & wait"]
