#!/usr/bin/env python3
"""The problem zoo (issue 30, item 5): seeded families of planning problems, planned with the
default solver settings, and a report of how many certify.

    zoo.py generate --seed S --out DIR      # DIR/*.yaml + DIR/manifest.json
    zoo.py run DIR --sipline PATH [--jobs 1] [--timeout 300]
    zoo.py report DIR [--out FILE]          # markdown: success rate, plan times, failures

Every family takes one of the repository's templates (examples/*.yaml, tests/sip/data/*.yaml)
and draws its targets, postures, contact placements and obstacles from ranges within +-30 % of
the template's values (each range is written next to its draw below). The problems are written as
a new user would write them from docs/problem-format.md: no `solver:` section at all (the
defaults), no seed of the solver but the `initial_guess` postures the examples carry.

The URDF paths are written relative to DIR (computed at generation from this file's repository,
or --models), so a generated folder works from any clone where it keeps its place.

`run` plans each problem with `sipline plan P --out DIR/runs/NAME --threads 1 --progress quiet`
and records, per problem, DIR/runs/NAME/record.json: the exit code, the status, the wall time,
the solver's solves (one per refinement level), the certificate's counts and, for a failure,
its cause (the status, the hint, the families of the worst rows). A plan that outlives
--timeout is killed and recorded as status `timeout` (the problem's own `solver.time_limit`
stays the default, 600 s). A record already there is kept (a run resumes); --force re-plans.
"""

from __future__ import annotations

import argparse
import concurrent.futures
import hashlib
import json
import math
import os
import random
import re
import statistics
import subprocess
import sys
import time
from pathlib import Path
from typing import Any, Callable

import yaml

HERE = Path(__file__).resolve().parent
REPO = HERE.parent.parent
SUCCESS = ("converged_certified", "certified_not_converged")

Problem = dict[str, Any]
Params = dict[str, Any]


def uniform(rng: random.Random, lo: float, hi: float, digits: int = 3) -> float:
    return round(rng.uniform(lo, hi), digits)


def sole_polygon(x: tuple[float, float], y: tuple[float, float]) -> list[list[float]]:
    return [[x[0], y[0]], [x[1], y[0]], [x[1], y[1]], [x[0], y[1]]]


def leg_ik(dx: float, h: float, l1: float, l2: float) -> tuple[float, float, float]:
    """Hip pitch, knee, ankle pitch of a sagittal leg (thigh l1, shank l2) whose ankle is dx ahead
    of and h below its hip, the foot flat: the seeds of the step families' landed postures."""
    d = math.hypot(dx, h)
    knee = math.pi - math.acos((l1 * l1 + l2 * l2 - d * d) / (2 * l1 * l2))
    phi = math.atan2(-dx, h)  # cumulative pitch of the hip-ankle line
    alpha = math.acos((l1 * l1 + d * d - l2 * l2) / (2 * l1 * d))
    hip = phi - alpha
    return round(hip, 4), round(knee, 4), round(-(hip + knee), 4)


def standard_sections() -> Problem:
    # The examples' evaluation and certification (the documented defaults, written out).
    return {"evaluation": {"method": "taylor", "order": 10, "remainder": "rigorous"},
            "certification": {"order": 10, "max_depth": 6}}


# --- HRP-2-like (models/hrp2_like.urdf): the templates examples/squat, step, lean_reach, kick ---

HRP2_SOLE = sole_polygon((-0.08, 0.12), (-0.06, 0.06))
HRP2_BODY_Z0 = 0.705  # pelvis (BODY) height over the soles, straight legs (thigh = shank = 0.3)


def bent_legs(legs: list[tuple[str, str, str, str, str]], a: float,
              roll: float = 0.0) -> dict[str, float]:
    """Both legs bent by a (hip -a, knee 2a, ankle -a: trunk upright, soles flat), rolled; each
    leg's joints named (hip roll, hip pitch, knee, ankle pitch, ankle roll)."""
    p: dict[str, float] = {}
    for hip_roll, hip_pitch, knee, ankle_pitch, ankle_roll in legs:
        if roll:
            p[hip_roll] = roll
        p[hip_pitch] = round(-a, 4)
        p[knee] = round(2 * a, 4)
        p[ankle_pitch] = round(-a, 4)
        if roll:
            p[ankle_roll] = -roll
    return p


def hrp2_bent(a: float, roll: float = 0.0) -> dict[str, float]:
    return bent_legs([tuple(f"{leg}_JOINT{k}" for k in range(1, 6)) for leg in ("RLEG", "LLEG")],
                     a, roll)


def hrp2_squat(rng: random.Random, models: str) -> tuple[Problem, Params]:
    a = uniform(rng, 0.21, 0.39)            # examples/squat.yaml: 0.30
    depth = uniform(rng, 0.084, 0.156)      # squat.yaml: 0.12 m below the start
    dx = uniform(rng, -0.03, 0.03)          # the pelvis ahead/behind (squat.yaml: free)
    z0 = HRP2_BODY_Z0 - 0.6 * (1 - math.cos(a))
    z = round(z0 - depth, 4)
    b = math.acos(1 - (HRP2_BODY_Z0 - z) / 0.6)
    start = {**hrp2_bent(a), "RARM_JOINT3": -0.30, "LARM_JOINT3": -0.30}
    seed = {**hrp2_bent(b), "RARM_JOINT3": -0.30, "LARM_JOINT3": -0.30}
    p: Problem = {
        "robot": {"urdf": f"{models}/hrp2_like.urdf", "root": "r_sole"},
        "spline": {"order": 5, "control_points": 10, "knots": "uniform"},
        "duration": {"min": 1.0, "max": 4.0, "initial": 2.0},
        "boundary": {"rest_at_start": True, "rest_at_end": True, "fix_start_posture": True,
                     "end_at_start_posture": True, "start_posture": start},
        "initial_guess": {"postures": [{"at": 0.5, "posture": seed}]},
        "constraints": {
            "joint_limits": {"position": True, "velocity": True},
            "torque_limits": {"scale": 1.0},
            "contact": {"frame": "r_sole", "friction": 0.7, "min_normal_force": 50.0,
                        "zmp_x": [-0.08, 0.12], "zmp_y": [-0.06, 0.06]},
            "at_instants": [{"frame": "BODY", "at": 0.5, "position": [dx, "free", z],
                             "tolerance": 0.02}]},
        "contacts": [{"frame": "l_sole", "window": [0, 1], "target": "window_start",
                      "planar": {"polygon": HRP2_SOLE, "mu": 0.7}, "min_normal_force": 50.0,
                      "position_tolerance": 0.005, "orientation_tolerance": 0.02}],
        "objective": {"type": "torque_change_squared", "contact_wrench_weight": 1.0},
        **standard_sections()}
    return p, {"knee_bend": a, "depth": depth, "pelvis_dx": dx, "pelvis_z": z}


