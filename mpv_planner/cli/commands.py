"""The ``mpv`` command: demo, check, recover, import-moveit, bench.

Every subcommand prints a clear one-line error and exits with status 2 on bad input
(any :class:`~mpv_planner.errors.MpvError`).
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence
from pathlib import Path

from mpv_planner.blas import limit_blas_threads
from mpv_planner.errors import MpvError
from mpv_planner.kernels.warmth import explained_warm_up
from mpv_planner.model.resources import SCENARIO_NAMES


def _scenarios(arg: str) -> list[str]:
    return list(SCENARIO_NAMES) if arg == "all" else [arg]


CHECK_HEADER = [
    "scenario",
    "robot",
    "DOF",
    "obstacles",
    "start",
    "goal",
    "straight s->g",
    "changes",
    "start after",
    "goal after",
]
"""Columns of ``mpv check`` ("after": once every change of the scenario is applied)."""


def check_scenario(name: str) -> tuple[list[str], list[str]]:
    """One ``mpv check`` row and the problems found (empty when the scenario is usable).

    The scenario file is validated completely (every key, every change applied in
    order to a copy of its world and C-space); start and goal must be valid before
    and after the changes. A straight start-goal motion may be invalid (that is what
    the planner is for), so it is reported, not counted as a problem.

    Raises:
        MpvError: the scenario cannot be read or one of its keys or changes is invalid
            (the message names the file and the key path).
    """
    from mpv_planner.collision.checker import CollisionChecker
    from mpv_planner.model.changes import apply_changes
    from mpv_planner.model.scenario import load_scenario

    sc = load_scenario(name)
    st = sc.setup()  # validates the changes too
    settings = sc.settings.collision
    chk = CollisionChecker(st.robot, st.world, st.cspace, settings)
    applied = apply_changes(st.world, st.cspace, sc.changes, st.start)
    after = CollisionChecker(st.robot, applied.world, applied.cspace, settings)  # allowed pairs: cached
    problems = []
    verdicts = []
    for label, checker, cs in (("", chk, st.cspace), (" after the changes", after, applied.cspace)):
        for what, q in (("start", st.start), ("goal", st.goal)):
            qc = cs.constrain(q)
            ok = checker.is_valid(qc)
            verdicts.append(ok)
            if not ok:
                problems.append(f"{sc.path}: {what} is invalid{label}: {checker.explain(qc)}")
    word = lambda b: "valid" if b else "INVALID"  # noqa: E731
    row = [
        sc.name,
        st.robot.name,
        str(st.cspace.dim),
        str(len(st.world)),
        word(verdicts[0]),
        word(verdicts[1]),
        word(chk.motion_valid(st.start, st.goal)),
        str(len(sc.changes)),
        word(verdicts[2]),
        word(verdicts[3]),
    ]
    return row, problems


def aligned(rows: Sequence[Sequence[str]], header: Sequence[str], numeric: set[int] = set()) -> str:  # noqa: B006 - read only
    """A text table: columns padded to their widest cell, ``numeric`` columns right-aligned, the rest left."""
    widths = [max(len(h), *(len(r[i]) for r in rows)) if rows else len(h) for i, h in enumerate(header)]

    def line(cells: Sequence[str]) -> str:
        padded = (c.rjust(w) if i in numeric else c.ljust(w) for i, (c, w) in enumerate(zip(cells, widths)))
        return "  ".join(padded).rstrip()

    return "\n".join([line(header), line(["-" * w for w in widths]), *map(line, rows)])


def cmd_check(args: argparse.Namespace) -> int:
    """Per scenario: robot, DOF, obstacles, start/goal validity before and after the changes, straight motion.

    Returns:
        0 when every scenario is usable, 1 when a start or goal is invalid (before or
        after the changes), 2 when a scenario file or one of its changes is invalid.
    """
    rows, problems, errors = [], [], []
    for name in _scenarios(args.scenario):
        try:
            row, found = check_scenario(name)
        except MpvError as e:
            errors.append(str(e))
            rows.append([name, "ERROR", *[""] * (len(CHECK_HEADER) - 2)])
            continue
        rows.append(row)
        problems.extend(found)
    print(aligned(rows, CHECK_HEADER, numeric={2, 3, 7}))
    for message in errors + problems:
        print(f"mpv check: error: {message}", file=sys.stderr)
    return 2 if errors else 1 if problems else 0


def _table(rows: list[list[str]], header: list[str]) -> str:
    widths = [max(len(h), *(len(r[i]) for r in rows)) for i, h in enumerate(header)]
    line = lambda cells: "  ".join(c.rjust(w) if i else c.ljust(w) for i, (c, w) in enumerate(zip(cells, widths)))  # noqa: E731
    return "\n".join([line(header), line(["-" * w for w in widths]), *map(line, rows)])


def cmd_demo(args: argparse.Namespace) -> int:
    """Rank, apply the scenario's changes, recover; print a table (with the execution time and
    vertices of the recovered trajectory); write PNGs."""
    if args.ros or args.record:
        from mpv_planner.ros_tools.demo import run_ros_demo

        return run_ros_demo(_scenarios(args.scenario), seed=args.seed, record=args.record)
    from mpv_planner.bench.scenario_run import recovered_trajectory, run_scenario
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
        tr = recovered_trajectory(run)
        timed = f"trajectory {tr.duration:.2f} s through {tr.vertices} vertices" if tr is not None else "no trajectory"
        print(
            f"[{name}] {rk.roadmap_nodes} roadmap nodes, {rk.ranked_paths} ranked paths in {rk.time_s:.2f} s; "
            f"change: {len(run.scenario.changes)} edits, "
            f"top path {'still valid' if run.initial_valid_after_change else 'invalidated'}; "
            f"recovery {r.method} ({r.reason}), {timed}; picture {png}",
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
                f"{tr.duration:.2f}" if tr is not None else "-",
                str(tr.vertices) if tr is not None else "-",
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
                "execution [s]",
                "vertices",
            ],
        )
    )
    return 0


def cmd_recover(args: argparse.Namespace) -> int:
    """Rank and recover one scenario; print its JSON object (docs/design.md, "JSON contract") or a summary."""
    from mpv_planner.bench.scenario_run import recovery_json, run_scenario

    run = run_scenario(args.scenario, seed=args.seed)
    data = recovery_json(run)
    if args.json:
        print(json.dumps(data))
    else:
        print(
            f"{data['scenario']}: method {data['method']} ({data['reason']}), {data['nodes']} nodes, "
            f"cost {data['cost']}, {1e3 * data['time_s']:.1f} ms; trajectory {data['trajectory_duration_s']:.2f} s "
            f"through {data['trajectory_vertices']} vertices"
        )
    return 0 if data["method"] != "failed" else 1


def cmd_bench(args: argparse.Namespace) -> int:
    """Benchmarks: checker speed (--collision), recovery ratios (--speed), Tables I-III."""
    from mpv_planner.bench import collision_speed as bench

    return bench.main(args)


def cmd_import_moveit(args: argparse.Namespace) -> int:
    """Write a scenario from a MoveIt planning scene and motion plan request (:mod:`mpv_planner.model.moveit`)."""
    import yaml

    from mpv_planner.model.moveit import moveit_scenario
    from mpv_planner.model.scenario import load_scenario

    data = moveit_scenario(
        args.scene, args.request, args.robot, name=args.name, held=args.held, last_as_change=args.last_as_change
    )
    out = Path(args.output)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(yaml.safe_dump(data, sort_keys=False))
    sc = load_scenario(out)  # what was written reads back as a scenario
    held = {j: v for j, v in data["start"].items() if j not in data["planning_joints"]}
    print(
        f"{out}: scenario {sc.name!r}: {len(sc.obstacles)} obstacles, {len(sc.changes)} changes, "
        f"{len(data['planning_joints'])} planning joints"
        + (f", held {', '.join(f'{j} = {v:g}' for j, v in held.items())}" if held else "")
    )
    return 0


def cmd_soak(args: argparse.Namespace) -> int:
    """Load and fault test of the node process over real topics (:mod:`mpv_planner.ros_tools.soak`)."""
    try:
        from mpv_planner.ros_tools import soak
    except ImportError as e:
        print(f"mpv soak: error: rclpy or the ROS 2 message packages are missing ({e})", file=sys.stderr)
        return 2
    return soak.main(args)


def cmd_warm_up(args: argparse.Namespace) -> int:
    """Compile (or load) the kernels now, saying what is compiled and about how long it takes."""
    from mpv_planner.kernels import warmth

    cold = warmth.cold_kernels()
    dt = warmth.explained_warm_up(prefix="mpv warm-up")
    if not cold:
        print(f"mpv warm-up: every kernel is cached in {warmth.cache_dir()} (loaded in {dt:.1f} s)")
    return 0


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
    d.add_argument(
        "--record",
        default=None,
        metavar="FILE.mcap",
        help="record the ROS demo (implies --ros) as a ROS 2 MCAP file: messages and the executed /joint_states",
    )
    d.set_defaults(func=cmd_demo)

    c = sub.add_parser(
        "check", help="validate scenarios (every key and change) and check start and goal before and after the changes"
    )
    c.add_argument("scenario", nargs="?", default="all", help=f"scenario ({names}), a YAML file, or 'all'")
    c.set_defaults(func=cmd_check)

    r = sub.add_parser("recover", help="rank and recover one scenario")
    r.add_argument("--scenario", required=True, help=f"scenario name ({names}) or YAML file")
    r.add_argument(
        "--json", action="store_true", help='print the recovery as one JSON object (docs/design.md, "JSON contract")'
    )
    r.add_argument("--seed", type=int, default=None, help="override the scenario's seed")
    r.set_defaults(func=cmd_recover)

    m = sub.add_parser("import-moveit", help="write a scenario from a MoveIt planning scene and motion plan request")
    m.add_argument("scene", help="planning-scene YAML (moveit_msgs/PlanningScene: world.collision_objects)")
    m.add_argument("request", help="motion-plan-request YAML (start_state.joint_state, goal joint_constraints)")
    m.add_argument(
        "--robot",
        default="panda_locked",
        help="scenario (bundled name or file) whose robot, SRDF, world frame and planner settings to use "
        "(default panda_locked)",
    )
    m.add_argument("-o", "--output", required=True, help="scenario YAML to write")
    m.add_argument("--name", default=None, help="scenario name (default <robot scenario>_<scene file stem>)")
    m.add_argument(
        "--held",
        choices=("request", "clip", "none"),
        default="request",
        help="start-state joints outside the planning group: held at the request's values (default; outside "
        "their limits is an error), clipped into the limits, or not held",
    )
    m.add_argument(
        "--last-as-change",
        action="store_true",
        help="leave the scene's last object out of the initial world and add it as the scenario's change",
    )
    m.set_defaults(func=cmd_import_moveit)

    k = sub.add_parser(
        "soak", help="start the node process and drive it with bursts, both publisher QoS kinds, 10k markers, a restart"
    )
    k.add_argument("--scenario", default="cluttered", help="scenario of the node (default cluttered)")
    k.add_argument("--samples", type=int, default=500, help="roadmap samples of the node (default 500)")
    k.add_argument("--burst", type=int, default=500, help="messages per burst (default 500)")
    k.add_argument("--rate", type=float, default=100.0, help="send rate of a burst [Hz] (default 100)")
    k.add_argument("--repeats", type=int, default=3, help="repetitions of the adds burst, for RSS (default 3)")
    k.add_argument("--markers", type=int, default=10_000, help="markers of the large message (0: skip)")
    k.add_argument(
        "--marker-rounds",
        type=int,
        default=3,
        help="large messages, each followed by ~/query calls and one message deleting its markers (default 3)",
    )
    k.add_argument("--flaps", type=int, default=100, help="lock/clear messages at 50 Hz (0: skip)")
    k.add_argument(
        "--qos-messages", type=int, default=20, help="messages per publisher kind, latched and volatile (0: skip)"
    )
    k.add_argument("--no-restart", action="store_true", help="skip the SIGKILL and restart")
    k.add_argument("--timeout", type=float, default=60.0, help="longest wait per phase [s] (default 60)")
    k.add_argument("--seed", type=int, default=0, help="seed of the obstacle positions")
    k.add_argument("--domain", type=int, default=None, help="ROS domain id (default: a random one in 101-215)")
    k.add_argument("--log", default=None, help="file to copy the node's output to")
    k.add_argument(
        "--out",
        default=None,
        metavar="DIR",
        help="write the figures, judged against the node-load targets, as the stamped artefact DIR/soak_report.json",
    )
    k.set_defaults(func=cmd_soak)

    w = sub.add_parser("warm-up", help="compile the numba kernels now (a first start: about 2 min on 2 cores), once")
    w.set_defaults(func=cmd_warm_up)

    b = sub.add_parser("bench", help="benchmarks (checker speed, recovery speed, Tables I-III)")
    b.add_argument("--collision", action="store_true", help="states/s of fk and are_valid per robot")
    b.add_argument(
        "--suite",
        choices=("motionbenchmaker",),
        default=None,
        help="a public problem set: motionbenchmaker (config/motionbenchmaker: ranking, recovery after the "
        "scene's last object, RRTConnect; --time-limit is RRTConnect's)",
    )
    b.add_argument("--robots", default=None, help="--suite: robots, comma-separated (default panda,baxter)")
    b.add_argument("--problems", type=int, default=None, help="--suite: problems per family (default all bundled)")
    b.add_argument(
        "--sampler",
        default=None,
        help="--suite: roadmap sampler mix, e.g. uniform=0.5,gaussian=0.2,bridge=0.2,obstacle=0.1",
    )
    b.add_argument("--speed", action="store_true", help="recovery vs re-planning and vs validation")
    b.add_argument(
        "--quality",
        action="store_true",
        help="cost, vertices, trajectory duration and Hausdorff distance: MPV vs RRTConnect+simplify vs AORRTC",
    )
    b.add_argument(
        "--quality-time-limit", type=float, default=5.0, help="--quality: AORRTC's time limit [s] (default 5)"
    )
    b.add_argument(
        "--digest",
        default=None,
        metavar="FILE",
        help="digests of the returned paths of every scenario (--scenario all: every bundled one) on seeds 1..--runs",
    )
    b.add_argument(
        "--ab",
        default=None,
        metavar="PATH",
        help="recovery of this tree against the checkout at PATH, interleaved in two worker processes",
    )
    b.add_argument("--artefact", default=None, help="--ab: name of the artefact written under --out (default ab)")
    b.add_argument("--render-docs", action="store_true", help="fill the docs' artefact blocks from docs/results/*.json")
    b.add_argument("--check-docs", action="store_true", help="exit 1 when a docs artefact block is out of date")
    b.add_argument(
        "--digest-compare", nargs=2, default=None, metavar=("A", "B"), help="compare two --digest files row by row"
    )
    b.add_argument("--scenario", default="all", help=f"scenario ({names}) or 'all'")
    b.add_argument("--runs", type=int, default=15, help="runs per planner (seeds 1..N)")
    b.add_argument("--planners", default="mpv,LazyPRMstar,AORRTC,InformedRRTstar", help="comma-separated planners")
    b.add_argument(
        "--jobs",
        type=int,
        default=1,
        help="worker processes: a local Dask cluster for the paper protocol, a process pool for --suite and "
        "--digest (1: serial, in this process)",
    )
    b.add_argument(
        "--scheduler", default=None, metavar="tcp://HOST:PORT", help="run on an existing Dask cluster (needs .[bench])"
    )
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
    # compiles, which it says) its machine code
    if args.func is not cmd_warm_up:
        explained_warm_up(prefix="mpv")
    try:
        return int(args.func(args) or 0)
    except MpvError as e:
        print(f"mpv: error: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return 130


if __name__ == "__main__":
    sys.exit(main())
