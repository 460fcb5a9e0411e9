"""Types: the .pyi stubs made at build time (stubgen) with numpy-typed signatures, py.typed,
docstrings on every class and property, and mypy on docs/python.md's Python blocks against the
stubs: no error."""

import ast
import inspect
import os
import pickle
import pydoc
import pathlib
import re
import subprocess
import sys

import pytest

import sipline
from conftest import ROOT
from sipline import _sipline

PACKAGE = pathlib.Path(sipline.__file__).parent
STUBS = PACKAGE / "_sipline.pyi"

needs_stubs = pytest.mark.skipif(not STUBS.exists(), reason="built without mypy (no stubs)")


@needs_stubs
def test_stubs_are_numpy_typed():
    text = STUBS.read_text()
    assert (PACKAGE / "py.typed").exists()
    assert re.search(r"def rnea\(model: Model, q: numpy\.typing\.ArrayLike, v: numpy\.typing\."
                     r"ArrayLike, a: numpy\.typing\.ArrayLike", text), text[:2000]
    assert "numpy.typing.NDArray[numpy.float64]" in text
    assert ": handle" not in text and "ClassVar[function]" not in text
    assert re.search(r"def write\(self, dir: Union\[str, os\.PathLike\[str\]\], samples: int = "
                     r"\.\.\.\) -> pathlib\.Path", text)
    assert "def from_dict(d: Dict[str, Any]" in text


def test_help_shows_numpy_types():
    assert "q: 'numpy.typing.ArrayLike'" in pydoc.render_doc(sipline.rnea, renderer=pydoc.plaintext)
    assert (str(inspect.signature(sipline.Problem.initial_guess))
            == "(self) -> 'numpy.typing.NDArray[numpy.float64]'")


def public_callables():
    """{qualified name: callable} of the package's public functions, classes (their
    constructors), methods and static methods."""
    out = {}
    for name in dir(sipline):
        value = getattr(sipline, name)
        if name.startswith("_") or inspect.ismodule(value) or not callable(value):
            continue
        out[name] = value
        if isinstance(value, type):
            for attr, member in vars(value).items():
                if attr.startswith("_") or isinstance(member, property):
                    continue
                function = getattr(value, attr)
                if callable(function) and not isinstance(function, type):
                    out[f"{name}.{attr}"] = function
    return out


def stub_signatures():
    """{qualified name: [(parameter names, {name: annotation text}, names with a default)]},
    one entry per overload, from the stubs (a class's entry: its __init__ without self)."""
    tree = ast.parse(STUBS.read_text())
    out = {}

    def add(key, node, drop_self=False):
        a = node.args
        params = [*a.posonlyargs, *a.args]
        defaults = {p.arg for p in params[len(params) - len(a.defaults):]}
        defaults |= {p.arg for p, d in zip(a.kwonlyargs, a.kw_defaults) if d is not None}
        params += ([a.vararg] if a.vararg else []) + a.kwonlyargs + ([a.kwarg] if a.kwarg else [])
        if drop_self:
            params = params[1:]
        names = tuple(p.arg for p in params)
        annotations = {p.arg: ast.unparse(p.annotation) for p in params if p.annotation}
        if node.returns is not None and not drop_self:
            annotations["return"] = ast.unparse(node.returns)
        out.setdefault(key, []).append((names, annotations, defaults))

    for node in tree.body:
        if isinstance(node, ast.FunctionDef):
            add(node.name, node)
        elif isinstance(node, ast.ClassDef):
            for item in node.body:
                if isinstance(item, ast.FunctionDef):
                    if item.name == "__init__":
                        add(node.name, item, drop_self=True)
                    elif not any(isinstance(d, ast.Name) and d.id == "property"
                                 or isinstance(d, ast.Attribute) for d in item.decorator_list):
                        add(f"{node.name}.{item.name}", item)
    return out


def normal(text):
    return ast.unparse(ast.parse(text, mode="eval"))


def test_every_public_callable_has_a_docstring():
    # MotionCertificate's two methods: python/src/motion_bindings.cpp, being reworked (issue 32).
    pending = {"MotionCertificate.summary", "MotionCertificate.write_certificate"}
    missing = [name for name, f in public_callables().items()
               if not (f.__doc__ or "").strip() and name not in pending]
    assert not missing, missing


