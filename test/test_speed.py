"""Tests of mpv_planner.bench.speed: the speed benchmark's figures and its half-resolution check."""

from __future__ import annotations

import argparse
import json
import math

import numpy as np
import pytest

from mpv_planner.bench.speed import (
    SPEED_TARGETS,
    _valid_at_half_resolution,
    print_speed,
    speed_benchmark,
    speed_markdown,
)
from mpv_planner.collision.checker import CheckerSettings, CollisionChecker
from mpv_planner.errors import ScenarioError
from mpv_planner.model.cspace import ConfigurationSpace
from mpv_planner.model.robot import RobotModel
from mpv_planner.model.world import Obstacle, World


def test_speed_benchmark_quick(tmp_path, capsys):
    d = speed_benchmark(
        argparse.Namespace(scenario="cluttered", runs=1, samples=300, time_limit=2.0, repeats=2, out=str(tmp_path))
    )
    (s,) = d["scenarios"]
    assert s["scenario"] == "cluttered" and s["seeds"] == [1] and not s["errors"]
    for k in (
        "replan_ratio",
        "validate_ratio",
        "recovery_s",
        "replan_s",
        "validate_s",
        "states_per_s",
        "validate_fine_s",
        "validate_fine_ratio",
        "certify_s",
        "certify_ratio",
    ):
        assert math.isfinite(s[k]) and s[k] > 0, k
    assert d["targets"] == SPEED_TARGETS
    # every timed recovery starts from the path followed before the change, which the change breaks
    # (a recovery from the first recovery's own path would be "kept")
    assert "kept" not in s["methods"], s["methods"]
    assert (tmp_path / "speed.md").read_text().startswith("# MPV speed benchmark")
    data = json.loads((tmp_path / "speed.json").read_text())
    assert data["scenarios"][0]["replan_ratio"] == pytest.approx(s["replan_ratio"])
    print_speed(d)
    assert "Re-plan / recovery" in capsys.readouterr().out


def test_half_resolution_validation_rejects_a_path_whose_midpoint_collides():
    # a thin wall that a coarse step jumps over but its midpoint hits
    robot = RobotModel.from_name("planar_3dof")
    cs = ConfigurationSpace.from_robot(robot)
    wall = Obstacle("wall", "box", (0.02, 0.2, 1.0), (0.0, 0.9, 0.3))
    checker = CollisionChecker(
        robot, World.from_obstacles([wall], frame=robot.root_link), cs, CheckerSettings(resolution=1.0)
    )
    a, b = np.array([1.1, 0.0, 0.0]), np.array([2.04, 0.0, 0.0])  # one step; its midpoint points along +y
    path = np.stack([a, b])
    assert checker.path_valid(path), "the coarse check misses the wall"
    assert not _valid_at_half_resolution(checker, path)
    clear = np.stack([a, np.array([0.3, 0.0, 0.0])])
    assert _valid_at_half_resolution(checker, clear)


def test_speed_benchmark_rejects_an_unknown_scenario_before_timing(tmp_path):
    with pytest.raises(ScenarioError, match="no_such_scenario"):
        speed_benchmark(argparse.Namespace(scenario="no_such_scenario", runs=1, samples=300, time_limit=1.0, out=None))


def test_speed_markdown_gives_median_and_worst_seed_of_every_ratio_and_the_callback_note():
    s = {
        "scenario": "cluttered",
        "recovery_s": 0.01,
        "replan_s": 0.5,
        "validate_s": 0.004,
        "validate_fine_s": 0.008,
        "replan_ratio": 50.0,
        "replan_ratio_min": 8.0,
        "validate_ratio": 2.5,
        "validate_ratio_max": 3.5,
        "validate_fine_ratio": 1.25,
        "validate_fine_ratio_max": 1.5,
        "certify_s": 0.004,
        "certify_ratio": 2.0,
        "certify_ratio_max": 4.0,
        "states_per_s": 1e5,
        "replan_solved": 3,
        "replan_tries": 3,
        "methods": ["ranked"],
        "errors": [],
    }
    md = speed_markdown(
        {
            "scenarios": [s],
            "targets": SPEED_TARGETS,
            "settings": {"runs": 3, "repeats": 1, "time_limit_s": 1.0, "samples": None},
        }
    )
    line = next(x for x in md.splitlines() if x.startswith("| Cluttered"))
    assert "50.0× median ok, 8.0× worst seed MISS" in line
    assert "2.5× median ok, 3.5× worst seed MISS" in line
    assert "1.2× median ok, 1.5× worst seed ok" in line
    assert "2.0× median ok, 4.0× worst seed MISS" in line
    assert "Re-plan / recovery †" in md
    assert "checks states one at a time through Python callbacks" in md and "recovery batches compiled" in md
