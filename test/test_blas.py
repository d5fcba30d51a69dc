import pytest
from threadpoolctl import threadpool_info, threadpool_limits

from mpv_planner.blas import limit_blas_threads


def _blas_threads() -> list[int]:
    return [i["num_threads"] for i in threadpool_info() if i["user_api"] == "blas"]


def test_limit_blas_threads_leaves_one_thread_in_every_blas_library():
    before = threadpool_info()
    try:
        limit_blas_threads()
        assert _blas_threads() and all(n == 1 for n in _blas_threads())
    finally:
        threadpool_limits(limits={i["prefix"]: i["num_threads"] for i in before})


@pytest.mark.parametrize("bad", [0, -1, 1.5, True])
def test_limit_blas_threads_rejects_a_non_positive_or_non_integer_count(bad):
    with pytest.raises(ValueError, match="positive integer"):
        limit_blas_threads(bad)
