"""``mpv bench --ab PATH``: recovery of this tree against another checkout, interleaved.

Two long-lived worker processes (:mod:`mpv_planner.bench.ab_worker`), one per tree, each
importing only its own tree. For every scenario and seed both rank and apply the
changes, then take turns: each round times one recovery in each tree, the order swapped
every round (A B, B A, ...), so that a drift of the machine's speed hits both alike.
Reported per scenario: each tree's median recovery time, and the ratio this / other as
the median over seeds of the per-seed medians, with the worst seed; and on how many
seeds the two trees returned the same path (SHA-256 of its bytes).
"""

from __future__ import annotations

import json
import math
import os
import statistics
import subprocess
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from mpv_planner.bench.ab_worker import TAG
from mpv_planner.errors import MpvError

WORKER = Path(__file__).with_name("ab_worker.py")
"""The worker script, run by both trees' interpreters."""


class _Worker:
    """One worker process whose ``mpv_planner`` is the tree at ``root``."""

    def __init__(self, root: Path, label: str) -> None:
        if not (root / "mpv_planner" / "__init__.py").exists():
            raise MpvError(f"mpv bench --ab: {root} is not a checkout of mpv_planner (no mpv_planner/__init__.py)")
        env = dict(os.environ)  # keeps the ROS bootstrapper's LD_LIBRARY_PATH and the BLAS settings
        env["PYTHONPATH"] = str(root) + (os.pathsep + env["PYTHONPATH"] if env.get("PYTHONPATH") else "")
        self.label = label
        self.root = root
        self.proc = subprocess.Popen(
            [sys.executable, str(WORKER)],
            cwd=str(root),
            env=env,
            stdin=subprocess.PIPE,
            stdout=subprocess.PIPE,
            text=True,
            bufsize=1,
        )
        hello = self._read()
        module = Path(hello.get("module", "")).resolve()
        if root.resolve() not in module.parents:
            raise MpvError(f"mpv bench --ab: the worker for {root} imported {module}, not that tree")

    def _read(self) -> dict[str, Any]:
        assert self.proc.stdout is not None
        for line in self.proc.stdout:
            if line.startswith(TAG):
                return json.loads(line[len(TAG) :])
        raise MpvError(f"mpv bench --ab: the worker of {self.root} ended (exit status {self.proc.wait()})")

    def ask(self, **req: Any) -> dict[str, Any]:
        assert self.proc.stdin is not None
        self.proc.stdin.write(json.dumps(req) + "\n")
        self.proc.stdin.flush()
        ans = self._read()
        if not ans.get("ok", False):
            raise MpvError(f"mpv bench --ab: {self.label} ({self.root}) failed on {req}: {ans.get('error')}")
        return ans

    def close(self) -> None:
        try:
            self.ask(op="quit")
        except (MpvError, BrokenPipeError, OSError):
            pass
        self.proc.wait(timeout=30)


def ab_benchmark(other: str | Path, scenarios: Sequence[str], seeds: Sequence[int], rounds: int) -> list[dict]:
    """Interleaved recovery times of this tree (``this``) and ``other`` per scenario and seed."""
    this_root = Path(__file__).resolve().parents[2]
    workers = (_Worker(this_root, "this"), _Worker(Path(other).resolve(), "other"))
    rows = []
    try:
        for name in scenarios:
            per_seed: list[dict[str, Any]] = []
            for seed in seeds:
                for w in workers:
                    w.ask(op="setup", scenario=name, seed=int(seed))
                times: dict[str, list[float]] = {"this": [], "other": []}
                paths: dict[str, set[str]] = {"this": set(), "other": set()}
                methods: dict[str, set[str]] = {"this": set(), "other": set()}
                for r in range(rounds):
                    for w in workers if r % 2 == 0 else workers[::-1]:
                        a = w.ask(op="recover")
                        times[w.label].append(float(a["time_s"]))
                        paths[w.label].add(a["path"])
                        methods[w.label].add(a["method"])
                t_this, t_other = statistics.median(times["this"]), statistics.median(times["other"])
                per_seed.append(
                    {
                        "seed": int(seed),
                        "this_s": t_this,
                        "other_s": t_other,
                        "ratio": t_this / t_other if t_other > 0 else math.inf,
                        "same_path": paths["this"] == paths["other"],
                        "methods": {k: sorted(v) for k, v in methods.items()},
                    }
                )
            ratios = [d["ratio"] for d in per_seed]
            rows.append(
                {
                    "scenario": name,
                    "this_s": statistics.median(d["this_s"] for d in per_seed),
                    "other_s": statistics.median(d["other_s"] for d in per_seed),
                    "ratio": statistics.median(ratios),
                    "ratio_worst": max(ratios),
                    "same_path": sum(d["same_path"] for d in per_seed),
                    "seeds": len(per_seed),
                    "per_seed": per_seed,
                }
            )
    finally:
        for w in workers:
            w.close()
    return rows


def ab_table(rows: list[dict], other: str) -> Any:
    """The artefact table of :func:`ab_benchmark`."""
    from mpv_planner.bench.artefacts import Table

    return Table(
        ["scenario", "this tree [ms]", "other tree [ms]", "this / other, median (worst seed)", "same path"],
        [
            [
                r["scenario"],
                f"{1e3 * r['this_s']:.2f}",
                f"{1e3 * r['other_s']:.2f}",
                f"{r['ratio']:.2f}× ({r['ratio_worst']:.2f}×)",
                f"{r['same_path']}/{r['seeds']}",
            ]
            for r in rows
        ],
        note=(
            f"Other tree: `{other}`. Recovery from unknown roadmap marks and the path followed before the change; "
            "per seed the median of the rounds, then the median over seeds and the worst seed (the largest ratio). "
            "Below 1× this tree is faster."
        ),
    )


def main(args: Any) -> int:
    """``mpv bench --ab PATH``: print the table and write the artefact ``ab``."""
    from mpv_planner.bench.artefacts import write_artefact
    from mpv_planner.model.resources import SCENARIO_NAMES

    names = list(SCENARIO_NAMES) if args.scenario == "all" else args.scenario.split(",")
    seeds = range(1, args.runs + 1)
    rows = ab_benchmark(args.ab, names, seeds, args.repeats)
    table = ab_table(rows, args.ab)
    print(table.markdown())
    command = f"mpv bench --ab OTHER --scenario {args.scenario} --runs {args.runs} --repeats {args.repeats}"
    out = write_artefact(args.artefact or "ab", command, {"recovery": table}, data=rows, directory=Path(args.out))
    print(f"wrote {out}", file=sys.stderr)
    return 0
