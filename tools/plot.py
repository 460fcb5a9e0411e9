#!/usr/bin/env python3
"""Figures of a sipline plan: `python3 tools/plot.py DIR [--out PNGDIR]` (or `sipline plot DIR`).

Reads what `sipline plan` wrote into DIR (formats: docs/certificate-format.md):
  trajectory.csv    required: the motion sampled densely
  models.json       Figs. 1-2: one row's per-interval Taylor models (orders 5, 10)
  certificate.json  limits, certified enclosures and tolerances
  solution.json     the problem file (support polygon, friction, URDF for the stick figure)
  collisions.json   the covering spheres, obstacles and pairs of the collision rows (if any)
and writes PNGs into PNGDIR (default DIR/plots):
  fig1_torque_enclosure.png  the row over time: true curve, order-N polynomial per interval and
                             polynomial +/- remainder (orders 5 and 10, rigorous); below, the
                             model error f - P against the remainder band (paper, Fig. 1)
  fig2_interval_extrema.png  per-interval enclosures, orders 5 and 10 with and without remainder,
                             against the sampled extrema; below, their overestimation (Fig. 2)
  joints.png                 joint positions with their limits
  joint_velocities.png       joint velocities with their limits
  torques.png                joint torques, certified per-interval enclosures, effort limits
  zmp.png                    ZMP path inside the support polygon, and over time
  hold_pose_error.png        the held frame's position and rotation error, tolerance, certified bound
  stick_figure.png           the robot at 6 instants (3D, frame origins; obstacles and covering
                             spheres when the problem has collision rows; the contacts in place
                             marked when the problem has `contacts:`)
  stick_overlay.png          9 instants overlaid: 3D, side and front views
  kick_overview.png          one picture: the motion (side view) and the row's certified enclosures
  clearance.png              each collision pair over time: its least clearance row g with the
                             certified enclosure per interval and the witnesses, and the true gap
                             of the covering surfaces against the pair's minimum clearance
  contacts.png               every contact (the root's and each of `contacts:`): its normal force
                             with the certified enclosure of its normal-force row per interval,
                             its friction ratio |F_t| / F_z with the certified bound per interval
                             (from the friction cone's row, or the friction pyramid's rows, and the
                             normal-force row) against mu (and a pyramid's faces), and its centre
                             of pressure in its polygon
A figure whose inputs are missing is skipped with a message. Exit status: 0 when at least one
figure was written, 1 when none was, 2 on bad usage or when DIR has no trajectory.csv, 3 when
matplotlib is missing. Only the standard library and matplotlib (Agg backend) are used.
"""

import argparse
import csv
import json
import math
import os
import re
import sys

# ---------------------------------------------------------------------------------------------
# matplotlib: Debian's python3-matplotlib belongs to /usr/bin/python3; a `python3` earlier on the
# PATH (pyenv, a virtualenv) may lack it. Then run this script again with the system interpreter.


def import_matplotlib():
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


# ---------------------------------------------------------------------------------------------
# Inputs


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


class Trajectory:
    """trajectory.csv as columns of floats."""

    def __init__(self, path):
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
        if not rows:
            raise ValueError("%s is empty" % path)
        self.header = [h.strip() for h in rows[0]]
        self.columns = {h: [] for h in self.header}
        for line in rows[1:]:
            if len(line) != len(self.header):
                continue
            for h, v in zip(self.header, line):
                self.columns[h].append(float(v))
        if "t" not in self.columns or len(self.columns["t"]) < 2:
            raise ValueError("%s has no column 't' with at least 2 samples" % path)
        self.t = self.columns["t"]

    def has(self, name):
        return name in self.columns

    def get(self, name):
        return self.columns[name]

    def names(self, prefix):
        """Names after `prefix:` in column order, e.g. names('q') -> joints."""
        p = prefix + ":"
        return [h[len(p):] for h in self.header if h.startswith(p)]

    def frames(self):
        return [f for f in self.names("x") if self.has("y:" + f) and self.has("z:" + f)]


def load_json(path):
    if not os.path.isfile(path):
        return None
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError) as e:
        note("cannot read %s: %s" % (path, e))
        return None


def same_problem(data, solution, name):
    """`data` if its problem hash is the solution's (or either has none), else None with a note:
    files of two different plans are never combined in one figure."""
    if data is None or solution is None:
        return data
    want = (solution.get("problem") or {}).get("hash")
    got = data.get("problem_hash")
    if want and got and want != got:
        note("ignored %s: its problem hash %s is not the solution's %s (a file of another plan)"
             % (name, got, want))
        return None
    return data


class Certificate:
    """certificate.json entries by kind and constraint."""

    def __init__(self, data):
        self.entries = data.get("entries", []) if data else []

    def of_kind(self, kind):
        return [e for e in self.entries if e.get("kind") == kind]

    def bounds(self, kind, name):
        for e in self.entries:
            if e.get("kind") == kind and e.get("constraint") == name:
                b = e.get("bounds", [None, None])
                return number(b[0]), number(b[1])
        return None

    def per_interval(self, kind, name):
        """[(t0, t1, lo, hi, status)] of one continuous constraint, by interval."""
        out = []
        for e in self.entries:
            if e.get("kind") == kind and e.get("constraint") == name and e.get("interval", -1) >= 0:
                t = e.get("t", [0, 0])
                enc = e.get("enclosure", [None, None])
                out.append((number(t[0]), number(t[1]), number(enc[0]), number(enc[1]), e.get("status", "")))
        out.sort()
        return out

    def status_count(self, kinds):
        n = proven = 0
        for e in self.entries:
            if e.get("kind") in kinds:
                n += 1
                proven += e.get("status") == "proven"
        return proven, n


def _parse_scalar(text):
    text = text.strip().strip("'\"")
    try:
        return float(text)
    except ValueError:
        return text


def _fallback_yaml(text):
    """The few keys the figures use, from a problem file without PyYAML (flow or block style)."""
    spec = {}
    clean = "\n".join(line.split("#", 1)[0] for line in text.splitlines())
    m = re.search(r"^\s*urdf:\s*(\S+)", clean, re.M)
    if m:
        spec["robot"] = {"urdf": m.group(1).strip("'\"")}
    if re.search(r"^\s*contact:", clean, re.M) or re.search(r"[{,]\s*contact:\s*{", clean):
        contact = {}
        for key in ("zmp_x", "zmp_y"):
            m = re.search(key + r":\s*\[([^\]]*)\]", clean)
            if m:
                contact[key] = [_parse_scalar(v) for v in m.group(1).split(",")]
        m = re.search(r"friction:\s*([-+0-9.eE]+)", clean)
        if m:
            contact["friction"] = float(m.group(1))
        spec["constraints"] = {"contact": contact}
    return spec


class ProblemInfo:
    """What the figures need from the problem file named in solution.json."""

    def __init__(self, solution):
        self.path = None
        self.spec = None
        self.urdf = None
        if not solution:
            return
        self.path = solution.get("problem", {}).get("file")
        if not self.path or not os.path.isfile(self.path):
            if self.path:
                note("problem file %s not found (support polygon and URDF unknown)" % self.path)
            self.path = None
            return
        with open(self.path) as f:
            text = f.read()
        try:
            import yaml  # PyYAML, when installed
            self.spec = yaml.safe_load(text) or {}
        except ImportError:
            self.spec = _fallback_yaml(text)
        except Exception as e:  # a malformed file: sipline would not have planned it
            note("cannot parse %s: %s" % (self.path, e))
            self.spec = _fallback_yaml(text)
        urdf = (self.spec.get("robot") or {}).get("urdf")
        if isinstance(urdf, str):
            if urdf.lstrip().startswith("<"):
                self.urdf = urdf
            else:
                p = urdf if os.path.isabs(urdf) else os.path.join(os.path.dirname(self.path), urdf)
                self.urdf = os.path.normpath(p)

    def greville(self, num_control_points):
        """Greville abscissae u*_i = (u_{i+1} + ... + u_{i+K-1}) / (K - 1) in normalised time (the
        times the control points are drawn at), or None when the spline is unknown."""
        if not self.spec:
            return None
        sp = self.spec.get("spline") or {}
        try:
            k = int(sp.get("order", 5))
            m = int(sp.get("control_points", 14))
        except (TypeError, ValueError):
            return None
        if m != num_control_points or k < 1 or m < k:
            return None
        knots = sp.get("knots", "uniform")
        if isinstance(knots, list) and len(knots) == m + k:
            u = [float(v) for v in knots]
        else:
            u = [0.0] * k + [i / float(m - k + 1) for i in range(1, m - k + 1)] + [1.0] * k
        if k == 1:
            return [0.5 * (u[i] + u[i + 1]) for i in range(m)]
        return [sum(u[i + 1:i + k]) / (k - 1) for i in range(m)]

    def contact_frame(self):
        c = ((self.spec or {}).get("constraints") or {}).get("contact") or {}
        return c.get("frame"), ((self.spec or {}).get("robot") or {}).get("root")

    def contact(self):
        """(friction, x_min, x_max, y_min, y_max) or None without a contact constraint."""
        if not self.spec:
            return None
        c = (self.spec.get("constraints") or {}).get("contact")
        if c is None:
            return None
        c = c or {}
        zx = c.get("zmp_x", [-0.1, 0.1])
        zy = c.get("zmp_y", [-0.05, 0.05])
        return (float(c.get("friction", 0.7)), float(zx[0]), float(zx[1]), float(zy[0]), float(zy[1]))


