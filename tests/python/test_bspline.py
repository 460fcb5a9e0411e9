"""BSpline and span_models from Python, and rnea on Taylor models and intervals: enclosures
checked against exact rational de Boor values (fractions) and the closed-form planar 2-link
torques in 200-bit arithmetic (mpmath)."""

import fractions

import mpmath
import numpy as np
import pytest

import sipline
from sipline import Interval, TaylorModel
from conftest import MODELS

mpmath.mp.prec = 200
F = fractions.Fraction


def exact_bspline(order, knots, cp, u):
    """S(u) by the Cox-de Boor recursion in exact rational arithmetic."""
    knots = [F(k) for k in knots]
    u = F(u)
    m = len(cp[0])

    def basis(i, k):
        if k == 1:
            last = knots[i] < knots[i + 1] and knots[i + 1] == knots[-1] and u == knots[-1]
            return F(1) if (knots[i] <= u < knots[i + 1]) or last else F(0)
        left = F(0) if knots[i + k - 1] == knots[i] else \
            (u - knots[i]) / (knots[i + k - 1] - knots[i]) * basis(i, k - 1)
        right = F(0) if knots[i + k] == knots[i + 1] else \
            (knots[i + k] - u) / (knots[i + k] - knots[i + 1]) * basis(i + 1, k - 1)
        return left + right

    return [sum(basis(i, order) * F(row[i]) for i in range(m)) for row in cp]


@pytest.fixture(scope="module")
def spline():
    rng = np.random.default_rng(11)
    return sipline.BSpline(5, rng.uniform(-1.0, 1.0, (3, 9)))


def test_bspline_evaluates_as_exact_de_boor(spline):
    assert (spline.order, spline.num_joints, spline.num_control_points, spline.num_spans) == \
        (5, 3, 9, 5)
    np.testing.assert_array_equal(spline.knots, sipline.BSpline.uniform_knots(5, 9))
    us = np.linspace(0.0, 1.0, 23)
    values = spline.evaluate(us)
    assert values.shape == (23, 3)
    for u, row in zip(us, values):
        exact = exact_bspline(5, spline.knots, spline.control_points, u)
        np.testing.assert_allclose(row, [float(e) for e in exact], rtol=0, atol=1e-14)
    # time scaling and the derivative spline
    T, h = 2.0, 1e-6
    d = spline.evaluate_at_time(0.7, T, 1)
    np.testing.assert_allclose(d, (spline.evaluate(0.35 + h / T) - spline.evaluate(0.35 - h / T))
                               / (2 * h), rtol=1e-6, atol=1e-8)
    np.testing.assert_allclose(spline.derivative().evaluate(0.35) / T, d, rtol=1e-12)
    assert spline.derivative().order == 4
    with pytest.raises(ValueError, match="u must lie in"):
        spline.evaluate(1.5)
    with pytest.raises(ValueError):
        sipline.BSpline(5, np.zeros((2, 3)))  # fewer control points than the order


@pytest.mark.parametrize("order", [5, 10])
def test_span_models_enclose_the_exact_spline(spline, order):
    T = 1.7
    for span in range(spline.num_spans):
        t0, t1 = spline.span_time_interval(span, T)
        models = sipline.span_models(spline, span, T, order=order)
        assert len(models["q"]) == 3 and type(models["q"][0]) is TaylorModel.type(order)
        for t in np.linspace(t0, t1, 9):
            u = F(float(t)) / F(T)
            exact = exact_bspline(5, spline.knots, spline.control_points, u) if u <= 1 else None
            if exact is None:
                continue
            for j in range(3):
                y = models["q"][j].evaluate(float(t))
                assert F(y.lower) <= exact[j] <= F(y.upper), (span, t, j)
                b = models["q"][j].bernstein_bound()
                assert F(b.lower) <= exact[j] <= F(b.upper), (span, t, j)
    sub = sipline.span_models(spline, 0, T, time=Interval(0.0, 0.1), order=5, mode="none")
    assert sub["q"][0].remainder == Interval(0.0) and sub["q"][0].domain == Interval(0.0, 0.1)
    with pytest.raises(ValueError, match=r"span 9 out of range \[0, 5\)"):
        sipline.span_models(spline, 9, T)
    with pytest.raises(ValueError, match="order must be 5 or 10"):
        sipline.span_models(spline, 0, T, order=7)


