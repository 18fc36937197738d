"""python3 -m srsplan.bench_split clearance|plan SCENARIO ... --parts P: `srsplan bench clearance` split by
scene, or `srsplan bench plan` split by run (seed), over a Dask cluster, giving the serial command's table.

clearance: part k measures a contiguous range of the seed's scenes (the scenes before it are drawn and
skipped, so each scene is the serial run's), and the parts are merged with the figures summed in scene
order: the table and the --json figures are those of `srsplan bench clearance` with the same arguments,
to the bit.

plan: part k plans a contiguous range of every cell's runs, with the seeds the serial benchmark gives
them (first seed + run index), and the parts' runs are merged in seed order: the table is that of
`srsplan bench plan` with the same arguments but for its timing columns (median_s, p90_s, mean_s,
simplify_s, ik_med_us, ik_p99_us and the comparison line's times).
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


def _plan_part(scenario, overrides, flags, first_run, run_count):
    from srsplan import _core as core  # on the worker

    return core.bench_plan_part(scenario, overrides, flags, first_run, run_count)


def bench_plan(client, scenario, parts, flags, overrides=()):
    """(first line, table) of `bench plan` run as `parts` ranges of runs on the Dask `client`; `flags` as
    _core.bench_plan_header takes them."""
    scenario = os.path.abspath(scenario)
    head = _core.bench_plan_header(scenario, list(overrides), flags)  # the options checked before any part
    futures = [client.submit(_plan_part, scenario, list(overrides), flags, first, n, pure=False)
               for first, n in part_ranges(head["max_runs"], parts)]
    return head["header"], _core.merge_bench_plan(client.gather(futures))


def _where(parser):
    where = parser.add_mutually_exclusive_group()
    where.add_argument("--workers", type=int, default=None, help="Worker processes of a local cluster (default: one per core)")
    where.add_argument("--scheduler", help="Address of a running dask-scheduler instead of a local cluster")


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
    _where(c)
    pl = sub.add_parser("plan", help="bench plan split by run (seed)")
    pl.add_argument("scenario")
    pl.add_argument("--runs", default="10", help="Seeded runs per cell")
    pl.add_argument("--rrtconnect-runs", default="", help="RRTConnect's runs (default: --runs)")
    pl.add_argument("--projections", default="", help="Comma-separated projections or all (default: the file's)")
    pl.add_argument("--planners", default="", help="Comma-separated planners or all (default: the file's)")
    pl.add_argument("--time-limit", default="", help="Time limit per run (s; default: the file's)")
    pl.add_argument("--optimal-times", default="", help="Optimal planner budgets, comma-separated (s)")
    pl.add_argument("--set", action="append", default=[], help="Override a scenario field, FIELD=VALUE; repeatable")
    pl.add_argument("--parts", type=int, default=None, help="Parts the runs are split into (default: 4 per worker)")
    _where(pl)
    args = p.parse_args(argv)
    if args.command == "clearance" and args.random_obstacles <= 0:
        print("srsplan.bench_split: error: --random-obstacles: expected a positive number of scenes", file=sys.stderr)
        return 1
    if args.parts is not None and args.parts < 1:
        print("srsplan.bench_split: error: --parts: expected a positive number", file=sys.stderr)
        return 1

    client, cluster, _ = _cluster.connect(args.scheduler, args.workers)
    try:
        workers = max(1, len(client.scheduler_info()["workers"]))
        parts = args.parts or 4 * workers
        if args.command == "plan":
            flags = {"runs": args.runs, "rrtconnect_runs": args.rrtconnect_runs, "projections": args.projections,
                     "planners": args.planners, "time_limit": args.time_limit, "optimal_times": args.optimal_times}
            header, table = bench_plan(client, args.scenario, parts, flags, args.set)
        else:
            solvers = [s for s in args.solvers.split(",") if s]
            result = bench_clearance(client, args.scenario, args.random_obstacles, parts, args.obstacles_per_scene,
                                     args.seed, solvers, args.set)
    except (ScenarioError, ValueError, RuntimeError) as e:
        print(f"srsplan.bench_split: error: {e}", file=sys.stderr)
        return 1
    finally:
        _cluster.close(client, cluster)
    if args.command == "plan":
        sys.stdout.write(header + table)
        return 0
    sys.stdout.write(_core.bench_clearance_table(result))
    if args.json:
        tmp = f"{args.json}.tmp-{os.getpid()}"
        with open(tmp, "w", encoding="utf-8") as f:
            f.write(json.dumps(result, indent=2) + "\n")
        os.replace(tmp, args.json)
    return 0


if __name__ == "__main__":
    sys.exit(main())
