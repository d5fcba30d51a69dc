"""Joint cells (:mod:`mpv_planner.collision.joint_cells`): a primitive the table skips in
a cell touches nothing of the other link anywhere in that cell (brute-force FCL), the
slack bounds how far a primitive moves within a cell, and the checker's verdicts are
the same with and without the tables."""

from __future__ import annotations

import hashlib
from pathlib import Path

import fcl
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from real_robots import near_obstacles, real_robot, require_example_robot_data

from mpv_planner.collision import joint_cells as jc
from mpv_planner.collision.checker import CheckerSettings, CollisionChecker
from mpv_planner.collision.geometry import fcl_geometry
from mpv_planner.collision.tables import robot_tables
from mpv_planner.kernels import cells as cells_kernel
from mpv_planner.kernels.broad import cell_of
from mpv_planner.kernels.layout import MODEL_FIELDS, Model
from mpv_planner.model.changes import apply_changes
from mpv_planner.model.cspace import ConfigurationSpace
from mpv_planner.model.robot import load_robot
from mpv_planner.model.scenario import load_scenario
from mpv_planner.model.world import World


@pytest.fixture(scope="module")
def pr2():
    robot = load_robot("pr2")
    checker = CollisionChecker(robot, World(), ConfigurationSpace.from_robot(robot), CheckerSettings(threads=1))
    return robot, checker


def _grid_pairs(checker) -> np.ndarray:
    return np.flatnonzero(checker.validity._cells.n[:, 0] > 0)


def test_the_cells_kernel_records_the_digest_of_the_gjk_file_it_inlines():
    gjk = Path(cells_kernel.__file__).with_name("gjk.py").read_bytes()
    assert cells_kernel._GJK_DIGEST == hashlib.sha256(gjk).hexdigest(), "edit kernels/cells.py with gjk.py"


def test_the_pr2_wrist_elbow_and_shoulder_pairs_get_grids_and_far_pairs_none(pr2):
    robot, checker = pr2
    names = robot.link_names
    pairs = {
        (names[a], names[b])
        for a, b in zip(checker.validity._lp_a[_grid_pairs(checker)], checker.validity._lp_b[_grid_pairs(checker)])
    }
    assert ("r_forearm_link", "r_gripper_palm_link") in pairs or ("r_gripper_palm_link", "r_forearm_link") in pairs
    assert any("upper_arm_link" in a + b and "forearm_link" in a + b for a, b in pairs)
    far = [
        k
        for k in range(len(checker.validity._lp_a))
        if {names[checker.validity._lp_a[k]], names[checker.validity._lp_b[k]]} == {"base_link", "r_forearm_link"}
    ]
    assert far and checker.validity._cells.n[far[0], 0] == 0, "a pair five joints apart has no grid"


def _lookup(cells, k: int, q: np.ndarray) -> int:
    none = Model(*([np.zeros(0)] * len(MODEL_FIELDS)))  # cell_of reads only the cell tables
    model = none._replace(cell_n=cells.n, cell_q=cells.q, cell_lo=cells.lo, cell_w=cells.width)
    model = model._replace(cell_wrap=cells.wrap, cell_off=cells.offset)
    return int(cell_of(k, 0, q[None], model))


def _assert_skipped_touch_nothing(robot, checker, seed: int, states: int) -> int:
    """Random configurations: every primitive a grid skips in the configuration's cell
    collides with no primitive of the other link (FCL on the true geometry: triangles
    for mesh pieces). Returns how many primitives were skipped."""
    cells = checker.validity._cells
    rng = np.random.default_rng(seed)
    W = checker.validity._glink_prims.shape[1]
    prims = robot.primitives
    objs = [fcl.CollisionObject(fcl_geometry(p, "triangles"), fcl.Transform()) for p in prims]
    req = fcl.CollisionRequest()
    skipped = 0
    Q = rng.uniform(robot.lower, robot.upper, size=(states, robot.dof))
    Rw, Cw = robot.primitive_poses(Q)
    for s in range(len(Q)):
        for m, o in enumerate(objs):
            o.setTransform(fcl.Transform(Rw[s, m], Cw[s, m]))
        for k in _grid_pairs(checker):
            row = _lookup(cells, k, Q[s])
            assert row >= 0, "a configuration inside the limits is inside the grid"
            pa = checker.validity._glink_prims[checker.validity._lp_ga[k]]
            pb = checker.validity._glink_prims[checker.validity._lp_gb[k]]
            pa, pb = pa[pa >= 0], pb[pb >= 0]
            for i, a in enumerate(pa):
                if not cells.live[row, i]:
                    skipped += 1
                    assert all(fcl.collide(objs[a], objs[b], req, fcl.CollisionResult()) == 0 for b in pb)
            for j, b in enumerate(pb):
                if not cells.live[row, W + j]:
                    assert all(fcl.collide(objs[a], objs[b], req, fcl.CollisionResult()) == 0 for a in pa)
    return skipped


