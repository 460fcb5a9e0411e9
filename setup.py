"""setuptools' side of pyproject.toml: the extension is the project's CMake build.

build_ext configures a build folder (or uses $SIPLINE_BUILD_DIR, an existing configured build
tree, as is: no reconfiguration), builds the targets `sipline_python` (the module and the
command line), installs CMake's component `python` into a scratch prefix and copies the package
it holds (sipline/: the module, the command line in sipline/bin and its data in sipline/share)
into the wheel. Environment: SIPLINE_BUILD_DIR, SIPLINE_CMAKE_ARGS (extra -D... for a new build
folder), CMAKE_BUILD_PARALLEL_LEVEL (jobs, default 2).
"""

import os
import pathlib
import re
import shlex
import shutil
import subprocess
import sys
import tempfile

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = pathlib.Path(__file__).resolve().parent


def missing_modules():
    """The modules the build needs that this interpreter cannot import: numpy (the module's
    arrays; CMake builds for this interpreter) and wheel (setuptools' bdist_wheel, which pip's
    --no-build-isolation takes from here)."""
    missing = []
    for name in ("numpy", "wheel"):
        try:
            __import__(name)
        except ImportError:
            missing.append(name)
    return missing


if missing_modules():
    sys.exit(f"sipline: {sys.executable} (Python {sys.version.split()[0]}) cannot import "
             f"{' and '.join(missing_modules())}, which the build needs. Make the venv from "
             "Debian's interpreter, which has them (apt-get install python3-numpy python3-wheel): "
             "/usr/bin/python3 -m venv --system-site-packages VENV, then VENV/bin/pip install "
             "--no-build-isolation . (docs/python.md, \"Install with pip\")")
VERSION = re.search(r"project\(sipline VERSION ([0-9.]+)",
                    (ROOT / "CMakeLists.txt").read_text()).group(1)


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        given = os.environ.get("SIPLINE_BUILD_DIR")
        build = pathlib.Path(given or pathlib.Path(self.build_temp).resolve() / "cmake")
        if given and not (build / "CMakeCache.txt").exists():
            sys.exit(f"SIPLINE_BUILD_DIR={given}: not a configured CMake build folder")
        if not given:
            args = ["-DCMAKE_BUILD_TYPE=Release", f"-DPython_EXECUTABLE={sys.executable}",
                    "-DSIPLINE_PYTHON=ON", "-DSIPLINE_BUILD_TESTS=OFF",
                    "-DSIPLINE_BUILD_BENCH=OFF"]
            args += shlex.split(os.environ.get("SIPLINE_CMAKE_ARGS", ""))
            subprocess.run(["cmake", "-S", str(ROOT), "-B", str(build), *args], check=True)
        env = dict(os.environ)
        env.setdefault("CMAKE_BUILD_PARALLEL_LEVEL", "2")
        subprocess.run(["cmake", "--build", str(build), "--target", "sipline_python"], check=True,
                       env=env)
        with tempfile.TemporaryDirectory() as prefix:
            subprocess.run(["cmake", "--install", str(build), "--component", "python",
                            "--prefix", prefix], check=True, stdout=subprocess.DEVNULL)
            found = list(pathlib.Path(prefix).glob("**/sipline/__init__.py"))
            if len(found) != 1:
                sys.exit(f"cmake --install --component python: no single sipline package in "
                         f"{prefix} ({found})")
            target = pathlib.Path(self.build_lib) / "sipline"
            if target.exists():
                shutil.rmtree(target)
            shutil.copytree(found[0].parent, target, symlinks=False)


setup(version=VERSION,
      ext_modules=[Extension("sipline._sipline", sources=[])],
      cmdclass={"build_ext": CMakeBuild},
      # setuptools' own scratch inside the ignored build folder, not beside the sources
      options={"build": {"build_base": "build/setuptools"}},
      zip_safe=False)
