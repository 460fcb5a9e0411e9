#!/usr/bin/env python3
"""Certified and grid plans side by side in MuJoCo: `python3 tools/simulate_table.py SIPLINE DIR...`.

Runs `sipline simulate DIR --progress quiet` on each plan folder (extra arguments after `--` go to
every run, e.g. `-- --contact-timeconst 0.02`) and prints one Markdown table: the plan's
certificate summary, whether the robot stood, the joint tracking error, the largest sole slip
and tilt, the torque beyond the limits and the share of time each sole's simulated normal force
lay inside its certified enclosure. Everything comes from the folders' certificate.json and the
runs' metrics.json. Exit status 0 when every run ran (whatever the verdicts), 2 otherwise.
"""

import json
import os
import subprocess
import sys
import time


def certificate_summary(d):
    try:
        with open(os.path.join(d, "certificate.json")) as f:
            s = json.load(f).get("summary", {})
        return "%d / %d / %d" % (s.get("proven", 0), s.get("violated", 0), s.get("undecided", 0))
    except (OSError, ValueError):
        return "–"


def mm(x):
    return "%.2f" % (1e3 * x)


def main(argv):
    if len(argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    extra = []
    if "--" in argv:
        i = argv.index("--")
        argv, extra = argv[:i], argv[i + 1:]
    sipline, dirs = argv[0], argv[1:]
    print("| plan | certificate (proven / violated / undecided) | in MuJoCo | joint tracking max / RMS [rad] "
          "| sole slip max [mm] (contact) | sole tilt max [rad] | torque beyond limit [N m] "
          "| normal force inside its enclosure | simulate wall [s] |")
    print("|---|---|---|---|---|---|---|---|---|")
    for d in dirs:
        t0 = time.time()
        p = subprocess.run([sipline, "simulate", d, "--progress", "quiet"] + extra, capture_output=True,
                           text=True)
        wall = time.time() - t0
        path = os.path.join(d, "sim", "metrics.json")
        if p.returncode not in (0, 1) or not os.path.isfile(path):
            print("error: sipline simulate %s: exit %d\n%s" % (d, p.returncode, p.stderr), file=sys.stderr)
            return 2
        with open(path) as f:
            m = json.load(f)
        stood = "FELL at %.2f s" % m["fell_at"] if m["fell"] else "stands"
        slip = max(m["contacts"], key=lambda c: c["max_slip"]) if m["contacts"] else None
        inside = ", ".join("%s %.0f %%" % (c["name"], 100 * c["normal_force_inside_enclosure"])
                           for c in m["contacts"] if c["normal_force_inside_enclosure"] is not None)
        print("| %s | %s | %s | %.2g / %.2g | %s | %.3f | %s | %s | %.2f |" % (
            os.path.basename(os.path.normpath(d)), certificate_summary(d), stood, m["tracking"]["max"],
            m["tracking"]["rms"], "%s (%s)" % (mm(slip["max_slip"]), slip["name"]) if slip else "–",
            m["max_tilt"], "%.1f" % m["torque_beyond_limit"]["max"] if m["torque_beyond_limit"]["max"] > 0 else "0",
            inside or "–", wall))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
