"""The worker process of ``mpv bench --ab``: recovers scenarios on request, in one tree.

Run as a script (``python ab_worker.py``) with the tree under test first on
``PYTHONPATH``, so that it imports that tree's ``mpv_planner`` and nothing of the tree
that started it. It uses only what every tree of the project offers: the scenario runner
(``mpv_planner.bench.scenario_run`` or, in older trees, ``mpv_planner.cli.demo``), the
planner's roadmap marks, its reference and ``recover``.

Protocol: one JSON request per line on stdin; one JSON answer per request on stdout,
on a line that starts with :data:`TAG` (anything else the planner prints is ignored).

* ``{"op": "setup", "scenario": NAME, "seed": K}``: rank, apply the changes, recover once
  (not timed);
* ``{"op": "recover"}``: one recovery from unknown roadmap marks and the path the robot
  followed before the change, timed around ``recover`` alone (in a tree whose roadmap
  keeps a validity ledger, without the record of the path the setup's recovery
  returned: what the timed recoveries know is what the change left);
* ``{"op": "quit"}``.
"""

from __future__ import annotations

import hashlib
import json
import sys
import time
from typing import Any

TAG = "@@mpv-ab "
"""Prefix of the worker's answer lines."""


def _runner() -> Any:
    try:
        from mpv_planner.bench.scenario_run import run_scenario
    except ImportError:  # trees before the runner left cli/
        from mpv_planner.cli.demo import run_scenario  # type: ignore[no-redef]
    return run_scenario


def _answer(obj: dict[str, Any]) -> None:
    sys.stdout.write(TAG + json.dumps(obj) + "\n")
    sys.stdout.flush()


def _forget(planner: Any, success: bool) -> None:
    """Drop the record of the path a successful recovery returned (the newest of the
    roadmap's validity ledger, in trees that keep one): every timed recovery starts from
    what the change left, not from what an earlier recovery of the same query learned."""
    ledger = getattr(planner.roadmap, "ledger", None)
    if ledger is not None and success and ledger.paths:
        ledger.paths.pop()


def main() -> int:
    """Serve requests until ``quit`` or the end of stdin."""
    import numpy as np

    import mpv_planner

    try:
        from mpv_planner import kernels

        kernels.warm_up()
    except (ImportError, AttributeError):
        pass
    run_scenario = _runner()
    state: dict[str, Any] = {}
    _answer({"ready": True, "module": mpv_planner.__file__})
    for line in sys.stdin:
        req = json.loads(line)
        op = req.get("op")
        try:
            if op == "quit":
                _answer({"ok": True})
                return 0
            if op == "setup":
                run = run_scenario(req["scenario"], seed=int(req["seed"]), census=False)
                _forget(run.planner, run.result.success)
                state["planner"] = run.planner
                state["reference"] = np.array(run.initial_path, dtype=float, copy=True)
                _answer({"ok": True})
            elif op == "recover":
                p = state["planner"]
                p.roadmap.reset_marks(valid=False)
                p.reference = state["reference"].copy()
                t0 = time.perf_counter()
                res = p.recover(census=False)
                dt = time.perf_counter() - t0
                _forget(p, res.success)
                digest = hashlib.sha256(np.ascontiguousarray(res.path, dtype=np.float64).tobytes()).hexdigest()
                _answer({"ok": True, "time_s": dt, "method": res.method, "path": digest})
            else:
                _answer({"ok": False, "error": f"unknown op {op!r}"})
        except Exception as e:  # the parent reports it, naming the tree and the request
            _answer({"ok": False, "error": f"{type(e).__name__}: {e}"})
    return 0


if __name__ == "__main__":
    sys.exit(main())
