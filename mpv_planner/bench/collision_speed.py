"""Benchmarks behind ``mpv bench``.

* ``--collision``: states per second of batched FK and ``are_valid`` per robot in its
  scenario world, on one thread and on every thread, for the bundled scenarios and,
  when the ``robots`` extra (example-robot-data) is installed, the mesh robots'
  scenarios in ``config/`` (:data:`MESH_SCENARIOS`);
* ``--speed``: recovery time against re-planning the changed problem from scratch with
  RRTConnect, and against validating the returned path alone, in one run;
* default: the paper's Tables I-III and Fig. 6 (see :mod:`mpv_planner.bench.campaign`), run
  serially, or on Dask with ``--jobs`` / ``--scheduler``.
"""

from __future__ import annotations

import argparse
import time
from dataclasses import replace

import numpy as np

from mpv_planner.errors import MpvError
from mpv_planner.model.resources import SCENARIO_NAMES, data_dir

MESH_SCENARIOS = ("panda_locked", "ur5_range_cut", "pr2_displacement", "baxter_arm_locked")
"""Scenarios of the example-robot-data robots (collision meshes), in ``config/``."""


def benchmark_scenarios() -> list[str]:
    """The bundled scenarios, then the mesh robots' scenarios whose robot files are installed."""
    from mpv_planner.model.uris import find_package

    names = list(SCENARIO_NAMES)
    try:
        find_package("example-robot-data")
    except MpvError:
        return names
    return names + [str(data_dir("config") / f"{n}.yaml") for n in MESH_SCENARIOS]


def _rate(fn, Q: np.ndarray, repeat: int = 3) -> float:
    best = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn(Q)
        best = min(best, time.perf_counter() - t0)
    return len(Q) / best


def _single_us(chk, Q: np.ndarray) -> float:
    """Microseconds per :meth:`~CollisionChecker.is_valid` call (one state at a time, as an
    OMPL validity callback checks), best of three passes over ``Q``."""
    best = float("inf")
    for _ in range(3):
        t0 = time.perf_counter()
        for q in Q:
            chk.is_valid(q)
        best = min(best, time.perf_counter() - t0)
    return best / len(Q) * 1e6


def _kernel_us(chk, Q: np.ndarray) -> float:
    """Microseconds per state of the fused compiled check alone
    (:func:`~mpv_planner.kernels.check_serial` on the whole batch, one thread, no bounds,
    no FCL): what a single-state call costs at best."""
    from mpv_planner import kernels

    chk.validity._refresh_static()
    Qr = np.ascontiguousarray(chk.cspace.to_robot(Q))
    args = chk.validity._tables()
    status, hit_by = np.empty(len(Q), dtype=np.int8), np.empty(len(Q), dtype=np.int64)
    best = float("inf")
    for _ in range(3):
        t0 = time.perf_counter()
        kernels.check_serial(Qr, *args, chk.validity._order, chk.settings.lanes, status, hit_by)
        best = min(best, time.perf_counter() - t0)
    return best / len(Q) * 1e6


def collision_benchmark(
    batch: int = 20000,
    seed: int = 0,
    scenarios: list[str] | None = None,
    threads: tuple[int, ...] = (1, 0),
    single: int = 2000,
) -> list[dict]:
    """States/s of ``fk`` and ``are_valid`` for each scenario's robot in its world.

    ``are_valid`` runs on uniform samples of the C-space (the roadmap's workload) and on
    samples near the start-goal segment (denser contact), once per entry of
    ``threads`` (1: one thread; 0: numba's thread count), best of three runs each. On
    one thread it also times single-state :meth:`is_valid` calls and the fused kernel
    alone per state, on ``single`` of the uniform samples.
    """
    from mpv_planner.collision.checker import CollisionChecker
    from mpv_planner.model.scenario import load_scenario

    rows = []
    for name in scenarios or benchmark_scenarios():
        sc = load_scenario(name)
        st = sc.setup()
        rng = np.random.default_rng(seed)
        Q = st.cspace.sample(rng, batch)
        Qr = st.cspace.to_robot(Q)
        near = st.cspace.interpolate(st.start, st.goal, rng.uniform(0, 1, batch))
        near = np.clip(near + rng.normal(0, 0.05, near.shape), *st.cspace.bounds())
        fk = _rate(st.robot.fk_rp, Qr)
        for t in threads:
            settings = replace(sc.settings.collision, threads=t)
            chk = CollisionChecker(st.robot, st.world, st.cspace, settings)
            chk.are_valid(Q[:100])  # warm-up
            chk.stats.reset()
            valid_rate = _rate(chk.are_valid, Q)
            narrow = chk.stats.narrow / (3 * batch)
            near_rate = _rate(chk.are_valid, near)
            one = min(single, batch)
            single_us = _single_us(chk, Q[:one]) if t == 1 and one else None
            kernel_us = _kernel_us(chk, Q[:one]) if t == 1 and one else None
            rows.append(
                {
                    "scenario": sc.name,
                    "robot": st.robot.name,
                    "threads": t or chk.validity._threads(),
                    "dof": st.cspace.dim,
                    "primitives": len(st.robot.primitives),
                    "meshes": st.robot.has_meshes,
                    "self_pairs": len(chk.self_pairs),
                    "obstacles": len(st.world),
                    "fk_states_per_s": fk,
                    "are_valid_states_per_s": valid_rate,
                    "are_valid_near_path_states_per_s": near_rate,
                    "fcl_calls_per_state": narrow,
                    "is_valid_us_per_call": single_us,
                    "kernel_us_per_state": kernel_us,
                    "valid_fraction": float(chk.are_valid(Q[:2000]).mean()),
                }
            )
    return rows


