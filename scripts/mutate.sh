#!/usr/bin/env bash
# scripts/mutate.sh [BUILD_DIR] — the taylor layer's soundness mutations, one at a time.
#
# Each mutation removes or weakens one piece of the rigorous error accounting (a rounding term,
# a Lagrange remainder, libm's widening, MPFR's directed rounding). For each: apply it to the
# source, rebuild the taylor tests, run them, restore the file, and record whether the suite
# caught it (a test failed) and by which tests. A mutation the suite does not catch is a hole in
# the tests (or a term that is provably redundant). Prints a table; exits 1 if any was missed.
#
# BUILD_DIR (default build-mutate) is a Release build at -O1 (faster to rebuild; the tests do not
# depend on the optimisation level). The source tree is restored even on Ctrl-C.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build-mutate}"
cd "$root"

launcher=()
if command -v ccache > /dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O1 -DNDEBUG" \
    -DSIPLINE_BUILD_BENCH=OFF "${launcher[@]}" > /dev/null
fi

# name | file | exact text (must occur once) | replacement
mutations=(
  "combine: drop the rounding term|taylor/include/sipline/taylor/taylor_model.hxx|if constexpr (kRound) e += (N + 2) * kU * rounding;|if constexpr (kRound) e += 0.0 * rounding;"
  "mulSymmetric: drop the rounding term|taylor/include/sipline/taylor/taylor_model.hxx|if constexpr (kRound) e += (N + 2) * kU * ax * ay;|if constexpr (kRound) e += 0.0 * ax * ay;"
  "product: drop the rounding term|taylor/include/sipline/taylor/taylor_model.hxx|if constexpr (kRound) e = (N + 2) * kU * ax * ay;|if constexpr (kRound) e = 0.0 * ax * ay;"
  "libm widened by 0 ulps|taylor/include/sipline/taylor/rounding.hpp|inline constexpr int kLibmUlps = 4;|inline constexpr int kLibmUlps = 0;"
  "MPFR rounds to nearest|taylor/src/elementary_mpfr.cpp|return up ? MPFR_RNDU : MPFR_RNDD;|return MPFR_RNDN;"
  "model addition: drop the rounding term|taylor/include/sipline/taylor/taylor_model.hxx|  if constexpr (Access::kRem) rem_ += y.rem_;
  Access::addRounding(*this, 1.0);
  return *this;|  if constexpr (Access::kRem) rem_ += y.rem_;
  return *this;"
  "exp: Lagrange remainder halved|taylor/include/sipline/taylor/taylor_model.hxx|return exp(z) * inverseFactorial(N + 1); }|return exp(z) * inverseFactorial(N + 1) * 0.5; }"
  "sin/cos: Lagrange remainder / (N+2)|taylor/include/sipline/taylor/taylor_model.hxx|const Interval hn = pow(bh, N + 1) * inverseFactorial(N + 1);|const Interval hn = pow(bh, N + 1) * inverseFactorial(N + 2);"
  "interval addition: no outward step|taylor/include/sipline/taylor/interval.hpp|return Interval::outward(x.lower() + y.lower(), x.upper() + y.upper(), \"addition\");|return Interval(x.lower() + y.lower(), x.upper() + y.upper());"
  "product: drop the top truncated term|taylor/include/sipline/taylor/taylor_model.hxx|taylor::detail::extents(full, N + 1, 2 * N);|taylor::detail::extents(full, N + 1, 2 * N - 1);"
  "polynomial range: no error bound|taylor/include/sipline/taylor/taylor_model.hxx|return Interval::outward(c[0] - errorBound(dn), c[0] + errorBound(up));|return Interval::outward(c[0] - dn, c[0] + up);"
  "MPFR upper bound of a pair not stepped|taylor/src/elementary_mpfr.cpp|  if (ternary != 0) mpfr_nextabove(s.r);
|"
)

backup=""
target=""
restore() {
  if [ -n "$backup" ] && [ -f "$backup" ]; then
    cp "$backup" "$target"
    rm -f "$backup"
    backup=""
  fi
}
trap restore EXIT INT TERM

# apply FILE OLD NEW: replaces the one occurrence of OLD (exit 3 if it is not exactly one).
apply() {
  python3 - "$1" "$2" "$3" << 'PY'
import sys
path, old, new = sys.argv[1:4]
text = open(path).read()
n = text.count(old)
if n != 1:
    sys.exit(3)
open(path, "w").write(text.replace(old, new))
PY
}

rows=()
missed=0
log="$build/mutate-logs"
mkdir -p "$log"
for i in "${!mutations[@]}"; do
  IFS='|' read -r -d '' name file old new <<< "${mutations[$i]}" || true
  new="${new%$'\n'}"
  target="$root/$file"
  backup="$(mktemp)"
  cp "$target" "$backup"
  if ! apply "$target" "$old" "$new"; then
    restore
    rows+=("$name|n/a|the text to mutate is not in $file (update this script)")
    missed=1
    continue
  fi
  echo "== [$((i + 1))/${#mutations[@]}] $name" >&2
  if ! cmake --build "$build" -j2 --target taylor_test > "$log/$i.build.log" 2>&1; then
    restore
    rows+=("$name|n/a|does not compile (see $log/$i.build.log)")
    missed=1
    continue
  fi
  set +e
  "$build/tests/taylor/taylor_test" --gtest_brief=1 > "$log/$i.test.log" 2>&1
  status=$?
  set -e
  restore
  if [ $status -ne 0 ]; then
    by="$(grep -E '^\[  FAILED  \] [A-Za-z0-9_/.]+ \(' "$log/$i.test.log" | awk '{print $4}' |
      sort -u | head -3 | paste -sd, -)"
    n="$(grep -cE '^\[  FAILED  \] [A-Za-z0-9_/.]+ \(' "$log/$i.test.log" || true)"
    rows+=("$name|y|$n tests failed, e.g. ${by:-the test binary crashed}")
  else
    rows+=("$name|n|no test failed")
    missed=1
  fi
done
# Rebuild the unmutated tests so the build dir is left consistent.
cmake --build "$build" -j2 --target taylor_test > "$log/final.build.log" 2>&1 || true

printf '| %-40s | %-6s | %s\n' "mutation" "caught" "by"
printf '|%s|%s|%s\n' "$(printf -- '-%.0s' {1..42})" "--------" "------------------------------"
for r in "${rows[@]}"; do
  IFS='|' read -r name caught by <<< "$r"
  printf '| %-40s | %-6s | %s\n' "$name" "$caught" "$by"
done
exit $missed
