#!/usr/bin/env python3
"""Certified and grid plans side by side in MuJoCo.

  python3 tools/simulate_table.py SIPLINE DIR... [-- SIMULATE_ARGS]
      runs `sipline simulate DIR --progress quiet` on each plan folder (arguments after `--` go
      to every run, e.g. `-- --contact-timeconst 0.02`) and prints one Markdown table: the plan's
      certificate summary, whether the robot stood, the joint tracking error, the largest sole
      slip (and how far the plan itself moved that sole while it held it), tilt, the torque
      beyond the limits and the share of time each sole's simulated normal force lay inside its
      certified enclosure. Everything comes from the folders' certificate.json and the runs'
      metrics.json.
  python3 tools/simulate_table.py SIPLINE --plan OUT [-- SIMULATE_ARGS]
      plans the comparison of docs/simulate.md into OUT first — kick, squat, step and lean
      certified and on 10- and 20-instant grids, the squat with its held sole's old 5 mm tolerance
      and the step with its held soles' tolerances tightened (OUT/*-held-*.yaml: copies of the
      examples) — then prints the
      table of all of them (a plan that fails to plan is a row saying so).
  python3 tools/simulate_table.py --figure PNG CERTIFIED_DIR GRID_DIR
      one figure of two simulated plans side by side (their DIR/sim, after the table's runs):
      the largest joint tracking error, each sole's normal force against the plan's, the base's
      tilt.

Exit status 0 when every simulation ran (whatever the verdicts), 2 otherwise.
"""

import json
import os
import subprocess
import sys
import time

# The comparison's plans: (folder, example, `sipline plan` arguments).
EXAMPLES = ["kick", "squat", "step", "lean_reach"]
# Held soles' tolerances changed: position tolerance [m], orientation tolerance [rad], and the
# folder whose solution seeds the plan (--start; None: from standing still). The squat at the
# 5 mm / 0.02 rad it had before its file took 0.5 mm / 0.002 rad (issue 33: the 1 mm slip
# target); the step tightened below the 1 mm slip target (the step's at 0.5 mm did not converge in
# 120 outer iterations from standing still without the torsion rows and is started from the
# step's own plan).
HELD = [("squat", 0.005, 0.02, None), ("step", 0.001, 0.005, None),
        ("step", 0.0005, 0.002, "step")]


def certificate_summary(d):
    try:
        with open(os.path.join(d, "certificate.json")) as f:
            s = json.load(f).get("summary", {})
        return "%d / %d / %d" % (s.get("proven", 0), s.get("violated", 0), s.get("undecided", 0))
    except (OSError, ValueError):
        return "–"


def mm(x):
    return "%.2f" % (1e3 * x)


def held_variant(root, example, position, orientation, path):
    """Writes a copy of examples/EXAMPLE.yaml with every extra contact's tolerances replaced (the
    robot's URDF made absolute) to path."""
    import yaml

    with open(os.path.join(root, "examples", example + ".yaml")) as f:
        problem = yaml.safe_load(f)
    urdf = problem["robot"]["urdf"]
    problem["robot"]["urdf"] = os.path.normpath(os.path.join(root, "examples", urdf))
    for c in problem.get("contacts", []):
        c["position_tolerance"] = position
        c["orientation_tolerance"] = orientation

    class NoAliases(yaml.SafeDumper):
        def ignore_aliases(self, data):
            return True

    with open(path, "w") as f:
        f.write("# examples/%s.yaml with its held soles' tolerances %g m, %g rad "
                "(tools/simulate_table.py --plan)\n" % (example, position, orientation))
        yaml.dump(problem, f, Dumper=NoAliases, sort_keys=False)


