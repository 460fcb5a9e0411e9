#!/usr/bin/env python3
"""contacts.png's certified friction bound for friction pyramids (tools/plot.py).

Usage: plot_contacts_test.py SIPLINE TOOLS_DIR PROBLEM WORK_DIR. Plans PROBLEM (a root contact and
an extra contact, both with `friction_model: pyramid`) into WORK_DIR, then checks the bound of
|F_t| / F_z that contacts.png draws per interval from the certificate's pyramid rows:
- pyramid_ratio_bounds against brute force: wrenches sampled densely under the faces' lower
  bounds and the normal force's range never exceed it, and reach it (to 0.5 %) when F_z is known;
- on the plan: every interval with the pyramid's rows and a positive normal force has a bound,
  every sampled ratio of trajectory.csv lies under its interval's bound, and an interval whose
  faces are all proven is bounded by mu (the pyramid is inscribed in the cone);
- `sipline plot` writes contacts.png (skipped without matplotlib).
"""
import math
import os
import random
import subprocess
import sys

sipline, tools, problem, work = sys.argv[1:5]
sys.path.insert(0, tools)
import plot  # noqa: E402

failures = []


def check(cond, what):
    if not cond:
        failures.append(what)


# --- pyramid_ratio_bounds against brute force ----------------------------------------------
rng = random.Random(12)
for sides in (3, 4, 6):
    for trial in range(4):
        mu = rng.uniform(0.4, 1.2)
        mu_n = plot.pyramid_mu(mu, sides)
        f0 = rng.uniform(5.0, 50.0)
        f1 = f0 if trial % 2 == 0 else f0 + rng.uniform(0.0, 80.0)  # F_z known: the bound is attained
        # Face lower bounds: some positive (the pyramid shrinks), one negative at most.
        a = [rng.uniform(-0.1, 0.4) * mu_n * f0 for _ in range(sides)]
        key = (0.0, 1.0)
        faces = [{key: (a[k], math.inf, "proven")} for k in range(sides)]
        got = plot.pyramid_ratio_bounds(faces, {key: (f0, f1, "proven")}, mu_n)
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
check(not plot.pyramid_ratio_bounds(faces, {key: (-1.0, 5.0, "proven")}, 0.5), "bound with F_z >= -1")
check(not plot.pyramid_ratio_bounds(faces[:3] + [{}], {key: (1.0, 5.0, "proven")}, 0.5), "bound with a face missing")

# --- on a plan ------------------------------------------------------------------------------
out = os.path.join(work, "pyramid")
p = subprocess.run([sipline, "plan", problem, "--out", out, "--threads", "2", "--progress", "quiet"],
                   capture_output=True, text=True)
check(p.returncode in (0, 1, 2, 3), "sipline plan exit %d: %s" % (p.returncode, p.stderr))


class Ctx:
    pass


ctx = Ctx()
ctx.traj = plot.Trajectory(os.path.join(out, "trajectory.csv"))
ctx.solution = plot.load_json(os.path.join(out, "solution.json"))
ctx.cert = plot.Certificate(plot.load_json(os.path.join(out, "certificate.json")))
ctx.problem = plot.ProblemInfo(ctx.solution)
spec = ctx.problem.spec
root = spec["constraints"]["contact"]
extra = plot.extra_contacts(ctx)
check(len(extra) == 1 and extra[0][6][0] == "pyramid", "extra contacts: %s" % (extra,))
cases = [("root", plot.friction_model(root), root["frame"], float(root["friction"]), "normal_force", "friction", "",
          ("Fx", "Fy", "Fz"))]
for name, frame, windows, mu, poly, fmin, model in extra:
    cases.append((name, model, name, mu, "contact_normal_force", "contact_friction", "[%s]" % name,
                  tuple("w:%s.%s" % (name, k) for k in ("Fx", "Fy", "Fz"))))
t = ctx.traj.t
for label, model, contact, mu, nk, fk, suffix, cols in cases:
    check(model[0] == "pyramid", "%s: friction model %s" % (label, model))
    bounds = plot.friction_ratio_bounds(ctx, model, contact, mu, nk, fk, suffix)
    normal = plot.row_lower_bounds(ctx, nk, nk + suffix)
    faces = [plot.row_lower_bounds(ctx, fk + "_pyramid", "%s_pyramid%s.%d" % (fk, suffix, k))
             for k in range(model[1])]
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
