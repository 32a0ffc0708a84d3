#!/usr/bin/python3
"""Reference vectors for rotkit's pose operations (src/core/pose.hpp), from scipy and numpy.

Run with Debian's interpreter (scipy 1.10.1, numpy 1.24):

    /usr/bin/python3 tests/reference/gen_pose_reference.py            # write and verify
    /usr/bin/python3 tests/reference/gen_pose_reference.py --verify-only

Writes pose_operations.json next to this script, then loads it back and checks every entry
against a second computation (4x4 homogeneous matrices). Deterministic: fixed seeds, floats
printed with repr (json), so re-running gives identical bytes.

A pose a_T_b is a Hamilton unit quaternion [w, x, y, z] (as given, not canonicalized: some
cases give the antipodal quaternion on purpose) and a translation t; it maps p_b to
p_a = R p_b + t. Keys:
- "act": per pose, points p and R p + t ("transformed_points", scipy's apply plus t),
  R^T (p - t) ("inverse_transformed_points", apply(..., inverse=True)), R d
  ("transformed_directions") and R^T d ("inverse_transformed_directions") of the same vectors.
- "between": poses a, b and a^-1 b as a 4x4 row-major matrix ("between_matrix"), computed as
  numpy's inv(A) @ B of the homogeneous matrices.
"""
import json
import math
import os
import sys

import numpy as np
import scipy
from scipy.spatial.transform import Rotation as R

HERE = os.path.dirname(os.path.abspath(__file__))
GENERATOR = "tests/reference/gen_pose_reference.py"
OUTPUT = "pose_operations.json"


def fl(a):
    """Plain Python floats (json prints them with repr, which round-trips exactly)."""
    return [float(v) for v in np.asarray(a, dtype=float).ravel()]


def rot_of(q_wxyz):
    q = np.asarray(q_wxyz, dtype=float)
    return R.from_quat([q[1], q[2], q[3], q[0]])


def wxyz(r):
    q = r.as_quat()
    return fl([q[3], q[0], q[1], q[2]])


def homogeneous(q_wxyz, t):
    T = np.eye(4)
    T[:3, :3] = rot_of(q_wxyz).as_matrix()
    T[:3, 3] = t
    return T


def unit(v):
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)


def build():
    rng = np.random.default_rng(7013)
    seed = iter(range(7100, 7200))

    poses = [
        ("identity", [1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0]),
        ("translation only", [1.0, 0.0, 0.0, 0.0], [1.5, -2.0, 0.25]),
        ("pi about x, w = 0 exactly", [0.0, 1.0, 0.0, 0.0], [0.5, 1.0, -3.0]),
        ("pi about oblique axis", [0.0] + fl(unit([1.0, -2.0, 2.0])), [-1.0, 0.0, 2.0]),
        ("pi/2 about z", wxyz(R.from_rotvec([0.0, 0.0, math.pi / 2])), [1.0, 2.0, 3.0]),
        ("1e-9 rad", wxyz(R.from_rotvec(1e-9 * unit([3.0, -1.0, 2.0]))), [0.0, 0.0, 1.0]),
    ]
    for k in range(6):
        r = R.random(random_state=next(seed))
        q = wxyz(r)
        if k % 2 == 1:
            q = [-c for c in q]  # the antipodal quaternion: the same rotation
        name = "random %d%s" % (k, ", antipodal sign" if k % 2 == 1 else "")
        poses.append((name, q, fl(rng.normal(size=3) * rng.uniform(0.1, 20.0))))

    act = []
    for name, q, t in poses:
        r = rot_of(q)
        vs = rng.normal(size=(4, 3)) * rng.uniform(0.1, 10.0)
        vs[0] = [1.0, 0.0, 0.0]
        act.append({"name": name, "quat_wxyz": fl(q), "translation": fl(t),
                    "points": [fl(v) for v in vs],
                    "transformed_points": [fl(v) for v in r.apply(vs) + t],
                    "inverse_transformed_points": [fl(v) for v in
                                                   r.apply(vs - np.asarray(t), inverse=True)],
                    "transformed_directions": [fl(v) for v in r.apply(vs)],
                    "inverse_transformed_directions": [fl(v) for v in
                                                       r.apply(vs, inverse=True)]})

    between = []

    def add_between(name, qa, ta, qb, tb):
        M = np.linalg.inv(homogeneous(qa, ta)) @ homogeneous(qb, tb)
        between.append({"name": name, "a": {"quat_wxyz": fl(qa), "translation": fl(ta)},
                         "b": {"quat_wxyz": fl(qb), "translation": fl(tb)},
                         "between_matrix": fl(M)})

    ident = [1.0, 0.0, 0.0, 0.0]
    add_between("identity, identity", ident, [0, 0, 0], ident, [0, 0, 0])
    add_between("identity to pi about z", ident, [1, 2, 3], [0.0, 0.0, 0.0, 1.0], [-1, 0, 4])
    qa = wxyz(R.random(random_state=next(seed)))
    add_between("b the antipodal quaternion of a", qa, [0.5, -1, 2], [-c for c in qa], [1, 1, 1])
    add_between("pi about x to pi about y", [0.0, 1.0, 0.0, 0.0], [0, 0, 1],
                [0.0, 0.0, 1.0, 0.0], [0, 1, 0])
    for k in range(8):
        ra, rb = R.random(2, random_state=next(seed))
        ta, tb = rng.normal(size=(2, 3)) * rng.uniform(0.1, 20.0)
        add_between("random %d" % k, wxyz(ra), ta, wxyz(rb), tb)
    return {"act": act, "between": between}


