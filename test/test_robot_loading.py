"""Loading URDFs as users have them: package:// and file:// URIs, relative paths, STL /
OBJ / DAE meshes with scale, mimic joints, SRDF groups and disabled pairs, the generated
allowed-collision matrix, and clear errors for missing meshes."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import trimesh

from mpv_planner.collision import acm
from mpv_planner.errors import RobotModelError, UnknownJointError
from mpv_planner.model.robot import RobotModel, load_robot
from mpv_planner.model.uris import find_package, resolve_uri


def _arm_xml(mesh_uri: str, scale: str = "1 1 1", mimic: str = "") -> str:
    return f"""<?xml version="1.0" encoding="utf-8"?>
<robot name="mesh_arm">
  <link name="base"><collision><geometry><box size="0.2 0.2 0.1"/></geometry></collision></link>
  <link name="upper"><collision><origin xyz="0 0 0.25"/>
    <geometry><mesh filename="{mesh_uri}" scale="{scale}"/></geometry></collision></link>
  <link name="fore"><collision><origin xyz="0.15 0 0"/>
    <geometry><box size="0.3 0.05 0.05"/></geometry></collision></link>
  <link name="finger"><collision><geometry><sphere radius="0.02"/></geometry></collision></link>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="upper"/>
    <origin xyz="0 0 0.05"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <joint name="elbow" type="revolute"><parent link="upper"/><child link="fore"/>
    <origin xyz="0 0 0.5"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
  <joint name="finger_joint" type="revolute"><parent link="fore"/><child link="finger"/>
    <origin xyz="0.3 0 0"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/>{mimic}</joint>
