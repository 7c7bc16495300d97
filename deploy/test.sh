#!/usr/bin/env bash
# Runs the whole suite (unit, integration, format, clang-tidy, house rules) with ctest on the
# build made by deploy/setup.sh, then the sanitizer pass and the fuzz pass. Every DDS test
# isolates itself on its own domain id, so the suite runs in parallel.
#   deploy/test.sh               the suite, the sanitizer pass, the fuzz pass (what CI runs)
#   deploy/test.sh --suite       the suite only
#   deploy/test.sh --sanitize    the sanitizer pass only: build-sanitize (clang, the address and
#                                undefined-behaviour sanitizers, -O2, line tables), its unit and
#                                integration tests (not those of label slow)
#   deploy/test.sh --fuzz [S]    the fuzz pass only: the libFuzzer harnesses of the same tree,
#                                each for S seconds (default 10)
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${HELIX_BUILD_DIR:-$ROOT/build}"
export SKIP_DEFAULT_XML_FILE=1
export ROS_DISCOVERY_SERVER=

# Shared-memory segments a killed participant left (Fast DDS leaves them after kill -9, and the
# suite kills on purpose): removed before and after the suite; segments in use are kept.
shm_clean() { fastdds shm clean >/dev/null 2>&1 || true; }

# Both return ctest's status: `set -e` does not apply inside a function called from `&&`, so a
# failed test must be returned, not left to stop the script (it once let a red suite pass).
suite() {
  local status=0
  shm_clean
  ctest --test-dir "$BUILD" --output-on-failure -j"$(nproc)" --timeout 600 || status=$?
  shm_clean
  return "$status"
}

# Left out of the sanitizer pass (run in the suite): the Ceres maneuver solves, 30-160 s each
# under the sanitizers (371 s of the pass's 12 min of test CPU time, measured), the price of
# quantization (its small library and continuous problems: 97 s), and the tests of label slow
# (the subset library's Ceres build, 3 min plain, and the flights on it: not labelled
# integration, so -L integration leaves them out).
SANITIZE_EXCLUDE='builder\.ManeuverSpec\.LevelToTurn|primitives\.Maneuver\.(DefaultGrid|ActiveLoadFactor|RefiningTheGrid)|quantization\.Price\.'

# One tree for the sanitizer and the fuzz passes: clang (it builds this code under ASan twice as
# fast as GCC 12: output_feedback.cpp 26 s against 53 s), every target with ASan + UBSan and
# libFuzzer's coverage instrumentation (not of Eigen and Ceres: tests/fuzz/coverage_ignorelist.txt);
# the tests, every executable they start and the harnesses.
SANITIZED="$ROOT/build-sanitize"
sanitized_build() {
  cmake -S "$ROOT" -B "$SANITIZED" -G Ninja -DCMAKE_CXX_COMPILER=clang++ \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHELIX_SANITIZE=address,undefined -DHELIX_FUZZ=ON \
    -DHELIX_FUZZ_SECONDS="${1:-10}" -DHELIX_CLANG_TIDY=OFF >/dev/null
  cmake --build "$SANITIZED" -j"$(nproc)" --target "${@:2}"
}

# The unit and integration tests of the sanitized tree: the services the integration tests start
# are the sanitized ones, so a defect in a service's own loop aborts it (abort_on_error) and fails
# its test.
sanitize() {
  sanitized_build 10 helix_unit_tests helix_integration_tests helix_fuzzers || return
  local status=0 asan_options=detect_leaks=1:abort_on_error=1
  export UBSAN_OPTIONS=print_stacktrace=1 LSAN_OPTIONS="suppressions=$ROOT/tests/sanitizer/lsan.supp"
  ASAN_OPTIONS="$asan_options" ctest --test-dir "$SANITIZED" --output-on-failure -j"$(nproc)" \
    --timeout 600 -L unit -E "$SANITIZE_EXCLUDE" || status=$?
  # Debian's libfastrtps 2.9.1 deletes its StatisticsReaderImpl through a base of another size
  # (new-delete-type-mismatch in RTPSReader::~RTPSReader, every DataReader destroyed): not ours,
  # so that one check is off where Fast DDS readers are destroyed, the integration tests.
  # The namespace tests (Hosts, SevenHosts) run in the plain suite only: the real-time flight's
  # pace under ASan on a loaded machine is not real time, and their services are the ones the
  # other tests run.
  shm_clean
  ASAN_OPTIONS="$asan_options:new_delete_type_mismatch=0" ctest --test-dir "$SANITIZED" \
    --output-on-failure -j"$(nproc)" --timeout 600 -L integration -LE slow -E '^(Seven)?Hosts\.' || status=$?
  shm_clean
  return "$status"
}

# Every harness from its seeds and regressions, then S seconds of new inputs (ctest -L fuzz).
fuzz() {
  sanitized_build "${1:-10}" helix_fuzzers || return
  ctest --test-dir "$SANITIZED" --output-on-failure -j"$(nproc)" -L fuzz || return
}

case "${1:-}" in
  --suite) suite ;;
  --sanitize) sanitize ;;
  --fuzz) fuzz "${2:-10}" ;;
  "") suite && sanitize && fuzz 10 ;;
  *) echo "usage: deploy/test.sh [--suite|--sanitize|--fuzz [SECONDS]]" >&2; exit 2 ;;
esac
