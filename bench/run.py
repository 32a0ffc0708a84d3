#!/usr/bin/env python3
"""rotkit benchmark: rows/s of rotkit against a floor program and against pandas + scipy.

  python3 bench/run.py [--build build] [--rows 1000000] [--repeat 5] [--jobs convert,...]
                       [--stream-rows 10000000] [--no-python] [--baseline OLD_ROTKIT]

Generates its inputs (in a temporary folder), then for each job runs the contenders alternately
--repeat times and reports the median wall time as rows/s and MB/s, the ratio to the floor
(bench/floor.cpp: same reader, number parser and writer, no rotation logic; for the conversions
that compute trigonometry also its --math floor, which makes the same libm calls per row: --math
euler for quat->euler, --math sincos for euler->matrix; JSON object rows out for JSON object
rows in, keyed as rotkit's), the ratio to the Python script a user would write (pandas + scipy,
when importable) beside the floors' own ratios to it, the ratio to an older rotkit binary
(--baseline: the before/after of a change, measured in the same run) and the peak RSS. Prints a
Markdown table, then each performance target with its measured value. Use Debian's
/usr/bin/python3 for the pandas/scipy contender.

fuse: its own imu.csv (200 Hz gyroscope + accelerometer) against the ahrs package's Madgwick
(when `import ahrs` works, e.g. PYTHONPATH=/path/to/ahrs; the issue asks >= 100x over 200k
rows: --rows 200000 --jobs fuse,integrate) and as a share of integrate's rows/s (>= 70%).

Targets: rotkit --threads 1 at >= 90% of the math floor for quat->euler (CSV and JSON Lines) and
>= 85% of the plain floor for the pure-I/O conversions; >= 15x pandas+scipy wherever the floor
itself reaches 15x (the math floor for a conversion that has one: it makes the libm calls every
implementation must; elsewhere the two ratios are reported side by side); --threads 2 at >= 90%
of what two independent --threads 1 processes on the two halves achieve at the same moment; peak
RSS <= 16 MiB; start-up <= 1.5x the floor's bare start.
"""
import argparse
import math
import os
import random
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

PY_CONVERT = r'''
import sys, pandas as pd
from scipy.spatial.transform import Rotation as R
src, dst, kind = sys.argv[1:4]
if kind == "jsonl":
    df = pd.read_json(src, lines=True)
else:
    df = pd.read_csv(src)
cols = list(df.columns)
job = sys.argv[4]
if job == "quat2euler":
    q = df[cols[1:5]].to_numpy()
    e = R.from_quat(q[:, [1, 2, 3, 0]]).as_euler("ZYX")
    out = pd.DataFrame({cols[0]: df[cols[0]], "Z1": e[:, 0], "Y2": e[:, 1], "X3": e[:, 2]})
elif job == "matrix2quat":
    m = df[cols[1:10]].to_numpy().reshape(-1, 3, 3)
    q = R.from_matrix(m).as_quat()
    out = pd.DataFrame({cols[0]: df[cols[0]], "qw": q[:, 3], "qx": q[:, 0], "qy": q[:, 1], "qz": q[:, 2]})
elif job == "euler2matrix":
    e = df[cols[1:4]].to_numpy()
    m = R.from_euler("ZYX", e, degrees=True).as_matrix().reshape(-1, 9)
    out = pd.DataFrame(m, columns=[f"r{i}{j}" for i in (1, 2, 3) for j in (1, 2, 3)])
    out.insert(0, cols[0], df[cols[0]])
elif job == "quat2xyzw":
    q = df[cols[1:5]].to_numpy()
    out = pd.DataFrame({cols[0]: df[cols[0]], "qx": q[:, 1], "qy": q[:, 2], "qz": q[:, 3], "qw": q[:, 0]})
elif job == "compose_left":
    q = df[cols[1:5]].to_numpy()
    left = R.from_euler("ZYX", [10, 20, 30], degrees=True)
    r = (left * R.from_quat(q[:, [1, 2, 3, 0]])).as_quat()
    out = pd.DataFrame({cols[0]: df[cols[0]], "qw": r[:, 3], "qx": r[:, 0], "qy": r[:, 1], "qz": r[:, 2]})
elif job == "slerp":
    from scipy.spatial.transform import Slerp
    keys = pd.read_csv(sys.argv[5], header=None).to_numpy()
    times = pd.read_csv(src, header=None)[0].to_numpy()
    r = Slerp(keys[:, 0], R.from_quat(keys[:, [2, 3, 4, 1]]))(times).as_quat()
    out = pd.DataFrame({"t": times, "qw": r[:, 3], "qx": r[:, 0], "qy": r[:, 1], "qz": r[:, 2]})
elif job == "integrate_exp":
    # scipy has no integrator: the step rotations are vectorized, their product is a loop.
    t = df[cols[0]].to_numpy() * 1e-9
    w = df[cols[1:4]].to_numpy()
    steps = R.from_rotvec(w[:-1] * (t[1:] - t[:-1])[:, None]).as_quat()
    qw, qx, qy, qz = 1.0, 0.0, 0.0, 0.0
    rows = [(qw, qx, qy, qz)]
    for x, y, z, s in steps.tolist():
        qw, qx, qy, qz = (qw * s - qx * x - qy * y - qz * z, qw * x + qx * s + qy * z - qz * y,
                          qw * y - qx * z + qy * s + qz * x, qw * z + qx * y - qy * x + qz * s)
        rows.append((qw, qx, qy, qz))
    out = pd.DataFrame(rows, columns=["qw", "qx", "qy", "qz"])
    out.insert(0, cols[0], df[cols[0]])
elif job == "fuse_madgwick":
    # The ahrs package (0.4) as its users run it: the batch filter over the log (ahrs on
    # PYTHONPATH), from the same initial orientation as rotkit's --initial 1,0,0,0.
    from ahrs.filters import Madgwick
    gyr = df[cols[1:4]].to_numpy()
    acc = df[cols[4:7]].to_numpy()
    q = Madgwick(gyr=gyr, acc=acc, frequency=200.0, q0=[1.0, 0.0, 0.0, 0.0]).Q
    out = pd.DataFrame(q, columns=["qw", "qx", "qy", "qz"])
    out.insert(0, cols[0], df[cols[0]])
if kind == "jsonl":
    out.to_json(dst, orient="records", lines=True)
else:
    out.to_csv(dst, index=False)
'''


