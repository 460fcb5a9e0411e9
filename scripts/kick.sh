#!/usr/bin/env bash
# The main job from a fresh clone: installs what is missing, builds `sipline`, plans the paper's
# kick (examples/kick.yaml: HRP-2-like robot, 30 DoF), certifies it, writes the results and the
# figures to out/kick/. Extra arguments go to `sipline plan` (e.g. --order 5 --remainder none).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=${SIPLINE_JOBS:-2}
scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$jobs" --target sipline
out=${SIPLINE_OUT:-out/kick}
status=0
build/sip/sipline plan examples/kick.yaml --out "$out" "$@" || status=$?
if [ -f tools/plot.py ]; then
  build/sip/sipline plot "$out" || echo "kick.sh: plotting failed (the plan's files are still in $out)"
fi
echo "kick.sh: results in $out (solution.json, certificate.json, trajectory.csv, models.json, plots/)"
exit $status
