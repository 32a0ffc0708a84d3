#!/usr/bin/python3
"""Reference figures for rotkit rpe --kitti (src/core/kitti_drift.hpp), computed independently
with numpy from the definition of the KITTI odometry benchmark's devkit (evaluate_odometry.cpp:
trajectoryDistances, lastFrameFromSegmentLength, calcSequenceErrors, rotationError,
translationError), not from rotkit's code.

Run with Debian's interpreter (numpy 1.24):

    /usr/bin/python3 tests/reference/gen_kitti_reference.py            # write and verify
    /usr/bin/python3 tests/reference/gen_kitti_reference.py --verify-only

Generates two poses files in KITTI's format (12 numbers a row: the 3x4 matrix [R t] row by row,
camera to world) into kitti/: ref.txt, a vehicle driving 2.5 m a frame over about 1 km of
curves, hills and a loop, and est.txt, the same drive seen by an odometry that drifts: each step
scaled by 1.004, yawed by a slowly varying bias, with noise on the step's rotation and
translation. Then writes kitti_reference.json: the devkit's per-length averages (100 ... 800 m)
and the average over all segments, as trans_pct (|t(E)| / L in %) and rot_deg_per_100m
(acos((tr R(E) - 1) / 2) / L in degrees per 100 m), E = (EST_i^-1 EST_j)^-1 (REF_i^-1 REF_j) as
4x4 matrices with numpy's inverse. The files are read back as written (repr of each double) so
that the figures are those of the files. Deterministic: fixed seed.
"""
import json
import math
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
DIR = os.path.join(HERE, "kitti")
OUTPUT = os.path.join(HERE, "kitti_reference.json")
LENGTHS = [100, 200, 300, 400, 500, 600, 700, 800]
STEP = 10


def rot_z(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1.0]])


def rot_y(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0, s], [0, 1.0, 0], [-s, 0, c]])


def rot_x(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[1.0, 0, 0], [0, c, -s], [0, s, c]])


def small_rotation(v):
    """exp of the skew matrix of v (Rodrigues)."""
    angle = np.linalg.norm(v)
    if angle == 0:
        return np.eye(3)
    k = v / angle
    kx = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + math.sin(angle) * kx + (1 - math.cos(angle)) * kx @ kx


def drive(n, rng):
    """REF and EST as lists of 4x4 poses."""
    ref, est = [], []
    t_ref = np.eye(4)
    t_est = np.eye(4)
    for k in range(n):
        ref.append(t_ref.copy())
        est.append(t_est.copy())
        # The step in the vehicle's frame: forward 2.5 m (x), turning and pitching smoothly.
        yaw_rate = 0.02 * math.sin(k / 37.0) + (0.04 if 150 <= k < 230 else 0.0)
        pitch = 0.004 * math.sin(k / 23.0)
        step = np.eye(4)
        step[:3, :3] = rot_z(yaw_rate) @ rot_y(pitch) @ rot_x(0.002 * math.cos(k / 11.0))
        step[:3, 3] = [2.5, 0.05 * math.sin(k / 5.0), 0.0]
        t_ref = t_ref @ step
        # The odometry's step: scaled, with a yaw bias and noise.
        noisy = np.eye(4)
        bias = rot_z(0.0008 + 0.0004 * math.sin(k / 60.0))
        noisy[:3, :3] = step[:3, :3] @ bias @ small_rotation(rng.normal(0, 0.0005, 3))
        noisy[:3, 3] = 1.004 * step[:3, 3] + rng.normal(0, 0.01, 3)
        t_est = t_est @ noisy
    return ref, est


def write_kitti(path, poses):
    with open(path, "w") as f:
        for p in poses:
            f.write(" ".join(repr(float(v)) for v in p[:3, :].reshape(-1)) + "\n")


def read_kitti(path):
    rows = np.loadtxt(path)
    poses = []
    for r in rows:
        p = np.eye(4)
        p[:3, :] = r.reshape(3, 4)
        poses.append(p)
    return poses


def devkit_errors(gt, result):
    """The devkit's calcSequenceErrors in double: (first, length, r_err / L, t_err / L)."""
    dist = [0.0]
    for i in range(1, len(gt)):
        dist.append(dist[-1] + float(np.linalg.norm(gt[i][:3, 3] - gt[i - 1][:3, 3])))
    errors = []
    for first in range(0, len(gt), STEP):
        for length in LENGTHS:
            last = next((i for i in range(first, len(dist)) if dist[i] > dist[first] + length), -1)
            if last == -1:
                continue
            delta_gt = np.linalg.inv(gt[first]) @ gt[last]
            delta_result = np.linalg.inv(result[first]) @ result[last]
            e = np.linalg.inv(delta_result) @ delta_gt
            d = 0.5 * (e[0, 0] + e[1, 1] + e[2, 2] - 1.0)
            r_err = math.acos(max(min(d, 1.0), -1.0))
            t_err = float(np.linalg.norm(e[:3, 3]))
            errors.append((first, length, r_err / length, t_err / length))
    return errors, dist[-1]


def figures(errors):
    t = [e[3] for e in errors]
    r = [e[2] for e in errors]
    return {"count": len(errors), "trans_pct": 100.0 * sum(t) / len(t),
            "rot_deg_per_100m": 100.0 * math.degrees(sum(r) / len(r))}


def compute():
    gt = read_kitti(os.path.join(DIR, "ref.txt"))
    result = read_kitti(os.path.join(DIR, "est.txt"))
    errors, path_m = devkit_errors(gt, result)
    per_length = []
    for length in LENGTHS:
        of = [e for e in errors if e[1] == length]
        if of:
            per_length.append(dict(length_m=length, **figures(of)))
    return {"path_m": path_m, "poses": len(gt), "summary": figures(errors),
            "per_length": per_length}


def main():
    if "--verify-only" not in sys.argv:
        os.makedirs(DIR, exist_ok=True)
        ref, est = drive(400, np.random.default_rng(20261216))
        write_kitti(os.path.join(DIR, "ref.txt"), ref)
        write_kitti(os.path.join(DIR, "est.txt"), est)
        doc = {"generator": "tests/reference/gen_kitti_reference.py", **compute()}
        with open(OUTPUT, "w") as f:
            json.dump(doc, f, indent=1)
            f.write("\n")
    with open(OUTPUT) as f:
        doc = json.load(f)
    again = compute()
    assert doc["summary"] == again["summary"] and doc["per_length"] == again["per_length"]
    assert len(doc["per_length"]) == len(LENGTHS), "every segment length has segments"
    s = doc["summary"]
    print(f"{doc['poses']} poses, path {doc['path_m']:.1f} m, {s['count']} segments: "
          f"{s['trans_pct']:.4f} %, {s['rot_deg_per_100m']:.4f} deg/100 m")


if __name__ == "__main__":
    main()
