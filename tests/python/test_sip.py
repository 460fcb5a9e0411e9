"""Problem, plan, certify, evaluate and the result files from Python, on the planar 2-link swing
of tests/sip/data (plans in about a second); a contact problem on examples/squat.yaml (about
15 s)."""

import collections
import csv
import json

import numpy as np
import pytest

import sipline
from conftest import EXAMPLES, MODELS, SIP_DATA

SWING = SIP_DATA / "planar_swing.yaml"


@pytest.fixture(scope="module")
def problem():
    return sipline.Problem.load(str(SWING))


@pytest.fixture(scope="module")
def planned(problem):
    reports = []
    result = sipline.plan(problem, on_iteration=reports.append)
    return result, reports


def test_problem(problem):
    assert problem.num_joints == 2 and problem.joint_names == ["joint1", "joint2"]
    assert problem.model.nv == 2 and problem.model.total_mass == pytest.approx(6.5)
    assert [r["name"] for r in problem.rows] == ["torque[joint1]", "torque[joint2]"]
    assert problem.rows[1]["hi"] == 3.78
    x0 = problem.initial_guess()
    assert x0.shape == (problem.num_parameters,)
    assert problem.duration(x0) == 1.5
    assert np.all(problem.lower_bounds() <= x0) and np.all(x0 <= problem.upper_bounds())
    cp = problem.control_points(x0)
    assert cp.shape == (2, problem.num_control_points)
    np.testing.assert_array_equal(problem.decision_vector(cp, 1.5), x0)
    times = problem.interval_times(x0)
    assert times.shape == (problem.num_intervals, 2)
    assert times[0, 0] == 0.0 and times[-1, 1] == pytest.approx(1.5)
    assert 5 in sipline.built_taylor_orders() and 10 in sipline.built_taylor_orders()
    options = problem.plan_options()
    assert (options.method, options.order, options.tighten_by_remainder) == ("taylor", 10, True)
    assert problem.certification == {"order": 10, "max_depth": 6}


def test_plan_reports_progress_and_certifies(planned, problem):
    result, reports = planned
    assert result.status == "converged_certified"
    assert reports and [r["outer"] for r in reports] == list(range(1, len(reports) + 1))
    assert set(reports[0]) >= {"outer", "inner_iterations", "objective", "max_violation",
                               "penalty", "elapsed", "worst"}
    assert reports == result.history
    assert result.x.shape == (problem.num_parameters,)
    assert result.control_points.shape == (2, problem.num_control_points)
    np.testing.assert_allclose(result.control_points[:, -1], [0.3, 0.6])
    cert = result.certificate
    assert cert.all_proven and cert.exit_code == 0 and cert.violated == 0
    assert cert.proven == len(cert.entries) > 0
    assert np.all(cert.margins >= 0.0)
    assert "proven" in cert.summary()


def test_dicts_are_the_files_content(planned, problem, tmp_path):
    result, _ = planned
    sipline.write_solution(str(tmp_path / "solution.json"), result)
    sipline.write_certificate(str(tmp_path / "certificate.json"), problem, result.certificate)
    with open(tmp_path / "solution.json") as f:
        assert json.load(f) == result.to_dict()
    with open(tmp_path / "certificate.json") as f:
        assert json.load(f) == result.certificate.to_dict()
    solution = sipline.read_solution(str(tmp_path / "solution.json"))
    assert solution["problem_hash"] == problem.hash and solution["status"] == result.status
    x = problem.decision_vector(solution["control_points"], solution["duration"])
    np.testing.assert_allclose(x, result.x, rtol=0, atol=1e-15)
    # Re-certified from the file: the same verdict.
    again = sipline.certify(problem, x)
    assert again.all_proven and again.proven == result.certificate.proven
    assert again.to_dict()["entries"] == result.certificate.to_dict()["entries"]


