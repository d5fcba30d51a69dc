"""Acceptance of the MPV planner on the bundled scenarios."""

import json

import numpy as np
import pytest
from json_contract import RECOVERY_JSON_FIELDS

from mpv_planner.bench.scenario_run import recovery_json, run_scenario
from mpv_planner.collision.checker import CheckerSettings, CollisionChecker
from mpv_planner.model.resources import SCENARIO_NAMES


def _check_run(run, must_break=True):
    p, r = run.planner, run.result
    if must_break:
        assert not run.initial_valid_after_change, "the scenario's change must break the top-ranked path"
    elif run.initial_valid_after_change:
        # valid by sampling: kept, unless the certified gate refused it
        assert r.method == "kept" or "kept" in r.gate_rejected, "a path the change leaves valid is kept"
    assert r.success, r.reason
    half = CollisionChecker(
        p.robot, p.world, p.cspace, CheckerSettings(resolution=p.checker.resolution / 2), allowed=p.checker.allowed
    )
    assert half.path_valid(r.path), "recovery path invalid at half the checker's resolution"
    for joint, value in p.cspace.locked.items():
        np.testing.assert_allclose(r.path[:, p.cspace.index(joint)], value, atol=0)
    np.testing.assert_allclose(r.path[0], p.cspace.constrain(run.setup.start))
    np.testing.assert_allclose(r.path[-1], p.cspace.constrain(run.setup.goal))


@pytest.mark.parametrize("seed", [1, 2])
def test_cluttered_recovers_a_valid_path_with_the_wrist_locked(seed):
    run = run_scenario("cluttered", seed=seed)
    _check_run(run)
    assert run.result.method in ("kept", "local", "ranked", "repaired")
    assert run.rank.ranked_paths >= 10, "Table I: tens of ranked paths on cluttered"


def test_same_seed_gives_the_same_json_path_twice():
    a = recovery_json(run_scenario("cluttered", seed=3))
    b = recovery_json(run_scenario("cluttered", seed=3))
    assert a["path"] == b["path"] and a["initial_path"] == b["initial_path"]
    assert json.loads(json.dumps(a)) == a


def test_recovery_json_has_every_design_field():
    d = recovery_json(run_scenario("cluttered", seed=1))
    assert RECOVERY_JSON_FIELDS <= set(d), RECOVERY_JSON_FIELDS - set(d)
    assert "joint3" not in d["joint_names"] and d["locked"] == {"joint3": 0.0}
    assert all(len(q) == len(d["joint_names"]) for q in d["path"])
    assert all(len(q) == len(d["initial_joint_names"]) for q in d["initial_path"])


@pytest.mark.slow
@pytest.mark.ci
@pytest.mark.parametrize("name", SCENARIO_NAMES)
def test_every_scenario_recovers_on_at_least_14_of_15_seeds(name):
    methods, broken = [], 0
    for seed in range(1, 16):
        run = run_scenario(name, seed=seed)
        # the shortened top-ranked path may miss what the change adds: it is then kept
        _check_run(run, must_break=False)
        broken += not run.initial_valid_after_change
        assert run.rank.ranked_paths > 1
        methods.append(run.result.method)
    good = sum(m in ("kept", "local", "ranked", "repaired") for m in methods)
    assert good >= 14, methods
    assert broken >= 5, f"the change breaks the top-ranked path on {broken} of 15 seeds: {methods}"


def test_recovery_json_times_the_path_with_the_scenarios_trajectory_settings():
    from dataclasses import replace

    from mpv_planner.model.trajectory_settings import TrajectorySettings

    run = run_scenario("cluttered", seed=1)
    default = recovery_json(run)
    stopping = recovery_json(replace(run, scenario=replace(run.scenario, trajectory=TrajectorySettings(0.0))))
    slow = recovery_json(
        replace(run, scenario=replace(run.scenario, trajectory=TrajectorySettings(acceleration_limit=0.5)))
    )
    assert default["path"] == stopping["path"] == slow["path"]
    # stopping at every vertex, or a quarter of the acceleration, takes longer than the defaults' blended motion
    assert stopping["trajectory_duration_s"] > default["trajectory_duration_s"]
    assert slow["trajectory_duration_s"] > default["trajectory_duration_s"]
    assert default["trajectory_vertices"] == stopping["trajectory_vertices"] >= 2