def hrp2_step(rng: random.Random, models: str) -> tuple[Problem, Params]:
    length = uniform(rng, 0.12, 0.22)       # examples/step.yaml: 0.17 m ahead
    width = uniform(rng, 0.10, 0.14)        # step.yaml: 0.12 m (the hip width)
    height = uniform(rng, 0.035, 0.065)     # step.yaml: 0.05 m at mid-swing
    arms = {"RARM_JOINT3": -0.30, "LARM_JOINT3": -0.30}
    start = {**hrp2_bent(0.30, roll=0.10), **arms}
    swing = {**hrp2_bent(0.30, roll=0.10), "LLEG_JOINT2": -0.60, "LLEG_JOINT3": 1.00,
             "LLEG_JOINT4": -0.40, **arms}
    rh, rk, ra = leg_ik(-length / 2, 0.55, 0.3, 0.3)
    lh, lk, la = leg_ik(length / 2, 0.55, 0.3, 0.3)
    landed = {**hrp2_bent(0.30, roll=0.10), "RLEG_JOINT2": rh, "RLEG_JOINT3": rk,
              "RLEG_JOINT4": ra, "LLEG_JOINT2": lh, "LLEG_JOINT3": lk, "LLEG_JOINT4": la, **arms}
    sole = {"polygon": HRP2_SOLE, "mu": 0.7}
    p: Problem = {
        "robot": {"urdf": f"{models}/hrp2_like.urdf", "root": "r_sole"},
        "spline": {"order": 5, "control_points": 14, "knots": "uniform"},
        "duration": {"min": 1.0, "max": 4.0, "initial": 2.5},
        "boundary": {"rest_at_start": True, "rest_at_end": True, "fix_start_posture": True,
                     "end_at_start_posture": False, "start_posture": start},
        "initial_guess": {"postures": [{"at": 0.5, "posture": swing},
                                       {"at": 0.7, "posture": landed},
                                       {"at": 1, "posture": landed}]},
        "constraints": {
            "joint_limits": {"position": True, "velocity": True},
            "torque_limits": {"scale": 1.0},
            "contact": {"frame": "r_sole", "friction": 0.7, "min_normal_force": 50.0,
                        "zmp_x": [-0.08, 0.12], "zmp_y": [-0.06, 0.06]},
            "frame_box": [{"frame": "l_sole", "min": [-0.6, -0.6, -0.003], "max": [0.6, 0.6, 0.5]}],
            "at_instants": [{"frame": "l_sole", "at": 0.5, "position": ["free", "free", height],
                             "tolerance": 0.02}]},
        "contacts": [
            {"frame": "l_sole", "window": [0, 0.3], "target": "window_start", "planar": sole,
             "min_normal_force": 20.0, "position_tolerance": 0.005, "orientation_tolerance": 0.02},
            {"frame": "l_sole", "window": [0.7, 1],
             "target": {"position": [length, width, 0.0], "rpy": [0.0, 0.0, 0.0]}, "planar": sole,
             "min_normal_force": 20.0, "position_tolerance": 0.005, "orientation_tolerance": 0.02}],
        "objective": {"type": "torque_change_squared", "contact_wrench_weight": 100.0},
        **standard_sections()}
    return p, {"length": length, "width": width, "swing_height": height}


def hrp2_lean(rng: random.Random, models: str) -> tuple[Problem, Params]:
    # The table is where the fist is in the start posture (target window_start): the left arm's
    # shoulder and elbow pitch drawn around examples/lean_reach.yaml's (-0.731, -0.605), the
    # wrist pitch keeping the fist upright (the three pitches add up to 0).
    shoulder = uniform(rng, -0.80, -0.66, 4)
    elbow = uniform(rng, -0.66, -0.54, 4)
    reach = [uniform(rng, 1.05, 1.20), uniform(rng, -0.25, -0.13), uniform(rng, 0.80, 0.90)]
    # lean_reach.yaml: [1.20, -0.19, 0.85]
    start = {**hrp2_bent(0.30), "RARM_JOINT3": -0.30, "LARM_JOINT0": shoulder,
             "LARM_JOINT3": elbow, "LARM_JOINT5": round(-(shoulder + elbow), 4)}
    seed = {"CHEST_JOINT0": 0.7853, "CHEST_JOINT1": -0.0872, "LARM_JOINT0": -0.3734,
            "LARM_JOINT1": 0.2837, "LARM_JOINT2": -0.7787, "LARM_JOINT3": -1.6999,
            "LARM_JOINT4": 0.5261, "LARM_JOINT5": 1.4628, "LLEG_JOINT1": 0.0802,
            "LLEG_JOINT2": -0.1993, "LLEG_JOINT3": 0.4115, "LLEG_JOINT4": -0.5739,
            "LLEG_JOINT5": -0.0802, "RARM_JOINT0": -0.9363, "RARM_JOINT1": -0.8609,
            "RARM_JOINT2": -0.2143, "RARM_JOINT3": -0.5326, "RARM_JOINT4": -0.0089,
            "RARM_JOINT5": -0.0542, "RLEG_JOINT1": 0.0802, "RLEG_JOINT2": -0.1881,
            "RLEG_JOINT3": 0.4006, "RLEG_JOINT4": -0.5743, "RLEG_JOINT5": -0.0802}
    p: Problem = {
        "robot": {"urdf": f"{models}/hrp2_like.urdf", "root": "r_sole"},
        "spline": {"order": 5, "control_points": 10, "knots": "uniform"},
        "duration": {"min": 1.0, "max": 4.0, "initial": 3.0},
        "boundary": {"rest_at_start": True, "rest_at_end": True, "fix_start_posture": True,
                     "end_at_start_posture": True, "start_posture": start},
        "initial_guess": {"postures": [{"at": 0.5, "posture": seed}]},
        "constraints": {
            "joint_limits": {"position": True, "velocity": True},
            "torque_limits": {"scale": 1.0},
            "contact": {"frame": "r_sole", "friction": 0.7, "min_normal_force": 50.0,
                        "zmp_x": [-0.08, 0.12], "zmp_y": [-0.06, 0.06]},
            "at_instants": [{"frame": "r_hand", "at": 0.5, "position": reach, "tolerance": 0.02}]},
        "contacts": [
            {"frame": "l_sole", "window": [0, 1], "target": "window_start",
             "planar": {"polygon": HRP2_SOLE, "mu": 0.7}, "min_normal_force": 50.0,
             "position_tolerance": 0.005, "orientation_tolerance": 0.02},
            {"frame": "l_hand", "window": [0, 1], "target": "window_start",
             "planar": {"polygon": sole_polygon((-0.03, 0.03), (-0.03, 0.03)), "mu": 0.6},
             "min_normal_force": 20.0, "position_tolerance": 0.005, "orientation_tolerance": 0.02}],
        "objective": {"type": "torque_change_squared", "contact_wrench_weight": 1.0},
        **standard_sections()}
    return p, {"shoulder": shoulder, "elbow": elbow, "reach": reach}


