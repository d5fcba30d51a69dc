"""``mpv bench --suite motionbenchmaker``: ranking, recovery and RRTConnect on
MotionBenchMaker's problems (``config/motionbenchmaker``).

Per problem (a MoveIt scene and request, :mod:`mpv_planner.model.moveit`):

1. The scenario: the robot of ``panda_locked`` (example-robot-data's Panda) or
   ``baxter_arm_locked`` (its Baxter), the request's goal joints planned, the start
   state's other joints held (clipped into this URDF's limits: MotionBenchMaker's
   Panda fingers open to 0.065 m where this URDF's stop at 0.04 m, its Baxter
   grippers to 0.05 m where this one's stop at 0.0208 m), the scene's last object
   left out of the initial world and added back as the change.
2. Start and goal are checked in the full scene. Where only links moved by held
   joints (this URDF's fingers) touch an object at the start or goal (the object a
   grasp goal reaches for), that object is left out of the problem and the row says
   so (``left_out``); a problem whose start or goal is invalid otherwise is counted as
   such and not run.
3. **Ranking** in the scene without its last object (success, time).
4. **Recovery** after adding the last object (success, time, and validity: the
   returned path checked again, every motion at the checker's resolution).
5. **RRTConnect** (OMPL, default range) from start to goal in the full scene on the
   same checker, with a 10 s limit (``--time-limit``); its reported time is capped at
   the limit.

Per family the report gives counts, success rates and the median and worst problem's
time, stamped with :func:`mpv_planner.bench.stamp.stamp`.
"""

from __future__ import annotations

import argparse
import json
import multiprocessing
import re
import statistics
import sys
import tempfile
import time
from collections.abc import Iterator, Sequence
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Any

import yaml

from mpv_planner.bench.stamp import stamp, stamp_line
from mpv_planner.errors import MpvError

ROBOTS = {"panda": "panda_locked", "baxter": "baxter_arm_locked"}
"""Robot directory of ``config/motionbenchmaker`` -> scenario whose robot it uses."""


def problem_root() -> Path:
    """The directory of the bundled MotionBenchMaker problems."""
    from mpv_planner.model.resources import data_dir

    return data_dir("config") / "motionbenchmaker"


def problems(robots: Sequence[str], per_family: int | None = None) -> list[tuple[str, str, Path, Path]]:
    """``(robot, family, scene, request)`` of the bundled problems, in name order.

    Raises:
        MpvError: an unknown robot, or a scene without its request.
    """
    out = []
    for robot in robots:
        if robot not in ROBOTS:
            raise MpvError(f"unknown MotionBenchMaker robot {robot!r}; valid robots: {', '.join(ROBOTS)}")
        for fam in sorted(p for p in (problem_root() / robot).iterdir() if p.is_dir()):
            scenes = sorted(fam.glob("scene*.yaml"))[:per_family]
            for scene in scenes:
                request = fam / scene.name.replace("scene", "request")
                if not request.exists():
                    raise MpvError(f"{scene}: no request file {request.name} next to it")
                out.append((robot, fam.name, scene, request))
    return out


