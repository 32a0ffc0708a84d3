#!/usr/bin/python3
"""Reference figures for `rotkit ape/rpe` computed by evo itself: --project-to-plane (evo's
--project_to_plane), --relation dist / dist_ratio (point_distance, point_distance_error_ratio),
--align scale (-s without -a), --t-start / --t-end (--t_start, --t_end), --downsample and
--motion-filter (--downsample, --motion_filter), --change-unit (--change_unit).

    /usr/bin/python3 tests/reference/gen_evo_reference.py --evo EVO_SOURCE
    /usr/bin/python3 tests/reference/gen_evo_reference.py --evo EVO_SOURCE --verify-only

EVO_SOURCE is a checkout of evo's sources (github.com/MichaelGrupp/evo, 1.36.5 here; nothing of
it is in this repository): evo.core is imported from there with Debian's numpy and scipy. For
each case the script runs what `evo_ape` / `evo_rpe` run on the two TUM files of trajectories/
(made by gen_ape_reference.py): with --downsample / --motion-filter both trajectories
downsample and motion_filter (degrees), then with --t-start / --t-end REF's
reduce_to_time_range (evo's order, common_ape_rpe.downsample_or_filter first), then
sync.associate_trajectories (max_diff 0.01 s), the alignment (PoseTrajectory3D.align, with
correct_scale for sim3 and correct_only_scale for scale, or align_origin), with
--project-to-plane PosePath3D.project on both trajectories, then metrics.APE or metrics.RPE
(delta, its unit, rel_delta_tol 0.1, all_pairs) and get_all_statistics. It writes
evo_reference.json in ape_reference.json's layout: per case rotkit's arguments, one row per pair
(REF's time text, of the pair's first pose for rpe, and the error) and the summary.
Deterministic: floats written with repr.
"""
import json
import os
import sys

import numpy as np

from refcommon import write_or_verify

HERE = os.path.dirname(os.path.abspath(__file__))
TRAJ = os.path.join(HERE, "trajectories")
OUTPUT = os.path.join(HERE, "evo_reference.json")

# rotkit's arguments (after ape/rpe, before the files) for each case; the streaming path of ape
# (--align none or origin) and the path that reads whole are both covered.
CASES = [
    ["ape", "--align", "se3", "--project-to-plane", "xy"],
    ["ape", "--align", "sim3", "--project-to-plane", "xz", "--relation", "angle", "--degrees"],
    ["ape", "--project-to-plane", "yz", "--relation", "full"],
    ["ape", "--align", "origin", "--project-to-plane", "xy", "--relation", "rot"],
    ["rpe", "--align", "se3", "--project-to-plane", "xy", "--delta", "0.5", "--delta-unit", "m"],
    ["rpe", "--align", "sim3", "--project-to-plane", "xz", "--relation", "angle", "--degrees",
     "--delta", "10", "--delta-unit", "deg"],
    ["rpe", "--project-to-plane", "yz", "--delta", "5", "--all-pairs", "--relation", "full"],
    ["rpe", "--align", "se3", "--project-to-plane", "xy", "--delta", "3", "--pairs-from-ref"],
    ["ape", "--align", "se3", "--relation", "dist"],
    ["rpe", "--align", "se3", "--relation", "dist"],
    ["rpe", "--align", "sim3", "--relation", "dist_ratio", "--delta", "0.5", "--delta-unit", "m"],
    ["rpe", "--relation", "dist_ratio", "--delta", "4", "--all-pairs"],
    ["rpe", "--align", "se3", "--project-to-plane", "xy", "--relation", "dist_ratio"],
    ["ape", "--align", "scale"],
    ["ape", "--align", "se3", "--t-start", "1305031101.5", "--t-end", "1305031105.25"],
    ["ape", "--t-start", "1305031102", "--relation", "angle"],
    ["rpe", "--align", "sim3", "--t-end", "1305031104", "--delta", "0.5", "--delta-unit", "m"],
    ["rpe", "--align", "scale", "--relation", "dist_ratio", "--delta", "0.5", "--delta-unit", "m"],
    ["ape", "--align", "se3", "--downsample", "150"],
    ["ape", "--downsample", "97", "--t-start", "1305031101.5", "--relation", "angle"],
    ["ape", "--align", "sim3", "--motion-filter", "0.05,3"],
    ["rpe", "--align", "se3", "--motion-filter", "0.02,2", "--delta", "2"],
    ["rpe", "--downsample", "120", "--motion-filter", "0.01,1", "--delta", "0.5",
     "--delta-unit", "m"],
    # --change-unit (evo's --change_unit: metric.change_unit after process_data).
    ["ape", "--align", "se3", "--change-unit", "cm"],
    ["ape", "--relation", "dist", "--change-unit", "mm"],
    ["ape", "--relation", "angle", "--change-unit", "deg"],
    ["ape", "--relation", "angle", "--degrees", "--change-unit", "rad"],
    ["rpe", "--align", "sim3", "--delta", "0.5", "--delta-unit", "m", "--change-unit", "km"],
    ["rpe", "--relation", "angle", "--degrees", "--delta", "3", "--change-unit", "rad"],
]


