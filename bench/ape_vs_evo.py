#!/usr/bin/env python3
"""rotkit ape against evo's APE pipeline on the same generated trajectories, side by side.

  /usr/bin/python3 bench/ape_vs_evo.py --evo EVO_SOURCE [--build build] [--poses 100000]
                                       [--repeat 3] [--large 1000000]

EVO_SOURCE is a checkout of evo's sources (github.com/MichaelGrupp/evo; nothing of it is in
this repository): the script imports evo from there with Debian's numpy and scipy. evo's
pipeline is what `evo_ape tum REF EST -a` runs: file_interface.read_tum_trajectory_file for both
files, sync.associate_trajectories (max_diff 0.01 s), PoseTrajectory3D.align (Umeyama, SE(3)),
metrics.APE on the translation part, get_all_statistics. evo's file_interface imports rosbags at
module level for its bag readers; those names are stubbed, the TUM reader does not use them.

Both run on two TUM files of --poses poses each (the estimate: 30 Hz times a few ms off the
reference's, its own world frame, 1 cm noise), alternately --repeat times; the medians are
reported as a ratio, and the statistics of the two are compared (they must agree to 1e-9
relative). --large N then times rotkit alone on N + N poses (the issue's 1M + 1M in under 3 s).
"""
import argparse
import json
import math
import os
import random
import shutil
import statistics
import subprocess
import sys
import tempfile
import time


def write_pair(d, n, seed):
    """REF at 30 Hz on a smooth 3D path; EST: its times +-3 ms, yawed 30 deg, shifted, noisy."""
    rng = random.Random(seed)
    ref, est = os.path.join(d, f"ref{n}.txt"), os.path.join(d, f"est{n}.txt")
    yaw = math.radians(30)
    cy, sy = math.cos(yaw / 2), math.sin(yaw / 2)  # EST's frame: q_yaw = (cy, 0, 0, sy)
    with open(ref, "w") as fr, open(est, "w") as fe:
        fr.write("# timestamp tx ty tz qx qy qz qw\n")
        for i in range(n):
            t = 1_700_000_000 + i / 30
            a = 0.01 * i
            x, y, z = 2 * math.cos(a), 2 * math.sin(a), 0.5 * math.sin(3 * a)
            h = 0.5 * (a + math.pi / 2)  # heading along the path, about z
            qw, qz = math.cos(h), math.sin(h)
            fr.write(f"{t:.6f} {x:.6f} {y:.6f} {z:.6f} 0 0 {qz:.9f} {qw:.9f}\n")
            # EST = yaw * REF + shift, with noise on the position.
            ex = math.cos(yaw) * x - math.sin(yaw) * y + 1 + rng.gauss(0, 0.01)
            ey = math.sin(yaw) * x + math.cos(yaw) * y - 2 + rng.gauss(0, 0.01)
            ez = z + 0.3 + rng.gauss(0, 0.01)
            ew, eqz = cy * qw - sy * qz, cy * qz + sy * qw
            te = t + rng.uniform(-0.003, 0.003)
            fe.write(f"{te:.6f} {ex:.6f} {ey:.6f} {ez:.6f} 0 0 {eqz:.9f} {ew:.9f}\n")
    return ref, est


def run_rotkit(rotkit, ref, est):
    start = time.perf_counter()
    r = subprocess.run([rotkit, "ape", "--align", "se3", "--summary", "-q", ref, est],
                       capture_output=True, text=True)
    elapsed = time.perf_counter() - start
    if r.returncode != 0:
        sys.exit(f"rotkit ape failed: {r.stderr}")
    names, values = [line.split() for line in r.stdout.strip().splitlines()]
    return elapsed, dict(zip(names, map(float, values)))


