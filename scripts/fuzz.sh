#!/usr/bin/env bash
# Runs every libFuzzer target of build-asan/ (scripts/sanitize.sh builds them) for SECONDS each (default
# 60), seeded from tests/fuzz/corpus/<target>/ (hand-made files and the regression inputs of every defect
# found so far) plus the sample files its reader takes (the mug scan from ../shared/data where present).
# Prints executions and time per target; fails on any crash, timeout (-timeout=10 s per input, 60 s for the
# planner), out-of-memory (-rss_limit_mb=2048) or sanitizer report.
# Crash inputs are kept in build-asan/fuzz/artifacts/. The seed is fixed (SPACECURVE_FUZZ_SEED, default 1)
# and the corpus copied afresh, so a run repeats the inputs of the previous one (as far as its time reaches).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
root="$(pwd)"
work="$root/build-asan/fuzz"
mkdir -p "$work/artifacts"
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:symbolize=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
data="${SPACECURVE_DATA_DIR:-$root/../shared/data}"
declare -A samples=([text_reader]="$root/samples/seed_table1.tsv" [pcd_reader]="$data/table_scene_mug_stereo_textured.pcd"
                    [ply_reader]="" [planner]="" [ascii_pcd]="" [options]="")
# The mug scan (test data outside the repository, used where present) is 1.7 MB; inputs are cut to max_len,
# so it seeds a truncated compressed PCD.
declare -A max_len=([text_reader]=16384 [pcd_reader]=16384 [ply_reader]=16384 [planner]=2048 [ascii_pcd]=4096 [options]=4096)
# The planner's kinked-curve inputs take up to ~15 s under ASan+UBSan on a loaded machine (0.7 s in Release).
# (A 228-byte input of 2026-12-17 that asked 10^6 parts of one interval, 126 s under the sanitizers, was an
# arc-length defect at a near-cusp, fixed: corpus/planner/regress_cusp_arc_length, 0.2 s in Release.)
declare -A timeout=([text_reader]=10 [pcd_reader]=10 [ply_reader]=10 [planner]=60 [ascii_pcd]=10 [options]=10)
failed=0
summary=()
for target in text_reader pcd_reader ply_reader planner ascii_pcd options; do
  exe="$root/build-asan/tests/fuzz/fuzz_$target"
  corpus="$work/corpus_$target"
  rm -rf "$corpus" && mkdir -p "$corpus"
  cp "$root/tests/fuzz/corpus/$target/"* "$corpus/" 2>/dev/null || true
  for s in ${samples[$target]}; do
    if [ -f "$s" ]; then cp "$s" "$corpus/"; else echo "fuzz_$target: seed $s is absent, skipped"; fi
  done
  log="$work/$target.log"
  echo "fuzz_$target: ${seconds} s, seeds: $(ls "$corpus" | wc -l) files"
  status=0
  (cd "$work" && timeout $((seconds * 3 + 60)) "$exe" -seed="${SPACECURVE_FUZZ_SEED:-1}" -max_total_time="$seconds" -timeout="${timeout[$target]}" -rss_limit_mb=2048 \
      -max_len="${max_len[$target]}" -print_final_stats=1 -artifact_prefix="$work/artifacts/${target}-" "$corpus") \
      >"$log" 2>&1 || status=$?
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
  rate=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
  secs=$(grep -o 'Done [0-9]* runs in [0-9]* second' "$log" | grep -o 'in [0-9]*' | grep -o '[0-9]*' || echo "?")
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*' || echo "?")
  line=$(printf '%-18s %10s executions in %4s s (%6s/s), coverage %5s edges, corpus %5s -> exit %d' \
         "fuzz_$target" "$execs" "$secs" "$rate" "$cov" "$(ls "$corpus" | wc -l)" "$status")
  summary+=("$line")
  if [ "$status" -ne 0 ]; then
    failed=1
    echo "fuzz_$target FAILED (exit $status); the end of its log ($log):"
    tail -60 "$log"
  fi
done
echo "== fuzzing summary"
printf '%s\n' "${summary[@]}"
exit $failed