def urdf_structure(urdf):
    """{child link: parent link} and {joint: type} of a URDF file or XML string, or ({}, {})."""
    import xml.etree.ElementTree as ET
    try:
        root = ET.fromstring(urdf) if urdf.lstrip().startswith("<") else ET.parse(urdf).getroot()
    except (OSError, ET.ParseError) as e:
        note("cannot read the URDF: %s" % e)
        return {}, {}
    parents, types = {}, {}
    for j in root.iter("joint"):
        p, c = j.find("parent"), j.find("child")
        if p is not None and c is not None:
            parents[c.get("link")] = p.get("link")
        types[j.get("name")] = j.get("type", "")
    return parents, types


def heuristic_parents(frames):
    """Parentage of HRP-2-style frame names (PREFIX_LINKk, BODY, r_sole, ...), or {}."""
    chains = {}
    for f in frames:
        m = re.match(r"^([A-Z]+)_LINK(\d+)$", f)
        if m:
            chains.setdefault(m.group(1), []).append(int(m.group(2)))
    if not chains:
        return {}
    parents = {}
    trunk = "CHEST_LINK%d" % max(chains["CHEST"]) if "CHEST" in chains else ("BODY" if "BODY" in frames else None)
    for limb, ks in chains.items():
        ks.sort()
        for a, b in zip(ks, ks[1:]):
            parents["%s_LINK%d" % (limb, b)] = "%s_LINK%d" % (limb, a)
        first = "%s_LINK%d" % (limb, ks[0])
        if limb in ("RLEG", "LLEG", "CHEST") and "BODY" in frames:
            parents[first] = "BODY"
        elif limb in ("RARM", "LARM", "HEAD") and trunk:
            parents[first] = trunk
    ends = {"r_sole": "RLEG", "l_sole": "LLEG", "r_hand": "RARM", "l_hand": "LARM", "head_top": "HEAD"}
    for frame, limb in ends.items():
        if frame in frames and limb in chains:
            parents[frame] = "%s_LINK%d" % (limb, max(chains[limb]))
    return {c: p for c, p in parents.items() if c in frames and p in frames}


def control_points(solution, problem):
    """{joint: (times, values)} of the solution's control points, or {} when unknown."""
    if not solution:
        return {}
    try:
        joints = solution["joints"]
        rows = solution["control_points"]
        duration = float(solution["duration"])
    except (KeyError, TypeError, ValueError):
        return {}
    if not rows or len(joints) != len(rows):
        return {}
    u = problem.greville(len(rows[0]))
    if not u:
        return {}
    return {j: ([duration * v for v in u], [float(p) for p in r]) for j, r in zip(joints, rows)}


# ---------------------------------------------------------------------------------------------
# Rows: units and true values

ROW_UNITS = {
    "torque": "N m", "torque_change": "N m/s", "friction": "N^2", "normal_force": "N",
    "zmp_x_min": "N m", "zmp_x_max": "N m", "zmp_y_min": "N m", "zmp_y_max": "N m",
    "hold_position": "m", "hold_rotation": "1", "frame_box": "m",
    "clearance": "m^2 (m: plane)",
}


def row_kind(name):
    return re.split(r"[\[.]", name, 1)[0]


def row_unit(name):
    return ROW_UNITS.get(row_kind(name), "row units")


def true_series(row, traj, problem):
    """(t, values, label) of a constraint row from trajectory.csv, or None."""
    kind = row_kind(row)
    m = re.match(r"^(\w+)\[([^\]]+)\](?:\.(\w+))?$", row)
    arg = m.group(2) if m else None
    comp = m.group(3) if m else None
    t = traj.t
    if kind == "torque" and traj.has("tau:" + arg):
        return t, traj.get("tau:" + arg), "true value (trajectory.csv)"
    if kind == "torque_change" and traj.has("tau:" + arg):
        tau = traj.get("tau:" + arg)
        d = []
        for k in range(len(t)):
            a, b = max(0, k - 1), min(len(t) - 1, k + 1)
            d.append((tau[b] - tau[a]) / (t[b] - t[a]))
        return t, d, "finite differences of tau (trajectory.csv)"
    if kind in ("hold_position", "hold_rotation") and traj.has("err:" + row):
        return t, traj.get("err:" + row), "true value (trajectory.csv)"
    if kind == "frame_box" and comp in ("x", "y", "z") and traj.has(comp + ":" + arg):
        return t, traj.get(comp + ":" + arg), "true value (trajectory.csv)"
    wrench = all(traj.has(c) for c in ("Fx", "Fy", "Fz", "Mx", "My"))
    contact = problem.contact() if problem else None
    if wrench and kind == "normal_force":
        return t, traj.get("Fz"), "true value (trajectory.csv)"
    if wrench and contact and kind in ("friction", "zmp_x_min", "zmp_x_max", "zmp_y_min", "zmp_y_max"):
        mu, x0, x1, y0, y1 = contact
        fx, fy, fz, mx, my = (traj.get(c) for c in ("Fx", "Fy", "Fz", "Mx", "My"))
        f = {
            "friction": lambda i: mu * mu * fz[i] ** 2 - fx[i] ** 2 - fy[i] ** 2,
            "zmp_x_min": lambda i: -my[i] - x0 * fz[i],
            "zmp_x_max": lambda i: x1 * fz[i] + my[i],
            "zmp_y_min": lambda i: mx[i] - y0 * fz[i],
            "zmp_y_max": lambda i: y1 * fz[i] - mx[i],
        }[kind]
        return t, [f(i) for i in range(len(t))], "from the ground wrench (trajectory.csv)"
    return None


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


def csv_rounding(t, f):
    """Per sample, a bound of the error that writing t and f(t) with 10 digits causes in f."""
    out = []
    for k in range(len(t)):
        a, b = max(0, k - 1), min(len(t) - 1, k + 1)
        slope = (f[b] - f[a]) / (t[b] - t[a]) if t[b] > t[a] else 0.0
        out.append(half_digit(f[k]) + abs(slope) * half_digit(t[k]))
    return out


def model_set(models, order, remainder):
    for m in models.get("models", []):
        if m.get("order") == order and m.get("remainder") == remainder:
            return m.get("intervals", [])
    return None


# ---------------------------------------------------------------------------------------------
# Figures. Each returns the file name it wrote; a missing input raises Skip.


class Skip(Exception):
    pass


COLORS = {5: "tab:orange", 10: "tab:blue"}


def save(fig, plt, out, name):
    path = os.path.join(out, name)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def fig1(ctx):
    plt, models = ctx.plt, ctx.models
    if not models:
        raise Skip("no models.json")
    row = models.get("row", "?")
    unit = row_unit(row)
    truth = true_series(row, ctx.traj, ctx.problem)
    sets = [(n, model_set(models, n, "rigorous")) for n in (5, 10)]
    sets = [(n, s) for n, s in sets if s]
    if not sets:
        raise Skip("models.json has no rigorous models")
    fig, axes = plt.subplots(2, len(sets), figsize=(6.5 * len(sets), 7.5), squeeze=False,
                             gridspec_kw={"height_ratios": [3, 2]})
    for col, (order, intervals) in enumerate(sets):
        ax, ax_err = axes[0][col], axes[1][col]
        if truth:
            ax.plot(truth[0], truth[1], color="black", lw=1.0, label=truth[2])
        else:
            for k, iv in enumerate(intervals):
                t0, t1 = number(iv["t"][0]), number(iv["t"][1])
                lo, hi = number(iv["sampled"][0]), number(iv["sampled"][1])
                ax.plot([t0, t1], [lo, lo], color="black", lw=0.8, label="sampled extrema" if k == 0 else None)
                ax.plot([t0, t1], [hi, hi], color="black", lw=0.8)
        max_rem = 0.0
        for k, iv in enumerate(intervals):
            t0, t1 = number(iv["t"][0]), number(iv["t"][1])
            c, h = number(iv["center"]), number(iv["half_width"])
            coef = [number(v) for v in iv["coefficients"]]
            r0, r1 = number(iv["remainder"][0]), number(iv["remainder"][1])
            max_rem = max(max_rem, r1 - r0)
            ts = [t0 + (t1 - t0) * i / 80.0 for i in range(81)]
            ps = [horner(coef, (t - c) / h) for t in ts]
            ax.fill_between(ts, [p + r0 for p in ps], [p + r1 for p in ps], color=COLORS[order], alpha=0.35,
                            lw=0, label="P(s) + R" if k == 0 else None)
            ax.plot(ts, ps, color=COLORS[order], lw=1.4, ls="--", label="order-%d polynomial P(s)" % order if k == 0 else None)
            ax.axvline(t0, color="0.85", lw=0.6, zorder=0)
            ax_err.fill_between([t0, t1], [r0, r0], [r1, r1], color=COLORS[order], alpha=0.3, lw=0,
                                label="remainder R" if k == 0 else None)
            if truth:
                et, ev = [], []
                for t, f in zip(truth[0], truth[1]):
                    if t0 <= t <= t1:
                        et.append(t)
                        ev.append(f - horner(coef, (t - c) / h))
                ax_err.plot(et, ev, ".", color="black", ms=2, label="f(t) - P(s(t))" if k == 0 else None)
        if truth and row_kind(row) != "torque_change":
            # trajectory.csv holds 10 significant digits of t and f: below that the error is CSV rounding.
            eps = csv_rounding(truth[0], truth[1])
            ax_err.fill_between(truth[0], [-e for e in eps], eps, color="0.8", alpha=0.5, lw=0,
                                label="CSV rounding (10 digits)")
        ax.set_title("%s, order %d, remainder rigorous\nmax width of R: %.2g %s" % (row, order, max_rem, unit))
        ax.set_xlabel("t [s]")
        ax.set_ylabel("%s [%s]" % (row, unit))
        ax.legend(fontsize=8, loc="best")
        ax_err.set_title("model error and remainder, order %d" % order, fontsize=10)
        ax_err.set_xlabel("t [s]")
        ax_err.set_ylabel("f - P [%s]" % unit)
        ax_err.ticklabel_format(axis="y", style="sci", scilimits=(-2, 3))
        ax_err.legend(fontsize=8, loc="best")
    fig.suptitle("Taylor models of %s per interval (paper, Fig. 1)" % row)
    fig.tight_layout()
    return save(fig, plt, ctx.out, "fig1_torque_enclosure.png")


