#!/usr/bin/env bash
# scripts/fuzz.sh [SECONDS] [HARNESS...] — runs the libFuzzer harnesses of tests/fuzz.
#
# Configures a clang build with -DSIPLINE_FUZZ=ON in build-fuzz/ (coverage, ASan, UBSan), builds
# fuzz_problem, fuzz_urdf, fuzz_solution and fuzz_view (or the HARNESS names given: problem, urdf,
# solution, view) (the loaders do not depend on the Taylor order: one order is built, no Python
# module, no viewer bundle) and runs each for SECONDS (default 60) on one core with a seed corpus
# from the repo's own files: examples/*.yaml, tests/*/data/*.yaml and tests/fuzz/corpus/problem
# (problem), models/*.urdf and tests/*/data/*.urdf (urdf), tests/fuzz/corpus/solution (solution),
# tests/fuzz/corpus/view (view: solution, certificate and sim.csv of a plan, cut by "--8<--"
# lines), plus every regression input, and the dictionary tests/fuzz/<name>.dict where there is
# one (the problem file's keys; the output files' fields). The corpus grows in
# build-fuzz/corpus/<name>/ (kept between runs). A crash, an uncaught exception, a leak or a
# timeout leaves its input in build-fuzz/findings/<name>/; copy it to tests/fuzz/pending/<name>/
# (not replayed) or, once fixed, to tests/fuzz/regressions/<name>/ (replayed by ctest).
# Prints executions/s and the findings per harness; exits 1 if any harness found something.
# SIPLINE_FUZZ_ARGS adds libFuzzer flags, e.g. "-fork=1 -ignore_crashes=1" to go on past a crash.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
seconds="${1:-60}"
shift || true
harnesses=("$@")
[ ${#harnesses[@]} -gt 0 ] || harnesses=(problem urdf solution view)
build="${SIPLINE_FUZZ_BUILD:-$root/build-fuzz}"

command -v clang++ > /dev/null || { echo "fuzz.sh: clang++ not found (apt-get install clang)" >&2; exit 2; }
launcher=()
if command -v ccache > /dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DSIPLINE_FUZZ=ON -DSIPLINE_BUILD_BENCH=OFF -DSIPLINE_SIP_ORDERS=5 -DSIPLINE_PYTHON=OFF \
    -DSIPLINE_BUILD_VIEWER=OFF "${launcher[@]}" > /dev/null
fi
targets=()
for h in "${harnesses[@]}"; do targets+=("fuzz_$h"); done
cmake --build "$build" -j2 --target "${targets[@]}"

seeds() {
  case "$1" in
    problem) ls "$root"/examples/*.yaml "$root"/tests/*/data/*.yaml "$root"/tests/fuzz/corpus/problem/* ;;
    urdf) ls "$root"/models/*.urdf "$root"/tests/*/data/*.urdf ;;
    solution) ls "$root"/tests/fuzz/corpus/solution/* ;;
    view) ls "$root"/tests/fuzz/corpus/view/* ;;
  esac
  find "$root/tests/fuzz/regressions/$1" -type f ! -name '.*' 2> /dev/null || true
}

status=0
summary=()
for h in "${harnesses[@]}"; do
  corpus="$build/corpus/$h"
  findings="$build/findings/$h"
  mkdir -p "$corpus" "$findings"
  seeds "$h" | while read -r f; do cp "$f" "$corpus/seed_$(basename "$f")"; done
  log="$build/fuzz_$h.log"
  max_len=65536
  [ "$h" != view ] || max_len=400000  # a kick's certificate is 200 kB
  dict=()
  if [ -f "$root/tests/fuzz/$h.dict" ]; then dict=(-dict="$root/tests/fuzz/$h.dict"); fi
  echo "== fuzz_$h for ${seconds}s (log $log)" >&2
  set +e
  ASAN_OPTIONS="detect_leaks=1:allocator_may_return_null=1" \
    "$build/tests/fuzz/fuzz_$h" "$corpus" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=4096 \
    -max_len="$max_len" -print_final_stats=1 -artifact_prefix="$findings/" "${dict[@]}" ${SIPLINE_FUZZ_ARGS:-} \
    > "$log" 2>&1
  rc=$?
  set -e
  # The last status line, "#<runs> ... exec/s: <rate> ...", in both normal and fork mode.
  execs="$(grep -oE '^#[0-9]+' "$log" | tail -1 | tr -d '#')"
  rate="$(grep -oE 'exec/s: [0-9]+' "$log" | tail -1 | awk '{print $2}')"
  found="$(find "$findings" -type f | wc -l)"
  top=""
  if [ "$rc" -ne 0 ] || [ "$found" -gt 0 ]; then
    status=1
    top="$(grep -m1 -E 'ERROR: (AddressSanitizer|LeakSanitizer|libFuzzer)|runtime error|terminate called' "$log" || true)"
  fi
  summary+=("fuzz_$h: ${execs:-0} executions in ${seconds}s (${rate:-0}/s), corpus $(ls "$corpus" | wc -l) files, findings $found ${top:+— $top}")
done
printf '%s\n' "${summary[@]}"
exit $status
