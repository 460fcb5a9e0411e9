#!/usr/bin/env python3
"""Grid versus certified: `python3 tools/grid_vs_certified.py SIPLINE PROBLEM OUTDIR N [N ...]`.

Plans PROBLEM with the classical method on an N-instant grid (`sipline plan --method grid
--grid-points N --out OUTDIR/grid-N`) for each N (the plan certifies its result rigorously, as
every plan does), then prints one Markdown table per grid: every row the certificate finds
violated between the samples, with its violated intervals and how far its worst witness (a
sampled value) lies outside the row's bounds. Exit status 0 when every plan ran (whatever the
certificates say), 2 on bad usage or when a plan did not write its certificate.
"""

import json
import os
import subprocess
import sys
import time


def excess(value, bounds):
    lo, hi = (float(b) for b in bounds)
    return max(lo - value, value - hi)


def summarise(cert):
    rows = {}
    for e in cert.get("entries", []):
        if e.get("status") != "violated" or "witness" not in e:
            continue
        w = e["witness"]
        x = excess(float(w["value"]), e["bounds"])
        r = rows.setdefault(e["constraint"], {"intervals": set(), "worst": None})
        r["intervals"].add(e.get("interval", -1))
        if r["worst"] is None or x > r["worst"][0]:
            r["worst"] = (x, float(w["t"]), float(w["value"]), e["bounds"])
    return rows


def main(argv):
    if len(argv) < 4:
        print(__doc__, file=sys.stderr)
        return 2
    sipline, problem, out = argv[0], argv[1], argv[2]
    try:
        grids = [int(n) for n in argv[3:]]
    except ValueError:
        print("error: N must be integers", file=sys.stderr)
        return 2
    for n in grids:
        d = os.path.join(out, "grid-%d" % n)
        t0 = time.time()
        p = subprocess.run([sipline, "plan", problem, "--method", "grid", "--grid-points", str(n),
                            "--out", d, "--progress", "quiet"], capture_output=True, text=True)
        wall = time.time() - t0
        path = os.path.join(d, "certificate.json")
        if not os.path.isfile(path):
            print("error: the %d-instant plan wrote no certificate (exit %d)\n%s" % (n, p.returncode, p.stderr),
                  file=sys.stderr)
            return 2
        cert = json.load(open(path))
        s = cert.get("summary", {})
        status = next((l.split(":", 1)[1].strip() for l in p.stdout.splitlines() if l.startswith("status:")), "?")
        print("### %d-instant grid: %s, certificate %d proven / %d violated / %d undecided, plan %.1f s wall"
              % (n, status, s.get("proven", 0), s.get("violated", 0), s.get("undecided", 0), wall))
        print()
        rows = summarise(cert)
        if not rows:
            print("No row violated between the samples.\n")
            continue
        print("| row | violated intervals | worst witness: t, value | bounds | past the bound |")
        print("|---|---|---|---|---|")
        for name, r in sorted(rows.items(), key=lambda kv: -kv[1]["worst"][0]):
            x, t, v, b = r["worst"]
            print("| %s | %s | %.4g s, %.6g | [%s, %s] | %.3g |" % (
                name, ", ".join(str(i) for i in sorted(r["intervals"])), t, v, b[0], b[1], x))
        print()
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
