"""The compiled GJK narrow phase against FCL: on random poses of every pair of shapes
(near-touching ones included) it never calls a colliding pair free nor a free pair
colliding; and the checker's ``mesh_model="hulls"`` decides mesh robots as FCL does on
their pieces' convex hulls."""

from __future__ import annotations

import fcl
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from real_robots import URDFS, near_obstacles, real_robot
from scipy.spatial import ConvexHull
from scipy.spatial.transform import Rotation

from mpv_planner import kernels
from mpv_planner.collision.checker import CheckerSettings, CollisionChecker
from mpv_planner.collision.geometry import shape_geometry
from mpv_planner.errors import MpvError
from mpv_planner.kernels import gjk
from mpv_planner.model.cspace import ConfigurationSpace
from mpv_planner.model.world import World

BOX, SPHERE, CYLINDER, HULL, MESH = kernels.BOX, kernels.SPHERE, kernels.CYLINDER, kernels.HULL, kernels.MESH
SHAPES = (BOX, SPHERE, CYLINDER, HULL)
MARGIN = 1e-6


def _hull(seed: int) -> tuple[np.ndarray, fcl.Convex, fcl.BVHModel]:
    """A random convex polytope (its vertices), as FCL sees it: a convex shape, and the
    BVH of its hull's triangles."""
    rng = np.random.default_rng(seed)
    pts = rng.normal(size=(60, 3)) * rng.uniform(0.02, 0.1, 3)
    h = ConvexHull(pts)
    v = np.ascontiguousarray(pts[h.vertices])
    tri = ConvexHull(v).simplices
    flat = np.hstack([np.full((len(tri), 1), 3), tri]).ravel()
    bvh = fcl.BVHModel()
    bvh.beginModel(len(v), len(tri))
    bvh.addSubModel(v, tri)
    bvh.endModel()
    return v, fcl.Convex(v, len(tri), flat), bvh


HULLS = [_hull(s) for s in range(3)]
HV = np.ascontiguousarray(np.vstack([h[0] for h in HULLS]))
HOFF = np.cumsum([0] + [len(h[0]) for h in HULLS])


class Shape:
    """One posed shape, as the kernels and as FCL see it."""

    def __init__(self, code: int, rng: np.random.Generator, which: int = 0) -> None:
        self.code = code
        self.lo = self.hi = 0
        if code == BOX:
            self.half = rng.uniform(0.005, 0.1, 3)
            self.geom = fcl.Box(*(2 * self.half))
        elif code == SPHERE:
            self.half = np.full(3, rng.uniform(0.005, 0.1))
            self.geom = fcl.Sphere(self.half[0])
        elif code == CYLINDER:
            r, h = rng.uniform(0.005, 0.1, 2)
            self.half = np.array([r, r, h])
            self.geom = fcl.Cylinder(r, 2 * h)
        else:  # a hull: as HULL (exact) or MESH (its triangles decide)
            v, conv, bvh = HULLS[which]
            self.lo, self.hi = int(HOFF[which]), int(HOFF[which + 1])
            self.half = np.abs(v).max(axis=0)
            self.geom = conv if code == HULL else bvh
        self.R = Rotation.random(random_state=rng).as_matrix()
        self.c = np.zeros(3)

    def obj(self) -> fcl.CollisionObject:
        return fcl.CollisionObject(self.geom, fcl.Transform(self.R, self.c))


def _fcl_collide(a: Shape, b: Shape) -> bool:
    return fcl.collide(a.obj(), b.obj(), fcl.CollisionRequest(), fcl.CollisionResult()) > 0


def _verdict(a: Shape, b: Shape) -> int:
    return gjk.pair_verdict((a.code, a.R, a.c, a.half, a.lo, a.hi), (b.code, b.R, b.c, b.half, b.lo, b.hi), HV, MARGIN)


def _place(a: Shape, b: Shape, u: np.ndarray, gap: float) -> float:
    """Move b along the unit direction u to where FCL says the shapes start touching
    (bisection, to 1e-9 m), then ``gap`` further out (negative: in); returns the offset."""
    lo, hi = 0.0, 1.0
    for _ in range(34):
        mid = (lo + hi) / 2
        b.c = mid * u
        if _fcl_collide(a, b):
            lo = mid
        else:
            hi = mid
    b.c = (hi + gap) * u
    return hi + gap


