"""The MoveIt planning-scene and motion-plan-request reader, and ``mpv import-moveit``."""

import math
from pathlib import Path

import numpy as np
import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

from mpv_planner.cli.commands import main
from mpv_planner.errors import ScenarioError
from mpv_planner.model.moveit import (
    matrix_to_rpy,
    moveit_scenario,
    quaternion_matrix,
    read_motion_plan_request,
    read_planning_scene,
    read_yaml,
)
from mpv_planner.model.scenario import load_scenario
from mpv_planner.model.world import rpy_to_matrix

DATA = Path(__file__).parent / "data" / "moveit"
SCENE = DATA / "scene_shapes.yaml"
REQUEST = DATA / "request_planar.yaml"
MBM = Path(__file__).parents[1] / "config" / "motionbenchmaker"


def _by_name(obstacles):
    return {o.name: o for o in obstacles}


def test_scene_reads_boxes_cylinders_and_spheres_with_their_dimensions():
    obs = _by_name(read_planning_scene(read_yaml(SCENE), str(SCENE), "base_link"))
    assert list(obs) == ["post", "rack_0", "rack_1", "ball", "wall"]
    assert obs["post"].shape == "cylinder" and obs["post"].size == (0.05, 0.6)  # [height, radius] -> (r, l)
    assert obs["rack_0"].shape == "box" and obs["rack_0"].size == (0.2, 0.1, 0.05)
    assert obs["rack_1"].shape == "sphere" and obs["rack_1"].size == (0.04,)
    assert obs["ball"].shape == "sphere" and obs["ball"].xyz == pytest.approx((-0.1, -0.7, 0.1))


def test_scene_composes_the_object_pose_with_each_primitive_pose():
    obs = _by_name(read_planning_scene(read_yaml(SCENE), str(SCENE), "base_link"))
    # rack: at (-0.6, 0.2, 0.1) turned 90 degrees about z; its box 0.3 m along its own x
    assert obs["rack_0"].xyz == pytest.approx((-0.6, 0.5, 0.1))
    assert obs["rack_0"].rpy == pytest.approx((0.0, 0.0, math.pi / 2))
    assert obs["rack_1"].xyz == pytest.approx((-0.6, 0.2, 0.3))
    assert obs["wall"].rpy == pytest.approx((0.0, 0.0, math.pi / 4))


def test_scene_is_expressed_in_the_robot_root_by_the_virtual_joint_pose():
    data = read_yaml(SCENE)
    data["robot_state"]["multi_dof_joint_state"]["transforms"] = [
        {"translation": [1.0, 0, 0], "rotation": [0, 0, 0, 1]}
    ]
    obs = _by_name(read_planning_scene(data, "s.yaml", "base_link"))
    assert obs["ball"].xyz == pytest.approx((-1.1, -0.7, 0.1))


@pytest.mark.parametrize(
    "edit,key",
    [
        (lambda o: o.update(meshes=[{"vertices": []}]), r"collision_objects\[0\]\.meshes"),
        (lambda o: o["primitives"][0].update(type="cone"), r"collision_objects\[0\]\.primitives\[0\]\.type"),
        (lambda o: o["primitives"][0].update(dimensions=[0.6]), r"collision_objects\[0\]\.primitives\[0\]\.dimensions"),
        (lambda o: o.update(primitive_poses=[]), r"collision_objects\[0\]: primitives and primitive_poses"),
        (lambda o: o.update(header={"frame_id": "camera"}), r"collision_objects\[0\]\.header\.frame_id"),
        (lambda o: o.update(operation=1), r"collision_objects\[0\]\.operation"),
        (
            lambda o: o["primitive_poses"][0].update(orientation=[0, 0, 0, 0]),
            r"collision_objects\[0\]\.primitive_poses\[0\]\.orientation",
        ),
    ],
    ids=["mesh", "cone", "dimensions", "poses", "frame", "remove", "zero_quaternion"],
)
def test_scene_errors_name_the_file_and_the_key(edit, key):
    data = read_yaml(SCENE)
    edit(data["world"]["collision_objects"][0])
    with pytest.raises(ScenarioError, match=r"bad\.yaml: world\." + key):
        read_planning_scene(data, "bad.yaml", "base_link")