def hrp2_kick(rng: random.Random, models: str) -> tuple[Problem, Params]:
    a = uniform(rng, 0.32, 0.48)            # examples/kick.yaml: knees bent 0.40
    speed = uniform(rng, 0.35, 0.65)        # kick.yaml: 0.5 m/s forward at mid-duration
    ball = uniform(rng, 0.02, 0.06)         # the ball's height (kick_fast.yaml: 0.02 m)
    start = {**hrp2_bent(a, roll=0.10), "RARM_JOINT0": -0.40, "RARM_JOINT3": -1.20,
             "LARM_JOINT3": -0.30}
    p: Problem = {
        "robot": {"urdf": f"{models}/hrp2_like.urdf", "root": "r_sole"},
        "spline": {"order": 5, "control_points": 14, "knots": "uniform"},
        "duration": {"min": 0.8, "max": 3.0, "initial": 1.6},
        "boundary": {"rest_at_start": True, "rest_at_end": True, "fix_start_posture": True,
                     "end_at_start_posture": True, "start_posture": start},
        "constraints": {
            "joint_limits": {"position": True, "velocity": True},
            "torque_limits": {"scale": 1.0},
            "torque_change": {"joints": ["RLEG_JOINT4", "RLEG_JOINT5"], "max": 600.0},
            "contact": {"frame": "r_sole", "friction": 0.7, "min_normal_force": 50.0,
                        "zmp_x": [-0.08, 0.12], "zmp_y": [-0.06, 0.06]},
            "hold_pose": [{"frame": "r_hand", "position_tolerance": 0.005,
                           "orientation_tolerance": 0.02}],
            "frame_box": [{"frame": "l_sole", "min": [-0.6, -0.6, -0.002], "max": [0.6, 0.6, 0.5]}],
            "at_instants": [{"frame": "l_sole", "at": 0.5, "velocity": [speed, "free", "free"]},
                            {"frame": "l_sole", "at": 0.5, "position": ["free", "free", ball],
                             "tolerance": 0.01}]},
        "objective": {"type": "torque_change_squared"},
        **standard_sections()}
    return p, {"knee_bend": a, "speed": speed, "ball_height": ball}


# --- arm7 (models/arm7.urdf): tests/sip/data/arm7_reach.yaml, examples/reach_around.yaml ---

def hrp2_walk(rng: random.Random, models: str) -> tuple[Problem, Params]:
    """examples/walk.yaml (four steps on a free base) with a drawn step length, swing height and
    stance width; its seed postures (drawn for 10 cm steps) kept."""
    length = uniform(rng, 0.08, 0.12)       # walk.yaml: 0.10 m per step
    height = uniform(rng, 0.03, 0.05)       # walk.yaml: 0.04 m (+- 0.02) at mid-swing
    width = uniform(rng, 0.11, 0.13)        # walk.yaml: 0.12 m between the soles' lanes
    p: Problem = yaml.safe_load((REPO / "examples" / "walk.yaml").read_text())
    p["robot"]["urdf"] = f"{models}/hrp2_like.urdf"
    for c in p["contacts"]:
        target = c["target"]
        if isinstance(target, dict):  # a footprint n steps ahead, in its lane
            x, y, z = target["position"]
            target["position"] = [round(round(x / 0.10) * length, 4), width if y > 0 else 0.0, z]
    for a in p["constraints"]["at_instants"]:
        a["position"][2] = height
    return {**p, **standard_sections()}, {"step_length": length, "swing_height": height,
                                          "width": width}


def arm7_reach(rng: random.Random, models: str) -> tuple[Problem, Params]:
    start = {"joint2": uniform(rng, -0.39, -0.21), "joint4": uniform(rng, -2.4, -1.6),
             "joint6": uniform(rng, 1.3, 1.9)}   # arm7_reach.yaml: -0.3, -2.0, 1.6
    target = [uniform(rng, 0.45, 0.65), uniform(rng, -0.15, 0.15), "free"]  # (0.55, 0, free)
    table = uniform(rng, 0.035, 0.065)      # the flange above a table (arm7_reach.yaml: 0.05 m)
    p: Problem = {
        "robot": {"urdf": f"{models}/arm7.urdf", "root": "arm_base"},
        "spline": {"order": 5, "control_points": 9},
        "duration": {"min": 0.8, "max": 3.0, "initial": 1.5},
        "boundary": {"start_posture": start, "end_at_start_posture": False},
        "constraints": {
            "joint_limits": {"acceleration": 15.0},
            "torque_limits": {"scale": 1.0},
            "torque_change": {"max": 400.0},
            "contact": {"frame": "arm_base", "friction": 0.8, "min_normal_force": 5.0,
                        "zmp_x": [-0.3, 0.3], "zmp_y": [-0.3, 0.3]},
            "frame_box": [{"frame": "flange", "min": [-1.0, -1.0, table], "max": [1.0, 1.0, 1.5]}],
            "at_instants": [{"frame": "flange", "at": 1.0, "position": target,
                             "tolerance": 2.0e-3}]},
        "objective": {"type": "torque_squared"},
        **standard_sections()}
    return p, {"start": start, "target": target[:2], "table": table}


