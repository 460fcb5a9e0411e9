"""Robots beyond the examples from Python: frames added to a model (Model.add_frame, the same
frames as robot.frames of a problem file), mimic joints (tree joints, their own torques), the
model summary. Checked against the same frames written into the URDF as fixed links, and the
mimic torques against the robot with its <mimic> tags removed and the coupling substituted."""

import re

import numpy as np
import pytest

import sipline
from conftest import ROOT, SIP_DATA

DYN_DATA = ROOT / "tests" / "dynamics" / "data"
BIPED = DYN_DATA / "ankle_biped.urdf"
GRIPPER = DYN_DATA / "gripper_mimic.urdf"
FRAMES = [("r_sole", "r_ankle", [0.03, 0.0, -0.08], [0.0, 0.0, 0.0]),
          ("l_sole", "l_ankle", [0.04, 0.01, -0.08], [0.1, -0.2, 0.3]),
          ("l_toe", "l_sole", [0.1, -0.02, 0.01], [-0.4, 0.25, 1.2])]


def with_urdf_frames(root):
    xml = BIPED.read_text()
    extra = "".join(
        f'<link name="{n}_ref"/><joint name="{n}_fixed" type="fixed">'
        f'<parent link="{p + "_ref" if p == "l_sole" else p}"/><child link="{n}_ref"/>'
        f'<origin xyz="{" ".join(map(repr, xyz))}" rpy="{" ".join(map(repr, rpy))}"/></joint>'
        for n, p, xyz, rpy in FRAMES)
    return sipline.Model.from_urdf(xml.replace("</robot>", extra + "</robot>"), root)


def rpy_matrix(r, p, y):
    rx = np.array([[1, 0, 0], [0, np.cos(r), -np.sin(r)], [0, np.sin(r), np.cos(r)]])
    ry = np.array([[np.cos(p), 0, np.sin(p)], [0, 1, 0], [-np.sin(p), 0, np.cos(p)]])
    rz = np.array([[np.cos(y), -np.sin(y), 0], [np.sin(y), np.cos(y), 0], [0, 0, 1]])
    return rz @ ry @ rx


def test_add_frame_matches_the_frame_written_into_the_urdf():
    for root in ["", "r_ankle", "l_ankle"]:
        robot = sipline.Model.from_urdf(str(BIPED), root)
        n = robot.num_frames
        for i, (name, parent, xyz, rpy) in enumerate(FRAMES):
            assert robot.add_frame(name, parent, xyz=xyz, rpy=rpy) == n + i
        ref = with_urdf_frames(root)
        qs = np.random.default_rng(3).uniform(-0.5, 0.5, (4, robot.nv))
        v = np.linspace(-1.0, 1.0, robot.nv)
        for name, parent, xyz, rpy in FRAMES:
            R, p = sipline.frame_placement(robot, qs, name)
            Rr, pr = sipline.frame_placement(ref, qs, name + "_ref")
            np.testing.assert_allclose(R, Rr, atol=1e-14)
            np.testing.assert_allclose(p, pr, atol=1e-14)
            # The parent's pose composed with the declared one (numpy, rpy written out).
            Rp, pp = sipline.frame_placement(robot, qs, parent)
            np.testing.assert_allclose(R, Rp @ rpy_matrix(*rpy), atol=1e-14)
            np.testing.assert_allclose(p, np.einsum("kij,j->ki", Rp, xyz) + pp, atol=1e-14)
            np.testing.assert_allclose(sipline.frame_velocity(robot, qs[0], v, name),
                                       sipline.frame_velocity(ref, qs[0], v, name + "_ref"),
                                       atol=1e-13)
    # A rotation matrix instead of rpy: the same frame.
    robot = sipline.Model.from_urdf(str(BIPED), "r_ankle")
    robot.add_frame("a", "l_ankle", xyz=[0.1, 0, 0], rpy=[0.1, -0.2, 0.3])
    robot.add_frame("b", "l_ankle", xyz=(0.1, 0, 0), rotation=rpy_matrix(0.1, -0.2, 0.3))
    q = np.full(robot.nv, 0.2)
    Ra, pa = sipline.frame_placement(robot, q, "a")
    Rb, pb = sipline.frame_placement(robot, q, "b")
    np.testing.assert_allclose(Ra, Rb, atol=1e-15)
    np.testing.assert_array_equal(pa, pb)
    s = robot.summary()
    assert [f["name"] for f in s["added_frames"]] == ["a", "b"]
    assert s["added_frames"][0]["parent"] == "l_ankle" and s["added_frames"][0]["body"] == "l_ankle"
    assert "added frames:" in s["text"]


