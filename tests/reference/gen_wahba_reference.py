#!/usr/bin/python3
"""Reference cases for rotkit align --vectors (src/core/wahba.hpp): Wahba's problem solved by
scipy's Rotation.align_vectors(a, b, weights), the rotation R minimizing sum w |a - R b|^2.

Run with Debian's interpreter (numpy 1.24, scipy 1.10):

    /usr/bin/python3 tests/reference/gen_wahba_reference.py            # write and verify
    /usr/bin/python3 tests/reference/gen_wahba_reference.py --verify-only

Writes wahba_reference.json: for each case the pairs a, b (and weights), `quat_wxyz` (Hamilton,
canonical: w > 0, or if w == 0 the first non-zero of x, y, z positive), `rssd` =
sqrt(sum w |a - R b|^2) summed from its definition with numpy for that rotation, scipy's own
`rssd_scipy` (scipy 1.10 computes it as sqrt(sum w (|a|^2 + |b|^2) - 2 trace), which loses
digits when it is small: kept for the record, checked here to 1e-6), and `determined`: the
pairs determine the rotation (more than one pair, B = sum w a b^T of rank >= 2 and
s2 + d s3 > 1e-12 s1 with d = det(U) det(V), numpy's SVD; Markley 1988).

Where the rotation comes from:
- determined cases: scipy's align_vectors;
- one pair: scipy >= 1.11 returns the smallest rotation taking b onto a, scipy 1.10 (installed)
  an arbitrary minimizer with a warning; the script computes the shortest arc from its
  definition (axis b x a, angle atan2(|b x a|, b . a); antiparallel: pi about b x e_k, e_k the
  coordinate axis of b's smallest |component|, rotkit's documented choice) and checks that it
  attains scipy's minimum (the same rssd);
- other cases that do not determine the rotation (parallel sets, pairs that cancel, a
  reflection): only `rssd`, the minimum, which every minimizer attains (scipy's rotation's).
Deterministic: fixed seed, floats written with repr.
"""
import json
import os
import sys
import warnings

import numpy as np

import scipy
from scipy.spatial.transform import Rotation as R

from refcommon import write_or_verify

HERE = os.path.dirname(os.path.abspath(__file__))
OUTPUT = os.path.join(HERE, "wahba_reference.json")


def canonical_wxyz(q_xyzw):
    q = [float(q_xyzw[3]), float(q_xyzw[0]), float(q_xyzw[1]), float(q_xyzw[2])]
    for v in q:
        if v > 0:
            return q
        if v < 0:
            return [-x for x in q]
    return q


def rssd_of(rot, a, b, w):
    d = a - rot.apply(b)
    return float(np.sqrt(np.sum(w * np.sum(d * d, axis=1))))


def shortest_arc(b, a):
    f = b / np.linalg.norm(b)
    t = a / np.linalg.norm(a)
    axis = np.cross(f, t)
    s = np.linalg.norm(axis)
    c = float(np.dot(f, t))
    if s == 0.0:
        if c >= 0.0:
            return R.identity()
        k = int(np.argmin(np.abs(f)))
        perpendicular = np.cross(f, np.eye(3)[k])
        return R.from_quat(list(perpendicular / np.linalg.norm(perpendicular)) + [0.0])
    return R.from_rotvec(np.arctan2(s, c) * axis / s)


def determined(a, b, w):
    if len(a) < 2:
        return False
    bm = np.einsum("i,ij,ik->jk", w, a, b)
    u, s, vt = np.linalg.svd(bm)
    d = 1.0 if np.linalg.det(u) * np.linalg.det(vt) > 0 else -1.0
    magnitude = float(np.sum(w * np.linalg.norm(a, axis=1) * np.linalg.norm(b, axis=1)))
    if not s[0] > 1e-12 * magnitude:
        return False
    return bool(s[1] > 1e-12 * s[0] and s[1] + d * s[2] > 1e-12 * s[0])


def case(name, a, b, weights=None):
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    w = np.ones(len(a)) if weights is None else np.asarray(weights, dtype=float)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        rot, rssd_scipy = R.align_vectors(a, b, weights)
    det = determined(a, b, w)
    out = {"name": name, "a": a.tolist(), "b": b.tolist()}
    if weights is not None:
        out["weights"] = w.tolist()
    out["determined"] = det
    out["scipy_warns"] = len(caught) > 0
    if det:
        chosen = rot
    elif len(a) == 1:
        chosen = shortest_arc(b[0], a[0])
    else:
        chosen = None
    out["rssd_scipy"] = float(rssd_scipy)
    if chosen is not None:
        out["quat_wxyz"] = canonical_wxyz(chosen.as_quat())
        out["rssd"] = rssd_of(chosen, a, b, w)
        # The shortest arc is a minimizer: scipy's rotation does no better.
        assert out["rssd"] <= rssd_of(rot, a, b, w) + 1e-12 * max(1.0, out["rssd"]), name
    else:
        out["rssd"] = rssd_of(rot, a, b, w)
    assert abs(out["rssd"] - float(rssd_scipy)) < 1e-6 * max(1.0, out["rssd"]), name
    return out


