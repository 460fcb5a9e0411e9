#!/usr/bin/env python3
"""Figures of a sipline plan: `python3 tools/plot.py DIR [--out PNGDIR]` (or `sipline plot DIR`).

Reads what `sipline plan` wrote into DIR (formats: docs/certificate-format.md):
  trajectory.csv    required: the motion sampled densely
  models.json       Figs. 1-2: one row's per-interval Taylor models (orders 5, 10)
  certificate.json  limits, certified enclosures and tolerances
  solution.json     the control points and the duration
  figures.json      the spline, the URDF, the rows' kinds and units, the contacts and the support
                    polygon over time (the library's numbers: no problem file is read)
  collisions.json   the covering spheres, obstacles and pairs of the collision rows (if any)
and writes PNGs into PNGDIR (default DIR/plots):
  fig1_torque_enclosure.png  the row over time: true curve, order-N polynomial per interval and
                             polynomial +/- remainder (orders 5 and 10, rigorous); below, the
                             model error f - P against the remainder band (paper, Fig. 1)
  fig2_interval_extrema.png  per-interval enclosures, orders 5 and 10 with and without remainder,
                             against the sampled extrema; below, their overestimation (Fig. 2)
  joints.png                 joint positions with their limits
  joint_velocities.png       joint velocities with their limits
  torques.png                joint torques, certified per-interval enclosures, effort limits
  zmp.png                    ZMP path inside the support polygon of the contacts in place (one per
                             phase), and over time
  hold_pose_error.png        the held frame's position and rotation error, tolerance, certified bound
  stick_figure.png           the robot at 6 instants (3D, frame origins; obstacles and covering
                             spheres when the problem has collision rows; the contacts in place
                             marked when the problem has `contacts:`)
  stick_overlay.png          9 instants overlaid: 3D, side and front views
  kick_overview.png          one picture: the motion (side view) and the row's certified enclosures
  clearance.png              each collision pair over time: its least clearance row g with the
                             certified enclosure per interval and the witnesses, and the true gap
                             of the covering surfaces against the pair's minimum clearance
  contacts.png               every contact (the root's and each of `contacts:`): its normal force
                             with the certified enclosure of its normal-force row per interval,
                             its friction ratio |F_t| / F_z with the certified bound per interval
                             (from the friction cone's row, or the friction pyramid's rows, and the
                             normal-force row) against mu (and a pyramid's faces), and its centre
                             of pressure in its polygon
A figure whose inputs are missing is skipped with a message. Exit status: 0 when at least one
figure was written, 1 when none was, 2 on bad usage or when DIR has no trajectory.csv, 3 when
matplotlib is missing. Only the standard library and matplotlib (Agg backend) are used.

This file is the command's entry point; the figures are the package sipline_plot beside it (one
module per family of panels).
"""

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))

from sipline_plot import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
