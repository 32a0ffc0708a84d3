"""What the reference generators of this folder share: Hamilton products of numpy quaternions,
their rotation matrices, error statistics, and writing a generated file or, with --verify-only,
checking that the committed one holds the same bytes."""
import sys

import numpy as np


def qmul(p, q):
    """The Hamilton product p q of quaternions [w, x, y, z]."""
    pw, px, py, pz = p
    qw, qx, qy, qz = q
    return np.array([pw * qw - px * qx - py * qy - pz * qz,
                     pw * qx + px * qw + py * qz - pz * qy,
                     pw * qy - px * qz + py * qw + pz * qx,
                     pw * qz + px * qy - py * qx + pz * qw])


def dcm(q):
    """The rotation matrix of a unit Hamilton quaternion [w, x, y, z]."""
    w, x, y, z = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def error_statistics(values):
    """count rmse mean median std min max of error values (numpy's, std with ddof 0), as the
    trajectory evaluation scripts print them."""
    v = np.array(values)
    return {"count": int(len(v)), "rmse": float(np.sqrt(np.dot(v, v) / len(v))),
            "mean": float(np.mean(v)), "median": float(np.median(v)), "std": float(np.std(v)),
            "min": float(np.min(v)), "max": float(np.max(v))}


def write_or_verify(path, name, text):
    """Writes `text` to `path`; with --verify-only on the command line asserts instead that the
    file holds exactly `text` (`name` in the messages). Returns True when it wrote."""
    if "--verify-only" in sys.argv:
        with open(path) as f:
            assert f.read() == text, f"{name} differs from a fresh computation"
        print(f"{name} verified")
        return False
    with open(path, "w") as f:
        f.write(text)
    return True
