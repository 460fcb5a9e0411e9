"""Collision geometry in a 3D axis: collisions.json's obstacles, the covering spheres (centres
from trajectory.csv's cx:/cy:/cz: columns)."""

import math

from .common import number


def sphere_mesh(c, r, n=10):
    us = [2 * math.pi * i / n for i in range(n + 1)]
    vs = [math.pi * j / (n // 2) for j in range(n // 2 + 1)]
    x = [[c[0] + r * math.cos(u) * math.sin(v) for u in us] for v in vs]
    y = [[c[1] + r * math.sin(u) * math.sin(v) for u in us] for v in vs]
    z = [[c[2] + r * math.cos(v) for u in us] for v in vs]
    return x, y, z


def draw_wire_sphere(ax, c, r, color, alpha, lw=0.4, n=10):
    import numpy  # matplotlib's own dependency
    x, y, z = (numpy.array(v) for v in sphere_mesh(c, r, n))
    ax.plot_wireframe(x, y, z, color=color, alpha=alpha, linewidth=lw)


def box_edges(centre, half, rot):
    """The 12 edges of a box (centre, half-extents, rotation rows) as point pairs."""
    corners = {}
    for sx in (-1, 1):
        for sy in (-1, 1):
            for sz in (-1, 1):
                local = (sx * half[0], sy * half[1], sz * half[2])
                corners[(sx, sy, sz)] = [centre[i] + sum(rot[i][j] * local[j] for j in range(3)) for i in range(3)]
    edges = []
    for a, pa in corners.items():
        for b, pb in corners.items():
            if a < b and sum(x != y for x, y in zip(a, b)) == 1:
                edges.append((pa, pb))
    return edges


def draw_obstacles(ax, coll, centre, half):
    """Obstacles of collisions.json in a 3D axis (a plane as a square patch of the view's size)."""
    for o in coll.get("obstacles", []):
        t = o.get("type")
        if t == "sphere":
            draw_wire_sphere(ax, o["centre"], number(o["radius"]), "tab:purple", 0.5, n=14)
        elif t == "capsule":
            a, b, r = o["a"], o["b"], number(o["radius"])
            d = [b[i] - a[i] for i in range(3)]
            length = math.sqrt(sum(v * v for v in d)) or 1.0
            u = [v / length for v in d]
            # Two unit vectors normal to the axis.
            helper = [1.0, 0.0, 0.0] if abs(u[0]) < 0.9 else [0.0, 1.0, 0.0]
            n1 = [u[1] * helper[2] - u[2] * helper[1], u[2] * helper[0] - u[0] * helper[2],
                  u[0] * helper[1] - u[1] * helper[0]]
            l1 = math.sqrt(sum(v * v for v in n1))
            n1 = [v / l1 for v in n1]
            n2 = [u[1] * n1[2] - u[2] * n1[1], u[2] * n1[0] - u[0] * n1[2], u[0] * n1[1] - u[1] * n1[0]]
            for k in range(12):
                ang = 2 * math.pi * k / 12
                off = [r * (math.cos(ang) * n1[i] + math.sin(ang) * n2[i]) for i in range(3)]
                ax.plot([a[0] + off[0], b[0] + off[0]], [a[1] + off[1], b[1] + off[1]],
                        [a[2] + off[2], b[2] + off[2]], color="tab:purple", lw=0.6, alpha=0.6)
            for e in (a, b):
                draw_wire_sphere(ax, e, r, "tab:purple", 0.35, n=10)
        elif t == "box":
            for pa, pb in box_edges(o["centre"], o["half_extents"], o["rotation"]):
                ax.plot([pa[0], pb[0]], [pa[1], pb[1]], [pa[2], pb[2]], color="tab:purple", lw=1.0, alpha=0.8)
        elif t == "plane":
            p, n = o["point"], o["normal"]
            helper = [1.0, 0.0, 0.0] if abs(n[0]) < 0.9 else [0.0, 1.0, 0.0]
            e1 = [n[1] * helper[2] - n[2] * helper[1], n[2] * helper[0] - n[0] * helper[2],
                  n[0] * helper[1] - n[1] * helper[0]]
            l1 = math.sqrt(sum(v * v for v in e1))
            e1 = [v / l1 for v in e1]
            e2 = [n[1] * e1[2] - n[2] * e1[1], n[2] * e1[0] - n[0] * e1[2], n[0] * e1[1] - n[1] * e1[0]]
            sq = [(-1, -1), (1, -1), (1, 1), (-1, 1), (-1, -1)]
            pts = [[p[i] + half * (a * e1[i] + b * e2[i]) for i in range(3)] for a, b in sq]
            ax.plot([q[0] for q in pts], [q[1] for q in pts], [q[2] for q in pts], color="tab:purple", lw=1.0,
                    alpha=0.6)


def draw_spheres(ax, coll, traj, k):
    """The covering spheres of the collision pairs at sample k (their centres from trajectory.csv)."""
    for s in coll.get("spheres", []):
        name = s["name"]
        if not all(traj.has(a + ":" + name) for a in ("cx", "cy", "cz")):
            continue
        c = [traj.get(a + ":" + name)[k] for a in ("cx", "cy", "cz")]
        draw_wire_sphere(ax, c, number(s["radius"]), "tab:orange", 0.35, lw=0.3, n=8)
