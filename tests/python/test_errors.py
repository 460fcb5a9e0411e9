"""Bad input through Python: a Python exception with the C++ library's message (file, line, key /
link, joint), never a crash of the interpreter. ValueError for bad values (std::invalid_argument
and std::domain_error), TypeError for wrong types."""

import json

import numpy as np
import pytest

import sipline
from sipline import Interval, TaylorModel
from conftest import MODELS, SIP_DATA

NAN = float("nan")


@pytest.fixture(scope="module")
def arm():
    return sipline.Model.from_urdf(str(MODELS / "planar_2link.urdf"))


@pytest.fixture(scope="module")
def problem():
    return sipline.Problem.load(str(SIP_DATA / "planar_swing.yaml"))


def test_intervals():
    with pytest.raises(ValueError, match=r"empty interval \[2, 1\]"):
        Interval(2.0, 1.0)
    with pytest.raises(ValueError, match="NaN"):
        Interval(NAN)
    with pytest.raises(ValueError, match="NaN"):
        Interval(0.0, NAN)
    with pytest.raises(ValueError, match="NaN"):
        Interval(1.0, 2.0) + NAN
    with pytest.raises(TypeError):
        Interval("a")
    with pytest.raises(ValueError, match="division by .* which contains 0"):
        Interval(1.0, 2.0) / Interval(-1.0, 1.0)
    with pytest.raises(ValueError, match="log of .* not positive"):
        sipline.log(Interval(-1.0, 1.0))
    with pytest.raises(ValueError, match="disjoint"):
        Interval(0.0, 1.0).intersect(Interval(2.0, 3.0))


def test_taylor_models():
    t = TaylorModel.identity((-1.0, 1.0))
    for f in (lambda: 1.0 / t, lambda: t / t, lambda: t ** -1, lambda: sipline.inv(t)):
        with pytest.raises(ValueError, match="inv of a model whose range .* contains 0"):
            f()
    with pytest.raises(ValueError, match="log of a model .* not positive"):
        sipline.log(t)
    with pytest.raises(ValueError, match="sqrt of a model .* not positive"):
        sipline.sqrt(t - 2.0)
    with pytest.raises(ValueError, match="different time domains"):
        t + TaylorModel.identity((1.0, 2.0))
    with pytest.raises(TypeError):
        t + TaylorModel.identity((-1.0, 1.0), order=5)
    with pytest.raises(ValueError, match="NaN operand"):
        t + NAN
    with pytest.raises(ValueError, match="outside the domain"):
        t.evaluate(3.0)
    with pytest.raises(ValueError, match="expected a finite number, got nan"):
        t.evaluate(NAN)
    with pytest.raises(ValueError, match=r"t\[1\] is nan"):
        t.evaluate([0.1, NAN])
    with pytest.raises(ValueError, match="depth"):
        t.bernstein_bound(30)
    with pytest.raises(ValueError, match="must be finite with lower < upper"):
        TaylorModel.identity((1.0, 1.0))
    with pytest.raises(ValueError, match="must be finite with lower < upper"):
        TaylorModel.identity((0.0, float("inf")))
    with pytest.raises(ValueError, match="empty interval"):
        TaylorModel.identity((1.0, 0.0))
    with pytest.raises(ValueError, match=r"coefficients must have shape \(11,\), got \(2,\)"):
        TaylorModel.from_coefficients([1.0, 2.0], 0.0, (0.0, 1.0))
    with pytest.raises(ValueError, match=r"coefficients\[0\] is nan"):
        TaylorModel.from_coefficients([NAN, 0, 0, 0, 0, 0], 0.0, (0.0, 1.0), order=5)
    with pytest.raises(TypeError):
        sipline.sin("t")


def test_models_from_bad_urdfs(tmp_path):
    with pytest.raises(ValueError, match="nope.urdf: cannot open the URDF file"):
        sipline.Model.from_urdf("nope.urdf")
    with pytest.raises(ValueError, match="<URDF string>: urdfdom could not parse"):
        sipline.Model.from_urdf("<robot name='x'><link name='a'>")
    with pytest.raises(ValueError, match="unknown root link 'nolink'"):
        sipline.Model.from_urdf(str(MODELS / "planar_2link.urdf"), "nolink")
    bad = (MODELS / "planar_2link.urdf").read_text().replace('<mass value="2.0"/>',
                                                             '<mass value="-2.0"/>')
    with pytest.raises(ValueError, match="link1"):
        sipline.Model.from_urdf(bad)
    with pytest.raises(TypeError):
        sipline.Model.from_urdf(None)


