"""The paths recovery returns stay what they were: a change of code that does not change
the algorithm keeps every returned path bit for bit.

``test/data/returned_paths.jsonl`` holds the digests (``mpv bench --digest``,
:mod:`mpv_planner.bench.digest`) of every bundled scenario on seeds 1-3: the returned
path's bytes, its method, vertex count and cost, the initial path and every ranked path.
A change that changes the algorithm on purpose writes the file again with the command
in its first line and says so in its commit; a change meant to keep the paths must
leave this test passing. Rows whose result a clock decides are left out: a ``fallback``
path (the complete planner runs against its time budget) and the scenarios whose local
repair asks the planner for a detour within its 0.2 s (``cluttered_bulkhead``).
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from mpv_planner.bench.digest import digest_row

_FILE = Path(__file__).parent / "data" / "returned_paths.jsonl"
_FIELDS = ("method", "nodes", "cost", "path", "initial_path", "ranked")
"""What must not change (the reason's wording may)."""
_CLOCKED = {"cluttered_bulkhead"}
"""Scenarios whose returned path depends on a planned detour's time budget."""
_PAPER = ("cluttered", "pick_and_place", "object_displacement")


def _rows() -> list[dict]:
    lines = _FILE.read_text().splitlines()
    return [r for r in map(json.loads, lines[1:]) if r["method"] != "fallback" and r["scenario"] not in _CLOCKED]


def _compare(row: dict) -> None:
    got = digest_row(row["scenario"], row["seed"])
    changed = [f for f in _FIELDS if got[f] != row[f]]
    assert not changed, f"{row['scenario']} seed {row['seed']}: {changed} changed ({got['method']}: {got['reason']})"


def test_the_digest_file_names_the_command_that_wrote_it_and_covers_every_bundled_scenario():
    from mpv_planner.model.resources import EXTRA_SCENARIO_NAMES, SCENARIO_NAMES

    lines = _FILE.read_text().splitlines()
    assert json.loads(lines[0])["stamp"]["command"].startswith("mpv bench --digest")
    recorded = {json.loads(line)["scenario"] for line in lines[1:]}
    assert set(SCENARIO_NAMES) | set(EXTRA_SCENARIO_NAMES) <= recorded


@pytest.mark.parametrize(
    "row", [r for r in _rows() if r["scenario"] in _PAPER], ids=lambda r: f"{r['scenario']}-{r['seed']}"
)
def test_the_paper_scenarios_return_the_recorded_paths(row):
    _compare(row)


@pytest.mark.slow
@pytest.mark.parametrize(
    "row", [r for r in _rows() if r["scenario"] not in _PAPER], ids=lambda r: f"{r['scenario']}-{r['seed']}"
)
def test_every_other_bundled_scenario_returns_the_recorded_paths(row):
    _compare(row)
