#!/usr/bin/env bash
# Every figure of docs/reproduction.md from a fresh clone: installs what is missing, builds
# sipline and the benchmarks (Release), runs Table I, the rnea rows, the tightness tables, the
# Table II plans (kick.yaml's two configurations, kick_paper.yaml, kick_fast.yaml) and the
# grid-versus-certified plans (and, when IPOPT is installed, the peer baseline), then writes
# out/reproduce/results.md.
# Arguments go to tools/reproduce.py (--threads N, --quick for the benchmarks only).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=${SIPLINE_JOBS:-2}
scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DSIPLINE_BUILD_BENCH=ON
cmake --build build -j"$jobs" --target sipline sip_table1 sip_plan_bench dynamics_bench taylor_tightness bspline_tightness multivariate_tightness
# Optional: the IPOPT peer baseline (bench/peers, configured only when IPOPT is installed:
# apt-get install coinor-libipopt-dev); tools/reproduce.py runs it when it was built.
if cmake --build build --target help | grep peer_ipopt > /dev/null; then
  cmake --build build -j"$jobs" --target peer_ipopt
else
  echo "reproduce: IPOPT not found (coinor-libipopt-dev): the peer baseline is skipped"
fi
python3 tools/reproduce.py build "${SIPLINE_OUT:-out/reproduce}" "$@"