def option(args, name, default=None):
    return args[args.index(name) + 1] if name in args else default


def read_tum(name):
    """The rows of a TUM file: time texts and the numbers."""
    texts, rows = [], []
    with open(os.path.join(TRAJ, name)) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            fields = line.split()
            texts.append(fields[0])
            rows.append([float(v) for v in fields])
    return texts, np.asarray(rows)


def run_case(args, evo):
    sync, metrics, trajectory = evo
    ref_texts, ref_rows = read_tum("ref.txt")
    _, est_rows = read_tum("est.txt")

    def traj(d):
        return trajectory.PoseTrajectory3D(positions_xyz=d[:, 1:4],
                                           orientations_quat_wxyz=d[:, [7, 4, 5, 6]],
                                           timestamps=d[:, 0])

    text_of = {float(t): t for t in ref_texts}
    ref, est = traj(ref_rows), traj(est_rows)
    if "--downsample" in args:  # evo: before the time range and the association
        ref.downsample(int(option(args, "--downsample")))
        est.downsample(int(option(args, "--downsample")))
    if "--motion-filter" in args:
        distance, angle = (float(v) for v in option(args, "--motion-filter").split(","))
        ref.motion_filter(distance, angle, True)
        est.motion_filter(distance, angle, True)
    t_start, t_end = option(args, "--t-start"), option(args, "--t-end")
    if t_start or t_end:  # evo: REF cut to the range before the association
        ref.reduce_to_time_range(float(t_start) if t_start else None,
                                 float(t_end) if t_end else None)
    ref, est = sync.associate_trajectories(ref, est, max_diff=0.01)
    align = option(args, "--align", "none")
    if align in ("se3", "sim3", "scale"):
        est.align(ref, correct_scale=align == "sim3", correct_only_scale=align == "scale")
    elif align == "origin":
        est.align_origin(ref)
    if "--project-to-plane" in args:
        plane = trajectory.Plane(option(args, "--project-to-plane"))
        ref.project(plane)
        est.project(plane)
    relation = option(args, "--relation", "trans")
    degrees = "--degrees" in args
    R = metrics.PoseRelation
    pose_relation = {"trans": R.translation_part, "rot": R.rotation_part,
                     "full": R.full_transformation, "dist": R.point_distance,
                     "dist_ratio": R.point_distance_error_ratio,
                     "angle": R.rotation_angle_deg if degrees else R.rotation_angle_rad}[relation]
    if args[0] == "ape":
        metric = metrics.APE(pose_relation)
        metric.process_data((ref, est))
        first = list(range(len(metric.error)))
    else:
        unit = {"frames": metrics.Unit.frames, "m": metrics.Unit.meters,
                "deg": metrics.Unit.degrees, "rad": metrics.Unit.radians}[
                    option(args, "--delta-unit", "frames")]
        delta = float(option(args, "--delta", "1"))
        all_pairs = "--all-pairs" in args
        from_ref = "--pairs-from-ref" in args
        metric = metrics.RPE(pose_relation, delta, unit, 0.1, all_pairs, from_ref)
        metric.process_data((ref, est))
        pairs = metrics.id_pairs_from_delta(
            (ref if from_ref else est).poses_se3, delta, unit, 0.1, all_pairs=all_pairs)
        if relation == "dist_ratio":  # evo leaves out the pairs REF does not move between
            pairs = [(i, j) for i, j in pairs
                     if np.linalg.norm(ref.positions_xyz[i] - ref.positions_xyz[j]) != 0]
        first = [i for i, _ in pairs]
    change = option(args, "--change-unit")
    if change:
        metric.change_unit(metrics.Unit(change))
    assert len(first) == len(metric.error)
    rows = [[text_of[float(ref.timestamps[i])], float(e)] for i, e in zip(first, metric.error)]
    stats = metric.get_all_statistics()
    summary = {"count": len(rows)}
    summary.update({k: float(stats[k]) for k in
                    ("rmse", "mean", "median", "std", "min", "max", "sse")})
    return {"args": args + ["ref.txt", "est.txt"], "rows": rows, "summary": summary}


def main():
    if "--evo" not in sys.argv:
        sys.exit("usage: gen_evo_reference.py --evo EVO_SOURCE [--verify-only]")
    sys.path.insert(0, sys.argv[sys.argv.index("--evo") + 1])
    import evo
    from evo.core import metrics, sync, trajectory
    cases = [run_case(args, (sync, metrics, trajectory)) for args in CASES]
    doc = {"generator": "tests/reference/gen_evo_reference.py",
           "evo": getattr(evo, "__version__", "unknown"),
           "numpy": np.__version__, "inputs": ["trajectories/ref.txt", "trajectories/est.txt"],
           "cases": cases}
    if write_or_verify(OUTPUT, "evo_reference.json", json.dumps(doc, indent=1) + "\n"):
        print(f"wrote {len(cases)} cases to {OUTPUT}")


if __name__ == "__main__":
    main()
