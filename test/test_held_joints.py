"""Joints outside the planning group held at the values a scenario's start gives them, and moved."""

from dataclasses import replace

import numpy as np
import pytest
import yaml

from mpv_planner.bench.scenario_run import recovery_json, run_scenario
from mpv_planner.collision.checker import CollisionChecker
from mpv_planner.errors import ConfigurationError, ScenarioError, UnknownJointError
from mpv_planner.model.changes import HoldJoints
from mpv_planner.model.cspace import ConfigurationSpace, split_held
from mpv_planner.model.resources import scenario_path
from mpv_planner.model.robot import RobotModel
from mpv_planner.model.scenario import load_scenario
from mpv_planner.model.settings import PlannerSettings
from mpv_planner.planning.planner import MPVPlanner
from mpv_planner.planning.roadmap import UNKNOWN, VALID

PLANAR = """\
name: held
robot: planar_3dof
world_frame: base_link
planning_joints: [joint1, joint2]
start: {joint1: 0.0, joint2: 0.0, joint3: %s}
goal: {joint1: 2.0, joint2: 0.0}
planner: {roadmap: {samples: 100}, ranking: {max_paths: 3}, collision: {resolution: 0.05}}
"""


def _planar(tmp_path, value):
    f = tmp_path / "held.yaml"
    f.write_text(PLANAR % value)
    return load_scenario(f)


def test_a_start_value_of_a_joint_outside_the_planning_group_holds_it(tmp_path):
    setup = _planar(tmp_path, "0.7").setup()
    assert setup.cspace.joint_names == ("joint1", "joint2")
    assert setup.cspace.held_joints() == {"joint3": 0.7}
    assert setup.cspace.to_robot(setup.start)[2] == 0.7


def test_a_held_value_outside_its_limits_names_the_joint_value_and_limits(tmp_path):
    with pytest.raises(
        ScenarioError, match=r"held\.yaml: start: held joint 'joint3' value 3\.0 is outside its limits \[-2\.6, 2\.6\]"
    ):
        _planar(tmp_path, "3.0").setup()


def test_an_unknown_joint_in_the_start_is_still_an_error_naming_it(tmp_path):
    f = tmp_path / "held.yaml"
    f.write_text((PLANAR % "0.1").replace("joint3: 0.1", "joint3: 0.1, wrist9: 0.0"))
    with pytest.raises(ScenarioError, match="unknown joint or group 'wrist9'|unknown joint 'wrist9'"):
        load_scenario(f).setup()


def test_a_mimic_joint_names_the_joint_it_follows():
    robot = RobotModel.from_name("planar_3dof")
    assert split_held(robot, ["joint1"], {"joint1": 0.1, "joint2": 0.2}) == ({"joint1": 0.1}, {"joint2": 0.2})
    panda = load_scenario("panda_locked").load_robot()
    with pytest.raises(UnknownJointError, match="'panda_finger_joint2' mimics 'panda_finger_joint1'"):
        split_held(panda, ["panda_joint1"], {"panda_finger_joint2": 0.01})


def test_a_held_finger_joint_stays_at_its_value_along_every_returned_path(tmp_path):
    data = yaml.safe_load(scenario_path("panda_locked").read_text())
    data["robot"] = str(load_scenario("panda_locked").robot)
    data["srdf"] = str(load_scenario("panda_locked").srdf)
    data["start"]["panda_finger_joint1"] = 0.03
    data["planner"]["roadmap"]["samples"] = 200
    f = tmp_path / "panda_held.yaml"
    f.write_text(yaml.safe_dump(data))
    run = run_scenario(str(f))
    cs = run.planner.cspace
    i = cs.robot_joint_names.index("panda_finger_joint1")
    assert "panda_finger_joint1" not in cs.joint_names
    paths = [*run.planner.ranked_configurations(), run.result.path]
    assert run.result.method != "failed" and len(paths) >= 2
    for path in paths:
        np.testing.assert_array_equal(cs.to_robot(path)[:, i], 0.03)
    # the checker poses the fingers at the held value too
    assert run.planner.checker.cspace.held_joints()["panda_finger_joint1"] == 0.03
    assert recovery_json(run)["held_joints"] == {"panda_finger_joint1": 0.03}


