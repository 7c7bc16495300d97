#!/usr/bin/env bash
# The main job: what helix can do today, end to end, on the build made by
# deploy/setup.sh. Each milestone extends it; at the end it flies the paper's mission.
#   1. the topic contract and a DDS loopback check;
#   2. the Lynx flight-dynamics model: a trim sweep and the hover modes;
#   3. the paper's motion library (section IV-A), built with Ceres and verified with
#      CVODE (about 6 min on 2 cores the first time; reused while its inputs are unchanged);
#   4. the reference mission of section IV-C planned in the three modes, and a plot;
#   5. the state estimator's consistency over 50 Monte-Carlo flights of the simulator, a plot;
#   6. the paper's experiment: the reference mission flown compatibilized, with instant switches
#      and cosine-blended, with and without noise, by the tracking controller; report.md and
#      Figs. 7-12 in build/main/experiment/ (docs/experiment.md);
#   7. the same six flights by the five services over DDS, each recorded, and the report and
#      figures recomputed from the recordings, with the pipeline's speed.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${HELIX_BUILD_DIR:-$ROOT/build}"
HELIX="$BUILD/services/cli/helix"
OUT="$BUILD/main"
export SKIP_DEFAULT_XML_FILE=1
mkdir -p "$OUT"
fastdds shm clean >/dev/null 2>&1 || true   # segments killed participants left (none in use)

echo "== 1. The topic contract"
"$HELIX" topics
"$HELIX" dds ping --domain "${HELIX_DOMAIN_ID:-42}" --count 5

echo "== 2. The Lynx model: trim sweep 0-70 m/s and the hover modes"
"$HELIX" model sweep --vehicle "$ROOT/libcore/vehicle/data/lynx.yaml" --from 0 --to 70 --step 10
"$HELIX" model linearize --vehicle "$ROOT/libcore/vehicle/data/lynx.yaml" --speed 0

echo "== 3. The paper's motion library (deploy/library/lynx-paper.yaml)"
# Cached under a key of everything the solution depends on (definition, vehicle data, model
# and solver sources), so an edit to any of them rebuilds the library.
KEY="$(cat "$ROOT/deploy/library/lynx-paper.yaml" "$ROOT/libcore/vehicle/data/lynx.yaml" \
  "$ROOT"/libcore/vehicle/*.?pp "$ROOT"/libcore/primitives/*.?pp "$ROOT"/libcore/builder/*.?pp \
  | sha256sum | cut -c1-12)"
LIBRARY="$OUT/lynx-paper-$KEY.helixlib"
if [ ! -f "$LIBRARY" ]; then
  "$HELIX" library build --definition "$ROOT/deploy/library/lynx-paper.yaml" --out "$LIBRARY"
else
  echo "reusing $LIBRARY (same definition, vehicle data and solver sources)"
fi
"$HELIX" library info "$LIBRARY"

echo "== 4. The reference mission of section IV-C (deploy/missions/reference.yaml)"
MISSION="$ROOT/deploy/missions/reference.yaml"
PLANS=()
for mode in compatibilized instant cosine; do
  if "$HELIX" plan --library "$LIBRARY" --mission "$MISSION" --mode "$mode" --json \
      >"$OUT/reference-$mode.json"; then
    echo "planned in $mode mode: $OUT/reference-$mode.json"
    PLANS+=("$mode=$OUT/reference-$mode.json")
  else
    echo "the $mode plan was rejected:"
    "$HELIX" plan --library "$LIBRARY" --mission "$MISSION" --mode "$mode" || true
  fi
done
"$HELIX" plan --library "$LIBRARY" --mission "$MISSION" --mode compatibilized || true
if [ "${#PLANS[@]}" -gt 0 ]; then
  python3 "$ROOT/deploy/plot_plan.py" "$OUT/reference-plan.png" "$MISSION" "${PLANS[@]}"
fi

