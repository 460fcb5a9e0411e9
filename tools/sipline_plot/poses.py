"""The held frames' pose errors with their tolerance and certified bounds."""

from .common import Skip, finite, save
from .rows import row_argument

# How each kind of pose row is drawn: its label and scale (m drawn in mm); None: a folder without
# certificate.json and figures.json, whose rows' kinds are unknown.
GROUPS = [("hold_position", "position error [mm]", 1e3), ("hold_rotation", "rotation matrix error [1]", 1.0),
          (None, "pose error [row units]", 1.0)]
TITLES = {"hold_position": "position p(t) - p(0)", "hold_rotation": "rotation: entries ab of R(t) - R(0)",
          None: "pose error (kinds unknown: no certificate.json or figures.json)"}


def hold_fig(ctx):
    traj, plt = ctx.traj, ctx.plt
    errs = traj.names("err")
    if not errs:
        raise Skip("trajectory.csv has no err: columns (no held pose)")
    groups = [(k, y, s, [e for e in errs if ctx.rows.kind(e) == k]) for k, y, s in GROUPS]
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
        frame = ctx.facts.rows.get(names[0], {}).get("frame") or row_argument(names[0])
        ax.set_title("%s of %s" % (TITLES[kind], frame))
        ax.set_ylabel(ylabel)
        ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
        ax.ticklabel_format(axis="y", style="sci", scilimits=(-3, 3))
    axes[-1][0].set_xlabel("t [s]")
    fig.suptitle("Held pose error with its certified tolerance")
    fig.tight_layout()
    return save(fig, plt, ctx.out, "hold_pose_error.png")
