#!/usr/bin/env python3
"""Generates the IMU sample of this folder (pure Python, deterministic), for `rotkit fuse`.

  imu_log.csv    a 100 Hz IMU log, 20 s: time (s), gyroscope x y z (rad/s), accelerometer x y z
                 (m/s^2, specific force: +g upward at rest), magnetometer x y z (uT). At rest
                 for the first 2 s, then a tumbling motion with small linear accelerations;
                 the gyroscope has a bias that drifts after the first 2 s (as with a warming
                 sensor) and white noise, the other sensors white noise
  imu_truth.csv  the true orientation q_world_body at 20 Hz (time, q_w, q_x, q_y, q_z), world
                 north-west-up (z up, x toward magnetic north: rotkit fuse's default frame)

Run: python3 samples/generate_imu.py (writes next to itself).
"""
import math
import os
import random

from quaternion import qexp, qmul

HERE = os.path.dirname(os.path.abspath(__file__))
RATE_HZ = 100
DURATION_S = 20.0
BIAS = (0.01, -0.008, 0.006)  # rad/s, at rest
BIAS_DRIFT = (0.003, 0.002, -0.004)  # rad/s per second after 2 s
GRAVITY = 9.80665
DIP = math.radians(60.0)
FIELD_UT = 48.0


def rotate_inverse(q, v):
    """R(q)^T v: a world vector in the body frame."""
    conj = (q[0], -q[1], -q[2], -q[3])
    r = qmul(qmul(conj, (0.0, *v)), q)
    return r[1:]


def body_rate(t):
    """At rest until 2 s, then ramping up over 1 s into a smooth tumble (rad/s)."""
    s = min(max(t - 2.0, 0.0), 1.0)
    s = s * s * (3 - 2 * s)
    return (s * 0.9 * math.sin(0.8 * t), s * 0.7 * math.cos(0.55 * t + 0.4),
            s * 1.2 * math.sin(0.3 * t + 1.0))


def linear_acceleration(t):
    """World-frame acceleration (m/s^2) of the moving sensor."""
    if t < 2.0:
        return (0.0, 0.0, 0.0)
    return (0.3 * math.sin(1.7 * t), 0.2 * math.cos(1.1 * t), 0.1 * math.sin(2.3 * t))


def canon(q):
    return q if q[0] >= 0 else tuple(-c for c in q)


def main():
    rng = random.Random(20261216)
    q = qexp((0.1, -0.05, 0.4))  # the initial orientation
    field = (FIELD_UT * math.cos(DIP), 0.0, -FIELD_UT * math.sin(DIP))
    n = int(DURATION_S * RATE_HZ) + 1
    log = open(os.path.join(HERE, "imu_log.csv"), "w")
    truth = open(os.path.join(HERE, "imu_truth.csv"), "w")
    log.write("time,gx,gy,gz,ax,ay,az,mx,my,mz\n")
    truth.write("time,qw,qx,qy,qz\n")
    for k in range(n):
        t = k / RATE_HZ
        if k > 0:
            sub = 20  # the true motion between samples, in substeps of the smooth rate
            for j in range(sub):
                ts = (k - 1 + (j + 0.5) / sub) / RATE_HZ
                w = body_rate(ts)
                q = qmul(q, qexp(tuple(c / (RATE_HZ * sub) for c in w)))
        w = body_rate(t)
        a = linear_acceleration(t)
        drift_s = max(t - 2.0, 0.0)
        gyro = [w[i] + BIAS[i] + BIAS_DRIFT[i] * drift_s + rng.gauss(0, 0.003) for i in range(3)]
        acc = [c + rng.gauss(0, 0.03)
               for c in rotate_inverse(q, (a[0], a[1], a[2] + GRAVITY))]
        mag = [c + rng.gauss(0, 0.3) for c in rotate_inverse(q, field)]
        log.write(f"{t:.2f}," + ",".join(f"{x:.6f}" for x in gyro + acc + mag) + "\n")
        if k % (RATE_HZ // 20) == 0:
            truth.write(f"{t:.2f}," + ",".join(f"{x:.9f}" for x in canon(q)) + "\n")
    log.close()
    truth.close()


if __name__ == "__main__":
    main()
