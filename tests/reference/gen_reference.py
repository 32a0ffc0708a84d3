#!/usr/bin/python3
"""Reference vectors for rotkit from independent implementations (scipy, transforms3d).

Run with Debian's interpreter (scipy 1.10.1, transforms3d 0.4, numpy 1.24):

    /usr/bin/python3 tests/reference/gen_reference.py

Writes rotations.json, from_euler.json (with short_cases: sequences of one or two axes),
transforms3d.json and operations.json next to this
script, then loads them back and sanity-checks them. Deterministic: fixed seeds, floats printed
with repr (json), so re-running gives identical bytes.

Conventions of the JSON: quaternions are Hamilton [w, x, y, z] (scipy's x y z w is reordered),
canonical (w > 0, or when w == 0 the first non-zero of x, y, z positive) unless a field says it is
an input "as given"; matrices are 3x3 (or 4x4) row-major, flattened; angles in radians unless
"degrees": true.
"""
import json
import math
import os
import sys
import warnings

import numpy as np
import scipy
from scipy.spatial.transform import Rotation as R
from scipy.spatial.transform import Slerp
import transforms3d
import transforms3d.euler as t3e

HERE = os.path.dirname(os.path.abspath(__file__))
GENERATOR = "tests/reference/gen_reference.py"

UPPER = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"]
SEQS = UPPER + [s.lower() for s in UPPER]

# A sequence within this distance (rad) of its singular middle angle gets no scipy Euler entry:
# scipy 1.10's as_euler takes the middle angle from acos of a matrix element, so its error grows
# like ~5e-17 / distance (measured: 4.4e-11 rad at a distance of 1e-6). At 1e-3 the error is
# ~1e-13, below the 1e-12 the C++ tests allow. Those sequences are checked by round trip.
NEAR_SINGULAR = 1e-3
# A sequence is "locked" when the degenerate quaternion pair of Bernardes & Viollet is below this
# fraction of the norm (rotkit's threshold is 2e-15). No case may fall between LOCKED and
# 100 * LOCKED, so that the classification does not depend on the exact threshold.
LOCKED = 1e-15


# ----------------------------------------------------------------------------- helpers
def fl(a):
    """Plain Python floats (json prints them with repr, which round-trips exactly)."""
    return [float(v) for v in np.asarray(a, dtype=float).ravel()]


def canonical_wxyz(q_xyzw):
    q = np.asarray(q_xyzw, dtype=float)
    wxyz = np.array([q[3], q[0], q[1], q[2]])
    for v in wxyz:
        if v > 0:
            break
        if v < 0:
            wxyz = -wxyz
            break
    return wxyz


def quat_wxyz(rot):
    return fl(canonical_wxyz(rot.as_quat()))


def is_proper(seq):
    return seq[0].lower() == seq[2].lower()


def middle_singular_distance(seq, middle):
    if is_proper(seq):
        return min(abs(middle), abs(math.pi - middle))
    return abs(math.pi / 2 - abs(middle))


def degenerate_pair(seq, q_xyzw):
    """min(hypot(a, b), hypot(c, d)) / |(a, b, c, d)| of Bernardes & Viollet (2022): the pair
    that vanishes at gimbal lock (middle angle 0 or pi after the Tait-Bryan transform)."""
    ext = seq if seq.islower() else seq[::-1].lower()
    i, j, k = ("xyz".index(ch) for ch in ext)
    if i == k:
        k = 3 - i - j
        proper = True
    else:
        proper = False
    sign = (i - j) * (j - k) * (k - i) // 2
    q = np.asarray(q_xyzw, dtype=float)
    a, b, c, d = q[3], q[i], q[j], q[k] * sign
    if not proper:
        a, b, c, d = a - c, b + d, c + a, d - b
    n = math.sqrt(a * a + b * b + c * c + d * d)
    return min(math.hypot(a, b), math.hypot(c, d)) / n


def as_euler_quiet(rot, seq, degrees=False):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)
        return rot.as_euler(seq, degrees=degrees)


def write_json(name, header, sections):
    """header: dict of scalars; sections: dict name -> list of dicts, one item a line."""
    parts = []
    for k, v in header.items():
        parts.append("%s: %s" % (json.dumps(k), json.dumps(v)))
    for k, items in sections.items():
        body = ",\n".join("  " + json.dumps(it) for it in items)
        parts.append("%s: [\n%s\n ]" % (json.dumps(k), body))
    text = "{\n " + ",\n ".join(parts) + "\n}\n"
    with open(os.path.join(HERE, name), "w") as f:
        f.write(text)