def test_add_frame_bad_arguments_raise_the_cpp_messages():
    robot = sipline.Model.from_urdf(str(BIPED), "r_ankle")
    n = robot.num_frames
    with pytest.raises(ValueError, match=r"frame 'r_shin' .*taken by a link"):
        robot.add_frame("r_shin", "r_ankle")
    with pytest.raises(ValueError, match="unknown parent 'foot'"):
        robot.add_frame("s", "foot")
    with pytest.raises(ValueError, match="name is empty"):
        robot.add_frame("", "r_ankle")
    with pytest.raises(ValueError, match="non-finite"):
        robot.add_frame("s", "r_ankle", xyz=[0, np.nan, 0])
    with pytest.raises(ValueError, match="non-finite"):
        robot.add_frame("s", "r_ankle", rpy=[np.inf, 0, 0])
    with pytest.raises(ValueError, match="rotation has a non-finite entry"):
        robot.add_frame("s", "r_ankle", rotation=np.full((3, 3), np.nan))
    with pytest.raises(ValueError, match="not orthonormal"):
        robot.add_frame("s", "r_ankle", rotation=1.01 * np.eye(3))
    with pytest.raises(ValueError, match="reflection"):
        robot.add_frame("s", "r_ankle", rotation=np.diag([1.0, 1.0, -1.0]))
    with pytest.raises(ValueError, match="rpy or rotation, not both"):
        robot.add_frame("s", "r_ankle", rpy=[0, 0, 0], rotation=np.eye(3))
    with pytest.raises(ValueError, match="xyz must be a sequence of 3 numbers"):
        robot.add_frame("s", "r_ankle", xyz=[0, 0])
    with pytest.raises(ValueError, match="rotation must be a 3x3 array"):
        robot.add_frame("s", "r_ankle", rotation=np.eye(2))
    with pytest.raises(ValueError, match="xyz must be"):
        robot.add_frame("s", "r_ankle", xyz="abc")
    with pytest.raises(TypeError):
        robot.add_frame(3, "r_ankle")
    assert robot.num_frames == n  # nothing added by a failed call


def test_problem_frames_and_its_model_copy():
    problem = sipline.Problem.load(str(SIP_DATA / "ankle_biped_step.yaml"))
    model = problem.model
    assert model.has_frame("l_toe") and model.frame_index("l_toe") == model.num_frames - 1
    # The model is a copy: a frame added to it is not the problem's.
    model.add_frame("extra", "pelvis")
    assert not problem.model.has_frame("extra")
    text = (SIP_DATA / "ankle_biped_step.yaml").read_text()
    bad = text.replace("parent: l_sole", "parent: l_foot")
    with pytest.raises(ValueError, match=r"p\.yaml:10:.*robot\.frames\[2\]\.parent.*unknown parent "
                                         r"'l_foot'"):
        sipline.Problem.from_yaml(bad, "p.yaml", str(SIP_DATA))


def expanded_gripper(root=""):
    xml = re.sub(r"<mimic[^>]*/>", "", GRIPPER.read_text())
    return sipline.Model.from_urdf(xml, root)


