"""The ZMP path in the support polygon of the contacts in place, and over time."""

from .common import Skip, save

PHASE_COLOURS = ["tab:green", "tab:purple", "tab:brown", "tab:cyan", "tab:olive"]


def _closed(poly):
    return [v[0] for v in poly] + [poly[0][0]], [v[1] for v in poly] + [poly[0][1]]


def draw_support_phases(ax, phases, T):
    """Each phase's support polygon (figures.json `support`: the hull of the contacts in place, in
    the sole frame); one phase (the root's contact alone all along) is the support polygon."""
    for k, phase in enumerate(phases):
        xs, ys = _closed(phase["hull"])
        colour = PHASE_COLOURS[k % len(PHASE_COLOURS)]
        if len(phases) == 1:
            ax.fill(xs[:-1], ys[:-1], color=colour, alpha=0.15, label="support polygon")
            ax.plot(xs, ys, color=colour, lw=1.2)
            continue
        a, b = phase["window"]
        ax.fill(xs[:-1], ys[:-1], color=colour, alpha=0.07)
        ax.plot(xs, ys, color=colour, lw=1.2, ls=("-", "--", ":")[k % 3],
                label="support, t in [%.3g, %.3g] s: %s" % (a * T, b * T, ", ".join(phase["contacts"])))


def zmp_fig(ctx):
    traj, plt = ctx.traj, ctx.plt
    if not (traj.has("zmp_x") and traj.has("zmp_y")):
        raise Skip("trajectory.csv has no zmp_x, zmp_y columns")
    root = ctx.facts.root_contact()
    if ctx.facts.present and root is None:
        raise Skip("the problem has no contact constraint (no support polygon, ZMP not meaningful)")
    zx, zy, t = traj.get("zmp_x"), traj.get("zmp_y"), traj.t
    fig, (ax, ax_t) = plt.subplots(1, 2, figsize=(12, 5), gridspec_kw={"width_ratios": [1, 1.3]})
    phases = ctx.facts.support
    draw_support_phases(ax, phases, t[-1])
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
    if root:  # the root's ZMP rows bound the ZMP of its wrench by its own polygon
        xs, ys = [v[0] for v in root["polygon"]], [v[1] for v in root["polygon"]]
        for v, c in ((min(xs), "tab:blue"), (max(xs), "tab:blue"), (min(ys), "tab:orange"), (max(ys), "tab:orange")):
            ax_t.axhline(v, color=c, ls="--", lw=0.9)
    for phase in phases[1:]:
        ax_t.axvline(phase["window"][0] * t[-1], color="0.6", ls=":", lw=0.9)
    ax_t.set_xlabel("t [s]")
    ax_t.set_ylabel("ZMP [m] (sole frame)")
    ax_t.set_title("ZMP over time, bounds dashed" + (", support phases dotted" if len(phases) > 1 else ""))
    ax_t.legend(fontsize=8)
    fig.tight_layout()
    return save(fig, plt, ctx.out, "zmp.png")
