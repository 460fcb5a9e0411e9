"""A row's true value over time from trajectory.csv, and the Taylor models of models.json."""

import math

from .common import finite


def row_argument(name):
    """The name between a row's brackets (torque[RLEG_JOINT3] -> RLEG_JOINT3), or None."""
    head, sep, rest = name.partition("[")
    arg, close, _ = rest.partition("]")
    return arg if sep and close else None


def _central_differences(t, f):
    out = []
    for k in range(len(t)):
        a, b = max(0, k - 1), min(len(t) - 1, k + 1)
        out.append((f[b] - f[a]) / (t[b] - t[a]))
    return out


def _wrench_row(kind, traj, root):
    """A root contact row from the ground wrench, with the contact's numbers from figures.json."""
    if root is None or not all(traj.has(c) for c in ("Fx", "Fy", "Fz", "Mx", "My")):
        return None
    fx, fy, fz, mx, my = (traj.get(c) for c in ("Fx", "Fy", "Fz", "Mx", "My"))
    if kind == "normal_force":
        return fz
    mu = root["mu"]
    xs = [v[0] for v in root["polygon"]]
    ys = [v[1] for v in root["polygon"]]
    x0, x1, y0, y1 = min(xs), max(xs), min(ys), max(ys)
    f = {
        "friction": lambda i: mu * mu * fz[i] ** 2 - fx[i] ** 2 - fy[i] ** 2,
        "zmp_x_min": lambda i: -my[i] - x0 * fz[i],
        "zmp_x_max": lambda i: x1 * fz[i] + my[i],
        "zmp_y_min": lambda i: mx[i] - y0 * fz[i],
        "zmp_y_max": lambda i: y1 * fz[i] - mx[i],
    }.get(kind)
    return [f(i) for i in range(len(fz))] if f else None


def true_series(row, kind, traj, facts):
    """(t, values, label) of a constraint row of kind `kind` from trajectory.csv, or None."""
    arg = row_argument(row)
    t = traj.t
    if kind == "torque" and traj.has("tau:%s" % arg):
        return t, traj.get("tau:" + arg), "true value (trajectory.csv)"
    if kind == "torque_change" and traj.has("tau:%s" % arg):
        return t, _central_differences(t, traj.get("tau:" + arg)), "finite differences of tau (trajectory.csv)"
    if kind in ("hold_position", "hold_rotation") and traj.has("err:" + row):
        return t, traj.get("err:" + row), "true value (trajectory.csv)"
    if kind == "frame_box":
        r = facts.rows.get(row, {})
        axis = "xyz"[r["component"]] if r.get("component") in (0, 1, 2) else None
        if axis and traj.has("%s:%s" % (axis, r.get("frame"))):
            return t, traj.get("%s:%s" % (axis, r["frame"])), "true value (trajectory.csv)"
        return None
    values = _wrench_row(kind, traj, facts.root_contact())
    if values is None:
        return None
    label = "true value (trajectory.csv)" if kind == "normal_force" else "from the ground wrench (trajectory.csv)"
    return t, values, label


def horner(coefficients, s):
    v = 0.0
    for c in reversed(coefficients):
        v = v * s + c
    return v


def half_digit(v, digits=10):
    """Half a unit of the last digit of v written with `digits` significant digits."""
    if v == 0.0 or not finite(v):
        return 0.0
    return 0.5 * 10.0 ** (math.floor(math.log10(abs(v))) - digits + 1)


def csv_rounding(t, f, digits=17):
    """Per sample, a bound of the error that writing t and f(t) with `digits` significant digits
    (trajectory.csv's 17) causes in f."""
    out = []
    for k in range(len(t)):
        a, b = max(0, k - 1), min(len(t) - 1, k + 1)
        slope = (f[b] - f[a]) / (t[b] - t[a]) if t[b] > t[a] else 0.0
        out.append(half_digit(f[k], digits) + abs(slope) * half_digit(t[k], digits))
    return out


def model_set(models, order, remainder):
    for m in models.get("models", []):
        if m.get("order") == order and m.get("remainder") == remainder:
            return m.get("intervals", [])
    return None