def write_inputs(d, rows, rng):
    t0 = 1_700_000_000_000_000_000
    paths = {}

    def rand_quat():
        q = [rng.gauss(0, 1) for _ in range(4)]
        n = math.sqrt(sum(c * c for c in q))
        q = [c / n for c in q]
        return q if q[0] >= 0 else [-c for c in q]

    def mat(q):
        w, x, y, z = q
        return [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
                2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
                2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]

    specs = {
        "quat.csv": ("t,qw,qx,qy,qz", lambda: rand_quat()),
        "matrix.csv": ("t," + ",".join(f"r{i}{j}" for i in (1, 2, 3) for j in (1, 2, 3)),
                       lambda: mat(rand_quat())),
        "euler.csv": ("t,yaw,pitch,roll", lambda: [rng.uniform(-180, 180), rng.uniform(-90, 90),
                                                   rng.uniform(-180, 180)]),
    }
    for name, (header, gen) in specs.items():
        p = os.path.join(d, name)
        with open(p, "w") as f:
            f.write(header + "\n")
            for k in range(rows):
                f.write(f"{t0 + k * 5_000_000}," + ",".join(repr(v) for v in gen()) + "\n")
        paths[name] = p
    p = os.path.join(d, "quat.jsonl")
    with open(paths["quat.csv"]) as src, open(p, "w") as f:
        next(src)
        for line in src:
            t, w, x, y, z = line.strip().split(",")
            f.write(f'{{"t":{t},"qw":{w},"qx":{x},"qy":{y},"qz":{z}}}\n')
    paths["quat.jsonl"] = p
    # A gyro log, 200 Hz, smooth rates.
    def rates(t):
        return f"{0.5 * math.sin(t)!r},{0.3 * math.cos(0.7 * t)!r},{0.2 + 0.1 * math.sin(1.3 * t)!r}"

    p = os.path.join(d, "gyro.csv")
    with open(p, "w") as f:
        f.write("t,wx,wy,wz\n")
        for k in range(rows):
            f.write(f"{t0 + k * 5_000_000},{rates(k / 200.0)}\n")
    paths["gyro.csv"] = p
    # An IMU log for fuse: the same rates and an accelerometer near gravity, 200 Hz.
    p = os.path.join(d, "imu.csv")
    with open(p, "w") as f:
        f.write("t,gx,gy,gz,ax,ay,az\n")
        for k in range(rows):
            t = k / 200.0
            f.write(f"{t0 + k * 5_000_000},{rates(t)},{0.5 * math.sin(0.9 * t)!r},"
                    f"{0.4 * math.cos(0.6 * t)!r},{9.7 + 0.1 * math.sin(1.1 * t)!r}\n")
    paths["imu.csv"] = p
    # Keyframes (every 10th row of the trajectory) and query times for slerp.
    p = os.path.join(d, "keys.csv")
    with open(paths["quat.csv"]) as src, open(p, "w") as f:
        next(src)
        for k, line in enumerate(src):
            if k % 10 == 0:
                t, w, x, y, z = line.strip().split(",")
                f.write(f"{int(t) / 1e9!r},{w},{x},{y},{z}\n")
    paths["keys.csv"] = p
    p = os.path.join(d, "times.txt")
    with open(p, "w") as f:
        span = (rows - 10) * 0.005
        for k in range(rows):
            f.write(f"{t0 / 1e9 + k * span / rows!r}\n")
    paths["times.txt"] = p
    return paths


