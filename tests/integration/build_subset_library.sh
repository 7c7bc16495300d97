#!/usr/bin/env bash
# ctest fixture subset_library: the part of the paper's library the reference mission uses
# (reference-subset.yaml: 5 trims, 8 maneuvers), solved with Ceres and verified with CVODE (about
# 3 min on one core), and its LQR gains designed with the shipped tuned weights, into OUT_DIR for
# the tests that plan or fly on it.
#   build_subset_library.sh HELIX SOURCE_DIR OUT_DIR
set -euo pipefail
HELIX="$1"
SOURCE="$2"
OUT="$3"
mkdir -p "$OUT"
rm -f "$OUT/subset.helixlib" "$OUT/subset.gains.yaml"
"$HELIX" library build --definition "$SOURCE/tests/integration/data/reference-subset.yaml" \
  --out "$OUT/subset.helixlib"
"$HELIX" controller gains --library "$OUT/subset.helixlib" \
  --design-from "$SOURCE/deploy/control/lynx-paper.tuned.gains.yaml" --out "$OUT/subset.gains.yaml"
