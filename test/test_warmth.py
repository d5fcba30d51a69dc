"""The kernels' warm-up tells a cold cache from a warm one and says what it compiles."""

from __future__ import annotations

import io
import os
import subprocess
import sys
from pathlib import Path

from mpv_planner.kernels import warmth

REPO = Path(__file__).resolve().parent.parent


def test_a_warm_cache_has_no_cold_kernel_and_the_warm_up_prints_nothing():
    # conftest warmed the kernels up: every one is cached now
    assert warmth.cold_kernels() == []
    out = io.StringIO()
    warmth.explained_warm_up(out=out)
    assert out.getvalue() == ""


def test_an_empty_cache_directory_makes_every_kernel_cold(tmp_path):
    env = {**os.environ, "NUMBA_CACHE_DIR": str(tmp_path), "PYTHONPATH": str(REPO)}
    code = "from mpv_planner.kernels import warmth; print(','.join(warmth.cold_kernels())); print(warmth.cache_dir())"
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True).stdout
    cold, where = out.strip().splitlines()
    assert set(cold.split(",")) == set(warmth._dispatchers()), "nothing compiled there: every kernel is cold"
    assert where.startswith(str(tmp_path))


def test_the_progress_line_names_the_kernels_where_they_go_and_about_how_long():
    line = warmth.progress_line(["check_batch", "fk_rp"], prefix="mpv")
    assert line.startswith("mpv: compiling 2 numba kernels (check_batch, fk_rp) into ")
    assert warmth.cache_dir() in line
    expected = warmth.COMPILE_S["check_batch"] + warmth.COMPILE_S["fk_rp"]
    assert f"({expected:.0f} s on 2 idle cores)" in line
