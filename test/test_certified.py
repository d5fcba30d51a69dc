"""Certified motions (:mod:`mpv_planner.collision.certified`): the travel and distance
bounds each hold, a motion certified free has no contact at 1000 samples under
brute-force FCL, and a motion through a thin plate between two free states is never
certified, while sampled checking misses it."""

from __future__ import annotations

import fcl
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from real_robots import ReferenceChecker, near_obstacles, real_robot
from scipy.spatial.transform import Rotation

from mpv_planner import kernels
from mpv_planner.collision.certified import _chains, travel_table
from mpv_planner.collision.checker import CheckerSettings, CollisionChecker
from mpv_planner.collision.geometry import hull_vertices, shape_geometry
from mpv_planner.errors import MpvError
from mpv_planner.model.cspace import ConfigurationSpace
from mpv_planner.model.robot import RobotModel
from mpv_planner.model.scenario import load_scenario
from mpv_planner.model.world import Obstacle, World

BUNDLED = ("cluttered", "pick_and_place", "object_displacement")
"""Scenarios of the three bundled robots (planar arm, youBot, our PR2)."""


def _checkers(name: str, **kw):
    s = load_scenario(name).setup()
    sampled = CollisionChecker(s.robot, s.world, s.cspace, CheckerSettings(threads=1, **kw))
    certified = CollisionChecker(
        s.robot, s.world, s.cspace, CheckerSettings(threads=1, motion_check="certified", **kw), allowed=sampled.allowed
    )
    return s, sampled, certified


@pytest.fixture(scope="module", params=BUNDLED)
def bundled(request):
    return _checkers(request.param)


def _motions(cs: ConfigurationSpace, rng: np.random.Generator, n: int, step: float) -> tuple[np.ndarray, np.ndarray]:
    A = cs.sample(rng, n)
    return A, np.clip(A + rng.normal(0.0, step, A.shape), *cs.bounds())


def _surface_points(robot: RobotModel) -> list[np.ndarray]:
    """Per primitive, points (N, 3) of the shape the distance bounds see, in its link
    frame: a box's corners, a mesh piece's hull vertices, points round a cylinder's end
    circles, a sphere's poles and diagonals."""
    out = []
    t = np.linspace(0.0, 2.0 * np.pi, 24, endpoint=False)
    signs = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], dtype=float)
    for p in robot.primitives:
        if p.shape == "sphere":
            dirs = np.vstack([np.eye(3), -np.eye(3), signs / np.sqrt(3.0)])
            local = p.size[0] * dirs
        elif p.shape == "cylinder":
            r, h = p.size[0], p.size[1] / 2.0
            rim = np.column_stack([r * np.cos(t), r * np.sin(t)])
            local = np.vstack([np.column_stack([rim, np.full(len(t), z)]) for z in (-h, h)])
        elif p.mesh is not None:
            local = hull_vertices(p.mesh)
        else:
            local = signs * np.asarray(p.size) / 2.0
        out.append(local @ p.origin[:3, :3].T + p.origin[:3, 3])
    return out


def _path_lengths(robot: RobotModel, Q: np.ndarray, frame_of: np.ndarray) -> np.ndarray:
    """Per link, the longest path any of its shapes' points travels over the states
    ``Q`` (T, dof), in the frame of link ``frame_of[link]`` (0 for links without
    geometry)."""
    R, p = robot.fk_rp(Q)
    out = np.zeros(len(robot.link_names))
    for m, local in enumerate(_surface_points(robot)):
        link = robot.primitives[m].link
        f = frame_of[link]
        world = np.einsum("tij,kj->tki", R[:, link], local) + p[:, link, None, :]
        rel = np.einsum("tji,tkj->tki", R[:, f], world - p[:, f, None, :])  # in link f's frame
        out[link] = max(out[link], float(np.linalg.norm(np.diff(rel, axis=0), axis=-1).sum(axis=0).max()))
    return out


