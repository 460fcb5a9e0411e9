"""The package installed under a prefix (cmake --install, component python) imports and works
from there alone, without the build tree on the path."""

import os
import pathlib
import subprocess
import sys

import pytest

BINARY_DIR = os.environ.get("SIPLINE_BINARY_DIR")
INSTALL_DIR = os.environ.get("SIPLINE_PYTHON_INSTALL_DIR", "lib/python3/dist-packages")


@pytest.mark.skipif(not BINARY_DIR, reason="needs SIPLINE_BINARY_DIR (set by ctest)")
def test_installed_package_imports(tmp_path):
    prefix = tmp_path / "prefix"
    subprocess.run(["cmake", "--install", BINARY_DIR, "--component", "python", "--prefix",
                    str(prefix)], check=True, capture_output=True, text=True)
    package = prefix / INSTALL_DIR / "sipline"
    assert (package / "__init__.py").exists()
    assert any(p.name.startswith("_sipline") and p.suffix == ".so" for p in package.iterdir())
    code = ("import sipline; print(sipline.__file__); "
            "t = sipline.TaylorModel.identity((0.0, 1.0), order=5); "
            "print(sipline.exp(t).bound().contains(2.718281828459045))")
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONPATH"] = str(prefix / INSTALL_DIR)
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env,
                       cwd=tmp_path, check=True)
    where, contains = r.stdout.split()
    assert pathlib.Path(where).resolve().is_relative_to(prefix.resolve()) and contains == "True"