echo "== 4b. The same mission on the exactly consistent kinematic library (docs/smoother.md)"
KPLANS=()
for mode in compatibilized instant cosine; do
  "$HELIX" plan --kinematic-library --mission "$MISSION" --mode "$mode" --json \
    >"$OUT/reference-kinematic-$mode.json"
  KPLANS+=("$mode=$OUT/reference-kinematic-$mode.json")
done
"$HELIX" plan --kinematic-library --mission "$MISSION" --mode compatibilized
python3 "$ROOT/deploy/plot_plan.py" "$OUT/reference-plan-kinematic.png" "$MISSION" "${KPLANS[@]}"

echo "== 5. The state estimator: NEES / NIS against their chi-square bounds over 50 flights"
"$HELIX" estimator evaluate --runs 50 --seed 1 --plot "$OUT/estimator-errors.png"
echo "plot: $OUT/estimator-errors.png"

echo "== 6. The paper's experiment (section IV-C, docs/experiment.md): three plans x noise on/off"
# The gains tuned on the compatibilized plan (helix controller tune), designed for this library;
# the same controller and gains fly all three plans. In-process, lock-step and deterministic:
# the same loop as the five services, without DDS (the distributed run: deploy/experiment/).
GAINS="$OUT/gains-$KEY.yaml"
"$HELIX" controller gains --library "$LIBRARY" \
  --design-from "$ROOT/deploy/control/lynx-paper.tuned.gains.yaml" --out "$GAINS"
RUN="$OUT/experiment"
rm -rf "$RUN"
for mode in compatibilized instant cosine; do
  # With noise: turbulence and the sensors' noise, the EKF's estimate fed back.
  "$HELIX" controller fly --library "$LIBRARY" --gains "$GAINS" --mission "$MISSION" \
    --mode "$mode" --cosine-support largest --feedback estimate --run-dir "$RUN/$mode-noise" \
    >/dev/null
  # Without (the paper's Fig. 10 case): no turbulence, no wind, the truth fed back.
  "$HELIX" controller fly --library "$LIBRARY" --gains "$GAINS" --mission "$MISSION" \
    --mode "$mode" --cosine-support largest --quiet --run-dir "$RUN/$mode-quiet" >/dev/null
  echo "flown: $mode (with and without noise)"
done
python3 "$ROOT/deploy/report/figures.py" "$RUN"
"$HELIX" report "$RUN"

