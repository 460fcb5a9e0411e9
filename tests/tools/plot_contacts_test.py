#!/usr/bin/env python3
"""contacts.png's certified friction bound for friction pyramids (tools/sipline_plot/contacts.py).

Usage: plot_contacts_test.py SIPLINE TOOLS_DIR PROBLEM WORK_DIR. Plans PROBLEM (a root contact and
an extra contact, both with `friction_model: pyramid`) into WORK_DIR, then checks the bound of
|F_t| / F_z that contacts.png draws per interval from the certificate's pyramid rows:
- pyramid_ratio_bounds against brute force: wrenches sampled densely under the faces' lower
  bounds and the normal force's range never exceed it, and reach it (to 0.5 %) when F_z is known;
- the faces' coefficients the figure uses are the library's (figures.json): the pyramid of the
  contact's mu (mu cos(pi / n) at angles 2 pi k / n);
- on the plan: every interval with the pyramid's rows and a positive normal force has a bound,
  every sampled ratio of trajectory.csv lies under its interval's bound, and an interval whose
  faces are all proven is bounded by mu (the pyramid is inscribed in the cone);
- figures.json's support phases: the root alone, then root and tip, each hull the convex hull of
  the contacts in place (the tip at its target);
- `sipline plot` writes contacts.png (skipped without matplotlib).
"""
import math
import os
import random
import subprocess
import sys

sipline, tools, problem, work = sys.argv[1:5]
sys.path.insert(0, tools)
from sipline_plot import Context, contacts as plot  # noqa: E402
from sipline_plot.inputs import Trajectory  # noqa: E402

failures = []


def check(cond, what):
    if not cond:
        failures.append(what)


# --- pyramid_ratio_bounds against brute force ----------------------------------------------
rng = random.Random(12)
for sides in (3, 4, 6):
    for trial in range(4):
        mu = rng.uniform(0.4, 1.2)
        mu_n = mu * math.cos(math.pi / sides)
        coefs = [(-math.cos(2.0 * math.pi * k / sides), -math.sin(2.0 * math.pi * k / sides), mu_n)
                 for k in range(sides)]
        f0 = rng.uniform(5.0, 50.0)
        f1 = f0 if trial % 2 == 0 else f0 + rng.uniform(0.0, 80.0)  # F_z known: the bound is attained
        # Face lower bounds: some positive (the pyramid shrinks), one negative at most.
        a = [rng.uniform(-0.1, 0.4) * mu_n * f0 for _ in range(sides)]
        key = (0.0, 1.0)
        faces = [{key: (a[k], math.inf, "proven")} for k in range(sides)]
        got = plot.pyramid_ratio_bounds(faces, {key: (f0, f1, "proven")}, coefs)
        if key not in got:
            check(False, "sides %d trial %d: no bound" % (sides, trial))
            continue
        bound = got[key][1]
        worst = 0.0
        for i in range(1 if f1 == f0 else 21):
            fz = f0 + (f1 - f0) * i / 20.0
            for j in range(2881):
                ang = 2.0 * math.pi * j / 2880.0
                c, s = math.cos(ang), math.sin(ang)
                # The largest |F_t| along this direction with every face's g_k >= a_k.
                r = math.inf
                for k in range(sides):
                    ck = math.cos(2.0 * math.pi * k / sides) * c + math.sin(2.0 * math.pi * k / sides) * s
                    if ck > 1e-15:
                        r = min(r, (mu_n * fz - a[k]) / ck)
                if r >= 0:
                    worst = max(worst, r / fz)
        check(worst <= bound * (1.0 + 1e-12), "sides %d trial %d: sampled ratio %.9g above the bound %.9g"
              % (sides, trial, worst, bound))
        if f1 == f0:
            check(worst >= 0.995 * bound, "sides %d trial %d: bound %.9g above the attained %.9g"
                  % (sides, trial, bound, worst))
# No bound without a positive normal force, or with a face missing.
key = (0.0, 1.0)
faces = [{key: (0.0, math.inf, "proven")} for _ in range(4)]
square = [(-1.0, 0.0, 0.5), (0.0, -1.0, 0.5), (1.0, 0.0, 0.5), (0.0, 1.0, 0.5)]
check(not plot.pyramid_ratio_bounds(faces, {key: (-1.0, 5.0, "proven")}, square), "bound with F_z >= -1")
check(not plot.pyramid_ratio_bounds(faces[:3] + [{}], {key: (1.0, 5.0, "proven")}, square), "bound with a face missing")

# --- on a plan ------------------------------------------------------------------------------
out = os.path.join(work, "pyramid")
p = subprocess.run([sipline, "plan", problem, "--out", out, "--threads", "2", "--progress", "quiet"],
                   capture_output=True, text=True)
check(p.returncode in (0, 1, 2, 3), "sipline plan exit %d: %s" % (p.returncode, p.stderr))