def _case(seed: int, sa: int, sb: int, gap: float | None) -> tuple[int, bool]:
    rng = np.random.default_rng(seed)
    a, b = Shape(sa, rng, seed % 3), Shape(sb, rng, (seed + 1) % 3)
    u = rng.normal(size=3)
    u /= np.linalg.norm(u)
    if gap is None:
        b.c = u * rng.uniform(0.0, 0.25)
    else:
        _place(a, b, u, gap)
    return _verdict(a, b), _fcl_collide(a, b)


@settings(max_examples=3000, derandomize=True, deadline=None)
@given(
    seed=st.integers(0, 2**31),
    sa=st.sampled_from(SHAPES),
    sb=st.sampled_from(SHAPES),
    gap=st.one_of(st.none(), st.sampled_from([0.0, 1e-9, -1e-9, 1e-7, -1e-7, 1e-5, -1e-5, 1e-3, -1e-3])),
)
def test_gjk_never_contradicts_fcl_on_any_pair_of_shapes_near_touching_included(seed, sa, sb, gap):
    verdict, hit = _case(seed, sa, sb, gap)
    if verdict == kernels.FREE:
        assert not hit, "GJK calls free a pair FCL finds colliding"
    if verdict == kernels.COLLIDING:
        assert hit, "GJK calls colliding a pair FCL finds free"


def test_gjk_decides_nearly_every_pair_not_within_a_micrometre_of_touching():
    rng = np.random.default_rng(3)
    undecided = 0
    n = 0
    for seed in range(1500):
        sa, sb = (int(x) for x in rng.choice(SHAPES, 2))
        for gap in (None, 1e-4, -1e-4):
            verdict, hit = _case(seed, sa, sb, gap)
            n += 1
            if verdict == kernels.UNDECIDED:
                undecided += 1
            else:
                assert (verdict == kernels.COLLIDING) == hit, (seed, sa, sb, gap)
    assert undecided <= 0.01 * n, f"{undecided} of {n} pairs undecided"


def test_gjk_on_a_mesh_hull_proves_free_only_and_never_calls_it_colliding():
    rng = np.random.default_rng(4)
    free = 0
    for seed in range(600):
        sb = int(rng.choice(SHAPES))
        for gap in (None, 1e-5, -1e-5):
            verdict, hit = _case(seed, MESH, sb, gap)
            assert verdict != kernels.COLLIDING
            if verdict == kernels.FREE:
                free += 1
                assert not hit
    assert free > 300  # separated pairs are proven free on the hull


@pytest.mark.parametrize(
    "ca, cb, want",
    [
        ((0, 0, 0), (0.3, 0, 0), kernels.FREE),  # 0.1 apart
        ((0, 0, 0), (0.15, 0, 0), kernels.COLLIDING),  # 0.05 deep
        ((0, 0, 0), (0.2, 0, 0), kernels.UNDECIDED),  # touching
        ((0, 0, 0), (0, 0, 0), kernels.COLLIDING),  # concentric
    ],
)
def test_two_spheres_are_decided_by_their_centres_distance(ca, cb, want):
    eye, none = np.eye(3), np.zeros((0, 3))
    h = np.full(3, 0.1)
    got = gjk.pair_verdict(
        (SPHERE, eye, np.array(ca, float), h, 0, 0), (SPHERE, eye, np.array(cb, float), h, 0, 0), none, 1e-6
    )
    assert got == want


def test_mesh_model_must_be_triangles_or_hulls():
    with pytest.raises(MpvError, match="mesh_model must be one of triangles, hulls, got 'spheres'"):
        CheckerSettings(mesh_model="spheres")


class HullReference:
    """Brute-force FCL with every mesh piece as the convex polytope of its vertices (hull
    computed here with scipy), every primitive as itself, every obstacle, every primitive
    pair of the checker's self-collision pairs."""

    def __init__(self, checker: CollisionChecker, obstacles) -> None:
        self.robot = checker.robot
        self.objs = []
        for p in self.robot.primitives:
            if p.mesh is not None:
                # FCL's convex support walks vertex neighbours: pass the hull's vertices only
                v = np.ascontiguousarray(p.mesh.vertices[ConvexHull(p.mesh.vertices).vertices])
                tri = ConvexHull(v).simplices
                geom = fcl.Convex(v, len(tri), np.hstack([np.full((len(tri), 1), 3), tri]).ravel())
            elif p.shape == "box":
                geom = fcl.Box(*p.size)
            elif p.shape == "sphere":
                geom = fcl.Sphere(p.size[0])
            else:
                geom = fcl.Cylinder(*p.size)
            self.objs.append(fcl.CollisionObject(geom))
        self.radius = np.array([p.bounding_radius for p in self.robot.primitives])
        self.obstacles = [
            (
                fcl.CollisionObject(
                    shape_geometry(o.shape, o.size), fcl.Transform(o.rotation, np.asarray(o.xyz, float))
                ),
                np.asarray(o.xyz, float),
            )
            for o in obstacles
        ]
        self.obs_radius = [o.bounding_radius for o in obstacles]
        self.pairs = checker.self_pairs
        self.req = fcl.CollisionRequest()

    def colliding(self, Rw: np.ndarray, Cw: np.ndarray) -> bool:
        for p, ob in enumerate(self.objs):
            ob.setRotation(Rw[p])
            ob.setTranslation(Cw[p])
        for p, ob in enumerate(self.objs):
            for (o, c), r in zip(self.obstacles, self.obs_radius, strict=True):
                if np.linalg.norm(Cw[p] - c) <= self.radius[p] + r + 1e-6 and fcl.collide(ob, o, self.req) > 0:
                    return True
        for a, b in self.pairs:
            if np.linalg.norm(Cw[a] - Cw[b]) <= self.radius[a] + self.radius[b] + 1e-6:
                if fcl.collide(self.objs[a], self.objs[b], self.req) > 0:
                    return True
        return False


