#!/usr/bin/env bash
# Configures build-asan/ with clang: every target under AddressSanitizer + UndefinedBehaviorSanitizer
# (-fno-sanitize-recover=all: the first report fails), the library also instrumented for libFuzzer, and the
# fuzz targets of tests/fuzz. One extra tree serves both the sanitizer test suite and the fuzzers.
# Builds the given targets (default: all).
set -euo pipefail
cd "$(dirname "$0")/.."
mkdir -p build-asan
# -Werror stays on the gcc tree (build/); clang's warning set differs and is not the gate here.
CC=clang-14 CXX=clang++-14 cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -gline-tables-only" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O2 -gline-tables-only" \
  -DSPACECURVE_SANITIZE=ON -DSPACECURVE_BUILD_FUZZERS=ON -DSPACECURVE_BUILD_TESTS=ON \
  ${SPACECURVE_CMAKE_ARGS:-} >build-asan/configure.log 2>&1 || { cat build-asan/configure.log; exit 1; }
if [ $# -eq 0 ]; then
  cmake --build build-asan -j "$(nproc)"
else
  for target in "$@"; do cmake --build build-asan -j "$(nproc)" --target "$target"; done
fi
