"""mpv bench --ab: this tree against another checkout, in two worker processes."""

from __future__ import annotations

from pathlib import Path

import pytest

from mpv_planner.bench.ab import ab_benchmark, ab_table
from mpv_planner.errors import MpvError

ROOT = Path(__file__).resolve().parents[1]


def test_a_directory_that_is_no_checkout_is_refused_naming_it(tmp_path):
    with pytest.raises(MpvError, match=rf"{tmp_path} is not a checkout of mpv_planner"):
        ab_benchmark(tmp_path, ["cluttered"], [1], 1)


@pytest.mark.slow
def test_the_tree_against_itself_returns_the_same_path_on_every_seed():
    rows = ab_benchmark(ROOT, ["cluttered"], [1, 2], 2)
    assert [r["same_path"] for r in rows] == [2]
    assert all(r["this_s"] > 0 and r["other_s"] > 0 for r in rows)
    assert "cluttered" in ab_table(rows, str(ROOT)).markdown()
