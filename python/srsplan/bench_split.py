"""python3 -m srsplan.bench_split clearance SCENARIO --random-obstacles N --parts P: `srsplan bench
clearance` split by scene over a Dask cluster, giving the serial command's table and JSON.

Part k measures a contiguous range of the seed's scenes (the scenes before it are drawn and skipped, so
each scene is the serial run's), and the parts are merged with the figures summed in scene order: the
table and the --json figures are those of `srsplan bench clearance` with the same arguments, to the bit.
"""

import argparse
import json
import os
import sys

from . import _cluster, _core
from ._core import ScenarioError


def part_ranges(scenes, parts):
    """(first_scene, scenes) of each part: contiguous, sizes differing by at most one."""
    parts = max(1, min(parts, scenes))
    base, extra = divmod(scenes, parts)
    out, first = [], 0
    for k in range(parts):
        n = base + (1 if k < extra else 0)
        out.append((first, n))
        first += n
    return out


def _part(scenario, scenes, first, per_scene, seed, solvers, overrides):
    from srsplan import _core as core  # on the worker

    return core.bench_clearance_part(scenario, scenes, first, per_scene, seed, solvers, overrides)


def bench_clearance(client, scenario, scenes, parts, obstacles_per_scene=1, seed=1, solvers=(), overrides=()):
    """The merged --json object of `bench clearance` run as `parts` parts on the Dask `client`."""
    scenario = os.path.abspath(scenario)
    futures = [client.submit(_part, scenario, n, first, obstacles_per_scene, seed, list(solvers), list(overrides),
                             pure=False) for first, n in part_ranges(scenes, parts)]
    return _core.merge_bench_clearance(client.gather(futures))


def main(argv=None):
    p = argparse.ArgumentParser(prog="python3 -m srsplan.bench_split", description=__doc__.split("\n\n")[0])
    sub = p.add_subparsers(dest="command", required=True)
    c = sub.add_parser("clearance", help="bench clearance split by scene")
    c.add_argument("scenario")
    c.add_argument("--random-obstacles", type=int, default=100, help="Random scenes in all")
    c.add_argument("--obstacles-per-scene", type=int, default=1)
    c.add_argument("--seed", type=int, default=1)
    c.add_argument("--solvers", default="", help="Comma-separated solver labels (default: the file's)")
    c.add_argument("--set", action="append", default=[], help="Override a scenario field, FIELD=VALUE; repeatable")
    c.add_argument("--parts", type=int, default=None, help="Parts the scenes are split into (default: 4 per worker)")
    c.add_argument("--json", help="Also write the figures as JSON to this file")
    where = c.add_mutually_exclusive_group()
    where.add_argument("--workers", type=int, default=None, help="Worker processes of a local cluster (default: one per core)")
    where.add_argument("--scheduler", help="Address of a running dask-scheduler instead of a local cluster")
    args = p.parse_args(argv)
    if args.random_obstacles <= 0:
        print("srsplan.bench_split: error: --random-obstacles: expected a positive number of scenes", file=sys.stderr)
        return 1

    client, cluster, _ = _cluster.connect(args.scheduler, args.workers)
    try:
        workers = max(1, len(client.scheduler_info()["workers"]))
        parts = args.parts or 4 * workers
        solvers = [s for s in args.solvers.split(",") if s]
        result = bench_clearance(client, args.scenario, args.random_obstacles, parts, args.obstacles_per_scene, args.seed,
                                 solvers, args.set)
    except (ScenarioError, ValueError, RuntimeError) as e:
        print(f"srsplan.bench_split: error: {e}", file=sys.stderr)
        return 1
    finally:
        _cluster.close(client, cluster)
    sys.stdout.write(_core.bench_clearance_table(result))
    if args.json:
        tmp = f"{args.json}.tmp-{os.getpid()}"
        with open(tmp, "w", encoding="utf-8") as f:
            f.write(json.dumps(result, indent=2) + "\n")
        os.replace(tmp, args.json)
    return 0


if __name__ == "__main__":
    sys.exit(main())
