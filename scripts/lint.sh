#!/usr/bin/env bash
# clang-tidy (.clang-tidy: naming, bugprone, performance) on the library sources, with the
# compile commands of a configured build tree. Slow on the heavy template translation units
# (minutes each); run it before a restructuring lands, not in CI.
#   scripts/lint.sh [BUILD_DIR] [FILE...]   (default: build, every .cpp of the four layers)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
shift || true
tidy=${CLANG_TIDY:-clang-tidy}
if ! command -v "$tidy" >/dev/null; then
  echo "lint.sh: $tidy not found (Debian: apt-get install clang-tidy)" >&2
  exit 2
fi
if [ ! -f "$build/compile_commands.json" ]; then
  echo "lint.sh: $build/compile_commands.json missing: configure first (cmake -S . -B $build)" >&2
  exit 2
fi
if [ $# -gt 0 ]; then
  files=("$@")
else
  mapfile -t files < <(git ls-files 'taylor/src/*.cpp' 'bspline/src/*.cpp' 'dynamics/src/*.cpp' \
                         'sip/src/*.cpp' 'sip/src/**/*.cpp' 'sip/tools/*.cpp' | sort -u)
fi
status=0
for f in "${files[@]}"; do
  echo "== $f"
  "$tidy" -p "$build" --quiet "$f" 2>/dev/null | grep -E "warning:|error:" && status=1
done
exit $status