def header():
    return {"generator": GENERATOR, "scipy": scipy.__version__, "numpy": np.__version__}


def unit(v):
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)


# ----------------------------------------------------------------------------- rotations.json
def rotation_case(name, rot):
    q = rot.as_quat()
    case = {"name": name, "quat_wxyz": quat_wxyz(rot), "matrix": fl(rot.as_matrix()),
            "rotvec": fl(rot.as_rotvec()), "mrp": fl(rot.as_mrp())}
    euler = {}
    locked = []
    for seq in SEQS:
        pair = degenerate_pair(seq, q)
        assert not (LOCKED <= pair < 100 * LOCKED), (name, seq, pair)
        if pair < LOCKED:
            locked.append(seq)
        ang = as_euler_quiet(rot, seq)
        if pair < LOCKED or middle_singular_distance(seq, ang[1]) < NEAR_SINGULAR:
            continue
        euler[seq] = fl(ang)
    case["euler"] = euler
    case["gimbal"] = bool(locked)
    case["locked_seqs"] = locked
    return case


def build_rotations():
    cases = []
    cases.append(rotation_case("identity", R.from_quat([0.0, 0.0, 0.0, 1.0])))
    small_axes = {"x": [1, 0, 0], "y": [0, 1, 0], "z": [0, 0, 1],
                  "oblique": unit([1, -2, 3]), "negz": [0, 0, -1]}
    for angle, tag in ((1e-9, "1e-9"), (1e-12, "1e-12")):
        for an, ax in small_axes.items():
            cases.append(rotation_case("tiny %s about %s" % (tag, an),
                                       R.from_rotvec(angle * np.asarray(ax, dtype=float))))
    rnd = R.random(60, random_state=20261213)
    for i in range(60):
        cases.append(rotation_case("random %d" % i, rnd[i]))
    # Exactly pi: w == 0 exactly (from_quat), and via rotvec (w = cos(pi/2) = 6e-17).
    for an, ax in (("x", [1, 0, 0]), ("y", [0, 1, 0]), ("z", [0, 0, 1])):
        cases.append(rotation_case("pi about %s (w = 0)" % an, R.from_quat(list(ax) + [0.0])))
        cases.append(rotation_case("pi about %s (rotvec)" % an,
                                   R.from_rotvec(math.pi * np.asarray(ax, dtype=float))))
    obl = unit([0.36, -0.48, 0.8])
    cases.append(rotation_case("pi about oblique (w = 0)", R.from_quat(fl(obl) + [0.0])))
    cases.append(rotation_case("pi about oblique, negative first (w = 0)",
                               R.from_quat(fl(-obl) + [0.0])))
    cases.append(rotation_case("pi about oblique (rotvec)", R.from_rotvec(math.pi * obl)))
    obl2 = unit([2.0, 1.0, -2.0])
    cases.append(rotation_case("pi - 1e-9 about oblique", R.from_rotvec((math.pi - 1e-9) * obl2)))
    cases.append(rotation_case("pi - 1e-9 about -x", R.from_rotvec((math.pi - 1e-9) * np.array([-1.0, 0, 0]))))
    for angle, tag in ((1e-6, "1e-6"), (math.pi / 2, "pi/2")):
        for an, ax in (("x", [1, 0, 0]), ("y", [0, 1, 0]), ("z", [0, 0, 1]),
                       ("oblique", unit([-1, 1, 1])), ("oblique2", unit([0.3, 0.1, -0.7]))):
            cases.append(rotation_case("%s about %s" % (tag, an),
                                       R.from_rotvec(angle * np.asarray(ax, dtype=float))))
    # Exact gimbal lock built with from_euler.
    gl = [("ZYX", [0.7, math.pi / 2, -0.3]), ("ZYX", [-2.1, -math.pi / 2, 1.2]),
          ("XYZ", [0.4, math.pi / 2, 0.9]), ("xyz", [1.1, -math.pi / 2, -0.5]),
          ("zyx", [2.5, math.pi / 2, 0.0]), ("YXZ", [-0.8, -math.pi / 2, 2.9]),
          ("zxy", [0.2, math.pi / 2, 0.3]),
          ("ZXZ", [0.5, 0.0, 0.25]), ("ZXZ", [1.3, math.pi, -0.4]),
          ("zyz", [-1.0, 0.0, 2.0]), ("XYX", [0.6, math.pi, 0.7]),
          ("yzy", [2.2, math.pi, -2.9]), ("ZYZ", [3.0, 0.0, 0.1])]
    for seq, ang in gl:
        cases.append(rotation_case("gimbal %s %r" % (seq, ang), R.from_euler(seq, ang)))
    names = [c["name"] for c in cases]
    assert len(names) == len(set(names))
    return cases