def run_problem(
    robot: str,
    family: str,
    scene: Path,
    request: Path,
    time_limit: float,
    seed: int,
    cache: dict,
    planner_settings: dict[str, Any] | None = None,
) -> dict[str, Any]:
    """One problem's row (see the module docstring); errors are recorded, not raised.

    ``planner_settings`` (grouped keys, as a scenario's ``planner:`` block) override the
    robot scenario's planner settings (``--sampler``: ``{"roadmap": {"sampler": ...}}``)."""
    from mpv_planner.collision.checker import CollisionChecker
    from mpv_planner.model.moveit import moveit_scenario
    from mpv_planner.ompl.bridge import plan
    from mpv_planner.planning.planner import MPVPlanner

    row: dict[str, Any] = {"robot": robot, "family": family, "problem": scene.stem.replace("scene", ""), "left_out": []}
    row.update(status="error", rank_ok=False, rank_s=None, recover_ok=False, recover_valid=False, recover_s=None)
    row.update(rrt_ok=False, rrt_s=None, message="")
    try:
        data = moveit_scenario(scene, request, ROBOTS[robot], held="clip")
        data["planner"] = _merged(data["planner"], {**(planner_settings or {}), "seed": seed})
        sc = _load(data)
        if robot not in cache:
            cache[robot] = sc.load_robot()
        st = sc.setup(cache[robot])
        settings = sc.settings.collision
        checker = CollisionChecker(st.robot, st.world, st.cspace, settings)
        left_out = _touched_by_held_links(checker, st.start, st.goal)
        if left_out:
            # this URDF's fingers touch the object the grasp goal reaches for: leave it out
            data["obstacles"] = [o for o in data["obstacles"] if o["name"] not in left_out]
            row["left_out"] = sorted(left_out)
            sc = _load(data)
            st = sc.setup(cache[robot])
            checker = CollisionChecker(st.robot, st.world, st.cspace, settings)
        bad = [w for w, q in (("start", st.start), ("goal", st.goal)) if not checker.is_valid(q)]
        if bad:
            q = st.start if bad[0] == "start" else st.goal
            row.update(status="invalid", message=f"{' and '.join(bad)} invalid: {checker.explain(q)}")
            return row
        # the ranking sees the scene without its last object; the change adds it back
        *first, last = data["obstacles"]
        sc = _load({**data, "obstacles": first, "changes": [{"add_obstacle": last}]})
        st = sc.setup(cache[robot])
        res = plan(checker, st.start, st.goal, planner="RRTConnect", time_limit=time_limit, seed=seed)
        row.update(rrt_ok=bool(res.success), rrt_s=min(float(res.time_s), time_limit))
        planner = MPVPlanner(st.robot, st.world, st.cspace, sc.settings)
        t0 = time.perf_counter()
        try:
            rk = planner.rank(st.start, st.goal)
        except MpvError as e:
            row.update(status="rank failed", rank_s=time.perf_counter() - t0, message=str(e))
            return row
        row.update(rank_ok=True, rank_s=rk.time_s, connection=rk.connection, ranked=rk.ranked_paths)
        planner.apply(list(sc.changes))
        rr = planner.recover(census=False)
        ok = rr.method != "failed"
        valid = ok and bool(checker.path_valid(planner.cspace.constrain(rr.path)))
        row.update(status="ok", recover_ok=ok, recover_valid=valid, recover_s=float(rr.time_s), method=rr.method)
        if not ok:
            row["message"] = rr.reason
    except MpvError as e:
        # a start or goal outside this URDF's joint limits is a problem this robot model cannot pose
        row.update(status="invalid" if "outside the joint limits" in str(e) else "error")
        row["message"] = f"{type(e).__name__}: {e}"
    return row


def _load(data: dict[str, Any]):
    """The scenario of a mapping (written to a temporary file and read back)."""
    from mpv_planner.model.scenario import load_scenario

    with tempfile.TemporaryDirectory() as tmp:
        f = Path(tmp) / "problem.yaml"
        f.write_text(yaml.safe_dump(data))
        return load_scenario(f)


_HIT = re.compile(r"link (\S+) hits obstacle (\S+)")


def _touched_by_held_links(checker, start, goal) -> set[str]:
    """Obstacles that only links moved by held joints (the fingers) touch at the start or
    goal; empty unless every collision there is one of those."""
    cs, robot = checker.cspace, checker.robot
    held = set(cs.held_joints())
    held |= {m for m, (leader, _, _) in robot.mimic_joints.items() if leader in held}  # they move with it
    moved = robot.link_joints
    names: set[str] = set()
    for q in (start, goal):
        why = checker.explain(q)
        if why == "valid":
            continue
        parts = why.split("; ")
        hits = [_HIT.fullmatch(p) for p in parts]
        if not all(hits) or not all(moved[robot.link_index(h.group(1))] & held for h in hits if h):
            return set()
        names.update(h.group(2) for h in hits if h)
    return names


