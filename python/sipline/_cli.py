"""The command line from Python: the `sipline` executable this package carries (PACKAGE/bin),
`python -m sipline ARGS` (sipline/__main__.py), sipline.cli(...) and sipline.view(...)."""

import html
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile

_PACKAGE = pathlib.Path(__file__).resolve().parent


def cli_path() -> str:
    """The `sipline` executable: $SIPLINE_CLI when set, else the package's own (PACKAGE/bin/sipline:
    the build tree's, or the one installed with the package), else the `sipline` on PATH.
    FileNotFoundError naming the places looked at."""
    env = os.environ.get("SIPLINE_CLI")
    if env:
        if not os.access(env, os.X_OK):
            raise FileNotFoundError(f"SIPLINE_CLI={env} is not an executable file")
        return env
    own = _PACKAGE / "bin" / "sipline"
    if os.access(own, os.X_OK):
        return str(own)
    found = shutil.which("sipline")
    if found:
        return found
    raise FileNotFoundError(f"the sipline command line: not in {own}, not on PATH (build the "
                            "`sipline` target, install the package, or set SIPLINE_CLI)")


def _environment():
    env = dict(os.environ)
    env.setdefault("SIPLINE_PYTHON", sys.executable)  # `sipline plot` runs this interpreter
    return env


def cli(*args, check: bool = True, capture_output: bool = False) -> subprocess.CompletedProcess:
    """Runs `sipline ARGS...` (each argument a str or os.PathLike) and returns the finished
    process. check: a non-zero exit status raises ValueError with the command's error message
    (exit status 4 is bad input; 1 and 2 a violated or undecided constraint, 3 a plan that did not
    converge: docs/certificate-format.md, "Exit codes"). Plots run this Python interpreter."""
    argv = [cli_path(), *(os.fspath(a) for a in args)]
    if capture_output:
        streams = {"stdout": subprocess.PIPE, "stderr": subprocess.PIPE}
    else:
        streams = {"stderr": subprocess.PIPE} if check else {}
    r = subprocess.run(argv, env=_environment(), text=True, stdin=subprocess.DEVNULL, **streams)
    if not capture_output and r.stderr:
        sys.stderr.write(r.stderr)
    if check and r.returncode != 0:
        lines = (r.stderr or "").strip().splitlines()
        raise ValueError(f"sipline {argv[1] if len(argv) > 1 else ''}: exit status "
                         f"{r.returncode}: {lines[-1] if lines else '(no message)'}")
    return r


def main(argv=None) -> int:
    """`python -m sipline ARGS`: runs the command line in this process's place (exit status,
    signals and output are the command's)."""
    args = sys.argv[1:] if argv is None else list(argv)
    try:
        exe = cli_path()
    except FileNotFoundError as e:
        print(f"python -m sipline: {e}", file=sys.stderr)
        return 4
    sys.stdout.flush()
    sys.stderr.flush()
    os.execve(exe, [exe, *args], _environment())
    return 0  # not reached


class View:
    """A page of `sipline view`: the motion in 3D and every row over time with its certified
    enclosures, one self-contained HTML file. `path` is the file, `html` its text; in Jupyter the
    object shows the page inline (_repr_html_: an iframe holding it)."""

    def __init__(self, path) -> None:
        self.path = pathlib.Path(path)

    @property
    def html(self) -> str:
        """The page's text."""
        return self.path.read_text()

    def _repr_html_(self) -> str:
        return ('<iframe style="width: 100%; height: 640px; border: 0" srcdoc="' +
                html.escape(self.html, quote=True) + '"></iframe>')

    def __repr__(self) -> str:
        return f"<sipline.View {self.path}>"


def view(result_or_dir, out=None, samples=None, package_roots=()) -> View:
    """The browser page of a plan (`sipline view`): `result_or_dir` is a PlanResult (its output
    folder is written to a temporary folder first, result.write) or a plan's output folder.
    out: the page's path (default DIR/view.html); samples: instants in [0, T]; package_roots:
    folders whose meshes the page may embed. Bad input: ValueError with the command's message."""
    from ._sipline import PlanResult

    if isinstance(result_or_dir, PlanResult):
        folder = pathlib.Path(tempfile.mkdtemp(prefix="sipline-view-"))
        result_or_dir.write(folder)
    else:
        folder = pathlib.Path(result_or_dir)
    args = ["view", folder]
    if out is not None:
        args += ["--out", out]
    if samples is not None:
        args += ["--samples", str(samples)]
    for root in package_roots:
        args += ["--package-root", root]
    cli(*args, capture_output=True)
    return View(out if out is not None else folder / "view.html")