TIME = "/usr/bin/time" if os.path.exists("/usr/bin/time") else None


def run_once(argv, stdin_path, stdout_path, measure_rss=True):
    """Runs argv once; returns (wall seconds, peak RSS in MiB).

    The RSS comes from /usr/bin/time when it is installed: the rusage that wait4 reports for a
    child of this Python process counts the forked copy of the interpreter before exec."""
    rss_file = stdout_path + ".rss"
    use_time = TIME and measure_rss
    cmd = [TIME, "-f", "%M", "-o", rss_file] + argv if use_time else argv
    with open(stdin_path, "rb") as fin, open(stdout_path, "wb") as fout:
        start = time.perf_counter()
        proc = subprocess.Popen(cmd, stdin=fin, stdout=fout, stderr=subprocess.PIPE)
        _, status, usage = os.wait4(proc.pid, 0)
        elapsed = time.perf_counter() - start
        err = proc.stderr.read().decode(errors="replace")
        proc.stderr.close()
    if status != 0:
        raise RuntimeError(f"{' '.join(argv)} failed ({status}): {err[:300]}")
    if use_time:
        with open(rss_file) as f:
            return elapsed, int(f.read().split()[-1]) / 1024.0
    return elapsed, usage.ru_maxrss / 1024.0  # MiB


def run_pair(argv, stdin_paths, stdout_path):
    """Runs argv twice at once, one process per input in stdin_paths; returns the wall seconds
    until both have finished: the rows/s that two cores give two independent processes."""
    fins = [open(p, "rb") for p in stdin_paths]
    fouts = [open(f"{stdout_path}.{k}", "wb") for k in range(len(stdin_paths))]
    try:
        start = time.perf_counter()
        procs = [subprocess.Popen(argv, stdin=fi, stdout=fo, stderr=subprocess.DEVNULL)
                 for fi, fo in zip(fins, fouts)]
        codes = [pr.wait() for pr in procs]
        elapsed = time.perf_counter() - start
    finally:
        for f in fins + fouts:
            f.close()
    if any(codes):
        raise RuntimeError(f"{' '.join(argv)} failed ({codes})")
    return elapsed


def split_halves(path):
    """Writes the header and the first half of the rows, and the header and the second half, to
    two files beside path; returns their paths."""
    with open(path) as f:
        header = f.readline()
        rows = f.readlines()
    half = len(rows) // 2
    out = []
    for k, part in enumerate((rows[:half], rows[half:])):
        q = f"{path}.half{k}"
        with open(q, "w") as f:
            f.write(header)
            f.writelines(part)
        out.append(q)
    return out