def test_evaluate_encloses_the_sampled_motion(planned, problem, tmp_path):
    result, _ = planned
    x = result.x
    ev = sipline.evaluate(problem, x)
    enc = ev["enclosures"]
    assert enc.shape == (problem.num_intervals, 2, 2) and ev["rows"] == ["torque[joint1]",
                                                                         "torque[joint2]"]
    assert np.all(enc[..., 0] <= enc[..., 1])
    assert np.all(ev["worst_margin"] >= 0.0)
    # The trajectory file's torques, recomputed from its q, q', q'' with rnea, lie inside the
    # rigorous enclosure of their interval (slack for the double samples' own rounding).
    path = tmp_path / "trajectory.csv"
    sipline.write_trajectory(str(path), problem, x, 301)
    with open(path) as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 301
    times = problem.interval_times(x)
    for row in rows:
        t = float(row["t"])
        q = np.array([float(row["q:joint1"]), float(row["q:joint2"])])
        v = np.array([float(row["qd:joint1"]), float(row["qd:joint2"])])
        a = np.array([float(row["qdd:joint1"]), float(row["qdd:joint2"])])
        tau = sipline.rnea(problem.model, q, v, a)
        np.testing.assert_allclose(tau, [float(row["tau:joint1"]), float(row["tau:joint2"])],
                                   rtol=1e-12, atol=1e-12)
        for i in np.nonzero((times[:, 0] <= t) & (t <= times[:, 1]))[0]:
            slack = 1e-9 * (1 + np.abs(tau))
            assert np.all(enc[i, :, 0] - slack <= tau) and np.all(tau <= enc[i, :, 1] + slack), \
                (t, i, tau, enc[i])
    # The grid method's samples lie inside the taylor enclosures too; interval is guaranteed
    # as well, and looser.
    grid = sipline.evaluate(problem, x, method="grid", grid_points=200)
    inter = sipline.evaluate(problem, x, method="interval", interval_depth=3)
    width = lambda e: e[..., 1] - e[..., 0]
    assert np.all(grid["enclosures"][..., 0] >= enc[..., 0] - 1e-9)
    assert np.all(grid["enclosures"][..., 1] <= enc[..., 1] + 1e-9)
    assert np.all(width(inter["enclosures"]) >= width(enc) * (1 - 1e-9))
    none = sipline.evaluate(problem, x, order=5, remainder="none")
    assert none["enclosures"].shape == enc.shape


def test_plan_with_options_and_start(problem):
    options = problem.plan_options()
    options.method = "grid"
    options.grid_points = 40
    options.threads = 1
    options.certify = False
    assert options.jacobian == "auto"
    options.jacobian = "jet"
    with pytest.raises(ValueError, match="jacobian"):
        options.jacobian = "symbolic"
    result = sipline.plan(problem, options, x0=problem.initial_guess())
    assert result.certificate is None
    assert result.to_dict()["options"] == {"method": "grid", "order": 10,
                                           "tighten_by_remainder": True, "grid_points": 40,
                                           "jacobian": "jet", "line_search": "bisection"}
    # The grid plan certified afterwards: the verdict may be anything, but it is complete.
    cert = sipline.certify(problem, result.x, order=5, max_depth=2)
    assert cert.proven + cert.violated + cert.undecided == len(cert.entries) > 0
    assert cert.order == 5


def test_callback_errors_stop_the_plan(problem):
    def stop(report):
        if report["outer"] == 2:
            raise RuntimeError("stopped by the callback at outer iteration 2")

    with pytest.raises(RuntimeError, match="stopped by the callback at outer iteration 2"):
        sipline.plan(problem, on_iteration=stop)
    with pytest.raises(TypeError, match="on_iteration must be callable"):
        sipline.plan(problem, on_iteration=42)


