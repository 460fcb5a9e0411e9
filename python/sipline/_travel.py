"""Objects that travel: pickling and copy.deepcopy of Model, Problem, PlanOptions, PlanResult and
Certificate; problems as dicts (Problem.from_dict, to_dict) and their typed edits (with_duration,
with_target, with_torque_limits, with_payload); a result's output folder (result.write) and its
tables (to_pandas).

A pickle's state is what the command line writes: a problem's YAML text (with its source and
base folder; the URDF is read again where it is unpickled and must give the same problem hash),
solution.json and certificate.json's text, plus what those files leave out (the decision vector,
the options, the progress reports). Each pickle names the sipline version that made it; another
version refuses it with a ValueError (re-create the object from its files instead).
"""

from __future__ import annotations

import copy
import json
import math
import os
import pathlib
import re
from typing import Any

from . import _sipline as _s
from ._version import __version__

_FORMAT = "sipline-pickle/1"


def _state(kind, **fields):
    return {"format": _FORMAT, "sipline": __version__, "kind": kind, **fields}


def _checked(state, kind):
    if not isinstance(state, dict) or state.get("format") != _FORMAT or state.get("kind") != kind:
        got = state.get("format") if isinstance(state, dict) else type(state).__name__
        raise ValueError(f"sipline.{kind}: not a pickled sipline.{kind} (got {got!r})")
    if state.get("sipline") != __version__:
        raise ValueError(f"sipline.{kind}: pickled by sipline {state.get('sipline')}, this is "
                         f"sipline {__version__}: a pickle does not cross versions; re-create "
                         "the object from its files (Problem.load, read_solution, ...)")
    return state


# ---- Model ----

def _model_state(model):
    try:
        urdf, root = model._urdf_text, model._urdf_root
    except AttributeError:
        raise TypeError("sipline.Model: this model does not know its URDF; make it with "
                        "Model.from_urdf or Problem.model to pickle it") from None
    frames = [(f["name"], f["parent"], f["translation"].tolist(), f["rotation"].tolist())
              for f in model.summary()["added_frames"]]
    state = _state("Model", urdf=urdf, root=root, source=model.source, frames=frames,
                   free_base=bool(getattr(model, "_urdf_free_base", False)),
                   fingerprint=_fingerprint(model))
    # Refused now rather than where it is unpickled: a model its URDF and frames do not give
    # back (a problem's model with a payload or a mass scale).
    if _fingerprint(_model_from(state)) != state["fingerprint"]:
        raise TypeError("sipline.Model: cannot pickle a model that its URDF and added frames do "
                        "not give back (a problem's model with payloads or mass scales): pickle "
                        "the Problem instead")
    return state


def _fingerprint(model):
    """The summary (joints, bodies, masses, frames) and the torques at a fixed state, exactly."""
    import numpy as np

    summary = model.summary()["text"].splitlines()
    n = model.nv
    q = np.sin(np.arange(1.0, n + 1.0))
    tau = _s.rnea(model, q, np.cos(q), np.sin(2.0 * q)) if n else np.zeros(0)
    return [line for line in summary if not line.startswith("source")], tau.tolist()


def _model_from(state):
    urdf = state["urdf"].decode() if isinstance(state["urdf"], bytes) else state["urdf"]
    source = state["source"]
    if os.path.isfile(source) and pathlib.Path(source).read_bytes() == state["urdf"]:
        urdf = source  # the same file here: keep its path (messages, meshes)
    model = _s.Model.from_urdf(urdf, state["root"], free_base=state.get("free_base", False))
    for name, parent, translation, rotation in state["frames"]:
        model.add_frame(name, parent, xyz=translation, rotation=rotation)
    return model


def _restore_model(state):
    model = _model_from(_checked(state, "Model"))
    if _fingerprint(model) != state["fingerprint"]:
        raise ValueError(f"sipline.Model: the URDF pickled from {state['source']} does not give "
                         "the same model here")
    return model


def _reduce_model(self):
    return (_restore_model, (_model_state(self),))


# ---- Problem ----

def _problem_state(problem):
    # Absolute paths: the pickle may be loaded from another working directory.
    source = problem.source
    if os.path.exists(source):
        source = os.path.abspath(source)
    return _state("Problem", text=problem.text, source=source,
                  base_dir=os.path.abspath(problem.base_dir), hash=problem.hash)