def print_targets(rows_out, speedup, pair_speedup, stream_rss, start_ratio):
    """Each target of the module docstring with its value in this run: ✓ met, ✗ not."""
    lines = []

    def check(what, value, ok):
        lines.append(f"- {'✓' if ok else '✗'} {what}: {value}")

    for r in rows_out:
        if r["target"]:
            kind, share = r["target"]
            got = r["math"] if kind == "math" else r["floor"]
            if got is not None:
                check(f"{r['label']} ≥ {share:.0%} of the {kind} floor", f"{got:.0%}", got >= share)
        if r["py"] is not None and r["floor_py"] is not None:
            # A conversion's floor is its math floor where it has one (module docstring).
            which, reach = ("math floor", r["math_py"]) if r["math_py"] else ("floor", r["floor_py"])
            if reach >= 15:
                check(f"{r['label']} ≥ 15× pandas+scipy (the {which} reaches {reach:.1f}×)",
                      f"{r['py']:.1f}×", r["py"] >= 15)
            else:
                lines.append(f"- {r['label']}: {r['py']:.1f}× pandas+scipy; the {which} itself "
                             f"{reach:.1f}× (under 15×: no target; the plain floor "
                             f"{r['floor_py']:.1f}×)")
        if r["base"] is not None:
            check(f"{r['label']} not slower than the baseline", f"{r['base']:.2f}×",
                  r["base"] >= 0.95)
    if rows_out:
        worst = max(rows_out, key=lambda r: r["rss"])
        check("peak RSS ≤ 16 MiB in every job", f"{worst['rss']:.1f} MiB ({worst['label']})",
              worst["rss"] <= 16)
    if speedup is not None and pair_speedup:
        share = speedup / pair_speedup
        check("--threads 2 ≥ 90% of two independent --threads 1 processes",
              f"{share:.0%} ({speedup:.2f}× vs {pair_speedup:.2f}×)", share >= 0.90)
    if stream_rss is not None:
        check("streaming peak RSS ≤ 16 MiB", f"{stream_rss:.1f} MiB", stream_rss <= 16)
    check("start-up ≤ 1.5× the floor's", f"{start_ratio:.2f}×", start_ratio <= 1.5)
    print("\nTargets (\"not slower than the baseline\" allows 5% for the machine's noise):\n")
    print("\n".join(lines))