def print_collision(rows: list[dict]) -> None:
    """Print the collision benchmark as a table."""
    print(
        f"{'scenario':<21}{'robot':<9}{'thr':>4}{'DOF':>4}{'prims':>6}{'self':>6}{'obst':>5}"
        f"{'fk [states/s]':>15}{'are_valid [st/s]':>18}{'near path':>12}{'FCL/state':>10}{'valid':>7}"
        f"{'is_valid [us]':>14}{'kernel [us]':>12}"
    )
    for r in rows:
        one = "" if r["is_valid_us_per_call"] is None else f"{r['is_valid_us_per_call']:>14.1f}"
        kern = "" if r["kernel_us_per_state"] is None else f"{r['kernel_us_per_state']:>12.1f}"
        print(
            f"{r['scenario']:<21}{r['robot']:<9}{r['threads']:>4}{r['dof']:>4}{r['primitives']:>6}{r['self_pairs']:>6}"
            f"{r['obstacles']:>5}{r['fk_states_per_s']:>15,.0f}{r['are_valid_states_per_s']:>18,.0f}"
            f"{r['are_valid_near_path_states_per_s']:>12,.0f}{r['fcl_calls_per_state']:>10.2f}{r['valid_fraction']:>7.2f}"
            f"{one}{kern}"
        )


def collision_markdown(rows: list[dict]) -> str:
    """The collision benchmark as a Markdown table (states per second, single-state and kernel times)."""
    head = [
        "scenario",
        "robot",
        "threads",
        "primitives",
        "uniform [states/s]",
        "near path [states/s]",
        "FCL calls / state",
        "`is_valid` [µs/call]",
        "kernel [µs/state]",
    ]
    lines = ["| " + " | ".join(head) + " |", "|---|---|" + "---:|" * (len(head) - 2)]
    for r in rows:
        one = "" if r["is_valid_us_per_call"] is None else f"{r['is_valid_us_per_call']:.1f}"
        kern = "" if r["kernel_us_per_state"] is None else f"{r['kernel_us_per_state']:.1f}"
        cells = [
            r["scenario"],
            r["robot"],
            str(r["threads"]),
            str(r["primitives"]),
            f"{r['are_valid_states_per_s']:,.0f}",
            f"{r['are_valid_near_path_states_per_s']:,.0f}",
            f"{r['fcl_calls_per_state']:.2f}",
            one,
            kern,
        ]
        lines.append("| " + " | ".join(cells) + " |")
    lines += [
        "",
        "20,000 states uniform in the limits and 20,000 near the start-goal segment, best of 3; "
        "`is_valid` one state per call, as an OMPL callback; kernel: the fused compiled check alone.",
    ]
    return "\n".join(lines)


def _artefact(args: argparse.Namespace, name: str, markdown: str) -> None:
    """With ``--out``, the report as the artefact ``<out>/<name>_report.json`` (stamped with the
    command line), beside the benchmark's own ``<name>.json`` of raw measurements."""
    import sys
    from pathlib import Path

    from mpv_planner.bench.artefacts import write_report_artefact

    out = getattr(args, "out", None)
    if not out:
        return
    command = "mpv " + " ".join(sys.argv[1:]) if sys.argv[1:] else f"mpv bench --{name}"
    path = write_report_artefact(f"{name}_report", command, markdown, Path(out))
    print(f"wrote {path}", file=sys.stderr)


def main(args: argparse.Namespace) -> int:
    """Dispatch ``mpv bench``."""
    if getattr(args, "suite", None) == "motionbenchmaker":
        from mpv_planner.bench.motionbenchmaker import main as suite_main

        return suite_main(args)
    if args.ab:
        from mpv_planner.bench.ab import main as ab_main

        return ab_main(args)
    if args.render_docs or args.check_docs:
        from mpv_planner.bench.artefacts import render_docs, stale_docs

        if args.check_docs:
            stale = stale_docs()
            for f in stale:
                print(f"{f}: artefact blocks out of date (run mpv bench --render-docs)")
            return 1 if stale else 0
        for f in render_docs():
            print(f"rendered {f}")
        return 0
    if args.digest_compare:
        from mpv_planner.bench.digest import main_compare

        return main_compare(*args.digest_compare)
    if args.digest:
        from mpv_planner.bench.digest import write_digest
        from mpv_planner.model.resources import ALL_SCENARIO_NAMES

        names = list(ALL_SCENARIO_NAMES) if args.scenario == "all" else args.scenario.split(",")
        command = f"mpv bench --digest {args.digest} --scenario {args.scenario} --runs {args.runs} --jobs {args.jobs}"
        write_digest(args.digest, names, range(1, args.runs + 1), jobs=args.jobs, command=command)
        return 0
    if args.collision:
        rows = collision_benchmark()
        print_collision(rows)
        _artefact(args, "collision", collision_markdown(rows))
        return 0
    if getattr(args, "quality", False):
        import sys

        from mpv_planner.bench.quality import print_quality, quality_benchmark

        args.command = "mpv " + " ".join(sys.argv[1:]) if sys.argv[1:] else "mpv bench --quality"
        from mpv_planner.bench.quality import quality_markdown

        result = quality_benchmark(args)
        print_quality(result)
        _artefact(args, "quality", quality_markdown(result))
        return 0
    if args.speed:
        from mpv_planner.bench.speed import print_speed, speed_benchmark, speed_markdown

        result = speed_benchmark(args)
        print_speed(result)
        _artefact(args, "speed", speed_markdown(result))
        return 0
    from mpv_planner.bench.campaign import run_tables

    return run_tables(args)
