"""examples/python/sweep.py on Dask: the planar family on a two-worker LocalCluster, then resumed;
the same tasks through --scheduler on `dask scheduler` / `dask worker` processes on localhost
(bit for bit the same motions), and on a scheduler in this process; an unreachable scheduler is
a message, not a hang; the kick family's problems loaded (dry run), a broken problem named in the
table. Each run is a subprocess, as a user runs the script."""

import json
import os
import pathlib
import socket
import subprocess
import sys
import time

import pytest

import sipline
from conftest import ROOT, SIP_DATA

SWEEP = ROOT / "examples" / "python" / "sweep.py"
PLANAR = ["planar_swing_elbow3.78", "planar_swing_elbow4.5", "planar_swing_elbow6",
          "planar_reach"]


def environment():
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(p for p in [str(pathlib.Path(sipline.__file__).parents[1]),
                                                    env.get("PYTHONPATH", "")] if p)
    return env


def run(*args, timeout=240):
    return subprocess.run([sys.executable, str(SWEEP), *args], capture_output=True, text=True,
                          timeout=timeout, env=environment())


def recertify(folder):
    solution = sipline.read_solution(str(folder / "solution.json"))
    problem = sipline.Problem.load(solution["problem_file"])
    assert solution["problem_hash"] == problem.hash
    x = problem.decision_vector(solution["control_points"], solution["duration"])
    return problem, sipline.certify(problem, x)


@pytest.fixture(scope="module")
def local_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("local") / "sweep"
    r = run("--family", "planar", "--workers", "2", "--out", str(out))
    assert r.returncode == 0, r.stdout + r.stderr
    return out, r


def test_planar_family_on_a_local_cluster(local_run):
    out, r = local_run
    rows = json.loads((out / "summary.json").read_text())
    assert [row["task"] for row in rows] == PLANAR
    assert "Completed" in r.stdout  # Dask's progress bar
    assert "dashboard" in r.stdout.splitlines()[0]  # where it is, or why there is none
    for row in rows:
        assert row["status"] == "converged_certified", row
        assert row["violated"] == 0 and row["undecided"] == 0 and row["proven"] > 0
        assert row["task"] in r.stdout  # the summary table
        folder = out / row["task"]
        # The command line's folder: what `sipline plot` / `view` / `certify` read.
        for name in ("solution.json", "certificate.json", "trajectory.csv", "models.json"):
            assert (folder / name).exists(), (folder, name)
        problem, cert = recertify(folder)
        assert cert.all_proven and cert.proven == row["proven"]
        on_file = json.loads((folder / "certificate.json").read_text())
        assert on_file["summary"]["proven"] == row["proven"]
        assert on_file["problem_hash"] == problem.hash
    # The variants differ where they should: the elbow's torque limit (edited problems carry
    # their text as problem.yaml).
    limits = [sipline.Problem.load(str(out / n / "problem.yaml")).rows[1]["hi"] for n in PLANAR[:3]]
    assert limits == [3.78, 4.5, 6.0]
    assert not (out / "planar_reach" / "problem.yaml").exists()  # its own file is named
    assert sipline.cli("certify", out / PLANAR[1] / "solution.json", check=False,
                       capture_output=True).returncode == 0


