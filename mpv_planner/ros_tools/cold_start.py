"""``python -m mpv_planner.ros_tools.cold_start``: time from starting the node process to its services.

Starts ``mpv_planner_node`` (scenario ``cluttered``) in a process of its own on a ROS
domain of its own and measures the time until ``~/rank`` is discovered. The node loads
(or, from a cold numba cache, compiles) every kernel before it creates its services, so
from an empty cache nearly all of that time is the compile. Whether the cache was cold
is asked of numba (:func:`mpv_planner.kernels.warmth.cold_kernels`) in the node's
environment before the node starts.

``--cold`` gives the node an empty temporary ``NUMBA_CACHE_DIR`` (this checkout's cache
is left as it is, for whoever else uses it), then starts it a second time on the cache
the first start filled: a cold and a warm start. ``--out DIR`` writes the figures, judged
against :data:`COLD_START_TARGET_S`, as the stamped artefact ``DIR/cold_start_report.json``::

    python -m mpv_planner.ros_tools.cold_start --cold --out docs/results

The node process gets this process's environment (``LD_LIBRARY_PATH``, the ROS wheels'
bootstrapper, ``PYTHONPATH`` with this checkout first), as
:class:`~mpv_planner.ros_tools.soak_client.NodeProcess` starts it.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import random
import subprocess
import sys
import tempfile
import time
from collections.abc import Sequence
from dataclasses import asdict, dataclass
from pathlib import Path

from mpv_planner.bench.artefacts import Table, write_artefact

COLD_START_TARGET_S = 45.0
"""Target of the time from starting the node process to ``~/rank`` discovered [s]."""

_PROBE_CACHE = (
    "import json; from mpv_planner.kernels.warmth import cache_dir, cold_kernels; "
    "print(json.dumps([cold_kernels(), cache_dir()]))"
)
"""What a child Python prints: the kernels numba's cache lacks, and where that cache is (in its environment)."""


@dataclass(frozen=True)
class StartTime:
    """One start of the node process."""

    seconds: float
    """Node process started to ``~/rank`` discovered [s]; NaN when the node exited or timed out first."""
    cold_kernels: tuple[str, ...]
    """Kernels not in numba's cache when the node started (those it compiled)."""
    cache_dir: str
    """Where the node's numba cache is."""

    @property
    def cold(self) -> bool:
        """Whether the node had kernels to compile."""
        return bool(self.cold_kernels)


def cache_state(env: dict[str, str]) -> tuple[tuple[str, ...], str]:
    """The kernels numba's cache lacks, and the cache's directory, in the environment ``env``.

    Asked of a child Python, because numba reads ``NUMBA_CACHE_DIR`` once, at its import.
    """
    out = subprocess.run(
        [sys.executable, "-c", _PROBE_CACHE], env=env, capture_output=True, text=True, timeout=300, check=True
    )
    cold, where = json.loads(out.stdout.strip().splitlines()[-1])
    return tuple(cold), str(where)


def measure_start(numba_cache_dir: str | None = None, timeout_s: float = 900.0) -> tuple[StartTime, str]:
    """Start the node once, wait for ``~/rank``, stop it.

    Args:
        numba_cache_dir: ``NUMBA_CACHE_DIR`` of the node (None: this process's environment).
        timeout_s: longest wait for the service [s].

    Returns:
        The start's figures, and the node's output.
    """
    import rclpy
    from std_srvs.srv import Trigger

    from mpv_planner.ros_tools.soak_client import NodeProcess

    # a fresh domain per start: a stopped node's service must not be found by the next probe
    domain = random.randint(101, 215)
    env = {"ROS_DOMAIN_ID": str(domain)}
    if numba_cache_dir is not None:
        env["NUMBA_CACHE_DIR"] = numba_cache_dir
    with tempfile.TemporaryDirectory(prefix="mpv_cold_") as tmp:
        node = NodeProcess("mpv_cold", {"scenario": "cluttered"}, Path(tmp) / "node.log", env)
        cold, where = cache_state(node.env)
        context = rclpy.Context()
        rclpy.init(context=context, args=[], domain_id=domain)
        probe = rclpy.create_node("mpv_cold_probe", context=context)
        rank = probe.create_client(Trigger, "/mpv_cold/rank")
        seconds = math.nan
        node.start()
        try:
            while not rank.wait_for_service(timeout_sec=0.5):
                if (node.proc is not None and node.proc.poll() is not None) or (
                    time.perf_counter() - node.started > timeout_s
                ):
                    break
            else:
                seconds = time.perf_counter() - node.started
        finally:
            node.stop()
            probe.destroy_node()
            rclpy.try_shutdown(context=context)
        return StartTime(seconds, cold, where), node.output()


