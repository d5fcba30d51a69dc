"""One BLAS thread for the planner's process.

Everything the planner multiplies is small: 3x3 rotations, batches of a few hundred
states. OpenBLAS then spends more on handing work to its threads, and on their
spinning against our own threads and DDS on a small machine, than it saves. Measured
on this 2-core machine (``mpv demo --ros pick_and_place``): the lock message's
recovery took 22 ms with OpenBLAS's default 2 threads and 14.5 ms with one.

The console scripts (``mpv``, ``mpv_planner_node``) call :func:`limit_blas_threads`;
a program that embeds the planner may call it too.
"""

from __future__ import annotations

from threadpoolctl import threadpool_limits

_limiter = None


def limit_blas_threads(threads: int = 1) -> None:
    """Limit BLAS libraries loaded into this process to ``threads`` threads (process-wide).

    Args:
        threads: BLAS threads, at least 1.

    Raises:
        ValueError: ``threads`` < 1.
    """
    global _limiter
    if isinstance(threads, bool) or not isinstance(threads, int) or threads < 1:
        raise ValueError(f"threads must be a positive integer, got {threads!r}")
    import numpy  # noqa: F401  (loads numpy's BLAS, so that there is something to limit)

    _limiter = threadpool_limits(limits=threads, user_api="blas")