def arm7_reach_around(rng: random.Random, models: str) -> tuple[Problem, Params]:
    swing = uniform(rng, 0.5, 0.7)          # reach_around.yaml: joint1 from -0.6 to 0.6
    pole = [uniform(rng, 0.60, 0.72), uniform(rng, -0.04, 0.04)]   # (0.65, 0)
    radius = uniform(rng, 0.025, 0.035)     # 0.03 m
    posture = {"joint2": 0.5, "joint4": -1.6, "joint6": 2.1}
    capsule = lambda b: [{"a": [0, 0, 0], "b": b, "radius": 0.05}]  # noqa: E731
    p: Problem = {
        "robot": {"urdf": f"{models}/arm7.urdf", "root": "arm_base"},
        "spline": {"order": 5, "control_points": 10},
        "duration": {"min": 1.0, "max": 4.0, "initial": 2.5},
        "boundary": {"start_posture": {"joint1": -swing, **posture},
                     "end_posture": {"joint1": swing, **posture}},
        "constraints": {"joint_limits": {"position": True, "velocity": True, "acceleration": 10.0},
                        "torque_limits": {"scale": 1.0}},
        "collisions": {
            "clearance": 0.02, "max_excess": 0.01,
            "geometry": [{"link": "arm_link4", "capsules": capsule([-0.0825, 0.384, 0])},
                         {"link": "arm_link6", "capsules": capsule([0.088, 0, 0])},
                         {"link": "arm_link7", "capsules": capsule([0, 0, 0.107])}],
            "obstacles": [{"name": "pole", "type": "capsule", "a": [pole[0], pole[1], 0],
                           "b": [pole[0], pole[1], 1.2], "radius": radius}],
            "pairs": [{"a": link, "b": "pole"} for link in ("arm_link4", "arm_link6", "arm_link7")]},
        "objective": {"type": "torque_squared"},
        **standard_sections()}
    return p, {"swing": swing, "pole": pole, "radius": radius}


# --- G1-like (models/g1_like.urdf): the squat and the step on a 35 kg biped with mimic hands ---

G1_SOLE = sole_polygon((-0.07, 0.13), (-0.04, 0.04))
G1_PELVIS_Z0 = 0.725     # pelvis over the soles, straight legs
G1_THIGH, G1_SHANK = 0.28, 0.30


def g1_bent(a: float, roll: float = 0.0) -> dict[str, float]:
    return bent_legs([tuple(f"{leg}_{j}_joint" for j in ("hip_roll", "hip_pitch", "knee",
                                                         "ankle_pitch", "ankle_roll"))
                      for leg in ("left", "right")], a, roll)


G1_ARMS = {"left_elbow_joint": -0.30, "right_elbow_joint": -0.30}


def g1_base(models: str, control_points: int) -> Problem:
    return {
        "robot": {"urdf": f"{models}/g1_like.urdf", "root": "right_sole"},
        "spline": {"order": 5, "control_points": control_points, "knots": "uniform"}}


def g1_contact() -> dict[str, Any]:
    # the 35 kg robot's minimum normal forces scaled from the 58 kg template's 50 N
    return {"frame": "right_sole", "friction": 0.7, "min_normal_force": 30.0,
            "zmp_x": [-0.07, 0.13], "zmp_y": [-0.04, 0.04]}


def g1_squat(rng: random.Random, models: str) -> tuple[Problem, Params]:
    a = uniform(rng, 0.21, 0.39)            # examples/squat.yaml: 0.30
    depth = uniform(rng, 0.084, 0.14)       # squat.yaml: 0.12 m (the ankle pitch limit, 0.87
    dx = uniform(rng, -0.03, 0.03)          # rad, keeps it below 0.156)
    legs = G1_THIGH + G1_SHANK
    z0 = G1_PELVIS_Z0 - legs * (1 - math.cos(a))
    z = round(z0 - depth, 4)
    b = math.acos(1 - (G1_PELVIS_Z0 - z) / legs)
    x0 = (G1_SHANK - G1_THIGH) * math.sin(a)   # the hip over the ankle, unequal segments
    p: Problem = {
        **g1_base(models, 10),
        "duration": {"min": 1.0, "max": 4.0, "initial": 2.0},
        "boundary": {"rest_at_start": True, "rest_at_end": True, "fix_start_posture": True,
                     "end_at_start_posture": True, "start_posture": {**g1_bent(a), **G1_ARMS}},
        "initial_guess": {"postures": [{"at": 0.5, "posture": {**g1_bent(b), **G1_ARMS}}]},
        "constraints": {
            "joint_limits": {"position": True, "velocity": True},
            "torque_limits": {"scale": 1.0},
            "contact": g1_contact(),
            "at_instants": [{"frame": "pelvis", "at": 0.5,
                             "position": [round(x0 + dx, 4), "free", z], "tolerance": 0.02}]},
        "contacts": [{"frame": "left_sole", "window": [0, 1], "target": "window_start",
                      "planar": {"polygon": G1_SOLE, "mu": 0.7}, "min_normal_force": 30.0,
                      "position_tolerance": 0.005, "orientation_tolerance": 0.02}],
        "objective": {"type": "torque_change_squared", "contact_wrench_weight": 1.0},
        **standard_sections()}
    return p, {"knee_bend": a, "depth": depth, "pelvis_dx": dx, "pelvis_z": z}


