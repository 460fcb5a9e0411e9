#!/usr/bin/env bash
# clang-format over every C++ file of the repository (.clang-format: Google style, 100 columns).
#   scripts/format.sh          reformat in place
#   scripts/format.sh --check  change nothing; exit 1 and list the files that differ
# scripts/test.sh runs the check first, so an unformatted file fails CI.
set -euo pipefail
cd "$(dirname "$0")/.."
format=${CLANG_FORMAT:-clang-format}
if ! command -v "$format" >/dev/null; then
  echo "format.sh: $format not found (Debian: apt-get install clang-format)" >&2
  exit 2
fi
mapfile -t files < <(git ls-files '*.cpp' '*.hpp' '*.hxx' | grep -v '^viewer/npm/')
if [ "${1:-}" = "--check" ]; then
  bad=()
  for f in "${files[@]}"; do
    "$format" --dry-run -Werror "$f" >/dev/null 2>&1 || bad+=("$f")
  done
  if [ ${#bad[@]} -gt 0 ]; then
    echo "format.sh: ${#bad[@]} file(s) differ from .clang-format (run scripts/format.sh):" >&2
    printf '  %s\n' "${bad[@]}" >&2
    exit 1
  fi
  echo "format.sh: ${#files[@]} C++ files formatted as .clang-format says"
else
  "$format" -i "${files[@]}"
fi
