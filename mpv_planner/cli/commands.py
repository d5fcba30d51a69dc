"""The ``mpv`` command: demo, check, recover, bench.

Every subcommand prints a clear one-line error and exits with status 2 on bad input
(any :class:`~mpv_planner.model.errors.MpvError`).
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence
from pathlib import Path

from mpv_planner import kernels
from mpv_planner.blas import limit_blas_threads
from mpv_planner.model.errors import MpvError
from mpv_planner.model.resources import SCENARIO_NAMES


def _scenarios(arg: str) -> list[str]:
    return list(SCENARIO_NAMES) if arg == "all" else [arg]


def cmd_check(args: argparse.Namespace) -> int:
    """Per scenario: robot, DOF, obstacles, start/goal validity, straight-motion validity."""
    from mpv_planner.collision.checker import CheckerSettings, CollisionChecker
    from mpv_planner.model.scenario import load_scenario

    print(f"{'scenario':<22}{'robot':<13}{'DOF':>4}{'obst':>6}  {'start':<7}{'goal':<7}{'straight s->g':<14}changes")
    for name in _scenarios(args.scenario):
        sc = load_scenario(name)
        st = sc.setup()
        chk = CollisionChecker(st.robot, st.world, st.cspace, CheckerSettings(resolution=sc.settings.resolution))
        ok = lambda b: "valid" if b else "INVALID"  # noqa: E731
        print(
            f"{sc.name:<22}{st.robot.name:<13}{st.cspace.dim:>4}{len(st.world):>6}  "
            f"{ok(chk.is_valid(st.start)):<7}{ok(chk.is_valid(st.goal)):<7}"
            f"{ok(chk.motion_valid(st.start, st.goal)):<14}{len(sc.changes)}"
        )
    return 0


def _table(rows: list[list[str]], header: list[str]) -> str:
    widths = [max(len(h), *(len(r[i]) for r in rows)) for i, h in enumerate(header)]
    line = lambda cells: "  ".join(c.rjust(w) if i else c.ljust(w) for i, (c, w) in enumerate(zip(cells, widths)))  # noqa: E731
    return "\n".join([line(header), line(["-" * w for w in widths]), *map(line, rows)])


def cmd_demo(args: argparse.Namespace) -> int:
    """Rank, apply the scenario's changes, recover; print a table; write PNGs."""
    if args.ros:
        from mpv_planner.ros.demo import run_ros_demo

        return run_ros_demo(_scenarios(args.scenario), seed=args.seed)
    from mpv_planner.cli.demo import run_scenario
    from mpv_planner.cli.plotting import plot_run
    from mpv_planner.planning.metrics import hausdorff

    out = Path(args.out)
    rows = []
    for name in _scenarios(args.scenario):
        print(f"[{name}] ranking ...", flush=True)
        run = run_scenario(name, seed=args.seed)
        r, rk = run.result, run.rank
        cs = run.planner.cspace
        hd = (
            hausdorff(
                cs.constrain(run.initial_path), r.path, distance=cs.distance, resolution=run.planner.checker.resolution
            )
            if len(r.path)
            else float("nan")
        )
        png = plot_run(run, out / f"{name}.png")
        print(
            f"[{name}] {rk.roadmap_nodes} roadmap nodes, {rk.ranked_paths} ranked paths in {rk.time_s:.2f} s; "
            f"change: {len(run.scenario.changes)} edits, "
            f"top path {'still valid' if run.initial_valid_after_change else 'invalidated'}; "
            f"recovery {r.method} ({r.reason}); picture {png}",
            flush=True,
        )
        rows.append(
            [
                name,
                f"{cs.dim}->{cs.reduced_dim}",
                str(rk.ranked_paths),
                str(rk.initial_nodes),
                f"{rk.initial_cost:.3f}",
                str(r.nodes),
                f"{r.cost:.3f}" if r.success else "-",
                r.method,
                f"{r.path_rank}" if r.path_rank >= 0 else "-",
                f"{rk.time_s:.2f}",
                f"{1e3 * r.time_s:.1f}",
                f"{hd:.3f}",
                f"{r.deviation:.3f}" if r.success else "-",
                f"{r.valid_paths}/{r.ranked_paths}",
            ]
        )
    print()
    print(
        _table(
            rows,
            [
                "scenario",
                "DOF",
                "ranked",
                "init nodes",
                "init cost",
                "new nodes",
                "new cost",
                "method",
                "rank",
                "rank [s]",
                "recover [ms]",
                "Hausdorff",
                "deviation",
                "valid",
            ],
        )
    )
    return 0


