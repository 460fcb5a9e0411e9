#!/usr/bin/env python3
"""tools/reproduce.py's table builders on a real plan's files (the tools_plan fixture).

Usage: reproduce_test.py TOOLS_DIR PLAN_DIR. Checks that the Markdown rows agree with the JSON
files they summarise, and that a tampered certificate's violations are counted and named.
"""
import json
import shutil
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, sys.argv[1])
import reproduce  # noqa: E402

plan = Path(sys.argv[2])
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)


cert = json.loads((plan / "certificate.json").read_text())
s = reproduce.certificate_summary(plan)
check(s is not None, "certificate_summary found no certificate")
for key in ("proven", "violated", "undecided"):
    check(s[key] == cert["summary"][key], f"certificate_summary {key}: {s[key]} != {cert['summary'][key]}")
check(s["proven"] + s["violated"] + s["undecided"] == len(cert["entries"]), "counts do not add up to the entries")

sol = json.loads((plan / "solution.json").read_text())
row = reproduce.plan_row(None, "short", plan, 0, 1.5, 20.0)
check(row.startswith("| short | " + sol["status"] + " |"), f"plan_row status: {row}")
check(f"{sol['solver']['outer_iterations']} / {sol['solver']['inner_iterations']}" in row, f"plan_row iterations: {row}")

# torque_range: the sampled range of one joint's torque column of trajectory.csv (the hip
# torques of the Table II rows), and nothing for a directory without one.
import csv  # noqa: E402
with open(plan / "trajectory.csv") as f:
    samples = list(csv.DictReader(f))
joints = [k[len("tau:"):] for k in samples[0] if k.startswith("tau:")]
check(len(joints) > 0, "trajectory.csv has no torque column")
for joint in joints:
    values = [float(r["tau:" + joint]) for r in samples]
    got = reproduce.torque_range(plan, joint)
    check(got == (min(values), max(values)), f"torque_range({joint}): {got}")
with tempfile.TemporaryDirectory() as d:
    check(reproduce.torque_range(d, joints[0]) is None, "torque_range without trajectory.csv")

stats = reproduce.figure_stats(plan / "models.json")
models = json.loads((plan / "models.json").read_text())
table = [r for r in stats if r.startswith("| ") and r[2].isdigit()]
check(len(table) == len(models["models"]), f"figure_stats: {len(table)} rows for {len(models['models'])} model sets")
check(any(r.startswith(f"| 10 | rigorous | 0 of ") for r in table), "order-10 rigorous enclosures should miss nothing")

# A tampered certificate: one entry made violated is counted, named, and its relative violation
# computed from the bounds.
with tempfile.TemporaryDirectory() as d:
    shutil.copy(plan / "certificate.json", Path(d) / "certificate.json")
    c = json.loads((Path(d) / "certificate.json").read_text())
    e = next(x for x in c["entries"] if abs(x["bounds"][1]) < 1e299 and x["bounds"][1] > 0)
    e["status"] = "violated"
    e["margin"] = -0.25 * e["bounds"][1]
    c["summary"]["violated"] += 1
    c["summary"]["proven"] -= 1
    (Path(d) / "certificate.json").write_text(json.dumps(c))
    t = reproduce.certificate_summary(d)
    check(t["violated"] == s["violated"] + 1, "tampered: violated count")
    check(e["constraint"] in t["violated_rows"], "tampered: row not named")
    check(abs(t["worst"][0] - 0.25) < 1e-12 or t["worst"][0] > 0.25, f"tampered: relative violation {t['worst'][0]}")

if failures:
    print("FAIL:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("reproduce.py table builders: ok")