def _common_link(robot: RobotModel, a: int, b: int) -> int:
    """The deepest link on both links' chains (the link their shared joints move)."""
    chains = _chains(robot)
    ca, cb = chains[a], chains[b]
    k = 0
    while k < min(len(ca), len(cb)) and ca[k] == cb[k]:
        k += 1
    return int(robot.joint_table.child[ca[k - 1]]) if k else robot.link_index(robot.root_link)


def _random_robot_motion(robot: RobotModel, rng: np.random.Generator) -> np.ndarray:
    """200 states on a random straight motion inside the joint limits (a third of the
    range per joint on average)."""
    lo, hi = robot.lower, robot.upper
    a = rng.uniform(lo, hi)
    b = np.clip(a + rng.normal(0.0, (hi - lo) / 3.0), lo, hi)
    t = np.linspace(0.0, 1.0, 200)
    return a + t[:, None] * (b - a)


def _check_travel_bound(robot: RobotModel, seed: int) -> None:
    """Every geometry link, alone and in each pair with another, travels no farther than
    its row of :func:`travel_table` on a random motion."""
    glinks = np.array(sorted({p.link for p in robot.primitives}))
    ga, gb = np.triu_indices(len(glinks), 1)
    travel = travel_table(robot, glinks, ga, gb)
    rng = np.random.default_rng(seed)
    Q = _random_robot_motion(robot, rng)
    dq = np.abs(Q[-1] - Q[0])
    root = np.full(len(robot.link_names), robot.link_index(robot.root_link))
    alone = _path_lengths(robot, Q, root)
    for g, link in enumerate(glinks.tolist()):
        assert alone[link] <= travel[g] @ dq + 1e-9, f"link {robot.link_names[link]} travels {alone[link]}"
    for k in rng.choice(len(ga), size=min(len(ga), 12), replace=False).tolist():
        la, lb = int(glinks[ga[k]]), int(glinks[gb[k]])
        frame = np.full(len(robot.link_names), _common_link(robot, la, lb))
        lengths = _path_lengths(robot, Q, frame)
        moved = lengths[la] + lengths[lb]
        bound = travel[len(glinks) + k] @ dq
        assert moved <= bound + 1e-9, f"{robot.link_names[la]}, {robot.link_names[lb]} move {moved} > {bound}"


@settings(max_examples=15, deadline=None)
@given(seed=st.integers(0, 2**31 - 1))
def test_no_point_of_a_link_travels_farther_than_its_travel_bound(bundled, seed):
    _check_travel_bound(bundled[0].robot, seed)


@pytest.mark.parametrize("name", ["panda", "ur5", "pr2", "baxter"])
@settings(max_examples=8, deadline=None)
@given(seed=st.integers(0, 2**31 - 1))
def test_no_point_of_a_mesh_link_travels_farther_than_its_travel_bound(name, seed):
    _check_travel_bound(real_robot(name), seed)


def _origin_bound_table(robot: RobotModel, glinks: np.ndarray, lp_ga: np.ndarray, lp_gb: np.ndarray) -> np.ndarray:
    """The travel table with each revolute joint's reach taken from its origin: the
    joint offsets below it, the prismatic joints' largest extension and the geometry's
    radius about its link's origin."""
    jt = robot.joint_table
    op, radius = robot._prim_arrays[2], np.array([p.bounding_radius for p in robot.primitives])
    link_of = np.array([p.link for p in robot.primitives])
    chains = _chains(robot)
    ext = np.linalg.norm(jt.jp, axis=1)
    for j in np.flatnonzero(jt.kind == kernels.PRISMATIC).tolist():
        i = int(jt.qidx[j])
        ext[j] += np.abs(jt.qmul[j] * np.array([robot.lower[i], robot.upper[i]]) + jt.qoff[j]).max()
    coef = np.zeros((len(glinks), len(jt.kind)))
    for g, link in enumerate(glinks.tolist()):
        reach = float(np.max(np.linalg.norm(op[link_of == link], axis=1) + radius[link_of == link]))
        for j in reversed(chains[link]):
            if jt.kind[j] == kernels.REVOLUTE:
                coef[g, j] = reach * abs(jt.qmul[j])
            elif jt.kind[j] == kernels.PRISMATIC:
                coef[g, j] = abs(jt.qmul[j])
            reach += ext[j]
    out = np.zeros((len(glinks) + len(lp_ga), robot.dof))
    for g, link in enumerate(glinks.tolist()):
        for j in chains[link]:
            out[g, jt.qidx[j]] += coef[g, j]
    for k, (a, b) in enumerate(zip(lp_ga.tolist(), lp_gb.tolist())):
        ca, cb = set(chains[int(glinks[a])]), set(chains[int(glinks[b])])
        for g, own, other in ((a, ca, cb), (b, cb, ca)):
            for j in own - other:
                out[len(glinks) + k, jt.qidx[j]] += coef[g, j]
    return out


