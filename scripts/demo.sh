#!/usr/bin/env bash
# The main job from a fresh clone: installs what is missing, builds, prints the enclosure
# tightness table of the taylor layer (the kick planner replaces this later).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=${SIPLINE_JOBS:-2}
scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$jobs" --target taylor_tightness
build/bench/taylor_tightness
