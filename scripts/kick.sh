#!/usr/bin/env bash
# The main job from a fresh clone: installs what is missing, builds `sipline`, plans the paper's
# kick (examples/kick.yaml: HRP-2-like robot, 30 DoF), certifies it, writes the results, the
# figures and the interactive page view.html to out/kick/. Extra arguments go to `sipline plan`
# (e.g. --order 5 --tighten-by-remainder off).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=${SIPLINE_JOBS:-2}
scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$jobs" --target sipline sipline_viewer
out=${SIPLINE_OUT:-out/kick}
status=0
build/sip/sipline plan examples/kick.yaml --out "$out" "$@" || status=$?
if [ -f tools/plot.py ]; then
  build/sip/sipline plot "$out" || echo "kick.sh: plotting failed (the plan's files are still in $out)"
fi
# The interactive page: the motion in 3D and every row with its certified enclosures.
if [ -f "$out/certificate.json" ]; then
  build/sip/sipline view "$out" || echo "kick.sh: sipline view failed (the plan's files are still in $out)"
fi
echo "kick.sh: results in $out (solution.json, certificate.json, trajectory.csv, models.json, plots/, view.html)"
if [ -f "$out/view.html" ]; then
  echo "kick.sh: open $(cd "$out" && pwd)/view.html in a browser"
fi
exit $status
