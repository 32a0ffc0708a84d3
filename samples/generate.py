#!/usr/bin/env python3
"""Generates the sample files in this folder (pure Python, deterministic).

  gyro_log.csv        a 200 Hz gyroscope log with ns timestamps, a slowly varying
                      non-commuting motion plus white noise and a small constant bias
  trajectory.csv      the true orientation of that motion at 20 Hz, EuRoC-style
                      (#timestamp [ns], p_x, p_y, p_z, q_w, q_x, q_y, q_z)
  trajectory_tum.txt  the same trajectory in TUM format (timestamp tx ty tz qx qy qz qw)
  poses.jsonl         the first 20 poses as JSON Lines objects
  transforms.csv      a chain of 4x4 homogeneous transforms (16 numbers, row-major)
  camera_times.txt    camera timestamps (s) at 15 Hz inside the trajectory's span
  estimate_tum.txt    an estimate of trajectory.csv in TUM format, as a VIO would write it:
                      its own world frame (yawed 30 degrees and shifted), 20 Hz times
                      jittered by up to 3 ms, 1 cm position noise, ~0.3 degree rotation noise

Run: python3 samples/generate.py (writes next to itself).
"""
import json
import math
import os
import random

from quaternion import qexp, qmul

HERE = os.path.dirname(os.path.abspath(__file__))
T0_NS = 1_700_000_000_000_000_000


def orientation(t):
    """q(t) = Exp(a t z) * Exp(b t x) * Exp(c sin(t) y): smooth, non-commuting."""
    a, b, c = 0.3, 0.5, 0.4
    return qmul(qmul(qexp((0, 0, a * t)), qexp((b * t, 0, 0))), qexp((0, c * math.sin(t), 0)))


def body_rate(t, h=1e-5):
    """omega_body = 2 Im(q* dq/dt), by a central difference of the closed form."""
    q = orientation(t)
    qp, qm = orientation(t + h), orientation(t - h)
    dq = tuple((p - m) / (2 * h) for p, m in zip(qp, qm))
    conj = (q[0], -q[1], -q[2], -q[3])
    w = qmul(conj, dq)
    return (2 * w[1], 2 * w[2], 2 * w[3])


def canon(q):
    return q if q[0] >= 0 else tuple(-c for c in q)


def fmt(x, d=9):
    return f"{x:.{d}f}"


