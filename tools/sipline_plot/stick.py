"""The robot as a stick figure: 6 instants in 3D, and 9 overlaid."""

from .common import Skip, in_windows, save
from .geometry import draw_obstacles, draw_spheres
from .inputs import heuristic_parents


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
    contact = ctx.facts.root_contact()
    if contact and contact["frame"] == ctx.facts.root:
        poly = contact["polygon"] + contact["polygon"][:1]
        ax.plot([v[0] for v in poly], [v[1] for v in poly], [0] * len(poly), color="tab:green", lw=1.2)


def draw_contacts(ax, ctx, k, xs, ys, zs):
    """The contacts in place at sample k: a green square at each extra contact's frame origin
    (`contacts:`, while its window holds) and at the root's contact frame."""
    T = ctx.traj.t[-1] if ctx.traj.t else 1.0
    tk = ctx.traj.t[k]
    marked = []
    root = ctx.facts.root_contact()
    if root and root["frame"] in xs:
        marked.append(root["frame"])
    for c in ctx.facts.extra_contacts():
        if c["frame"] in xs and in_windows(tk, [c["window"]], T):
            marked.append(c["frame"])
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
    if ctx.facts.extra_contacts():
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
