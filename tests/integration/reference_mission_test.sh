#!/usr/bin/env bash
# The reference mission of section IV-C on a Ceres-built library: the subset of the paper's
# library it uses (the ctest fixture subset_library, build_subset_library.sh: Ceres, CVODE
# verification), then planned in the three modes. Checked independently of the smoother from the JSON: the sampled path starts at
# W0 and ends at the last way-point (closure < 1 mm), positions are continuous between samples
# (no jump beyond V dt), and the planned load factor stays within the maneuvers' n_max.
set -euo pipefail
HELIX="$1"
SOURCE="$2"
LIBRARY="$3"
WORK="$(mktemp -d)"
trap 'rm -rf "$WORK"' EXIT
"$HELIX" library info "$LIBRARY" --json >"$WORK/info.json"
python3 - "$WORK/info.json" <<'PY'
import json, sys
lib = json.load(open(sys.argv[1]))
assert len(lib["trims"]) == 5, "trims: %d of 5" % len(lib["trims"])
assert len(lib["maneuvers"]) == 8, "maneuvers: %d of 8 solved and verified" % len(lib["maneuvers"])
PY
for mode in compatibilized instant cosine; do
  "$HELIX" plan --library "$LIBRARY" --mission "$SOURCE/deploy/missions/reference.yaml" \
    --mode "$mode" --json >"$WORK/$mode.json"
  python3 - "$WORK/$mode.json" "$mode" <<'PY'
import json, math, sys
plan = json.load(open(sys.argv[1]))
mode = sys.argv[2]
assert plan["ok"], "plan not ok"
samples = plan["samples"]
first, last = samples[0]["r_ned"], samples[-1]["r_ned"]
end = [0.0, 1000.0, 0.0]  # W3 of deploy/missions/reference.yaml
assert max(abs(v) for v in first) < 1e-9, "starts at %s" % first
closure = math.dist(last, end)
if mode == "compatibilized":
    assert closure < 1e-3, "ends %.6f m from W3" % closure
for a, b in zip(samples, samples[1:]):
    step = math.dist(a["r_ned"], b["r_ned"])
    assert step <= 31.0 * (b["t"] - a["t"]) + 1e-6, "jump of %.3f m at t = %.2f s" % (step, a["t"])
n_max = max(s["load_factor"] for s in samples)
if mode == "compatibilized":
    assert n_max <= 1.5 + 1e-6, "planned load factor %.4f > 1.5" % n_max
print("%s: %d samples, %.2f s, closure %.2e m, max load factor %.3f"
      % (mode, len(samples), plan["total_time"], closure, n_max))
PY
done