@needs_stubs
def test_every_public_callable_has_the_stubs_signature():
    stubs = stub_signatures()
    checked, overloaded = 0, 0
    for name, function in public_callables().items():
        sig = inspect.signature(function)  # raises for a builtin without one
        if name not in stubs:  # Python functions of the package: their own signatures
            assert not type(function).__name__ == "builtin_function_or_method", name
            continue
        names = tuple(sig.parameters)
        found = stubs[name]
        if len(found) == 1:
            stub_names, annotations, defaults = found[0]
            assert names == stub_names, (name, sig, stub_names)
            for p in sig.parameters.values():
                if p.name in annotations:
                    assert normal(p.annotation) == normal(annotations[p.name]), (name, p)
                assert (p.default is not inspect.Parameter.empty) == (p.name in defaults), (name, p)
            if "return" in annotations:
                assert normal(sig.return_annotation) == normal(annotations["return"]), name
            checked += 1
        else:  # merged by position: a shared name, or the overloads' names joined by _or_
            for i, p in enumerate(sig.parameters.values()):
                here = list(dict.fromkeys(o[0][i] for o in found if len(o[0]) > i))
                assert p.name == "_or_".join(here), (name, sig, found)
            assert len(names) == max(len(o[0]) for o in found), (name, sig)
            overloaded += 1
    assert checked > 100 and overloaded > 20, (checked, overloaded)


def test_signatures_show_in_help_and_calls_are_unchanged():
    text = pydoc.render_doc(sipline.Problem, renderer=pydoc.plaintext)
    assert "load(path: 'Union[str, os.PathLike[str]]') -> 'Problem'" in text
    assert "with_duration(self, min: 'Optional[float]' = None" in text
    text = pydoc.render_doc(sipline.Interval, renderer=pydoc.plaintext)
    assert "Interval(value_or_lower: 'float', /, upper: 'float' = ...)" in text
    assert "contains(self, value_or_other: 'Union[float, Interval]', /) -> 'bool'" in text
    assert str(inspect.signature(sipline.sample)) == "(problem, x, samples=101)"
    assert inspect.signature(sipline.plan).parameters["options"].default is None
    # The wrappers forward everything, errors included, and pickle by reference.
    arm = sipline.Model.from_urdf(str(ROOT / "models" / "planar_2link.urdf"))
    tau = sipline.rnea(arm, q=[0.3, 0.6], v=[0.0, 0.0], a=[0.0, 0.0])
    assert tau.shape == (2,) and tau.tolist() == sipline._sipline.rnea(arm, [0.3, 0.6], [0, 0],
                                                                      [0, 0]).tolist()
    with pytest.raises(TypeError):
        sipline.rnea(arm, [0.3, 0.6])
    with pytest.raises(ValueError, match="frame"):
        sipline.frame_placement(arm, [0.3, 0.6], "no_such_frame")
    assert pickle.loads(pickle.dumps(sipline.rnea)) is sipline.rnea
    edit = sipline.Problem.with_duration
    assert pickle.loads(pickle.dumps(edit)) is edit


def classes():
    return [c for _, c in inspect.getmembers(_sipline, inspect.isclass)
            if c.__module__ == "sipline._sipline"]


def test_every_class_and_property_has_a_docstring():
    missing = []
    for cls in classes():
        if not (cls.__doc__ or "").strip():
            missing.append(cls.__name__)
        for name, value in vars(cls).items():
            if isinstance(value, property) and not name.startswith("_"):
                doc = (value.__doc__ or "").strip()
                # pybind11 gives a property without a doc its getter's signature only.
                if not doc or re.fullmatch(r"\(self: [\w.]+\) -> .*", doc):
                    missing.append(f"{cls.__name__}.{name}")
    assert not missing, missing
    assert sipline.PlanResult.__doc__ and sipline.Problem.with_duration.__doc__


def python_blocks(path):
    return re.findall(r"^```python\n(.*?)^```", path.read_text(), re.S | re.M)


@needs_stubs
def test_mypy_on_the_docs_snippets(tmp_path):
    pytest.importorskip("mypy")
    snippets = tmp_path / "python_md.py"
    snippets.write_text("\n".join(python_blocks(ROOT / "docs" / "python.md")))
    # Third-party packages without types that the snippets use (scipy) are Any; sipline is not.
    config = tmp_path / "mypy.ini"
    config.write_text("[mypy]\n[mypy-scipy.*]\nignore_missing_imports = True\n"
                      "[mypy-pandas.*]\nignore_missing_imports = True\n")
    env = dict(os.environ)
    env["MYPYPATH"] = str(PACKAGE.parent)
    r = subprocess.run([sys.executable, "-m", "mypy", "--config-file", str(config),
                        "--no-incremental", "--cache-dir", os.devnull, "--python-executable",
                        sys.executable, str(snippets)],
                       capture_output=True, text=True, env=env, cwd=tmp_path)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "Success: no issues found" in r.stdout
