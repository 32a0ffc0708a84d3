#!/usr/bin/python3
"""Reference figures for `rotkit rpe --rpg` (src/core/subtrajectory_error.hpp): the relative
error over sub-trajectories of rpg_trajectory_evaluation (Zhang & Scaramuzza 2018; its
compute_trajectory_errors.compute_relative_error, trajectory_utils.get_distance_from_start and
compute_comparison_indices_length, results_writer.compute_statistics,
Trajectory.compute_boxplot_distances), written here in plain numpy from that definition,
independently of rotkit and without importing rpg's code, on a generated trajectory pair.

With --rpg SRC (a checkout of github.com/uzh-rpg/rpg_trajectory_evaluation), the numpy figures
are first checked against rpg's own functions run on the same poses (its associate, align_umeyama
through alignTrajectory, compute_relative_error and compute_statistics), to 1e-12 relative (rot
and rot_deg_per_m 1e-10: acos near 1 magnifies the matrices' rounding); nothing of rpg is
written.

Writes (deterministic: a fixed seed, floats written with repr):
  rpg/stamped_groundtruth.txt   REF, TUM layout (t tx ty tz qx qy qz qw), 100 Hz for 30 s: a
                                walk along curves and hills, one 0.6 s stretch at 4 m/s
  rpg/stamped_traj_estimate.txt EST at every 5th REF time (20 Hz), in another world frame
                                (rotated about all three axes and moved), its steps 3 % too long,
                                a slowly growing yaw and tilt drift and noise; REF's rows of the
                                fast stretch have no estimate, so the matched path jumps there
  rpg_reference.json            for each case (align, lengths, pairing): per length, per metric
                                (trans, trans_perc, yaw, rot, gravity, rot_deg_per_m) count rmse
                                mean median std min max; and "absolute": rpg's absolute error
                                (compute_absolute_error's e_trans in m and e_rot in degrees) after
                                sim3 on all frames and posyaw on the first frame
                                (alignPositionYawSingle), the same statistics; and
                                "association": REF and EST times (irregular, with bursts of EST
                                rows closer than 0.02 s, ties and crossing pairs) and associate.py's
                                matches of them (REF as its first list, as evaluate_ate.py), for
                                --assoc tum

The association is rpg's (TUM associate.py's closest first within 0.02 s): EST's times are REF's
exactly, so it pairs each EST row with the REF row of its time (as evo's and rotkit's do).

    /usr/bin/python3 tests/reference/gen_rpg_reference.py [--rpg SRC] [--verify-only]
"""
import json
import math
import os
import sys

import numpy as np

from refcommon import dcm, error_statistics, qmul, write_or_verify

HERE = os.path.dirname(os.path.abspath(__file__))
DIR = os.path.join(HERE, "rpg")
OUTPUT = os.path.join(HERE, "rpg_reference.json")
METRICS = ["trans", "trans_perc", "yaw", "rot", "gravity", "rot_deg_per_m"]
CASES = [
    {"align": "sim3", "lengths": "10%,20%,30%,40%,50%", "pairing": "own"},
    {"align": "sim3", "lengths": "10%,20%,30%,40%,50%", "pairing": "rpg"},
    {"align": "posyaw", "lengths": "10%,20%,30%,40%,50%", "pairing": "own"},
    {"align": "none", "lengths": "2,5,12.5", "pairing": "own"},
]


def qexp(v):
    angle = np.linalg.norm(v)
    if angle == 0.0:
        return np.array([1.0, 0.0, 0.0, 0.0])
    return np.concatenate(([math.cos(angle / 2)], math.sin(angle / 2) * v / angle))