def _compare_hulls(name: str, n: int, seed: int) -> None:
    robot = real_robot(name)
    obstacles = near_obstacles(robot, 4, seed, mesh_model="hulls")
    world = World.from_obstacles(obstacles, frame=robot.root_link)
    checker = CollisionChecker(
        robot, world, ConfigurationSpace.from_robot(robot), CheckerSettings(threads=1, mesh_model="hulls")
    )
    rng = np.random.default_rng(seed)
    Q = rng.uniform(robot.lower, robot.upper, size=(n, robot.dof))
    checker.stats.reset()
    free = checker.are_valid(Q)
    ref = HullReference(checker, obstacles)
    Rw, Cw = robot.primitive_poses(Q)
    want = np.array([ref.colliding(Rw[s], Cw[s]) for s in range(n)])
    assert 0.05 < want.mean() < 0.95, f"{name}: the sample should mix free and colliding states ({want.mean():.2f})"
    wrong = np.flatnonzero(want == free)
    assert wrong.size == 0, f"{name}: hull-model verdicts differ from FCL on the hulls at {wrong[:10].tolist()}"
    # decided in the kernels: FCL only for pairs within a micrometre of touching
    assert checker.stats.narrow <= 0.001 * n


@pytest.mark.parametrize("name", tuple(URDFS))
def test_hull_model_verdicts_of_mesh_robots_agree_with_fcl_on_the_convex_hulls(name):
    _compare_hulls(name, 2000, seed=11)


@pytest.mark.slow
@pytest.mark.parametrize("name", tuple(URDFS))
def test_hull_model_verdicts_of_mesh_robots_agree_with_fcl_on_the_convex_hulls_on_100k_states(name):
    _compare_hulls(name, 100_000, seed=12)


def test_primitive_robots_need_no_fcl_call():
    from mpv_planner.model.scenario import load_scenario

    for name in ("cluttered", "pick_and_place", "object_displacement"):
        st_ = load_scenario(name).setup()
        checker = CollisionChecker(st_.robot, st_.world, st_.cspace, CheckerSettings(threads=1))
        Q = st_.cspace.sample(np.random.default_rng(2), 3000)
        valid = checker.are_valid(Q)
        assert 0.05 < valid.mean() < 0.99, name
        assert checker.stats.narrow <= 0.002 * len(Q), f"{name}: {checker.stats.narrow} FCL calls"


def test_mesh_model_is_a_planner_setting_of_scenarios_and_a_node_parameter():
    from mpv_planner.model.settings import PlannerSettings, SettingsError
    from mpv_planner.ros.params import check_parameter, effective_settings, parameter_defaults

    assert PlannerSettings.from_dict({"collision": {"mesh_model": "hulls"}}).collision.mesh_model == "hulls"
    with pytest.raises(SettingsError, match="mesh_model must be one of triangles, hulls, got 'convex'"):
        PlannerSettings.from_dict({"collision": {"mesh_model": "convex"}})
    values = parameter_defaults()
    assert effective_settings(PlannerSettings(), values).collision.mesh_model == "triangles"
    values["collision.mesh_model"] = "hulls"
    check_parameter("collision.mesh_model", "hulls")
    assert effective_settings(PlannerSettings(), values).collision.mesh_model == "hulls"
    with pytest.raises(SettingsError, match="'collision.mesh_model': must be empty .* triangles, hulls, got 'x'"):
        check_parameter("collision.mesh_model", "x")
