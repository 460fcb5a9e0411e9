"""pyproject.toml: `pip install --no-build-isolation` (offline, Debian's setuptools) in a fresh
venv made with --system-site-packages, from a copy of the packaging files with SIPLINE_BUILD_DIR
pointing at the built tree (so the test builds nothing new: CMake's component `python` is
installed into the wheel), then the README's Python snippet, `python -m sipline` and the
package's files run from that venv alone (no PYTHONPATH)."""

import os
import pathlib
import re
import shutil
import subprocess
import sys

import pytest

from conftest import ROOT

BINARY_DIR = os.environ.get("SIPLINE_BINARY_DIR")


@pytest.mark.skipif(not BINARY_DIR, reason="needs SIPLINE_BINARY_DIR (set by ctest)")
def test_pip_install_in_a_fresh_venv(tmp_path):
    source = tmp_path / "source"  # pip's egg-info and setuptools' scratch stay out of the checkout
    source.mkdir()
    for name in ("pyproject.toml", "setup.py", "README.md", "CMakeLists.txt"):
        shutil.copy(ROOT / name, source / name)
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--system-site-packages", str(venv)],
                   check=True)
    python = venv / "bin" / "python"
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "SIPLINE_CLI")}
    env["SIPLINE_BUILD_DIR"] = BINARY_DIR
    env["PIP_NO_INDEX"] = "1"  # offline: everything comes from the system's site-packages
    r = subprocess.run([str(python), "-m", "pip", "install", "--no-build-isolation",
                        "--disable-pip-version-check", str(source)],
                       capture_output=True, text=True, env=env, cwd=tmp_path)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]

    del env["SIPLINE_BUILD_DIR"]
    snippet = re.search(r"## From Python\n\n```python\n(.*?)```", (ROOT / "README.md").read_text(),
                        re.S).group(1)
    for name in ("models", "tests"):
        os.symlink(ROOT / name, tmp_path / name)
    code = ("import sipline, pathlib; print(pathlib.Path(sipline.__file__).parent)\n" + snippet)
    r = subprocess.run([str(python), "-c", code], capture_output=True, text=True, env=env,
                       cwd=tmp_path)
    assert r.returncode == 0, r.stdout + r.stderr
    package = pathlib.Path(r.stdout.splitlines()[0])
    assert package.is_relative_to(venv), package
    assert "converged_certified" in r.stdout
    assert (package / "bin" / "sipline").is_file() and not (package / "bin" / "sipline").is_symlink()
    assert (package / "share" / "sipline" / "tools" / "plot.py").is_file()
    assert (package / "share" / "sipline" / "tools" / "sipline_plot" / "__init__.py").is_file()
    if (pathlib.Path(BINARY_DIR) / "viewer").is_dir():  # built with the viewer: its page too
        assert (package / "share" / "sipline" / "viewer" / "sipline-view.html").is_file()
    r = subprocess.run([str(python), "-m", "sipline", "inspect",
                        str(ROOT / "models" / "planar_2link.urdf")],
                       capture_output=True, text=True, env=env, cwd=tmp_path)
    assert r.returncode == 0 and "joint2" in r.stdout, r.stdout + r.stderr
    r = subprocess.run([str(python), "-m", "pip", "show", "sipline"], capture_output=True,
                       text=True, env=env)
    assert re.search(r"^Version: \d+\.\d+\.\d+$", r.stdout, re.M), r.stdout


def test_setup_names_the_interpreter_that_lacks_a_module(tmp_path):
    """An interpreter without wheel (or numpy), e.g. a pyenv python3 first on PATH: setup.py says
    which interpreter and what to use, not setuptools' "invalid command 'bdist_wheel'"."""
    blocker = tmp_path / "block"
    blocker.mkdir()
    (blocker / "wheel.py").write_text("raise ImportError('no wheel here')\n")
    env = dict(os.environ, PYTHONPATH=str(blocker))
    r = subprocess.run([sys.executable, str(ROOT / "setup.py"), "--version"], capture_output=True,
                       text=True, env=env, cwd=tmp_path)
    assert r.returncode != 0
    assert f"sipline: {sys.executable} (Python " in r.stderr and "cannot import wheel" in r.stderr
    assert "/usr/bin/python3 -m venv --system-site-packages" in r.stderr, r.stderr
