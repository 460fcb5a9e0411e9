"""Figs. 1 and 2 of the paper and the overview: the models.json row's Taylor models per interval."""

from .common import COLORS, Skip, finite, number, save
from .rows import csv_rounding, horner, model_set, true_series
from .stick import stick_data


def fig1(ctx):
    plt, models = ctx.plt, ctx.models
    if not models:
        raise Skip("no models.json")
    row = models.get("row", "?")
    unit = ctx.rows.unit(row)
    truth = true_series(row, ctx.rows.kind(row), ctx.traj, ctx.facts)
    sets = [(n, model_set(models, n, "rigorous")) for n in (5, 10)]
    sets = [(n, s) for n, s in sets if s]
    if not sets:
        raise Skip("models.json has no rigorous models")
    fig, axes = plt.subplots(2, len(sets), figsize=(6.5 * len(sets), 7.5), squeeze=False,
                             gridspec_kw={"height_ratios": [3, 2]})
    for col, (order, intervals) in enumerate(sets):
        ax, ax_err = axes[0][col], axes[1][col]
        if truth:
            ax.plot(truth[0], truth[1], color="black", lw=1.0, label=truth[2])
        else:
            for k, iv in enumerate(intervals):
                t0, t1 = number(iv["t"][0]), number(iv["t"][1])
                lo, hi = number(iv["sampled"][0]), number(iv["sampled"][1])
                ax.plot([t0, t1], [lo, lo], color="black", lw=0.8, label="sampled extrema" if k == 0 else None)
                ax.plot([t0, t1], [hi, hi], color="black", lw=0.8)
        max_rem = 0.0
        for k, iv in enumerate(intervals):
            t0, t1 = number(iv["t"][0]), number(iv["t"][1])
            c, h = number(iv["center"]), number(iv["half_width"])
            coef = [number(v) for v in iv["coefficients"]]
            r0, r1 = number(iv["remainder"][0]), number(iv["remainder"][1])
            max_rem = max(max_rem, r1 - r0)
            ts = [t0 + (t1 - t0) * i / 80.0 for i in range(81)]
            ps = [horner(coef, (t - c) / h) for t in ts]
            ax.fill_between(ts, [p + r0 for p in ps], [p + r1 for p in ps], color=COLORS[order], alpha=0.35,
                            lw=0, label="P(s) + R" if k == 0 else None)
            ax.plot(ts, ps, color=COLORS[order], lw=1.4, ls="--", label="order-%d polynomial P(s)" % order if k == 0 else None)
            ax.axvline(t0, color="0.85", lw=0.6, zorder=0)
            ax_err.fill_between([t0, t1], [r0, r0], [r1, r1], color=COLORS[order], alpha=0.3, lw=0,
                                label="remainder R" if k == 0 else None)
            if truth:
                et, ev = [], []
                for t, f in zip(truth[0], truth[1]):
                    if t0 <= t <= t1:
                        et.append(t)
                        ev.append(f - horner(coef, (t - c) / h))
                ax_err.plot(et, ev, ".", color="black", ms=2, label="f(t) - P(s(t))" if k == 0 else None)
        if truth and ctx.rows.kind(row) != "torque_change":
            # trajectory.csv holds 17 significant digits of t and f: below that the error is CSV rounding.
            eps = csv_rounding(truth[0], truth[1])
            ax_err.fill_between(truth[0], [-e for e in eps], eps, color="0.8", alpha=0.5, lw=0,
                                label="CSV rounding (17 digits)")
        ax.set_title("%s, order %d, remainder rigorous\nmax width of R: %.2g %s" % (row, order, max_rem, unit))
        ax.set_xlabel("t [s]")
        ax.set_ylabel("%s [%s]" % (row, unit))
        ax.legend(fontsize=8, loc="best")
        ax_err.set_title("model error and remainder, order %d" % order, fontsize=10)
        ax_err.set_xlabel("t [s]")
        ax_err.set_ylabel("f - P [%s]" % unit)
        ax_err.ticklabel_format(axis="y", style="sci", scilimits=(-2, 3))
        ax_err.legend(fontsize=8, loc="best")
    fig.suptitle("Taylor models of %s per interval (paper, Fig. 1)" % row)
    fig.tight_layout()
    return save(fig, plt, ctx.out, "fig1_torque_enclosure.png")