@pytest.mark.parametrize("name", BUNDLED)
def test_the_axis_bound_is_never_above_the_origin_bound_and_below_it_for_the_pr2_roll_joints(name):
    robot = load_scenario(name).setup().robot
    glinks = np.array(sorted({p.link for p in robot.primitives}))
    ga, gb = np.triu_indices(len(glinks), 1)
    axis, origin = travel_table(robot, glinks, ga, gb), _origin_bound_table(robot, glinks, ga, gb)
    assert (axis <= origin + 1e-12).all()
    if name == "object_displacement":
        for joint in ("r_forearm_roll_joint", "l_upper_arm_roll_joint", "r_wrist_roll_joint"):
            i = robot.joint_names.index(joint)
            moved = origin[: len(glinks), i] > 0
            assert (axis[: len(glinks), i][moved] < 0.7 * origin[: len(glinks), i][moved]).any(), joint


@settings(max_examples=60, deadline=None)
@given(seed=st.integers(0, 2**31 - 1))
def test_gjk_distance_bound_is_below_fcl_distance_and_meets_it_for_primitives(seed):
    rng = np.random.default_rng(seed)
    shapes = []
    for _ in range(2):
        code = int(rng.choice([kernels.BOX, kernels.SPHERE, kernels.CYLINDER]))
        h = rng.uniform(0.05, 0.3, 3)
        if code == kernels.SPHERE:
            h[:] = h[0]
        elif code == kernels.CYLINDER:
            h[1] = h[0]
        R = Rotation.random(random_state=int(rng.integers(1 << 31))).as_matrix()
        c = rng.normal(0.0, 0.5, 3)
        size = {kernels.BOX: 2 * h, kernels.SPHERE: h[:1], kernels.CYLINDER: (h[0], 2 * h[2])}[code]
        name = {kernels.BOX: "box", kernels.SPHERE: "sphere", kernels.CYLINDER: "cylinder"}[code]
        shapes.append((code, R, c, h, fcl.CollisionObject(shape_geometry(name, tuple(size)), fcl.Transform(R, c))))
    (sa, Ra, ca, ha, oa), (sb, Rb, cb, hb, ob) = shapes
    lb = kernels.distance_lb(
        (sa, Ra, ca, ha, 0, 0),
        (sb, Rb, cb, hb, 0, 0),
        np.zeros((0, 3)),
        np.empty((4, 3)),
        np.empty(3, dtype=np.int64),
        np.inf,
    )
    d = fcl.distance(oa, ob, fcl.DistanceRequest(), fcl.DistanceResult())
    assert lb >= 0.0
    assert lb <= max(d, 0.0) + 1e-6, f"the bound {lb} exceeds FCL's distance {d}"
    if d > 1e-3:
        assert lb >= d - 1e-4 * max(1.0, d), f"GJK's bound {lb} should meet FCL's distance {d}"


def _no_contact_along(ref: ReferenceChecker, cs: ConfigurationSpace, a: np.ndarray, b: np.ndarray, n: int) -> bool:
    t = np.linspace(0.0, 1.0, n)
    Q = a + t[:, None] * cs.difference(a[None], b[None])
    return not any(ref.colliding(q) for q in cs.to_robot(Q))


