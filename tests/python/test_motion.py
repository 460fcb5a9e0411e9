"""Motions planned elsewhere from Python (docs/motion-files.md): scipy's splines exported as the
JSON piecewise polynomial and certified, numpy knots certified with certify_motion, the files it
writes read back by the CLI's readers, and bad input as ValueError naming the place."""

import csv
import json
import pathlib
import subprocess

import numpy as np
import pytest
from scipy.interpolate import CubicHermiteSpline, CubicSpline

import sipline
from conftest import EXAMPLES, SIP_DATA

SWING = SIP_DATA / "planar_swing.yaml"
NAMES = ["joint1", "joint2"]


@pytest.fixture(scope="module")
def problem():
    return sipline.Problem.load(str(SWING))


def knots(count=15, duration=2.0):
    """A smooth swing from the start posture (-1.2, 0): q, q', q'' exact at non-uniform times."""
    s = np.linspace(0.0, 1.0, count)
    t = duration * (s + 0.04 * np.sin(2 * np.pi * s))
    t[-1] = duration
    w = np.pi / duration
    amp, base = np.array([0.75, 0.3]), np.array([-1.2, 0.0])
    q = base + np.outer(1 - np.cos(w * t), amp)
    v = np.outer(w * np.sin(w * t), amp)
    a = np.outer(w * w * np.cos(w * t), amp)
    return t, q, v, a


def ppoly_json(spline, continuity):
    """scipy's PPoly layout: c[k, i, j] multiplies (t - x_i)^(degree - k) for joint j."""
    return {"format": "sipline-ppoly/1", "breakpoints": spline.x.tolist(),
            "coefficient_order": "descending", "continuity": continuity,
            "joints": {n: spline.c[:, :, j].T.tolist() for j, n in enumerate(NAMES)}}


def test_scipy_cubic_hermite_spline_certifies(problem, tmp_path):
    t, q, v, _ = knots()
    spline = CubicHermiteSpline(t, q, v)
    path = tmp_path / "motion.json"
    path.write_text(json.dumps(ppoly_json(spline, 1)))
    c = sipline.certify_motion_file(problem, path, threads=2)
    assert c.all_proven, c.summary()
    assert c.exit_code == 0
    err = c.representation_error
    assert 0 <= err["q"] < 1e-9 and 0 <= err["qdd"] < 1e-6
    # A C^1 motion: q'' jumps at every interior breakpoint, as scipy's own second derivative says.
    jumps = c.acceleration_jumps
    assert [j["t"] for j in jumps] == pytest.approx(t[1:-1].tolist())
    d2 = spline.derivative(2)
    for j, ti in zip(jumps, t[1:-1]):
        scipy_jump = np.max(np.abs(d2(ti + 1e-12) - d2(ti - 1e-12)))
        assert j["max"] == pytest.approx(scipy_jump, rel=1e-6, abs=1e-9)
    # The certified B-spline follows scipy's spline: sampled through the motion's own problem.
    motion = c.problem
    bs = motion.spline(c.x)
    for ti in np.linspace(0, 2.0, 57):
        assert np.max(np.abs(bs.evaluate_at_time(ti, 2.0) - spline(ti))) < 1e-12
    # The same motion as numpy knots gives the same B-spline.
    c2 = sipline.certify_motion(problem, t, q, v, interpolation="cubic-hermite")
    assert np.max(np.abs(c2.x - c.x)) < 1e-12


def test_scipy_cubic_spline_natural(problem, tmp_path):
    t, q, _, _ = knots(11)
    spline = CubicSpline(t, q, bc_type="natural")
    path = tmp_path / "natural.json"
    path.write_text(json.dumps(ppoly_json(spline, 2)))
    c = sipline.certify_motion_file(problem, path)
    assert c.acceleration_jumps == []  # C^2
    # scipy's natural spline and sipline's natural-cubic interpolation of the same knots agree.
    c2 = sipline.certify_motion(problem, t, q, interpolation="natural-cubic")
    assert np.max(np.abs(c2.x - c.x)) < 1e-9
    assert c.exit_code == c2.exit_code


