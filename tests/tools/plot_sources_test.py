#!/usr/bin/env python3
"""The figures draw the library's numbers from the files it writes (tools/sipline_plot).

Usage: plot_sources_test.py TOOLS_DIR PLAN_DIR WORK_DIR. Copies PLAN_DIR (the tools_plan fixture:
the short kick, a root contact), marks numbers in the copy's certificate.json and figures.json,
draws the figures and checks that each panel shows the marked numbers:
- a torque panel's unit and Fig. 1's unit are the certificate entries' `unit`;
- without certificate.json the units are figures.json's rows';
- zmp.png draws figures.json's support phases (their hulls, one per phase, labelled with their
  contacts and times) and the root contact's polygon bounds over time.
"""
import json
import os
import shutil
import sys

tools, plan, work = sys.argv[1:4]
sys.path.insert(0, tools)
from sipline_plot import Context, joints, models, zmp  # noqa: E402
from sipline_plot.common import import_matplotlib  # noqa: E402
from sipline_plot.inputs import Trajectory  # noqa: E402

failures = []


def check(cond, what):
    if not cond:
        failures.append(what)


matplotlib, plt = import_matplotlib()  # runs this again with /usr/bin/python3 when it lacks matplotlib
d = os.path.join(work, "sources")
shutil.rmtree(d, ignore_errors=True)
shutil.copytree(plan, d, ignore=shutil.ignore_patterns("plots", "view.html"))


def edit(name, change):
    path = os.path.join(d, name)
    with open(path) as f:
        data = json.load(f)
    change(data)
    with open(path, "w") as f:
        json.dump(data, f)


MARK = "N m (certificate)"


def mark_certificate(c):
    for e in c["entries"]:
        if e["kind"] == "torque":
            e["unit"] = MARK


PHASES = [{"window": [0.0, 0.4], "contacts": ["r_sole", "elsewhere"],
           "hull": [[-0.1, -0.05], [0.3, -0.05], [0.3, 0.2], [-0.1, 0.05]]},
          {"window": [0.4, 1.0], "contacts": ["r_sole"], "hull": [[-0.2, -0.1], [0.2, -0.1], [0.2, 0.1], [-0.2, 0.1]]}]


def mark_facts(f):
    for r in f["rows"]:
        if r["kind"] == "torque":
            r["unit"] = "N m (figures.json)"
    f["support"] = PHASES
    root = next(c for c in f["contacts"] if c["root"])
    root["polygon"] = [[-0.07, -0.03], [0.09, -0.03], [0.09, 0.04], [-0.07, 0.04]]


edit("certificate.json", mark_certificate)
edit("figures.json", mark_facts)

figures = []


def capture(fig, plt_, out, name):
    figures.append((name, fig))
    return name


for module in (joints, models, zmp):
    module.save = capture


def context():
    ctx = Context()
    ctx.matplotlib, ctx.plt, ctx.out = matplotlib, plt, d
    ctx.traj = Trajectory(os.path.join(d, "trajectory.csv"))
    return ctx.load(d)


def drawn(name):
    return next(fig for n, fig in figures if n == name)


# Units from the certificate.
ctx = context()
joints.torques_fig(ctx)
models.fig1(ctx)
labels = {a.get_ylabel() for a in drawn("torques.png").axes if a.get_ylabel()}
check(labels == {"[%s]" % MARK}, "torques.png's units %s, expected the certificate's [%s]" % (labels, MARK))
row = ctx.models["row"]
check(row.startswith("torque["), "models.json's row %s is not a torque row" % row)
fig1_label = drawn("fig1_torque_enclosure.png").axes[0].get_ylabel()
check(fig1_label == "%s [%s]" % (row, MARK), "fig1's unit: %s" % fig1_label)

# Without the certificate: figures.json's rows.
os.remove(os.path.join(d, "certificate.json"))
figures.clear()
joints.torques_fig(context())
labels = {a.get_ylabel() for a in drawn("torques.png").axes if a.get_ylabel()}
check(labels == {"[N m (figures.json)]"}, "torques.png without a certificate: %s" % labels)

# The ZMP panel: figures.json's phases and the root polygon's bounds.
zmp.zmp_fig(context())
ax, ax_t = drawn("zmp.png").axes[:2]
outlines = [[tuple(p) for p in line.get_xydata()] for line in ax.get_lines()]
for phase in PHASES:
    want = [tuple(p) for p in phase["hull"] + phase["hull"][:1]]
    check(want in outlines, "zmp.png does not draw the phase hull %s (drawn: %s)" % (want, outlines))
legend = [t.get_text() for t in ax.get_legend().get_texts()]
check(any("r_sole, elsewhere" in t for t in legend), "zmp.png's legend names no phase's contacts: %s" % legend)
T = context().traj.t[-1]
check(any(("%.3g" % (0.4 * T)) in t for t in legend), "zmp.png's legend names no phase's times: %s" % legend)
bounds = sorted(line.get_ydata()[0] for line in ax_t.get_lines() if line.get_linestyle() == "--")
check(bounds == sorted([-0.07, 0.09, -0.03, 0.04]), "zmp.png's bounds over time %s" % bounds)
dotted = [line.get_xdata()[0] for line in ax_t.get_lines() if line.get_linestyle() == ":"]
check(len(dotted) == 1 and abs(dotted[0] - 0.4 * T) < 1e-12, "zmp.png's phase change at %s" % dotted)

if failures:
    print("FAIL:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("the figures' numbers come from certificate.json and figures.json: ok")