def _merged(planner: dict[str, Any], overrides: dict[str, Any]) -> dict[str, Any]:
    """A ``planner:`` block with ``overrides`` merged in, group by group."""
    out = dict(planner)
    for key, v in overrides.items():
        out[key] = {**out[key], **v} if isinstance(v, dict) and isinstance(out.get(key), dict) else v
    return out


def parse_sampler(text: str) -> dict[str, float]:
    """``uniform=0.5,bridge=0.5`` as a sampler mix mapping.

    Raises:
        MpvError: a part that is not ``name=weight``.
    """
    out: dict[str, float] = {}
    for part in text.split(","):
        name, _, weight = part.partition("=")
        try:
            out[name.strip()] = float(weight)
        except ValueError:
            raise MpvError(f"--sampler: {part!r} is not name=weight (e.g. uniform=0.5,bridge=0.5)") from None
    return out


def _aligned(rows: Sequence[Sequence[str]], header: Sequence[str]) -> str:
    """A text table, columns padded to their widest cell."""
    widths = [max([len(h), *(len(r[i]) for r in rows)]) for i, h in enumerate(header)]
    lines = [header, ["-" * w for w in widths], *rows]
    return "\n".join("  ".join(c.ljust(w) for c, w in zip(line, widths)).rstrip() for line in lines)


def _stats(values: list[float]) -> str:
    if not values:
        return "-"
    return f"{statistics.median(values):.3f} / {max(values):.3f}"


def summary(rows: Sequence[dict[str, Any]]) -> list[dict[str, Any]]:
    """Per ``robot/family``: counts, success rates and median / worst times [s]."""
    out = []
    for key in sorted({(r["robot"], r["family"]) for r in rows}):
        rs = [r for r in rows if (r["robot"], r["family"]) == key]
        run = [r for r in rs if r["status"] != "invalid"]
        ranked = [r for r in run if r["rank_ok"]]
        out.append(
            {
                "family": f"{key[0]}/{key[1]}",
                "problems": len(rs),
                "valid_start_goal": len(run),
                "rank_success": f"{len(ranked)}/{len(run)}",
                "rank_s": _stats([r["rank_s"] for r in run if r["rank_s"] is not None]),
                "recover_success": f"{sum(r['recover_ok'] for r in ranked)}/{len(ranked)}",
                "recover_valid": f"{sum(r['recover_valid'] for r in ranked)}/{sum(r['recover_ok'] for r in ranked)}",
                "recover_s": _stats([r["recover_s"] for r in ranked if r["recover_s"] is not None]),
                "rrt_success": f"{sum(r['rrt_ok'] for r in run)}/{len(run)}",
                "rrt_s": _stats([r["rrt_s"] for r in run if r["rrt_s"] is not None]),
            }
        )
    return out


HEADER = [
    "family",
    "problems",
    "valid_start_goal",
    "rank_success",
    "rank_s",
    "recover_success",
    "recover_valid",
    "recover_s",
    "rrt_success",
    "rrt_s",
]
"""Columns of the summary table (times: median / worst problem [s])."""


def report_table(rows: Sequence[dict[str, Any]]) -> Any:
    """The summary as an artefact table: a row per family, then per robot over its
    families (``panda/all``) and over every problem (``all``)."""
    from mpv_planner.bench.artefacts import Table

    table = summary(rows)
    for robot in sorted({r["robot"] for r in rows}):
        table += summary([{**r, "family": "all"} for r in rows if r["robot"] == robot])
    if len({r["robot"] for r in rows}) > 1:
        overall = summary([{**r, "robot": "all", "family": ""} for r in rows])
        table += [{**t, "family": "all"} for t in overall]
    note = (
        "times: median / worst problem [s]; RRTConnect's time capped at its limit. "
        "rank_success over the problems with a valid start and goal; recover_valid: the returned "
        "path checked again, every motion at the checker's resolution."
    )
    return Table(HEADER, [[str(t[h]) for h in HEADER] for t in table], note)


def write_report(rows: Sequence[dict[str, Any]], meta: dict[str, Any], out: Path) -> Path:
    """The run as the stamped artefact ``<out>/motionbenchmaker_report.json`` (the stamp of
    the run, taken when it started)."""
    from mpv_planner.bench.artefacts import write_artefact

    return write_artefact(
        "motionbenchmaker_report", meta["command"], {"main": report_table(rows)}, directory=out, stamped=meta
    )