def g1_step(rng: random.Random, models: str) -> tuple[Problem, Params]:
    length = uniform(rng, 0.12, 0.22)       # examples/step.yaml: 0.17 m
    width = uniform(rng, 0.11, 0.15)        # the G1's hip width, 0.13 m (+- 0.02 as step.yaml)
    height = uniform(rng, 0.035, 0.065)     # step.yaml: 0.05 m
    start = {**g1_bent(0.30, roll=0.10), **G1_ARMS}
    swing = {**start, "left_hip_pitch_joint": -0.60, "left_knee_joint": 1.00,
             "left_ankle_pitch_joint": -0.40}
    h = 0.53                                 # hip over ankle when landed (start: 0.55)
    rh, rk, ra = leg_ik(-length / 2, h, G1_THIGH, G1_SHANK)
    lh, lk, la = leg_ik(length / 2, h, G1_THIGH, G1_SHANK)
    landed = {**start, "right_hip_pitch_joint": rh, "right_knee_joint": rk,
              "right_ankle_pitch_joint": ra, "left_hip_pitch_joint": lh, "left_knee_joint": lk,
              "left_ankle_pitch_joint": la}
    sole = {"polygon": G1_SOLE, "mu": 0.7}
    p: Problem = {
        **g1_base(models, 14),
        "duration": {"min": 1.0, "max": 4.0, "initial": 2.5},
        "boundary": {"rest_at_start": True, "rest_at_end": True, "fix_start_posture": True,
                     "end_at_start_posture": False, "start_posture": start},
        "initial_guess": {"postures": [{"at": 0.5, "posture": swing},
                                       {"at": 0.7, "posture": landed},
                                       {"at": 1, "posture": landed}]},
        "constraints": {
            "joint_limits": {"position": True, "velocity": True},
            "torque_limits": {"scale": 1.0},
            "contact": g1_contact(),
            "frame_box": [{"frame": "left_sole", "min": [-0.6, -0.6, -0.003],
                           "max": [0.6, 0.6, 0.5]}],
            "at_instants": [{"frame": "left_sole", "at": 0.5,
                             "position": ["free", "free", height], "tolerance": 0.02}]},
        "contacts": [
            {"frame": "left_sole", "window": [0, 0.3], "target": "window_start", "planar": sole,
             "min_normal_force": 12.0, "position_tolerance": 0.005, "orientation_tolerance": 0.02},
            {"frame": "left_sole", "window": [0.7, 1],
             "target": {"position": [length, width, 0.0], "rpy": [0.0, 0.0, 0.0]}, "planar": sole,
             "min_normal_force": 12.0, "position_tolerance": 0.005, "orientation_tolerance": 0.02}],
        "objective": {"type": "torque_change_squared", "contact_wrench_weight": 100.0},
        **standard_sections()}
    return p, {"length": length, "width": width, "swing_height": height}


# The solver keys each template carries (iteration caps and the constraint tolerance, no penalty
# or line-search tuning), written only with `generate --template-solver`: the comparison run.
_CAPS = {"max_outer_iterations": 40, "max_inner_iterations": 15, "constraint_tolerance": 1.0e-3}
TEMPLATE_SOLVER: dict[str, dict[str, Any]] = {
    "hrp2_squat": {**_CAPS, "time_limit": 600},
    "hrp2_step": {**_CAPS, "time_limit": 900},
    "hrp2_lean": {**_CAPS, "time_limit": 900},
    "hrp2_kick": {**_CAPS, "max_outer_iterations": 60, "time_limit": 600},
    "arm7_reach": {"max_outer_iterations": 10, "max_inner_iterations": 30,
                   "constraint_tolerance": 1.0e-4, "time_limit": 600},
    "arm7_reach_around": {"max_outer_iterations": 20, "max_inner_iterations": 50,
                          "constraint_tolerance": 1.0e-4, "time_limit": 600},
    "g1_squat": {**_CAPS, "time_limit": 600},
    "g1_step": {**_CAPS, "time_limit": 900},
    "g1_reach": {**_CAPS, "time_limit": 600},
    "g1_kick": {**_CAPS, "max_outer_iterations": 60, "time_limit": 600},
}

G1_SHOULDER_Z = G1_PELVIS_Z0 + 0.05 + 0.30   # the shoulder pitch axis over the soles, q = 0
G1_ARM = 0.03 + 0.18 + 0.18 + 0.08            # shoulder to fist, arm straight


def g1_reach(rng: random.Random, models: str) -> tuple[Problem, Params]:
    """Both feet down (the squat's stance), the right fist to a point ahead at mid-duration and
    back: a target drawn ahead of the right shoulder within 85 % of the arm's length of it."""
    a = uniform(rng, 0.21, 0.39)
    legs = G1_THIGH + G1_SHANK
    shoulder = (0.0, 0.065 - 0.18, G1_SHOULDER_Z - legs * (1 - math.cos(a)))  # right_sole frame
    while True:
        target = [uniform(rng, 0.25, 0.42), uniform(rng, -0.20, -0.03), uniform(rng, 0.75, 1.05)]
        if math.dist(target, shoulder) <= 0.85 * G1_ARM:
            break
    p: Problem = {
        **g1_base(models, 10),
        "duration": {"min": 1.0, "max": 4.0, "initial": 2.0},
        "boundary": {"rest_at_start": True, "rest_at_end": True, "fix_start_posture": True,
                     "end_at_start_posture": True, "start_posture": {**g1_bent(a), **G1_ARMS}},
        "constraints": {
            "joint_limits": {"position": True, "velocity": True},
            "torque_limits": {"scale": 1.0},
            "contact": g1_contact(),
            "at_instants": [{"frame": "right_hand", "at": 0.5, "position": target,
                             "tolerance": 0.02}]},
        "contacts": [{"frame": "left_sole", "window": [0, 1], "target": "window_start",
                      "planar": {"polygon": G1_SOLE, "mu": 0.7}, "min_normal_force": 30.0,
                      "position_tolerance": 0.005, "orientation_tolerance": 0.02}],
        "objective": {"type": "torque_change_squared", "contact_wrench_weight": 1.0},
        **standard_sections()}
    return p, {"knee_bend": a, "target": target}


