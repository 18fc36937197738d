"""solve_batch throughput against the C++ `srsplan bench ik`, back to back on the same machine.

    PYTHONPATH=build/python /usr/bin/python3 python/bench/bench_solve_batch.py [--samples N] [--solvers srs,kdl]

The experiment of `bench ik`: N joint vectors uniform in the limits (seeded), their FK as targets, every
solve from zeros, tolerance 1e-5 on position and rotation. Python's figure is the wall time of one
solve_batch call divided by N (conversion of the arrays included); the C++ figure is bench ik's mean
per solve.
"""

import argparse
import json
import os
import pathlib
import subprocess
import sys
import tempfile
import time

import numpy as np

import srsplan

ROOT = pathlib.Path(__file__).resolve().parents[2]


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--samples", type=int, default=20000)
    p.add_argument("--solvers", default="srs,kdl")
    p.add_argument("--tol", type=float, default=1e-5)
    p.add_argument("--repeats", type=int, default=3, help="best of this many batches")
    p.add_argument("--srsplan", default=str(ROOT / "build" / "app" / "srsplan"))
    args = p.parse_args()

    model = srsplan.RobotModel.from_urdf(str(ROOT / "meshes" / "iiwa14" / "urdf" / "iiwa14.urdf"))
    rng = np.random.default_rng(42)
    qs = rng.uniform(model.lower, model.upper, size=(args.samples, model.num_joints))
    poses = model.forward_kinematics(qs)
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "bench_ik.json")
        subprocess.run([args.srsplan, "bench", "ik", "--samples", str(args.samples), "--solvers", args.solvers,
                        "--tol", str(args.tol), "--json", out, "--quiet"], check=True, stdout=subprocess.DEVNULL)
        cpp = {s["name"]: s for s in json.load(open(out))["solvers"]}
    tol = {"position_m": args.tol, "rotation_rad": args.tol}
    print(f"solve_batch vs bench ik: {args.samples} random reachable targets, tolerance {args.tol:g}, seeds zeros, "
          f"best of {args.repeats}; {os.cpu_count()} cores")
    for name in args.solvers.split(","):
        solver = srsplan.make_solver(model, name, tolerances=tol)
        per = {}
        for threads in (1, 2):
            best = float("inf")
            for _ in range(args.repeats):
                start = time.perf_counter()
                r = solver.solve_batch(poses, threads=threads)
                best = min(best, time.perf_counter() - start)
            per[threads] = 1e6 * best / args.samples
            rate = r.solved.mean()
        c = cpp[name]["mean_us"]
        print(f"  {name:8s} bench ik mean {c:8.2f} us/solve | solve_batch 1 thread {per[1]:8.2f} us/solve "
              f"({per[1] / c:.2f}x bench ik) | 2 threads {per[2]:8.2f} us/solve ({per[1] / per[2]:.2f}x 1 thread) | "
              f"solved {100 * rate:.1f} %")


if __name__ == "__main__":
    sys.exit(main())
