"""Each collision pair over time: its least clearance row with the certified enclosures, and the gap."""

from .common import Skip, finite, number, save


def clearance_fig(ctx):
    """Each collision pair over time: the least of its clearance rows g (the sampled value) with the
    certified enclosure of that least value per interval ([min of lowers, min of uppers] over the
    pair's rows) and the witnesses of violated entries; beside it the true gap of the covering
    surfaces (trajectory.csv) against the pair's minimum clearance."""
    plt, traj = ctx.plt, ctx.traj
    if not ctx.collisions or not ctx.collisions.get("pairs"):
        return None  # no collision rows: nothing to show (not a skipped figure)
    pairs = [p for p in ctx.collisions["pairs"] if traj.has("g:%s|%s" % (p["a"], p["b"]))]
    if not pairs:
        raise Skip("trajectory.csv has no g: columns of the collision pairs")
    by_name = {}
    for e in ctx.cert.of_kind("clearance"):
        by_name.setdefault(e.get("constraint"), []).append(e)
    fig, axes = plt.subplots(len(pairs), 2, figsize=(14, 2.9 * len(pairs) + 0.8), squeeze=False, sharex=True)
    for (ax, ax_gap), p in zip(axes, pairs):
        key = "%s|%s" % (p["a"], p["b"])
        rows = set(p.get("rows", []))
        boxes = {}
        witnesses = []
        for name in rows:
            for e in by_name.get(name, []):
                t = e.get("t", [0, 0])
                enc = e.get("enclosure", [None, None])
                k = (number(t[0]), number(t[1]))
                lo, hi = number(enc[0]), number(enc[1])
                st = e.get("status", "")
                old = boxes.get(k)
                rank = {"violated": 2, "undecided": 1}.get(st, 0)
                if old is None:
                    boxes[k] = [lo, hi, rank]
                else:
                    old[0], old[1], old[2] = min(old[0], lo), min(old[1], hi), max(old[2], rank)
                w = e.get("witness")
                if st == "violated" and w:
                    witnesses.append((number(w.get("t")), number(w.get("value")), number(w.get("depth", float("nan")))))
        colours = {0: "tab:green", 1: "tab:orange", 2: "tab:red"}
        seen = set()
        for (t0, t1), (lo, hi, rank) in sorted(boxes.items()):
            if finite(lo) and finite(hi):
                label = {0: "certified enclosure (proven)", 1: "enclosure (undecided)",
                         2: "enclosure (violated)"}[rank]
                ax.fill_between([t0, t1], [lo, lo], [hi, hi], color=colours[rank], alpha=0.22, lw=0,
                                label=label if rank not in seen else None)
                seen.add(rank)
        ax.plot(traj.t, traj.get("g:" + key), color="black", lw=1.2, label="least g of the pair's rows (sampled)")
        ax.axhline(0.0, color="tab:red", ls="--", lw=1.0, label="g = 0")
        if witnesses:
            ax.plot([w[0] for w in witnesses], [w[1] for w in witnesses], "x", color="tab:red", ms=6,
                    label="witnesses of violation")
        ax.set_title("%s – %s: %d rows" % (p["a"], p["b"], len(rows)), fontsize=10)
        ax.set_ylabel("g [m^2, m: plane, box]")
        ax.legend(fontsize=7, loc="best")
        ax.ticklabel_format(axis="y", style="sci", scilimits=(-3, 3))
        if traj.has("gap:" + key):
            ax_gap.plot(traj.t, traj.get("gap:" + key), color="tab:blue", lw=1.2,
                        label="least gap of the covering surfaces")
            ax_gap.axhline(number(p.get("clearance", 0.0)), color="tab:red", ls="--", lw=1.0,
                           label="minimum clearance %.3g m" % number(p.get("clearance", 0.0)))
            deepest = [w for w in witnesses if finite(w[2])]
            if deepest:
                w = max(deepest, key=lambda w: w[2])
                ax_gap.set_title("deepest witness: t = %.3f s, %.1f mm inside the clearance" % (w[0], 1e3 * w[2]),
                                 fontsize=9)
            ax_gap.set_ylabel("gap [m]")
            ax_gap.legend(fontsize=7, loc="best")
    for a in axes[-1]:
        a.set_xlabel("t [s]")
    fig.suptitle("Collision pairs: clearance rows with their certified enclosures, and the true gap")
    fig.tight_layout()
    return save(fig, plt, ctx.out, "clearance.png")
