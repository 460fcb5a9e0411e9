"""Every contact's normal force, friction ratio and centre of pressure (docs/method.md, section 7),
with the certificate's per-interval enclosures; the contacts' numbers from figures.json."""

import math

from .common import finite, in_windows, number, save


def row_boxes(ctx, kind, name):
    """{(t0, t1): (lo, hi, status)} of one row's certificate entries, by interval."""
    return {(t0, t1): (lo, hi, st) for (t0, t1, lo, hi, st) in ctx.cert.per_interval(kind, name)}


def draw_boxes(ax, boxes, scale=1.0, label="certified enclosure per interval"):
    colours = {"proven": "tab:green", "undecided": "tab:orange", "violated": "tab:red"}
    seen = set()
    for (t0, t1), (lo, hi, st) in sorted(boxes.items()):
        if finite(lo) and finite(hi):
            c = colours.get(st, "0.5")
            ax.fill_between([t0, t1], [lo * scale] * 2, [hi * scale] * 2, color=c, alpha=0.22, lw=0,
                            label=(label + (" (%s)" % st if st != "proven" else "")) if st not in seen else None)
            seen.add(st)


def row_lower_bounds(ctx, kind, name):
    """{(t0, t1): (lo, hi, status)} of one row by interval, lo its certified lower bound: the
    enclosure's, or for a proven row g >= lower (upper bound inf) the row's lower bound plus the
    certificate's margin where that is higher (the enclosure is the hull over the boxes of the
    bisection, the coarse ones included; the margin is the least distance of the proving boxes'
    bounds to the limit)."""
    out = {}
    for e in ctx.cert.entries:
        if e.get("kind") != kind or e.get("constraint") != name or e.get("interval", -1) < 0:
            continue
        t = e.get("t", [0, 0])
        enc = e.get("enclosure", [None, None])
        lo, hi = number(enc[0]), number(enc[1])
        b = e.get("bounds", [None, None])
        if e.get("status") == "proven" and number(b[1]) == math.inf and finite(number(b[0])):
            m = number(e.get("margin"))
            if finite(m) and m >= 0 and not (lo >= number(b[0]) + m):
                lo = number(b[0]) + m
        out[(number(t[0]), number(t[1]))] = (lo, hi, e.get("status", ""))
    return out


def worst_status(statuses):
    for s in ("violated", "undecided"):
        if s in statuses:
            return s
    return "proven"


def ratio_bounds(friction, normal, mu):
    """Per interval, an upper bound of |F_t| / F_z from the friction row g = mu^2 F_z^2 - |F_t|^2
    (certified lower bound a) and the normal force (enclosure [f0, f1], f0 > 0): |F_t|^2 / F_z^2 =
    mu^2 - g / F_z^2 <= mu^2 - a / f1^2 (a >= 0) or mu^2 - a / f0^2 (a < 0)."""
    out = {}
    for k, (a, _, st) in friction.items():
        if k not in normal or not finite(a):
            continue
        f0, f1, _ = normal[k]
        if not (finite(f0) and finite(f1) and f0 > 0):
            continue
        r2 = mu * mu - a / (f1 * f1 if a >= 0 else f0 * f0)
        out[k] = (0.0, math.sqrt(max(0.0, r2)), st)
    return out


def clip_polygon(poly, c, h):
    """The part of the convex polygon `poly` ([(x, y)]) where c . v <= h (Sutherland-Hodgman)."""
    out = []
    for i, p in enumerate(poly):
        q = poly[(i + 1) % len(poly)]
        dp, dq = c[0] * p[0] + c[1] * p[1] - h, c[0] * q[0] + c[1] * q[1] - h
        if dp <= 0:
            out.append(p)
        if (dp < 0 < dq) or (dq < 0 < dp):
            s = dp / (dp - dq)
            out.append((p[0] + s * (q[0] - p[0]), p[1] + s * (q[1] - p[1])))
    return out