def _restore_problem(state):
    _checked(state, "Problem")
    problem = _s.Problem.from_yaml(state["text"], state["source"], state["base_dir"])
    if problem.hash != state["hash"]:
        raise ValueError(f"sipline.Problem: '{state['source']}' pickled with hash {state['hash']} "
                         f"has hash {problem.hash} here: its URDF differs on this machine")
    return problem


def _reduce_problem(self):
    return (_restore_problem, (_problem_state(self),))


# ---- PlanOptions, Certificate, PlanResult ----

def _restore_options(state):
    return _s.PlanOptions._from_bytes(_checked(state, "PlanOptions")["bytes"])


def _reduce_options(self):
    return (_restore_options, (_state("PlanOptions", bytes=self._to_bytes()),))


def _restore_certificate(state):
    return _s._certificate_from_json(_checked(state, "Certificate")["json"])


def _reduce_certificate(self):
    return (_restore_certificate, (_state("Certificate", json=self.to_json()),))


def _restore_result(state):
    _checked(state, "PlanResult")
    problem = _restore_problem(state["problem"])
    options = _restore_options(state["options"])
    certificate = (None if state["certificate"] is None
                   else _restore_certificate(state["certificate"]))
    import numpy as np

    return _s._restore_plan_result(problem, np.array(state["x"], dtype=np.float64), options,
                                   state["solution"], certificate, state["history"])


def _reduce_result(self):
    certificate = self.certificate
    state = _state("PlanResult", problem=_problem_state(self.problem), x=self.x.tolist(),
                   options=_reduce_options(self.options)[1][0], solution=self.to_json(),
                   certificate=None if certificate is None else
                   _reduce_certificate(certificate)[1][0],
                   history=self.history)
    return (_restore_result, (state,))


# ---- problems as dicts, typed edits ----

def _yaml_loader():
    """PyYAML's safe loader with YAML 1.2's floats (1e-3 is a number, as the C++ reader reads
    it)."""
    import yaml

    class Loader(yaml.SafeLoader):
        pass

    Loader.add_implicit_resolver(
        "tag:yaml.org,2002:float",
        re.compile(r"^[-+]?(?:[0-9][0-9_]*(?:\.[0-9_]*)?|\.[0-9_]+)(?:[eE][-+]?[0-9]+)?$|"
                   r"^[-+]?\.(?:inf|Inf|INF)$|^\.(?:nan|NaN|NAN)$", re.X),
        list("-+0123456789."))
    return Loader


def _to_dict(self) -> "Dict[str, Any]":
    """The problem text as a dict (PyYAML, python3-yaml): the keys of docs/problem-format.md."""
    try:
        import yaml
    except ImportError:
        raise ImportError("Problem.to_dict needs PyYAML (Debian: apt-get install python3-yaml)") \
            from None
    return yaml.load(self.text, Loader=_yaml_loader())


def _absolute_urdf(d, base_dir):
    robot = d.get("robot") if isinstance(d, dict) else None
    urdf = robot.get("urdf") if isinstance(robot, dict) else None
    if isinstance(urdf, str) and not urdf.lstrip().startswith("<") and not os.path.isabs(urdf):
        robot["urdf"] = os.path.normpath(os.path.join(os.path.abspath(base_dir), urdf))


def _from_dict(d: "Dict[str, Any]", base_dir: "Union[str, os.PathLike[str]]" = ".",
               source: str = "<dict>") -> "Problem":
    """A Problem from a dict of the problem format's keys (docs/problem-format.md); relative
    paths resolve against base_dir, the URDF's is made absolute in the problem's text (so the text
    stands on its own: result.write(DIR) can put it beside the solution). Bad input: ValueError
    naming the key (the line numbers are those of the dict's JSON text)."""
    if not isinstance(d, dict):
        raise TypeError(f"Problem.from_dict: expected a dict, got {type(d).__name__}")
    d = copy.deepcopy(d)
    _absolute_urdf(d, base_dir)
    try:
        text = json.dumps(d, indent=1, allow_nan=False) + "\n"  # JSON is YAML
    except (TypeError, ValueError) as e:
        raise ValueError(f"Problem.from_dict: {e} (values must be numbers, strings, booleans, "
                         "None, lists and dicts; finite numbers)") from None
    return _s.Problem.from_yaml(text, source, str(base_dir))


