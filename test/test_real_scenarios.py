"""The scenarios of the example-robot-data robots load, their starts and goals are
valid, and their URDFs load as ``robot_description`` XML with package:// URIs."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from real_robots import URDFS, real_robot, require_example_robot_data

from mpv_planner.bench.scenario_run import run_scenario
from mpv_planner.collision.checker import CollisionChecker
from mpv_planner.model.robot import RobotModel
from mpv_planner.model.scenario import load_scenario
from mpv_planner.model.uris import find_package

CONFIG = Path(__file__).resolve().parents[1] / "config"
SCENARIOS = {
    "panda_locked": ("panda", 7),
    "ur5_range_cut": ("ur5", 6),
    "pr2_displacement": ("pr2", 18),
    "baxter_arm_locked": ("baxter", 17),
}


@pytest.mark.parametrize("name", SCENARIOS)
def test_real_robot_scenarios_have_valid_start_and_goal_and_a_blocked_straight_motion(name):
    require_example_robot_data()
    sc = load_scenario(CONFIG / f"{name}.yaml")
    st = sc.setup()
    robot, dof = SCENARIOS[name]
    assert st.robot.name == robot and st.cspace.dim == dof and st.robot.has_meshes
    chk = CollisionChecker(st.robot, st.world, st.cspace, sc.settings.collision)
    assert chk.is_valid(st.start) and chk.is_valid(st.goal)
    assert not chk.motion_valid(st.start, st.goal)


def test_panda_scenario_plans_for_the_srdf_group_arm():
    require_example_robot_data()
    sc = load_scenario(CONFIG / "panda_locked.yaml")
    assert sc.planning_joints == ("arm",)
    assert sc.setup().cspace.joint_names == tuple(f"panda_joint{i}" for i in range(1, 8))


def test_panda_scenario_recovers_with_a_valid_path_after_the_lock_and_the_new_box():
    require_example_robot_data()
    run = run_scenario(str(CONFIG / "panda_locked.yaml"))
    assert run.result.method != "failed"
    assert run.planner.checker.path_valid(run.result.path)


@pytest.mark.parametrize("name", URDFS)
def test_robot_description_xml_with_package_uris_loads_through_ament_prefix_path(name, monkeypatch):
    robot = real_robot(name)
    prefix = find_package("example-robot-data").parent.parent
    monkeypatch.setenv("AMENT_PREFIX_PATH", str(prefix))
    xml = Path(robot.source).read_text()
    again = RobotModel.from_xml(xml)
    assert again.joint_names == robot.joint_names and len(again.primitives) == len(robot.primitives)
    q = np.random.default_rng(1).uniform(robot.lower, robot.upper)
    np.testing.assert_allclose(again.fk(q), robot.fk(q))
    # a search path of its own also serves, ahead of the environment
    viaparam = RobotModel.from_xml(xml, package_paths=[str(prefix / "share")])
    assert viaparam.digest == again.digest


def test_a_robot_description_without_srdf_gets_the_scenarios_srdf():
    require_example_robot_data()
    sc = load_scenario(CONFIG / "panda_locked.yaml")
    given = RobotModel.from_xml(Path(sc.urdf_path).read_text())
    assert given.srdf is None
    st = sc.setup(robot=given)
    assert st.robot.srdf is not None and "arm" in st.robot.srdf.groups
    assert st.cspace.joint_names == tuple(f"panda_joint{i}" for i in range(1, 8))


def test_real_robot_scenarios_are_bundled_names_and_load_by_name():
    from mpv_planner.model.resources import REAL_ROBOT_SCENARIO_NAMES, scenario_path
    from mpv_planner.model.scenario import load_scenario

    for name in REAL_ROBOT_SCENARIO_NAMES:
        assert scenario_path(name).is_file()
        assert load_scenario(name).name == name
