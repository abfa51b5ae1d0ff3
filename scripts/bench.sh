#!/usr/bin/env bash
# Runs the whole benchmark suite of issue 9 and prints its tables (Markdown) with the machine, the load
# and the command of every section. Builds build/ with -DSPACECURVE_BUILD_BENCHMARKS=ON first.
#
#   bash scripts/bench.sh                 # full sizes (about 30-40 minutes on 2 cores)
#   BENCH_QUICK=1 bash scripts/bench.sh   # small sizes, a smoke test of the suite (a minute)
#   BENCH_PCL_1E7=1 bash scripts/bench.sh # also the PCL cylinder pipeline on 1e7 points, once (minutes)
#   BENCH_REPEAT=5 (default), BENCH_THREADS=2 (default)
set -euo pipefail
cd "$(dirname "$0")/.."
SPACECURVE_CMAKE_ARGS="-DSPACECURVE_BUILD_BENCHMARKS=ON ${SPACECURVE_CMAKE_ARGS:-}" \
  bash scripts/build.sh spacecurve_cli bench_read bench_fit_cylinder bench_curve bench_surface_normal >/dev/null
B=build/tools/bench
R=${BENCH_REPEAT:-5}
T=${BENCH_THREADS:-2}
if [ -n "${BENCH_QUICK:-}" ]; then
  READ=10000,100000; FIT=10000,100000; CURVE=1000,10000; NORMALS=20000,100000; R=3
else
  READ=100000,1000000,10000000; FIT=100000,1000000; CURVE=10000,100000,1000000; NORMALS=100000,1000000,10000000
fi

section() {  # title, then the command, which is echoed and run
  local title=$1; shift
  echo
  echo "### $title"
  echo
  echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)"
  echo
  echo '```sh'
  echo "$*"
  echo '```'
  echo
  "$@"
  echo
  echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
}

echo "## spacecurve benchmark suite, $(date -u '+%Y-%m-%d %H:%M UTC'), commit $(git rev-parse --short HEAD 2>/dev/null || echo '?')"
echo
echo '```'
lscpu | grep -E '^(Model name|Architecture|CPU\(s\)|Thread|Core|Socket|L2|L3)' || true
grep MemTotal /proc/meminfo || true
g++ --version | head -1
echo "uptime: $(uptime)"
echo '```'

section "Reading point files (ASCII xyz/csv, ascii and binary PCD)" \
  $B/bench_read --sizes $READ --repeat $R
section "fit-cylinder against the PCL pipeline" \
  $B/bench_fit_cylinder --sizes $FIT --repeat $R --threads $T
if [ -z "${BENCH_QUICK:-}" ]; then
  section "fit-cylinder on 1e7 points (spacecurve only)" \
    $B/bench_fit_cylinder --sizes 10000000 --repeat 3 --threads $T --pcl-max 0
  if [ -n "${BENCH_PCL_1E7:-}" ]; then
    section "fit-cylinder on 1e7 points, PCL once" $B/bench_fit_cylinder --sizes 10000000 --repeat 1 --threads $T
  fi
fi
section "Ordering + smoothing spline + sampling + poses of noisy laser-line samples" \
  $B/bench_curve --sizes $CURVE --repeat $R
section "Surface normals for 10,000 poses against NormalEstimationOMP" \
  $B/bench_surface_normal --sizes $NORMALS --queries 10000 --repeat $R --threads $T

echo
echo "### The whole plan on Table 1 as a process"
echo
echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)"
echo
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
if command -v hyperfine >/dev/null; then
  echo '```sh'
  echo "hyperfine -N --warmup 3 --runs 40 'build/tools/spacecurve plan samples/seed_table1.tsv -o $out/t.csv' ... (also --threads 1, --method paper, --help)"
  echo '```'
  hyperfine -N --warmup 3 --runs 40 --export-markdown "$out/plan.md" --export-json "$out/plan.json" --style none \
    "build/tools/spacecurve plan samples/seed_table1.tsv -o $out/t.csv" \
    "build/tools/spacecurve plan samples/seed_table1.tsv -o $out/t.csv --threads 1" \
    "build/tools/spacecurve plan samples/seed_table1.tsv -o $out/t.csv --method paper" \
    "build/tools/spacecurve --help" >/dev/null
  cat "$out/plan.md"
  echo
  # hyperfine's table gives means; the goal is a median:
  python3 -c 'import json,sys
for r in json.load(open(sys.argv[1]))["results"]:
    print("median %.1f ms (user %.1f ms, system %.1f ms) of %d runs: %s" % (r["median"]*1e3, r["user"]*1e3, r["system"]*1e3, len(r["times"]), r["command"]))' "$out/plan.json"
else
  echo "(hyperfine not installed: apt-get install hyperfine)"
fi
/usr/bin/time -v build/tools/spacecurve plan samples/seed_table1.tsv -o "$out/t.csv" 2>&1 >/dev/null | grep -E 'Maximum resident' || true
echo "shared libraries loaded by build/tools/spacecurve: $(ldd build/tools/spacecurve | wc -l)"
echo
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
