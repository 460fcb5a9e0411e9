#!/usr/bin/env bash
# Every figure of docs/reproduction.md from a fresh clone: installs what is missing, builds
# sipline and the benchmarks (Release), runs Table I, the rnea rows, the tightness tables, the two
# Table II plans and the grid-versus-certified plans, then writes out/reproduce/results.md.
# Arguments go to tools/reproduce.py (--threads N, --quick for the benchmarks only).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=${SIPLINE_JOBS:-2}
scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DSIPLINE_BUILD_BENCH=ON
cmake --build build -j"$jobs" --target sipline sip_table1 sip_plan_bench dynamics_bench taylor_tightness bspline_tightness multivariate_tightness
python3 tools/reproduce.py build "${SIPLINE_OUT:-out/reproduce}" "$@"
