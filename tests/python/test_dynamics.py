"""Model, rnea, kinematics and CoM from Python against independent formulas: the closed-form
planar 2-link equations of motion, momentum balance of the ground wrench, finite differences."""

import numpy as np
import pytest

import sipline
from conftest import MODELS, SIP_DATA

G = 9.81
L1, LC1, M1, I1 = 0.6, 0.3, 2.0, 0.06
L2, LC2, M2, I2 = 0.5, 0.25, 1.5, 0.03125
M_BASE = 3.0


@pytest.fixture(scope="module")
def arm():
    return sipline.Model.from_urdf(str(MODELS / "planar_2link.urdf"))


def closed_form_tau(q, v, a):
    c2, s2 = np.cos(q[1]), np.sin(q[1])
    m11 = I1 + I2 + M1 * LC1**2 + M2 * (L1**2 + LC2**2 + 2 * L1 * LC2 * c2)
    m12 = I2 + M2 * (LC2**2 + L1 * LC2 * c2)
    m22 = I2 + M2 * LC2**2
    h = M2 * L1 * LC2 * s2
    g1 = (M1 * LC1 + M2 * L1) * G * np.cos(q[0]) + M2 * LC2 * G * np.cos(q[0] + q[1])
    g2 = M2 * LC2 * G * np.cos(q[0] + q[1])
    return np.array([m11 * a[0] + m12 * a[1] - h * (2 * v[0] * v[1] + v[1]**2) + g1,
                     m12 * a[0] + m22 * a[1] + h * v[0]**2 + g2])


def test_model_with_a_free_base():
    """free_base=True: six unactuated coordinates first, the base placed by them in the world;
    remembered by a pickle and by a free-base problem's model."""
    import pickle

    path = str(MODELS / "hrp2_like.urdf")
    fixed = sipline.Model.from_urdf(path, "BODY")
    free = sipline.Model.from_urdf(path, "BODY", free_base=True)
    assert not fixed.free_base and free.free_base
    assert free.nv == fixed.nv + 6
    assert free.joint_names[:6] == ["base_x", "base_y", "base_z", "base_yaw", "base_pitch",
                                    "base_roll"]
    assert free.joint_names[6:] == fixed.joint_names
    # At rest with the base 1 m up, nothing holds the robot but its base: the base's vertical
    # generalized force carries the whole weight, the yaw none.
    q = np.zeros(free.nv)
    q[2] = 1.0
    tau = sipline.rnea(free, q, np.zeros(free.nv), np.zeros(free.nv))
    assert tau[2] == pytest.approx(free.total_mass * G, rel=1e-3)
    assert abs(tau[3]) < 1e-9
    again = pickle.loads(pickle.dumps(free))
    assert again.free_base and again.joint_names == free.joint_names
    np.testing.assert_array_equal(
        sipline.rnea(again, q, np.zeros(free.nv), np.zeros(free.nv)), tau)
    with pytest.raises(TypeError):
        sipline.Model.from_urdf(path, "BODY", True)  # keyword only
    squat = sipline.Problem.load(str(SIP_DATA / "free_base_squat.yaml")).model
    assert squat.free_base and squat.joint_names[:6] == free.joint_names[:6]
    assert pickle.loads(pickle.dumps(squat)).free_base


def tip_position(q):
    return np.array([L1 * np.cos(q[0]) + L2 * np.cos(q[0] + q[1]), 0.0,
                     L1 * np.sin(q[0]) + L2 * np.sin(q[0] + q[1])])


def test_model_from_urdf(arm):
    assert arm.nv == 2 and arm.joint_names == ["joint1", "joint2"]
    assert arm.root_link == "base" and arm.name == "planar_2link"
    assert arm.total_mass == pytest.approx(M_BASE + M1 + M2)
    np.testing.assert_allclose(arm.effort_limits, [100.0, 50.0])
    np.testing.assert_allclose(arm.upper_position_limits, [3.14159, 3.14159])
    assert arm.joint_index("joint2") == 1 and arm.has_frame("tip") and "tip" in arm.frame_names
    assert arm.joints[0]["type"] == "revolute" and arm.joints[0]["effort"] == 100.0
    assert [b["mass"] for b in arm.bodies] == pytest.approx([M_BASE, M1, M2])
    np.testing.assert_allclose(arm.gravity, [0, 0, -G])


def test_rnea_matches_closed_form(arm):
    rng = np.random.default_rng(3)
    for _ in range(20):
        q, v, a = rng.uniform(-2, 2, (3, 2))
        np.testing.assert_allclose(sipline.rnea(arm, q, v, a), closed_form_tau(q, v, a),
                                   rtol=1e-12, atol=1e-12)