def test_the_files_read_back_through_the_cli(problem, tmp_path, root):
    t, q, v, a = knots()
    c = sipline.certify_motion(problem, t, q, v, a, interpolation="quintic")
    assert c.all_proven, c.summary()
    c.write_solution(tmp_path / "solution.json")
    c.write_certificate(tmp_path / "certificate.json")
    d = c.to_dict()
    assert d["motion"]["interpolation"] == "quintic" and d["motion"]["continuity"] == 2
    sol = json.loads((tmp_path / "solution.json").read_text())
    assert sol["status"] == "motion" and sol["spline"]["order"] == 6
    exe = root / "build" / "sip" / "sipline"
    if not exe.exists():
        import os
        exe = os.path.join(os.environ["SIPLINE_BINARY_DIR"], "sip", "sipline")
    r = subprocess.run([str(exe), "certify", "--check", str(tmp_path / "certificate.json"),
                        str(tmp_path / "solution.json")], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "verified: every constraint proven" in r.stdout


def test_a_violating_motion_has_witnesses(problem):
    t = np.array([0.0, 0.3, 0.6])
    q = np.array([[-1.2, 0.0], [0.3, 0.6], [-1.2, 0.0]])
    c = sipline.certify_motion(problem, t, q, np.zeros((3, 2)))
    assert c.exit_code == 1
    bad = [e for e in c.entries if e["status"] == "violated"]
    assert bad and all("witness" in e for e in bad)


def test_bad_input_names_the_place(problem):
    t, q, v, _ = knots(5)
    with pytest.raises(ValueError, match="certify_motion: q must have shape"):
        sipline.certify_motion(problem, t, q[:, :1], v)
    with pytest.raises(ValueError, match="unknown interpolation 'cubic'"):
        sipline.certify_motion(problem, t, q, v, interpolation="cubic")
    with pytest.raises(ValueError, match="needs velocities"):
        sipline.certify_motion(problem, t, q)
    with pytest.raises(ValueError, match="strictly increasing"):
        sipline.certify_motion(problem, t[::-1].copy(), q, v)
    with pytest.raises(ValueError, match="joint 'joint1' starts at"):
        sipline.certify_motion(problem, t, q + 0.1, v)
    with pytest.raises(ValueError, match="not a joint of the robot"):
        sipline.certify_motion(problem, t, q, v, joints=["joint1", "elbow"])


def sipline_cli(root):
    exe = root / "build" / "sip" / "sipline"
    if not exe.exists():
        import os
        exe = pathlib.Path(os.environ["SIPLINE_BINARY_DIR"]) / "sip" / "sipline"
    return str(exe)


def test_a_contact_motion_with_its_wrenches(root, tmp_path):
    """examples/squat.yaml (double support: the left sole an extra contact all along): a plan's
    trajectory.csv read back as knots — t, q:, qd: and the left sole's w: columns — certified
    from Python with its wrenches gives the CLI's verdict on the same file, entry by entry."""
    squat = sipline.Problem.load(str(EXAMPLES / "squat.yaml"))
    options = squat.plan_options()
    options.threads = 2
    result = sipline.plan(squat, options)
    assert result.status == "converged_certified"
    csv_path = tmp_path / "trajectory.csv"
    sipline.write_trajectory(csv_path, squat, result.x, 41)
    with open(csv_path) as f:
        rows = list(csv.DictReader(f))
    names = squat.joint_names
    wrenches = [f"{c['name']}.{k}" for c in squat.contacts for k in c["components"]]
    assert wrenches == [f"l_sole.{k}" for k in ("Fx", "Fy", "Fz", "Mx", "My", "Mz")]
    t = np.array([float(r["t"]) for r in rows])
    q = np.array([[float(r[f"q:{n}"]) for n in names] for r in rows])
    v = np.array([[float(r[f"qd:{n}"]) for n in names] for r in rows])
    w = np.array([[float(r[f"w:{n}"]) for n in wrenches] for r in rows])
    assert w.shape == (41, 6) and w[:, 2].min() > 50.0  # the left sole carries its load

    c = sipline.certify_motion(squat, t, q, v, w=w, threads=2)
    # The columns named (in another order, with the file's w: prefix): the same certificate.
    order = [5, 2, 0, 1, 4, 3]
    c2 = sipline.certify_motion(squat, t, q, v, w=w[:, order], threads=2,
                                wrenches=["w:" + wrenches[i] for i in order])
    assert np.array_equal(c2.x, c.x)
    d = c.to_dict()
    assert d["motion"]["wrench_representation_error"]["max"] < 1e-9
    kinds = {e["kind"] for e in c.entries}
    assert {"contact_friction", "contact_normal_force", "contact_cop"} <= kinds

    out = tmp_path / "cli"
    r = subprocess.run([sipline_cli(root), "certify", str(EXAMPLES / "squat.yaml"), "--motion",
                        str(csv_path), "--interpolation", "cubic-hermite", "--threads", "2",
                        "--out", str(out)], capture_output=True, text=True)
    assert r.returncode == c.exit_code, r.stdout + r.stderr
    cli = json.loads((out / "certificate.json").read_text())
    assert [(e["constraint"], e["interval"], e["status"]) for e in cli["entries"]] == \
        [(e["constraint"], e["interval"], e["status"]) for e in c.entries]
    assert (c.proven, c.violated, c.undecided) == \
        tuple(cli["summary"][k] for k in ("proven", "violated", "undecided"))

    # Bad wrenches, placed as the CLI reader places them.
    with pytest.raises(ValueError, match=r"squat\.yaml:\d+:\d+: key 'contacts\[0\]\.frame'\): "
                                         r"their wrench columns are missing: w:l_sole\.Fx, "):
        sipline.certify_motion(squat, t, q, v)
    with pytest.raises(ValueError, match=r"certify_motion: w must have shape"):
        sipline.certify_motion(squat, t, q, v, w=w[:, :5])
    with pytest.raises(ValueError, match=r"column 'w:l_sole\.Fw' is not a wrench of the problem"):
        sipline.certify_motion(squat, t, q, v, w=np.hstack([w, w[:, :1]]),
                               wrenches=wrenches + ["l_sole.Fw"])
    with pytest.raises(ValueError, match=r"wrenches\[5\] 'l_sole\.Fx': repeated"):
        sipline.certify_motion(squat, t, q, v, w=w, wrenches=wrenches[:5] + ["l_sole.Fx"])
    bad = w.copy()
    bad[7, 2] = np.nan
    with pytest.raises(ValueError, match=r"w\[7, 2\] is nan"):
        sipline.certify_motion(squat, t, q, v, w=bad)
    with pytest.raises(ValueError, match="no extra contacts"):
        sipline.certify_motion(sipline.Problem.load(str(SWING)), *knots(5)[:3],
                               w=np.zeros((5, 6)))