def test_hold_moves_a_held_joint_and_refuses_a_value_outside_its_limits_naming_it():
    robot = RobotModel.from_name("planar_3dof")
    cs = ConfigurationSpace.from_robot(robot, ["joint1", "joint2"])
    version = cs.version
    cs.hold({"joint3": 0.5})
    assert cs.held_joints() == {"joint3": 0.5} and cs.version == version + 1
    assert cs.to_robot(np.zeros(2))[2] == 0.5
    with pytest.raises(
        ConfigurationError, match=r"held joint 'joint3' value 3\.0 is outside its limits \[-2\.6, 2\.6\]"
    ):
        cs.hold({"joint3": 3.0})
    with pytest.raises(ConfigurationError, match="'joint3' must have a finite value"):
        cs.hold({"joint3": float("nan")})
    with pytest.raises(UnknownJointError, match="'joint1' is a planning joint: lock it"):
        cs.hold({"joint1": 0.1})
    with pytest.raises(UnknownJointError, match="wrist9"):
        cs.hold({"wrist9": 0.0})
    assert cs.held_joints() == {"joint3": 0.5}, "a refused hold changes nothing"
    assert cs.copy().held_limits == cs.held_limits == {"joint3": (-2.6, 2.6)}


def test_hold_joints_is_a_change_of_the_cspace_that_every_returned_path_is_checked_for():
    sc = load_scenario("cluttered")
    goal = {"joint1": sc.goal["joint1"], "joint2": 0.0}
    sc = replace(sc, planning_joints=("joint1", "joint2"), goal=goal, changes=())
    setup = sc.setup()
    settings = PlannerSettings.from_dict(
        {"seed": 2, "roadmap": {"samples": 300}, "ranking": {"max_paths": 4}, "collision": {"resolution": 0.05}}
    )
    planner = MPVPlanner(setup.robot, setup.world, setup.cspace, settings)
    planner.rank(setup.start, setup.goal)
    initial = planner.initial_path().copy()
    assert planner.cspace.held_joints() == {"joint3": 0.0}

    def checker_at(value: float) -> CollisionChecker:
        cs = setup.cspace.copy()
        cs.hold({"joint3": value})
        return CollisionChecker(setup.robot, setup.world, cs, settings.collision)

    # a wrist angle at which the ranked path collides while start and goal stay free
    bent = next(
        v
        for v in np.linspace(2.5, -2.5, 41)
        if (c := checker_at(v)).is_valid(setup.start) and c.is_valid(setup.goal) and not c.path_valid(initial)
    )
    planner.apply([HoldJoints((("joint3", float(bent)),))])
    assert planner.cspace.held_joints() == {"joint3": float(bent)}
    assert planner.checker.cspace.held_joints() == {"joint3": float(bent)}
    assert np.all(planner.roadmap.node_mark == UNKNOWN), "every mark was decided with the wrist elsewhere"
    result = planner.recover()
    assert result.method not in ("kept", "failed"), result.reason
    fresh = checker_at(float(bent))
    assert fresh.path_valid(result.path), "valid with the wrist where it is held now"
    np.testing.assert_array_equal(planner.cspace.to_robot(result.path)[:, 2], float(bent))
    planner.apply([HoldJoints((("joint3", 0.0),))])  # back where the ranking held it
    assert np.all(planner.roadmap.node_mark == VALID)
    with pytest.raises(ConfigurationError, match="outside its limits"):
        planner.apply([HoldJoints((("joint3", 9.0),))])
    assert planner.cspace.held_joints() == {"joint3": 0.0}, "a refused change changes nothing"
