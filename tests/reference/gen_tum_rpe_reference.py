#!/usr/bin/python3
"""Reference figures for `rotkit rpe --tum` (the TUM RGB-D benchmark's evaluate_rpe.py with
--fixed_delta): written here in plain numpy from the script's definition (its
find_closest_index binary search, its pairs of EST rows, its association within twice the
ground truth's median time step, its error pose and acos-of-trace angle), independently of
rotkit and without importing the script, on trajectories/ref.txt and est.txt (TUM files of
gen_ape_reference.py) and rpg/'s pair (gen_rpg_reference.py).

With --tum SRC (a folder holding evaluate_rpe.py of the TUM RGB-D benchmark tools), the numpy
figures are first checked against the script's own evaluate_trajectory on the same files (read
by its read_trajectory), to 1e-12 relative (the rotation 1e-9, and 1e-5 degrees where an angle
is acos's noise: see check_against_script); nothing of it is written.

Writes tum_rpe_reference.json: for each case (delta, unit, offset) the pair count and the
statistics (rmse mean median std min max) of the translation error (m) and the rotation error
(degrees). Deterministic.

    /usr/bin/python3 tests/reference/gen_tum_rpe_reference.py [--tum SRC] [--verify-only]
"""
import json
import math
import os
import sys

import numpy as np

from refcommon import dcm, error_statistics, write_or_verify

HERE = os.path.dirname(os.path.abspath(__file__))
OUTPUT = os.path.join(HERE, "tum_rpe_reference.json")
# The path and angle cases run on rpg/'s pair: trajectories/est.txt stands still now and then
# (two rows of one position), and the nearest of two equal path lengths is then whichever the
# script's rounding (its matrix inverse) makes nearer, 1e-16 apart.
FILES = {"trajectories": ("trajectories/ref.txt", "trajectories/est.txt"),
         "rpg": ("rpg/stamped_groundtruth.txt", "rpg/stamped_traj_estimate.txt")}
CASES = [
    {"files": "trajectories", "delta": 1.0, "unit": "s", "offset": 0.0},
    {"files": "trajectories", "delta": 0.25, "unit": "s", "offset": 0.01},
    {"files": "trajectories", "delta": 5.0, "unit": "f", "offset": 0.0},
    {"files": "rpg", "delta": 2.0, "unit": "m", "offset": 0.0},
    {"files": "rpg", "delta": 10.0, "unit": "deg", "offset": 0.0},
    {"files": "rpg", "delta": 0.2, "unit": "rad", "offset": 0.0},
    {"files": "rpg", "delta": 0.5, "unit": "s", "offset": 0.0},
]


def read(path):
    """Times (floats of the text) and 4x4 poses of a TUM file, sorted by time."""
    rows = []
    with open(path) as f:
        for line in f:
            if not line.strip() or line.startswith("#"):
                continue
            v = [float(x) for x in line.split()]
            t = np.eye(4)
            q = np.array([v[7], v[4], v[5], v[6]])
            t[:3, :3] = dcm(q / np.linalg.norm(q))
            t[:3, 3] = v[1:4]
            rows.append((v[0], t))
    rows.sort(key=lambda r: r[0])
    return [r[0] for r in rows], [r[1] for r in rows]


def closest(values, t):
    """The script's find_closest_index: a binary search keeping the nearest element visited."""
    begin, end, best = 0, len(values), 0
    difference = abs(values[0] - t)
    while begin < end:
        middle = (begin + end) // 2
        if abs(values[middle] - t) < difference:
            difference = abs(values[middle] - t)
            best = middle
        if t == values[middle]:
            return middle
        if values[middle] > t:
            end = middle
        else:
            begin = middle + 1
    return best


def angle(m):
    return math.acos(min(1.0, max(-1.0, (np.trace(m[:3, :3]) - 1) / 2)))


def relative(a, b):
    """a^-1 b of rigid motions (the script's ominus), with the transpose for the inverse: a step
    between equal positions is exactly 0 long, as a path length that stands still must be."""
    r = np.eye(4)
    r[:3, :3] = a[:3, :3].T @ b[:3, :3]
    r[:3, 3] = a[:3, :3].T @ (b[:3, 3] - a[:3, 3])
    return r