def cold_start_table(starts: Sequence[StartTime], target_s: float = COLD_START_TARGET_S) -> Table:
    """One row per start: whether the cache was cold, the time, judged against ``target_s``."""
    rows = []
    for s in starts:
        cache = f"cold: {len(s.cold_kernels)} kernels compiled" if s.cold else "warm: every kernel cached"
        ok = math.isfinite(s.seconds) and s.seconds <= target_s
        took = f"{s.seconds:.1f} s" if math.isfinite(s.seconds) else "did not come up"
        rows.append(["cold" if s.cold else "warm", cache, f"{took} {'ok' if ok else 'MISS'}", f"≤ {target_s:g} s"])
    note = (
        "Scenario `cluttered`; the node loads or compiles every numba kernel before it creates its services, so "
        "a cold start is nearly all compile. A cold start has an empty `NUMBA_CACHE_DIR`; the warm start after "
        "it runs on the cache that cold start filled."
    )
    return Table(("start", "numba cache", "node process started → `~/rank` discovered", "target"), rows, note)


def write_cold_start_report(starts: Sequence[StartTime], command: str, directory: Path | None = None) -> Path:
    """Write the artefact ``cold_start_report`` (the table and every start's figures), stamped for ``command``.

    Returns:
        The path written (``<directory>/cold_start_report.json``).
    """
    data = {"starts": [asdict(s) for s in starts], "target_s": COLD_START_TARGET_S}
    return write_artefact("cold_start_report", command, {"starts": cold_start_table(starts)}, data, directory)


def main(argv: Sequence[str] | None = None) -> int:
    """Measure the start (or, with ``--cold``, a cold and then a warm one), print the table, write the artefact.

    Returns:
        0 when the node came up every time, 1 when it exited or timed out first.
    """
    p = argparse.ArgumentParser(prog="python -m mpv_planner.ros_tools.cold_start", description=__doc__.splitlines()[0])
    p.add_argument(
        "--cold",
        action="store_true",
        help="start on an empty temporary NUMBA_CACHE_DIR (this checkout's cache untouched), then once more on it warm",
    )
    p.add_argument("--out", default=None, metavar="DIR", help="write the stamped artefact DIR/cold_start_report.json")
    p.add_argument(
        "--timeout", type=float, default=900.0, help="longest wait for the node's services [s] (default 900)"
    )
    args = p.parse_args(argv)
    os.environ.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    starts: list[StartTime] = []
    with tempfile.TemporaryDirectory(prefix="mpv_cold_numba_") as cache:
        for where in [cache, cache] if args.cold else [None]:
            start, output = measure_start(where, args.timeout)
            starts.append(start)
            print(output[-1500:], file=sys.stderr)
            if not math.isfinite(start.seconds):
                print("the node did not come up (its output is above)", file=sys.stderr)
                break
    print(cold_start_table(starts).markdown())
    if args.out:
        argv_ = list(sys.argv[1:] if argv is None else argv)
        command = " ".join(["python -m mpv_planner.ros_tools.cold_start", *argv_])
        print(f"wrote {write_cold_start_report(starts, command, Path(args.out))}", file=sys.stderr)
    return 0 if all(math.isfinite(s.seconds) for s in starts) else 1


if __name__ == "__main__":
    sys.exit(main())