def _edited(self, change):
    d = self.to_dict()
    change(d)
    return _from_dict(d, base_dir=self.base_dir, source=self.source if self.source.endswith(" (edited)") else f"{self.source} (edited)")


def _number(value, where):
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise ValueError(f"{where}: expected a finite number, got {value!r}")
    return float(value)


def _with_duration(self, min: "Optional[float]" = None, max: "Optional[float]" = None,
                   initial: "Optional[float]" = None) -> "Problem":
    """A copy whose duration bounds (key duration: min, max, initial [s]) are changed where
    given."""
    given = {k: _number(v, f"Problem.with_duration: {k}")
             for k, v in (("min", min), ("max", max), ("initial", initial)) if v is not None}

    def change(d):
        d.setdefault("duration", {}).update(given)
    return _edited(self, change)


def _with_target(self, frame: str, at: float,
                 position: "Optional[Sequence[Optional[float]]]" = None,
                 velocity: "Optional[Sequence[Optional[float]]]" = None) -> "Problem":
    """A copy with the target of `frame` at instant `at` (a fraction of T; key
    constraints.at_instants): position [m] and / or velocity [m/s], 3 entries each, None for a free
    axis. The entry of the same frame and instant is changed, else one is added."""
    at = _number(at, "Problem.with_target: at")
    fields = {}
    for key, value in (("position", position), ("velocity", velocity)):
        if value is None:
            continue
        if len(value) != 3:
            raise ValueError(f"Problem.with_target: {key} must have 3 entries, got {value!r}")
        fields[key] = ["free" if v is None else _number(v, f"Problem.with_target: {key}")
                       for v in value]
    if not fields:
        raise ValueError("Problem.with_target: give a position or a velocity")

    def change(d):
        targets = d.setdefault("constraints", {}).setdefault("at_instants", [])
        for t in targets:
            if t.get("frame") == frame and float(t.get("at", -1)) == at:
                t.update(fields)
                return
        targets.append({"frame": frame, "at": at, **fields})
    return _edited(self, change)


def _with_torque_limits(self, limits: "Optional[Mapping[str, float]]" = None,
                        scale: "Optional[float]" = None) -> "Problem":
    """A copy whose torque limits (key constraints.torque_limits) are changed: limits {joint:
    N m} for single joints, scale for the URDF's effort limits."""
    def change(d):
        t = d.setdefault("constraints", {}).setdefault("torque_limits", {})
        if scale is not None:
            t["scale"] = _number(scale, "Problem.with_torque_limits: scale")
        for joint, value in (limits or {}).items():
            t.setdefault("limits", {})[joint] = _number(value, f"Problem.with_torque_limits: "
                                                               f"{joint}")
    return _edited(self, change)


def _with_payload(self, frame: str, mass: "Union[float, Tuple[float, float]]",
                  nominal: "Optional[float]" = None, offset: "Optional[Sequence[Any]]" = None
                  ) -> "Problem":
    """A copy whose payload at `frame` (key uncertain.payload) has the mass range `mass`
    ((lo, hi) kg, or one number: a fixed payload), and `nominal` and `offset` where given; the
    payload is added when the frame has none."""
    if isinstance(mass, (int, float)):
        mass = (mass, mass)
    lo, hi = (_number(m, "Problem.with_payload: mass") for m in mass)
    entry = {"frame": frame, "mass": [lo, hi]}
    if nominal is not None:
        entry["nominal"] = _number(nominal, "Problem.with_payload: nominal")
    if offset is not None:
        entry["offset"] = offset

    def change(d):
        payloads = d.setdefault("uncertain", {}).setdefault("payload", [])
        for p in payloads:
            if p.get("frame") == frame:
                p.update(entry)
                return
        payloads.append(entry)
    return _edited(self, change)


# ---- results: the output folder, tables ----