def g1_kick(rng: random.Random, models: str) -> tuple[Problem, Params]:
    """examples/kick.yaml on the G1-like model: on the right foot (both legs rolled 0.1 rad, the
    pelvis over it), the left foot kicks, the right fist held still."""
    a = uniform(rng, 0.32, 0.48)            # kick.yaml: 0.40
    speed = uniform(rng, 0.35, 0.65)        # kick.yaml: 0.5 m/s
    ball = uniform(rng, 0.02, 0.06)
    start = {**g1_bent(a, roll=0.10), "right_shoulder_pitch_joint": -0.40,
             "right_elbow_joint": -1.20, "left_elbow_joint": -0.30}
    ankle = ["right_ankle_pitch_joint", "right_ankle_roll_joint"]
    p: Problem = {
        **g1_base(models, 14),
        "duration": {"min": 0.8, "max": 3.0, "initial": 1.6},
        "boundary": {"rest_at_start": True, "rest_at_end": True, "fix_start_posture": True,
                     "end_at_start_posture": True, "start_posture": start},
        "constraints": {
            "joint_limits": {"position": True, "velocity": True},
            "torque_limits": {"scale": 1.0},
            # kick.yaml's 600 N m/s at the ankle, scaled by the ankles' effort (50 / 230 and
            # 150 N m: about a quarter)
            "torque_change": {"joints": ankle, "max": 150.0},
            "contact": g1_contact(),
            "hold_pose": [{"frame": "right_hand", "position_tolerance": 0.005,
                           "orientation_tolerance": 0.02}],
            "frame_box": [{"frame": "left_sole", "min": [-0.6, -0.6, -0.002],
                           "max": [0.6, 0.6, 0.5]}],
            "at_instants": [{"frame": "left_sole", "at": 0.5, "velocity": [speed, "free", "free"]},
                            {"frame": "left_sole", "at": 0.5, "position": ["free", "free", ball],
                             "tolerance": 0.01}]},
        "objective": {"type": "torque_change_squared"},
        **standard_sections()}
    return p, {"knee_bend": a, "speed": speed, "ball_height": ball}


Family = Callable[[random.Random, str], tuple[Problem, Params]]
# name -> (generator, problems in the zoo, template)
FAMILIES: dict[str, tuple[Family, int, str]] = {
    "hrp2_squat": (hrp2_squat, 8, "examples/squat.yaml"),
    "hrp2_step": (hrp2_step, 6, "examples/step.yaml"),
    "hrp2_lean": (hrp2_lean, 6, "examples/lean_reach.yaml"),
    "hrp2_kick": (hrp2_kick, 7, "examples/kick.yaml"),
    "hrp2_walk": (hrp2_walk, 3, "examples/walk.yaml"),
    "arm7_reach": (arm7_reach, 8, "tests/sip/data/arm7_reach.yaml"),
    "arm7_reach_around": (arm7_reach_around, 7, "examples/reach_around.yaml"),
    "g1_squat": (g1_squat, 8, "examples/squat.yaml on models/g1_like.urdf"),
    "g1_step": (g1_step, 6, "examples/step.yaml on models/g1_like.urdf"),
    "g1_reach": (g1_reach, 6, "examples/squat.yaml's stance on models/g1_like.urdf, a hand target"),
    "g1_kick": (g1_kick, 6, "examples/kick.yaml on models/g1_like.urdf"),
}


class FlowDumper(yaml.SafeDumper):
    """Short lists (vectors, polygons) in flow style, mappings in block style, no aliases."""

    def ignore_aliases(self, data: Any) -> bool:
        return True


def _represent_list(dumper: yaml.SafeDumper, data: list[Any]) -> yaml.Node:
    flat = all(not isinstance(v, dict) for v in data)
    return dumper.represent_sequence("tag:yaml.org,2002:seq", data, flow_style=flat)


FlowDumper.add_representer(list, _represent_list)


def git_commit(path: Path) -> str:
    try:
        out = subprocess.run(["git", "-C", str(path), "rev-parse", "--short", "HEAD"],
                             capture_output=True, text=True, check=True)
        return out.stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def cmd_generate(args: argparse.Namespace) -> int:
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    models_dir = Path(args.models).resolve() if args.models else REPO / "models"
    models = os.path.relpath(models_dir, out.resolve())
    only = set(args.family or [])
    unknown = only - set(FAMILIES)
    if unknown:
        print(f"zoo.py: unknown family {sorted(unknown)} (expected one of {sorted(FAMILIES)})",
              file=sys.stderr)
        return 2
    problems = []
    for family, (make, count, template) in FAMILIES.items():
        # one stream per family: adding a family or changing a count elsewhere keeps the draws
        rng = random.Random(f"{args.seed}:{family}")
        n = args.count if args.count is not None else count
        for i in range(n):
            p, params = make(rng, models)
            name = f"{family}_{i:02d}"
            if only and family not in only:
                continue
            if args.template_solver:
                p["solver"] = dict(TEMPLATE_SOLVER[family])
            text = yaml.dump(p, Dumper=FlowDumper, sort_keys=False, width=100)
            header = (f"# bench/zoo: {name} (family {family}, seed {args.seed}; template "
                      f"{template})\n# drawn: {json.dumps(params)}\n")
            (out / f"{name}.yaml").write_text(header + text)
            problems.append({"name": name, "family": family, "file": f"{name}.yaml",
                             "params": params})
    manifest = {"seed": args.seed, "generator_commit": git_commit(HERE), "models": models,
                "solver": "template" if args.template_solver else "defaults",
                "families": {f: {"count": args.count if args.count is not None else c,
                                 "template": t} for f, (_, c, t) in FAMILIES.items()
                             if not only or f in only},
                "problems": problems}
    (out / "manifest.json").write_text(json.dumps(manifest, indent=1) + "\n")
    print(f"wrote {len(problems)} problems in {len(manifest['families'])} families to {out}")
    return 0


def row_family(name: str) -> str:
    """'contact_cop[l_sole].2 <= ... ' -> 'contact_cop'; 'position[r_hand].x at t' -> 'position'."""
    m = re.match(r"[A-Za-z_]+", name)
    return m.group(0) if m else name


