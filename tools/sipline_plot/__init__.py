"""Figures of a sipline plan (`sipline plot DIR`, tools/plot.py): one module per family of panels.

Reads what `sipline plan` wrote into DIR (inputs.py; formats: docs/certificate-format.md) and
writes PNGs into PNGDIR (default DIR/plots). Every number comes from those files: the rows'
kinds and units from certificate.json's entries (else figures.json's rows), the spline, the URDF
and the contacts from figures.json. A figure whose inputs are missing is skipped with a message.
Exit status of main: 0 when at least one figure was written, 1 when none was, 2 on bad usage or
when DIR has no trajectory.csv, 3 when matplotlib is missing.
"""

import argparse
import os

from .clearance import clearance_fig
from .common import Skip, import_matplotlib, note
from .contacts import contacts_fig
from .inputs import Certificate, Facts, RowInfo, Trajectory, control_points, load_json, same_problem, urdf_structure
from .joints import joints_fig, torques_fig, velocities_fig
from .models import fig1, fig2, overview_fig
from .poses import hold_fig
from .simulation import simulation_fig
from .stick import stick_fig, stick_overlay_fig
from .zmp import zmp_fig

FIGURES = [fig1, fig2, joints_fig, velocities_fig, torques_fig, zmp_fig, hold_fig, stick_fig, stick_overlay_fig,
           overview_fig, clearance_fig, contacts_fig, simulation_fig]


class Context:
    """What the figures read: the plan's files (load) and matplotlib."""

    def load(self, directory):
        def read(name):
            return same_problem(load_json(os.path.join(directory, name)), self.solution, name)

        self.dir = directory
        self.solution = load_json(os.path.join(directory, "solution.json"))
        self.models = read("models.json")
        self.cert = Certificate(read("certificate.json"))
        self.collisions = read("collisions.json")
        self.facts = Facts(read("figures.json"))
        if self.solution and not self.facts.present:
            note("%s has no figures.json (a plan of an older sipline?): no control points, support "
                 "polygons or contacts; plan again for them" % directory)
        self.rows = RowInfo(self.cert, self.facts)
        self.urdf_parents = urdf_structure(self.facts.urdf)[0] if self.facts.urdf else {}
        self.control_points = control_points(self.solution, self.facts)
        return self


def output_dir(args):
    """DIR/plots or --out, made; None (with a message) when it cannot be."""
    out = args.out or os.path.join(args.dir, "plots")
    if os.path.exists(out) and not os.path.isdir(out):
        note("error: %s exists and is not a directory: remove it or choose another --out" % out)
        return None
    try:
        os.makedirs(out, exist_ok=True)
    except OSError as e:
        note("error: cannot create the figure directory %s: %s" % (out, e.strerror or e))
        return None
    return out


def draw(ctx):
    """Every figure; returns the paths written. One broken figure does not cost the others."""
    written = []
    for f in FIGURES:
        try:
            path = f(ctx)
            if path:
                written.append(path)
        except Skip as e:
            note("skipped %s: %s" % (f.__name__.replace("_fig", ""), e))
        except Exception as e:
            note("skipped %s: %s: %s" % (f.__name__.replace("_fig", ""), type(e).__name__, e))
            ctx.plt.close("all")
    return written


def main(argv):
    ap = argparse.ArgumentParser(description="PNG figures of a `sipline plan` output directory.")
    ap.add_argument("dir", help="output directory of `sipline plan` (trajectory.csv, models.json, ...)")
    ap.add_argument("--out", help="directory for the PNGs (default: DIR/plots)")
    args = ap.parse_args(argv)
    traj_path = os.path.join(args.dir, "trajectory.csv")
    if not os.path.isfile(traj_path):
        note("error: %s not found: DIR must be an output directory of 'sipline plan'" % traj_path)
        return 2
    try:
        traj = Trajectory(traj_path)
    except (OSError, ValueError) as e:
        note("error: %s" % e)
        return 2
    matplotlib, plt = import_matplotlib()
    ctx = Context()
    ctx.matplotlib, ctx.plt, ctx.traj = matplotlib, plt, traj
    ctx.out = output_dir(args)
    if ctx.out is None:
        return 2
    ctx.load(args.dir)
    written = draw(ctx)
    for p in written:
        print("wrote %s" % p)
    if not written:
        note("error: no figure written")
        return 1
    return 0
