"""Tests of mpv_planner.bench.plots: Fig. 6 as a PNG."""

from __future__ import annotations

import struct
from pathlib import Path

from bench_rows import row

from mpv_planner.bench.plots import plot_fig6


def png_size(path: Path) -> tuple[int, int]:
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG signature"
    assert data[12:16] == b"IHDR"
    return struct.unpack(">II", data[16:24])


def test_fig6_png_with_dnf(tmp_path):
    rows = [
        row(seed=1),
        row(seed=2),
        row(planner="AORRTC", success=False),
        row(scenario="pick_and_place"),
        row(scenario="pick_and_place", planner="AORRTC", seed=3),
    ]
    p = plot_fig6(rows, tmp_path / "fig6.png")
    w, h = png_size(p)
    assert w > 500 and h > 300


def test_fig6_png_has_the_execution_time_panel_and_reads_rows_without_it(tmp_path):
    from mpv_planner.bench.plots import FIG6_METRICS

    assert ("trajectory_duration_s", "Execution time (trajectory duration) [s]") in FIG6_METRICS
    old = [{k: v for k, v in row(seed=1).items() if "trajectory" not in k}, row(seed=2)]
    w, h = png_size(plot_fig6(old, tmp_path / "fig6.png"))
    assert w > 500 and h > 300