def verify():
    with open(os.path.join(HERE, OUTPUT)) as f:
        ops = json.load(f)
    for c in ops["act"]:
        q = np.asarray(c["quat_wxyz"])
        assert abs(np.linalg.norm(q) - 1) < 1e-15, c["name"]
        T = homogeneous(q, c["translation"])
        Ti = np.linalg.inv(T)
        for k, v in enumerate(c["points"]):
            scale = max(1.0, np.abs(v).max(), np.abs(c["translation"]).max())
            h = np.append(v, 1.0)
            d = np.append(v, 0.0)
            assert np.abs((T @ h)[:3] - c["transformed_points"][k]).max() < 1e-13 * scale
            assert np.abs((Ti @ h)[:3] - c["inverse_transformed_points"][k]).max() < 1e-13 * scale
            assert np.abs((T @ d)[:3] - c["transformed_directions"][k]).max() < 1e-13 * scale
            assert np.abs((Ti @ d)[:3] - c["inverse_transformed_directions"][k]).max() < \
                1e-13 * scale
    for c in ops["between"]:
        a, b = c["a"], c["b"]
        # independent of inv(A) @ B: the closed form [Ra^T Rb, Ra^T (tb - ta)]
        Ra = rot_of(a["quat_wxyz"]).as_matrix()
        Rb = rot_of(b["quat_wxyz"]).as_matrix()
        M = np.eye(4)
        M[:3, :3] = Ra.T @ Rb
        M[:3, 3] = Ra.T @ (np.asarray(b["translation"]) - a["translation"])
        scale = max(1.0, np.abs(a["translation"]).max(), np.abs(b["translation"]).max())
        assert np.abs(M.ravel() - c["between_matrix"]).max() < 1e-13 * scale, c["name"]
    print("verified: %s: act %d poses, between %d pairs" % (OUTPUT, len(ops["act"]),
                                                            len(ops["between"])))


def main():
    if "--verify-only" not in sys.argv:
        header = {"generator": GENERATOR, "scipy": scipy.__version__, "numpy": np.__version__}
        # One case a line, as the other reference files.
        parts = ["%s: %s" % (json.dumps(k), json.dumps(v)) for k, v in header.items()]
        for k, items in build().items():
            parts.append("%s: [\n%s\n ]" % (json.dumps(k),
                                             ",\n".join("  " + json.dumps(c) for c in items)))
        with open(os.path.join(HERE, OUTPUT), "w") as f:
            f.write("{\n " + ",\n ".join(parts) + "\n}\n")
    verify()


if __name__ == "__main__":
    main()
