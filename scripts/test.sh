#!/usr/bin/env bash
# Runs the whole test suite from a fresh clone: installs what is missing, builds, runs ctest.
# 0) Formatting: every C++ file as .clang-format says (scripts/format.sh --check; fix with
#    scripts/format.sh).
# 1) Release build: every test (unit, package consumer, CLI).
# 2) AddressSanitizer + UndefinedBehaviorSanitizer build (the tests' own sources at -O0, the layers
#    at -O1: CONTRIBUTING.md "Where CI's time goes"): the unit tests once more (not the
#    package consumers, nor the kick end to end, label e2e: 10-20x slower under the sanitizers,
#    nor the browser viewer, label viewer: no page is bundled there, nor the Python tests,
#    label python: an extension under ASan needs the sanitizer runtime preloaded).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=${SIPLINE_JOBS:-2}
scripts/install-deps.sh
scripts/format.sh --check

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DSIPLINE_BUILD_BENCH=OFF
cmake --build build -j"$jobs"
(cd build && ctest --output-on-failure -j"$jobs")

if [ "${SIPLINE_SKIP_SANITIZERS:-0}" != "1" ]; then
  cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSIPLINE_SANITIZE=ON -DSIPLINE_BUILD_BENCH=OFF
  cmake --build build-asan -j"$jobs"
  (cd build-asan && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
     ctest --output-on-failure -j"$jobs" -LE 'package|e2e|viewer|python')
fi
