#!/usr/bin/env bash
# Fresh Debian 12 to poses: installs the dependencies, builds, plans the paper's Table 1.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh spacecurve_cli
mkdir -p out
./build/tools/spacecurve plan samples/seed_table1.tsv -o out/seed_table1_poses.csv --report out/seed_table1_report.json
echo "poses: $(pwd)/out/seed_table1_poses.csv; report: $(pwd)/out/seed_table1_report.json"