def generate():
    rng = np.random.default_rng(20261218)
    cases = []

    def unit_vectors(n):
        v = rng.normal(size=(n, 3))
        return v / np.linalg.norm(v, axis=1)[:, None]

    # Noiseless pairs of random rotations, 2 to 9 pairs, lengths 0.5 to 3.
    for k in range(8):
        rot = R.random(random_state=rng)
        b = unit_vectors(2 + k) * rng.uniform(0.5, 3.0, size=(2 + k, 1))
        cases.append(case(f"noiseless {2 + k} pairs", rot.apply(b), b))
    # Noisy observations, with and without weights.
    for k in range(6):
        n = 3 + 2 * k
        rot = R.random(random_state=rng)
        b = unit_vectors(n) * rng.uniform(0.5, 2.0, size=(n, 1))
        a = rot.apply(b) + 0.05 * rng.normal(size=(n, 3))
        weights = rng.uniform(0.1, 5.0, size=n) if k % 2 else None
        cases.append(case(f"noisy {n} pairs" + (" weighted" if k % 2 else ""), a, b, weights))
    # An accelerometer and a magnetometer (the TRIAD situation), the gravity weighted more.
    rot = R.from_euler("ZYX", [30, 10, -5], degrees=True)
    b = np.array([[0.0, 0.0, 9.81], [0.22, 0.0, -0.41]])
    a = rot.apply(b) + np.array([[0.01, -0.02, 0.0], [0.003, 0.001, -0.002]])
    cases.append(case("gravity and magnetic field", a, b, [10.0, 1.0]))
    # 180 degree rotations and near-identity ones.
    for name, rot in [("pi about x", R.from_rotvec([np.pi, 0, 0])),
                      ("pi about oblique", R.from_rotvec(np.pi * np.array([1, 2, 3]) / np.sqrt(14))),
                      ("1e-9 rad", R.from_rotvec([1e-9, -2e-9, 0.5e-9])),
                      ("identity", R.identity())]:
        b = unit_vectors(4)
        cases.append(case(name, rot.apply(b), b))
    # One pair: general, parallel, antiparallel.
    for k in range(3):
        a, b = unit_vectors(2) * rng.uniform(0.5, 2.0, size=(2, 1))
        cases.append(case(f"one pair {k}", [a], [b]))
    cases.append(case("one pair parallel", [[2.0, 4.0, 6.0]], [[1.0, 2.0, 3.0]]))
    cases.append(case("one pair antiparallel x", [[-1.0, 0.0, 0.0]], [[1.0, 0.0, 0.0]]))
    cases.append(case("one pair antiparallel oblique", [[-3.0, 1.0, -2.0]], [[3.0, -1.0, 2.0]]))
    cases.append(case("one pair weighted", [[0.0, 1.0, 0.0]], [[1.0, 0.0, 0.0]], [4.0]))
    # Sets that do not determine the rotation.
    u = np.array([1.0, 2.0, 2.0]) / 3.0
    v = np.array([0.0, 0.0, 1.0])
    cases.append(case("parallel and antiparallel set", [u, 2 * u, -u], [v, 2 * v, -v]))
    cases.append(case("b on one line", [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]], [v, v]))
    cases.append(case("pairs that cancel", [[1.0, 0.0, 0.0], [-1.0, 0.0, 0.0]], [v, v]))
    cases.append(case("reflection", np.diag([1.0, 1.0, -1.0]), np.eye(3)))
    return cases


def main():
    cases = generate()
    doc = {"generator": "tests/reference/gen_wahba_reference.py", "numpy": np.__version__,
           "scipy": scipy.__version__, "cases": cases}
    text = json.dumps(doc, indent=1) + "\n"
    if not write_or_verify(OUTPUT, "wahba_reference.json", text):
        return
    assert sum(c["determined"] for c in cases) >= 15
    print(f"wrote {OUTPUT}: {len(cases)} cases")


if __name__ == "__main__":
    main()