ctx = Context().load(out)
ctx.traj = Trajectory(os.path.join(out, "trajectory.csv"))
root = ctx.facts.root_contact()
extra = ctx.facts.extra_contacts()
check(root is not None and len(extra) == 1, "figures.json's contacts: %s" % (ctx.facts.contacts,))
cases = [("root", root, "normal_force", "friction", "", ("Fx", "Fy", "Fz"))]
for c in extra:
    cases.append((c["name"], c, "contact_normal_force", "contact_friction", "[%s]" % c["name"],
                  tuple("w:%s.%s" % (c["name"], k) for k in ("Fx", "Fy", "Fz"))))
# The problem file's contacts: the root's mu 2 with 4 faces, the tip's 0.8 with 6.
for (label, contact, _, _, _, _), (mu, sides) in zip(cases, ((2.0, 4), (0.8, 6))):
    faces = contact.get("faces", [])
    check(contact["friction_model"] == "pyramid" and contact["mu"] == mu and len(faces) == sides,
          "%s: %s" % (label, contact))
    for k, c in enumerate(faces):
        a = 2.0 * math.pi * k / sides
        want = (-math.cos(a), -math.sin(a), mu * math.cos(math.pi / sides))
        check(all(abs(x - y) <= 1e-9 for x, y in zip(c, want)), "%s: face %d %s, expected %s" % (label, k, c, want))
# The support polygon over time (figures.json, supportPhases): the root alone, then the root and
# the tip from the tip's window on; each hull's vertices are points of the contacts in place, and
# every such point lies in its hull.
phases = ctx.facts.support
check([(p["window"], p["contacts"]) for p in phases] == [([0.0, 0.5], ["base"]), ([0.5, 1.0], ["base", "tip"])],
      "support phases %s" % [(p["window"], p["contacts"]) for p in phases])
for p in phases:
    points = [tuple(v) for c in ctx.facts.contacts if c["name"] in p["contacts"] for v in c["in_sole_frame"]]
    hull = [tuple(v) for v in p["hull"]]
    check(hull and all(v in points for v in hull), "phase %s: hull %s not of its points" % (p["window"], hull))
    for x, y in points:
        inside = all((b[0] - a[0]) * (y - a[1]) - (b[1] - a[1]) * (x - a[0]) >= -1e-12
                     for a, b in zip(hull, hull[1:] + hull[:1]))
        check(inside, "phase %s: point (%g, %g) outside its hull %s" % (p["window"], x, y, hull))
tip = extra[0]["in_sole_frame"] if extra else []
check(tip and abs(tip[0][0] - 0.8) < 1e-9 and abs(tip[0][1]) < 1e-9, "the tip in the sole frame: %s" % tip)
t = ctx.traj.t
for label, contact, nk, fk, suffix, cols in cases:
    mu = contact["mu"]
    bounds = plot.friction_ratio_bounds(ctx, contact, nk, fk, suffix)
    normal = plot.row_lower_bounds(ctx, nk, nk + suffix)
    faces = [plot.row_lower_bounds(ctx, fk + "_pyramid", "%s_pyramid%s.%d" % (fk, suffix, k))
             for k in range(len(contact["faces"]))]
    check(all(faces) and normal, "%s: the certificate lacks the pyramid's or the normal force's rows" % label)
    expected = {k for k, (f0, _, _) in normal.items() if f0 > 0 and all(k in f for f in faces)}
    check(expected and set(bounds) == expected,
          "%s: bounds on %s, expected on %s" % (label, sorted(bounds), sorted(expected)))
    fx, fy, fz = (ctx.traj.get(c) for c in cols)
    checked = 0
    for (t0, t1), (_, bound, status) in bounds.items():
        if all(f[(t0, t1)][2] == "proven" for f in faces):
            check(bound <= mu * (1.0 + 1e-9), "%s: proven pyramid on [%g, %g] bounded by %g > mu %g"
                  % (label, t0, t1, bound, mu))
        for i, tk in enumerate(t):
            if t0 <= tk <= t1 and fz[i] > 1e-6:
                r = math.hypot(fx[i], fy[i]) / fz[i]
                checked += 1
                check(r <= bound * (1.0 + 1e-6) + 1e-9, "%s: sampled ratio %g at t = %g above the bound %g"
                      % (label, r, tk, bound))
    check(checked > 0, "%s: no sample under a bound" % label)

# --- the figure -------------------------------------------------------------------------------
p = subprocess.run([sipline, "plot", out, "--out", os.path.join(out, "plots")], capture_output=True, text=True)
if "matplotlib is not available" in p.stderr:
    print("SKIP figure: matplotlib is not installed")
else:
    png = os.path.join(out, "plots", "contacts.png")
    check(p.returncode == 0 and os.path.isfile(png) and os.path.getsize(png) > 1000,
          "sipline plot wrote no contacts.png (exit %d): %s" % (p.returncode, p.stderr))
    check("skipped contacts" not in p.stderr, "contacts.png skipped: %s" % p.stderr)

if failures:
    print("FAIL:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("contacts.png friction bounds of pyramids: ok")