# ----------------------------------------------------------------------------- from_euler.json
def build_from_euler():
    rng = np.random.default_rng(1001)
    cases = []

    def add(seq, ang, degrees=False):
        rot = R.from_euler(seq, ang, degrees=degrees)
        cases.append({"seq": seq, "angles": fl(ang), "degrees": degrees,
                      "quat_wxyz": quat_wxyz(rot), "matrix": fl(rot.as_matrix())})

    for seq in SEQS:
        for _ in range(8):
            a = rng.uniform(-math.pi, math.pi)
            c = rng.uniform(-math.pi, math.pi)
            b = rng.uniform(0, math.pi) if is_proper(seq) else rng.uniform(-math.pi / 2, math.pi / 2)
            add(seq, [a, b, c])
        # outside the standard ranges
        add(seq, [4.0, -2.5, 7.0])
        add(seq, [-4.0, 3.5, -6.5])
        # degrees
        add(seq, [30.0, 45.0, 60.0], degrees=True)
        add(seq, [-170.0, 89.5 if not is_proper(seq) else 179.5, 720.5], degrees=True)
    return cases


def build_from_euler_short():
    """scipy's from_euler with one or two axes ("z", "ZY"): every such sequence, both cases."""
    rng = np.random.default_rng(1002)
    cases = []

    def add(seq, ang, degrees=False):
        # One axis: a scalar angle (a list of one would be a stack of one rotation).
        rot = R.from_euler(seq, ang[0] if len(seq) == 1 else ang, degrees=degrees)
        cases.append({"seq": seq, "angles": fl(ang), "degrees": degrees,
                      "quat_wxyz": quat_wxyz(rot), "matrix": fl(rot.as_matrix())})

    singles = ["X", "Y", "Z"]
    pairs = [a + b for a in "XYZ" for b in "XYZ" if a != b]
    for seq in singles + pairs + [s.lower() for s in singles + pairs]:
        for _ in range(3):
            add(seq, [rng.uniform(-math.pi, math.pi) for _ in seq])
        add(seq, [4.0, -6.5][:len(seq)])  # outside [-pi, pi]
        add(seq, [90.0, -30.0][:len(seq)], degrees=True)
    add("z", [math.pi])  # exactly pi: w == 0
    add("Z", [1e-9])
    return cases


# ----------------------------------------------------------------------------- transforms3d.json
def build_transforms3d():
    rng = np.random.default_rng(2002)
    cases = []
    for axes in t3e._AXES2TUPLE:
        scipy_seq = axes[1:] if axes[0] == "s" else axes[1:].upper()
        triples = [list(rng.uniform(-math.pi, math.pi, 3)) for _ in range(3)]
        triples.append([0.3, math.pi / 2, -0.2])
        for ang in triples:
            ang = fl(ang)
            m = t3e.euler2mat(ang[0], ang[1], ang[2], axes)
            q = t3e.euler2quat(ang[0], ang[1], ang[2], axes)  # w x y z
            rot = R.from_euler(scipy_seq, ang)
            # the mapping rotkit uses: s -> lowercase (extrinsic), r -> uppercase (intrinsic)
            assert np.abs(rot.as_matrix() - m).max() < 1e-14, (axes, ang)
            qs = canonical_wxyz(rot.as_quat())
            assert min(np.abs(qs - q).max(), np.abs(qs + q).max()) < 1e-14, (axes, ang)
            cases.append({"axes": axes, "scipy_seq": scipy_seq, "angles": ang,
                          "matrix": fl(m), "quat_wxyz": fl(q)})
    return cases


