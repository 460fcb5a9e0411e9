"""One small panel per joint: positions, velocities, torques with their limits and enclosures."""

from .common import Skip, finite, save


def grid_axes(plt, n, title):
    cols = min(6, max(1, n))
    rows = (n + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(3.1 * cols, 2.3 * rows + 0.8), squeeze=False, sharex=True)
    flat = [a for r in axes for a in r]
    for a in flat[n:]:
        a.axis("off")
    fig.suptitle(title)
    return fig, flat, cols


def joint_unit(ctx, row, joint, units):
    """The unit of a joint's panel: its row's in the certificate (`row`, e.g. position[J]), else
    by the joint's type (figures.json), else the revolute one."""
    prismatic = ctx.facts.joint_types.get(joint) == "prismatic"
    return ctx.rows.unit(row, None) or (units[1] if prismatic else units[0])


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
        row = "%s[%s]" % (kind.split("_")[0], j)
        b = ctx.cert.bounds(kind, row)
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
            ax.set_ylabel("[%s]" % joint_unit(ctx, row, j, units), fontsize=8)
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
