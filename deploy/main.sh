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
#   7. the compatibilized flight again by the five services over DDS, recorded, and its figures
#      recomputed from the recording, with the pipeline's speed.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${HELIX_BUILD_DIR:-$ROOT/build}"
HELIX="$BUILD/services/cli/helix"
OUT="$BUILD/main"
export SKIP_DEFAULT_XML_FILE=1
mkdir -p "$OUT"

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

echo "== 7. The same compatibilized flight by the five services over DDS (deploy/experiment/system.yaml)"
export PATH="$BUILD/services/cli:$BUILD/services/library-server:$BUILD/services/smoother:\
$BUILD/services/sim:$BUILD/services/estimator:$BUILD/services/controller:$PATH"
DIST="$OUT/experiment-dds"
rm -rf "$DIST"
START=$(date +%s.%N)
"$HELIX" launch "$ROOT/deploy/experiment/system.yaml" --domain "${HELIX_DOMAIN_ID:-42}" \
  --run-dir "$DIST/launch" --var library="$LIBRARY" --var gains="$GAINS" --var mode=compatibilized
WALL=$(python3 -c "import time; print(time.time() - $START)")
"$HELIX" record export "$DIST/launch/run.helixrec" --out "$DIST/export" >/dev/null
mkdir -p "$DIST/report/compatibilized-noise"
cp "$DIST/export/flight.csv" "$DIST/report/compatibilized-noise/flight.csv"
SIM_TIME=$(tail -n 1 "$DIST/export/flight.csv" | cut -d, -f1)
SPEED=$(python3 -c "print(round($SIM_TIME / $WALL, 1))")
cat >"$DIST/report/compatibilized-noise/run.json" <<JSON
{"plan": "compatibilized", "noise": true, "feedback": "estimate", "cosine_support": 0,
 "n_max": 1.5, "plan_time": 0, "gains": "$GAINS", "source": "five services over DDS, recorded",
 "speed": $SPEED}
JSON
"$HELIX" report "$DIST/report" | grep -E "^\| (run|compatibilized-noise) "
echo "pipeline speed: $SIM_TIME s simulated in $(printf '%.1f' "$WALL") s wall (launch included): ${SPEED}x"
