"""What every figure module shares: matplotlib, messages, numbers of the files, saving."""

import math
import os
import sys


def import_matplotlib():
    """matplotlib with the Agg backend. Debian's python3-matplotlib belongs to /usr/bin/python3; a
    `python3` earlier on the PATH (pyenv, a virtualenv) may lack it: then run the command again
    with the system interpreter (exit 3 when none has it)."""
    try:
        import matplotlib
    except ImportError:
        system = "/usr/bin/python3"
        here = os.path.realpath(sys.executable) if sys.executable else ""
        if (os.environ.get("SIPLINE_PLOT_REEXEC") != "1" and os.access(system, os.X_OK)
                and os.path.realpath(system) != here):
            os.environ["SIPLINE_PLOT_REEXEC"] = "1"
            os.execv(system, [system] + sys.argv)
        sys.stderr.write("plot: matplotlib is not available to %s "
                         "(Debian: apt-get install python3-matplotlib)\n" % (sys.executable or "python3"))
        sys.exit(3)
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return matplotlib, plt


def note(msg):
    sys.stderr.write("plot: %s\n" % msg)


def number(v):
    """JSON numbers, and the strings "inf", "-inf", "nan" that sipline writes for non-finite ones."""
    if isinstance(v, (int, float)):
        return float(v)
    try:
        return float(v)
    except (TypeError, ValueError):
        return float("nan")


def finite(v):
    return v is not None and not math.isnan(v) and not math.isinf(v)


class Skip(Exception):
    """A figure whose inputs are missing: skipped with a message."""


COLORS = {5: "tab:orange", 10: "tab:blue"}


def save(fig, plt, out, name):
    path = os.path.join(out, name)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def in_windows(t, windows, T):
    """Whether instant t [s] lies in one of the windows (fractions of T)."""
    return any(a * T - 1e-12 <= t <= b * T + 1e-12 for a, b in windows)