def fig2(ctx):
    plt, models = ctx.plt, ctx.models
    if not models:
        raise Skip("no models.json")
    row = models.get("row", "?")
    unit = ctx.rows.unit(row)
    variants = [(5, "none"), (5, "rigorous"), (10, "none"), (10, "rigorous")]
    sets = [(n, r, model_set(models, n, r)) for n, r in variants]
    sets = [(n, r, s) for n, r, s in sets if s]
    if not sets:
        raise Skip("models.json has no models")
    ref = sets[0][2]
    truth = true_series(row, ctx.rows.kind(row), ctx.traj, ctx.facts)
    fig, (ax, ax_o) = plt.subplots(2, 1, figsize=(11, 8), gridspec_kw={"height_ratios": [3, 2]})
    if truth:
        ax.plot(truth[0], truth[1], color="0.6", lw=0.8, label="continuous (trajectory.csv)")
    width = None
    missed = False
    for v, (order, rem, intervals) in enumerate(sets):
        for k, iv in enumerate(intervals):
            t0, t1 = number(iv["t"][0]), number(iv["t"][1])
            w = (t1 - t0) / (len(sets) + 2)
            width = w
            x = t0 + (v + 1.5) * w
            lo, hi = number(iv["enclosure"][0]), number(iv["enclosure"][1])
            slo, shi = number(iv["sampled"][0]), number(iv["sampled"][1])
            style = dict(color=COLORS[order], alpha=0.9 if rem == "rigorous" else 0.45,
                         hatch=None if rem == "rigorous" else "///", edgecolor=COLORS[order])
            ax.bar(x, hi - lo, bottom=lo, width=0.8 * w, label="order %d, remainder %s" % (order, rem) if k == 0 else None,
                   **style)
            if lo > slo or hi < shi:
                missed = True
                ax.plot([x], [hi if hi < shi else lo], "x", color="red", ms=7, mew=2)
            over = (hi - lo) / (shi - slo) - 1.0 if shi > slo else float("nan")
            if finite(over):
                ax_o.bar(x, max(over, 1e-12), width=0.8 * w, **style)
    for k, iv in enumerate(ref):
        t0, t1 = number(iv["t"][0]), number(iv["t"][1])
        slo, shi = number(iv["sampled"][0]), number(iv["sampled"][1])
        ax.plot([t0, t1], [slo, slo], color="black", lw=1.2, label="true extrema (sampled)" if k == 0 else None)
        ax.plot([t0, t1], [shi, shi], color="black", lw=1.2)
        for a in (ax, ax_o):
            a.axvline(t0, color="0.85", lw=0.6, zorder=0)
    if missed:
        ax.plot([], [], "x", color="red", mew=2, label="enclosure misses a sampled value")
    ends = [number(v) for _, _, s in sets for iv in s for v in iv["enclosure"] + iv["sampled"]]
    ends = [v for v in ends if finite(v)]
    if ends:  # bars set sticky edges: make room for every bar explicitly
        pad = 0.05 * (max(ends) - min(ends) or 1.0)
        ax.set_ylim(min(ends) - pad, max(ends) + pad)
    ax.set_title("Per-interval enclosures of %s (paper, Fig. 2)" % row)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("%s [%s]" % (row, unit))
    ax.legend(fontsize=8, loc="best")
    ax_o.set_yscale("log")
    ax_o.set_title("overestimation width(enclosure) / width(sampled range) - 1 (values below 1e-12 drawn at 1e-12)", fontsize=10)
    ax_o.set_xlabel("t [s]")
    ax_o.set_ylabel("relative overestimation [1]")
    fig.tight_layout()
    return save(fig, plt, ctx.out, "fig2_interval_extrema.png")