def test_resume_keeps_what_is_done(local_run, tmp_path):
    out, _ = local_run
    rows = json.loads((out / "summary.json").read_text())
    again = run("--family", "planar", "--resume", "--out", str(out))
    assert again.returncode == 0, again.stdout + again.stderr
    assert "4 tasks resumed" in again.stdout and "tasks on" not in again.stdout
    resumed = json.loads((out / "summary.json").read_text())
    assert [row["worker"] for row in resumed] == ["resumed"] * 4
    assert [row["proven"] for row in resumed] == [row["proven"] for row in rows]
    assert [row["x_digest"] for row in resumed] == [row["x_digest"] for row in rows]


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_dask_scheduler_and_worker_processes_give_the_same_motions(local_run, tmp_path):
    """`dask scheduler` and one `dask worker` on localhost, the sweep through --scheduler: every
    motion is the LocalCluster's, bit for bit (the motion digests of the solutions)."""
    local, _ = local_run
    port = free_port()
    address = f"tcp://127.0.0.1:{port}"
    env = environment()
    logs = tmp_path / "logs"
    logs.mkdir()
    procs = []
    try:
        procs.append(subprocess.Popen(
            [sys.executable, "-m", "dask", "scheduler", "--host", "127.0.0.1", "--port", str(port),
             "--no-dashboard"], env=env,
            stdout=open(logs / "scheduler.log", "w"), stderr=subprocess.STDOUT))
        procs.append(subprocess.Popen(
            [sys.executable, "-m", "dask", "worker", address, "--nthreads", "1", "--nworkers", "1",
             "--no-dashboard"], env=env, cwd=tmp_path,
            stdout=open(logs / "worker.log", "w"), stderr=subprocess.STDOUT))
        out = tmp_path / "sweep"
        r = run("--family", "planar", "--scheduler", address, "--connect-timeout", "60",
                "--no-progress", "--out", str(out))
        assert r.returncode == 0, r.stdout + r.stderr + (logs / "worker.log").read_text()
    finally:
        for p in reversed(procs):
            p.terminate()
        for p in procs:
            p.wait(timeout=30)
    assert address in r.stdout
    rows = json.loads((out / "summary.json").read_text())
    reference = json.loads((local / "summary.json").read_text())
    assert [row["task"] for row in rows] == PLANAR
    assert [row["x_digest"] for row in rows] == [row["x_digest"] for row in reference]
    for name in PLANAR:
        a = json.loads((out / name / "solution.json").read_text())
        b = json.loads((local / name / "solution.json").read_text())
        assert a["control_points"] == b["control_points"] and a["duration"] == b["duration"]
        assert (json.loads((out / name / "certificate.json").read_text())["entries"] ==
                json.loads((local / name / "certificate.json").read_text())["entries"])
    assert len({row["worker"] for row in rows}) == 1 and rows[0]["worker"] != "resumed"


def test_a_scheduler_in_this_process(tmp_path):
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


def test_an_unreachable_scheduler_is_a_message(tmp_path):
    address = f"tcp://127.0.0.1:{free_port()}"  # nobody listens there
    start = time.monotonic()
    r = run("--family", "planar", "--scheduler", address, "--connect-timeout", "2",
            "--out", str(tmp_path / "sweep"), timeout=120)
    assert r.returncode == 2, r.stdout + r.stderr
    assert f"no Dask scheduler answers at {address} within 2 s" in r.stderr
    assert time.monotonic() - start < 100  # returned, not hung (the bound is the test's timeout)


def test_a_listener_that_never_answers_is_a_message(tmp_path):
    # Something listens (the kernel completes the TCP handshake) but never speaks Dask's
    # protocol, as at a wrong port: the handshake times out, the run ends with the message.
    with socket.socket() as silent:
        silent.bind(("127.0.0.1", 0))
        silent.listen(16)
        address = f"tcp://127.0.0.1:{silent.getsockname()[1]}"
        r = run("--family", "planar", "--scheduler", address, "--connect-timeout", "2",
                "--out", str(tmp_path / "sweep"), timeout=120)
    assert r.returncode == 2, r.stdout + r.stderr
    assert f"no Dask scheduler answers at {address} within 2 s" in r.stderr, r.stderr


def test_serial_runs_without_dask(tmp_path):
    r = run("--family", "planar", "--only", "planar_reach", "--serial", "--out",
            str(tmp_path / "serial"))
    assert r.returncode == 0, r.stdout + r.stderr
    (row,) = json.loads((tmp_path / "serial" / "summary.json").read_text())
    assert row["worker"].endswith(":" + row["worker"].split(":")[-1]) and "tasks on" not in r.stdout
    assert row["status"] == "converged_certified"


def test_kick_family_problems_load_and_errors_are_named(tmp_path):
    out = tmp_path / "kick"
    r = run("--family", "kick", "--dry-run", "--workers", "1", "--dashboard", "none", "--out",
            str(out))
    assert r.returncode == 0, r.stdout + r.stderr
    rows = json.loads((out / "summary.json").read_text())
    assert [row["task"] for row in rows] == [f"kick_v{v / 10:g}" for v in range(3, 9)] + \
        ["arm7_reach", "humanoid_lift", "planar_reach"]
    assert all(row["status"] == "loaded" for row in rows)
    assert [row["joints"] for row in rows][:6] == [30] * 6 and rows[6]["joints"] == 7
    for v in (0.3, 0.8):
        d = sipline.Problem.load(str(out / f"kick_v{v:g}" / "problem.yaml")).to_dict()
        assert d["constraints"]["at_instants"][0]["velocity"] == [v, "free", "free"]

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