EVO_SCRIPT = r'''
import importlib.abc, importlib.machinery, json, sys, time, types


class AnyMeta(type):
    def __getattr__(cls, attr):
        return Any


class Any(metaclass=AnyMeta):
    """Stands for every name of rosbags: any attribute of it is itself."""


class RosbagsStub(importlib.abc.MetaPathFinder, importlib.abc.Loader):
    """Any `rosbags...` module: every attribute is Any (only the bag readers use them)."""

    def find_spec(self, name, path, target=None):
        if name == "rosbags" or name.startswith("rosbags."):
            return importlib.machinery.ModuleSpec(name, self, is_package=True)
        return None

    def create_module(self, spec):
        m = types.ModuleType(spec.name)
        m.__path__ = []
        m.__getattr__ = lambda attr: Any
        return m

    def exec_module(self, module):
        pass


sys.meta_path.insert(0, RosbagsStub())
sys.path.insert(0, sys.argv[1])
from evo.tools import file_interface
from evo.core import sync, metrics
start = time.perf_counter()
ref = file_interface.read_tum_trajectory_file(sys.argv[2])
est = file_interface.read_tum_trajectory_file(sys.argv[3])
ref, est = sync.associate_trajectories(ref, est, 0.01)
est.align(ref)
ape = metrics.APE(metrics.PoseRelation.translation_part)
ape.process_data((ref, est))
s = ape.get_all_statistics()
s["count"] = len(ape.error)
print(json.dumps({"seconds": time.perf_counter() - start, "stats": s}))
'''

def run_evo(python, evo, ref, est):
    """Wall time of the whole process (as `evo_ape` runs: interpreter and imports included), of
    the pipeline alone (load to statistics, timed inside), and evo's statistics."""
    start = time.perf_counter()
    r = subprocess.run([python, "-c", EVO_SCRIPT, evo, ref, est], capture_output=True,
                       text=True)
    elapsed = time.perf_counter() - start
    if r.returncode != 0:
        sys.exit(f"evo failed: {r.stderr[-2000:]}")
    out = json.loads(r.stdout)
    return elapsed, out["seconds"], out["stats"]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--evo", required=True, help="evo's source folder (holds evo/core)")
    ap.add_argument("--build", default="build")
    ap.add_argument("--poses", type=int, default=100_000)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--large", type=int, default=1_000_000, help="rotkit alone on N + N (0: skip)")
    args = ap.parse_args()
    rotkit = os.path.abspath(os.path.join(args.build, "src", "rotkit"))
    python = "/usr/bin/python3" if os.path.exists("/usr/bin/python3") else sys.executable
    tmp = tempfile.mkdtemp(prefix="rotkit-ape-bench-")
    try:
        ref, est = write_pair(tmp, args.poses, 7)
        t_rot, t_evo, t_pipe = [], [], []
        for _ in range(args.repeat):
            t, ours = run_rotkit(rotkit, ref, est)
            t_rot.append(t)
            t, pipe, theirs = run_evo(python, args.evo, ref, est)
            t_evo.append(t)
            t_pipe.append(pipe)
        worst = 0.0
        for k in ("rmse", "mean", "median", "std", "min", "max", "sse"):
            worst = max(worst, abs(ours[k] - theirs[k]) / abs(theirs[k]))
        if ours["count"] != theirs["count"] or worst > 1e-9:
            sys.exit(f"the statistics differ: rotkit {ours}, evo {theirs}")
        m_rot, m_evo, m_pipe = map(statistics.median, (t_rot, t_evo, t_pipe))
        print(f"ape --align se3 --summary, {args.poses} + {args.poses} poses, {ours['count']:.0f} "
              f"pairs, median of {args.repeat}: rotkit {m_rot:.3f} s; evo {m_evo:.3f} s, "
              f"{m_evo / m_rot:.1f}x (target >= 50x), of which its pipeline without the "
              f"interpreter's start and imports {m_pipe:.3f} s, {m_pipe / m_rot:.1f}x; statistics "
              f"agree to {worst:.1e} relative (rmse {ours['rmse']:.9f} m)")
        if args.large:
            ref, est = write_pair(tmp, args.large, 8)
            t = statistics.median(run_rotkit(rotkit, ref, est)[0] for _ in range(args.repeat))
            print(f"ape --align se3 --summary, {args.large} + {args.large} poses: rotkit "
                  f"{t:.2f} s (target < 3 s)")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
