#!/usr/bin/python3
"""Reference vectors for `rotkit fuse --method vqf`: the authors' own pure-numpy VQF (pyvqf.py of
github.com/dlaidig/vqf, MIT; Laidig and Seel 2023, Information Fusion 91, 187-204), run as the
peer on a generated IMU log. rotkit's VQF (src/core/vqf.cpp) is written independently of it.

    /usr/bin/python3 tests/reference/gen_vqf_reference.py [PYVQF_DIR]

PYVQF_DIR holds pyvqf.py (default /tmp/vqf/vqf, the vqf package's source). Writes
(deterministic: a fixed seed, floats written with repr):
  vqf/imu.csv           the generated log, 100 Hz: t (s), gyro x y z (rad/s, with a bias of
                        (0.5, -0.3, 0.2) deg/s), accel x y z (m/s^2), mag x y z (uT): rest
                        (0-3 s), motion with linear accelerations (3-13 s), rest (13-16 s),
                        motion (16-24 s) with a magnetic disturbance (18-21 s); one all-zero
                        accelerometer row and one all-zero magnetometer row. (tests/reference/
                        fuse/imu.csv does not fit: its steps are irregular and VQF's are fixed.)
  vqf_reference.json    pyvqf's PyVQF(0.01).updateBatch on it: quat6D and quat9D (w, x, y, z)
                        at every row, rounded to 13 decimals, the bias estimate (rad/s), and the
                        rest and magnetic disturbance flags; and "irregular": the same filter on
                        fuse/imu.csv (irregular steps), PyVQF(t_1 - t_0) with each sample's
                        strapdown step redone with its own dt (rotkit's rule for timestamps:
                        the coefficients and timers at the nominal step, the gyroscope
                        integrated over the sample's dt; row 0 at the nominal step).

Batch semantics (pyvqf's): row k's output is the state after the update with row k's sample,
row 0's included; the 6D earth frame is z up with the initial heading, the 9D one east-north-up.
"""
import json
import math
import os
import sys

import numpy as np

from refcommon import qmul

HERE = os.path.dirname(os.path.abspath(__file__))
RATE_HZ = 100
DT = 1.0 / RATE_HZ
DURATION_S = 24.0
BIAS_RAD_S = np.radians([0.5, -0.3, 0.2])
GRAVITY = 9.81
MAG_WORLD_UT = np.array([0.0, 22.0, -41.0])  # ENU: north on y, dipping down


def rotate_inverse(q, v):
    """q* v q: a world vector in body coordinates, q = q_world_body."""
    qc = np.array([q[0], -q[1], -q[2], -q[3]])
    return qmul(qmul(qc, np.array([0.0, *v])), q)[1:]


def moving(t):
    return 3.0 <= t < 13.0 or 16.0 <= t < 24.0


def true_rate(t):
    """A smooth body rate (rad/s) while moving, zero at rest."""
    if not moving(t):
        return np.zeros(3)
    return np.array([0.9 * math.sin(1.3 * t), 0.7 * math.sin(0.9 * t + 1.0),
                     0.6 * math.cos(0.7 * t)])


def generate(rng):
    n = int(DURATION_S * RATE_HZ)
    q = np.array([0.97, 0.12, -0.2, 0.05])
    q /= np.linalg.norm(q)
    rows = []
    for k in range(n):
        t = k * DT
        omega = true_rate(t)
        linear = np.zeros(3)
        if moving(t):
            linear = np.array([1.5 * math.sin(2.1 * t), 1.0 * math.cos(1.7 * t), 0.8 * math.sin(3.0 * t)])
        accel = rotate_inverse(q, np.array([0.0, 0.0, GRAVITY]) + linear)
        field = MAG_WORLD_UT.copy()
        if 18.0 <= t < 21.0:
            field += np.array([15.0, -10.0, 20.0])
        mag = rotate_inverse(q, field)
        gyro = omega + BIAS_RAD_S + rng.normal(0.0, 0.002, 3)
        accel = accel + rng.normal(0.0, 0.03, 3)
        mag = mag + rng.normal(0.0, 0.3, 3)
        if k == 700:
            accel = np.zeros(3)
        if k == 1900:
            mag = np.zeros(3)
        rows.append((t, gyro, accel, mag))
        angle = np.linalg.norm(omega) * DT
        if angle > 0.0:
            axis = omega / np.linalg.norm(omega)
            q = qmul(q, np.array([math.cos(angle / 2), *(math.sin(angle / 2) * axis)]))
            q /= np.linalg.norm(q)
    return rows


