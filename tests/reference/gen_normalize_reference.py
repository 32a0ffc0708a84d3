#!/usr/bin/python3
"""Reference vectors for the normalization of quaternion input (src/core/representation.cpp's
check_quat), from scipy's Rotation.from_quat.

Run with Debian's interpreter (scipy 1.10.1, numpy 1.24):

    /usr/bin/python3 tests/reference/gen_normalize_reference.py            # write and verify
    /usr/bin/python3 tests/reference/gen_normalize_reference.py --verify-only

Writes normalize.json next to this script, then loads it back and checks every entry against a
second computation in exact rational arithmetic (fractions): each component of scipy's result
is within 2^-50 of the true q / |q|, with its sign. Deterministic: fixed seeds, floats printed with
repr (json), so re-running gives identical bytes.

Each case: "quat_wxyz_in", a quaternion [w, x, y, z] as a user writes it, and "quat_wxyz",
scipy's `from_quat([x, y, z, w]).as_quat()` reordered to [w, x, y, z] (sign as given: scipy
1.10 does not canonicalize). The sections:
- "unit": 300 rotations of `Rotation.random` as scipy prints them (repr of as_quat), the form in
  which unit quaternions reach rotkit from files; most sum to exactly 1 in floating point.
- "scaled": 200 seeded normal 4-vectors times 10^u, u uniform in [-100, 100] (squares well inside
  the double range).
- "special": exact unit axes, the half-angle quaternions 0.5 (x4) and sqrt(1/2), integer inputs,
  w = 0, negative w.
"""
import json
import math
import os
import sys
from fractions import Fraction

import numpy as np
import scipy
from scipy.spatial.transform import Rotation as R

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from refcommon import write_or_verify  # noqa: E402

GENERATOR = "tests/reference/gen_normalize_reference.py"
OUTPUT = "normalize.json"


def scipy_normalized(q_wxyz):
    w, x, y, z = q_wxyz
    r = R.from_quat([x, y, z, w]).as_quat()
    return [float(r[3]), float(r[0]), float(r[1]), float(r[2])]


def case(q_wxyz):
    q = [float(v) for v in q_wxyz]
    return {"quat_wxyz_in": q, "quat_wxyz": scipy_normalized(q)}


def build():
    unit = [case([q[3], q[0], q[1], q[2]])
            for q in R.random(300, random_state=20261223).as_quat()]
    rng = np.random.default_rng(1223)
    scaled = []
    for _ in range(200):
        v = rng.normal(size=4) * 10.0 ** rng.uniform(-100, 100)
        scaled.append(case(v))
    h = math.sqrt(0.5)
    special = [case(q) for q in (
        [1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1], [-1, 0, 0, 0], [2, 0, 0, 0],
        [0.5, 0.5, 0.5, 0.5], [-0.5, 0.5, -0.5, 0.5], [1, 1, 1, 1], [h, h, 0, 0], [h, 0, h, 0],
        [0, h, 0, h], [h, 0, 0, -h], [0, 0.6, -0.8, 0], [3, 4, 0, 0], [0, 0, 3, -4],
        [1, 2, 3, 4], [1e-3, 0, 0, 1], [1, 1e-9, 0, 0], [1, 1e-200, 1e-200, 0])]
    return {"unit": unit, "scaled": scaled, "special": special}


def verify():
    with open(os.path.join(HERE, OUTPUT)) as f:
        ref = json.load(f)
    counts = {}
    for section in ("unit", "scaled", "special"):
        unchanged = 0
        for c in ref[section]:
            q_in = [Fraction(v) for v in c["quat_wxyz_in"]]
            n2 = sum(v * v for v in q_in)
            for v_in, v_out in zip(q_in, c["quat_wxyz"]):
                # |v_out - v_in / |q|| <= 2^-50 (a few roundings of a unit vector's component),
                # checked squared to stay rational; the sign kept.
                tol = Fraction(1, 2**50)
                exact_sq = v_in * v_in / n2
                lo, hi = abs(Fraction(v_out)) - tol, abs(Fraction(v_out)) + tol
                assert (v_in > 0) == (v_out > 0) and (v_in < 0) == (v_out < 0), c
                assert max(lo, Fraction(0)) ** 2 <= exact_sq <= hi * hi, c
            unchanged += c["quat_wxyz"] == c["quat_wxyz_in"]
        counts[section] = (len(ref[section]), unchanged)
    assert counts["unit"][0] == 300 and counts["unit"][1] > 200, counts
    print("verified: %s: %s (cases, unchanged by normalization)" % (OUTPUT, counts))


def main():
    header = {"generator": GENERATOR, "scipy": scipy.__version__, "numpy": np.__version__}
    parts = ["%s: %s" % (json.dumps(k), json.dumps(v)) for k, v in header.items()]
    for k, items in build().items():
        parts.append("%s: [\n%s\n ]" % (json.dumps(k),
                                         ",\n".join("  " + json.dumps(c) for c in items)))
    write_or_verify(os.path.join(HERE, OUTPUT), OUTPUT, "{\n " + ",\n ".join(parts) + "\n}\n")
    verify()


if __name__ == "__main__":
    main()