</robot>"""


@pytest.fixture()
def package(tmp_path):
    """A ROS package ``mesh_arm_description`` with an STL, an OBJ and a DAE of a 0.1 x 0.1 x 0.5 box."""
    pkg = tmp_path / "src" / "mesh_arm_description"
    (pkg / "meshes").mkdir(parents=True)
    (pkg / "urdf").mkdir()
    (pkg / "package.xml").write_text("<package><name>mesh_arm_description</name></package>")
    box = trimesh.creation.box(extents=(0.1, 0.1, 0.5))
    box.export(pkg / "meshes" / "upper.stl")
    box.export(pkg / "meshes" / "upper.obj")
    box.export(pkg / "meshes" / "upper.dae")
    return pkg


def _mesh_vertices_in_link(robot: RobotModel, link: str) -> np.ndarray:
    """Every mesh vertex of a link, in the link frame."""
    k = robot.link_index(link)
    pts = [
        p.mesh.vertices @ p.origin[:3, :3].T + p.origin[:3, 3]
        for p in robot.primitives
        if p.link == k and p.mesh is not None
    ]
    return np.vstack(pts)


def test_package_uri_resolves_through_package_paths_ament_prefix_and_ros_package_path(package, tmp_path, monkeypatch):
    monkeypatch.delenv("AMENT_PREFIX_PATH", raising=False)
    monkeypatch.delenv("ROS_PACKAGE_PATH", raising=False)
    uri = "package://mesh_arm_description/meshes/upper.stl"
    with pytest.raises(RobotModelError, match="cannot find ROS package 'mesh_arm_description'"):
        resolve_uri(uri)
    want = package / "meshes" / "upper.stl"
    # a search path that holds the package, and one that is the package
    assert resolve_uri(uri, package_paths=[package.parent]) == want
    assert resolve_uri(uri, package_paths=[package]) == want
    monkeypatch.setenv("ROS_PACKAGE_PATH", str(package.parent))
    assert resolve_uri(uri) == want
    monkeypatch.delenv("ROS_PACKAGE_PATH")
    prefix = tmp_path / "install"
    (prefix / "share").mkdir(parents=True)
    (prefix / "share" / "mesh_arm_description").symlink_to(package)
    monkeypatch.setenv("AMENT_PREFIX_PATH", f"/nonexistent:{prefix}")
    assert resolve_uri(uri) == prefix / "share" / "mesh_arm_description" / "meshes" / "upper.stl"
    assert find_package("mesh_arm_description") == prefix / "share" / "mesh_arm_description"


def test_a_search_path_that_is_another_package_is_not_taken_for_the_wanted_one(package, tmp_path):
    other = tmp_path / "other_pkg"
    other.mkdir()
    (other / "package.xml").write_text("<package><name>other_pkg</name></package>")
    with pytest.raises(RobotModelError, match="cannot find ROS package"):
        find_package("mesh_arm_description", [other])


def test_file_uri_and_relative_paths_resolve_against_the_urdf_directory(package):
    rel = "../meshes/upper.stl"
    assert resolve_uri(rel, package / "urdf") == package / "urdf" / rel
    absolute = package / "meshes" / "upper.stl"
    assert resolve_uri(f"file://{absolute}") == absolute
    assert resolve_uri("file://upper.stl", package / "meshes") == absolute
    with pytest.raises(RobotModelError, match="unsupported URI 'http://x/y.stl'"):
        resolve_uri("http://x/y.stl")
    urdf = package / "urdf" / "arm.urdf"
    urdf.write_text(_arm_xml(rel))
    robot = RobotModel.from_file(urdf)
    assert robot.has_meshes


@pytest.mark.parametrize("ext", ["stl", "obj", "dae"])
def test_meshes_load_with_scale_and_their_piece_boxes_contain_every_vertex(package, ext):
    xml = _arm_xml(f"package://mesh_arm_description/meshes/upper.{ext}", scale="2 1 0.5")
    robot = RobotModel.from_xml(xml, package_paths=[package.parent])
    pts = _mesh_vertices_in_link(robot, "upper")
    # the box 0.1 x 0.1 x 0.5 scaled by (2, 1, 0.5), offset by the collision origin z = 0.25
    np.testing.assert_allclose(pts.min(axis=0), [-0.1, -0.05, 0.25 - 0.125], atol=1e-9)
    np.testing.assert_allclose(pts.max(axis=0), [0.1, 0.05, 0.25 + 0.125], atol=1e-9)
    for p in robot.primitives:
        if p.mesh is None:
            continue
        assert p.shape == "mesh"
        assert np.all(np.abs(p.mesh.vertices) <= np.asarray(p.size) / 2 + 1e-9)
        assert np.linalg.norm(p.mesh.vertices, axis=1).max() <= p.bounding_radius + 1e-12


def test_a_missing_mesh_is_an_error_naming_the_link_the_file_and_the_uri(package):
    uri = "package://mesh_arm_description/meshes/nope.stl"
    with pytest.raises(RobotModelError) as e:
        RobotModel.from_xml(_arm_xml(uri), package_paths=[package.parent])
    msg = str(e.value)
    assert "link 'upper'" in msg and uri in msg and str(package / "meshes" / "nope.stl") in msg
    assert "does not exist" in msg


def test_an_unreadable_mesh_is_an_error_naming_the_link_the_file_and_the_uri(package):
    bad = package / "meshes" / "broken.stl"
    bad.write_bytes(b"solid nonsense\nthis is not an stl\n")
    uri = "package://mesh_arm_description/meshes/broken.stl"
    with pytest.raises(RobotModelError) as e:
        RobotModel.from_xml(_arm_xml(uri), package_paths=[package.parent])
    assert "link 'upper'" in str(e.value) and uri in str(e.value) and str(bad) in str(e.value)


def test_an_unknown_package_is_an_error_naming_the_link_and_the_uri(monkeypatch):
    monkeypatch.delenv("AMENT_PREFIX_PATH", raising=False)
    monkeypatch.delenv("ROS_PACKAGE_PATH", raising=False)
    uri = "package://no_such_pkg/meshes/upper.stl"
    with pytest.raises(RobotModelError, match=r"link 'upper'.*no_such_pkg/meshes/upper.stl.*cannot find ROS package"):
        RobotModel.from_xml(_arm_xml(uri))


def test_mimic_joints_follow_their_leader_and_are_not_planning_joints(package):
    mimic = '<mimic joint="elbow" multiplier="-0.5" offset="0.2"/>'
    robot = RobotModel.from_xml(
        _arm_xml("package://mesh_arm_description/meshes/upper.stl", mimic=mimic), package_paths=[package.parent]
    )
    assert robot.joint_names == ("shoulder", "elbow")
    assert robot.mimic_joints == {"finger_joint": ("elbow", -0.5, 0.2)}
    free = RobotModel.from_xml(_arm_xml("package://mesh_arm_description/meshes/upper.stl"), package_paths=[package])
    rng = np.random.default_rng(3)
    Q = rng.uniform(robot.lower, robot.upper, size=(20, 2))
    Qfree = np.column_stack([Q, -0.5 * Q[:, 1] + 0.2])
    np.testing.assert_allclose(robot.fk(Q), free.fk(Qfree), atol=1e-12)


def test_a_mimic_of_a_mimic_composes_the_two_maps():
    xml = """<robot name="m"><link name="a"/><link name="b"/><link name="c"/><link name="d"/>
      <joint name="j1" type="prismatic"><parent link="a"/><child link="b"/><axis xyz="1 0 0"/>
        <limit lower="0" upper="1" effort="1" velocity="1"/></joint>
      <joint name="j2" type="prismatic"><parent link="b"/><child link="c"/><axis xyz="1 0 0"/>
        <limit lower="0" upper="1" effort="1" velocity="1"/><mimic joint="j1" multiplier="2" offset="1"/></joint>
      <joint name="j3" type="prismatic"><parent link="c"/><child link="d"/><axis xyz="1 0 0"/>
        <limit lower="0" upper="1" effort="1" velocity="1"/><mimic joint="j2" multiplier="3"/></joint></robot>"""
    robot = RobotModel.from_xml(xml)
    assert robot.joint_names == ("j1",)
    assert robot.mimic_joints["j3"] == ("j1", 6.0, 3.0)
    x = robot.link_positions(np.array([[0.5]]), "d")[0, 0]
    assert x == pytest.approx(0.5 + (2 * 0.5 + 1) + 3 * (2 * 0.5 + 1))


SRDF = """<?xml version="1.0"?>
<robot name="mesh_arm">
  <group name="arm"><chain base_link="base" tip_link="fore"/></group>
  <group name="hand"><link name="finger"/></group>
  <group name="everything"><group name="arm"/><group name="hand"/></group>
  <group name="loop"><group name="loop"/></group>
  <disable_collisions link1="base" link2="fore" reason="Never"/>