def run_timed(cmd: list[str], timeout: float, log_path: Path) -> tuple[int | None, str, float]:
    """Runs cmd with its output in log_path; returns (exit code or None if killed at the
    timeout, the output, the child's own CPU seconds from wait4, exact with --jobs > 1 too)."""
    with open(log_path, "w") as log_file:
        proc = subprocess.Popen(cmd, stdout=log_file, stderr=subprocess.STDOUT)
        deadline = time.monotonic() + timeout
        killed = False
        while True:
            pid, status, usage = os.wait4(proc.pid, os.WNOHANG)
            if pid == proc.pid:
                break
            if time.monotonic() > deadline:
                proc.kill()
                killed = True
                pid, status, usage = os.wait4(proc.pid, 0)
                break
            time.sleep(0.05)
        proc.returncode = os.waitstatus_to_exitcode(status)  # reaped: Popen must not wait again
    return (None if killed else proc.returncode, log_path.read_text(errors="replace"),
            usage.ru_utime + usage.ru_stime)


def plan_one(directory: Path, entry: dict[str, Any], sipline: str, timeout: float,
             force: bool) -> dict[str, Any]:
    run_dir = directory / "runs" / entry["name"]
    record_path = run_dir / "record.json"
    if record_path.exists() and not force:
        return json.loads(record_path.read_text())
    run_dir.mkdir(parents=True, exist_ok=True)
    for stale in ("solution.json", "certificate.json"):
        (run_dir / stale).unlink(missing_ok=True)
    cmd = [sipline, "plan", str(directory / entry["file"]), "--out", str(run_dir),
           "--threads", "1", "--progress", "quiet"]
    t0 = time.monotonic()
    code, log, cpu = run_timed(cmd, timeout, run_dir / "plan.log")
    wall = time.monotonic() - t0
    # CPU seconds of the plan (user + system): on a shared machine a plan's wall time grows with
    # the load, its CPU time much less.
    rec: dict[str, Any] = {"name": entry["name"], "family": entry["family"], "exit": code,
                           "wall_seconds": round(wall, 3), "cpu_seconds": round(cpu, 3)}
    sol_path = run_dir / "solution.json"
    if code is None:
        rec["status"] = "timeout"
    elif sol_path.exists():
        sol = json.loads(sol_path.read_text())
        rec["status"] = sol["status"]
        solver = sol.get("solver", {})
        rec["solver_seconds"] = solver.get("seconds")
        rec["outer_iterations"] = solver.get("outer_iterations")
        rec["solves"] = [{k: s.get(k) for k in ("subdivisions", "method", "warm_start", "status",
                                                 "outer_iterations", "max_violation",
                                                 "sampled_violation")}
                         for s in solver.get("solves", [])]
        rec["duration"] = sol.get("duration")
        if "hint" in sol:
            rec["hint"] = sol["hint"]
        worst = sol.get("worst_constraints", [])
        rec["worst"] = worst[:5]
        rec["worst_families"] = sorted({row_family(w) for w in worst})
    else:
        rec["status"] = "error"
        rec["error"] = log.strip().splitlines()[-1] if log.strip() else f"exit {code}"
    cert_path = run_dir / "certificate.json"
    if cert_path.exists():
        cert = json.loads(cert_path.read_text())
        rec["certificate"] = {k: cert["summary"].get(k) for k in
                              ("proven", "undecided", "violated", "all_proven")}
        bad: dict[str, int] = {}
        for item in cert.get("entries", []):
            if item.get("status") != "proven":
                kind = item.get("kind", "?")
                bad[kind] = bad.get(kind, 0) + 1
        rec["certificate"]["not_proven_kinds"] = bad
    record_path.write_text(json.dumps(rec, indent=1) + "\n")
    return rec


def sha256(path: str) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def cmd_run(args: argparse.Namespace) -> int:
    directory = Path(args.dir)
    manifest = json.loads((directory / "manifest.json").read_text())
    sipline = str(Path(args.sipline).resolve())
    entries = manifest["problems"]
    if args.family:
        entries = [e for e in entries if e["family"] in args.family]
    if args.name:
        entries = [e for e in entries if e["name"] in args.name]
    info = {"sipline": sipline, "sipline_sha256": sha256(sipline), "jobs": args.jobs,
            "timeout": args.timeout, "started": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
            "binary_commit": args.binary_commit, "machine": args.machine}
    (directory / "runs").mkdir(exist_ok=True)
    (directory / "runs" / "run.json").write_text(json.dumps(info, indent=1) + "\n")
    done = 0
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        futures = {pool.submit(plan_one, directory, e, sipline, args.timeout, args.force): e
                   for e in entries}
        for fut in concurrent.futures.as_completed(futures):
            rec = fut.result()
            done += 1
            print(f"[{done}/{len(entries)}] {rec['name']}: {rec['status']} "
                  f"{rec['wall_seconds']:.1f} s", flush=True)
    info["finished"] = time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime())
    (directory / "runs" / "run.json").write_text(json.dumps(info, indent=1) + "\n")
    return 0


def percentile(values: list[float], q: float) -> float:
    """Linear interpolation between closest ranks (numpy's default)."""
    v = sorted(values)
    if not v:
        return math.nan
    pos = (len(v) - 1) * q
    lo, hi = math.floor(pos), math.ceil(pos)
    return v[lo] + (v[hi] - v[lo]) * (pos - lo)


def cause(rec: dict[str, Any]) -> str:
    """The status, the kinds of the certificate's entries not proven (violated or undecided) and
    the family of the plan's worst row."""
    status = rec["status"]
    if status in ("timeout", "error"):
        return status
    kinds = sorted(rec.get("certificate", {}).get("not_proven_kinds", {}))
    worst = rec.get("worst") or []
    parts = [status]
    if kinds:
        parts.append(f"not proven: {', '.join(kinds)}")
    if worst:
        parts.append(f"worst row: {row_family(worst[0])}")
    return "; ".join(parts)


def not_proven(directory: Path, name: str, limit: int = 3) -> str:
    """The certificate's first entries not proven: 'ROW STATUS ENCLOSURE vs BOUNDS'."""
    path = directory / "runs" / name / "certificate.json"
    if not path.exists():
        return ""
    out = []
    for e in json.loads(path.read_text()).get("entries", []):
        if e.get("status") == "proven":
            continue
        def num(v: Any) -> str:  # a number, or the certificate's text for a non-finite one
            return f"{v:.6g}" if isinstance(v, (int, float)) else str(v)

        enc, b = e.get("enclosure", ["?", "?"]), e.get("bounds", ["?", "?"])
        out.append(f"{e['constraint']} {e['status']}: [{num(enc[0])}, {num(enc[1])}] vs "
                   f"[{num(b[0])}, {num(b[1])}] {e.get('unit', '')}".rstrip())
        if len(out) == limit:
            break
    return "; ".join(out)


