#!/usr/bin/env bash
# The main job: what helix can do today, end to end, on the build made by
# deploy/setup.sh. Each milestone extends it; at the end it flies the paper's mission.
#   1. the topic contract and a DDS loopback check;
#   2. the Lynx flight-dynamics model: a trim sweep and the hover modes;
#   3. the paper's motion library (section IV-A), built with Ceres and verified with
#      CVODE (about 6 min on 2 cores the first time; reused while its inputs are unchanged);
#   4. the reference mission of section IV-C planned in the three modes, and a plot;
#   5. the state estimator's consistency over 50 Monte-Carlo flights of the simulator, a plot;
#   6. the five services launched together (deploy/experiment/system.yaml, docs/launch.md), the
#      reference mission sent over DDS and tracked, in the three modes (once the controller
#      service is built).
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

echo "== 6. The five services together: helix launch deploy/experiment/system.yaml"
export PATH="$BUILD/services/cli:$BUILD/services/library-server:$BUILD/services/smoother:\
$BUILD/services/sim:$BUILD/services/estimator:$BUILD/services/controller:$PATH"
if command -v helix-controller >/dev/null && "$HELIX" control --help >/dev/null 2>&1; then
  GAINS="$OUT/gains-$KEY.yaml"
  if [ ! -f "$GAINS" ]; then
    "$HELIX" controller gains --library "$LIBRARY" --out "$GAINS"
  fi
  for mode in compatibilized instant cosine; do
    "$HELIX" launch "$ROOT/deploy/experiment/system.yaml" --domain "${HELIX_DOMAIN_ID:-42}" \
      --run-dir "$OUT/experiment-$mode" --var library="$LIBRARY" --var gains="$GAINS" \
      --var mode="$mode" || echo "the $mode run failed: $OUT/experiment-$mode/logs"
  done
else
  echo "skipped: helix-controller and helix control are not built yet (branch controller-service)"
fi
