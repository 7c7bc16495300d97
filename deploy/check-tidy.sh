#!/usr/bin/env bash
# Runs clang-tidy (.clang-tidy at the root) on every project source file in libcore/ and
# services/ with the compile commands of the build made by deploy/setup.sh; fails on any warning.
# ctest runs it as `clang_tidy` (exit 77, a skip, when clang-tidy is not installed).
# Usage: deploy/check-tidy.sh [--analyzer] [BUILD_DIR] [FILE...]
#   --analyzer  also the clang static analyser (clang-analyzer-*; slow, not in CI)
#   FILE...     these files only, each alone
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export TIDY_ANALYZER=""
if [ "${1:-}" = "--analyzer" ]; then
  TIDY_ANALYZER='clang-analyzer-*'
  shift
fi
BUILD="${1:-${HELIX_BUILD_DIR:-$ROOT/build}}"
shift || true
command -v clang-tidy >/dev/null || { echo "clang-tidy is not installed (deploy/setup.sh installs it)"; exit 77; }
[ -f "$BUILD/CMakeCache.txt" ] || { echo "$BUILD/CMakeCache.txt: missing (configure first)"; exit 1; }
cd "$ROOT"
cache_value() { sed -n "s/^$1:[A-Z]*=//p" "$BUILD/CMakeCache.txt"; }
# A file-by-file configure of the same sources ($BUILD/tidy-db: configured, its generated IDL
# headers made, nothing compiled), for the files that must be checked alone.
file_db() {
  if [ "$(cache_value CMAKE_UNITY_BUILD)" != "ON" ]; then
    echo "$BUILD"
    return
  fi
  cmake -S "$ROOT" -B "$BUILD/tidy-db" -G Ninja -DCMAKE_UNITY_BUILD=OFF -DHELIX_CLANG_TIDY=OFF \
    -DCMAKE_CXX_COMPILER="$(cache_value CMAKE_CXX_COMPILER)" \
    -DCMAKE_BUILD_TYPE="$(cache_value CMAKE_BUILD_TYPE)" >/dev/null
  cmake --build "$BUILD/tidy-db" --target helix_idl_generated >/dev/null
  echo "$BUILD/tidy-db"
}
LOG="$(mktemp)"
LIST="$(mktemp)"
trap 'rm -f "$LOG" "$LIST"' EXIT
# One clang-tidy per line of stdin ("DB FILE [CHECKS]": CHECKS added to .clang-tidy's), as many
# at a time as there are cores; warnings are errors.
run_tidy() {
  xargs -P "$(nproc)" -L 1 bash -c \
    'checks="${2:-}${2:+${TIDY_ANALYZER:+,}}$TIDY_ANALYZER"
     clang-tidy -p "$0" --quiet --warnings-as-errors="*" ${checks:+"--checks=$checks"} "$1"' \
    >"$LOG" 2>&1
}
if [ "$#" -gt 0 ]; then
  FILES=("$@")
  DB="$(file_db)"
  for f in "${FILES[@]}"; do echo "$DB $f"; done >"$LIST"
  COUNT="${#FILES[@]} files"
else
  mapfile -t FILES < <(git ls-files -co --exclude-standard -- 'libcore/*.cpp' 'services/*.cpp' 2>/dev/null || \
    find libcore services -name '*.cpp')
  if [ "$(cache_value CMAKE_UNITY_BUILD)" = "ON" ]; then
    # A unity build's batches, each checked whole: the headers (Eigen, Ceres, Fast DDS) are
    # parsed once per batch instead of once per file, 2.5x less time (the control library: 8
    # files in 34 s instead of about 90 s); the batch's own #include of a .cpp is the unity
    # build's, not a finding. Diagnostics in the batch's files are reported as in their headers
    # (.clang-tidy's HeaderFilterRegex). Files in no batch are checked alone.
    python3 - "$BUILD" "$ROOT" "$LIST" "${FILES[@]}" <<'PY'
import json, os, re, sys
build, root, out, files = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:]
wanted = {os.path.join(root, f) for f in files}
covered, lines = set(), []
for entry in json.load(open(os.path.join(build, "compile_commands.json"))):
    path = entry["file"]
    if "/Unity/unity_" not in path or not os.path.exists(path):
        continue
    included = set(re.findall(r'#include "([^"]+)"', open(path).read()))
    if included & wanted:
        covered |= included
        size = sum(os.path.getsize(f) for f in included if os.path.exists(f))
        lines.append((size, f"{build} {path} -bugprone-suspicious-include"))
# The largest batches first, so that the last ones to finish are small: less idle at the end.
lines = [l for _, l in sorted(lines, reverse=True)]
alone = sorted(wanted - covered)
with open(out, "w") as f:
    f.write("".join(l + "\n" for l in lines))
    f.write("".join("ALONE " + p + "\n" for p in alone))
PY
    if grep -q '^ALONE ' "$LIST"; then
      DB="$(file_db)"
      sed -i "s|^ALONE |$DB |" "$LIST"
    fi
    COUNT="${#FILES[@]} files in $(wc -l <"$LIST") translation units"
  else
    for f in "${FILES[@]}"; do echo "$BUILD $f"; done >"$LIST"
    COUNT="${#FILES[@]} files"
  fi
fi
if ! run_tidy <"$LIST"; then
  grep -E "(warning|error):" "$LOG" | sort -u
  echo "clang_tidy: warnings in the files above"
  exit 1
fi
echo "clang_tidy: $COUNT clean"