def cmd_report(args: argparse.Namespace) -> int:
    directory = Path(args.dir)
    manifest = json.loads((directory / "manifest.json").read_text())
    run_info_path = directory / "runs" / "run.json"
    run_info = json.loads(run_info_path.read_text()) if run_info_path.exists() else {}
    records = []
    for e in manifest["problems"]:
        path = directory / "runs" / e["name"] / "record.json"
        if path.exists():
            records.append(json.loads(path.read_text()))
    solver = ("the defaults (no solver section)" if manifest.get("solver", "defaults") == "defaults"
              else "the templates' caps (generate --template-solver)")
    lines = [f"Seed {manifest['seed']}, solver settings: {solver}"
             f", {len(records)} of {len(manifest['problems'])} problems "
             f"planned; sipline {run_info.get('binary_commit') or '?'} "
             f"(sha256 {run_info.get('sipline_sha256', '?')[:12]}), `--threads 1`, one plan at a "
             f"time ({run_info.get('jobs', '?')} job), timeout {run_info.get('timeout', '?')} s"
             f"{', ' + run_info['machine'] if run_info.get('machine') else ''}.", ""]
    lines += ["| family | problems | certified | rate | median plan s | p95 plan s | "
              "median CPU s | p95 CPU s | refined (solves > 1) | statuses |",
              "|---|---|---|---|---|---|---|---|---|---|"]
    groups: dict[str, list[dict[str, Any]]] = {}
    for r in records:
        groups.setdefault(r["family"], []).append(r)

    def row(name: str, rs: list[dict[str, Any]]) -> str:
        ok = sum(r["status"] in SUCCESS for r in rs)
        times = [r["wall_seconds"] for r in rs]
        cpus = [r.get("cpu_seconds", float("nan")) for r in rs]
        refined = sum(len(r.get("solves", [])) > 1 for r in rs)
        statuses: dict[str, int] = {}
        for r in rs:
            statuses[r["status"]] = statuses.get(r["status"], 0) + 1
        st = ", ".join(f"{k} {v}" for k, v in sorted(statuses.items()))
        return (f"| {name} | {len(rs)} | {ok} | {100 * ok / len(rs):.0f} % | "
                f"{statistics.median(times):.1f} | {percentile(times, 0.95):.1f} | "
                f"{statistics.median(cpus):.1f} | {percentile(cpus, 0.95):.1f} | {refined} | "
                f"{st} |")

    for fam in manifest["families"]:
        if fam in groups:
            lines.append(row(fam, groups[fam]))
    if records:
        lines.append(row("**all**", records))
    failures = [r for r in records if r["status"] not in SUCCESS]
    lines += ["", f"Failures by cause ({len(failures)}): the status, the kinds of the "
              "certificate's entries not proven and the family of the plan's worst row "
              "(timeout: killed at the timeout, no files).", ""]
    if failures:
        by_cause: dict[str, list[str]] = {}
        for r in failures:
            by_cause.setdefault(cause(r), []).append(r["name"])
        lines += ["| cause | count | problems |", "|---|---|---|"]
        for why, names in sorted(by_cause.items(), key=lambda kv: -len(kv[1])):
            lines.append(f"| {why} | {len(names)} | {', '.join(names)} |")
        lines += ["", "| problem | status | wall s | solves (subdivisions: status) | "
                  "certificate proven/undecided/violated | not proven | hint |",
                  "|---|---|---|---|---|---|---|"]
        for r in failures:
            solves = "; ".join(f"{s['subdivisions']}{' grid' if s.get('method') == 'grid' else ''}"
                               f": {s['status']}" for s in r.get("solves", []))
            cs = r.get("certificate", {})
            cert = f"{cs.get('proven')}/{cs.get('undecided')}/{cs.get('violated')}" if cs else "–"
            hint = (r.get("hint") or r.get("error") or "").replace("|", "\\|")
            lines.append(f"| {r['name']} | {r['status']} | {r['wall_seconds']:.1f} | "
                         f"{solves or '–'} | {cert} | {not_proven(directory, r['name'])} | "
                         f"{hint} |")
    text = "\n".join(lines) + "\n"
    if args.out:
        Path(args.out).write_text(text)
    print(text, end="")
    return 0


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    sub = ap.add_subparsers(dest="command", required=True)
    g = sub.add_parser("generate", help="write the zoo's problems and manifest.json")
    g.add_argument("--seed", type=int, required=True)
    g.add_argument("--out", required=True, help="output folder")
    g.add_argument("--models", help="the models folder (default: this repository's models/)")
    g.add_argument("--family", action="append", help="only this family (repeatable)")
    g.add_argument("--count", type=int, help="problems per family (default: each family's own)")
    g.add_argument("--template-solver", action="store_true",
                   help="write each template's solver caps (iterations, tolerance, time limit): "
                        "the comparison with the defaults")
    g.set_defaults(func=cmd_generate)
    r = sub.add_parser("run", help="plan every problem of a generated folder")
    r.add_argument("dir")
    r.add_argument("--sipline", required=True, help="the sipline executable")
    r.add_argument("--jobs", type=int, default=1, help="plans at once (default 1)")
    r.add_argument("--timeout", type=float, default=300.0, help="seconds per plan (default 300)")
    r.add_argument("--family", action="append", help="only this family (repeatable)")
    r.add_argument("--name", action="append", help="only this problem (repeatable)")
    r.add_argument("--force", action="store_true", help="re-plan problems already recorded")
    r.add_argument("--binary-commit", default="", help="the commit the binary was built from")
    r.add_argument("--machine", default="", help="a note on the machine, for the report")
    r.set_defaults(func=cmd_run)
    p = sub.add_parser("report", help="markdown table of a run")
    p.add_argument("dir")
    p.add_argument("--out", help="also write the table to this file")
    p.set_defaults(func=cmd_report)
    args = ap.parse_args(argv)
    return int(args.func(args))


if __name__ == "__main__":
    sys.exit(main())
