"""The files of a plan's folder as the figures read them (formats: docs/certificate-format.md).

Every number the library knows comes from the files it writes: trajectory.csv (samples),
certificate.json (entries, each with its kind and unit), solution.json (control points, T),
figures.json (the spline, the URDF, the rows' kinds and units, the contacts and the support
polygon over time), collisions.json and models.json. Nothing here reads the problem file.
"""

import csv
import json
import os
import xml.etree.ElementTree as ET

from .common import note, number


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


class Facts:
    """figures.json: what the library knows of the resolved problem that the other files do not
    hold (writeFigureFacts, sip/plan_files.hpp). Empty when the folder has none."""

    def __init__(self, data):
        data = data or {}
        self.present = bool(data)
        self.urdf = data.get("urdf")
        self.root = data.get("root")
        self.spline = data.get("spline") or {}
        self.joint_types = {j["name"]: j.get("type", "") for j in data.get("joints", [])}
        self.rows = {r["name"]: r for r in data.get("rows", [])}
        self.contacts = data.get("contacts", [])
        self.support = data.get("support", [])

    def root_contact(self):
        return next((c for c in self.contacts if c.get("root")), None)

    def extra_contacts(self):
        return [c for c in self.contacts if not c.get("root")]

    def greville(self, num_control_points):
        """Greville abscissae u*_i = (u_{i+1} + ... + u_{i+K-1}) / (K - 1) in normalised time (the
        times the control points are drawn at), or None when the spline is unknown."""
        k, u = self.spline.get("order"), self.spline.get("knots")
        if not k or not u or len(u) != num_control_points + k:
            return None
        m = num_control_points
        if k == 1:
            return [0.5 * (u[i] + u[i + 1]) for i in range(m)]
        return [sum(u[i + 1:i + k]) / (k - 1) for i in range(m)]


class RowInfo:
    """A row's kind and unit as the library names them: the certificate's entries, else
    figures.json's rows; None when neither file knows the row."""

    def __init__(self, cert, facts):
        self.by_name = {}
        for name, r in facts.rows.items():
            self.by_name[name] = (r.get("kind"), r.get("unit"))
        for e in cert.entries:
            if "constraint" in e and "kind" in e:
                self.by_name[e["constraint"]] = (e.get("kind"), e.get("unit"))

    def kind(self, name):
        return (self.by_name.get(name) or (None, None))[0]

    def unit(self, name, default="row units"):
        return (self.by_name.get(name) or (None, None))[1] or default


def urdf_structure(urdf):
    """{child link: parent link} and {joint: type} of a URDF file or XML string, or ({}, {})."""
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
    """Parentage of HRP-2-style frame names (PREFIX_LINKk, BODY, r_sole, ...), or {}: the stick
    figure of a folder without figures.json (no URDF known)."""
    chains = {}
    for f in frames:
        head, sep, k = f.partition("_LINK")
        if sep and head.isalpha() and head.isupper() and k.isdigit():
            chains.setdefault(head, []).append(int(k))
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


def control_points(solution, facts):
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
    u = facts.greville(len(rows[0]))
    if not u:
        return {}
    return {j: ([duration * v for v in u], [float(p) for p in r]) for j, r in zip(joints, rows)}