def pyramid_ratio_bounds(faces, normal, coefs):
    """Per interval, an upper bound of |F_t| / F_z from the n faces of the friction pyramid,
    g_k = coef_k . (F_x, F_y, F_z) (coefs[k]: the face's coefficients as its row has them,
    figures.json; faces[k]: its certified lower bound a_k per interval), and the normal force
    (enclosure [f0, f1], f0 > 0): with v = F_t / F_z and d_k = -(coef_k,x, coef_k,y),
    d_k . v = coef_k,z - g_k / F_z <= h_k = coef_k,z - a_k / f1 (a_k >= 0) or coef_k,z - a_k / f0
    (a_k < 0), so v lies in the polygon {v : d_k . v <= h_k for every k} and |v| is at most its
    farthest vertex's norm. Intervals where a face or the normal force lacks a bound are left
    out, and so are those where the polygon is empty (rows violated)."""
    out = {}
    if len(faces) < 3 or len(coefs) != len(faces):
        return out
    for k, (f0, f1, st_n) in normal.items():
        if not (finite(f0) and finite(f1) and f0 > 0) or any(k not in f for f in faces):
            continue
        hs = []
        for face, c in zip(faces, coefs):
            a = face[k][0]
            hs.append(c[2] - a / (f1 if a >= 0 else f0) if finite(a) else math.inf)
        if not all(finite(h) for h in hs):
            continue
        r = 2.0 * max(abs(h) for h in hs) + 1.0
        poly = [(-r, -r), (r, -r), (r, r), (-r, r)]
        for c, h in zip(coefs, hs):
            poly = clip_polygon(poly, (-c[0], -c[1]), h)
            if not poly:
                break
        if not poly:
            continue
        st = worst_status([face[k][2] for face in faces])
        out[k] = (0.0, max(math.hypot(x, y) for x, y in poly), st)
    return out


def friction_ratio_bounds(ctx, contact, normal_kind, friction_kind, suffix):
    """{(t0, t1): (0, bound, status)}: the certified bound of |F_t| / F_z per interval of one
    contact (figures.json's entry), from its cone's row (friction_kind, e.g.
    `contact_friction[l_sole]`) or its pyramid's rows (`<friction_kind>_pyramid<suffix>.k`), and
    its normal-force row."""
    normal = row_lower_bounds(ctx, normal_kind, normal_kind + suffix)
    if contact["friction_model"] == "cone":
        return ratio_bounds(row_lower_bounds(ctx, friction_kind, friction_kind + suffix), normal, contact["mu"])
    pk = friction_kind + "_pyramid"
    coefs = contact.get("faces", [])
    faces = [row_lower_bounds(ctx, pk, "%s%s.%d" % (pk, suffix, k)) for k in range(len(coefs))]
    return pyramid_ratio_bounds(faces, normal, coefs)


def panels(ctx):
    """One panel per contact: the root's (its wrench is trajectory.csv's Fx..My), then each of
    `contacts:` (w:NAME.Fx..), with the certificate's enclosures of its rows."""
    traj = ctx.traj
    out = []
    root = ctx.facts.root_contact()
    if root and traj.has("Fz"):
        out.append(dict(name="%s (root)" % root["frame"], contact=root, windows=[(0.0, 1.0)],
                        F=[traj.get(k) for k in ("Fx", "Fy", "Fz", "Mx", "My")],
                        normal=row_boxes(ctx, "normal_force", "normal_force"),
                        ratio=friction_ratio_bounds(ctx, root, "normal_force", "friction", ""),
                        normal_kind="normal_force",
                        cop=[e for k in ("zmp_x_min", "zmp_x_max", "zmp_y_min", "zmp_y_max")
                             for e in ctx.cert.of_kind(k)]))
    for c in ctx.facts.extra_contacts():
        name = c["name"]
        cols = ["w:%s.%s" % (name, k) for k in ("Fx", "Fy", "Fz", "Mx", "My")]
        out.append(dict(name=name, contact=c, windows=[tuple(c["window"])],
                        F=[traj.get(k) if traj.has(k) else [0.0] * len(traj.t) for k in cols],
                        normal=row_boxes(ctx, "contact_normal_force", "contact_normal_force[%s]" % name),
                        ratio=friction_ratio_bounds(ctx, c, "contact_normal_force", "contact_friction",
                                                    "[%s]" % name),
                        normal_kind="contact_normal_force",
                        cop=[e for e in ctx.cert.of_kind("contact_cop")
                             if str(e.get("constraint", "")).startswith("contact_cop[%s]." % name)]))
    return out