def closed_form_tau(q, v, a):
    """The planar 2-link torques (models/planar_2link.urdf) in mpmath."""
    L1, LC1, M1, I1 = mpmath.mpf("0.6"), mpmath.mpf("0.3"), mpmath.mpf(2), mpmath.mpf("0.06")
    LC2, M2, I2 = mpmath.mpf("0.25"), mpmath.mpf("1.5"), mpmath.mpf("0.03125")
    g = mpmath.mpf("9.81")
    c2, s2 = mpmath.cos(q[1]), mpmath.sin(q[1])
    m11 = I1 + I2 + M1 * LC1**2 + M2 * (L1**2 + LC2**2 + 2 * L1 * LC2 * c2)
    m12 = I2 + M2 * (LC2**2 + L1 * LC2 * c2)
    m22 = I2 + M2 * LC2**2
    h = M2 * L1 * LC2 * s2
    g1 = (M1 * LC1 + M2 * L1) * g * mpmath.cos(q[0]) + M2 * LC2 * g * mpmath.cos(q[0] + q[1])
    g2 = M2 * LC2 * g * mpmath.cos(q[0] + q[1])
    return [m11 * a[0] + m12 * a[1] - h * (2 * v[0] * v[1] + v[1]**2) + g1,
            m12 * a[0] + m22 * a[1] + h * v[0]**2 + g2]


@pytest.mark.parametrize("order", [5, 10])
def test_rnea_on_taylor_models_encloses_true_torques(order):
    arm = sipline.Model.from_urdf(str(MODELS / "planar_2link.urdf"))
    dom = (0.0, 0.25)
    t = TaylorModel.identity(dom, order=order)
    q0, v0, acc = [0.3, -0.5], [1.2, 0.8], [-2.0, 3.0]
    # q(t) = q0 + v0 t + acc t^2 / 2, exact polynomials
    q = [q0[j] + v0[j] * t + (acc[j] / 2) * t * t for j in range(2)]
    v = [v0[j] + acc[j] * t for j in range(2)]
    a = [acc[0], Interval(acc[1])]  # constants as a float and as an Interval
    tau, wrench = sipline.rnea(arm, q, v, a, return_wrench=True)
    assert len(tau) == 2 and len(wrench) == 6 and type(tau[0]) is type(t)
    for s in np.linspace(*dom, 11):
        s_mp = mpmath.mpf(float(s))
        qs = [mpmath.mpf(q0[j]) + mpmath.mpf(v0[j]) * s_mp + mpmath.mpf(acc[j]) / 2 * s_mp**2
              for j in range(2)]
        vs = [mpmath.mpf(v0[j]) + mpmath.mpf(acc[j]) * s_mp for j in range(2)]
        truth = closed_form_tau(qs, vs, [mpmath.mpf(x) for x in acc])
        for j in range(2):
            y = tau[j].evaluate(float(s))
            assert mpmath.mpf(y.lower) <= truth[j] <= mpmath.mpf(y.upper), (order, s, j)
            b = tau[j].bernstein_bound(2)
            assert mpmath.mpf(b.lower) <= truth[j] <= mpmath.mpf(b.upper)
    # Intervals: the natural interval extension over the same boxes encloses the truth too.
    box = [Interval(0.2, 0.3), Interval(-0.6, -0.5)]
    tau_i = sipline.rnea(arm, box, [Interval(1.0), Interval(0.5)], [0.0, 0.0])
    truth = closed_form_tau([mpmath.mpf("0.25"), mpmath.mpf("-0.55")], [1, mpmath.mpf("0.5")],
                            [0, 0])
    assert all(mpmath.mpf(tau_i[j].lower) <= truth[j] <= mpmath.mpf(tau_i[j].upper)
               for j in range(2))
    with pytest.raises(ValueError, match="rnea: q must have 2 entries, got 1"):
        sipline.rnea(arm, [t], v, a)
    with pytest.raises(TypeError, match=r"rnea: v\[1\] must be a model"):
        sipline.rnea(arm, q, [v[0], "x"], a)
    with pytest.raises(TypeError, match="must be rigorous"):
        sipline.rnea(arm, [TaylorModel.identity(dom, order=5, mode="none")] * 2, v, a)
    with pytest.raises(ValueError, match=r"rnea: a\[0\] is nan"):
        sipline.rnea(arm, q, v, [float("nan"), 0.0])