def test_dynamics_arguments(arm):
    z = np.zeros(2)
    with pytest.raises(ValueError, match=r"rnea: q must have shape \(2,\) or \(k, 2\), got \(3,\)"):
        sipline.rnea(arm, [1.0, 2.0, 3.0], z, z)
    with pytest.raises(ValueError, match=r"got \(3, 2, 1\)"):
        sipline.rnea(arm, np.zeros((3, 2, 1)), z, z)
    with pytest.raises(ValueError, match=r"rnea: v\[1\] is nan"):
        sipline.rnea(arm, z, [0.0, NAN], z)
    with pytest.raises(ValueError, match=r"rnea: a\[2, 0\] is inf"):
        sipline.rnea(arm, z, z, np.array([[0, 0], [0, 0], [np.inf, 0]]))
    with pytest.raises(ValueError, match="v has 4 rows, the arguments before it 3"):
        sipline.rnea(arm, np.zeros((3, 2)), np.zeros((4, 2)), z)
    with pytest.raises(TypeError, match="q must be an array of numbers, got str"):
        sipline.rnea(arm, "ab", z, z)
    with pytest.raises(TypeError, match="q is None"):
        sipline.rnea(arm, None, z, z)
    with pytest.raises(TypeError):
        sipline.rnea("arm", z, z, z)
    with pytest.raises(TypeError, match="must be an array of numbers"):
        sipline.rnea(arm, [[1.0, "a"]], z, z)
    with pytest.raises(ValueError, match=r"jerk must have shape"):
        sipline.rnea_derivative(arm, z, z, z, [1.0])
    with pytest.raises(ValueError, match="no frame \\(link\\) named 'nope' in .*planar_2link.urdf"):
        sipline.frame_placement(arm, z, "nope")
    with pytest.raises(ValueError, match=r"frame index 99 out of range \[0, 4\)"):
        sipline.frame_velocity(arm, z, z, 99)
    with pytest.raises(TypeError, match="frame must be a frame \\(link\\) name or an index"):
        sipline.frame_placement(arm, z, 1.5)
    with pytest.raises(ValueError, match=r"gravity must have shape \(3,\), got \(2,\)"):
        arm.gravity = [0.0, 0.0]
    with pytest.raises(ValueError, match="no joint named 'elbow'"):
        arm.joint_index("elbow")


def test_problem_files(tmp_path):
    with pytest.raises(ValueError, match="nope.yaml: cannot open the problem file"):
        sipline.Problem.load("nope.yaml")
    text = (SIP_DATA / "planar_swing.yaml").read_text()
    with pytest.raises(ValueError, match=r"swing.yaml:8:10: key 'spline.ordr': unknown key"):
        sipline.Problem.from_yaml(text.replace("{order: 5", "{ordr: 5"), "swing.yaml",
                                  str(SIP_DATA))
    with pytest.raises(ValueError,
                       match="swing.yaml:8:.*'spline.control_points': expected an integer"):
        sipline.Problem.from_yaml(text.replace("control_points: 8", "control_points: eight"),
                                  "swing.yaml", str(SIP_DATA))
    with pytest.raises(ValueError, match="joint3"):
        sipline.Problem.from_yaml(text.replace("joint2: 3.78", "joint3: 3.78"), "swing.yaml",
                                  str(SIP_DATA))
    bad = tmp_path / "solution.json"
    bad.write_text("{not json")
    with pytest.raises(ValueError, match="solution.json: malformed JSON"):
        sipline.read_solution(str(bad))
    bad.write_text(json.dumps({"format": "sipline-solution/1"}))
    with pytest.raises(ValueError, match="solution.json: missing field 'problem'"):
        sipline.read_solution(str(bad))