def _write(self, dir: "Union[str, os.PathLike[str]]", samples: int = 201) -> "pathlib.Path":
    """Writes the command line's output folder of this plan into `dir` (created if needed):
    solution.json, certificate.json, trajectory.csv (`samples` instants), models.json, and
    collisions.json with clearance rows, by the library's writers, exactly as `sipline plan --out
    DIR`; so `sipline certify DIR/solution.json`, `sipline view DIR` and `sipline plot DIR` work on
    it. A problem that is not its source file's (made by from_yaml, from_dict or an edit) is
    written beside them as problem.yaml, which solution.json then names. Returns the folder."""
    folder = pathlib.Path(dir)
    result = self
    problem = self.problem
    source = pathlib.Path(problem.source)
    if not (source.is_file() and source.read_text() == problem.text):
        folder.mkdir(parents=True, exist_ok=True)
        path = folder / "problem.yaml"
        path.write_text(problem.text)
        try:
            here = _s.Problem.load(str(path))
        except ValueError as e:
            raise ValueError(f"PlanResult.write: the problem's text does not load from {path} "
                             f"(relative paths? Problem.from_dict makes the URDF's absolute): "
                             f"{e}") from None
        if here.hash != problem.hash:
            raise ValueError(f"PlanResult.write: {path} is another problem (hash {here.hash}, "
                             f"not {problem.hash}): its relative paths resolve elsewhere")
        result = self._with_problem(here)
    result._write_folder(str(folder), samples)
    return folder


def _to_pandas(self, samples: int = 201) -> Any:
    """The motion as a pandas DataFrame, the columns of trajectory.csv (needs pandas)."""
    try:
        import pandas
    except ImportError:
        raise ImportError("to_pandas needs pandas (Debian: apt-get install python3-pandas)") \
            from None
    columns, values = _s._sample_motion(self.problem, self.x, samples)
    return pandas.DataFrame(values, columns=columns)


def _certificate_to_pandas(self) -> Any:
    """The certificate's entries as a pandas DataFrame (needs pandas)."""
    try:
        import pandas
    except ImportError:
        raise ImportError("to_pandas needs pandas (Debian: apt-get install python3-pandas)") \
            from None
    return pandas.json_normalize(self.entries)


def _result_html(self) -> str:
    cert = self.certificate
    verdict = cert.summary() if cert is not None else "not certified"
    return (f"<b>sipline.PlanResult</b>: {self.status}, T = {self.duration:.4f} s, objective "
            f"{self.objective:.6g}; certificate: {verdict}")


def install():
    """Attaches the methods above to the extension's classes."""
    _s.Model.__reduce__ = _reduce_model
    _s.Problem.__reduce__ = _reduce_problem
    _s.PlanOptions.__reduce__ = _reduce_options
    _s.Certificate.__reduce__ = _reduce_certificate
    _s.PlanResult.__reduce__ = _reduce_result
    for cls in (_s.Model, _s.Problem, _s.PlanOptions, _s.Certificate, _s.PlanResult):
        cls.__copy__ = lambda self: copy.deepcopy(self)
    _s.Problem.from_dict = staticmethod(_from_dict)
    _s.Problem.to_dict = _to_dict
    _s.Problem.with_duration = _with_duration
    _s.Problem.with_target = _with_target
    _s.Problem.with_torque_limits = _with_torque_limits
    _s.Problem.with_payload = _with_payload
    _s.PlanResult.write = _write
    _s.PlanResult.to_pandas = _to_pandas
    _s.PlanResult._repr_html_ = _result_html
    _s.Certificate.to_pandas = _certificate_to_pandas
    for cls in (_s.Model, _s.Problem, _s.PlanOptions, _s.Certificate, _s.PlanResult):
        for name, value in vars(cls).items():
            fn = value.__func__ if isinstance(value, staticmethod) else value
            if getattr(fn, "__module__", None) == __name__:
                _name_and_annotations(fn, cls.__name__, name)


def _name_and_annotations(fn, cls_name, name):
    """An attached function named as its class's method (help(), pickling by reference), its
    quoted annotations unquoted (this module's `from __future__ import annotations` keeps the
    quotes: inspect.signature would show "'Problem'")."""
    fn.__name__ = name
    fn.__qualname__ = f"{cls_name}.{name}"
    fn.__module__ = "sipline"  # where pickle finds sipline.Problem.with_duration
    for key, text in fn.__annotations__.items():
        if isinstance(text, str) and len(text) > 1 and text[0] == text[-1] and text[0] in "'\"":
            fn.__annotations__[key] = text[1:-1]