def overview_fig(ctx):
    """One picture of the plan: the motion (side view, 9 instants) and the models.json row with
    its certified per-interval enclosures and the order-10 polynomial +/- remainder."""
    plt, matplotlib = ctx.plt, ctx.matplotlib
    if not ctx.models:
        raise Skip("no models.json")
    frames, parents, how, picks, xs, ys, zs, centre, half = stick_data(ctx)
    if not parents:
        raise Skip("no links between frames (unknown model)")
    row = ctx.models.get("row", "?")
    kind, unit = ctx.rows.kind(row), ctx.rows.unit(row)
    truth = true_series(row, kind, ctx.traj, ctx.facts)
    n = len(ctx.traj.t)
    picks = sorted({int(round(k * (n - 1) / 8.0)) for k in range(9)})
    cmap = matplotlib.colormaps["viridis"] if hasattr(matplotlib, "colormaps") else plt.get_cmap("viridis")
    t_end = ctx.traj.t[-1] or 1.0
    fig, (ax, ax_r) = plt.subplots(1, 2, figsize=(13, 5.2), gridspec_kw={"width_ratios": [1, 1.6]})
    for k in picks:
        c = cmap(ctx.traj.t[k] / t_end)
        for ch, pa in parents.items():
            ax.plot([xs[pa][k], xs[ch][k]], [zs[pa][k], zs[ch][k]], color=c, lw=1.6, alpha=0.8)
    for f in [f for f in frames if f in parents and f not in parents.values()]:
        ax.plot(xs[f], zs[f], color="tab:red", lw=0.9)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("z [m]")
    ax.set_title("the motion, side view (colour: time, red: end-frame paths)", fontsize=10)
    ax.grid(True, lw=0.3)
    sm = matplotlib.cm.ScalarMappable(cmap=cmap, norm=matplotlib.colors.Normalize(0, t_end))
    fig.colorbar(sm, ax=ax, shrink=0.8, label="t [s]")
    boxes = ctx.cert.per_interval(kind, row)
    for k, (t0, t1, lo, hi, status) in enumerate(boxes):
        if finite(lo) and finite(hi):
            ax_r.fill_between([t0, t1], [lo, lo], [hi, hi], color="tab:green" if status == "proven" else "tab:red",
                              alpha=0.25, lw=0, label="certified enclosure per interval" if k == 0 else None)
    if truth:
        ax_r.plot(truth[0], truth[1], color="black", lw=2.2, alpha=0.6, label="true value")
    intervals = model_set(ctx.models, 10, "rigorous") or []
    rem = max([number(iv["remainder"][1]) - number(iv["remainder"][0]) for iv in intervals] or [0.0])
    for k, iv in enumerate(intervals):
        t0, t1 = number(iv["t"][0]), number(iv["t"][1])
        c, h = number(iv["center"]), number(iv["half_width"])
        coef = [number(v) for v in iv["coefficients"]]
        ts = [t0 + (t1 - t0) * i / 60.0 for i in range(61)]
        ax_r.plot(ts, [horner(coef, (t - c) / h) for t in ts], color=COLORS[10], lw=1.1, ls="--",
                  label="order-10 Taylor polynomial (remainder width <= %.2g %s)" % (rem, unit) if k == 0 else None)
    ax_r.set_xlabel("t [s]")
    ax_r.set_ylabel("%s [%s]" % (row, unit))
    proven, total = ctx.cert.status_count(set(e.get("kind") for e in ctx.cert.entries))
    ax_r.set_title("%s: enclosures on every interval%s" % (row, " (certificate: %d/%d proven)" % (proven, total) if total else ""),
                   fontsize=10)
    ax_r.legend(fontsize=8, loc="best")
    fig.tight_layout()
    return save(fig, plt, ctx.out, "kick_overview.png")