def generate(rng):
    """REF's and EST's rows: (t, p, q [w x y z])."""
    ref, est = [], []
    p = np.zeros(3)
    q = np.array([1.0, 0.0, 0.0, 0.0])
    # EST's world frame: rotated and moved against REF's.
    world_q = qexp(np.array([0.3, -0.2, 1.1]))
    world_p = np.array([2.0, -1.0, 0.5])
    pe = world_p.copy()
    qe = world_q.copy()
    dt = 0.01
    for k in range(3000):
        t = 1403636580.0 + k * dt
        fast = 1500 <= k < 1560
        ref.append((t, p.copy(), q.copy()))
        if k % 5 == 0 and not fast:
            est.append((t, pe.copy(), qe.copy()))
        speed = 4.0 if fast else 1.0 + 0.4 * math.sin(k / 400.0)
        omega = np.array([0.05 * math.sin(k / 90.0), 0.08 * math.cos(k / 130.0),
                          0.4 * math.sin(k / 700.0) + 0.1])
        step_q = qexp(omega * dt)
        step_p = np.array([speed * dt, 0.0, 0.02 * math.sin(k / 50.0) * dt])
        # EST's step: 3 % too long, a yaw and tilt drift, noise.
        drift = np.array([0.002 + 0.001 * math.sin(k / 800.0), -0.0015, 0.006]) * dt
        est_q = qmul(qmul(step_q, qexp(drift)), qexp(rng.normal(0.0, 0.0004, 3)))
        est_p = 1.03 * step_p + rng.normal(0.0, 0.0005, 3)
        p = p + dcm(q) @ step_p
        q = qmul(q, step_q)
        q /= np.linalg.norm(q)
        pe = pe + dcm(qe) @ est_p
        qe = qmul(qe, est_q)
        qe /= np.linalg.norm(qe)
    return ref, est


def tum_text(rows, title):
    lines = [f"# {title}, generated by tests/reference/gen_rpg_reference.py",
             "# timestamp tx ty tz qx qy qz qw"]
    for t, p, q in rows:
        if q[0] < 0:
            q = -q
        lines.append(" ".join([f"{t:.2f}"] + [repr(float(v)) for v in (*p, q[1], q[2], q[3], q[0])]))
    return "\n".join(lines) + "\n"


def read_tum(path):
    """Times, positions and quaternions [x y z w] as rpg reads them (np.loadtxt)."""
    data = np.loadtxt(path)
    return data[:, 0], data[:, 1:4], data[:, 4:8]


def rot_of_xyzw(q):
    x, y, z, w = q / np.linalg.norm(q)
    return dcm((w, x, y, z))


def transform(q_xyzw, p):
    t = np.eye(4)
    t[:3, :3] = rot_of_xyzw(q_xyzw)
    t[:3, 3] = p
    return t


def greedy(candidates):
    """TUM associate.py's choice among (|difference|, es, gt): closest first, each row once."""
    used_es, used_gt, matches = set(), set(), []
    for _, i, j in sorted(candidates):
        if i not in used_es and j not in used_gt:
            used_es.add(i)
            used_gt.add(j)
            matches.append((i, j))
    return sorted(matches)


def associate(t_es, t_gt, max_diff=0.02):
    """TUM associate.py's matches (es, gt) within max_diff: the candidates found by a merge of
    the sorted times instead of its scan of every pair."""
    candidates = []
    j0 = 0
    for i, a in enumerate(t_es):
        while j0 < len(t_gt) and t_gt[j0] <= a - max_diff:
            j0 += 1
        j = j0
        while j < len(t_gt) and t_gt[j] < a + max_diff:
            if abs(a - t_gt[j]) < max_diff:
                candidates.append((abs(a - t_gt[j]), i, j))
            j += 1
    return greedy(candidates)


def best_yaw(c):
    """The yaw maximizing trace(Rz(yaw) C)."""
    return math.pi / 2 - math.atan2(c[0, 0] + c[1, 1], c[0, 1] - c[1, 0])


