#!/usr/bin/python3
"""Checks the numbers in the expout files of the convert golden cases against scipy (Debian's
python3-scipy; run with /usr/bin/python3). Not run by ctest: run it by hand after changing a
case, before committing its expout. Prints one line per case and exits 1 on any mismatch."""
import json
import os
import sys

import numpy as np
from scipy.spatial.transform import Rotation as R

HERE = os.path.dirname(os.path.abspath(__file__))
failures = 0


def q_wxyz(r):
    x, y, z, w = r.as_quat()
    q = np.array([w, x, y, z])
    # rotkit's canonical sign: w >= 0 (if w == 0, the first non-zero of x, y, z positive)
    for c in q:
        if abs(c) > 1e-15:
            return q if c > 0 else -q
    return q


def from_wxyz(w, x, y, z):
    return R.from_quat([x, y, z, w])


def rows(case, sep=","):
    text = open(os.path.join(HERE, case, "expout")).read()
    out = []
    for line in text.splitlines():
        if sep == " ":
            line = line.lstrip(" ")  # the text format right-aligns its columns
        if not line.strip() or line.startswith("#") or not (line[0].isdigit() or line[0] in "-+."):
            continue
        out.append(line.split(sep) if sep != " " else line.split())
    return out


def stdin_rows(case, sep=",", skip_prefix="#"):
    out = []
    for line in open(os.path.join(HERE, case, "stdin"), encoding="utf-8-sig"):
        line = line.rstrip("\r\n")
        if not line.strip() or line.startswith(skip_prefix) or not (line[0].isdigit() or line[0] in "-+."):
            continue
        out.append(line.split(sep) if sep != " " else line.split())
    return out


def check(case, got, want, tol=1e-12):
    global failures
    got = np.asarray(got, dtype=float)
    want = np.asarray(want, dtype=float)
    ok = got.shape == want.shape and np.allclose(got, want, rtol=0, atol=tol)
    err = np.max(np.abs(got - want)) if got.shape == want.shape else float("inf")
    print(f"{'ok ' if ok else 'BAD'} {case}: max error {err:.3g}")
    if not ok:
        failures += 1
        print("  got ", got.tolist(), "\n  want", want.tolist())


def nums(fields):
    return [float(f) for f in fields]


def rotvec_of(r):
    v = r.as_rotvec()
    return v


