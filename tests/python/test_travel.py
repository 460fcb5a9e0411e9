"""Objects that travel: pickling and deep copies of Model, Problem, PlanOptions, PlanResult and
Certificate (their state the files' text), a pickle of another version refused; problems as
dicts and their typed edits; result.write(DIR) as the command line's output folder, which
`sipline certify`, `view` and `plot` read; the command line from Python (python -m sipline,
sipline.cli, sipline.view); __version__; a clear error without numpy."""

import copy
import json
import os
import pathlib
import pickle
import re
import subprocess
import sys

import numpy as np
import pytest

import sipline
from conftest import ROOT, SIP_DATA

SWING = SIP_DATA / "planar_swing.yaml"


@pytest.fixture(scope="module")
def problem():
    return sipline.Problem.load(str(SWING))


@pytest.fixture(scope="module")
def result(problem):
    return sipline.plan(problem)


def run(*args, **kw):
    env = dict(os.environ)
    env["PYTHONPATH"] = str(pathlib.Path(sipline.__file__).parents[1])
    return subprocess.run([sys.executable, *args], capture_output=True, text=True, env=env, **kw)


def test_version_is_the_cmake_projects():
    version = re.search(r"project\(sipline VERSION ([0-9.]+)",
                        (ROOT / "CMakeLists.txt").read_text()).group(1)
    assert sipline.__version__ == version


def test_problem_pickles_and_copies(problem):
    for again in (pickle.loads(pickle.dumps(problem)), copy.deepcopy(problem), copy.copy(problem)):
        assert again is not problem and again.hash == problem.hash
        assert again.text == problem.text and again.rows == problem.rows
        np.testing.assert_array_equal(again.initial_guess(), problem.initial_guess())


def test_result_and_certificate_pickle_bit_for_bit(result):
    again = pickle.loads(pickle.dumps(result))
    assert again.to_json() == result.to_json() and again.history == result.history
    np.testing.assert_array_equal(again.x, result.x)
    assert again.certificate.to_json() == result.certificate.to_json()
    fields = ("method", "order", "tighten_by_remainder", "grid_points", "jacobian", "safety",
              "certify", "corners", "threads", "max_outer_iterations", "max_inner_iterations",
              "constraint_tolerance", "time_limit")
    assert [getattr(again.options, f) for f in fields] == \
        [getattr(result.options, f) for f in fields]
    cert = copy.deepcopy(result.certificate)
    assert cert.to_dict() == result.certificate.to_dict() and cert.all_proven
    options = pickle.loads(pickle.dumps(result.options))
    assert repr(options) == repr(result.options)


def test_model_pickles(problem):
    model = sipline.Model.from_urdf(str(ROOT / "tests/dynamics/data/ankle_biped.urdf"), "r_ankle")
    model.add_frame("r_sole", "r_ankle", xyz=[0.03, 0.0, -0.08], rpy=[0.1, -0.05, 0.2])
    again = pickle.loads(pickle.dumps(model))
    assert again.frame_names == model.frame_names and again.source == model.source
    q = np.linspace(-0.3, 0.4, model.nv)
    np.testing.assert_array_equal(sipline.rnea(again, q, q, q), sipline.rnea(model, q, q, q))
    R, p = sipline.frame_placement(again, q, "r_sole")
    R0, p0 = sipline.frame_placement(model, q, "r_sole")
    np.testing.assert_array_equal(p, p0)
    xml = (ROOT / "models/planar_2link.urdf").read_text()
    arm = copy.deepcopy(sipline.Model.from_urdf(xml))
    assert arm.nv == 2 and copy.deepcopy(problem.model).total_mass == problem.model.total_mass


def test_a_model_its_urdf_does_not_give_back_is_refused_at_once(problem):
    loaded = problem.with_payload("tip", (0.05, 0.3))  # the nominal model holds 0.175 kg more
    with pytest.raises(TypeError, match="cannot pickle a model that its URDF and added frames do "
                                        "not give back"):
        pickle.dumps(loaded.model)
    assert pickle.loads(pickle.dumps(loaded)).hash == loaded.hash  # the problem travels


def test_a_pickle_of_another_version_is_refused(problem, result):
    for obj, kind in ((problem, "Problem"), (result, "PlanResult"),
                      (result.certificate, "Certificate")):
        data = pickle.dumps(obj).replace(sipline.__version__.encode(), b"0.0.9")
        with pytest.raises(ValueError, match=rf"sipline.{kind}: pickled by sipline 0.0.9, this "
                                             rf"is sipline {re.escape(sipline.__version__)}"):
            pickle.loads(data)


def test_a_changed_urdf_is_named(problem, tmp_path):
    urdf = tmp_path / "arm.urdf"
    urdf.write_text((ROOT / "models/planar_2link.urdf").read_text())
    d = problem.to_dict()
    d["robot"]["urdf"] = str(urdf)
    p = sipline.Problem.from_dict(d)
    data = pickle.dumps(p)
    urdf.write_text(urdf.read_text().replace('<mass value="', '<mass value="1'))
    with pytest.raises(ValueError, match="its URDF differs on this machine"):
        pickle.loads(data)