def main():
    rng = random.Random(20261213)
    duration_s = 20.0
    # Gyro log, 200 Hz.
    bias = (0.002, -0.001, 0.0015)
    with open(os.path.join(HERE, "gyro_log.csv"), "w") as f:
        f.write("#timestamp [ns],w_x [rad s^-1],w_y [rad s^-1],w_z [rad s^-1],"
                "a_x [m s^-2],a_y [m s^-2],a_z [m s^-2]\n")
        for k in range(int(duration_s * 200) + 1):
            t_ns = T0_NS + k * 5_000_000
            t = k / 200.0
            w = body_rate(t)
            g = [w[i] + bias[i] + rng.gauss(0, 0.001) for i in range(3)]
            acc = [rng.gauss(0, 0.02), rng.gauss(0, 0.02), 9.81 + rng.gauss(0, 0.02)]
            f.write(f"{t_ns}," + ",".join(fmt(x) for x in g) + "," +
                    ",".join(fmt(x, 4) for x in acc) + "\n")
    # Ground-truth trajectory, 20 Hz.
    rows = []
    for k in range(int(duration_s * 20) + 1):
        t = k / 20.0
        q = canon(orientation(t))
        p = (math.cos(0.3 * t), math.sin(0.3 * t), 0.1 * t)
        rows.append((T0_NS + k * 50_000_000, p, q))
    with open(os.path.join(HERE, "trajectory.csv"), "w") as f:
        f.write("#timestamp [ns],p_x [m],p_y [m],p_z [m],q_w [],q_x [],q_y [],q_z []\n")
        for t_ns, p, q in rows:
            f.write(f"{t_ns}," + ",".join(fmt(x) for x in p) + "," +
                    ",".join(fmt(x) for x in q) + "\n")
    with open(os.path.join(HERE, "trajectory_tum.txt"), "w") as f:
        f.write("# timestamp tx ty tz qx qy qz qw\n")
        for t_ns, p, q in rows:
            t_s = t_ns / 1e9
            f.write(f"{t_s:.6f} " + " ".join(fmt(x, 6) for x in p) + " " +
                    " ".join(fmt(x, 6) for x in (q[1], q[2], q[3], q[0])) + "\n")
    with open(os.path.join(HERE, "poses.jsonl"), "w") as f:
        for t_ns, p, q in rows[:20]:
            f.write(json.dumps({"t": t_ns / 1e9, "x": round(p[0], 9), "y": round(p[1], 9),
                                "z": round(p[2], 9), "qw": round(q[0], 9), "qx": round(q[1], 9),
                                "qy": round(q[2], 9), "qz": round(q[3], 9)}) + "\n")
    # A chain of transforms: each a rotation about a random axis and a translation.
    with open(os.path.join(HERE, "transforms.csv"), "w") as f:
        for _ in range(5):
            axis = [rng.gauss(0, 1) for _ in range(3)]
            n = math.sqrt(sum(a * a for a in axis))
            ang = rng.uniform(-math.pi, math.pi)
            q = qexp(tuple(a / n * ang for a in axis))
            w, x, y, z = q
            R = [[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                 [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                 [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]]
            t = [round(rng.uniform(-2, 2), 3) for _ in range(3)]
            vals = R[0] + [t[0]] + R[1] + [t[1]] + R[2] + [t[2]] + [0, 0, 0, 1]
            f.write(",".join(fmt(v, 12) if isinstance(v, float) else str(v) for v in vals) + "\n")
    with open(os.path.join(HERE, "camera_times.txt"), "w") as f:
        k = 0
        while True:
            t_s = T0_NS / 1e9 + 0.033 + k / 15.0
            if t_s > T0_NS / 1e9 + duration_s - 0.05:
                break
            f.write(f"{t_s:.6f}\n")
            k += 1
    write_estimate(duration_s)


def write_estimate(duration_s):
    """estimate_tum.txt: est_p = Rz(-30 deg) (p - t), est_q = Rz(-30 deg) q, with noise."""
    rng = random.Random(15)
    yaw = math.radians(30.0)
    shift = (0.5, -0.2, 0.1)
    qz_inv = (math.cos(yaw / 2), 0.0, 0.0, -math.sin(yaw / 2))
    c, s = math.cos(-yaw), math.sin(-yaw)
    with open(os.path.join(HERE, "estimate_tum.txt"), "w") as f:
        f.write("# timestamp tx ty tz qx qy qz qw\n")
        for k in range(int(duration_s * 20) + 1):
            t = k / 20.0 + rng.uniform(-0.003, 0.003)
            if t < 0:
                t = 0.0
            p = (math.cos(0.3 * t), math.sin(0.3 * t), 0.1 * t)
            d = [p[i] - shift[i] for i in range(3)]
            e = [c * d[0] - s * d[1] + rng.gauss(0, 0.01), s * d[0] + c * d[1] + rng.gauss(0, 0.01),
                 d[2] + rng.gauss(0, 0.01)]
            noise = qexp(tuple(rng.gauss(0, 0.003) for _ in range(3)))
            q = canon(qmul(qmul(qz_inv, orientation(t)), noise))
            t_s = T0_NS // 1_000_000_000 + t
            f.write(f"{t_s:.6f} " + " ".join(fmt(x) for x in e) + " " +
                    " ".join(fmt(x) for x in (q[1], q[2], q[3], q[0])) + "\n")


if __name__ == "__main__":
    main()