@pytest.mark.parametrize(
    "name",
    ["cluttered", "pick_and_place", pytest.param("object_displacement", marks=[pytest.mark.slow, pytest.mark.ci])],
)
def test_motions_certified_free_have_no_contact_at_a_thousand_samples(name):
    s, sampled, certified = _checkers(name)
    ref = ReferenceChecker(s.robot, list(s.world), sampled.allowed)
    rng = np.random.default_rng(3)
    A, B = _motions(certified.cspace, rng, 120, 0.3)
    ok = certified.motions_valid(A, B)
    assert 0 < ok.sum() < len(A), "the sample should mix certified and rejected motions"
    for i in np.flatnonzero(ok)[:3]:
        assert _no_contact_along(ref, certified.cspace, A[i], B[i], 1000), f"motion {i} certified but collides"
    # a certified motion is valid when sampled too; sampling may accept what certification cannot prove
    assert not (ok & ~sampled.motions_valid(A, B)).any()


@pytest.mark.slow
@pytest.mark.parametrize(
    "name",
    ["panda", "ur5", "pr2", "baxter"],
)
def test_motions_certified_free_on_real_meshes_have_no_contact_at_a_thousand_samples(name):
    robot = real_robot(name)
    world = World.from_obstacles(near_obstacles(robot, 4, 5), frame=robot.root_link)
    cs = ConfigurationSpace.from_robot(robot)
    checker = CollisionChecker(robot, world, cs, CheckerSettings(threads=1, motion_check="certified"))
    ref = ReferenceChecker(robot, list(world), checker.allowed)
    rng = np.random.default_rng(8)
    A, B = _motions(cs, rng, 200, 0.2)
    ok = checker.motions_valid(A, B)
    assert ok.any(), "some short motions should be certified"
    for i in np.flatnonzero(ok)[:3]:
        assert _no_contact_along(ref, cs, A[i], B[i], 1000), f"{name}: motion {i} certified but collides"
    sampled = CollisionChecker(robot, world, cs, CheckerSettings(threads=1), allowed=checker.allowed)
    assert not (ok & ~sampled.motions_valid(A, B)).any(), "a certified motion is valid when sampled too"


def _plate_between_samples(name: str, resolution: float):
    """A motion of one joint between two free states, and a 2 mm plate across the path
    of a primitive's corner halfway between two sampled states, placed so that every
    sampled state is free; None when no corner of any primitive allows it."""
    s = load_scenario(name).setup()
    robot, cs = s.robot, s.cspace
    empty = World.from_obstacles([], frame=robot.root_link)
    base = CollisionChecker(robot, empty, cs, CheckerSettings(threads=1, resolution=resolution))
    chk = CollisionChecker(robot, empty, cs, CheckerSettings(threads=1, resolution=resolution), allowed=base.allowed)
    fine = CollisionChecker(
        robot, empty, cs, CheckerSettings(threads=1, resolution=resolution / 64), allowed=base.allowed
    )
    rng = np.random.default_rng(1)
    corners = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], dtype=float)
    for _ in range(40):
        q1 = cs.sample(rng, 1)[0]
        j = int(rng.integers(cs.dim))
        q2 = q1.copy()
        q2[j] = np.clip(q1[j] + 3.0 * resolution, cs.lower[j], cs.upper[j])
        if abs(q2[j] - q1[j]) < 2.5 * resolution or not base.path_valid(np.array([q1, q2])):
            continue
        states = base.motion_states(q1, q2)
        mid = 0.5 * (states[1] + states[2])
        Rw, Cw = robot.primitive_poses(cs.to_robot(np.array([states[1], mid, states[2]])))
        for m in rng.permutation(len(robot.primitives))[:20]:
            half = base.validity._prim_half[m]
            for corner in corners:
                local = corner * np.maximum(half - 0.003, 0.0)
                p = Cw[:, m] + np.einsum("tij,j->ti", Rw[:, m], local)
                tangent = p[2] - p[0]
                if np.linalg.norm(tangent) < 0.02:
                    continue
                n = tangent / np.linalg.norm(tangent)
                u = np.cross(n, [0.0, 0.0, 1.0] if abs(n[2]) < 0.9 else [1.0, 0.0, 0.0])
                u /= np.linalg.norm(u)
                R = np.column_stack([n, u, np.cross(n, u)])
                rpy = Rotation.from_matrix(R).as_euler("xyz")
                plate = Obstacle(name="plate", shape="box", size=(0.002, 0.006, 0.006), xyz=tuple(p[1]), rpy=tuple(rpy))
                world = World.from_obstacles([plate], frame=robot.root_link)
                chk.set_world(world)
                fine.set_world(world)
                if chk.motion_valid(q1, q2) and not fine.motion_valid(q1, q2):
                    return robot, world, cs, q1, q2, chk.allowed
    return None