echo "== 7. The same six flights by the five services over DDS (deploy/experiment/system.yaml)"
# Each flight: helix launch starts the recorder and the five services, waits for their health,
# sends the mission as a path request and tracks it to the end, then stops everything. The
# report is recomputed from each run's recording alone (helix record export), not from any
# process's state.
export PATH="$BUILD/services/cli:$BUILD/services/library-server:$BUILD/services/smoother:\
$BUILD/services/sim:$BUILD/services/estimator:$BUILD/services/controller:$PATH"
DIST="$OUT/experiment-dds"
rm -rf "$DIST"
SUPPORT=$(python3 -c "import json; print(json.load(open('$RUN/cosine-noise/run.json'))['cosine_support'])")
SIM_TOTAL=0
WALL_TOTAL=0
TRACK_TOTAL=0
for mode in compatibilized instant cosine; do
  for noise in noise quiet; do
    SIM_CONFIG="$ROOT/deploy/sim/default.yaml"
    FEEDBACK=estimate
    if [ "$noise" = quiet ]; then SIM_CONFIG="$ROOT/deploy/sim/quiet.yaml"; FEEDBACK=truth; fi
    LAUNCH="$DIST/launch/$mode-$noise"
    rm -rf "$LAUNCH" && mkdir -p "$LAUNCH"   # a fresh run folder: helix record never overwrites
    # The sim starts in the plan's first trim (as the in-process flights start on its first
    # sample): the instant and cosine plans start in climb_30, not at the mission's 20 m/s.
    read -r SPEED CLIMB < <(python3 -c "import json, math
v = json.load(open('$OUT/reference-$mode.json'))['samples'][0]['v_ned']
print(repr(math.hypot(*v)), repr(-v[2]))")
    START=$(date +%s.%N)
    if ! "$HELIX" launch "$ROOT/deploy/experiment/system.yaml" --domain "${HELIX_DOMAIN_ID:-42}" \
        --run-dir "$LAUNCH" --var library="$LIBRARY" --var gains="$GAINS" --var mode="$mode" \
        --var cosine_support="$SUPPORT" --var sim_config="$SIM_CONFIG" \
        --var state_source="$FEEDBACK" --var initial_speed="$SPEED" \
        --var initial_climb_rate="$CLIMB" >"$LAUNCH/launch.out" 2>&1; then
      # A controller FAILSAFE ends the track job: the flight diverged, which the report shows.
      if ! grep -q "FAILSAFE at sim step" "$LAUNCH/launch.out"; then
        cat "$LAUNCH/launch.out"
        echo "the $mode flight ($noise) over DDS failed: its logs are in $LAUNCH/logs"
        exit 1
      fi
      echo "the $mode flight ($noise) over DDS ended in the controller's FAILSAFE"
    fi
    WALL=$(python3 -c "import time; print(time.time() - $START)")
    FLIGHT="$DIST/report/$mode-$noise"
    "$HELIX" record export "$LAUNCH/run.mcap" --out "$FLIGHT" >/dev/null
    echo "recorded the $mode flight ($noise): $LAUNCH/run.mcap (MCAP: open it in Foxglove or any" \
      "MCAP reader; helix record info | export read it, docs/recording.md; watch it in the" \
      "browser: $BUILD/services/view/helix-view --domain 42 & $BUILD/services/sim/helix-replay" \
      "--recording $LAUNCH/run.mcap --domain 42," \
      "then http://127.0.0.1:8088/, docs/view.md)"
    SIM_TIME=$(tail -n 1 "$FLIGHT/flight.csv" | cut -d, -f1)
    # run.json for helix report; the speed of the flight itself (the track job's span in the
    # launcher's log: the five processes and the recorder in lock-step) and with the launch.
    TRACK_WALL=$(python3 - "$LAUNCH/plan.json" "$FLIGHT/run.json" "$mode" "$noise" "$FEEDBACK" \
        "$GAINS" "$SIM_TIME" "$WALL" "$LAUNCH/launch.log" <<'PY'
import json, re, sys
plan_file, out, mode, noise, feedback, gains, sim_time, wall, log = sys.argv[1:]
plan = json.load(open(plan_file))
span = [float(m.group(1)) for m in re.finditer(r"\[launch +([0-9.]+) s\] job track ", open(log).read())]
track = span[-1] - span[0]
speed = round(float(sim_time) / track, 1)
json.dump({"plan": mode, "noise": noise == "noise", "feedback": feedback,
           "cosine_support": plan["cosine_support"], "n_max": 1.5,
           "plan_time": plan["total_time"], "gains": gains,
           "source": "five services over DDS, recorded", "speed": speed},
          open(out, "w"), indent=1)
print(f"flown over DDS: {mode} ({noise}): {float(sim_time):.1f} s simulated in {track:.1f} s "
      f"wall: {speed}x ({float(sim_time) / float(wall):.1f}x with the launch, {float(wall):.1f} s)",
      file=sys.stderr)
print(track)
PY
)
    SIM_TOTAL=$(python3 -c "print($SIM_TOTAL + $SIM_TIME)")
    WALL_TOTAL=$(python3 -c "print($WALL_TOTAL + $WALL)")
    TRACK_TOTAL=$(python3 -c "print($TRACK_TOTAL + $TRACK_WALL)")
  done
done
python3 "$ROOT/deploy/report/figures.py" "$DIST/report"
"$HELIX" report "$DIST/report"
python3 -c "print('pipeline speed: %.0f s simulated in %.1f s wall flying: %.1fx; '
  '%.1f s wall with the six launches: %.1fx'
  % ($SIM_TOTAL, $TRACK_TOTAL, $SIM_TOTAL / $TRACK_TOTAL, $WALL_TOTAL, $SIM_TOTAL / $WALL_TOTAL))"