# ----------------------------------------------------------------------------- operations.json
def build_operations():
    ops = {}
    seed = iter(range(5000, 6000))

    compose = []
    for n in (2, 2, 2, 2, 2, 2, 3, 3, 3, 3, 3, 3):
        rs = R.random(n, random_state=next(seed))
        prod = rs[0]
        for k in range(1, n):
            prod = prod * rs[k]
        mat = rs[0].as_matrix()
        for k in range(1, n):
            mat = mat @ rs[k].as_matrix()
        assert np.abs(prod.as_matrix() - mat).max() < 1e-14
        compose.append({"quats_wxyz": [quat_wxyz(rs[k]) for k in range(n)],
                        "product_wxyz": quat_wxyz(prod)})
    ops["compose"] = compose

    inverse = []
    rs = R.random(10, random_state=next(seed))
    for k in range(10):
        inverse.append({"quat_wxyz": quat_wxyz(rs[k]), "inverse_wxyz": quat_wxyz(rs[k].inv())})
    ops["inverse"] = inverse

    apply = []
    rng = np.random.default_rng(3003)
    rs = R.random(8, random_state=next(seed))
    for k in range(8):
        vs = rng.normal(size=(5, 3)) * rng.uniform(0.1, 10.0)
        vs[0] = [1.0, 0.0, 0.0]
        apply.append({"quat_wxyz": quat_wxyz(rs[k]), "vectors": [fl(v) for v in vs],
                      "applied": [fl(v) for v in rs[k].apply(vs)],
                      "applied_inverse": [fl(v) for v in rs[k].apply(vs, inverse=True)]})
    ops["apply"] = apply

    slerp = []

    def add_slerp(name, times, quats_xyzw, queries):
        rots = R.from_quat(np.asarray(quats_xyzw, dtype=float))
        s = Slerp(np.asarray(times, dtype=float), rots)
        res = s(np.asarray(queries, dtype=float))
        given = [fl([q[3], q[0], q[1], q[2]]) for q in rots.as_quat()]  # as given (normalized)
        slerp.append({"name": name, "times": fl(times), "key_quats_wxyz": given,
                      "query_times": fl(queries),
                      "results_wxyz": [quat_wxyz(res[k]) for k in range(len(res))]})

    for n, keys in ((4, 0), (5, 1), (6, 2)):
        times = np.cumsum(np.concatenate([[rng.uniform(-1, 1)], rng.uniform(0.2, 2.0, n - 1)]))
        rots = R.random(n, random_state=next(seed))
        q = rots.as_quat()
        q[q[:, 3] < 0] *= -1
        queries = list(times) + list(rng.uniform(times[0], times[-1], 20 - n))
        add_slerp("%d keyframes" % n, times, q, sorted(queries))
    two_q = list(np.linspace(0.0, 1.0, 11)) + [1e-9, 0.123456789, 1 - 1e-9]
    r1 = R.random(random_state=next(seed))
    base = r1.as_quat()
    r2 = r1 * R.from_rotvec(1e-10 * unit([1, 2, 3]))
    add_slerp("1e-10 rad apart", [0.0, 1.0], [base, r2.as_quat()], two_q)
    r2 = r1 * R.from_rotvec(0.8 * unit([-1, 0.5, 2]))
    q2 = r2.as_quat()
    if np.dot(base, q2) < 0:
        q2 = -q2
    add_slerp("antipodal sign q0 given as -q0", [0.0, 1.0], [-base, q2], two_q)
    add_slerp("antipodal sign q1 given as -q1", [0.0, 1.0], [base, -q2], two_q)
    for ax in ([0, 0, 1], [1, -1, 0.5]):
        r2 = r1 * R.from_rotvec(math.radians(179.0) * unit(ax))
        add_slerp("179 degrees apart about %r" % (ax,), [0.0, 1.0], [base, r2.as_quat()], two_q)
    r2 = R.from_rotvec(math.radians(179.0) * unit([0, 1, 0]))
    add_slerp("identity to 179 degrees about y, times [2, 5]", [2.0, 5.0],
              [[0, 0, 0, 1.0], r2.as_quat()], [2.0, 2.5, 3.0, 3.5, 4.0, 4.5, 5.0])
    ops["slerp"] = slerp

    mean = []
    for n, weighted in ((5, False), (5, True), (12, False), (12, True), (30, False), (30, True)):
        rs = R.random(n, random_state=next(seed))
        w = rng.uniform(0.1, 3.0, n) if weighted else None
        m = rs.mean(weights=w)
        item = {"quats_wxyz": [quat_wxyz(rs[k]) for k in range(n)]}
        if weighted:
            item["weights"] = fl(w)
        item["mean_wxyz"] = quat_wxyz(m)
        mean.append(item)
    # clustered set (the practical use: averaging noisy estimates)
    center = R.random(random_state=next(seed))
    rs = center * R.from_rotvec(rng.normal(scale=0.05, size=(15, 3)))
    m = rs.mean()
    mean.append({"quats_wxyz": [quat_wxyz(rs[k]) for k in range(15)], "mean_wxyz": quat_wxyz(m)})
    ops["mean"] = mean

    se3 = []
    for k in range(8):
        rr = R.random(2, random_state=next(seed))
        ts = rng.normal(scale=3.0, size=(2, 3))
        T = []
        for j in range(2):
            M = np.eye(4)
            M[:3, :3] = rr[j].as_matrix()
            M[:3, 3] = ts[j]
            T.append(M)
        se3.append({"T1": fl(T[0]), "T2": fl(T[1]), "product": fl(T[0] @ T[1])})
    ops["se3"] = se3
    return ops