def test_option_errors_name_where_the_value_came_from(problem):
    """One validation of the options (IsValid): a value from the problem file names its key, line
    and column; a keyword argument names itself; a PlanOptions property names PlanOptions.NAME."""
    text = (SIP_DATA / "planar_swing.yaml").read_text()
    assert "evaluation: {order: 10," in text
    with pytest.raises(ValueError, match=r"^swing.yaml:26:23: key 'evaluation.threads': "
                       r"expected an integer in \[0, 256\], got 300$"):
        sipline.Problem.from_yaml(text.replace("evaluation: {order: 10,",
                                               "evaluation: {threads: 300, order: 10,"),
                                  "swing.yaml", str(SIP_DATA))
    x = problem.initial_guess()
    with pytest.raises(ValueError,
                       match=r"^evaluate: grid_points: expected an integer in \[2, 20000\], got 1$"):
        sipline.evaluate(problem, x, method="grid", grid_points=1)
    with pytest.raises(ValueError,
                       match=r"^certify: threads: expected an integer in \[0, 256\], got -1$"):
        sipline.certify(problem, x, threads=-1)
    options = problem.plan_options()
    with pytest.raises(ValueError,
                       match=r"^PlanOptions.threads: expected an integer in \[0, 256\], got -1$"):
        options.threads = -1
    assert options.threads == 0
    # evaluate's defaults are the problem file's (order 10 there), not a second copy.
    np.testing.assert_array_equal(
        sipline.evaluate(problem, x)["enclosures"],
        sipline.evaluate(problem, x, method="taylor", order=10, remainder="rigorous")["enclosures"])


def test_plan_certify_evaluate_arguments(problem):
    x = problem.initial_guess()
    with pytest.raises(ValueError, match=r"plan: x0: x must have shape \(5,\), got \(4,\)"):
        sipline.plan(problem, x0=x[:-1])
    x_nan = x.copy()
    x_nan[1] = NAN
    with pytest.raises(ValueError, match=r"plan: x0: x\[1\] is nan"):
        sipline.plan(problem, x0=x_nan)
    x_out = x.copy()
    x_out[0] = 100.0
    with pytest.raises(ValueError, match=r"plan: x0\[0\] = 100.0+ lies outside its bounds"):
        sipline.plan(problem, x0=x_out)
    options = problem.plan_options()
    with pytest.raises(ValueError, match="method: expected taylor, grid or interval, got 'foo'"):
        options.method = "foo"
    with pytest.raises(ValueError, match="PlanOptions.method: plan supports taylor or grid"):
        options.method = "interval"
    with pytest.raises(ValueError,
                       match="PlanOptions.order: Taylor order 7 is not built; this build has 5, 10"):
        options.order = 7
    with pytest.raises(TypeError):
        options.order = "7"
    with pytest.raises(ValueError,
                       match=r"PlanOptions.time_limit: expected a number in \[0.001, 1e\+07\], got -1"):
        options.time_limit = -1.0
    assert options.time_limit == 600.0  # a refused value leaves the options as they were
    with pytest.raises(TypeError):
        sipline.plan(problem, options="fast")
    x_neg = x.copy()
    x_neg[-1] = -1.0
    with pytest.raises(ValueError, match=r"certify: x\[-1\], the duration T, must be positive"):
        sipline.certify(problem, x_neg)
    with pytest.raises(ValueError, match="certify: order: Taylor order 3 is not built"):
        sipline.certify(problem, x, order=3)
    with pytest.raises(ValueError, match=r"max_depth: expected an integer in \[0, 20\]"):
        sipline.certify(problem, x, max_depth=-1)
    with pytest.raises(ValueError, match="evaluate: method: expected taylor, grid or interval"):
        sipline.evaluate(problem, x, method="bogus")
    with pytest.raises(ValueError, match="evaluate: remainder: expected none, truncation or rigorous"):
        sipline.evaluate(problem, x, remainder="sloppy")
    with pytest.raises(ValueError, match=r"evaluate: x must have shape \(5,\), got \(5, 1\)"):
        sipline.evaluate(problem, x.reshape(5, 1))
    with pytest.raises(ValueError, match=r"control_points must have shape \(2, 8\), got \(2, 3\)"):
        problem.decision_vector(np.zeros((2, 3)), 1.0)
    with pytest.raises(ValueError, match="column 0 must equal the fixed start posture"):
        problem.decision_vector(np.zeros((2, 8)), 1.0)
    with pytest.raises(ValueError, match="samples must be >= 2"):
        sipline.write_trajectory("/nonexistent/t.csv", problem, x, 1)