def test_rnea_batched_and_ground_wrench(arm):
    rng = np.random.default_rng(4)
    q, v, a = rng.uniform(-2, 2, (3, 7, 2))
    tau, wrench = sipline.rnea(arm, q, v, a, return_wrench=True)
    assert tau.shape == (7, 2) and wrench.shape == (7, 6)
    for i in range(7):
        np.testing.assert_allclose(tau[i], closed_form_tau(q[i], v[i], a[i]), rtol=1e-12,
                                   atol=1e-12)
    # An empty batch gives empty results of the right width.
    empty_tau, empty_wrench = sipline.rnea(arm, np.zeros((0, 2)), v[0], a[0], return_wrench=True)
    assert empty_tau.shape == (0, 2) and empty_wrench.shape == (0, 6)
    # A single v broadcasts over a batch of q.
    np.testing.assert_array_equal(sipline.rnea(arm, q, v[0], a[0])[3],
                                  sipline.rnea(arm, q[3], v[0], a[0]))
    # At rest the ground carries the whole weight: F = -m g, and the moment balances gravity.
    _, w = sipline.rnea(arm, q[0], np.zeros(2), np.zeros(2), return_wrench=True)
    np.testing.assert_allclose(w[:3], [0.0, 0.0, arm.total_mass * G], rtol=1e-12)
    com = sipline.center_of_mass(arm, q[0])
    np.testing.assert_allclose(w[3:], np.cross(com, [0.0, 0.0, arm.total_mass * G]),
                               rtol=1e-10, atol=1e-12)


def test_rnea_derivative_against_finite_differences(arm):
    q0, v0, a0, j0 = np.array([0.3, -0.4]), np.array([0.7, 0.2]), np.array([-1.0, 0.5]), \
        np.array([2.0, -3.0])

    def tau_at(t):
        q = q0 + v0 * t + a0 * t**2 / 2 + j0 * t**3 / 6
        v = v0 + a0 * t + j0 * t**2 / 2
        a = a0 + j0 * t
        return sipline.rnea(arm, q, v, a)

    tau, tau_dot = sipline.rnea_derivative(arm, q0, v0, a0, j0)
    h = 1e-5
    np.testing.assert_allclose(tau, tau_at(0.0), rtol=1e-12)
    np.testing.assert_allclose(tau_dot, (tau_at(h) - tau_at(-h)) / (2 * h), rtol=1e-6, atol=1e-6)


def test_frame_kinematics_and_com(arm):
    rng = np.random.default_rng(5)
    qs = rng.uniform(-2, 2, (5, 2))
    R, p = sipline.frame_placement(arm, qs, "tip")
    assert R.shape == (5, 3, 3) and p.shape == (5, 3)
    for i, q in enumerate(qs):
        np.testing.assert_allclose(p[i], tip_position(q), atol=1e-14)
        np.testing.assert_allclose(R[i] @ R[i].T, np.eye(3), atol=1e-14)
        R1, p1 = sipline.frame_placement(arm, q, arm.frame_index("tip"))
        np.testing.assert_array_equal(p1, p[i])
    q, v, h = qs[0], np.array([0.4, -1.1]), 1e-6
    vel = sipline.frame_velocity(arm, q, v, "tip")
    np.testing.assert_allclose(vel[3:], (tip_position(q + h * v) - tip_position(q - h * v)) / (2 * h),
                               rtol=1e-7, atol=1e-8)
    np.testing.assert_allclose(vel[:3], [0.0, -(v[0] + v[1]), 0.0], atol=1e-14)
    acc = sipline.frame_acceleration(arm, q, v, np.zeros(2), "tip")
    # uniform joint rates: centripetal acceleration of the tip, from the second difference
    dd = (tip_position(q + h * v) - 2 * tip_position(q) + tip_position(q - h * v)) / h**2
    np.testing.assert_allclose(acc[3:], dd, rtol=1e-3, atol=1e-3)
    c = sipline.center_of_mass(arm, q)
    expected = (M_BASE * np.array([0, 0, -0.05])
                + M1 * LC1 * np.array([np.cos(q[0]), 0, np.sin(q[0])])
                + M2 * (L1 * np.array([np.cos(q[0]), 0, np.sin(q[0])])
                        + LC2 * np.array([np.cos(q[0] + q[1]), 0, np.sin(q[0] + q[1])])))
    np.testing.assert_allclose(c, expected / arm.total_mass, atol=1e-14)
    c2, cv = sipline.center_of_mass(arm, q, v)
    np.testing.assert_array_equal(c2, c)
    assert cv.shape == (3,)


def test_humanoid_rerooted_at_sole():
    robot = sipline.Model.from_urdf(str(MODELS / "hrp2_like.urdf"), "r_sole")
    assert robot.nv == 30 and robot.root_link == "r_sole"
    assert robot.joint_names[:6] == [f"RLEG_JOINT{i}" for i in range(5, -1, -1)]
    assert robot.joints[0]["reversed"]
    q = np.zeros(robot.nv)
    tau, w = sipline.rnea(robot, q, q, q, return_wrench=True)
    assert tau.shape == (30,)
    np.testing.assert_allclose(w[:3], [0.0, 0.0, robot.total_mass * G], rtol=1e-12, atol=1e-9)
    # Gravity can be set: without it a robot at rest needs no torque.
    robot.gravity = [0.0, 0.0, 0.0]
    np.testing.assert_allclose(sipline.rnea(robot, q, q, q), np.zeros(30), atol=1e-12)