def main():
    deg = True
    # --- values on the command line
    check("args_euler_zyx_deg", nums(rows("args_euler_zyx_deg")[0]),
          q_wxyz(R.from_euler("ZYX", [90, 0, 0], degrees=deg)))
    check("args_negative_values", nums(rows("args_negative_values")[0]),
          q_wxyz(R.from_euler("ZYX", [-90, -30, 10.5], degrees=deg)))
    check("args_literal", nums(rows("args_literal")[0]),
          from_wxyz(0.5, 0.5, 0.5, 0.5).as_matrix().reshape(-1))
    x, y, z, w = R.from_euler("xyz", [10, -20, 30], degrees=deg).as_quat()
    check("args_literal_euler", nums(rows("args_literal_euler")[0]),
          np.array([x, y, z, w]) * (1 if w >= 0 else -1))
    e = from_wxyz(0.9238795325112867, 0, 0.3826834323650898, 0).as_euler("ZYX", degrees=deg)
    check("args_precision", nums(rows("args_precision")[0]), np.round(e, 3), 1e-12)
    v = np.array([-1.2, 0.5, 2])
    th = np.linalg.norm(v)
    check("args_rotvec_axis_angle", nums(rows("args_rotvec_axis_angle")[0]),
          list(v / th) + [np.degrees(th)])
    r = from_wxyz(0.5, 0.5, 0.5, 0.5)
    check("args_mrp", nums(rows("args_mrp")[0]), r.as_mrp())
    # One and two axes (scipy's from_euler("z", 90)), written as three.
    check("euler_two_axes_args", nums(rows("euler_two_axes_args")[0]),
          np.round(R.from_euler("ZY", [90, 30], degrees=deg).as_matrix().reshape(-1), 6), 1e-12)
    got, want = [], []
    for i, o in zip(stdin_rows("euler_one_axis_yaw_column"), rows("euler_one_axis_yaw_column")):
        a = R.from_euler("z", float(i[1]), degrees=deg)
        b = R.from_euler("ZYX", nums(o[1:]), degrees=deg)
        got.append([(a.inv() * b).magnitude()])
        want.append([0])
        assert o[0] == i[0]
    check("euler_one_axis_yaw_column", got, want, 1e-15)
    check("one_column_header_with_spaces",
          [nums(o) for o in rows("one_column_header_with_spaces", " ")],
          [R.from_euler("z", float(i[0]), degrees=deg).as_euler("ZYX", degrees=deg)
           for i in stdin_rows("one_column_header_with_spaces")])
    check("euler_one_axis_header_names_other_axis",
          nums(rows("euler_one_axis_header_names_other_axis")[0])[1:],
          q_wxyz(R.from_euler("z", 90, degrees=deg)))

    # --- streams
    got, want = [], []
    for i, o in zip(stdin_rows("euroc_columns_range"), rows("euroc_columns_range")):
        q = nums(i[4:8])
        want.append(nums(i[:4]) + list(from_wxyz(*q).as_euler("ZYX", degrees=deg)) + nums(i[8:]))
        got.append(nums(o))
        assert o[:4] == i[:4] and o[7:] == i[8:]  # passed through byte for byte
    check("euroc_columns_range", got, want, 1e-9)
    got, want = [], []
    for i, o in zip(stdin_rows("euroc_columns_names"), rows("euroc_columns_names")):
        want.append(nums(i[:4]) + list(from_wxyz(*nums(i[4:8])).as_rotvec()))
        got.append(nums(o))
        assert o[:4] == i[:4]
    check("euroc_columns_names", got, want)
    got, want = [], []
    for i, o in zip(stdin_rows("tum_columns_quat", " "), rows("tum_columns_quat", " ")):
        want.append(nums(i[:4]) + list(R.from_quat(nums(i[4:8])).as_euler("ZYX", degrees=deg)))
        got.append(nums(o))
        assert o[:4] == i[:4]
    check("tum_columns_quat", got, want, 1e-9)
    got, want = [], []
    for i, o in zip(stdin_rows("tum_pose_xyzw_transform", " "), rows("tum_pose_xyzw_transform", " ")):
        m = R.from_quat(nums(i[4:8])).as_matrix()
        t = nums(i[1:4])
        want.append([float(i[0])] + [v for k in range(3) for v in list(m[k]) + [t[k]]])
        got.append(nums(o))
        assert o[0] == i[0]
    check("tum_pose_xyzw_transform", got, want)
    for case, sep, to in [("semicolon", ";", "rotvec"), ("tsv", "\t", "matrix")]:
        got, want = [], []
        for i, o in zip(stdin_rows(case, sep), rows(case, sep)):
            r = from_wxyz(*nums(i[1:5]))
            want.append(list(r.as_rotvec() if to == "rotvec" else r.as_matrix().reshape(-1)))
            got.append(nums(o[1:]))
            assert o[0] == i[0]
        check(case, got, want)
    doc = json.load(open(os.path.join(HERE, "json_objects", "stdin")))
    out = json.load(open(os.path.join(HERE, "json_objects", "expout")))
    got, want = [], []
    for i, o in zip(doc, out):
        assert o["t"] == i["t"] and o["id"] == i["id"]
        want.append(list(from_wxyz(i["qw"], i["qx"], i["qy"], i["qz"]).as_euler("ZYX", degrees=deg)))
        got.append([o["Z1"], o["Y2"], o["X3"]])
    check("json_objects", got, want, 1e-9)
    doc = json.load(open(os.path.join(HERE, "json_arrays", "stdin")))
    out = json.load(open(os.path.join(HERE, "json_arrays", "expout")))
    check("json_arrays", out, [from_wxyz(*q).as_rotvec() for q in doc])
    ins = [json.loads(l) for l in open(os.path.join(HERE, "jsonl", "stdin")) if l.strip()]
    outs = [json.loads(l) for l in open(os.path.join(HERE, "jsonl", "expout")) if l.strip()]
    check("jsonl", [[o["qx"], o["qy"], o["qz"], o["qw"]] for o in outs],
          [R.from_quat([i["qx"], i["qy"], i["qz"], i["qw"]]).as_quat() for i in ins])
    # --- output formats: all the same numbers
    ins = stdin_rows("format_csv")
    want = [list(from_wxyz(*nums(i[1:5])).as_rotvec()) for i in ins]
    for case, sep in [("format_csv", ","), ("format_tsv", "\t"), ("format_ssv", " ")]:
        check(case, [nums(o[1:]) for o in rows(case, sep)], want)
    check("format_text", [nums(o[1:]) for o in rows("format_text", " ")], want)
    for case in ["format_json", "format_jsonl"]:
        text = open(os.path.join(HERE, case, "expout")).read()
        objs = json.loads(text) if case == "format_json" else [json.loads(l) for l in text.splitlines()]
        check(case, [[o["rx"], o["ry"], o["rz"]] for o in objs], want)
        assert [o["t"] for o in objs] == [int(i[0]) for i in ins]
    # --- passive Euler: the frame transformation is the inverse of the active rotation
    check("euler_xyz_passive", nums(rows("euler_xyz_passive")[0]),
          R.from_euler("XYZ", [10, 20, 30], degrees=deg).inv().as_matrix().reshape(-1))
    check("euler_zxz_passive", nums(rows("euler_zxz_passive")[0]),
          R.from_euler("ZXZ", [30, 45, 60], degrees=deg).inv().as_matrix().reshape(-1))
    m = np.array([float(v) for v in open(os.path.join(HERE, "matrix_to_euler_xyz_passive", "cmd"))
                  .read().split()[-1].split(",")]).reshape(3, 3)
    check("matrix_to_euler_xyz_passive", nums(rows("matrix_to_euler_xyz_passive")[0]),
          R.from_matrix(m).inv().as_euler("XYZ", degrees=deg), 1e-9)
    # --- transforms and poses
    got, want = [], []
    for i, o in zip(stdin_rows("transform16"), rows("transform16")):
        t = np.array(nums(i)).reshape(4, 4)
        want.append(list(t[:3, 3]) + list(q_wxyz(R.from_matrix(t[:3, :3]))))
        got.append(nums(o))
    check("transform16", got, want)
    got, want = [], []
    for i, o in zip(stdin_rows("transform12"), rows("transform12")):
        t = np.array(nums(i)).reshape(3, 4)
        w, x, y, z = q_wxyz(R.from_matrix(t[:3, :3]))
        want.append(list(t[:3, 3]) + [x, y, z, w])
        got.append(nums(o))
    check("transform12", got, want)
    got, want = [], []
    for i, o in zip(stdin_rows("pose_xyzw", " "), rows("pose_xyzw", " ")):
        v = nums(i)
        t = np.eye(4)
        t[:3, :3] = R.from_quat(v[3:7]).as_matrix()
        t[:3, 3] = v[:3]
        want.append(t.reshape(-1))
        got.append(nums(o))
    check("pose_xyzw", got, want)
    got, want = [], []
    for i, o in zip(stdin_rows("header_rewrite"), rows("header_rewrite")):
        v = nums(i)
        want.append(v[:4] + list(from_wxyz(*v[4:8]).as_quat()))
        got.append(nums(o))
    check("header_rewrite", got, want)
    got, want = [], []
    for i, o in zip(stdin_rows("header_rewrite_matrix"), rows("header_rewrite_matrix")):
        v = nums(i)
        want.append(v[:4] + list(from_wxyz(*v[4:8]).as_matrix().T.reshape(-1)))
        got.append(nums(o))
    check("header_rewrite_matrix", got, want)
    # JPL: the conjugate quaternion, x y z w
    x, y, z, w = from_wxyz(0.5, 0.5, 0.5, 0.5).inv().as_quat()
    check("quat_jpl", nums(rows("quat_jpl")[0]), [x, y, z, w] if w >= 0 else [-x, -y, -z, -w])
    check("quat_jpl_in", nums(rows("quat_jpl_in")[0]),
          R.from_quat([0, 0, 0.7071067811865476, 0.7071067811865476]).inv().as_matrix().reshape(-1))
    # --- gimbal lock: scipy also sets the third angle to 0 (it warns)
    import warnings
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        # scipy 1.10's matrix-based extraction loses ~1e-6 degree at the lock itself (89.9999988
        # for 90), so the check is on the rotation: the angles written must give the input's
        # rotation (angle of the difference ~0), with the third angle 0 at the lock.
        for case in ["gimbal_lock", "gimbal_lock_quiet"]:
            got, want = [], []
            for i, o in zip(stdin_rows(case), rows(case)):
                a = R.from_euler("ZYX", nums(i), degrees=deg)
                b = R.from_euler("ZYX", nums(o), degrees=deg)
                got.append([(a.inv() * b).magnitude(), nums(o)[2] if abs(nums(o)[1]) == 90 else 0])
                want.append([0, 0])
            check(case, got, want, 1e-14)
        got, want = [], []
        for i, o in zip(stdin_rows("passthrough_bytes"), rows("passthrough_bytes")):
            want.append(from_wxyz(*nums(i[1:5])).as_euler("zyx"))
            got.append(nums(o[1:4]))
            assert o[0] == i[0] and o[4:] == i[5:]
        check("passthrough_bytes", got, want)
    # --- warnings: normalized / projected values
    check("nonunit_quaternion", [nums(o)[1:] for o in rows("nonunit_quaternion")],
          [q_wxyz(from_wxyz(*nums(i[1:]))) for i in stdin_rows("nonunit_quaternion")])
    mats = [np.array(nums(i)).reshape(3, 3) for i in stdin_rows("matrix_non_orthonormal")]
    check("matrix_non_orthonormal", [nums(o) for o in rows("matrix_non_orthonormal")],
          [q_wxyz(R.from_matrix(m)) for m in mats])
    first = np.array([1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1.0])
    t = np.eye(4)
    t[:3, :3] = R.from_euler("ZYX", [1, 0, 0], degrees=deg).as_matrix()
    check("head_closes_stdout", nums(rows("head_closes_stdout")[0]), t.reshape(-1))
    got = [nums(o) for o in rows("skip_invalid")]
    check("skip_invalid", got, [[1, 0, 0, 0], [3, np.pi, 0, 0], [6, 0, np.pi, 0]])
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