def has_subcommand(rotkit, name):
    return subprocess.run([rotkit, "help", name], stdout=subprocess.DEVNULL,
                          stderr=subprocess.DEVNULL).returncode == 0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--build", default="build")
    ap.add_argument("--rows", type=int, default=1_000_000)
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--jobs", default="")
    ap.add_argument("--no-python", action="store_true")
    ap.add_argument("--baseline", default="",
                    help="an older rotkit binary, measured beside this one in every job")
    ap.add_argument("--stream-rows", type=int, default=10_000_000,
                    help="rows piped through rotkit for the constant-memory check (0: skip)")
    args = ap.parse_args()
    rotkit = os.path.abspath(os.path.join(args.build, "src", "rotkit"))
    floor = os.path.abspath(os.path.join(args.build, "bench", "rotkit_floor"))
    python = "/usr/bin/python3" if os.path.exists("/usr/bin/python3") else sys.executable
    have_py = not args.no_python and subprocess.run(
        [python, "-c", "import pandas, scipy"], capture_output=True).returncode == 0
    # The ahrs package (for fuse's contender), e.g. PYTHONPATH=/path/to/ahrs-0.4.
    have_ahrs = have_py and subprocess.run(
        [python, "-c", "import ahrs.filters"], capture_output=True).returncode == 0
    tmp = tempfile.mkdtemp(prefix="rotkit-bench-")
    try:
        rng = random.Random(5)
        print(f"generating {args.rows} rows in {tmp} ...", file=sys.stderr)
        p = write_inputs(tmp, args.rows, rng)
        py_script = os.path.join(tmp, "convert.py")
        with open(py_script, "w") as f:
            f.write(PY_CONVERT)
        out = os.path.join(tmp, "out")
        # job: (label, input, rotkit argv, floor IN OUT, python job or None, required subcommand)
        one = ["--threads", "1"]
        # (label, input, rotkit argv, floor IN OUT, python job or None, subcommand, target):
        # target ("math"|"plain", share of that floor's rows/s) or None.
        jobs = [
            ("convert quat→euler:ZYX (CSV)", "quat.csv", ["convert", "--to", "euler:ZYX"] + one, (4, 3), ("csv", "quat2euler"), "convert", ("math", 0.90)),
            ("convert quat→euler:ZYX (JSONL)", "quat.jsonl", ["convert", "--to", "euler:ZYX"] + one, (4, 3), ("jsonl", "quat2euler"), "convert", ("math", 0.90)),
            ("convert matrix→quat (CSV)", "matrix.csv", ["convert", "--from", "matrix"] + one, (9, 4), ("csv", "matrix2quat"), "convert", ("plain", 0.85)),
            ("convert euler:ZYX:deg→matrix (CSV)", "euler.csv", ["convert", "--from", "euler:ZYX:deg", "--to", "matrix"] + one, (3, 9), ("csv", "euler2matrix"), "convert", ("plain", 0.85)),
            ("convert quat→quat:xyzw (CSV)", "quat.csv", ["convert", "--to", "quat:xyzw"] + one, (4, 4), ("csv", "quat2xyzw"), "convert", ("plain", 0.85)),
            ("compose --left (CSV)", "quat.csv", ["compose", "--left", "euler:ZYX:deg=10,20,30"] + one, (4, 4), ("csv", "compose_left"), "compose", None),
            ("slerp --keyframes at times", "times.txt", ["slerp", "--keyframes", p["keys.csv"], "--at", "-"], (1, 5), ("csv", "slerp", p["keys.csv"]), "slerp", None),
            ("integrate --method rk4 (CSV)", "gyro.csv", ["integrate", "--time-unit", "ns", "--method", "rk4"], (3, 4), None, "integrate", None),
            ("integrate --method rk4 (CSV, 1 thread)", "gyro.csv", ["integrate", "--time-unit", "ns", "--method", "rk4"] + one, (3, 4), None, "integrate", None),
            ("integrate --method exp (CSV)", "gyro.csv", ["integrate", "--time-unit", "ns", "--method", "exp"], (3, 4), ("csv", "integrate_exp"), "integrate", None),
            ("fuse --method madgwick (CSV)", "imu.csv", ["fuse", "--time-unit", "ns", "--method", "madgwick", "--initial", "1,0,0,0"], (6, 4), ("csv", "fuse_madgwick") if have_ahrs else None, "fuse", None),
            ("fuse (CSV, the default method)", "imu.csv", ["fuse", "--time-unit", "ns", "--initial", "1,0,0,0"], (6, 4), None, "fuse", None),
            # Multi-core: the same conversion on every core; "vs floor" is here the speedup
            # over the single-threaded run of the first job.
            (f"convert quat→euler:ZYX (CSV, {os.cpu_count()} threads)", "quat.csv", ["convert", "--to", "euler:ZYX"], (4, 3), None, "convert", None),
        ]
        if args.jobs:
            keep = args.jobs.split(",")
            jobs = [j for j in jobs if any(k in j[0] for k in keep)]
        rows_out = []
        speedup = pair_speedup = None
        baseline = os.path.abspath(args.baseline) if args.baseline else None
        for label, inp, argv, (n_in, n_out), py, sub, target in jobs:
            if not has_subcommand(rotkit, sub):
                print(f"skip {label}: no subcommand {sub}", file=sys.stderr)
                continue
            path = p[inp]
            size_mb = os.path.getsize(path) / 1e6
            contenders = {"rotkit": [rotkit] + argv, "floor": [floor, str(n_in), str(n_out)]}
            if "euler:ZYX" in argv and argv[0] == "convert":
                contenders["floor_math"] = [floor, "--math", "euler", str(n_in), str(n_out)]
            if "euler:ZYX:deg" in argv and "matrix" in argv and argv[0] == "convert":
                contenders["floor_math"] = [floor, "--math", "sincos", str(n_in), str(n_out)]
            if baseline and has_subcommand(baseline, sub):
                contenders["baseline"] = [baseline] + argv
            if py and have_py:
                contenders["python"] = None
            multi = "threads)" in label
            if multi:
                contenders["rotkit1"] = [rotkit] + argv + ["--threads", "1"]
                # What the machine gives: two independent --threads 1 processes, one on each
                # half of the input, on the two cores (a VM's cores may share a physical one).
                contenders["pair"] = None
                halves = split_halves(path)
            times = {k: [] for k in contenders}
            rss = {k: 0.0 for k in contenders}
            try:
                for _ in range(args.repeat):
                    for name, cmd in contenders.items():
                        if name == "pair":
                            times[name].append(run_pair(contenders["rotkit1"], halves, out))
                        elif name == "python":
                            ext = py[0]
                            dst = out + "." + ext
                            start = time.perf_counter()
                            pr = subprocess.run([python, py_script, path, dst, ext, *py[1:]],
                                                capture_output=True)
                            if pr.returncode != 0:
                                raise RuntimeError(pr.stderr.decode()[:300])
                            times[name].append(time.perf_counter() - start)
                        else:
                            t, m = run_once(cmd, path, out)
                            times[name].append(t)
                            rss[name] = max(rss[name], m)
            except RuntimeError as e:
                print(f"skip {label}: {e}", file=sys.stderr)
                continue
            med = {k: statistics.median(v) for k, v in times.items()}
            if multi:
                speedup = med["rotkit1"] / med["rotkit"]
                pair_speedup = med["rotkit1"] / med["pair"]
            ratio = lambda k, den="rotkit": (med[k] / med[den]) if k in med and den in med else None
            rows_out.append(dict(label=label, rps=args.rows / med["rotkit"],
                                 mbs=size_mb / med["rotkit"], floor=ratio("floor"),
                                 math=ratio("floor_math"), py=ratio("python"),
                                 floor_py=ratio("python", "floor"),
                                 math_py=ratio("python", "floor_math"), base=ratio("baseline"),
                                 rss=rss["rotkit"], target=target))
            print(f"done {label}", file=sys.stderr)
        # Start-up: one conversion from command-line values vs the floor on empty input.
        empty = os.path.join(tmp, "empty")
        open(empty, "w").close()
        starts = {"rotkit": [], "floor": []}
        for _ in range(100):
            t, _ = run_once([rotkit, "convert", "--from", "euler:ZYX:deg", "90", "0", "0"], empty, out, False)
            starts["rotkit"].append(t)
            t, _ = run_once([floor, "4", "4"], empty, out, False)
            starts["floor"].append(t)
        s_rot = statistics.median(starts["rotkit"]) * 1e3
        s_floor = statistics.median(starts["floor"]) * 1e3
        # Constant memory: a long stream through a pipe, rotkit random | rotkit convert.
        stream_rss = None
        if args.stream_rows:
            pipe = f"{rotkit} random {args.stream_rows} --seed 1 | {rotkit} convert --to euler:ZYX"
            if TIME:
                pipe = (f"{rotkit} random {args.stream_rows} --seed 1 | {TIME} -f %M -o {out}.rss "
                        f"{rotkit} convert --to euler:ZYX")
            status = subprocess.run(["bash", "-o", "pipefail", "-c", pipe + " > /dev/null"]).returncode
            if status == 0 and TIME:
                with open(out + ".rss") as f:
                    stream_rss = int(f.read().split()[-1]) / 1024.0
        print(f"\nrotkit benchmark, {time.strftime('%Y-%m-%d')}, {os.cpu_count()} cores, "
              f"{args.rows} rows, median of {args.repeat} runs\n")
        pct = lambda x: f"{x:.0%}" if x is not None else "–"
        times_x = lambda x: f"{x:.1f}×" if x is not None else "–"
        print("| job | rows/s | MB/s | vs floor | vs math floor | vs pandas+scipy | floor vs "
              "pandas+scipy | math floor vs pandas+scipy | vs baseline | peak RSS |")
        print("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
        for r in rows_out:
            print(f"| {r['label']} | {r['rps'] / 1e6:.2f} M | {r['mbs']:.0f} | {pct(r['floor'])} | "
                  f"{pct(r['math'])} | {times_x(r['py'])} | {times_x(r['floor_py'])} | "
                  f"{times_x(r['math_py'])} | "
                  f"{times_x(r['base']) if r['base'] else '–'} | {r['rss']:.1f} MiB |")
        by_label = {r["label"]: r for r in rows_out}
        csv_job, jsonl_job = "convert quat→euler:ZYX (CSV)", "convert quat→euler:ZYX (JSONL)"
        if csv_job in by_label and jsonl_job in by_label:
            print(f"\nJSON Lines: {by_label[jsonl_job]['rps'] / by_label[csv_job]['rps']:.0%} of "
                  "the CSV rows/s for the same conversion.")
        fuse_job, integrate_job = "fuse --method madgwick (CSV)", "integrate --method exp (CSV)"
        if fuse_job in by_label and integrate_job in by_label:
            print(f"\nfuse --method madgwick: {by_label[fuse_job]['rps'] / by_label[integrate_job]['rps']:.0%} "
                  "of integrate --method exp's rows/s; "
                  + (f"{by_label[fuse_job]['py']:.0f}× the ahrs package's Madgwick (load, filter, write)."
                     if by_label[fuse_job]['py'] else "ahrs not importable: no comparison."))
        if speedup is not None:
            print(f"\n{os.cpu_count()} threads: {speedup:.2f}× the rows/s of --threads 1 (same job, "
                  f"alternated runs); two independent --threads 1 processes, one on each half of "
                  f"the input at once: {pair_speedup:.2f}×.")
        if stream_rss is not None:
            print(f"\n{args.stream_rows} rows through `rotkit random | rotkit convert`: peak RSS "
                  f"{stream_rss:.1f} MiB.")
        print(f"\nStart-up (one conversion from arguments): {s_rot:.2f} ms; floor on empty input: "
              f"{s_floor:.2f} ms; ratio {s_rot / s_floor:.2f}.")
        print_targets(rows_out, speedup, pair_speedup, stream_rss, s_rot / s_floor)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
