"""Hamilton quaternions (w, x, y, z) as tuples, for the sample generators of this folder."""
import math


def qmul(a, b):
    """The Hamilton product a b."""
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return (aw * bw - ax * bx - ay * by - az * bz,
            aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw)


def qexp(v):
    """The unit quaternion of rotation vector v (radians); first order below 1e-12 rad."""
    th = math.sqrt(sum(c * c for c in v))
    if th < 1e-12:
        return (1.0, 0.5 * v[0], 0.5 * v[1], 0.5 * v[2])
    s = math.sin(th / 2) / th
    return (math.cos(th / 2), s * v[0], s * v[1], s * v[2])
