#!/usr/bin/env python3
"""The sweep's benchmark (issue 34's target: a 20-problem kick sweep on a 2-worker LocalCluster in
at most 1.2 x (serial time / 2)): examples/python/sweep.py --family kick20, --serial and on a
2-worker LocalCluster, each --repeat times; prints the wall times, their medians, the ratio
parallel / (serial / 2), the machine's load, and whether both gave the same motions (the
solutions' motion digests). Not run by ctest (timings vary with the machine's load).

Usage: PYTHONPATH=build/python python3 bench/python/sweep_bench.py [--repeat N] [--out DIR]
"""

import argparse
import json
import os
import pathlib
import re
import statistics
import subprocess
import sys
import tempfile

SWEEP = pathlib.Path(__file__).resolve().parents[2] / "examples" / "python" / "sweep.py"


def run(mode, out):
    args = ["--serial"] if mode == "serial" else ["--workers", "2", "--no-progress",
                                                   "--dashboard", "none"]
    r = subprocess.run([sys.executable, str(SWEEP), "--family", "kick20", "--out", str(out),
                        *args], capture_output=True, text=True, check=True)
    wall = float(re.search(r"planned in ([0-9.]+) s wall", r.stdout).group(1))
    rows = json.loads((out / "summary.json").read_text())
    return wall, [row["x_digest"] for row in rows]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--out", type=pathlib.Path, default=None)
    args = parser.parse_args()
    out = args.out or pathlib.Path(tempfile.mkdtemp(prefix="sipline-sweep-bench-"))
    walls = {"serial": [], "2 workers": []}
    digests = {}
    for i in range(args.repeat):
        for mode in walls:
            wall, d = run(mode, out / f"{mode.replace(' ', '_')}_{i}")
            walls[mode].append(wall)
            digests.setdefault(mode, d)
            print(f"run {i + 1} {mode}: {wall:.1f} s (load {os.getloadavg()[0]:.1f})", flush=True)
    serial, parallel = (statistics.median(walls[m]) for m in walls)
    print(f"median serial {serial:.1f} s, 2 workers {parallel:.1f} s: {parallel / (serial / 2):.2f}"
          f" x (serial / 2) (target <= 1.2); same motions: "
          f"{digests['serial'] == digests['2 workers']}")


if __name__ == "__main__":
    main()