def fig2(ctx):
    plt, models = ctx.plt, ctx.models
    if not models:
        raise Skip("no models.json")
    row = models.get("row", "?")
    unit = row_unit(row)
    variants = [(5, "none"), (5, "rigorous"), (10, "none"), (10, "rigorous")]
    sets = [(n, r, model_set(models, n, r)) for n, r in variants]
    sets = [(n, r, s) for n, r, s in sets if s]
    if not sets:
        raise Skip("models.json has no models")
    ref = sets[0][2]
    truth = true_series(row, ctx.traj, ctx.problem)
    fig, (ax, ax_o) = plt.subplots(2, 1, figsize=(11, 8), gridspec_kw={"height_ratios": [3, 2]})
    if truth:
        ax.plot(truth[0], truth[1], color="0.6", lw=0.8, label="continuous (trajectory.csv)")
    width = None
    missed = False
    for v, (order, rem, intervals) in enumerate(sets):
        for k, iv in enumerate(intervals):
            t0, t1 = number(iv["t"][0]), number(iv["t"][1])
            w = (t1 - t0) / (len(sets) + 2)
            width = w
            x = t0 + (v + 1.5) * w
            lo, hi = number(iv["enclosure"][0]), number(iv["enclosure"][1])
            slo, shi = number(iv["sampled"][0]), number(iv["sampled"][1])
            style = dict(color=COLORS[order], alpha=0.9 if rem == "rigorous" else 0.45,
                         hatch=None if rem == "rigorous" else "///", edgecolor=COLORS[order])
            ax.bar(x, hi - lo, bottom=lo, width=0.8 * w, label="order %d, remainder %s" % (order, rem) if k == 0 else None,
                   **style)
            if lo > slo or hi < shi:
                missed = True
                ax.plot([x], [hi if hi < shi else lo], "x", color="red", ms=7, mew=2)
            over = (hi - lo) / (shi - slo) - 1.0 if shi > slo else float("nan")
            if finite(over):
                ax_o.bar(x, max(over, 1e-12), width=0.8 * w, **style)
    for k, iv in enumerate(ref):
        t0, t1 = number(iv["t"][0]), number(iv["t"][1])
        slo, shi = number(iv["sampled"][0]), number(iv["sampled"][1])
        ax.plot([t0, t1], [slo, slo], color="black", lw=1.2, label="true extrema (sampled)" if k == 0 else None)
        ax.plot([t0, t1], [shi, shi], color="black", lw=1.2)
        for a in (ax, ax_o):
            a.axvline(t0, color="0.85", lw=0.6, zorder=0)
    if missed:
        ax.plot([], [], "x", color="red", mew=2, label="enclosure misses a sampled value")
    ends = [number(v) for _, _, s in sets for iv in s for v in iv["enclosure"] + iv["sampled"]]
    ends = [v for v in ends if finite(v)]
    if ends:  # bars set sticky edges: make room for every bar explicitly
        pad = 0.05 * (max(ends) - min(ends) or 1.0)
        ax.set_ylim(min(ends) - pad, max(ends) + pad)
    ax.set_title("Per-interval enclosures of %s (paper, Fig. 2)" % row)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("%s [%s]" % (row, unit))
    ax.legend(fontsize=8, loc="best")
    ax_o.set_yscale("log")
    ax_o.set_title("overestimation width(enclosure) / width(sampled range) - 1 (values below 1e-12 drawn at 1e-12)", fontsize=10)
    ax_o.set_xlabel("t [s]")
    ax_o.set_ylabel("relative overestimation [1]")
    fig.tight_layout()
    return save(fig, plt, ctx.out, "fig2_interval_extrema.png")


def grid_axes(plt, n, title):
    cols = min(6, max(1, n))
    rows = (n + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(3.1 * cols, 2.3 * rows + 0.8), squeeze=False, sharex=True)
    flat = [a for r in axes for a in r]
    for a in flat[n:]:
        a.axis("off")
    fig.suptitle(title)
    return fig, flat, cols


def joint_unit(ctx, joint, rad, m):
    return m if ctx.joint_types.get(joint) == "prismatic" else rad


def joint_grid(ctx, prefix, kind, title, units, name, boxes_kind=None):
    """One small panel per joint: the curve, its certified boxes, its limits. A limit far from the
    curve would flatten it: such a limit is written in the panel's title (with the share of it
    that the motion uses) instead of drawn."""
    traj, plt = ctx.traj, ctx.plt
    joints = traj.names(prefix)
    if not joints:
        raise Skip("trajectory.csv has no %s: columns" % prefix)
    fig, axes, cols = grid_axes(plt, len(joints), title)
    for i, j in enumerate(joints):
        ax = axes[i]
        values = traj.get(prefix + ":" + j)
        lo_d, hi_d = min(values), max(values)
        if boxes_kind:
            for (t0, t1, lo, hi, status) in ctx.cert.per_interval(boxes_kind, "%s[%s]" % (boxes_kind, j)):
                if finite(lo) and finite(hi):
                    ax.fill_between([t0, t1], [lo, lo], [hi, hi], color="tab:green" if status == "proven" else "tab:red",
                                    alpha=0.25, lw=0)
                    lo_d, hi_d = min(lo_d, lo), max(hi_d, hi)
        ax.plot(traj.t, values, color="tab:blue", lw=1.1)
        cp = ctx.control_points.get(j) if prefix == "q" else None
        if cp:
            ts, ps = cp
            ax.plot(ts, ps, "o-", color="0.45", ms=2.5, lw=0.5)
            lo_d, hi_d = min(lo_d, min(ps)), max(hi_d, max(ps))
        pad = max(0.15 * (hi_d - lo_d), 1e-3 * max(abs(lo_d), abs(hi_d)), 1e-9)
        view = [lo_d - pad, hi_d + pad]
        b = ctx.cert.bounds(kind, "%s[%s]" % (kind.split("_")[0], j)) if kind else None
        far = []
        if b:
            span = view[1] - view[0]
            for v in b:
                if not finite(v):
                    continue
                if view[0] - 1.5 * span <= v <= view[1] + 1.5 * span:
                    ax.axhline(v, color="tab:red", ls="--", lw=0.9)
                    view = [min(view[0], v - 0.05 * span), max(view[1], v + 0.05 * span)]
                else:
                    far.append(v)
        ax.set_ylim(*view)
        label = j
        if b and far:
            used = max(abs(v) for v in values) / max(abs(v) for v in b if finite(v))
            if finite(b[0]) and finite(b[1]) and abs(b[0] + b[1]) <= 1e-9 * abs(b[1]):
                label += "\nlimit ±%.3g, peak %.0f%%" % (b[1], 100 * used)
            else:
                label += "\nlimits [%s]" % ", ".join("%.3g" % v for v in b)
        ax.set_title(label, fontsize=7.5)
        ax.tick_params(labelsize=7)
        if i % cols == 0:
            ax.set_ylabel("[%s]" % joint_unit(ctx, j, *units), fontsize=8)
        if i >= len(joints) - cols:
            ax.set_xlabel("t [s]", fontsize=8)
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch
    handles = [Line2D([], [], color="tab:blue", lw=1.1, label="%s(t)" % prefix),
               Line2D([], [], color="tab:red", ls="--", lw=0.9, label="limit (drawn when near, else in the title)")]
    if prefix == "q" and ctx.control_points:
        handles.append(Line2D([], [], color="0.45", marker="o", ms=2.5, lw=0.5,
                              label="control points (at Greville abscissae)"))
    if boxes_kind:
        handles.append(Patch(color="tab:green", alpha=0.25, label="certified enclosure per interval"))
    fig.legend(handles=handles, loc="upper right", fontsize=8)
    # Fixed spacing: tight_layout over ~30 axes costs seconds.
    fig.subplots_adjust(left=0.05, right=0.98, bottom=0.06, top=0.88, wspace=0.32, hspace=0.6)
    return save(fig, plt, ctx.out, name)


def joints_fig(ctx):
    return joint_grid(ctx, "q", "position_limit", "Joint positions q(t) with their limits (dashed; certified by the convex hull)",
                      ("rad", "m"), "joints.png")


def velocities_fig(ctx):
    return joint_grid(ctx, "qd", "velocity_limit", "Joint velocities q'(t) with their limits (dashed)",
                      ("rad/s", "m/s"), "joint_velocities.png")


def torques_fig(ctx):
    return joint_grid(ctx, "tau", "torque", "Joint torques tau(t), certified per-interval enclosures and effort limits",
                      ("N m", "N"), "torques.png", boxes_kind="torque")


