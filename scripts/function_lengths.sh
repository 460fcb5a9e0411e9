#!/usr/bin/env bash
# Lists the functions longer than a threshold (default 80 lines, CONTRIBUTING.md "Style"), with
# clang-tidy's readability-function-size check: the lines of the body, whitespace and comments
# included. Needs a build's compile_commands.json (CMAKE_EXPORT_COMPILE_COMMANDS, on by default).
#   scripts/function_lengths.sh [-p BUILD] [-t LINES] [FILE ...]
# Without FILEs: every source of sip/ (library and tools), bench/sip and python/src, and the
# headers they include from the repository. Prints "LINES  FILE:LINE  FUNCTION", longest first.
set -euo pipefail
cd "$(dirname "$0")/.."
build=build
threshold=80
while getopts "p:t:" o; do
  case $o in
    p) build=$OPTARG ;;
    t) threshold=$OPTARG ;;
    *) echo "usage: $0 [-p BUILD] [-t LINES] [FILE ...]" >&2; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
if [ ! -f "$build/compile_commands.json" ]; then
  echo "function_lengths.sh: $build/compile_commands.json not found (configure a build first)" >&2
  exit 2
fi
if [ $# -eq 0 ]; then
  mapfile -t files < <(git ls-files 'sip/src/*.cpp' 'sip/tools/*.cpp' 'bench/sip/*.cpp' \
                         'python/src/*.cpp' 'dynamics/src/instantiate_derivatives.cpp')
else
  files=("$@")
fi
config="{CheckOptions: [{key: readability-function-size.LineThreshold, value: $threshold}]}"
for f in "${files[@]}"; do
  clang-tidy -p "$build" --quiet -checks='-*,readability-function-size' -config="$config" \
    -header-filter="^$PWD/(sip|dynamics|bench|python)/" "$f" 2>/dev/null || true
done | awk -v root="$PWD/" '
  /warning: function .* exceeds/ { match($0, /function '\''[^'\'']*'\''/);
    name = substr($0, RSTART + 10, RLENGTH - 11); split($1, at, ":"); place = at[1] ":" at[2] }
  /note: [0-9]+ lines including/ { n = $3; sub(root, "", place); print n "  " place "  " name }' |
  sort -u | sort -rn