def test_tree_joints_and_their_own_torques():
    robot = sipline.Model.from_urdf(str(GRIPPER))
    assert robot.nv == 3 and robot.num_tree_joints == 6 and robot.has_mimic_joints
    tree = {j["name"]: j for j in robot.tree_joints}
    assert tree["right_slide"]["mimic"] and tree["right_slide"]["driven_by"] == "left_slide"
    assert tree["right_slide"]["multiplier"] == -1.0
    assert tree["tip_joint"]["mimicked"] == "distal_joint"
    assert tree["tip_joint"]["driven_by"] == "proximal_joint"
    assert tree["tip_joint"]["offset"] == pytest.approx(0.15, abs=1e-15)
    assert robot.tree_joint_index("tip_joint") == robot.tree_joint_names.index("tip_joint")
    with pytest.raises(ValueError, match="is a mimic of 'left_slide'"):
        robot.joint_index("right_slide")
    full = expanded_gripper()
    rng = np.random.default_rng(8)
    q, v, a = (rng.uniform(-0.5, 0.5, (3, 3)) for _ in range(3))
    own = sipline.tree_torques(robot, q, v, a)
    assert own.shape == (3, 6)
    for k in range(3):
        def spread(x, offsets):
            out = np.zeros(full.nv)
            for j in robot.tree_joints:
                out[full.joint_index(j["name"])] = (
                    j["multiplier"] * x[j["coordinate"]] + (j["offset"] if offsets else 0.0))
            return out
        ref = sipline.rnea(full, spread(q[k], True), spread(v[k], False), spread(a[k], False))
        for t, name in enumerate(robot.tree_joint_names):
            assert own[k, t] == pytest.approx(ref[full.joint_index(name)], abs=1e-12)
    # Without mimic joints: rnea's torques.
    np.testing.assert_array_equal(sipline.tree_torques(full, np.zeros(6), np.zeros(6), np.ones(6)),
                                  sipline.rnea(full, np.zeros(6), np.zeros(6), np.ones(6)))
    with pytest.raises(ValueError, match="tree_torques: q"):
        sipline.tree_torques(robot, np.zeros(6), np.zeros(3), np.zeros(3))
    s = robot.summary()
    assert s["nq"] == 3 and len(s["joints"]) == 6
    row = next(j for j in s["joints"] if j["name"] == "distal_joint")
    assert row["driven_by"] == "proximal_joint" and row["multiplier"] == 0.5
    assert "mimics proximal_joint" in s["text"]


def test_mimic_rows_of_a_problem(tmp_path):
    import csv
    problem = sipline.Problem.load(str(SIP_DATA / "gripper_close.yaml"))
    rows = {r["name"]: r for r in problem.rows}
    assert rows["torque[right_slide]"]["type"] == "mimic_torque"
    assert rows["torque[right_slide]"]["hi"] == 0.36
    assert rows["torque[distal_joint]"]["type"] == "mimic_torque"
    x = problem.initial_guess()
    ev = sipline.evaluate(problem, x)
    r = ev["rows"].index("torque[right_slide]")
    assert ev["worst_margin"][r] < 0  # the initial guess pushes the pad too hard
    cert = sipline.certify(problem, x).to_dict()
    kinds = {(e["constraint"], e["kind"]) for e in cert["entries"]}
    assert ("torque[right_slide]", "mimic_torque") in kinds
    assert ("position[right_slide]", "position_limit") in kinds
    assert ("velocity[right_slide]", "velocity_limit") in kinds
    # trajectory.csv reports each mimic joint's own torque: tree_torques of its q, qd, qdd.
    path = tmp_path / "trajectory.csv"
    sipline.write_trajectory(str(path), problem, x, 21)
    with open(path) as f:
        samples = list(csv.DictReader(f))
    model = problem.model
    names = model.joint_names
    for s in samples:
        q, v, a = (np.array([float(s[f"{p}:{n}"]) for n in names]) for p in ("q", "qd", "qdd"))
        own = sipline.tree_torques(model, q, v, a)
        for m in ("right_slide", "distal_joint", "tip_joint"):
            assert float(s[f"tau:{m}"]) == pytest.approx(own[model.tree_joint_index(m)],
                                                         rel=1e-12, abs=1e-12)
