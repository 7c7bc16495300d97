#!/usr/bin/env bash
# run_fuzzer.sh FUZZER CORPUS SECONDS MAX_LEN SEED...: runs one libFuzzer harness for SECONDS on
# CORPUS (kept between runs, new inputs go there), seeded with the SEED files and folders; the
# status is libFuzzer's (non-zero on a crash, leak, timeout or out-of-memory, whose input is
# saved next to CORPUS as CORPUS.crash-*). The mutations start from a fixed seed (-seed=1), so a
# failure in CI reproduces; long runs (README, Fuzzing) call the harness directly.
set -euo pipefail
fuzzer="$1" corpus="$2" seconds="$3" max_len="$4"
shift 4
seeds="$corpus.seeds"
mkdir -p "$corpus" "$seeds"
for seed in "$@"; do
  if [ -d "$seed" ]; then cp -r "$seed"/. "$seeds"/; else cp "$seed" "$seeds"/; fi
done
exec "$fuzzer" -seed=1 -max_total_time="$seconds" -max_len="$max_len" -timeout=10 -rss_limit_mb=2048 \
  -malloc_limit_mb=1024 -print_final_stats=1 -artifact_prefix="$corpus.crash-" "$corpus" "$seeds"