def test_paths_and_concurrent_plans(problem, tmp_path):
    """os.PathLike paths are accepted; plans in two Python threads at once (the GIL is released
    while planning) give the same motions as one after the other."""
    import concurrent.futures

    reach = sipline.Problem.load(SIP_DATA / "planar_reach.yaml")
    assert reach.num_parameters > 0 and sipline.Model.from_urdf(
        SIP_DATA.parents[2] / "models" / "planar_2link.urdf").nv == 2
    options = problem.plan_options()
    options.threads = 1
    serial = [sipline.plan(p, options).x for p in (problem, reach)]
    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
        futures = [pool.submit(sipline.plan, p, options) for p in (problem, reach)]
        concurrent_x = [f.result().x for f in futures]
    for a, b in zip(serial, concurrent_x):
        np.testing.assert_array_equal(a, b)
    result = sipline.plan(reach, options)
    sipline.write_solution(tmp_path / "solution.json", result)
    sipline.write_certificate(tmp_path / "certificate.json", reach, result.certificate)
    sipline.write_trajectory(tmp_path / "trajectory.csv", reach, result.x, 11)
    assert sipline.read_solution(tmp_path / "solution.json")["status"] == result.status
    assert (tmp_path / "trajectory.csv").read_text().count("\n") == 12
    with pytest.raises(ValueError, match="write_certificate: the certificate belongs to problem"):
        sipline.write_certificate(tmp_path / "c.json", problem, result.certificate)


def test_sample_is_the_trajectory_file(planned, problem, tmp_path):
    result, _ = planned
    s = sipline.sample(problem, result.x, 41)
    assert s["t"].shape == (41,) and s["q"].shape == (41, 2) and s["wrench"].shape == (41, 6)
    sipline.write_trajectory(tmp_path / "trajectory.csv", problem, result.x, 41)
    with open(tmp_path / "trajectory.csv") as f:
        rows = list(csv.DictReader(f))
    for i, row in enumerate(rows):
        assert s["t"][i] == pytest.approx(float(row["t"]), abs=1e-15)
        for j, name in enumerate(problem.joint_names):
            assert s["q"][i, j] == pytest.approx(float(row[f"q:{name}"]), abs=1e-12)
            assert s["tau"][i, j] == pytest.approx(float(row[f"tau:{name}"]), abs=1e-10)
        assert s["wrench"][i, 2] == pytest.approx(float(row["Fz"]), abs=1e-10)
    # Every sampled torque within its limits: the certified plan holds between samples too.
    limits = np.array([r["hi"] for r in problem.rows])
    assert np.all(np.abs(s["tau"]) <= limits)
    with pytest.raises(ValueError, match="samples must be an integer >= 2"):
        sipline.sample(problem, result.x, 1)


def test_signals_interrupt_a_plan(problem, planned):
    """A signal handler's exception (Ctrl-C's KeyboardInterrupt, here from SIGALRM) stops a plan
    at its next progress report: the plan does not run to its end."""
    import signal

    class Interrupted(Exception):
        pass

    def handler(signum, frame):
        raise Interrupted("alarm")

    reports = []

    def first_report_arms_the_alarm(report):
        # Armed from inside the plan (a timer started before it could fire before plan() is
        # entered on a loaded machine): 1 ms, while the plan runs with the GIL released.
        reports.append(report)
        if len(reports) == 1:
            signal.setitimer(signal.ITIMER_REAL, 0.001)

    previous = signal.signal(signal.SIGALRM, handler)
    try:
        with pytest.raises(Interrupted):
            sipline.plan(problem, on_iteration=first_report_arms_the_alarm)
        assert len(reports) < len(planned[0].history)
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