@settings(max_examples=10, deadline=None)
@given(seed=st.integers(0, 2**31 - 1))
def test_a_primitive_skipped_in_a_cell_touches_nothing_of_the_other_link(pr2, seed):
    robot, checker = pr2
    assert _assert_skipped_touch_nothing(robot, checker, seed, 40) > 0, "the tables should skip some primitives"


@pytest.mark.parametrize("name", ["pr2", "ur5"])
def test_a_mesh_piece_skipped_in_a_cell_touches_no_triangle_of_the_other_link(name):
    """Under the triangle model a cell may be cleared by the triangles' distance (FCL on
    each link's BVH model) where the hulls overlap: the skipped pieces' triangles never
    touch the other link's."""
    require_example_robot_data()
    robot = real_robot(name)
    checker = CollisionChecker(robot, World(), ConfigurationSpace.from_robot(robot), CheckerSettings(threads=1))
    assert len(_grid_pairs(checker)) > 0
    assert _assert_skipped_touch_nothing(robot, checker, 5, 150) > 0, "the tables should skip some pieces"


@settings(max_examples=20, deadline=None)
@given(seed=st.integers(0, 2**31 - 1))
def test_the_slack_bounds_how_much_a_distance_changes_within_a_cell(pr2, seed):
    """Two configurations in one cell: the distance between a point of each link (the
    primitives' centres) changes by at most the reach-weighted joint changes, the bound
    the slack is made of."""
    robot, checker = pr2
    cells = checker.validity._cells
    rng = np.random.default_rng(seed)
    k = int(rng.choice(_grid_pairs(checker)))
    la, lb = int(checker.validity._lp_a[k]), int(checker.validity._lp_b[k])
    side_a, side_b = jc._path(robot, la, lb)
    moving = [(s, j) for s, side in ((0, side_a), (1, side_b)) for j, jt in enumerate(side) if jt.kind != "fixed"]
    idx = [robot.joint_names.index((side_a, side_b)[s][j].name) for s, j in moving]
    q1 = robot.default_configuration()
    q1[idx] = rng.uniform(robot.lower[idx], robot.upper[idx])
    q2 = q1.copy()
    width = cells.width[k, : len(idx)]
    q2[idx] = np.clip(q1[idx] + rng.uniform(-0.5, 0.5, len(idx)) * width, robot.lower[idx], robot.upper[idx])
    Rw, Cw = robot.primitive_poses(np.stack([q1, q2]))
    prims = robot.primitives

    def reach(m: int, ax: int) -> float:
        s, j = moving[ax]
        if (prims[m].link == la) != (s == 0):
            return 0.0  # the joint does not move this primitive's link relative to the other
        side = (side_a, side_b)[s]
        return 1.0 if side[j].kind == "prismatic" else jc._reach(side, j, prims[m].origin[:3, 3], 0.0, robot)

    checked = 0
    for a in (m for m, p in enumerate(prims) if p.link == la):
        for b in (m for m, p in enumerate(prims) if p.link == lb):
            d1, d2 = (np.linalg.norm(Cw[t, a] - Cw[t, b]) for t in (0, 1))
            bound = sum((reach(a, ax) + reach(b, ax)) * abs(q2[i] - q1[i]) for ax, i in enumerate(idx))
            assert abs(d2 - d1) <= bound + 1e-9
            checked += 1
    assert checked > 0


def test_a_configuration_outside_the_grid_is_never_proven_apart(pr2):
    robot, checker = pr2
    cells = checker.validity._cells
    k = int(_grid_pairs(checker)[0])
    q = robot.default_configuration()
    j = int(cells.q[k, 0])
    if cells.wrap[k, 0]:
        pytest.skip("a continuous joint has no outside")
    q[j] = robot.upper[j] + 0.1
    assert _lookup(cells, k, q) == -1


@pytest.mark.parametrize("name", ["object_displacement", "pr2_elbow_lock", "pick_and_place"])
def test_joint_cells_keep_every_verdict_of_the_bundled_scenarios(name):
    sc = load_scenario(name)
    s = sc.setup()
    applied = apply_changes(s.world, s.cspace, list(sc.changes), s.start, None)
    rng = np.random.default_rng(3)
    for world, cs in ((s.world, s.cspace), (applied.world, applied.cspace)):
        Q = cs.constrain(cs.sample(rng, 3000))
        on = CollisionChecker(s.robot, world, cs, CheckerSettings(threads=1))
        off = CollisionChecker(s.robot, world, cs, CheckerSettings(threads=1, joint_cells=False))
        np.testing.assert_array_equal(on.are_valid(Q), off.are_valid(Q))
        assert [on.is_valid(q) for q in Q[:200]] == off.are_valid(Q[:200]).tolist()