def cmd_recover(args: argparse.Namespace) -> int:
    """Rank and recover one scenario; print the DESIGN §6 JSON (or a summary)."""
    from mpv_planner.cli.demo import recovery_json, run_scenario

    run = run_scenario(args.scenario, seed=args.seed)
    data = recovery_json(run)
    if args.json:
        print(json.dumps(data))
    else:
        print(
            f"{data['scenario']}: method {data['method']} ({data['reason']}), {data['nodes']} nodes, "
            f"cost {data['cost']}, {1e3 * data['time_s']:.1f} ms"
        )
    return 0 if data["method"] != "failed" else 1


def cmd_bench(args: argparse.Namespace) -> int:
    """Benchmarks: checker speed (--collision), recovery ratios (--speed), Tables I-III."""
    from mpv_planner.bench import collision_speed as bench

    return bench.main(args)


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of ``mpv``."""
    p = argparse.ArgumentParser(prog="mpv", description="Fault-tolerant motion planning by Minimal Path Violation")
    sub = p.add_subparsers(dest="command", required=True)
    names = ", ".join(SCENARIO_NAMES)

    d = sub.add_parser("demo", help="rank, apply the scenario's changes, recover, print and plot")
    d.add_argument("scenario", nargs="?", default="cluttered", help=f"scenario ({names}) or 'all' (default cluttered)")
    d.add_argument("--out", default="mpv_out", help="directory for the PNGs (default mpv_out)")
    d.add_argument("--seed", type=int, default=None, help="override the scenario's seed")
    d.add_argument("--ros", action="store_true", help="drive the ROS 2 node over real topics and services")
    d.set_defaults(func=cmd_demo)

    c = sub.add_parser("check", help="load scenarios and check start, goal and the straight motion")
    c.add_argument("scenario", nargs="?", default="all", help=f"scenario ({names}) or 'all'")
    c.set_defaults(func=cmd_check)

    r = sub.add_parser("recover", help="rank and recover one scenario")
    r.add_argument("--scenario", required=True, help=f"scenario name ({names}) or YAML file")
    r.add_argument("--json", action="store_true", help="print the JSON object of DESIGN §6")
    r.add_argument("--seed", type=int, default=None, help="override the scenario's seed")
    r.set_defaults(func=cmd_recover)

    b = sub.add_parser("bench", help="benchmarks (checker speed, recovery speed, Tables I-III)")
    b.add_argument("--collision", action="store_true", help="states/s of fk and are_valid per robot")
    b.add_argument("--speed", action="store_true", help="recovery vs re-planning and vs validation")
    b.add_argument("--scenario", default="all", help=f"scenario ({names}) or 'all'")
    b.add_argument("--runs", type=int, default=15, help="runs per planner (seeds 1..N)")
    b.add_argument("--planners", default="mpv,LazyPRMstar,AORRTC,InformedRRTstar", help="comma-separated planners")
    b.add_argument("--jobs", type=int, default=1, help="parallel processes")
    b.add_argument("--time-limit", type=float, default=10.0, help="time limit per baseline plan [s]")
    b.add_argument("--out", default="mpv_out/bench", help="output directory")
    b.add_argument("--samples", type=int, default=None, help="override roadmap samples (quick runs)")
    b.add_argument("--repeats", type=int, default=5, help="--speed: timed repeats per seed (median)")
    b.add_argument("--no-progress", dest="progress", action="store_false", help="no progress bar on stderr")
    b.set_defaults(func=cmd_bench)
    return p


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``mpv`` console script."""
    args = build_parser().parse_args(argv)
    limit_blas_threads()
    # before anything is timed: the first call of a kernel loads (or, on a new install,
    # compiles) its machine code
    kernels.warm_up()
    try:
        return int(args.func(args) or 0)
    except MpvError as e:
        print(f"mpv: error: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return 130


if __name__ == "__main__":
    sys.exit(main())