_WORKER_CACHE: dict = {}
"""A worker process's loaded robots (``run_problem``'s cache)."""


def _worker_row(args: tuple[str, str, Path, Path, float, dict[str, Any]]) -> dict[str, Any]:
    from mpv_planner import kernels
    from mpv_planner.blas import limit_blas_threads

    limit_blas_threads()
    kernels.warm_up()
    robot, fam, scene, request, time_limit, overrides = args
    return run_problem(robot, fam, scene, request, time_limit, 1, _WORKER_CACHE, overrides)


def _rows(
    todo: Sequence[tuple[str, str, Path, Path]], time_limit: float, overrides: dict[str, Any], jobs: int
) -> Iterator[dict[str, Any]]:
    """The problems' rows in order: in this process (``jobs`` 1) or in ``jobs`` worker processes.

    With ``jobs`` > 1 each worker's checker runs on one thread (``collision.threads: 1``), so
    the workers do not share cores within a problem; one problem's times are then those
    of one core."""
    if jobs == 1:
        cache: dict = {}
        for robot, fam, scene, request in todo:
            yield run_problem(robot, fam, scene, request, time_limit, 1, cache, overrides)
        return
    ctx = multiprocessing.get_context("spawn")  # no forked numba or OMPL state
    with ProcessPoolExecutor(max_workers=jobs, mp_context=ctx) as pool:
        one_thread = _merged(overrides, {"collision": {"threads": 1}})
        yield from pool.map(_worker_row, [(*t, time_limit, one_thread) for t in todo])


def main(args: argparse.Namespace) -> int:
    """Run the suite; print the table; write ``motionbenchmaker.json`` and ``.md`` to ``--out``.

    Returns:
        0 when every problem with a valid start and goal was ranked and recovered to a
        valid path, else 1.
    """
    robots = [r.strip() for r in (args.robots or "panda,baxter").split(",") if r.strip()]
    todo = problems(robots, args.problems)
    command = f"mpv bench --suite motionbenchmaker --robots {','.join(robots)} --time-limit {args.time_limit:g}"
    if args.problems is not None:
        command += f" --problems {args.problems}"
    overrides: dict[str, Any] = {}
    if getattr(args, "sampler", None):
        overrides["roadmap"] = {"sampler": parse_sampler(args.sampler)}
        command += f" --sampler {args.sampler}"
    jobs = max(1, int(getattr(args, "jobs", 1) or 1))
    if jobs > 1:
        command += f" --jobs {jobs}"
    meta = stamp(command)
    rows: list[dict[str, Any]] = []
    for i, row in enumerate(_rows(todo, args.time_limit, overrides, jobs)):
        rows.append(row)
        if args.progress:
            print(
                f"[{i + 1}/{len(todo)}] {row['robot']}/{row['family']}/{row['problem']}: {row['status']}"
                f" rank {row['rank_s'] if row['rank_s'] is None else round(row['rank_s'], 3)}"
                f" recover {row.get('method', '-')} rrt {row['rrt_ok']}"
                + (f" ({row['message'][:120]})" if row["message"] else ""),
                file=sys.stderr,
                flush=True,
            )
    table = summary(rows)
    text = _aligned([[str(t[h]) for h in HEADER] for t in table], HEADER)
    print(text)
    print("times: median / worst problem [s]; RRTConnect time capped at", args.time_limit, "s")
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    (out / "motionbenchmaker.json").write_text(json.dumps({"stamp": meta, "summary": table, "rows": rows}, indent=1))
    (out / "motionbenchmaker.md").write_text(
        f"{stamp_line(meta)}\n\n```\n{text}\n```\n\ntimes: median / worst problem [s]\n"
    )
    write_report(rows, meta, out)
    run = [r for r in rows if r["status"] != "invalid"]
    return 0 if all(r["rank_ok"] and r["recover_valid"] for r in run) else 1