@pytest.mark.parametrize("name", BUNDLED)
def test_a_motion_through_a_thin_plate_is_never_certified_while_sampling_misses_it(name):
    found = _plate_between_samples(name, 0.1)
    assert found is not None, "a plate between two sampled states should be found"
    robot, world, cs, q1, q2, allowed = found
    sampled = CollisionChecker(robot, world, cs, CheckerSettings(threads=1, resolution=0.1), allowed=allowed)
    assert sampled.motion_valid(q1, q2), "sampling at r misses the plate"
    for r in (0.1, 0.05, 0.01):
        certified = CollisionChecker(
            robot, world, cs, CheckerSettings(threads=1, resolution=r, motion_check="certified"), allowed=allowed
        )
        assert certified.is_valid(q1) and certified.is_valid(q2)
        assert not certified.motion_valid(q1, q2)
        assert not certified.path_valid(np.array([q1, q2]))
        assert not certified.motions_valid(q1[None], q2[None])[0]


def test_padded_motions_keep_the_padding_from_the_obstacles():
    s, _, certified = _checkers("pick_and_place", padding=0.03)
    rng = np.random.default_rng(5)
    A, B = _motions(certified.cspace, rng, 200, 0.3)
    ok = certified.motions_valid(A, B)
    assert ok.any()
    _, _, plain = _checkers("pick_and_place")
    assert (ok <= plain.motions_valid(A, B)).all(), "padding only removes motions"
    for i in np.flatnonzero(ok)[:5]:
        t = np.linspace(0.0, 1.0, 200)
        Q = A[i] + t[:, None] * certified.cspace.difference(A[i][None], B[i][None])
        assert certified.clearances(Q).min() >= 0.03 - 1e-9


def test_padded_states_are_those_with_clearance_above_the_padding():
    s, _, _ = _checkers("pick_and_place")
    settings_ = CheckerSettings(threads=1, padding=0.02, self_collision=False)
    padded = CollisionChecker(s.robot, s.world, s.cspace, settings_)
    Q = s.cspace.sample(np.random.default_rng(2), 400)
    valid = padded.are_valid(Q)
    clear = padded.clearances(Q)
    assert (clear[valid] > 0.02 - 1e-9).all(), "a padded valid state keeps the padding"
    assert not valid[clear < 0.02 - 1e-6].any()
    assert [padded.is_valid(q) for q in Q[:50]] == valid[:50].tolist()


@pytest.mark.parametrize("bad", [-0.01, float("nan"), float("inf"), 5.0, "1", True])
def test_padding_refuses_negative_non_finite_or_absurd_values_naming_it(bad):
    with pytest.raises(MpvError, match="padding must be a distance from 0 to 1.0"):
        CheckerSettings(padding=bad)


def test_motion_check_names_the_valid_options():
    with pytest.raises(MpvError, match="motion_check must be one of sampled, certified, got 'proven'"):
        CheckerSettings(motion_check="proven")