@pytest.mark.parametrize("name", ["ur5", "baxter"])
def test_joint_cells_keep_every_verdict_of_the_mesh_robots(name):
    require_example_robot_data()
    robot = real_robot(name)
    world = World.from_obstacles(near_obstacles(robot, 4, 5), frame=robot.root_link)
    cs = ConfigurationSpace.from_robot(robot)
    Q = cs.sample(np.random.default_rng(8), 2000)
    on = CollisionChecker(robot, world, cs, CheckerSettings(threads=1))
    off = CollisionChecker(robot, world, cs, CheckerSettings(threads=1, joint_cells=False))
    np.testing.assert_array_equal(on.are_valid(Q), off.are_valid(Q))


def test_the_tables_are_built_once_per_robot(pr2):
    robot, checker = pr2
    t = robot_tables(robot, checker.allowed, True)
    assert jc.joint_cells(robot, t) is checker.validity._cells


def _distance_to_cylinder(x: np.ndarray, R: np.ndarray, c: np.ndarray, radius: float, half: float) -> np.ndarray:
    local = (x - c) @ R
    radial = np.maximum(np.hypot(local[:, 0], local[:, 1]) - radius, 0.0)
    axial = np.maximum(np.abs(local[:, 2]) - half, 0.0)
    return np.hypot(radial, axial)


@settings(max_examples=15, deadline=None)
@given(angle=st.floats(-0.5, 0.5))
def test_a_cylinder_nearly_round_about_a_joint_moves_no_farther_than_its_bound(pr2, angle):
    """The PR2's wrist fork ends are cylinders along the wrist flex axis (within URDF
    rounding): turning them about that axis keeps every surface point within
    ``_about_axis * angle`` of the cylinder."""
    robot, _ = pr2
    names = robot.link_names
    flex = next(j for j in robot._joints if j.name == "r_wrist_flex_joint")
    forks = [
        m
        for m, p in enumerate(robot.primitives)
        if names[p.link] == "r_forearm_link" and p.shape == "cylinder" and abs(p.origin[0, 3] - 0.321) < 1e-3
    ]
    assert len(forks) == 2
    R, p = robot.fk_rp(robot.default_configuration())
    u = R[0, flex.child] @ np.asarray(flex.axis, dtype=float)
    o = p[0, flex.child]
    rng = np.random.default_rng(0)
    for m in forks:
        bound = jc._about_axis(robot, m, flex, R[0], p[0])
        assert 0.0 <= bound < 1e-4, "a fork end is round about the flex axis"
        prim = robot.primitives[m]
        radius, half = prim.size[0], prim.size[1] / 2
        Rc = R[0, prim.link] @ prim.origin[:3, :3]
        c = R[0, prim.link] @ prim.origin[:3, 3] + p[0, prim.link]
        phi = rng.uniform(0, 2 * np.pi, 400)
        z = rng.uniform(-half, half, 400)
        pts = c + (np.column_stack([radius * np.cos(phi), radius * np.sin(phi), z]) @ Rc.T)
        K = np.array([[0, -u[2], u[1]], [u[2], 0, -u[0]], [-u[1], u[0], 0]])
        rot = np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * K @ K
        turned = (pts - o) @ rot.T + o
        assert _distance_to_cylinder(turned, Rc, c, radius, half).max() <= bound * abs(angle) + 1e-12
    box = next(m for m, p in enumerate(robot.primitives) if names[p.link] == "r_gripper_palm_link" and p.shape == "box")
    assert jc._about_axis(robot, box, flex, R[0], p[0]) == np.inf, "a box is round about no axis"


def test_tables_read_back_from_disk_are_the_computed_ones(pr2, tmp_path, monkeypatch):
    robot, checker = pr2
    monkeypatch.setenv("MPV_PLANNER_CACHE_DIR", str(tmp_path))
    t = robot_tables(robot, checker.allowed, True)
    path = jc._file(robot, t, "triangles")
    assert not path.exists()
    jc._store(path, checker.validity._cells)
    loaded = jc._load(path)
    assert loaded is not None
    for a, b in zip(loaded, checker.validity._cells):
        np.testing.assert_array_equal(a, b)
    path.write_bytes(b"not an npz")
    assert jc._load(path) is None, "an unreadable file is computed again"