def rot_z(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def umeyama(model, data, with_scale=True, yaw_only=False):
    """s, R, t with model ~ s R data + t (Umeyama 1991)."""
    mu_m, mu_d = model.mean(0), data.mean(0)
    mz, dz = model - mu_m, data - mu_d
    n = model.shape[0]
    c = mz.T @ dz / n
    sigma2 = (dz * dz).sum() / n
    u, d, vt = np.linalg.svd(c)
    s_mat = np.eye(3)
    if np.linalg.det(u) * np.linalg.det(vt.T) < 0:
        s_mat[2, 2] = -1
    if yaw_only:
        r = rot_z(best_yaw(dz.T @ mz))
    else:
        r = u @ s_mat @ vt
    s = np.trace(np.diag(d) @ s_mat) / sigma2 if with_scale else 1.0
    return s, r, mu_m - s * r @ mu_d


def path_from_start(p):
    steps = np.sqrt(np.sum(np.diff(p, axis=0) ** 2, 1))
    return np.concatenate(([0.0], np.cumsum(steps)))


def ends(dist, length, max_diff):
    """For each start, the end nearest dist + length strictly within max_diff (first on a tie),
    or -1 (rpg's scan of every later pose)."""
    out = []
    for i, d in enumerate(dist):
        best, err = -1, max_diff
        for j in range(i, len(dist)):
            e = abs(dist[j] - (d + length))
            if e < err:
                best, err = j, e
        out.append(best)
    return out


def ypr_of(r):
    """Intrinsic ZYX angles (yaw, pitch, roll) of a rotation matrix (transformations.py's rzyx
    away from gimbal lock)."""
    cy = math.hypot(r[0, 0], r[1, 0])
    return math.atan2(r[1, 0], r[0, 0]), math.atan2(-r[2, 0], cy), math.atan2(r[2, 1], r[2, 2])


def relative_errors(p_es, q_es, p_gt, q_gt, length, scale, pairing):
    dist = path_from_start(p_gt)
    found = ends(dist, length, 0.2 * length)
    starts = [i for i, c in enumerate(found) if c != -1]
    lasts = [c for c in found if c != -1]
    if len(lasts) < 2:
        return None
    if pairing == "rpg":
        starts = list(range(len(lasts)))
    rows = {m: [] for m in METRICS}
    for i, j in zip(starts, lasts):
        tc1, tc2 = transform(q_es[i], p_es[i]), transform(q_es[j], p_es[j])
        d_es = np.linalg.inv(tc1) @ tc2
        d_es[:3, 3] *= scale
        d_gt = np.linalg.inv(transform(q_gt[i], p_gt[i])) @ transform(q_gt[j], p_gt[j])
        e = np.linalg.inv(d_gt) @ d_es
        rc2 = np.eye(4)
        rc2[:3, :3] = tc2[:3, :3]
        e_w = rc2 @ e @ np.linalg.inv(rc2)
        tn = float(np.linalg.norm(e_w[:3, 3]))
        yaw, pitch, roll = ypr_of(e_w[:3, :3])
        rot = math.degrees(math.acos(min(1.0, max(-1.0, (np.trace(e[:3, :3]) - 1) / 2))))
        rows["trans"].append(tn)
        rows["trans_perc"].append(tn / length * 100)
        rows["yaw"].append(abs(yaw) * 180.0 / math.pi)
        rows["gravity"].append(math.sqrt(pitch ** 2 + roll ** 2) * 180.0 / math.pi)
        rows["rot"].append(rot)
        rows["rot_deg_per_m"].append(rot / length)
    return rows


def lengths_of(spec, path_length):
    out = []
    for item in spec.split(","):
        if item.endswith("%"):
            number = float(item[:-1]) / 100.0 * path_length
            out.append(math.trunc(number * 100.0) / 100.0)  # rpg's truncate(x, 2)
        else:
            out.append(float(item))
    return out


ABSOLUTE = [{"align": "sim3", "n_to_align": -1}, {"align": "posyaw", "n_to_align": 1}]


def rotation_angle_deg(r):
    """The angle of a rotation matrix (rpg's norm of logmap_so3 away from pi)."""
    return math.degrees(math.acos(min(1.0, max(-1.0, (np.trace(r) - 1) / 2))))


def absolute_case(case, matched):
    """rpg's compute_absolute_error after its alignTrajectory(case)."""
    p_es, q_es, p_gt, q_gt = matched
    if case["n_to_align"] == 1:  # alignPositionYawSingle: the yaw between the first orientations
        c = rot_of_xyzw(q_es[0]) @ rot_of_xyzw(q_gt[0]).T
        r = rot_z(best_yaw(c))
        s, t = 1.0, p_gt[0] - r @ p_es[0]
    else:
        s, r, t = umeyama(p_gt, p_es)
    trans, rot = [], []
    for k in range(len(p_es)):
        trans.append(float(np.linalg.norm(p_gt[k] - (s * r @ p_es[k] + t))))
        rot.append(rotation_angle_deg(r @ rot_of_xyzw(q_es[k]) @ rot_of_xyzw(q_gt[k]).T))
    return {**case, "trans": error_statistics(trans), "rot": error_statistics(rot)}


def alignment(case, p_es, p_gt):
    if case["align"] == "sim3":
        return umeyama(p_gt, p_es)[0]
    return 1.0  # posyaw and none have no scale; the relative error ignores R and t


def compute_case(case, matched, t_gt_raw, p_gt_raw):
    p_es, q_es, p_gt, q_gt = matched
    path_length = float(path_from_start(p_gt_raw)[-1])
    scale = alignment(case, p_es, p_gt)
    out = []
    for length in lengths_of(case["lengths"], path_length):
        rows = relative_errors(p_es, q_es, p_gt, q_gt, length, scale, case["pairing"])
        if rows is None:
            continue
        out.append({"length_m": length, **{m: error_statistics(rows[m]) for m in METRICS}})
    return {**case, "path_m": path_length, "scale": scale, "per_length": out}


def association_case(rng):
    """Times in seconds from 0 (3 decimals) and associate.py's matches (REF first). REF starts
    at 0, so that the times rotkit measures from REF's first are the same doubles as these."""
    ref = sorted({0.0} | {round(k * 0.01 + rng.uniform(-0.002, 0.002), 3) for k in range(1, 300)})
    est = []
    t = 0.0
    while t < 3.0:
        t += rng.choice([0.003, 0.005, 0.007, 0.01, 0.013, 0.05])
        est.append(round(t, 3))
    est = sorted(set(est))
    candidates = [(abs(a - (b + 0.0)), i, j) for i, a in enumerate(ref) for j, b in enumerate(est)
                  if abs(a - (b + 0.0)) < 0.02]
    matches = greedy(candidates)
    crossing = sum(1 for (i0, j0), (i1, j1) in zip(matches, matches[1:]) if j1 < j0)
    assert crossing > 0, "the case holds crossing pairs"
    return {"ref": ref, "est": est, "max_dt": 0.02, "matches": matches, "crossing": crossing}


def load():
    t_gt, p_gt_raw, q_gt_raw = read_tum(os.path.join(DIR, "stamped_groundtruth.txt"))
    t_es, p_es_raw, q_es_raw = read_tum(os.path.join(DIR, "stamped_traj_estimate.txt"))
    matches = associate(t_es, t_gt)
    es_idx = [i for i, _ in matches]
    gt_idx = [j for _, j in matches]
    matched = (p_es_raw[es_idx], q_es_raw[es_idx], p_gt_raw[gt_idx], q_gt_raw[gt_idx])
    return t_gt, p_gt_raw, matched, matches, (t_es, t_gt)


def check_against_rpg(src, doc, p_gt_raw, matched, matches, times):
    """rpg's own functions on the same poses: its association, alignment and relative error."""
    sys.path.insert(0, os.path.join(src, "src", "rpg_trajectory_evaluation"))
    import io
    import contextlib
    import associate_timestamps
    import align_utils
    import compute_trajectory_errors
    import results_writer
    t_es, t_gt = times
    assert associate_timestamps.associate(list(t_es), list(t_gt), 0.0, 0.02) == matches, \
        "rpg's association"
    a = doc["association"]
    assert associate_timestamps.associate(a["ref"], a["est"], 0.0, a["max_dt"]) == \
        [tuple(m) for m in a["matches"]], "associate.py's matches of the association case"
    p_es, q_es, p_gt, q_gt = matched
    worst = 0.0
    for case in doc["cases"]:
        method = case["align"]
        s, _, _ = align_utils.alignTrajectory(p_es, p_gt, q_es, q_gt, method, -1)
        assert abs(s - case["scale"]) <= 1e-12 * abs(s), (method, s, case["scale"])
        dist = path_from_start(p_gt)
        for entry in case["per_length"]:
            length = entry["length_m"]
            with contextlib.redirect_stdout(io.StringIO()):
                got = compute_trajectory_errors.compute_relative_error(
                    p_es, q_es, p_gt, q_gt, np.eye(4), length, 0.2 * length, dist, s)
            names = dict(zip(["trans", "trans_perc", "yaw", "gravity", "rot", "rot_deg_per_m"],
                             got[1:]))
            if case["pairing"] != "rpg" and len(names["trans"]) != entry["trans"]["count"]:
                raise AssertionError("rpg's count differs")
            if case["pairing"] == "own":
                continue  # rpg's own pairing is the other case (they differ where poses have no end)
            for m in METRICS:
                stats = results_writer.compute_statistics(names[m])
                for key, value in entry[m].items():
                    ref = stats["num_samples" if key == "count" else key]
                    err = abs(ref - value) / max(abs(ref), 1e-300)
                    worst = max(worst, err)
                    # rot: acos of a trace near 3 turns the matrices' rounding (1e-16) into
                    # about 1e-14 rad, 1e-12 of the angle.
                    assert err <= (1e-10 if m.startswith("rot") else 1e-12), \
                        (case["align"], length, m, key, ref, value)
    print(f"rpg's compute_relative_error: every figure within {worst:.1e} (relative)")
    import transformations
    worst = 0.0
    for case in doc["absolute"]:
        s, r, t = align_utils.alignTrajectory(p_es, p_gt, q_es, q_gt, case["align"],
                                              case["n_to_align"])
        q_al = []
        for q in q_es:
            m = np.identity(4)
            m[:3, :3] = r @ transformations.quaternion_matrix(q)[:3, :3]
            q_al.append(transformations.quaternion_from_matrix(m))
        p_al = np.array([s * r @ p + t for p in p_es])
        with np.errstate(divide="ignore", invalid="ignore"):  # its scale error: 0 / 0 at start
            e_trans, _, e_rot, _, _ = compute_trajectory_errors.compute_absolute_error(
                p_al, np.array(q_al), p_gt, q_gt)
        for name, values in (("trans", e_trans), ("rot", e_rot)):
            stats = results_writer.compute_statistics(values)
            for key, value in case[name].items():
                ref = stats["num_samples" if key == "count" else key]
                err = abs(ref - value) / max(abs(ref), 1e-300)
                worst = max(worst, err)
                assert err <= 1e-10, (case, name, key, ref, value)
    print(f"rpg's compute_absolute_error: every figure within {worst:.1e} (relative)")


def main():
    rpg_src = sys.argv[sys.argv.index("--rpg") + 1] if "--rpg" in sys.argv else None
    ref, est = generate(np.random.default_rng(20261224))
    os.makedirs(DIR, exist_ok=True)
    for name, rows, title in (("stamped_groundtruth.txt", ref, "REF"),
                              ("stamped_traj_estimate.txt", est, "EST")):
        write_or_verify(os.path.join(DIR, name), "rpg/" + name, tum_text(rows, title))
    t_gt_raw, p_gt_raw, matched, matches, times = load()
    assert len(matches) == len(times[0]), "every EST row matched"
    doc = {"generator": "tests/reference/gen_rpg_reference.py",
           "cases": [compute_case(c, matched, t_gt_raw, p_gt_raw) for c in CASES],
           "absolute": [absolute_case(c, matched) for c in ABSOLUTE],
           "association": association_case(np.random.default_rng(7))}
    text = json.dumps(doc, indent=1) + "\n"
    if rpg_src:
        check_against_rpg(rpg_src, doc, p_gt_raw, matched, matches, times)
    write_or_verify(OUTPUT, "rpg_reference.json", text)
    for c in doc["cases"]:
        print(c["align"], c["pairing"], c["lengths"], f"path {c['path_m']:.2f} m",
              [(e["length_m"], e["trans"]["count"]) for e in c["per_length"]])


if __name__ == "__main__":
    main()
