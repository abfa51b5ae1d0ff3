#!/usr/bin/env bash
# Configures build/ (Release, warnings as errors, tests on) and builds the given targets (default: all).
# demo.sh and test.sh use the same configuration, so the second reuses what the first compiled.
set -euo pipefail
cd "$(dirname "$0")/.."
mkdir -p build
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DSPACECURVE_WERROR=ON -DSPACECURVE_BUILD_TESTS=ON \
  ${SPACECURVE_CMAKE_ARGS:-} >build/configure.log 2>&1 || { mkdir -p build; cat build/configure.log 2>/dev/null; exit 1; }
if [ $# -eq 0 ]; then
  cmake --build build -j "$(nproc)"
else
  for target in "$@"; do cmake --build build -j "$(nproc)" --target "$target"; done
fi
