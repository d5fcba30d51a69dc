"""Whether the compiled kernels are in numba's on-disk cache, and a warm-up that says what it compiles.

A first start on a machine (or after the kernel sources change) compiles every kernel
before anything can run: a couple of minutes on two cores. :func:`explained_warm_up`
prints one line naming the kernels to compile and about how long that takes before it
does, and one line when it is done; when every kernel is cached it prints nothing.
``mpv warm-up``, the node and the test session call it.
"""

from __future__ import annotations

import sys
import time
from typing import IO, Any

COMPILE_S: dict[str, float] = {
    "check_batch": 34.0,
    "broad_phase": 30.0,
    "check_one": 29.0,
    "check_serial": 26.0,
    "drop_backward": 4.0,
    "motions_forward": 4.0,
    "motions_rounds": 24.0,
    "states_check": 21.0,
    "fk_rp": 2.0,
}
"""Compile time of the larger kernels on two idle cores [s]: numba's ``compiler_lock`` timers of one
cold warm-up on a loaded 2-core machine, scaled to the 125 s measured on an idle one (rough: the
progress line's estimate)."""
DEFAULT_COMPILE_S = 0.5
"""Compile time of a kernel not in :data:`COMPILE_S` [s]."""


def _dispatchers() -> dict[str, Any]:
    """The compiled kernels :func:`mpv_planner.kernels.warm_up` calls (those the package imports) by name."""
    from numba.core.registry import CPUDispatcher

    from mpv_planner import kernels

    return {name: d for name, d in sorted(vars(kernels).items()) if isinstance(d, CPUDispatcher)}


def _cached(dispatcher: Any) -> bool:
    """Whether numba's cache holds machine code of ``dispatcher`` for its current source.

    ``FunctionCache._cache_file._load_index()`` is empty when the index file is missing,
    stale (another source stamp) or from another numba version: exactly when the first
    call compiles. It is numba's internal API; when it is absent the kernel counts as
    cached (no progress line rather than a wrong one).
    """
    try:
        return bool(dispatcher._cache._cache_file._load_index())
    except Exception:  # numba internals moved: say nothing rather than guess
        return True


def cold_kernels() -> list[str]:
    """Names of the kernels whose first call in this process will compile (not in numba's cache)."""
    return [name for name, d in _dispatchers().items() if not _cached(d)]


def cache_dir() -> str:
    """Where numba keeps the kernels' machine code (``NUMBA_CACHE_DIR``, else ``__pycache__`` beside them)."""
    d = _dispatchers().get("check_batch")
    try:
        return str(d._cache._cache_path) if d is not None else ""
    except AttributeError:
        return ""


def compile_estimate_s(names: list[str]) -> float:
    """About how long compiling ``names`` takes on two cores [s]."""
    return sum(COMPILE_S.get(n, DEFAULT_COMPILE_S) for n in names)


def progress_line(cold: list[str], prefix: str = "mpv") -> str:
    """The line printed before compiling the kernels ``cold``: what, where, about how long."""
    est = compile_estimate_s(cold)
    return (
        f"{prefix}: compiling {len(cold)} numba kernels ({', '.join(cold)}) into {cache_dir()}: "
        f"about {max(1, round(est / 60))} min ({est:.0f} s on 2 idle cores), once; later starts load them in seconds"
    )


def explained_warm_up(out: IO[str] | None = None, prefix: str = "mpv") -> float:
    """Load every kernel (:func:`mpv_planner.kernels.warm_up`), saying so when it must compile.

    Args:
        out: where the progress lines go (default ``sys.stderr``).
        prefix: who speaks (``mpv``, ``mpv_planner_node`` ...).

    Returns:
        Time spent compiling and loading [s].
    """
    from mpv_planner import kernels

    stream = out if out is not None else sys.stderr
    cold = cold_kernels()
    if cold:
        print(progress_line(cold, prefix), file=stream, flush=True)
    t = time.perf_counter()
    kernels.warm_up()
    dt = time.perf_counter() - t
    if cold:
        print(f"{prefix}: kernels compiled and cached in {dt:.0f} s", file=stream, flush=True)
    return dt