def normal_panel(ax, pn, t, T):
    fmin = number(pn["contact"]["min_normal_force"])
    draw_boxes(ax, pn["normal"])
    ax.plot(t, pn["F"][2], color="black", lw=1.2, label="F_z (sampled)")
    if fmin > 0:
        ax.axhline(fmin, color="tab:red", ls="--", lw=1.0, label="minimum %.3g N" % fmin)
    for a, b in pn["windows"]:
        ax.axvspan(a * T, b * T, color="tab:blue", alpha=0.05, lw=0)
    ax.set_title("%s: normal force [N]" % pn["name"], fontsize=10)
    ax.set_ylabel("N")
    ax.legend(fontsize=7, loc="best")


def friction_panel(ax, pn, t, active):
    fx, fy, fz = pn["F"][:3]
    contact = pn["contact"]
    mu = contact["mu"]
    ratio = [math.hypot(a, b) / c if act and c > 1e-9 else float("nan") for a, b, c, act in zip(fx, fy, fz, active)]
    draw_boxes(ax, pn["ratio"], label="certified bound per interval")
    ax.plot(t, ratio, color="black", lw=1.2, label="|F_t| / F_z (sampled)")
    ax.axhline(mu, color="tab:red", ls="--", lw=1.0, label="mu = %.3g" % mu)
    sides = len(contact.get("faces", []))
    if contact["friction_model"] == "pyramid":
        mu_n = contact["faces"][0][2]
        ax.axhline(mu_n, color="tab:red", ls=":", lw=1.0,
                   label="the pyramid's faces: mu cos(pi/%d) = %.3g" % (sides, mu_n))
    ax.set_ylim(0, mu * 1.15)
    ax.set_title("%s: friction ratio (%s)" % (pn["name"], "cone" if contact["friction_model"] == "cone" else
                                               "%d-sided pyramid" % sides), fontsize=10)
    ax.legend(fontsize=7, loc="best")


def cop_panel(fig, ax, pn, t, active):
    poly = pn["contact"].get("polygon")
    if not poly:
        ax.axis("off")
        ax.set_title("%s: point contact (no CoP)" % pn["name"], fontsize=10)
        return
    fz, mx, my = pn["F"][2], pn["F"][3], pn["F"][4]
    xs = [v[0] for v in poly] + [poly[0][0]]
    ys = [v[1] for v in poly] + [poly[0][1]]
    ax.fill(xs, ys, color="tab:green", alpha=0.15)
    ax.plot(xs, ys, color="tab:green", lw=1.2, label="polygon")
    cx = [-b / c if act and c > 1e-9 else float("nan") for b, c, act in zip(my, fz, active)]
    cy = [a / c if act and c > 1e-9 else float("nan") for a, c, act in zip(mx, fz, active)]
    sc = ax.scatter(cx, cy, c=t, cmap="viridis", s=5, label="CoP (sampled)")
    fig.colorbar(sc, ax=ax, label="t [s]")
    proven = sum(e.get("status") == "proven" for e in pn["cop"])
    ax.set_title("%s: CoP in its polygon (%d/%d entries proven)" % (pn["name"], proven, len(pn["cop"])),
                 fontsize=10)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x [m] (contact frame)")
    ax.legend(fontsize=7, loc="best")


def contacts_fig(ctx):
    """Every contact's normal force, friction ratio and centre of pressure, with the certified
    enclosures of its rows per interval (the extra contacts' rows are on their wrench before the
    envelope, w-hat: equal to the wrench on the window's core)."""
    plt, traj = ctx.plt, ctx.traj
    if not [c for c in ctx.facts.extra_contacts() if traj.has("w:%s.Fz" % c["name"])]:
        return None  # no extra contact: zmp.png shows the root's (not a skipped figure)
    pns = panels(ctx)
    t = traj.t
    T = t[-1] if t else 1.0
    fig, axes = plt.subplots(len(pns), 3, figsize=(16, 3.4 * len(pns) + 0.8), squeeze=False,
                             gridspec_kw={"width_ratios": [1.3, 1.3, 1]})
    for (ax_n, ax_f, ax_c), pn in zip(axes, pns):
        active = [in_windows(tk, pn["windows"], T) for tk in t]
        normal_panel(ax_n, pn, t, T)
        friction_panel(ax_f, pn, t, active)
        cop_panel(fig, ax_c, pn, t, active)
    for a in axes[-1][:2]:
        a.set_xlabel("t [s]")
    fig.suptitle("Contacts: normal force, friction ratio and centre of pressure, certified per interval "
                 "(windows shaded)")
    fig.tight_layout()
    return save(fig, plt, ctx.out, "contacts.png")
