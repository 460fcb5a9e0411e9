"""DIR/sim of `sipline simulate DIR`: the replay in MuJoCo against the plan."""

import math
import os

from .common import save
from .inputs import Trajectory, load_json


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
