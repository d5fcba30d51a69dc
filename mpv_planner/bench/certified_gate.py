"""What the certified gate costs and what it proves: recovery with ``gate="certified"``
against ``gate="sampled"``, interleaved in one process, and every returned path checked
against brute-force FCL (:mod:`mpv_planner.bench.fcl_reference`).

Per scenario and seed the planner ranks once and the change is applied; then both gates
recover from the same state (the roadmap's marks and the reference restored between
them), in alternating order (certified first on odd seeds). Each certified path is
densified at ``r / 16`` and checked with the FCL reference; of each sampled path, the
motions certification does not prove are densified at ``r / 256`` and checked too
(whether the gate's refusals are real contacts that sampling missed).

``python -m mpv_planner.bench.certified_gate --out docs/results`` writes
``certified_gate.json`` (stamped: command, commit, date, CPU).
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
from collections import Counter
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from mpv_planner.bench.fcl_reference import path_contacts
from mpv_planner.bench.stamp import stamp
from mpv_planner.model.resources import SCENARIO_NAMES
from mpv_planner.model.scenario import load_scenario
from mpv_planner.model.settings import GATES
from mpv_planner.planning.planner import MPVPlanner

__all__ = ["gate_rows", "main", "summary"]


def gate_rows(scenarios: Sequence[str], seeds: Sequence[int], fcl_step: float = 1 / 16) -> list[dict[str, Any]]:
    """One row per scenario, seed and gate: method, proof, recovery time [ms], the gate's
    certification time [ms] and motions, the methods it refused; for the certified gate
    the FCL contacts of the path densified at ``fcl_step`` resolutions, for the sampled
    gate its motions that are not certified and their FCL contacts at ``r / 256``.

    Notes:
        Per scenario and seed one ranking and two recoveries, plus O(path length /
        (fcl_step r)) FCL states.
    """
    rows: list[dict[str, Any]] = []
    for seed in seeds:
        for name in scenarios:
            sc = load_scenario(name)
            setup = sc.setup()
            p = MPVPlanner(setup.robot, setup.world, setup.cspace, sc.settings.replace(seed=int(seed)))
            p.rank(setup.start, setup.goal)
            p.apply(list(sc.changes))
            rm = p.roadmap
            assert rm is not None
            marks = (rm.node_mark.copy(), rm.edge_mark.copy())
            reference = None if p.reference is None else p.reference.copy()
            order = GATES if seed % 2 else GATES[::-1]
            for gate in order:
                rm.node_mark[:], rm.edge_mark[:] = marks
                p.reference = None if reference is None else reference.copy()
                p.checker.set_gate(gate)
                r = p.recover(census=False)
                row = {
                    "scenario": name,
                    "seed": int(seed),
                    "gate": gate,
                    "method": r.method,
                    "proof": r.proof,
                    "time_ms": 1e3 * r.time_s,
                    "certify_ms": 1e3 * r.certify_time_s,
                    "certified_motions": r.certified_motions,
                    "gate_rejected": list(r.gate_rejected),
                }
                if gate == "certified" and r.success:
                    row["fcl_contacts"] = path_contacts(p.checker, r.path, fcl_step * p.checker.resolution)
                if gate == "sampled" and r.success:
                    # what the certified gate would have refused, and whether FCL finds contact on it
                    P = r.path
                    bad = np.flatnonzero(~p.checker.certify(P[:-1], P[1:]))
                    row["uncertified_motions"] = int(bad.size)
                    row["uncertified_fcl_contacts"] = sum(
                        path_contacts(p.checker, P[k : k + 2], p.checker.resolution / 256) for k in bad.tolist()
                    )
                rows.append(row)
    return rows


def summary(rows: Sequence[dict[str, Any]]) -> list[dict[str, Any]]:
    """Per scenario and gate: median and worst recovery time [ms] over the seeds (and the
    worst seed), certification time, how often the gate refused a path, and the methods
    that returned."""
    out = []
    for name in dict.fromkeys(r["scenario"] for r in rows):
        for gate in GATES:
            rs = [r for r in rows if r["scenario"] == name and r["gate"] == gate]
            if not rs:
                continue
            worst = max(rs, key=lambda r: r["time_ms"])
            out.append(
                {
                    "scenario": name,
                    "gate": gate,
                    "runs": len(rs),
                    "median_ms": statistics.median(r["time_ms"] for r in rs),
                    "worst_ms": worst["time_ms"],
                    "worst_seed": worst["seed"],
                    "median_certify_ms": statistics.median(r["certify_ms"] for r in rs),
                    "runs_with_a_refusal": sum(bool(r["gate_rejected"]) for r in rs),
                    "refused": dict(Counter(m for r in rs for m in r["gate_rejected"])),
                    "methods": dict(Counter(r["method"] for r in rs)),
                    "fcl_contacts": sum(r.get("fcl_contacts", 0) for r in rs),
                    "uncertified_paths": sum(r.get("uncertified_motions", 0) > 0 for r in rs),
                    "uncertified_paths_in_contact": sum(r.get("uncertified_fcl_contacts", 0) > 0 for r in rs),
                }
            )
    return out


def main(argv: Sequence[str] | None = None) -> int:
    """Run :func:`gate_rows` and write ``certified_gate.json`` under ``--out``."""
    ap = argparse.ArgumentParser(prog="python -m mpv_planner.bench.certified_gate", description=__doc__)
    ap.add_argument("--scenarios", nargs="*", default=list(SCENARIO_NAMES))
    ap.add_argument("--seeds", type=int, default=15, help="seeds 1..N")
    ap.add_argument("--out", default="docs/results")
    a = ap.parse_args(argv)
    command = "python -m mpv_planner.bench.certified_gate " + " ".join(sys.argv[1:] if argv is None else argv)
    stamped = stamp(command.strip())  # before the run: the commit measured
    rows = gate_rows(a.scenarios, range(1, a.seeds + 1))
    data = {"stamp": stamped, "summary": summary(rows), "rows": rows}
    out = Path(a.out) / "certified_gate.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(data, indent=1) + "\n")
    for s in data["summary"]:
        print(json.dumps(s))
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