</robot>"""


def test_srdf_groups_name_planning_joints_and_its_disabled_pairs_are_allowed(package):
    robot = RobotModel.from_xml(
        _arm_xml("package://mesh_arm_description/meshes/upper.stl"), package_paths=[package.parent], srdf=SRDF
    )
    assert robot.group_joints("arm") == ("shoulder", "elbow")
    assert robot.group_joints("hand") == ("finger_joint",)
    assert robot.group_joints("everything") == robot.joint_names
    assert robot.resolve_joints(["hand", "shoulder"]) == ("finger_joint", "shoulder")
    with pytest.raises(RobotModelError, match="includes itself"):
        robot.group_joints("loop")
    with pytest.raises(UnknownJointError, match="unknown joint or group 'legs'"):
        robot.resolve_joints(["legs"])
    allowed = acm.allowed_collisions(robot)
    base, fore = robot.link_index("base"), robot.link_index("fore")
    assert allowed.reasons[(base, fore)] == "srdf"
    assert robot.adjacent_links <= allowed.pairs
    assert allowed.pairs == robot.adjacent_links | {(base, fore)}


def test_srdf_entries_naming_unknown_links_are_errors(package):
    bad = SRDF.replace('link2="fore"', 'link2="elbow_link"')
    robot = RobotModel.from_xml(
        _arm_xml("package://mesh_arm_description/meshes/upper.stl"), package_paths=[package.parent], srdf=bad
    )
    with pytest.raises(RobotModelError, match="elbow_link"):
        acm.allowed_collisions(robot)


def test_generated_acm_is_moveits_and_cached_on_disk_by_urdf_digest(package, tmp_path, monkeypatch):
    monkeypatch.setenv("MPV_PLANNER_CACHE_DIR", str(tmp_path / "cache"))
    robot = RobotModel.from_xml(
        _arm_xml("package://mesh_arm_description/meshes/upper.stl"), package_paths=[package.parent]
    )
    got = acm.allowed_collisions(robot, samples=300, seed=1)
    names = robot.link_names
    idx = {n: names.index(n) for n in names}
    key = lambda a, b: (min(idx[a], idx[b]), max(idx[a], idx[b]))  # noqa: E731
    # adjacent: every parent/child pair with geometry
    for a, b in (("base", "upper"), ("upper", "fore"), ("fore", "finger")):
        assert got.reasons[key(a, b)] == "adjacent"
    # the finger and the fore link are adjacent; base and finger meet in some samples
    # (elbow folded down), so that pair stays checked; the reference: brute force
    ref = acm.compute(robot, samples=300, seed=1)
    assert got.pairs == ref.pairs and got.reasons == ref.reasons
    assert set(got.reasons.values()) <= set(acm.REASONS)
    files = list((tmp_path / "cache" / "acm").glob(f"{robot.digest[:32]}-300-1-v*.json"))
    assert len(files) == 1
    data = json.loads(files[0].read_text())
    assert {(a, b) for a, b, _ in data["pairs"]} == {(names[i], names[j]) for i, j in got.pairs}
    # a fresh process reads it back: clear the memory cache and tamper with a reason
    acm._MEMORY.clear()
    data["pairs"][0][2] = "never"
    files[0].write_text(json.dumps(data))
    again = acm.allowed_collisions(robot, samples=300, seed=1)
    assert again.reasons[key(data["pairs"][0][0], data["pairs"][0][1])] == "never"
    assert "link pairs not checked for self-collision" in got.summary(robot)


def test_digest_of_a_mesh_robot_changes_with_its_mesh_files(package):
    uri = "package://mesh_arm_description/meshes/upper.stl"
    a = RobotModel.from_xml(_arm_xml(uri), package_paths=[package.parent])
    b = RobotModel.from_xml(_arm_xml(uri.replace(".stl", ".obj")), package_paths=[package.parent])
    assert a.digest != b.digest
    assert a.digest == RobotModel.from_xml(_arm_xml(uri), package_paths=[package.parent]).digest


def test_load_robot_accepts_a_package_uri_for_the_urdf_itself(package):
    urdf = package / "urdf" / "arm.urdf"
    urdf.write_text(_arm_xml("package://mesh_arm_description/meshes/upper.stl"))
    robot = load_robot("package://mesh_arm_description/urdf/arm.urdf", package_paths=[str(package.parent)])
    assert robot.source == str(Path(urdf).resolve())
    assert robot.joint_names == ("shoulder", "elbow", "finger_joint")
