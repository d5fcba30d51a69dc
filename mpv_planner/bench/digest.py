"""Digests of the paths the planner returns, to show that a change of code keeps them.

``mpv bench --digest FILE`` ranks and recovers every bundled scenario on seeds
``1..--runs`` and writes one JSON object per (scenario, seed): the recovery's method,
reason, vertex count and cost, and SHA-256 digests of the bytes of the returned path,
the top-ranked initial path and every ranked path. Two trees give the same file exactly
when their returned paths are bit-identical; ``mpv bench --digest-compare A B`` says
which rows differ. Timing fields are left out on purpose: they differ run to run.
"""

from __future__ import annotations

import hashlib
import json
import multiprocessing
import sys
from collections.abc import Sequence
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Any

import numpy as np

from mpv_planner.bench.stamp import stamp


def _sha(a: np.ndarray) -> str:
    return hashlib.sha256(np.ascontiguousarray(a, dtype=np.float64).tobytes()).hexdigest()


def digest_row(scenario: str, seed: int) -> dict[str, Any]:
    """Rank, apply the changes and recover ``scenario`` at ``seed``; digest what came back."""
    from mpv_planner.bench.scenario_run import run_scenario

    run = run_scenario(scenario, seed=seed)
    res = run.result
    ranked = [_sha(p) for p in run.planner.ranked_configurations()]
    return {
        "scenario": scenario,
        "seed": int(seed),
        "method": res.method,
        "reason": res.reason,
        "nodes": int(res.nodes),
        "cost": float(res.cost).hex(),
        "path": _sha(res.path),
        "initial_path": _sha(run.initial_path),
        "ranked": ranked,
    }


def _job(args: tuple[str, int]) -> dict[str, Any]:
    from mpv_planner import kernels
    from mpv_planner.blas import limit_blas_threads

    limit_blas_threads()
    kernels.warm_up()
    return digest_row(*args)


def write_digest(
    out: str | Path, scenarios: Sequence[str], seeds: Sequence[int], jobs: int = 1, command: str | None = None
) -> list[dict]:
    """Digest every (scenario, seed) pair into ``out`` (JSON lines, after a stamp line)."""
    pairs = [(s, int(k)) for s in scenarios for k in seeds]
    if jobs > 1:
        # spawn, not fork: the parent has loaded OpenMP (numba's threading layer)
        with ProcessPoolExecutor(max_workers=jobs, mp_context=multiprocessing.get_context("spawn")) as ex:
            rows = list(ex.map(_job, pairs))
    else:
        rows = [_job(p) for p in pairs]
    path = Path(out)
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("w") as f:
        f.write(json.dumps({"stamp": stamp(command or f"mpv bench --digest {out}")}) + "\n")
        for r in rows:
            f.write(json.dumps(r, sort_keys=True) + "\n")
    return rows


def read_digest(path: str | Path) -> dict[tuple[str, int], dict]:
    """The rows of a digest file, keyed by (scenario, seed)."""
    rows: dict[tuple[str, int], dict] = {}
    for line in Path(path).read_text().splitlines():
        obj = json.loads(line)
        if "stamp" in obj:
            continue
        rows[(obj["scenario"], int(obj["seed"]))] = obj
    return rows


def compare_digests(a: str | Path, b: str | Path) -> list[str]:
    """Lines naming each (scenario, seed) whose rows differ, or that only one file has."""
    ra, rb = read_digest(a), read_digest(b)
    out = []
    for key in sorted(set(ra) | set(rb)):
        if key not in ra or key not in rb:
            out.append(f"{key[0]} seed {key[1]}: only in {'b' if key not in ra else 'a'}")
        elif ra[key] != rb[key]:
            fields = sorted(k for k in set(ra[key]) | set(rb[key]) if ra[key].get(k) != rb[key].get(k))
            out.append(f"{key[0]} seed {key[1]}: {', '.join(fields)} differ")
    return out


def main_compare(a: str, b: str) -> int:
    """Print the differing rows of two digest files; exit status 1 when any differ."""
    diff = compare_digests(a, b)
    n = len(read_digest(a))
    for line in diff:
        print(line)
    print(f"{n - len(diff)} of {n} rows identical", file=sys.stderr)
    return 1 if diff else 0