def zmp_fig(ctx):
    traj, plt = ctx.traj, ctx.plt
    if not (traj.has("zmp_x") and traj.has("zmp_y")):
        raise Skip("trajectory.csv has no zmp_x, zmp_y columns")
    contact = ctx.problem.contact() if ctx.problem.spec else None
    if ctx.problem.spec is not None and contact is None:
        raise Skip("the problem has no contact constraint (no support polygon, ZMP not meaningful)")
    zx, zy, t = traj.get("zmp_x"), traj.get("zmp_y"), traj.t
    fig, (ax, ax_t) = plt.subplots(1, 2, figsize=(12, 5), gridspec_kw={"width_ratios": [1, 1.3]})
    if contact:
        _, x0, x1, y0, y1 = contact
        ax.fill([x0, x1, x1, x0], [y0, y0, y1, y1], color="tab:green", alpha=0.15, label="support polygon")
        ax.plot([x0, x1, x1, x0, x0], [y0, y0, y1, y1, y0], color="tab:green", lw=1.2)
    sc = ax.scatter(zx, zy, c=t, cmap="viridis", s=6, label="ZMP")
    fig.colorbar(sc, ax=ax, label="t [s]")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("zmp_x [m] (sole frame)")
    ax.set_ylabel("zmp_y [m] (sole frame)")
    proven, n = ctx.cert.status_count(("zmp_x_min", "zmp_x_max", "zmp_y_min", "zmp_y_max"))
    ax.set_title("ZMP path" + (" (%d/%d ZMP checks proven)" % (proven, n) if n else ""))
    ax.legend(fontsize=8, loc="best")
    ax_t.plot(t, zx, label="zmp_x", color="tab:blue")
    ax_t.plot(t, zy, label="zmp_y", color="tab:orange")
    if contact:
        for v, c in ((x0, "tab:blue"), (x1, "tab:blue"), (y0, "tab:orange"), (y1, "tab:orange")):
            ax_t.axhline(v, color=c, ls="--", lw=0.9)
    ax_t.set_xlabel("t [s]")
    ax_t.set_ylabel("ZMP [m] (sole frame)")
    ax_t.set_title("ZMP over time, bounds dashed")
    ax_t.legend(fontsize=8)
    fig.tight_layout()
    return save(fig, plt, ctx.out, "zmp.png")


def hold_fig(ctx):
    traj, plt = ctx.traj, ctx.plt
    errs = traj.names("err")
    if not errs:
        raise Skip("trajectory.csv has no err: columns (no held pose)")
    groups = [("hold_position", "position error [mm]", 1e3), ("hold_rotation", "rotation matrix error [1]", 1.0)]
    groups = [(k, y, s, [e for e in errs if row_kind(e) == k]) for k, y, s in groups]
    groups = [g for g in groups if g[3]]
    fig, axes = plt.subplots(len(groups), 1, figsize=(12, 3.6 * len(groups) + 0.6), squeeze=False, sharex=True)
    for ax, (kind, ylabel, scale, names) in zip([a[0] for a in axes], groups):
        tol = None
        certified = {}
        for name in names:
            b = ctx.cert.bounds(kind, name)
            if b and finite(b[1]):
                tol = b[1]
            for (t0, t1, lo, hi, status) in ctx.cert.per_interval(kind, name):
                m = max(abs(lo), abs(hi))
                if finite(m):
                    certified[(t0, t1)] = max(certified.get((t0, t1), 0.0), m)
        for k, ((t0, t1), m) in enumerate(sorted(certified.items())):
            ax.fill_between([t0, t1], [-m * scale] * 2, [m * scale] * 2, color="tab:green", alpha=0.18, lw=0,
                            label="certified bound (all components)" if k == 0 else None)
        for name in names:
            ax.plot(traj.t, [v * scale for v in traj.get("err:" + name)], lw=1.0, label=name.split(".")[-1])
        if tol is not None:
            for k, v in enumerate((-tol, tol)):
                ax.axhline(v * scale, color="tab:red", ls="--", lw=1.0, label="tolerance" if k == 0 else None)
        frame = re.sub(r"^\w+\[([^\]]+)\].*$", r"\1", names[0])
        what = "position p(t) - p(0)" if kind == "hold_position" else "rotation: entries ab of R(t) - R(0)"
        ax.set_title("%s of %s" % (what, frame))
        ax.set_ylabel(ylabel)
        ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
        ax.ticklabel_format(axis="y", style="sci", scilimits=(-3, 3))
    axes[-1][0].set_xlabel("t [s]")
    fig.suptitle("Held pose error with its certified tolerance")
    fig.tight_layout()
    return save(fig, plt, ctx.out, "hold_pose_error.png")


def stick_data(ctx):
    traj = ctx.traj
    frames = traj.frames()
    if not frames:
        raise Skip("trajectory.csv has no frame positions (x:, y:, z: columns)")
    parents = {}
    how = "points only (unknown model)"
    if ctx.urdf_parents:
        parents = {c: p for c, p in ctx.urdf_parents.items() if c in frames and p in frames}
        how = "links from the URDF"
    if not parents:
        parents = heuristic_parents(frames)
        if parents:
            how = "links by name"
    n = len(traj.t)
    picks = sorted({int(round(k * (n - 1) / 5.0)) for k in range(6)})
    xs = {f: traj.get("x:" + f) for f in frames}
    ys = {f: traj.get("y:" + f) for f in frames}
    zs = {f: traj.get("z:" + f) for f in frames}
    allx = [v for f in frames for v in xs[f]]
    ally = [v for f in frames for v in ys[f]]
    allz = [v for f in frames for v in zs[f]]
    centre = [(min(a) + max(a)) / 2 for a in (allx, ally, allz)]
    half = max(max(a) - min(a) for a in (allx, ally, allz)) / 2 * 1.05 or 0.5
    return frames, parents, how, picks, xs, ys, zs, centre, half


def limb_color(name):
    if name.startswith(("L", "l_")):
        return "tab:blue"
    if name.startswith(("R", "r_")):
        return "tab:red"
    return "0.25"


def draw_support(ax, ctx):
    """The support polygon at z = 0 when the contact frame is the root frame (the plotted frame)."""
    contact = ctx.problem.contact()
    frame, root = ctx.problem.contact_frame()
    if contact and frame and frame == root:
        _, x0, x1, y0, y1 = contact
        ax.plot([x0, x1, x1, x0, x0], [y0, y0, y1, y1, y0], [0, 0, 0, 0, 0], color="tab:green", lw=1.2)


def draw_contacts(ax, ctx, k, xs, ys, zs):
    """The contacts in place at sample k: a green square at each extra contact's frame origin
    (`contacts:`, while its window holds) and at the root's contact frame."""
    T = ctx.traj.t[-1] if ctx.traj.t else 1.0
    tk = ctx.traj.t[k]
    marked = []
    frame, _ = ctx.problem.contact_frame()
    if frame and frame in xs:
        marked.append(frame)
    for _, f, windows, _, _, _, _ in extra_contacts(ctx):
        if f in xs and any(a * T - 1e-12 <= tk <= b * T + 1e-12 for a, b in windows):
            marked.append(f)
    if marked:
        ax.scatter([xs[f][k] for f in marked], [ys[f][k] for f in marked], [zs[f][k] for f in marked],
                   marker="s", s=40, color="tab:green", depthshade=False)


def draw_robot(ax, frames, parents, k, xs, ys, zs, alpha=1.0, color=None):
    for c, p in parents.items():
        ax.plot([xs[p][k], xs[c][k]], [ys[p][k], ys[c][k]], [zs[p][k], zs[c][k]],
                color=color or limb_color(c), lw=2.0, alpha=alpha)
    ax.scatter([xs[f][k] for f in frames], [ys[f][k] for f in frames], [zs[f][k] for f in frames],
               s=6, color=color or "black", alpha=alpha, depthshade=False)


def setup_3d(ax, centre, half):
    ax.set_xlim(centre[0] - half, centre[0] + half)
    ax.set_ylim(centre[1] - half, centre[1] + half)
    ax.set_zlim(centre[2] - half, centre[2] + half)
    try:
        ax.set_box_aspect((1, 1, 1), zoom=1.2)
    except TypeError:  # matplotlib < 3.6: no zoom
        ax.set_box_aspect((1, 1, 1))
    except AttributeError:
        pass
    ax.set_xlabel("x [m]", fontsize=8)
    ax.set_ylabel("y [m]", fontsize=8)
    ax.set_zlabel("z [m]", fontsize=8)
    ax.tick_params(labelsize=6)
    ax.view_init(elev=12, azim=-60)
    try:
        ax.set_proj_type("ortho")
    except (AttributeError, ValueError):
        pass



# ---------------------------------------------------------------------------------------------
# Collision geometry (collisions.json; sphere centres from trajectory.csv's cx:/cy:/cz: columns)