def test_uncertain_payload(planned, tmp_path):
    """A payload of 0.05-0.3 kg at the tip (key uncertain): the box certificate of the planned
    swing records the box and its 2 corners; at={...} certifies one payload; a value outside the
    range is a ValueError naming it."""
    result, _ = planned
    text = SWING.read_text().replace("../../../models/", str(SIP_DATA.parent.parent.parent / "models") + "/")
    path = tmp_path / "swing_payload.yaml"
    path.write_text(text + "\nuncertain:\n  payload:\n    - {frame: tip, mass: [0.05, 0.3]}\n")
    problem = sipline.Problem.load(str(path))
    assert problem.uncertain_parameters == [
        {"name": "payload[tip].mass", "range": (0.05, 0.3), "nominal": pytest.approx(0.175)}]
    assert problem.num_corners == 2
    assert problem.plan_options().corners
    box = sipline.certify(problem, result.x).to_dict()
    assert box["uncertain"]["corners"] == 2
    assert box["uncertain"]["parameters"][0]["range"] == [0.05, 0.3]
    torques = [e for e in box["entries"] if e["kind"] == "torque"]
    assert torques and all(e["corner"].startswith("payload[tip].mass=") for e in torques)
    point = sipline.certify(problem, result.x, at={"payload[tip].mass": 0.05}).to_dict()
    assert point["uncertain"]["corners"] == 1
    assert point["uncertain"]["parameters"][0]["range"] == [0.05, 0.05]
    # The box's enclosures contain the point's.
    for b, p in zip(box["entries"], point["entries"]):
        assert b["enclosure"][0] <= p["enclosure"][0] and p["enclosure"][1] <= b["enclosure"][1]
    with pytest.raises(ValueError, match=r"payload\[tip\]\.mass = 0.5 is outside its range"):
        sipline.certify(problem, result.x, at={"payload[tip].mass": 0.5})
    with pytest.raises(ValueError, match="unknown parameter 'nope'"):
        sipline.certify(problem, result.x, at={"nope": 1.0})


def test_one_sided_friction(tmp_path):
    """Over an uncertain payload box the root's friction cone is certified at the box's corners:
    Certificate.one_sided counts those entries, each a friction entry whose dict has
    one_sided "lower" (as certificate.json); a point mass (no range) marks none."""
    def certificate(mass):
        path = tmp_path / "pay.yaml"
        path.write_text(
            f"robot: {{urdf: {MODELS / 'planar_2link.urdf'}, root: base}}\n"
            "spline: {order: 5, control_points: 8}\n"
            "duration: {min: 0.5, max: 2.0, initial: 1.0}\n"
            "boundary: {start_posture: {joint1: -1.2}, end_posture: {joint1: -0.9}}\n"
            "constraints:\n"
            "  torque_limits: {limits: {joint1: 40, joint2: 20}}\n"
            "  contact: {frame: base, friction: 0.7, zmp_x: [-1, 1], zmp_y: [-1, 1]}\n"
            f"uncertain:\n  payload: [{{frame: tip, mass: {mass}}}]\n")
        return sipline.plan(sipline.Problem.load(str(path))).certificate

    box = certificate("[0.1, 3.0]")
    marked = [e for e in box.entries if e.get("one_sided") == "lower"]
    assert box.one_sided == len(marked) > 0
    assert all(e["kind"] == "friction" for e in marked)
    assert not any("one_sided" in e for e in box.entries if e["kind"] != "friction")
    assert box.to_dict()["entries"] == box.entries
    point = certificate("[0.5, 0.5]")
    assert point.one_sided == 0
    assert not any("one_sided" in e for e in point.entries)


def test_collision_problem():
    """A problem with collision rows from Python: the clearance rows are listed, the plan is
    certified with every clearance entry proven, and a motion swung through the crate is
    violated with the witness's gap, depth and penetration, as certificate.json has them."""
    problem = sipline.Problem.load(str(SIP_DATA / "planar_collide.yaml"))
    assert any(r["type"] == "clearance" for r in problem.rows)
    result = sipline.plan(problem)
    assert result.status == "converged_certified"
    entries = result.certificate.to_dict()["entries"]
    clearance = [e for e in entries if e["kind"] == "clearance"]
    assert clearance and all(e["status"] == "proven" for e in clearance)
    x0 = problem.initial_guess()
    cp = problem.control_points(x0)
    cp[0, 3:cp.shape[1] - 3] += 0.8  # the interior columns of joint 1: through the crate
    through = sipline.certify(problem, problem.decision_vector(cp, problem.duration(x0)))
    bad = [e for e in through.entries if e["kind"] == "clearance" and e["status"] == "violated"]
    assert bad and through.exit_code == 1
    w = bad[0]["witness"]
    assert w["value"] < 0 and w["penetration"] == max(0.0, -w["gap"])
    assert any(e["witness"]["penetration"] > 0 for e in bad)


