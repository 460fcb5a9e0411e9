"""sipline: robot motions whose constraints are guaranteed at every instant.

Numerics (rigorous, every rounding accounted for):
    Interval, TaylorModel.identity / constant / type, sin, cos, exp, log, sqrt, inv, square, pow,
    bound, bernstein_bound; the classes TaylorModel5, TaylorModel10 (rigorous remainder) and
    TaylorModel{5,10}Truncation, TaylorModel{5,10}None.
Splines: BSpline, span_models (q, q', q'' on a knot span as Taylor models).
Dynamics (numpy in and out, a leading batch axis allowed):
    Model.from_urdf, rnea, rnea_derivative, frame_placement, frame_velocity, frame_acceleration,
    center_of_mass; rnea also on lists of rigorous Taylor models or Intervals.
Planning:
    Problem.load, Problem.from_yaml, Problem.from_dict, PlanOptions, plan, certify, evaluate,
    sample, write_solution, write_certificate, write_trajectory, read_solution; result.write(DIR)
    writes the command line's output folder. Model, Problem, PlanOptions, PlanResult and
    Certificate pickle and deep-copy.
The command line: cli(...), `python -m sipline ...`, view(result_or_dir) (the browser page).
Motions planned elsewhere (docs/motion-files.md):
    certify_motion (numpy knots, with the extra contacts' wrenches w), certify_motion_file (CSV
    knots, JSON piecewise polynomial).

Bad input raises ValueError with the C++ library's message (file, line, key / link, joint);
wrong argument types raise TypeError. See docs/python.md.
"""

import sys as _sys

from ._version import __version__, _BUILT_FOR

try:
    import numpy as _numpy  # noqa: F401  (the module's arrays are numpy's)
except ImportError as _e:
    raise ImportError(
        f"sipline needs numpy, which {_sys.executable} (Python {_sys.version.split()[0]}) cannot "
        f"import ({_e}). Use the interpreter this build is for, {_BUILT_FOR} (CMake's "
        "Python_EXECUTABLE), or install numpy for this one (Debian: apt-get install "
        "python3-numpy; a venv: python3 -m venv --system-site-packages)") from None

from ._sipline import *  # noqa: F401,F403,E402
from ._sipline import _sample_motion  # noqa: E402
from ._sipline import (Interval, TaylorModel5, TaylorModel5None, TaylorModel5Truncation,
                       TaylorModel10, TaylorModel10None, TaylorModel10Truncation)

_MODELS = {
    (5, "rigorous"): TaylorModel5,
    (10, "rigorous"): TaylorModel10,
    (5, "truncation"): TaylorModel5Truncation,
    (10, "truncation"): TaylorModel10Truncation,
    (5, "none"): TaylorModel5None,
    (10, "none"): TaylorModel10None,
}


def _domain(domain):
    if isinstance(domain, Interval):
        return domain
    lo, hi = domain
    return Interval(float(lo), float(hi))


class TaylorModel:
    """Factory of the Taylor-model classes by order (5 or 10) and remainder mode.

    mode 'rigorous' (default): the remainder bounds truncation and every rounding error, so an
    enclosure is a proof; 'truncation': truncation only; 'none': the polynomial alone (fast,
    no guarantee). Domains are Intervals or (t0, t1) pairs.
    """

    def __init__(self):
        raise TypeError("TaylorModel is a factory: use TaylorModel.identity(domain, order, mode), "
                        "TaylorModel.constant(...) or TaylorModel.type(order, mode)")

    @staticmethod
    def type(order=10, mode="rigorous"):
        """The class of the models of this order and mode."""
        try:
            return _MODELS[(order, mode)]
        except (KeyError, TypeError):
            raise ValueError("TaylorModel: order must be 5 or 10 and mode one of rigorous, "
                             f"truncation, none; got order={order!r}, mode={mode!r}") from None

    @staticmethod
    def identity(domain, order=10, mode="rigorous"):
        """t itself on the domain [t0, t1]."""
        return TaylorModel.type(order, mode).identity(_domain(domain))

    @staticmethod
    def constant(value, domain, order=10, mode="rigorous"):
        """The constant `value` on the domain [t0, t1]."""
        return TaylorModel.type(order, mode).constant(value, _domain(domain))

    @staticmethod
    def from_coefficients(coefficients, remainder, domain, order=10, mode="rigorous"):
        """From coefficients in s = (t - c) / r (order + 1 of them), a remainder, a domain."""
        if not isinstance(remainder, Interval):
            remainder = Interval(*remainder) if hasattr(remainder, "__len__") else Interval(remainder)
        return TaylorModel.type(order, mode)(coefficients, remainder, _domain(domain))


def sample(problem, x, samples=101):
    """The motion of decision vector x sampled at `samples` (>= 2) evenly spaced instants of
    [0, T], as numpy arrays (double precision, no guarantee between samples), the columns of
    trajectory.csv (the library's samples): t (samples,), q, v, a, tau (samples, joints) and
    wrench (samples, 6), the ground's wrench at the sole frame in its axes [force, moment]. With
    extra contacts (key contacts), tau and wrench have their wrenches applied (the root's wrench
    is what remains of the ground's share) and contacts is {name: (samples, components)}, each
    contact's wrench in its frame's axes (Problem.contact_wrenches)."""
    if isinstance(samples, bool) or not isinstance(samples, int) or samples < 2:
        raise ValueError(f"sample: samples must be an integer >= 2, got {samples!r}")
    columns, values = _sample_motion(problem, x, samples)
    index = {name: i for i, name in enumerate(columns)}

    def take(names):
        return values[:, [index[n] for n in names]]

    joints = problem.joint_names
    out = {"t": values[:, index["t"]]}
    for key, prefix in (("q", "q:"), ("v", "qd:"), ("a", "qdd:"), ("tau", "tau:")):
        out[key] = take([prefix + j for j in joints])
    out["wrench"] = take(["Fx", "Fy", "Fz", "Mx", "My", "Mz"])
    if problem.contacts:
        out["contacts"] = {c["name"]: take([f"w:{c['name']}.{k}" for k in c["components"]])
                           for c in problem.contacts}
    return out


from ._cli import cli, cli_path, view, View  # noqa: E402,F401
from ._travel import install as _install_travel  # noqa: E402

_install_travel()

from . import _signatures  # noqa: E402
from . import _sipline as _extension  # noqa: E402

_signatures.install(globals(), _extension)  # inspect.signature and help() for every callable
