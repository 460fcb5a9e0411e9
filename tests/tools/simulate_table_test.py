#!/usr/bin/env python3
"""tools/simulate_table.py's held-sole variants of the examples: each copy is a problem sipline
loads (`sipline inspect`), with every extra contact's tolerances replaced and nothing else.

Usage: simulate_table_test.py TOOLS_DIR SIPLINE WORK_DIR.
"""
import os
import subprocess
import sys

import yaml

sys.path.insert(0, sys.argv[1])
import simulate_table  # noqa: E402

sipline, work = sys.argv[2], sys.argv[3]
root = os.path.dirname(os.path.abspath(sys.argv[1]))
os.makedirs(work, exist_ok=True)
failures = []
for example in ("squat", "step"):
    path = os.path.join(work, "held-%s.yaml" % example)
    simulate_table.held_variant(root, example, 0.0005, 0.002, path)
    with open(os.path.join(root, "examples", example + ".yaml")) as f:
        original = yaml.safe_load(f)
    with open(path) as f:
        held = yaml.safe_load(f)
    if not held.get("contacts") or len(held["contacts"]) != len(original["contacts"]):
        failures.append("%s: contacts lost" % example)
    for c, o in zip(held.get("contacts", []), original["contacts"]):
        if c.get("position_tolerance") != 0.0005 or c.get("orientation_tolerance") != 0.002:
            failures.append("%s: tolerances not replaced: %s" % (example, c))
        c.pop("position_tolerance"), c.pop("orientation_tolerance")
        o.pop("position_tolerance", None), o.pop("orientation_tolerance", None)
        if c != o:
            failures.append("%s: a contact changed beyond its tolerances: %s" % (example, c))
    if not os.path.isabs(held["robot"]["urdf"]) or not os.path.isfile(held["robot"]["urdf"]):
        failures.append("%s: the URDF is not an absolute path to a file: %s" % (example, held["robot"]["urdf"]))
    held.pop("contacts"), original.pop("contacts"), held.pop("robot"), original.pop("robot")
    if held != original:
        failures.append("%s: the copy differs beyond its contacts and URDF path" % example)
    p = subprocess.run([sipline, "inspect", path], capture_output=True, text=True)
    if p.returncode != 0:
        failures.append("%s: sipline inspect exit %d: %s" % (example, p.returncode, p.stderr))
if failures:
    print("\n".join(failures))
    sys.exit(1)
print("simulate_table.py held variants: ok")