def test_problem_spline_is_the_planned_motion():
    problem = sipline.Problem.load(str(MODELS.parent / "tests" / "sip" / "data" /
                                       "planar_swing.yaml"))
    x = problem.initial_guess()
    s = problem.spline(x)
    np.testing.assert_array_equal(s.control_points, problem.control_points(x))
    np.testing.assert_allclose(s.evaluate(0.0), [-1.2, 0.0])


@pytest.mark.parametrize("order", [5, 10])
def test_kinematics_on_taylor_models_enclose_true_values(order):
    arm = sipline.Model.from_urdf(str(MODELS / "planar_2link.urdf"))
    dom = (0.0, 0.5)
    t = TaylorModel.identity(dom, order=order)
    q = [0.3 + 1.1 * t, -0.5 + 0.4 * t * t]
    R, p = sipline.frame_placement(arm, q, "tip")
    com = sipline.center_of_mass(arm, q)
    assert len(R) == 3 and len(R[0]) == 3 and len(p) == 3 and len(com) == 3
    L1, L2 = mpmath.mpf("0.6"), mpmath.mpf("0.5")
    for s in np.linspace(*dom, 9):
        s_mp = mpmath.mpf(float(s))
        q1, q2 = mpmath.mpf(0.3) + mpmath.mpf(1.1) * s_mp, \
            mpmath.mpf(-0.5) + mpmath.mpf(0.4) * s_mp**2
        tip = [L1 * mpmath.cos(q1) + L2 * mpmath.cos(q1 + q2), 0,
               L1 * mpmath.sin(q1) + L2 * mpmath.sin(q1 + q2)]
        # the tip frame's x axis lies along link 2: R[0][0] = cos(q1 + q2), R[2][0] = sin(q1 + q2)
        axis = [mpmath.cos(q1 + q2), 0, mpmath.sin(q1 + q2)]
        mass = mpmath.mpf("6.5")
        c = [(mpmath.mpf(2) * mpmath.mpf("0.3") * mpmath.cos(q1)
              + mpmath.mpf("1.5") * (mpmath.mpf("0.6") * mpmath.cos(q1)
                                    + mpmath.mpf("0.25") * mpmath.cos(q1 + q2))) / mass, 0,
             (mpmath.mpf(-3) * mpmath.mpf("0.05") + mpmath.mpf(2) * mpmath.mpf("0.3") * mpmath.sin(q1)
              + mpmath.mpf("1.5") * (mpmath.mpf("0.6") * mpmath.sin(q1)
                                    + mpmath.mpf("0.25") * mpmath.sin(q1 + q2))) / mass]
        for k in range(3):
            for model, truth in ((p[k], tip[k]), (R[k][0], axis[k]), (com[k], c[k])):
                y = model.evaluate(float(s))
                assert mpmath.mpf(y.lower) <= truth <= mpmath.mpf(y.upper), (order, s, k)
    # Intervals: enclosures over a box of configurations.
    Ri, pi = sipline.frame_placement(arm, [Interval(0.2, 0.3), Interval(-0.1, 0.1)], "tip")
    assert isinstance(pi[0], Interval) and pi[0].contains(0.6 * np.cos(0.25) + 0.5 * np.cos(0.25))
    with pytest.raises(TypeError, match="frame_placement: Taylor-model inputs must be rigorous"):
        sipline.frame_placement(arm, [TaylorModel.identity(dom, mode="none")] * 2, "tip")
    with pytest.raises(ValueError, match="center_of_mass: q must have 2 entries"):
        sipline.center_of_mass(arm, [t])