def strapdown_with_dt(vqf, gyr, dt):
    """pyvqf's updateGyr (rest detection at the nominal step), then its strapdown step redone
    from the previous q_gyr with the sample's own dt (the lines of pyvqf's updateGyr)."""
    q_before = vqf._state.gyrQuat.copy()
    vqf.updateGyr(gyr)
    vqf._state.gyrQuat = q_before
    gyr_no_bias = gyr - vqf._state.bias
    gyr_norm = math.sqrt(gyr_no_bias.dot(gyr_no_bias))
    angle = gyr_norm * dt
    if gyr_norm > np.finfo(float).eps:
        c = np.cos(angle / 2)
        s = np.sin(angle / 2) / gyr_norm
        step = np.array([c, s * gyr_no_bias[0], s * gyr_no_bias[1], s * gyr_no_bias[2]], float)
        vqf._state.gyrQuat = vqf.quatMultiply(q_before, step)
        vqf.normalize(vqf._state.gyrQuat)


def irregular_case(PyVQF):
    data = np.loadtxt(os.path.join(HERE, 'fuse', 'imu.csv'), delimiter=',', skiprows=1)
    t = data[:, 0]
    ts = t[1] - t[0]
    vqf = PyVQF(ts)
    q6, q9 = [], []
    for k in range(len(t)):
        strapdown_with_dt(vqf, data[k, 1:4].copy(), ts if k == 0 else t[k] - t[k - 1])
        vqf.updateAcc(data[k, 4:7].copy())
        vqf.updateMag(data[k, 7:10].copy())
        q6.append(vqf.getQuat6D())
        q9.append(vqf.getQuat9D())
    return {'log': 'fuse/imu.csv', 'sample_time_s': ts, 'quat6d': q6, 'quat9d': q9}


def main():
    pyvqf_dir = sys.argv[1] if len(sys.argv) > 1 else '/tmp/vqf/vqf'
    sys.path.insert(0, pyvqf_dir)
    from pyvqf import PyVQF  # noqa: E402  (the peer, from the given directory)

    rng = np.random.default_rng(20231016)
    rows = generate(rng)
    os.makedirs(os.path.join(HERE, 'vqf'), exist_ok=True)
    # Times as repr(k / 100): the decimal of the double k * 0.01 would carry rounding noise.
    with open(os.path.join(HERE, 'vqf', 'imu.csv'), 'w') as f:
        f.write('t,gx,gy,gz,ax,ay,az,mx,my,mz\n')
        for k, (_, gyro, accel, mag) in enumerate(rows):
            f.write(','.join([repr(k / RATE_HZ)] + [repr(float(v)) for v in (*gyro, *accel, *mag)]) + '\n')

    # Read back what was written, so the peer sees exactly rotkit's input.
    data = np.loadtxt(os.path.join(HERE, 'vqf', 'imu.csv'), delimiter=',', skiprows=1)
    gyr = np.ascontiguousarray(data[:, 1:4])
    acc = np.ascontiguousarray(data[:, 4:7])
    mag = np.ascontiguousarray(data[:, 7:10])
    out = PyVQF(DT).updateBatch(gyr, acc, mag)

    def quats(a):
        return [[round(float(v), 13) for v in row] for row in a]

    ref = {
        'peer': 'pyvqf.PyVQF(0.01).updateBatch(gyr, acc, mag), defaults',
        'log': 'vqf/imu.csv',
        'sample_time_s': DT,
        'quat6d': quats(out['quat6D']),
        'quat9d': quats(out['quat9D']),
        'bias_rad_s': [[float(v) for v in row] for row in out['bias']],
        'rest_detected': [int(v) for v in out['restDetected']],
        'mag_disturbance_detected': [int(v) for v in out['magDistDetected']],
    }
    irregular = irregular_case(PyVQF)
    irregular['quat6d'] = quats(irregular['quat6d'])
    irregular['quat9d'] = quats(irregular['quat9d'])
    ref['irregular'] = irregular
    with open(os.path.join(HERE, 'vqf_reference.json'), 'w') as f:
        json.dump(ref, f, separators=(',', ':'))
        f.write('\n')
    rest = sum(ref['rest_detected'])
    dist = sum(ref['mag_disturbance_detected'])
    print(f'{len(rows)} rows; rest detected in {rest}, magnetic disturbance in {dist}')


if __name__ == '__main__':
    main()
