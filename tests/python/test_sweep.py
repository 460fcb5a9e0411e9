"""examples/python/sweep.py on Dask: the planar family on a two-worker LocalCluster, one task on
a scheduler given by address, the kick family's problems loaded (dry run), a broken problem named
in the table. Each run is a subprocess, as a user runs the script."""

import json
import os
import pathlib
import subprocess
import sys

import pytest

import sipline
from conftest import ROOT, SIP_DATA

SWEEP = ROOT / "examples" / "python" / "sweep.py"


def run(*args, timeout=240):
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(p for p in [str(pathlib.Path(sipline.__file__).parents[1]),
                                                    env.get("PYTHONPATH", "")] if p)
    return subprocess.run([sys.executable, str(SWEEP), *args], capture_output=True, text=True,
                          timeout=timeout, env=env)


def recertify(folder):
    problem = sipline.Problem.load(str(folder / "problem.yaml"))
    solution = sipline.read_solution(str(folder / "solution.json"))
    assert solution["problem_hash"] == problem.hash
    x = problem.decision_vector(solution["control_points"], solution["duration"])
    return problem, sipline.certify(problem, x)


def test_planar_family_on_a_local_cluster(tmp_path):
    out = tmp_path / "sweep"
    r = run("--family", "planar", "--workers", "2", "--out", str(out))
    assert r.returncode == 0, r.stdout + r.stderr
    rows = json.loads((out / "summary.json").read_text())
    names = ["planar_swing_elbow3.78", "planar_swing_elbow4.5", "planar_swing_elbow6",
             "planar_reach"]
    assert [row["task"] for row in rows] == names
    for row in rows:
        assert row["status"] == "converged_certified", row
        assert row["violated"] == 0 and row["undecided"] == 0 and row["proven"] > 0
        assert row["task"] in r.stdout  # the summary table
        folder = out / row["task"]
        problem, cert = recertify(folder)
        assert cert.all_proven and cert.proven == row["proven"]
        on_file = json.loads((folder / "certificate.json").read_text())
        assert on_file["summary"]["proven"] == row["proven"]
        assert on_file["problem_hash"] == problem.hash
    # The variants differ where they should: the elbow's torque limit.
    limits = [sipline.Problem.load(str(out / n / "problem.yaml")).rows[1]["hi"] for n in names[:3]]
    assert limits == [3.78, 4.5, 6.0]
    assert len({row["worker"] for row in rows}) >= 1
    assert "proven" in r.stdout and "planar_reach" in r.stdout

    # --resume keeps what is done: no cluster is started when nothing is left.
    again = run("--family", "planar", "--resume", "--out", str(out))
    assert again.returncode == 0, again.stdout + again.stderr
    assert "4 tasks resumed" in again.stdout and "tasks on" not in again.stdout
    resumed = json.loads((out / "summary.json").read_text())
    assert [row["worker"] for row in resumed] == ["resumed"] * 4
    assert [row["proven"] for row in resumed] == [row["proven"] for row in rows]


def test_any_scheduler_by_address(tmp_path):
    distributed = pytest.importorskip("distributed")
    # A worker thread in this process, reached over TCP on the loopback like a remote scheduler.
    with distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=False,
                                  protocol="tcp://", host="127.0.0.1",
                                  dashboard_address=None) as cluster:
        out = tmp_path / "sweep"
        r = run("--family", "planar", "--only", "planar_reach", "--scheduler",
                cluster.scheduler_address, "--out", str(out))
        assert r.returncode == 0, r.stdout + r.stderr
    assert cluster.scheduler_address in r.stdout
    (row,) = json.loads((out / "summary.json").read_text())
    # The task ran in this process: the worker of the cluster started above.
    assert row["worker"].endswith(f":{os.getpid()}") and row["status"] == "converged_certified"
    assert (out / "planar_reach" / "certificate.json").exists()


def test_kick_family_problems_load_and_errors_are_named(tmp_path):
    out = tmp_path / "kick"
    r = run("--family", "kick", "--dry-run", "--workers", "1", "--out", str(out))
    assert r.returncode == 0, r.stdout + r.stderr
    rows = json.loads((out / "summary.json").read_text())
    assert [row["task"] for row in rows] == [f"kick_v{v / 10:.1f}" for v in range(3, 9)] + \
        ["arm7_reach", "humanoid_lift", "planar_reach"]
    assert all(row["status"] == "loaded" for row in rows)
    assert [row["joints"] for row in rows][:6] == [30] * 6 and rows[6]["joints"] == 7
    for v in ("0.3", "0.8"):
        assert f"velocity: [{v}, free, free]" in (out / f"kick_v{v}" / "problem.yaml").read_text()

    broken = tmp_path / "broken.yaml"
    broken.write_text((SIP_DATA / "planar_swing.yaml").read_text()
                      .replace("../../../models", str(ROOT / "models"))
                      .replace("{order: 5", "{ordr: 5"))
    r = run("--problems", str(broken), str(SIP_DATA / "planar_reach.yaml"), "--dry-run",
            "--workers", "1", "--out", str(tmp_path / "mixed"))
    assert r.returncode == 1, r.stdout + r.stderr
    assert "error: ValueError" in r.stdout and "key 'spline.ordr': unknown key" in r.stdout
    rows = json.loads((tmp_path / "mixed" / "summary.json").read_text())
    assert rows[1] == {**rows[1], "task": "planar_reach", "status": "loaded"}
