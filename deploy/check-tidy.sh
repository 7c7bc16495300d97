#!/usr/bin/env bash
# Runs clang-tidy (.clang-tidy at the root) on every project source file in libcore/ and
# services/ with the compile commands of the build made by deploy/setup.sh (file by file); fails
# on any warning. ctest runs it as `clang_tidy` (exit 77, a skip, when clang-tidy is not installed).
# Usage: deploy/check-tidy.sh [--analyzer] [BUILD_DIR] [FILE...]
#   --analyzer  also the clang static analyser (clang-analyzer-*; slow, not in CI)
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
EXTRA=()
if [ "${1:-}" = "--analyzer" ]; then
  EXTRA=(--checks='clang-analyzer-*')
  shift
fi
BUILD="${1:-${HELIX_BUILD_DIR:-$ROOT/build}}"
shift || true
command -v clang-tidy >/dev/null || { echo "clang-tidy is not installed (deploy/setup.sh installs it)"; exit 77; }
[ -f "$BUILD/CMakeCache.txt" ] || { echo "$BUILD/CMakeCache.txt: missing (configure first)"; exit 1; }
cd "$ROOT"
# A unity build's compile database names its batches, not the files: clang-tidy then reads that
# of a file-by-file configure of the same sources ($BUILD/tidy-db: configured, its generated IDL
# headers made, nothing compiled), so each file is checked alone with its own flags and includes.
cache_value() { sed -n "s/^$1:[A-Z]*=//p" "$BUILD/CMakeCache.txt"; }
DB="$BUILD"
if [ "$(cache_value CMAKE_UNITY_BUILD)" = "ON" ]; then
  DB="$BUILD/tidy-db"
  cmake -S "$ROOT" -B "$DB" -G Ninja -DCMAKE_UNITY_BUILD=OFF -DHELIX_CLANG_TIDY=OFF \
    -DCMAKE_CXX_COMPILER="$(cache_value CMAKE_CXX_COMPILER)" \
    -DCMAKE_BUILD_TYPE="$(cache_value CMAKE_BUILD_TYPE)" >/dev/null
  cmake --build "$DB" --target helix_idl_generated >/dev/null
fi
if [ "$#" -gt 0 ]; then
  FILES=("$@")
else
  mapfile -t FILES < <(git ls-files -co --exclude-standard -- 'libcore/*.cpp' 'services/*.cpp' 2>/dev/null || \
    find libcore services -name '*.cpp')
fi
LOG="$(mktemp)"
trap 'rm -f "$LOG"' EXIT
# One clang-tidy per file, as many at a time as there are cores; warnings are errors.
if ! printf '%s\n' "${FILES[@]}" | xargs -P "$(nproc)" -I{} \
  clang-tidy -p "$DB" --quiet --warnings-as-errors='*' "${EXTRA[@]}" {} >"$LOG" 2>&1; then
  grep -E "(warning|error):" "$LOG" | sort -u
  echo "clang_tidy: warnings in the files above"
  exit 1
fi
echo "clang_tidy: ${#FILES[@]} files clean"