def test_request_reads_the_start_state_and_the_joint_goal():
    req = read_motion_plan_request(read_yaml(REQUEST), str(REQUEST))
    assert req.start == {"joint1": 0.0, "joint2": 0.3, "joint3": -0.4}
    assert req.goal == {"joint1": 2.5, "joint2": -0.3}
    assert req.group == "arm"


def test_request_without_a_joint_goal_is_an_error_naming_the_key():
    data = read_yaml(REQUEST)
    data["goal_constraints"] = [{"position_constraints": [{}]}]
    with pytest.raises(ScenarioError, match=r"r\.yaml: goal_constraints\[0\]\.joint_constraints"):
        read_motion_plan_request(data, "r.yaml")


@settings(max_examples=60, deadline=None)
@given(st.lists(st.floats(-1.0, 1.0), min_size=4, max_size=4).filter(lambda q: np.linalg.norm(q) > 0.1))
def test_quaternion_to_rpy_gives_the_same_rotation(q):
    R = quaternion_matrix(q)
    np.testing.assert_allclose(rpy_to_matrix(matrix_to_rpy(R)), R, atol=1e-7)


def test_scenario_plans_the_goal_joints_and_holds_the_others(tmp_path):
    data = moveit_scenario(SCENE, REQUEST, "cluttered", last_as_change=True)
    assert data["planning_joints"] == ["joint1", "joint2"]
    assert data["start"] == {"joint1": 0.0, "joint2": 0.3, "joint3": -0.4}
    assert [o["name"] for o in data["obstacles"]] == ["post", "rack_0", "rack_1", "ball"]
    assert data["changes"] == [{"add_obstacle": read_planning_scene(read_yaml(SCENE), "s", "")[-1].to_dict()}]
    f = tmp_path / "s.yaml"
    f.write_text(yaml.safe_dump(data))
    setup = load_scenario(f).setup()
    assert setup.cspace.joint_names == ("joint1", "joint2")
    assert setup.cspace.held_joints() == {"joint3": -0.4}


def test_import_moveit_writes_a_scenario_that_loads(tmp_path, capsys):
    out = tmp_path / "imported.yaml"
    assert main(["import-moveit", str(SCENE), str(REQUEST), "--robot", "cluttered", "-o", str(out)]) == 0
    assert "held joint3 = -0.4" in capsys.readouterr().out
    sc = load_scenario(out)
    assert len(sc.obstacles) == 5 and not sc.changes


def test_import_moveit_reports_a_bad_file_with_status_2(tmp_path, capsys):
    bad = tmp_path / "scene.yaml"
    bad.write_text("world: {}\n")
    assert main(["import-moveit", str(bad), str(REQUEST), "--robot", "cluttered", "-o", str(tmp_path / "x.yaml")]) == 2
    assert "scene.yaml: missing key 'world.collision_objects'" in capsys.readouterr().err


def test_motionbenchmaker_panda_fingers_outside_this_urdf_are_an_error_unless_clipped():
    scene, request = MBM / "panda" / "box" / "scene0001.yaml", MBM / "panda" / "box" / "request0001.yaml"
    with pytest.raises(ScenarioError, match=r"'panda_finger_joint1' value 0.065 is outside its limits \[0.0, 0.04\]"):
        moveit_scenario(scene, request, "panda_locked")
    data = moveit_scenario(scene, request, "panda_locked", held="clip")
    assert data["start"]["panda_finger_joint1"] == 0.04 and "panda_finger_joint2" not in data["start"]
    assert len(data["obstacles"]) == 7 and data["planning_joints"] == [f"panda_joint{i}" for i in range(1, 8)]