def sphere_mesh(c, r, n=10):
    us = [2 * math.pi * i / n for i in range(n + 1)]
    vs = [math.pi * j / (n // 2) for j in range(n // 2 + 1)]
    x = [[c[0] + r * math.cos(u) * math.sin(v) for u in us] for v in vs]
    y = [[c[1] + r * math.sin(u) * math.sin(v) for u in us] for v in vs]
    z = [[c[2] + r * math.cos(v) for u in us] for v in vs]
    return x, y, z


def draw_wire_sphere(ax, c, r, color, alpha, lw=0.4, n=10):
    import numpy  # matplotlib's own dependency
    x, y, z = (numpy.array(v) for v in sphere_mesh(c, r, n))
    ax.plot_wireframe(x, y, z, color=color, alpha=alpha, linewidth=lw)


def box_edges(centre, half, rot):
    """The 12 edges of a box (centre, half-extents, rotation rows) as point pairs."""
    corners = {}
    for sx in (-1, 1):
        for sy in (-1, 1):
            for sz in (-1, 1):
                local = (sx * half[0], sy * half[1], sz * half[2])
                corners[(sx, sy, sz)] = [centre[i] + sum(rot[i][j] * local[j] for j in range(3)) for i in range(3)]
    edges = []
    for a, pa in corners.items():
        for b, pb in corners.items():
            if a < b and sum(x != y for x, y in zip(a, b)) == 1:
                edges.append((pa, pb))
    return edges


def draw_obstacles(ax, coll, centre, half):
    """Obstacles of collisions.json in a 3D axis (a plane as a square patch of the view's size)."""
    for o in coll.get("obstacles", []):
        t = o.get("type")
        if t == "sphere":
            draw_wire_sphere(ax, o["centre"], number(o["radius"]), "tab:purple", 0.5, n=14)
        elif t == "capsule":
            a, b, r = o["a"], o["b"], number(o["radius"])
            d = [b[i] - a[i] for i in range(3)]
            length = math.sqrt(sum(v * v for v in d)) or 1.0
            u = [v / length for v in d]
            # Two unit vectors normal to the axis.
            helper = [1.0, 0.0, 0.0] if abs(u[0]) < 0.9 else [0.0, 1.0, 0.0]
            n1 = [u[1] * helper[2] - u[2] * helper[1], u[2] * helper[0] - u[0] * helper[2],
                  u[0] * helper[1] - u[1] * helper[0]]
            l1 = math.sqrt(sum(v * v for v in n1))
            n1 = [v / l1 for v in n1]
            n2 = [u[1] * n1[2] - u[2] * n1[1], u[2] * n1[0] - u[0] * n1[2], u[0] * n1[1] - u[1] * n1[0]]
            for k in range(12):
                ang = 2 * math.pi * k / 12
                off = [r * (math.cos(ang) * n1[i] + math.sin(ang) * n2[i]) for i in range(3)]
                ax.plot([a[0] + off[0], b[0] + off[0]], [a[1] + off[1], b[1] + off[1]],
                        [a[2] + off[2], b[2] + off[2]], color="tab:purple", lw=0.6, alpha=0.6)
            for e in (a, b):
                draw_wire_sphere(ax, e, r, "tab:purple", 0.35, n=10)
        elif t == "box":
            for pa, pb in box_edges(o["centre"], o["half_extents"], o["rotation"]):
                ax.plot([pa[0], pb[0]], [pa[1], pb[1]], [pa[2], pb[2]], color="tab:purple", lw=1.0, alpha=0.8)
        elif t == "plane":
            p, n = o["point"], o["normal"]
            helper = [1.0, 0.0, 0.0] if abs(n[0]) < 0.9 else [0.0, 1.0, 0.0]
            e1 = [n[1] * helper[2] - n[2] * helper[1], n[2] * helper[0] - n[0] * helper[2],
                  n[0] * helper[1] - n[1] * helper[0]]
            l1 = math.sqrt(sum(v * v for v in e1))
            e1 = [v / l1 for v in e1]
            e2 = [n[1] * e1[2] - n[2] * e1[1], n[2] * e1[0] - n[0] * e1[2], n[0] * e1[1] - n[1] * e1[0]]
            sq = [(-1, -1), (1, -1), (1, 1), (-1, 1), (-1, -1)]
            pts = [[p[i] + half * (a * e1[i] + b * e2[i]) for i in range(3)] for a, b in sq]
            ax.plot([q[0] for q in pts], [q[1] for q in pts], [q[2] for q in pts], color="tab:purple", lw=1.0,
                    alpha=0.6)


def draw_spheres(ax, coll, traj, k):
    """The covering spheres of the collision pairs at sample k (their centres from trajectory.csv)."""
    for s in coll.get("spheres", []):
        name = s["name"]
        if not all(traj.has(a + ":" + name) for a in ("cx", "cy", "cz")):
            continue
        c = [traj.get(a + ":" + name)[k] for a in ("cx", "cy", "cz")]
        draw_wire_sphere(ax, c, number(s["radius"]), "tab:orange", 0.35, lw=0.3, n=8)


def stick_fig(ctx):
    plt = ctx.plt
    frames, parents, how, picks, xs, ys, zs, centre, half = stick_data(ctx)
    fig = plt.figure(figsize=(15, 9.5))
    for i, k in enumerate(picks):
        ax = fig.add_subplot(2, 3, i + 1, projection="3d")
        for f in frames:  # faint traces of the end frames over the whole motion
            if f not in parents.values() and parents:
                ax.plot(xs[f], ys[f], zs[f], color=limb_color(f), lw=0.6, alpha=0.35)
        draw_robot(ax, frames, parents, k, xs, ys, zs)
        draw_support(ax, ctx)
        draw_contacts(ax, ctx, k, xs, ys, zs)
        if ctx.collisions:
            draw_obstacles(ax, ctx.collisions, centre, half)
            draw_spheres(ax, ctx.collisions, ctx.traj, k)
        setup_3d(ax, centre, half)
        ax.set_title("t = %.3f s" % ctx.traj.t[k], fontsize=10)
    extra = "; obstacles purple, covering spheres orange" if ctx.collisions else ""
    if extra_contacts(ctx):
        extra += "; contacts in place green squares"
    fig.suptitle("The motion at %d instants (frame origins in the root frame; %s; left blue, right red%s)"
                 % (len(picks), how, extra))
    fig.tight_layout()
    return save(fig, plt, ctx.out, "stick_figure.png")


def stick_overlay_fig(ctx):
    """9 instants overlaid, coloured by time: a 3D view, the side view (x-z) and the front view
    (y-z), with the paths of the end frames (feet, hands, head) over the whole motion."""
    plt, matplotlib = ctx.plt, ctx.matplotlib
    frames, parents, how, picks, xs, ys, zs, centre, half = stick_data(ctx)
    if not parents:
        raise Skip("no links between frames (unknown model): see stick_figure.png")
    n = len(ctx.traj.t)
    picks = sorted({int(round(k * (n - 1) / 8.0)) for k in range(9)})
    cmap = matplotlib.colormaps["viridis"] if hasattr(matplotlib, "colormaps") else plt.get_cmap("viridis")
    t_end = ctx.traj.t[-1] or 1.0
    leaves = [f for f in frames if f in parents and f not in parents.values()]
    fig = plt.figure(figsize=(16, 6.2))
    ax = fig.add_subplot(1, 3, 1, projection="3d")
    for k in picks:
        draw_robot(ax, frames, parents, k, xs, ys, zs, alpha=0.75, color=cmap(ctx.traj.t[k] / t_end))
    draw_support(ax, ctx)
    if ctx.collisions:
        draw_obstacles(ax, ctx.collisions, centre, half)
    setup_3d(ax, centre, half)
    ax.set_title("3D view", fontsize=10)
    for col, (h, hname, hd) in enumerate(((xs, "x", 0), (ys, "y", 1))):
        a2 = fig.add_subplot(1, 3, 2 + col)
        for k in picks:
            c = cmap(ctx.traj.t[k] / t_end)
            for ch, pa in parents.items():
                a2.plot([h[pa][k], h[ch][k]], [zs[pa][k], zs[ch][k]], color=c, lw=1.6, alpha=0.8)
        for f in leaves:
            a2.plot(h[f], zs[f], color="tab:red", lw=0.9, alpha=0.8,
                    label="paths of the end frames" if f == leaves[0] else None)
        a2.set_aspect("equal", adjustable="datalim")
        a2.set_xlabel("%s [m]" % hname)
        a2.set_ylabel("z [m]")
        a2.set_title("side view (x-z)" if hd == 0 else "front view (y-z)", fontsize=10)
        a2.grid(True, lw=0.3)
        if leaves and col == 0:
            a2.legend(fontsize=8, loc="lower right")
    sm = matplotlib.cm.ScalarMappable(cmap=cmap, norm=matplotlib.colors.Normalize(0, t_end))
    fig.colorbar(sm, ax=fig.axes, shrink=0.8, label="t [s]")
    fig.suptitle("The motion, %d instants overlaid (frame origins in the root frame; %s)" % (len(picks), how))
    return save(fig, plt, ctx.out, "stick_overlay.png")


def overview_fig(ctx):
    """One picture of the plan: the motion (side view, 9 instants) and the models.json row with
    its certified per-interval enclosures and the order-10 polynomial +/- remainder."""
    plt, matplotlib = ctx.plt, ctx.matplotlib
    if not ctx.models:
        raise Skip("no models.json")
    frames, parents, how, picks, xs, ys, zs, centre, half = stick_data(ctx)
    if not parents:
        raise Skip("no links between frames (unknown model)")
    row = ctx.models.get("row", "?")
    kind, unit = row_kind(row), row_unit(row)
    truth = true_series(row, ctx.traj, ctx.problem)
    n = len(ctx.traj.t)
    picks = sorted({int(round(k * (n - 1) / 8.0)) for k in range(9)})
    cmap = matplotlib.colormaps["viridis"] if hasattr(matplotlib, "colormaps") else plt.get_cmap("viridis")
    t_end = ctx.traj.t[-1] or 1.0
    fig, (ax, ax_r) = plt.subplots(1, 2, figsize=(13, 5.2), gridspec_kw={"width_ratios": [1, 1.6]})
    for k in picks:
        c = cmap(ctx.traj.t[k] / t_end)
        for ch, pa in parents.items():
            ax.plot([xs[pa][k], xs[ch][k]], [zs[pa][k], zs[ch][k]], color=c, lw=1.6, alpha=0.8)
    for f in [f for f in frames if f in parents and f not in parents.values()]:
        ax.plot(xs[f], zs[f], color="tab:red", lw=0.9)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("z [m]")
    ax.set_title("the motion, side view (colour: time, red: end-frame paths)", fontsize=10)
    ax.grid(True, lw=0.3)
    sm = matplotlib.cm.ScalarMappable(cmap=cmap, norm=matplotlib.colors.Normalize(0, t_end))
    fig.colorbar(sm, ax=ax, shrink=0.8, label="t [s]")
    boxes = ctx.cert.per_interval(kind, row)
    for k, (t0, t1, lo, hi, status) in enumerate(boxes):
        if finite(lo) and finite(hi):
            ax_r.fill_between([t0, t1], [lo, lo], [hi, hi], color="tab:green" if status == "proven" else "tab:red",
                              alpha=0.25, lw=0, label="certified enclosure per interval" if k == 0 else None)
    if truth:
        ax_r.plot(truth[0], truth[1], color="black", lw=2.2, alpha=0.6, label="true value")
    intervals = model_set(ctx.models, 10, "rigorous") or []
    rem = max([number(iv["remainder"][1]) - number(iv["remainder"][0]) for iv in intervals] or [0.0])
    for k, iv in enumerate(intervals):
        t0, t1 = number(iv["t"][0]), number(iv["t"][1])
        c, h = number(iv["center"]), number(iv["half_width"])
        coef = [number(v) for v in iv["coefficients"]]
        ts = [t0 + (t1 - t0) * i / 60.0 for i in range(61)]
        ax_r.plot(ts, [horner(coef, (t - c) / h) for t in ts], color=COLORS[10], lw=1.1, ls="--",
                  label="order-10 Taylor polynomial (remainder width <= %.2g %s)" % (rem, unit) if k == 0 else None)
    ax_r.set_xlabel("t [s]")
    ax_r.set_ylabel("%s [%s]" % (row, unit))
    proven, total = ctx.cert.status_count(set(e.get("kind") for e in ctx.cert.entries))
    ax_r.set_title("%s: enclosures on every interval%s" % (row, " (certificate: %d/%d proven)" % (proven, total) if total else ""),
                   fontsize=10)
    ax_r.legend(fontsize=8, loc="best")
    fig.tight_layout()
    return save(fig, plt, ctx.out, "kick_overview.png")


def clearance_fig(ctx):
    """Each collision pair over time: the least of its clearance rows g (the sampled value) with the
    certified enclosure of that least value per interval ([min of lowers, min of uppers] over the
    pair's rows) and the witnesses of violated entries; beside it the true gap of the covering
    surfaces (trajectory.csv) against the pair's minimum clearance."""
    plt, traj = ctx.plt, ctx.traj
    if not ctx.collisions or not ctx.collisions.get("pairs"):
        return None  # no collision rows: nothing to show (not a skipped figure)
    pairs = [p for p in ctx.collisions["pairs"] if traj.has("g:%s|%s" % (p["a"], p["b"]))]
    if not pairs:
        raise Skip("trajectory.csv has no g: columns of the collision pairs")
    by_name = {}
    for e in ctx.cert.of_kind("clearance"):
        by_name.setdefault(e.get("constraint"), []).append(e)
    fig, axes = plt.subplots(len(pairs), 2, figsize=(14, 2.9 * len(pairs) + 0.8), squeeze=False, sharex=True)
    for (ax, ax_gap), p in zip(axes, pairs):
        key = "%s|%s" % (p["a"], p["b"])
        rows = set(p.get("rows", []))
        boxes = {}
        witnesses = []
        for name in rows:
            for e in by_name.get(name, []):
                t = e.get("t", [0, 0])
                enc = e.get("enclosure", [None, None])
                k = (number(t[0]), number(t[1]))
                lo, hi = number(enc[0]), number(enc[1])
                st = e.get("status", "")
                old = boxes.get(k)
                rank = {"violated": 2, "undecided": 1}.get(st, 0)
                if old is None:
                    boxes[k] = [lo, hi, rank]
                else:
                    old[0], old[1], old[2] = min(old[0], lo), min(old[1], hi), max(old[2], rank)
                w = e.get("witness")
                if st == "violated" and w:
                    witnesses.append((number(w.get("t")), number(w.get("value")), number(w.get("depth", float("nan")))))
        colours = {0: "tab:green", 1: "tab:orange", 2: "tab:red"}
        seen = set()
        for (t0, t1), (lo, hi, rank) in sorted(boxes.items()):
            if finite(lo) and finite(hi):
                label = {0: "certified enclosure (proven)", 1: "enclosure (undecided)",
                         2: "enclosure (violated)"}[rank]
                ax.fill_between([t0, t1], [lo, lo], [hi, hi], color=colours[rank], alpha=0.22, lw=0,
                                label=label if rank not in seen else None)
                seen.add(rank)
        ax.plot(traj.t, traj.get("g:" + key), color="black", lw=1.2, label="least g of the pair's rows (sampled)")
        ax.axhline(0.0, color="tab:red", ls="--", lw=1.0, label="g = 0")
        if witnesses:
            ax.plot([w[0] for w in witnesses], [w[1] for w in witnesses], "x", color="tab:red", ms=6,
                    label="witnesses of violation")
        ax.set_title("%s – %s: %d rows" % (p["a"], p["b"], len(rows)), fontsize=10)
        ax.set_ylabel("g [m^2, m: plane, box]")
        ax.legend(fontsize=7, loc="best")
        ax.ticklabel_format(axis="y", style="sci", scilimits=(-3, 3))
        if traj.has("gap:" + key):
            ax_gap.plot(traj.t, traj.get("gap:" + key), color="tab:blue", lw=1.2,
                        label="least gap of the covering surfaces")
            ax_gap.axhline(number(p.get("clearance", 0.0)), color="tab:red", ls="--", lw=1.0,
                           label="minimum clearance %.3g m" % number(p.get("clearance", 0.0)))
            deepest = [w for w in witnesses if finite(w[2])]
            if deepest:
                w = max(deepest, key=lambda w: w[2])
                ax_gap.set_title("deepest witness: t = %.3f s, %.1f mm inside the clearance" % (w[0], 1e3 * w[2]),
                                 fontsize=9)
            ax_gap.set_ylabel("gap [m]")
            ax_gap.legend(fontsize=7, loc="best")
    for a in axes[-1]:
        a.set_xlabel("t [s]")
    fig.suptitle("Collision pairs: clearance rows with their certified enclosures, and the true gap")
    fig.tight_layout()
    return save(fig, plt, ctx.out, "clearance.png")


# ---------------------------------------------------------------------------------------------
# Contacts (docs/method.md, section 7): the root's wrench (Fx..Mz, zmp_x/y) and each extra
# contact's (w:FRAME.Fx..), with the certificate's per-interval enclosures.


def friction_model(spec):
    """(model, sides) of a contact's mapping (`constraints.contact`, or `planar` / `point` of a
    `contacts:` entry): ("cone", 0) or ("pyramid", pyramid_sides)."""
    if str(spec.get("friction_model", "cone")) != "pyramid":
        return ("cone", 0)
    return ("pyramid", int(spec.get("pyramid_sides", 4)))


def pyramid_friction(ctx, contact, mu):
    """The mu of a contact's friction pyramid: its coefficient, or the least of its range where
    the problem gives one (`uncertain.friction`), as sipline's rows take it."""
    for r in (((ctx.problem.spec or {}).get("uncertain") or {}).get("friction") or []):
        if isinstance(r, dict) and r.get("contact") == contact:
            m = r.get("mu")
            return float(m[0]) if isinstance(m, list) else float(m)
    return mu


def extra_contacts(ctx):
    """[(name, frame, [(start, end)], mu, polygon or None, min_normal_force, (model, sides))] of
    the problem's `contacts:` list, one per entry, in the file's order. The name is the one of
    its rows and trajectory columns: the frame, or FRAME@START when the frame has several
    windows; (model, sides) its friction model (friction_model)."""
    entries = [c for c in ((ctx.problem.spec or {}).get("contacts") or []) if isinstance(c, dict) and "frame" in c]
    count = {}
    for c in entries:
        count[c["frame"]] = count.get(c["frame"], 0) + 1
    columns = {n[2:-3] for n in ctx.traj.columns if n.startswith("w:") and n.endswith(".Fz")}
    out = []
    for c in entries:
        f = c["frame"]
        kind = c.get("planar") if isinstance(c.get("planar"), dict) else c.get("point") or {}
        poly = [[float(v[0]), float(v[1])] for v in kind.get("polygon", [])] if "planar" in c else None
        w = [float(v) for v in c.get("window", [0, 1])]
        name = f
        if count[f] > 1:  # the column whose @START is this window's start
            name = next((n for n in columns if n.startswith(f + "@") and abs(float(n[len(f) + 1:]) - w[0]) < 1e-6),
                        "%s@%g" % (f, w[0]))
        out.append((name, f, [(w[0], w[1])], float(kind.get("mu", 0.7)), poly, float(c.get("min_normal_force", 0.0)),
                    friction_model(kind)))
    return out


def row_boxes(ctx, kind, name):
    """{(t0, t1): (lo, hi, status)} of one row's certificate entries, by interval."""
    return {(t0, t1): (lo, hi, st) for (t0, t1, lo, hi, st) in ctx.cert.per_interval(kind, name)}


def draw_boxes(ax, boxes, scale=1.0, label="certified enclosure per interval"):
    colours = {"proven": "tab:green", "undecided": "tab:orange", "violated": "tab:red"}
    seen = set()
    for (t0, t1), (lo, hi, st) in sorted(boxes.items()):
        if finite(lo) and finite(hi):
            c = colours.get(st, "0.5")
            ax.fill_between([t0, t1], [lo * scale] * 2, [hi * scale] * 2, color=c, alpha=0.22, lw=0,
                            label=(label + (" (%s)" % st if st != "proven" else "")) if st not in seen else None)
            seen.add(st)


def row_lower_bounds(ctx, kind, name):
    """{(t0, t1): (lo, hi, status)} of one row by interval, lo its certified lower bound: the
    enclosure's, or for a proven row g >= lower (upper bound inf) the row's lower bound plus the
    certificate's margin where that is higher (the enclosure is the hull over the boxes of the
    bisection, the coarse ones included; the margin is the least distance of the proving boxes'
    bounds to the limit)."""
    out = {}
    for e in ctx.cert.entries:
        if e.get("kind") != kind or e.get("constraint") != name or e.get("interval", -1) < 0:
            continue
        t = e.get("t", [0, 0])
        enc = e.get("enclosure", [None, None])
        lo, hi = number(enc[0]), number(enc[1])
        b = e.get("bounds", [None, None])
        if e.get("status") == "proven" and number(b[1]) == math.inf and finite(number(b[0])):
            m = number(e.get("margin"))
            if finite(m) and m >= 0 and not (lo >= number(b[0]) + m):
                lo = number(b[0]) + m
        out[(number(t[0]), number(t[1]))] = (lo, hi, e.get("status", ""))
    return out


def worst_status(statuses):
    for s in ("violated", "undecided"):
        if s in statuses:
            return s
    return "proven"


def ratio_bounds(friction, normal, mu):
    """Per interval, an upper bound of |F_t| / F_z from the friction row g = mu^2 F_z^2 - |F_t|^2
    (certified lower bound a) and the normal force (enclosure [f0, f1], f0 > 0): |F_t|^2 / F_z^2 =
    mu^2 - g / F_z^2 <= mu^2 - a / f1^2 (a >= 0) or mu^2 - a / f0^2 (a < 0)."""
    out = {}
    for k, (a, _, st) in friction.items():
        if k not in normal or not finite(a):
            continue
        f0, f1, _ = normal[k]
        if not (finite(f0) and finite(f1) and f0 > 0):
            continue
        r2 = mu * mu - a / (f1 * f1 if a >= 0 else f0 * f0)
        out[k] = (0.0, math.sqrt(max(0.0, r2)), st)
    return out


def pyramid_mu(mu, sides):
    """mu_n of the pyramid's faces (docs/method.md, section 2): the pyramid inscribed in the cone."""
    return mu * math.cos(math.pi / sides) * (1.0 - 1e-12)


def clip_polygon(poly, c, h):
    """The part of the convex polygon `poly` ([(x, y)]) where c . v <= h (Sutherland-Hodgman)."""
    out = []
    for i, p in enumerate(poly):
        q = poly[(i + 1) % len(poly)]
        dp, dq = c[0] * p[0] + c[1] * p[1] - h, c[0] * q[0] + c[1] * q[1] - h
        if dp <= 0:
            out.append(p)
        if (dp < 0 < dq) or (dq < 0 < dp):
            s = dp / (dp - dq)
            out.append((p[0] + s * (q[0] - p[0]), p[1] + s * (q[1] - p[1])))
    return out


def pyramid_ratio_bounds(faces, normal, mu_n):
    """Per interval, an upper bound of |F_t| / F_z from the n faces of the friction pyramid,
    g_k = mu_n F_z - c_k . F_t with c_k = (cos a_k, sin a_k), a_k = 2 pi k / n (faces[k]: certified
    lower bound a_k per interval), and the normal force (enclosure [f0, f1], f0 > 0): with
    v = F_t / F_z, c_k . v = mu_n - g_k / F_z <= h_k = mu_n - a_k / f1 (a_k >= 0) or
    mu_n - a_k / f0 (a_k < 0), so v lies in the polygon {v : c_k . v <= h_k for every k} and |v|
    is at most its farthest vertex's norm. Intervals where a face or the normal force lacks a
    bound are left out, and so are those where the polygon is empty (rows violated)."""
    n = len(faces)
    out = {}
    if n < 3:
        return out
    for k, (f0, f1, st_n) in normal.items():
        if not (finite(f0) and finite(f1) and f0 > 0) or any(k not in f for f in faces):
            continue
        hs = []
        for face in faces:
            a = face[k][0]
            hs.append(mu_n - a / (f1 if a >= 0 else f0) if finite(a) else math.inf)
        if not all(finite(h) for h in hs):
            continue
        r = 2.0 * max(abs(h) for h in hs) + 1.0
        poly = [(-r, -r), (r, -r), (r, r), (-r, r)]
        for i, h in enumerate(hs):
            a = 2.0 * math.pi * i / n
            poly = clip_polygon(poly, (math.cos(a), math.sin(a)), h)
            if not poly:
                break
        if not poly:
            continue
        st = worst_status([face[k][2] for face in faces])
        out[k] = (0.0, max(math.hypot(x, y) for x, y in poly), st)
    return out


def friction_ratio_bounds(ctx, model, contact, mu, normal_kind, friction_kind, suffix):
    """{(t0, t1): (0, bound, status)}: the certified bound of |F_t| / F_z per interval of one
    contact, from its cone's row (friction_kind, e.g. `contact_friction[l_sole]`) or its pyramid's
    rows (`<friction_kind>_pyramid<suffix>.k`), and its normal-force row."""
    normal_name = normal_kind + suffix
    normal = row_lower_bounds(ctx, normal_kind, normal_name)
    kind, sides = model
    if kind == "cone":
        return ratio_bounds(row_lower_bounds(ctx, friction_kind, friction_kind + suffix), normal, mu)
    pk = friction_kind + "_pyramid"
    faces = [row_lower_bounds(ctx, pk, "%s%s.%d" % (pk, suffix, k)) for k in range(sides)]
    return pyramid_ratio_bounds(faces, normal, pyramid_mu(pyramid_friction(ctx, contact, mu), sides))


def contacts_fig(ctx):
    """Every contact's normal force, friction ratio and centre of pressure, with the certified
    enclosures of its rows per interval (the extra contacts' rows are on their wrench before the
    envelope, w-hat: equal to the wrench on the window's core)."""
    plt, traj = ctx.plt, ctx.traj
    extras = [c for c in extra_contacts(ctx) if traj.has("w:%s.Fz" % c[0])]
    root = ctx.problem.contact()
    if not extras:
        return None  # no extra contact: zmp.png shows the root's (not a skipped figure)
    panels = []
    if root and traj.has("Fz"):
        mu, x0, x1, y0, y1 = root
        frame, _ = ctx.problem.contact_frame()
        c = ((ctx.problem.spec or {}).get("constraints") or {}).get("contact") or {}
        panels.append(dict(name="%s (root)" % (frame or "root"), windows=[(0.0, 1.0)], mu=mu,
                           poly=[[x0, y0], [x1, y0], [x1, y1], [x0, y1]],
                           fmin=float(c.get("min_normal_force", 0.0)),
                           F=[traj.get(k) for k in ("Fx", "Fy", "Fz", "Mx", "My")],
                           normal=row_boxes(ctx, "normal_force", "normal_force"),
                           ratio=friction_ratio_bounds(ctx, friction_model(c), frame or "", mu, "normal_force",
                                                       "friction", ""),
                           model=friction_model(c), contact=frame or "",
                           cop_kinds=("zmp_x_min", "zmp_x_max", "zmp_y_min", "zmp_y_max"), cop_names=None))
    for frame, _, windows, mu, poly, fmin, model in extras:
        cols = ["w:%s.%s" % (frame, k) for k in ("Fx", "Fy", "Fz", "Mx", "My")]
        F = [traj.get(k) if traj.has(k) else [0.0] * len(traj.t) for k in cols]
        panels.append(dict(name=frame, windows=windows, mu=mu, poly=poly, fmin=fmin, F=F,
                           normal=row_boxes(ctx, "contact_normal_force", "contact_normal_force[%s]" % frame),
                           ratio=friction_ratio_bounds(ctx, model, frame, mu, "contact_normal_force",
                                                       "contact_friction", "[%s]" % frame),
                           model=model, contact=frame,
                           cop_kinds=("contact_cop",), cop_names="contact_cop[%s]." % frame))
    T = traj.t[-1] if traj.t else 1.0
    fig, axes = plt.subplots(len(panels), 3, figsize=(16, 3.4 * len(panels) + 0.8), squeeze=False,
                             gridspec_kw={"width_ratios": [1.3, 1.3, 1]})
    for (ax_n, ax_f, ax_c), pn in zip(axes, panels):
        t = traj.t
        fx, fy, fz, mx, my = pn["F"]
        active = [any(a * T - 1e-12 <= tk <= b * T + 1e-12 for a, b in pn["windows"]) for tk in t]
        # Normal force.
        draw_boxes(ax_n, pn["normal"])
        ax_n.plot(t, fz, color="black", lw=1.2, label="F_z (sampled)")
        if pn["fmin"] > 0:
            ax_n.axhline(pn["fmin"], color="tab:red", ls="--", lw=1.0, label="minimum %.3g N" % pn["fmin"])
        for a, b in pn["windows"]:
            ax_n.axvspan(a * T, b * T, color="tab:blue", alpha=0.05, lw=0)
        proven, n = ctx.cert.status_count(("normal_force",) if "root" in pn["name"] else ("contact_normal_force",))
        ax_n.set_title("%s: normal force [N]" % pn["name"], fontsize=10)
        ax_n.set_ylabel("N")
        ax_n.legend(fontsize=7, loc="best")
        # Friction ratio.
        ratio = [math.hypot(a, b) / c if act and c > 1e-9 else float("nan")
                 for a, b, c, act in zip(fx, fy, fz, active)]
        model, sides = pn["model"]
        draw_boxes(ax_f, pn["ratio"], label="certified bound per interval")
        ax_f.plot(t, ratio, color="black", lw=1.2, label="|F_t| / F_z (sampled)")
        ax_f.axhline(pn["mu"], color="tab:red", ls="--", lw=1.0, label="mu = %.3g" % pn["mu"])
        if model == "pyramid":
            mu_n = pyramid_mu(pyramid_friction(ctx, pn["contact"], pn["mu"]), sides)
            ax_f.axhline(mu_n, color="tab:red", ls=":", lw=1.0,
                         label="the pyramid's faces: mu cos(pi/%d) = %.3g" % (sides, mu_n))
        ax_f.set_ylim(0, pn["mu"] * 1.15)
        ax_f.set_title("%s: friction ratio (%s)" % (pn["name"], "cone" if model == "cone" else
                                                     "%d-sided pyramid" % sides), fontsize=10)
        ax_f.legend(fontsize=7, loc="best")
        # Centre of pressure.
        if pn["poly"]:
            xs = [v[0] for v in pn["poly"]] + [pn["poly"][0][0]]
            ys = [v[1] for v in pn["poly"]] + [pn["poly"][0][1]]
            ax_c.fill(xs, ys, color="tab:green", alpha=0.15)
            ax_c.plot(xs, ys, color="tab:green", lw=1.2, label="polygon")
            cx = [-b / c if act and c > 1e-9 else float("nan") for b, c, act in zip(my, fz, active)]
            cy = [a / c if act and c > 1e-9 else float("nan") for a, c, act in zip(mx, fz, active)]
            sc = ax_c.scatter(cx, cy, c=t, cmap="viridis", s=5, label="CoP (sampled)")
            fig.colorbar(sc, ax=ax_c, label="t [s]")
            if pn["cop_names"]:
                es = [e for e in ctx.cert.of_kind("contact_cop")
                      if str(e.get("constraint", "")).startswith(pn["cop_names"])]
            else:
                es = [e for k in pn["cop_kinds"] for e in ctx.cert.of_kind(k)]
            proven = sum(e.get("status") == "proven" for e in es)
            ax_c.set_title("%s: CoP in its polygon (%d/%d entries proven)" % (pn["name"], proven, len(es)),
                           fontsize=10)
            ax_c.set_aspect("equal", adjustable="datalim")
            ax_c.set_xlabel("x [m] (contact frame)")
            ax_c.legend(fontsize=7, loc="best")
        else:
            ax_c.axis("off")
            ax_c.set_title("%s: point contact (no CoP)" % pn["name"], fontsize=10)
    for a in axes[-1][:2]:
        a.set_xlabel("t [s]")
    fig.suptitle("Contacts: normal force, friction ratio and centre of pressure, certified per interval "
                 "(windows shaded)")
    fig.tight_layout()
    return save(fig, plt, ctx.out, "contacts.png")


def simulation_fig(ctx):
    """DIR/sim (`sipline simulate DIR`): the joint tracking error, each sole's normal force against
    the plan's, the base's tilt and the centre of mass's distance from the plan's."""
    sim_dir = os.path.join(ctx.dir, "sim")
    path = os.path.join(sim_dir, "sim.csv")
    if not os.path.isfile(path):
        return None
    sim = Trajectory(path)
    metrics = load_json(os.path.join(sim_dir, "metrics.json")) or {}
    plt = ctx.plt
    t = sim.t
    joints = sim.names("err")
    soles = sim.names("Fz")
    rows = 3 if soles else 1
    fig, axes = plt.subplots(rows, 1, figsize=(9, 3.0 * rows), sharex=True, squeeze=False)
    ax = axes[0][0]
    worst = sorted(joints, key=lambda j: -max(abs(v) for v in sim.get("err:" + j)))[:5]
    for j in worst:
        ax.plot(t, sim.get("err:" + j), lw=1, label=j)
    ax.axhline(1e-2, color="k", ls=":", lw=0.8)
    ax.axhline(-1e-2, color="k", ls=":", lw=0.8, label="±0.01 rad")
    ax.set_ylabel("q_sim - q_plan [rad]")
    ax.set_title("joint tracking error (the 5 worst joints)", fontsize=10)
    ax.legend(fontsize=7, loc="best", ncol=2)
    if soles:
        ax = axes[1][0]
        for k, c in enumerate(soles):
            color = "C%d" % k
            ax.plot(t, sim.get("Fz:" + c), color=color, lw=1, label="%s simulated" % c)
            ax.plot(t, sim.get("Fz_plan:" + c), color=color, lw=1, ls="--", label="%s planned" % c)
        planned = [v for c in soles for v in sim.get("Fz_plan:" + c)]
        top = max(planned + [1.0])
        ax.set_ylim(-0.1 * top, 2.0 * top)  # a fallen robot's soles turn over: out of view
        ax.set_ylabel("normal force [N]")
        ax.set_title("each sole's normal force: MuJoCo against the plan", fontsize=10)
        ax.legend(fontsize=7, loc="best", ncol=2)
        ax = axes[2][0]
        ax.plot(t, [max(v, 1e-6) for v in sim.get("base:tilt")], lw=1, label="base tilt [rad]")
        com = [max(math.dist((x, y, z), (px, py, pz)), 1e-6) for x, y, z, px, py, pz in
               zip(sim.get("com:x"), sim.get("com:y"), sim.get("com:z"),
                   sim.get("com_plan:x"), sim.get("com_plan:y"), sim.get("com_plan:z"))]
        ax.plot(t, com, lw=1, label="|CoM - planned CoM| [m]")
        if metrics.get("fell"):
            for a in (row[0] for row in axes):
                a.axvspan(metrics.get("fell_at"), t[-1], color="r", alpha=0.08)
            ax.axvline(metrics.get("fell_at"), color="r", lw=1, label="fell")
        ax.set_yscale("log")
        ax.set_title("the base and the centre of mass", fontsize=10)
        ax.legend(fontsize=7, loc="best")
    axes[-1][0].set_xlabel("t [s]")
    verdict = str(metrics.get("verdict", "")).split(";")[0]
    fig.suptitle("MuJoCo replay (%s): %s" % (metrics.get("mujoco", "?"), verdict), fontsize=11)
    fig.tight_layout()
    return save(fig, plt, ctx.out, "simulation.png")


FIGURES = [fig1, fig2, joints_fig, velocities_fig, torques_fig, zmp_fig, hold_fig, stick_fig, stick_overlay_fig,
           overview_fig, clearance_fig, contacts_fig, simulation_fig]


class Context:
    pass


def main(argv):
    ap = argparse.ArgumentParser(description="PNG figures of a `sipline plan` output directory.")
    ap.add_argument("dir", help="output directory of `sipline plan` (trajectory.csv, models.json, ...)")
    ap.add_argument("--out", help="directory for the PNGs (default: DIR/plots)")
    args = ap.parse_args(argv)
    traj_path = os.path.join(args.dir, "trajectory.csv")
    if not os.path.isfile(traj_path):
        note("error: %s not found: DIR must be an output directory of 'sipline plan'" % traj_path)
        return 2
    try:
        traj = Trajectory(traj_path)
    except (OSError, ValueError) as e:
        note("error: %s" % e)
        return 2
    matplotlib, plt = import_matplotlib()
    ctx = Context()
    ctx.matplotlib, ctx.plt, ctx.traj, ctx.dir = matplotlib, plt, traj, args.dir
    ctx.out = args.out or os.path.join(args.dir, "plots")
    if os.path.exists(ctx.out) and not os.path.isdir(ctx.out):
        note("error: %s exists and is not a directory: remove it or choose another --out" % ctx.out)
        return 2
    try:
        os.makedirs(ctx.out, exist_ok=True)
    except OSError as e:
        note("error: cannot create the figure directory %s: %s" % (ctx.out, e.strerror or e))
        return 2
    ctx.solution = load_json(os.path.join(args.dir, "solution.json"))
    ctx.models = same_problem(load_json(os.path.join(args.dir, "models.json")), ctx.solution,
                              "models.json")
    ctx.cert = Certificate(same_problem(load_json(os.path.join(args.dir, "certificate.json")),
                                        ctx.solution, "certificate.json"))
    ctx.collisions = same_problem(load_json(os.path.join(args.dir, "collisions.json")), ctx.solution,
                                  "collisions.json")
    ctx.problem = ProblemInfo(ctx.solution)
    ctx.urdf_parents, ctx.joint_types = urdf_structure(ctx.problem.urdf) if ctx.problem.urdf else ({}, {})
    ctx.control_points = control_points(ctx.solution, ctx.problem)
    written = []
    for f in FIGURES:
        try:
            path = f(ctx)
            if path:
                written.append(path)
        except Skip as e:
            note("skipped %s: %s" % (f.__name__.replace("_fig", ""), e))
        except Exception as e:  # one broken figure must not cost the others
            note("skipped %s: %s: %s" % (f.__name__.replace("_fig", ""), type(e).__name__, e))
            plt.close("all")
    for p in written:
        print("wrote %s" % p)
    if not written:
        note("error: no figure written")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