def test_contact_problem(tmp_path):
    """examples/squat.yaml (both feet down, the left sole an extra planar contact all along) from
    Python: it plans and certifies with every contact row proven; the result exposes the left
    sole's wrench control points and its wrench at any instant, as the solution and trajectory
    files have them; at rest the feet's normal forces add up to the weight."""
    problem = sipline.Problem.load(str(EXAMPLES / "squat.yaml"))
    assert problem.contacts == [{
        "name": "l_sole", "frame": "l_sole", "type": "planar", "window": (0.0, 1.0),
        "intervals": (0, problem.num_intervals - 1),
        "components": ["Fx", "Fy", "Fz", "Mx", "My", "Mz"]}]
    result = sipline.plan(problem)
    assert result.status == "converged_certified"
    entries = result.certificate.to_dict()["entries"]
    kinds = collections.Counter(e["kind"] for e in entries)
    # The left sole's rows on every interval (3 position, 9 rotation, friction, normal force,
    # 4 CoP edges), the root's (friction, normal force, ZMP) too, every one proven.
    n = problem.num_intervals
    assert kinds["contact_position"] == 3 * n and kinds["contact_rotation"] == 9 * n
    assert kinds["contact_friction"] == n and kinds["contact_normal_force"] == n
    assert kinds["contact_cop"] == 4 * n and kinds["friction"] == n and kinds["normal_force"] == n
    assert all(e["status"] == "proven" for e in entries)
    contact = [e for e in entries if e["kind"].startswith("contact_")]
    assert all("[l_sole]" in e["constraint"] for e in contact)

    # Control points: the solution file's rows, in N and N m.
    cp = result.contact_control_points
    assert list(cp) == ["l_sole"] and cp["l_sole"].shape == (6, problem.num_control_points)
    assert problem.contact_control_points(result.x)["l_sole"] == pytest.approx(cp["l_sole"])
    sipline.write_solution(tmp_path / "solution.json", result)
    stored = json.loads((tmp_path / "solution.json").read_text())
    for k, c in enumerate(["Fx", "Fy", "Fz", "Mx", "My", "Mz"]):
        row = stored["contact_control_points"][stored["contact_rows"].index("l_sole." + c)]
        assert cp["l_sole"][k] == pytest.approx(row, abs=1e-9)
    # The wrench at instants: the trajectory file's w: columns; the left sole carries more than
    # its 50 N minimum everywhere (the certified normal-force row says so between samples too).
    s = sipline.sample(problem, result.x, 41)
    w = result.contact_wrenches(s["t"])["l_sole"]
    assert w.shape == (41, 6) and np.array_equal(w, s["contacts"]["l_sole"])
    sipline.write_trajectory(tmp_path / "trajectory.csv", problem, result.x, 41)
    with open(tmp_path / "trajectory.csv") as f:
        rows = list(csv.DictReader(f))
    for i, row in enumerate(rows):
        for k, c in enumerate(["Fx", "Fy", "Fz", "Mx", "My", "Mz"]):
            assert w[i, k] == pytest.approx(float(row["w:l_sole." + c]), abs=1e-9)
        assert s["wrench"][i, 2] == pytest.approx(float(row["Fz"]), abs=1e-9)
        for j, name in enumerate(problem.joint_names):
            assert s["tau"][i, j] == pytest.approx(float(row[f"tau:{name}"]), abs=1e-9)
    assert w[:, 2].min() > 50.0 and s["wrench"][:, 2].min() > 50.0
    # At rest (t = 0 and T, both soles flat): the two normal forces carry the weight, the
    # tangential forces cancel.
    weight = problem.model.total_mass * np.linalg.norm(problem.model.gravity)
    for i in (0, -1):
        assert s["wrench"][i, 2] + w[i, 2] == pytest.approx(weight, rel=1e-9)
        assert abs(s["wrench"][i, 0] + w[i, 0]) < 1e-9 * weight
    with pytest.raises(ValueError, match=r"outside \[0, T\]"):
        result.contact_wrenches([result.duration * 1.5])
    # A problem without extra contacts: none listed, no wrench.
    swing = sipline.Problem.load(str(SWING))
    assert swing.contacts == [] and swing.contact_control_points(swing.initial_guess()) == {}
