#!/usr/bin/env bash
# Fresh Debian 12 to a tested build: installs the dependencies, builds with -Werror, runs every test.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
ctest --test-dir build --output-on-failure -j "$(nproc)"
