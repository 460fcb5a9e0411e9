#!/usr/bin/env python3
"""bench/zoo/zoo.py generate (label tools): a fixed seed writes at least 50 problems in at least
6 families, the same files twice (seeded), each with the default solver settings (no `solver:`
section) and a URDF path relative to its folder; `sipline inspect` loads every one (exit 0).

    zoo_inspect_test.py ZOO_PY SIPLINE WORK
"""
import filecmp
import json
import shutil
import subprocess
import sys
from pathlib import Path

import yaml


def main() -> int:
    zoo, sipline, work = sys.argv[1], sys.argv[2], Path(sys.argv[3])
    out = [work / "zoo_a", work / "zoo_b"]
    for d in out:
        shutil.rmtree(d, ignore_errors=True)
        subprocess.run([sys.executable, zoo, "generate", "--seed", "7", "--out", str(d)], check=True)
    manifest = json.loads((out[0] / "manifest.json").read_text())
    problems = manifest["problems"]
    families = {p["family"] for p in problems}
    assert len(problems) >= 50 and len(families) >= 6, (len(problems), families)
    files = sorted(p["file"] for p in problems)
    match, mismatch, errors = filecmp.cmpfiles(out[0], out[1], files + ["manifest.json"], shallow=False)
    assert not mismatch and not errors, ("not reproducible from the seed", mismatch, errors)
    failed = []
    for p in problems:
        path = out[0] / p["file"]
        spec = yaml.safe_load(path.read_text())
        assert "solver" not in spec, (p["file"], "a solver section: the zoo uses the defaults")
        urdf = Path(spec["robot"]["urdf"])
        assert not urdf.is_absolute() and (out[0] / urdf).is_file(), (p["file"], urdf)
        r = subprocess.run([sipline, "inspect", str(path)], capture_output=True, text=True)
        if r.returncode != 0 or "coordinates" not in r.stdout:
            failed.append(f"{p['file']}: exit {r.returncode}: {r.stderr.strip()[-300:]}")
    assert not failed, "\n".join(failed)
    print(f"{len(problems)} problems in {len(families)} families: every one loads")
    return 0


if __name__ == "__main__":
    sys.exit(main())