def evaluate(gt_t, gt, est_t, est, delta, unit, offset):
    if unit == "s":
        index = list(est_t)
    elif unit == "f":
        index = list(range(len(est)))
    else:
        index = [0.0]
        for k in range(len(est) - 1):
            step = relative(est[k + 1], est[k])
            inc = np.linalg.norm(step[:3, 3]) if unit == "m" else angle(step)
            index.append(index[-1] + inc * (180 / np.pi if unit == "deg" else 1))
    pairs = []
    for i in range(len(est)):
        j = closest(index, index[i] + delta)
        if j != len(est) - 1:
            pairs.append((i, j))
    max_dt = 2 * float(np.median([s - t for s, t in zip(gt_t[1:], gt_t[:-1])]))
    trans, rot = [], []
    for i, j in pairs:
        g0 = closest(gt_t, est_t[i] + offset)
        g1 = closest(gt_t, est_t[j] + offset)
        if abs(gt_t[g0] - (est_t[i] + offset)) > max_dt or \
                abs(gt_t[g1] - (est_t[j] + offset)) > max_dt:
            continue
        e = relative(relative(est[j], est[i]), relative(gt[g1], gt[g0]))
        trans.append(float(np.linalg.norm(e[:3, 3])))
        rot.append(angle(e))
    return trans, rot


def check_against_script(src, doc):
    sys.path.insert(0, src)
    import evaluate_rpe

    class SortedKeys(dict):
        """keys() as a sorted list: the script sorts keys() in place (Python 2)."""
        def keys(self):
            return sorted(super().keys())

    worst = 0.0
    for case in doc["cases"]:
        gt_path, est_path = (os.path.join(HERE, f) for f in FILES[case["files"]])
        gt = SortedKeys(evaluate_rpe.read_trajectory(gt_path))
        est = SortedKeys(evaluate_rpe.read_trajectory(est_path))
        result = evaluate_rpe.evaluate_trajectory(gt, est, 0, True, case["delta"], case["unit"],
                                                  case["offset"], 1.0)
        trans = [r[4] for r in result]
        rot = [math.degrees(r[5]) for r in result]
        for name, values in (("trans", trans), ("rot_deg", rot)):
            ref = error_statistics(values)
            for key, value in case[name].items():
                # Relative, with a floor at rounding's level: a pair whose two relative motions
                # are equal (EST standing still where REF does) has a translation error of 1e-16
                # and an angle that is acos's noise, sqrt(2e-16) rad or about 1e-6 degrees; the
                # angle of 0.3 degrees keeps 1e-11 of itself.
                tol, floor = (1e-9, 1e-5) if name == "rot_deg" else (1e-12, 1e-14)
                err = abs(ref[key] - value) / (abs(ref[key]) + floor / tol)
                worst = max(worst, err / tol * 1e-12)
                assert err <= tol, (case["unit"], name, key, ref[key], value)
    print(f"evaluate_rpe.py's evaluate_trajectory: every figure within {worst:.1e} of the "
          "1e-12 allowed (relative, or the floors above)")


def main():
    cases = []
    for c in CASES:
        gt_t, gt = read(os.path.join(HERE, FILES[c["files"]][0]))
        est_t, est = read(os.path.join(HERE, FILES[c["files"]][1]))
        trans, rot = evaluate(gt_t, gt, est_t, est, c["delta"], c["unit"], c["offset"])
        cases.append({**c, "trans": error_statistics(trans),
                      "rot_deg": error_statistics([math.degrees(r) for r in rot])})
    doc = {"generator": "tests/reference/gen_tum_rpe_reference.py", "cases": cases}
    if "--tum" in sys.argv:
        check_against_script(sys.argv[sys.argv.index("--tum") + 1], doc)
    write_or_verify(OUTPUT, "tum_rpe_reference.json", json.dumps(doc, indent=1) + "\n")
    for c in cases:
        print(c["files"], c["unit"], c["delta"], c["offset"], c["trans"]["count"], "pairs")


if __name__ == "__main__":
    main()