def plan_all(sipline, out):
    """Plans the comparison into out; returns the folders in table order."""
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    os.makedirs(out, exist_ok=True)
    jobs = []
    for x in EXAMPLES:
        problem = os.path.join(root, "examples", x + ".yaml")
        jobs.append((x, problem, []))
        for n in (10, 20):
            jobs.append(("%s-grid-%d" % (x, n), problem, ["--method", "grid", "--grid-points", str(n)]))
    for x, position, orientation, start in HELD:
        name = "%s-held-%gmm" % (x, 1e3 * position)
        path = os.path.join(out, name + ".yaml")
        held_variant(root, x, position, orientation, path)
        extra = ["--start", os.path.join(out, start, "solution.json")] if start else []
        jobs.append((name, path, extra))
    dirs = []
    for name, problem, extra in jobs:
        d = os.path.join(out, name)
        t0 = time.time()
        with open(d + ".log", "w") as log:
            p = subprocess.run([sipline, "plan", problem, "--out", d, "--progress", "quiet"] + extra,
                               stdout=log, stderr=subprocess.STDOUT)
        print("planned %s: exit %d, %.1f s" % (name, p.returncode, time.time() - t0), file=sys.stderr)
        dirs.append(d)
    return dirs


def table(sipline, dirs, extra):
    """The Markdown table's lines and whether every simulation ran."""
    lines = ["| plan | certificate (proven / violated / undecided) | in MuJoCo | joint tracking max / RMS "
             "[rad] | sole slip max [mm] (contact) | a held sole's planned motion max [mm] (contact) "
             "| sole tilt max [rad] | torque beyond limit [N m] | planned moment about a sole's normal "
             "beyond friction (share of time, worst ratio) | normal force inside its enclosure "
             "| simulate wall [s] |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    ok = True
    for d in dirs:
        name = os.path.basename(os.path.normpath(d))
        if not os.path.isfile(os.path.join(d, "solution.json")):
            lines.append("| %s | no plan (see %s.log) | | | | | | | | | |" % (name, os.path.normpath(d)))
            ok = False
            continue
        t0 = time.time()
        p = subprocess.run([sipline, "simulate", d, "--progress", "quiet"] + extra, capture_output=True,
                           text=True)
        wall = time.time() - t0
        path = os.path.join(d, "sim", "metrics.json")
        if p.returncode not in (0, 1) or not os.path.isfile(path):
            print("error: sipline simulate %s: exit %d\n%s" % (d, p.returncode, p.stderr), file=sys.stderr)
            lines.append("| %s | %s | simulate failed (exit %d) | | | | | | | | |" % (
                name, certificate_summary(d), p.returncode))
            ok = False
            continue
        with open(path) as f:
            m = json.load(f)
        stood = "FELL at %.2f s" % m["fell_at"] if m["fell"] else "stands"
        slip = max(m["contacts"], key=lambda c: c["max_slip"]) if m["contacts"] else None
        inside = ", ".join("%s %.0f %%" % (c["name"], 100 * c["normal_force_inside_enclosure"])
                           for c in m["contacts"] if c["normal_force_inside_enclosure"] is not None)
        moved = max(m["contacts"], key=lambda c: c["max_planned_motion"]) if m["contacts"] else None
        torsion = ", ".join("%s %.0f %% (%.1fx)" % (c["name"], 100 * c["planned_torsion_beyond_friction"],
                                                   c["planned_torsion_ratio_max"])
                            for c in m["contacts"] if c.get("planned_torsion_beyond_friction"))
        lines.append("| %s | %s | %s | %.2g / %.2g | %s | %s | %.3f | %s | %s | %s | %.2f |" % (
            name, certificate_summary(d), stood, m["tracking"]["max"], m["tracking"]["rms"],
            "%s (%s)" % (mm(slip["max_slip"]), slip["name"]) if slip else "–",
            "%s (%s)" % (mm(moved["max_planned_motion"]), moved["name"])
            if moved and moved["max_planned_motion"] > 0 else "0",
            m["max_tilt"], "%.1f" % m["torque_beyond_limit"]["max"] if m["torque_beyond_limit"]["max"] > 0 else "0",
            torsion or "none", inside or "–", wall))
    return lines, ok


def read_csv(path):
    import csv

    with open(path) as f:
        rows = list(csv.reader(f))
    head = rows[0]
    cols = list(zip(*[[float(v) for v in r] for r in rows[1:]]))
    return {h: c for h, c in zip(head, cols)}


def figure(png, dirs, reexec=False):
    """Two simulated plans side by side: tracking, normal forces, tilt. Without matplotlib: 2 (or,
    with reexec, this script again under Debian's /usr/bin/python3, which has it)."""
    try:
        import matplotlib
    except ImportError:
        system = "/usr/bin/python3"
        if reexec and os.environ.get("SIPLINE_PLOT_REEXEC") != "1" and os.access(system, os.X_OK):
            os.environ["SIPLINE_PLOT_REEXEC"] = "1"
            os.execv(system, [system] + sys.argv)
        print("error: --figure needs matplotlib (Debian: apt-get install python3-matplotlib)",
              file=sys.stderr)
        return 2
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(3, len(dirs), figsize=(6.5 * len(dirs), 8.5), sharex="col", squeeze=False)
    for k, d in enumerate(dirs):
        sim = read_csv(os.path.join(d, "sim", "sim.csv"))
        with open(os.path.join(d, "sim", "metrics.json")) as f:
            m = json.load(f)
        t = sim["t"]
        errs = [h for h in sim if h.startswith("err:")]
        worst = [max(abs(sim[h][i]) for h in errs) for i in range(len(t))]
        ax = axes[0][k]
        ax.semilogy(t, [max(v, 1e-6) for v in worst], lw=1, color="C0", label="largest |q_sim - q_plan|")
        ax.axhline(1e-2, color="k", ls=":", lw=0.8, label="0.01 rad (issue 33)")
        ax.set_ylabel("joint tracking error [rad]")
        ax.legend(fontsize=7, loc="upper left")
        title = os.path.basename(os.path.normpath(d))
        verdict = "fell at %.2f s" % m["fell_at"] if m["fell"] else "stands"
        ax.set_title("%s (certificate %s): %s" % (title, certificate_summary(d), verdict), fontsize=10)
        ax = axes[1][k]
        soles = [h[3:] for h in sim if h.startswith("Fz:")]
        top = 1.0
        for j, c in enumerate(soles):
            ax.plot(t, sim["Fz:" + c], color="C%d" % j, lw=1, label="%s MuJoCo" % c)
            ax.plot(t, sim["Fz_plan:" + c], color="C%d" % j, lw=1, ls="--", label="%s plan" % c)
            top = max(top, max(sim["Fz_plan:" + c]))
        ax.set_ylim(-0.1 * top, 1.6 * top)
        ax.set_ylabel("sole normal force [N]")
        ax.legend(fontsize=7, loc="upper left", ncol=2)
        ax = axes[2][k]
        ax.semilogy(t, [max(v, 1e-5) for v in sim["base:tilt"]], lw=1, color="C3", label="base (right foot) tilt")
        ax.set_ylabel("tilt [rad]")
        ax.set_xlabel("t [s]")
        if m["fell"]:
            for a in (row[k] for row in axes):
                a.axvspan(m["fell_at"], t[-1], color="r", alpha=0.08)
            ax.axvline(m["fell_at"], color="r", lw=1, label="fallen (CoM 0.1 m from the plan's)")
        ax.legend(fontsize=7, loc="upper left")
    fig.suptitle("MuJoCo %s replays (sipline simulate, default settings)" % m.get("mujoco", "?"), fontsize=11)
    fig.tight_layout()
    fig.savefig(png, dpi=90)
    print("wrote", png)
    return 0


def main(argv):
    if len(argv) >= 1 and argv[0] == "--figure":
        if len(argv) < 3:
            print(__doc__, file=sys.stderr)
            return 2
        return figure(argv[1], argv[2:], reexec=True)
    if len(argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    extra = []
    if "--" in argv:
        i = argv.index("--")
        argv, extra = argv[:i], argv[i + 1:]
    sipline = argv[0]
    if argv[1] == "--plan":
        if len(argv) != 3:
            print(__doc__, file=sys.stderr)
            return 2
        dirs = plan_all(sipline, argv[2])
    else:
        dirs = argv[1:]
    lines, ok = table(sipline, dirs, extra)
    print("\n".join(lines))
    return 0 if ok else 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
