"""Types: the .pyi stubs made at build time (stubgen) with numpy-typed signatures, py.typed,
docstrings on every class and property, and mypy on docs/python.md's Python blocks against the
stubs: no error."""

import inspect
import os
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
    assert "q: numpy.typing.ArrayLike" in sipline.rnea.__doc__
    assert "-> numpy.ndarray[numpy.float64]" in sipline.Problem.initial_guess.__doc__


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
