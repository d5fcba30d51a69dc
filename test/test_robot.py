import numpy as np
import pytest
import yourdfpy

from mpv_planner.errors import MpvError, RobotModelError, UnknownJointError
from mpv_planner.model.resources import ROBOT_NAMES, robot_path
from mpv_planner.model.robot import RobotModel, load_robot

EXPECTED_DOF = {"planar_3dof": 3, "youbot": 10, "pr2": 28}


@pytest.fixture(scope="module", params=ROBOT_NAMES)
def robot(request):
    return RobotModel.from_name(request.param)


def test_bundled_robots_have_the_designed_dof(robot):
    assert robot.dof == EXPECTED_DOF[robot.name]


def test_every_joint_has_a_positive_velocity_limit_and_ordered_limits(robot):
    assert np.all(robot.velocity_limits > 0)
    assert np.all(robot.lower <= robot.upper)


def test_collision_geometry_is_primitive_only(robot):
    assert robot.primitives
    assert {p.shape for p in robot.primitives} <= {"box", "cylinder", "sphere"}


def test_batched_fk_matches_yourdfpy_on_random_configurations(robot):
    urdf = yourdfpy.URDF.load(str(robot_path(robot.name)), build_scene_graph=True, load_meshes=False)
    assert tuple(urdf.actuated_joint_names) == robot.joint_names
    rng = np.random.default_rng(7)
    Q = rng.uniform(robot.lower, robot.upper, size=(12, robot.dof))
    T = robot.fk(Q)
    for b, q in enumerate(Q):
        urdf.update_cfg(q)
        for k, link in enumerate(robot.link_names):
            ref = urdf.get_transform(link, robot.root_link)
            np.testing.assert_allclose(T[b, k], ref, atol=1e-9, err_msg=f"{robot.name} link {link}")


def test_model_loads_from_an_xml_string_like_robot_description(robot):
    again = RobotModel.from_xml(robot.urdf_xml)
    assert again.joint_names == robot.joint_names
    np.testing.assert_allclose(again.fk(np.zeros(robot.dof)), robot.fk(np.zeros(robot.dof)))


def test_allowed_pairs_include_every_adjacent_link_pair(robot):
    from mpv_planner.collision.checker import allowed_pairs

    allowed = allowed_pairs(robot, samples=300)
    assert robot.adjacent_links <= allowed


@pytest.mark.parametrize(
    "xml",
    ["", "<robot", "<robot name='r'></robot>", "not xml at all"],
    ids=["empty", "truncated", "no_links", "garbage"],
)
def test_malformed_urdf_raises_robot_model_error(xml):
    with pytest.raises(RobotModelError):
        RobotModel.from_xml(xml)


def test_mesh_geometry_is_rejected_with_the_link_name():
    xml = (
        "<robot name='m'><link name='a'><collision><geometry><mesh filename='x.stl'/></geometry>"
        "</collision></link></robot>"
    )
    with pytest.raises(RobotModelError, match="link 'a'"):
        RobotModel.from_xml(xml)


def test_missing_velocity_limit_is_rejected():
    xml = """<robot name='m'><link name='a'/><link name='b'/>
      <joint name='j' type='revolute'><parent link='a'/><child link='b'/><axis xyz='0 0 1'/>
      <limit lower='-1' upper='1' effort='1'/></joint></robot>"""
    with pytest.raises(RobotModelError, match="velocity"):
        RobotModel.from_xml(xml)


def test_unknown_joint_lists_the_valid_names():
    robot = RobotModel.from_name("planar_3dof")
    with pytest.raises(UnknownJointError, match="joint1, joint2, joint3"):
        robot.joint_index("elbow")


def test_unknown_robot_name_raises():
    with pytest.raises(MpvError, match="planar_3dof"):
        load_robot("no_such_robot")


def test_xml_with_an_encoding_declaration_loads():
    robot = RobotModel.from_name("planar_3dof")
    xml = (
        '<?xml version="1.0" encoding="utf-8"?>\n' + robot.urdf_xml.split("?>", 1)[-1]
        if robot.urdf_xml.startswith("<?xml")
        else '<?xml version="1.0" encoding="utf-8"?>\n' + robot.urdf_xml
    )
    assert RobotModel.from_xml(xml).joint_names == robot.joint_names