# ----------------------------------------------------------------------------- checks
def quat_to_matrix_wxyz(q):
    return R.from_quat([q[1], q[2], q[3], q[0]]).as_matrix()


def check_quat(q, canonical=True):
    assert len(q) == 4 and abs(np.linalg.norm(q) - 1) < 1e-15, q
    if canonical:
        nz = [v for v in q if v != 0]
        assert nz and nz[0] > 0, q


def check_matrix(m, q):
    m = np.asarray(m).reshape(3, 3)
    assert np.abs(m.T @ m - np.eye(3)).max() < 1e-14
    assert abs(np.linalg.det(m) - 1) < 1e-14
    assert np.abs(m - quat_to_matrix_wxyz(q)).max() < 1e-15


def verify():
    with open(os.path.join(HERE, "rotations.json")) as f:
        rot = json.load(f)
    assert rot["scipy"] == scipy.__version__
    n_euler = 0
    for c in rot["cases"]:
        q = c["quat_wxyz"]
        check_quat(q)
        check_matrix(c["matrix"], q)
        r = R.from_quat([q[1], q[2], q[3], q[0]])
        rv = np.asarray(c["rotvec"])
        assert np.linalg.norm(rv) <= math.pi + 1e-15
        assert (r.inv() * R.from_rotvec(rv)).magnitude() < 1e-15, c["name"]
        p = np.asarray(c["mrp"])
        assert np.linalg.norm(p) <= 1 + 1e-15
        assert (r.inv() * R.from_mrp(p)).magnitude() < 1e-15, c["name"]
        assert set(c["euler"]) <= set(SEQS)
        assert set(c["euler"]).isdisjoint(c["locked_seqs"])
        assert c["gimbal"] == bool(c["locked_seqs"])
        for seq, ang in c["euler"].items():
            n_euler += 1
            assert (r.inv() * R.from_euler(seq, ang)).magnitude() < 1e-14, (c["name"], seq)
            assert all(-math.pi <= a <= math.pi for a in ang)
            if is_proper(seq):
                assert 0 <= ang[1] <= math.pi
            else:
                assert -math.pi / 2 <= ang[1] <= math.pi / 2
        for seq in c["locked_seqs"]:
            # the rotation really is at the singular middle angle of seq
            ang = as_euler_quiet(r, seq)
            assert middle_singular_distance(seq, ang[1]) < 1e-7, (c["name"], seq, ang)
    with open(os.path.join(HERE, "from_euler.json")) as f:
        fe = json.load(f)
    assert len(fe["short_cases"]) == 18 * 5 + 2
    for c in fe["cases"] + fe["short_cases"]:
        check_quat(c["quat_wxyz"])
        check_matrix(c["matrix"], c["quat_wxyz"])
        ang = np.radians(c["angles"]) if c["degrees"] else np.asarray(c["angles"])
        # independent of scipy's from_euler: the product of elementary matrices
        M = np.eye(3)
        for axis, a in zip(c["seq"].lower(), ang):
            Ra = R.from_rotvec(a * np.eye(3)["xyz".index(axis)]).as_matrix()
            M = M @ Ra if c["seq"].isupper() else Ra @ M
        assert np.abs(M - np.asarray(c["matrix"]).reshape(3, 3)).max() < 1e-14, c
    with open(os.path.join(HERE, "transforms3d.json")) as f:
        t3 = json.load(f)
    assert len({c["axes"] for c in t3["cases"]}) == 24
    for c in t3["cases"]:
        q = np.asarray(c["quat_wxyz"])
        assert abs(np.linalg.norm(q) - 1) < 1e-15
        qc = q if q[0] > 0 else -q
        assert np.abs(np.asarray(c["matrix"]).reshape(3, 3) - quat_to_matrix_wxyz(qc)).max() < 1e-14
    with open(os.path.join(HERE, "operations.json")) as f:
        ops = json.load(f)

    def rq(q):
        return R.from_quat([q[1], q[2], q[3], q[0]])

    for c in ops["compose"]:
        M = np.eye(3)
        for q in c["quats_wxyz"]:
            check_quat(q)
            M = M @ quat_to_matrix_wxyz(q)
        assert np.abs(M - quat_to_matrix_wxyz(c["product_wxyz"])).max() < 1e-14
    for c in ops["inverse"]:
        assert (rq(c["quat_wxyz"]) * rq(c["inverse_wxyz"])).magnitude() < 1e-15
    for c in ops["apply"]:
        M = quat_to_matrix_wxyz(c["quat_wxyz"])
        for v, a, b in zip(c["vectors"], c["applied"], c["applied_inverse"]):
            assert np.abs(M @ v - a).max() < 1e-13 * max(1, np.abs(v).max())
            assert np.abs(M.T @ v - b).max() < 1e-13 * max(1, np.abs(v).max())
    for c in ops["slerp"]:
        times, keys = c["times"], [np.asarray(q) for q in c["key_quats_wxyz"]]
        for t, res in zip(c["query_times"], c["results_wxyz"]):
            check_quat(res)
            if t in times:
                k = times.index(t)
                assert (rq(keys[k]).inv() * rq(res)).magnitude() < 1e-14
            # independent: the textbook formula on the shortest arc of the enclosing interval
            k = max(i for i in range(len(times) - 1) if times[i] <= t)
            q0, q1 = keys[k], keys[k + 1]
            if np.dot(q0, q1) < 0:
                q1 = -q1
            u = (t - times[k]) / (times[k + 1] - times[k])
            om = math.atan2(np.linalg.norm(q1 - q0), np.linalg.norm(q1 + q0)) * 2
            if om < 1e-8:
                qt = (1 - u) * q0 + u * q1
            else:
                qt = (math.sin((1 - u) * om) * q0 + math.sin(u * om) * q1) / math.sin(om)
            qt /= np.linalg.norm(qt)
            assert (rq(qt).inv() * rq(res)).magnitude() < 1e-13, (c["name"], t)
    for c in ops["mean"]:
        check_quat(c["mean_wxyz"])
        # independent: the eigenvector of the largest eigenvalue of sum w q q^T (Markley 2007)
        Q = np.asarray(c["quats_wxyz"])
        w = np.asarray(c.get("weights", np.ones(len(Q))))
        vals, vecs = np.linalg.eigh((Q * w[:, None]).T @ Q)
        assert (rq(vecs[:, -1]).inv() * rq(c["mean_wxyz"])).magnitude() < 1e-13
    for c in ops["se3"]:
        T1 = np.asarray(c["T1"]).reshape(4, 4)
        T2 = np.asarray(c["T2"]).reshape(4, 4)
        assert np.abs(T1 @ T2 - np.asarray(c["product"]).reshape(4, 4)).max() < 1e-14
    print("verified: %d rotations (%d euler entries), %d + %d from_euler, %d transforms3d, "
          "operations %s" % (len(rot["cases"]), n_euler, len(fe["cases"]),
                             len(fe["short_cases"]), len(t3["cases"]),
                             {k: len(v) for k, v in ops.items() if isinstance(v, list)}))


def main():
    if "--verify-only" not in sys.argv:
        h = header()
        write_json("rotations.json", h, {"cases": build_rotations()})
        write_json("from_euler.json", h, {"cases": build_from_euler(),
                                          "short_cases": build_from_euler_short()})
        h3 = dict(h, transforms3d=transforms3d.__version__,
                  mapping="sXYZ -> scipy lowercase (extrinsic), rXYZ -> scipy uppercase "
                          "(intrinsic), same letters, angles in the given order")
        write_json("transforms3d.json", h3, {"cases": build_transforms3d()})
        write_json("operations.json", h, build_operations())
    verify()


if __name__ == "__main__":
    main()