def test_dicts_and_typed_edits(problem):
    d = problem.to_dict()
    assert d["duration"] == {"min": 0.6, "max": 3.0, "initial": 1.5}
    assert d["solver"]["constraint_tolerance"] == 1.0e-4  # a number, as the C++ reader reads it
    same = sipline.Problem.from_dict(d, base_dir=problem.base_dir)
    assert same.rows == problem.rows and same.num_parameters == problem.num_parameters
    assert os.path.isabs(same.to_dict()["robot"]["urdf"])
    edited = (problem.with_duration(max=2.0, initial=1.2)
              .with_torque_limits({"joint2": 4.5}))
    assert edited.to_dict()["duration"] == {"min": 0.6, "max": 2.0, "initial": 1.2}
    assert edited.rows[1]["hi"] == 4.5 and problem.rows[1]["hi"] == 3.78
    assert edited.duration(edited.initial_guess()) == 1.2
    assert edited.source == str(SWING) + " (edited)"
    loaded = edited.with_payload("tip", (0.05, 0.3))
    assert loaded.uncertain_parameters[0]["name"] == "payload[tip].mass"
    assert loaded.with_payload("tip", 0.2).uncertain_parameters[0]["range"] == (0.2, 0.2)
    with pytest.raises(ValueError, match="with_duration: max: expected a finite number"):
        problem.with_duration(max=float("nan"))
    with pytest.raises(ValueError, match="key 'duration.min'"):
        problem.with_duration(min=-1.0)
    with pytest.raises(ValueError, match="with_target: velocity must have 3 entries"):
        problem.with_target("tip", 0.5, velocity=[1.0])
    with pytest.raises(TypeError, match="from_dict: expected a dict"):
        sipline.Problem.from_dict("duration: 1")


def test_a_target_at_an_instant():
    kick = sipline.Problem.load(str(ROOT / "examples" / "kick.yaml"))
    faster = kick.with_target("l_sole", 0.5, velocity=[0.7, None, None])
    (target,) = faster.to_dict()["constraints"]["at_instants"]
    assert target == {"frame": "l_sole", "at": 0.5, "velocity": [0.7, "free", "free"]}
    both = faster.with_target("l_sole", 0.25, position=[0.1, None, 0.05])
    assert len(both.to_dict()["constraints"]["at_instants"]) == 2
    assert len(both.instant_rows) > len(faster.instant_rows)


def test_write_is_the_command_lines_folder(problem, result, tmp_path):
    out = result.write(tmp_path / "swing")
    names = sorted(p.name for p in out.iterdir())
    assert names == ["certificate.json", "figures.json", "models.json", "solution.json", "trajectory.csv"]
    cli = tmp_path / "cli"
    sipline.cli("plan", str(SWING), "--out", str(cli), "--progress", "quiet",
                capture_output=True)
    assert sorted(p.name for p in cli.iterdir()) == names
    # The same files as the command line's but for the timings and the plan itself.
    on_file = json.loads((out / "solution.json").read_text())
    assert on_file == result.to_dict()
    assert json.loads((out / "certificate.json").read_text()) == result.certificate.to_dict()
    header = (out / "trajectory.csv").read_text().splitlines()[0]
    assert header == (cli / "trajectory.csv").read_text().splitlines()[0]
    assert len((out / "trajectory.csv").read_text().splitlines()) == 202
    r = sipline.cli("certify", str(out / "solution.json"), capture_output=True)
    assert "15 proven" in r.stdout
    page = sipline.view(out)
    assert page.path == out / "view.html" and "<html" in page.html.lower()
    assert page._repr_html_().startswith("<iframe") and "srcdoc=" in page._repr_html_()
    with pytest.raises(ValueError, match=r"sipline view: exit status 4: .*nothing: not a directory"):
        sipline.view(tmp_path / "nothing")


def test_an_edited_problem_writes_its_text_beside_the_solution(problem, tmp_path):
    edited = problem.with_torque_limits({"joint2": 4.5})
    r = sipline.plan(edited)
    out = r.write(tmp_path / "edited")
    assert (out / "problem.yaml").read_text() == edited.text
    assert json.loads((out / "solution.json").read_text())["problem"]["file"] == \
        str((out / "problem.yaml").resolve())
    assert sipline.cli("certify", str(out / "solution.json"), check=False,
                       capture_output=True).returncode == 0
    page = sipline.view(r)  # into a temporary folder
    assert page.path.exists() and page.path.name == "view.html"


def test_python_dash_m_runs_the_command_line(tmp_path):
    r = run("-m", "sipline", "--help")
    assert r.returncode == 0 and "plan" in r.stdout and "certify" in r.stdout
    r = run("-m", "sipline", "plan", str(tmp_path / "missing.yaml"))
    assert r.returncode != 0 and "missing.yaml" in r.stdout + r.stderr
    r = run("-m", "sipline", "inspect", str(ROOT / "models" / "planar_2link.urdf"))
    assert r.returncode == 0 and "joint2" in r.stdout
    assert sipline.cli_path().endswith("sipline")


def test_without_numpy_the_import_says_so():
    r = run("-c", "import sys; sys.modules['numpy'] = None; import sipline")
    assert r.returncode != 0
    assert "sipline needs numpy, which " + sys.executable in r.stderr
    assert "python3-numpy" in r.stderr


def test_to_pandas(result):
    pandas = pytest.importorskip("pandas")
    frame = result.to_pandas(samples=11)
    assert isinstance(frame, pandas.DataFrame) and frame.shape[0] == 11
    assert list(frame.columns[:3]) == ["t", "q:joint1", "q:joint2"]
    assert len(result.certificate.to_pandas()) == len(result.certificate.entries)
