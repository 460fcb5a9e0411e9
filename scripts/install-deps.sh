#!/usr/bin/env bash
# Installs the Debian packages sipline needs, only those that are missing (apt-get, as root).
set -euo pipefail
packages=(
  build-essential cmake git pkg-config
  libeigen3-dev libboost-dev            # taylor: Eigen, Boost.Interval
  liburdfdom-dev                        # dynamics: URDF parsing
  libceres-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev   # sip: solver, problem files, CLI
  libssl-dev                            # sip: SHA-256 (libcrypto) of the problem hash and motion digest
  libgtest-dev libbenchmark-dev libmpfr-dev                      # tests and benchmarks (MPFR: also taylor's rigorous elementary functions)
  clang-format                          # scripts/format.sh --check, the first step of scripts/test.sh
  python3-matplotlib                    # plots
  libmujoco-dev                         # simulate: `sipline simulate` replays a plan in MuJoCo (optional layer)
  nodejs chromium                       # viewer: bundle the page (npm ci + esbuild), test it headless
  pybind11-dev python3-pybind11 python3-numpy python3-pytest python3-mpmath python3-scipy python3-distributed  # Python module, its tests (scipy: motion files), sweeps
  python3-yaml python3-mypy             # Python: Problem.to_dict and the edits; the .pyi stubs (stubgen) and their mypy test
  python3-venv python3-pip python3-setuptools python3-wheel   # Python: pip install of pyproject.toml (its test, offline)
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# npm: Debian's package, unless the installed nodejs brings its own (NodeSource's does).
command -v npm >/dev/null 2>&1 || missing+=(npm)
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "sipline: installing missing Debian packages: ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then
  SUDO=sudo
else
  SUDO=
fi
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
