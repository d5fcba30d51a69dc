import fcl
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from mpv_planner import kernels
from mpv_planner.kernels import narrow
from mpv_planner.model.robot import RobotModel


def _rotation(rng: np.random.Generator) -> np.ndarray:
    q, r = np.linalg.qr(rng.normal(size=(3, 3)))
    q = q * np.sign(np.diag(r))
    return q if np.linalg.det(q) > 0 else -q


def _scratch():
    return np.empty((3, 3)), np.empty((3, 3)), np.empty(3)


def _homogeneous_fk(robot: RobotModel, q: np.ndarray) -> np.ndarray:
    """Reference FK: 4x4 products along the tree, Rodrigues by scipy's rotation vector."""
    from scipy.spatial.transform import Rotation

    T = [None] * len(robot.link_names)
    T[0] = np.eye(4)
    for jt in robot._joints:
        J = np.eye(4)
        J[:3, :3], J[:3, 3] = jt.R, jt.p
        M = np.eye(4)
        if jt.kind in ("revolute", "continuous"):
            M[:3, :3] = Rotation.from_rotvec(jt.axis * q[jt.q_index]).as_matrix()
        elif jt.kind == "prismatic":
            M[:3, 3] = jt.axis * q[jt.q_index]
        T[jt.child] = T[jt.parent] @ J @ M
    return np.array(T)


def test_compiled_fk_matches_homogeneous_transform_products_on_every_bundled_robot():
    rng = np.random.default_rng(3)
    for name in ("planar_3dof", "youbot", "pr2"):
        robot = RobotModel.from_name(name)
        Q = rng.uniform(robot.lower, robot.upper, size=(20, robot.dof))
        R, p = robot.fk_rp(Q)
        for b in range(len(Q)):
            T = _homogeneous_fk(robot, Q[b])
            np.testing.assert_allclose(R[b], T[:, :3, :3], atol=1e-12)
            np.testing.assert_allclose(p[b], T[:, :3, 3], atol=1e-12)


def test_primitive_poses_compose_link_pose_and_primitive_origin():
    robot = RobotModel.from_name("youbot")
    Q = np.random.default_rng(4).uniform(robot.lower, robot.upper, size=(5, robot.dof))
    R, p = robot.fk_rp(Q)
    Rw, Cw = robot.primitive_poses(Q)
    for m, prim in enumerate(robot.primitives):
        np.testing.assert_allclose(Rw[:, m], R[:, prim.link] @ prim.origin[:3, :3], atol=1e-12)
        np.testing.assert_allclose(Cw[:, m], p[:, prim.link] + R[:, prim.link] @ prim.origin[:3, 3], atol=1e-12)


@settings(max_examples=300, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), spread=st.floats(0.0, 1.5))
def test_exact_box_test_agrees_with_fcl_on_random_boxes(seed, spread):
    rng = np.random.default_rng(seed)
    Ra, Rb = _rotation(rng), _rotation(rng)
    ha, hb = rng.uniform(0.02, 0.5, 3), rng.uniform(0.02, 0.5, 3)
    ca, cb = np.zeros(3), rng.normal(0, spread, 3)
    a = fcl.CollisionObject(fcl.Box(*(2 * ha)), fcl.Transform(Ra, ca))
    b = fcl.CollisionObject(fcl.Box(*(2 * hb)), fcl.Transform(Rb, cb))
    d = fcl.distance(a, b, fcl.DistanceRequest(), fcl.DistanceResult())
    if abs(d) < 1e-6:  # touching within rounding: either verdict is right
        return
    expected = fcl.collide(a, b, fcl.CollisionRequest(), fcl.CollisionResult()) > 0
    assert narrow.obb_overlap(Ra, ca, ha, Rb, cb, hb, 0.0, *_scratch()) == expected


@settings(max_examples=200, deadline=None)
@given(seed=st.integers(0, 2**32 - 1))
def test_box_filter_with_margin_never_separates_boxes_that_touch(seed):
    rng = np.random.default_rng(seed)
    Ra, Rb = _rotation(rng), _rotation(rng)
    ha, hb = rng.uniform(0.02, 0.5, 3), rng.uniform(0.02, 0.5, 3)
    cb = rng.normal(0, 0.6, 3)
    if narrow.obb_overlap(Ra, np.zeros(3), ha, Rb, cb, hb, 0.0, *_scratch()):
        assert narrow.obb_overlap(Ra, np.zeros(3), ha, Rb, cb, hb, 1e-6, *_scratch())


def test_sphere_reaches_box_is_the_exact_point_box_distance():
    rng = np.random.default_rng(5)
    for _ in range(200):
        Rb, cb, hb = _rotation(rng), rng.normal(0, 0.3, 3), rng.uniform(0.05, 0.4, 3)
        c, r = rng.normal(0, 0.8, 3), rng.uniform(0.01, 0.3)
        local = Rb.T @ (c - cb)
        dist = np.linalg.norm(np.maximum(np.abs(local) - hb, 0.0))
        if abs(dist - r) > 1e-9:
            assert narrow.sphere_reaches_box(c, r, Rb, cb, hb) == (dist <= r)


_SHAPES = {kernels.BOX: "box", kernels.SPHERE: "sphere", kernels.CYLINDER: "cylinder"}


def _random_shape(rng: np.random.Generator, code: int):
    if code == kernels.BOX:
        h = rng.uniform(0.02, 0.4, 3)
        return h, fcl.Box(*(2 * h))
    if code == kernels.SPHERE:
        r = rng.uniform(0.02, 0.4)
        return np.full(3, r), fcl.Sphere(r)
    r, hl = rng.uniform(0.02, 0.3), rng.uniform(0.02, 0.5)
    return np.array([r, r, hl]), fcl.Cylinder(r, 2 * hl)


_NO_HULL = np.zeros((0, 3))


def _random_mesh(rng: np.random.Generator):
    """A mesh piece like the loader makes: a random convex hull of points, about its
    box centre: ``(half extents, hull vertices, fcl BVH of its triangles)``."""
    import trimesh

    pts = rng.normal(0, 1, (30, 3)) * rng.uniform(0.02, 0.3, 3)
    mesh = trimesh.convex.convex_hull(pts)
    v = np.asarray(mesh.vertices)
    centre = (v.max(0) + v.min(0)) / 2
    v = v - centre
    bvh = fcl.BVHModel()
    bvh.beginModel(len(v), len(mesh.faces))
    bvh.addSubModel(v, np.asarray(mesh.faces))
    bvh.endModel()
    return np.abs(v).max(0), v, bvh


@settings(max_examples=300, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), sb=st.sampled_from(list(_SHAPES)), spread=st.floats(0.0, 0.8))
def test_a_hull_vertex_inside_a_shape_is_a_collision_fcl_finds_too(seed, sb, spread):
    rng = np.random.default_rng(seed)
    Ra, Rb = _rotation(rng), _rotation(rng)
    ha, va, ga = _random_mesh(rng)
    hb, gb = _random_shape(rng, sb)
    hv = np.ascontiguousarray(va)
    ca, cb = np.zeros(3), rng.normal(0, spread, 3)
    a = fcl.CollisionObject(ga, fcl.Transform(Ra, ca))
    b = fcl.CollisionObject(gb, fcl.Transform(Rb, cb))
    hit = fcl.collide(a, b, fcl.CollisionRequest(), fcl.CollisionResult()) > 0
    if narrow.vertex_inside(hv, 0, len(va), Ra, ca, sb, Rb, cb, hb, 1e-6):
        assert hit


_KERNELS = (
    kernels.fk_rp,
    kernels.primitive_poses,
    kernels.broad_phase,
    kernels.check_batch,
    kernels.check_serial,
    kernels.check_one,
    kernels.masked_dijkstra,
    kernels.within_bounds,
    kernels.cheapest_motions,
)


def test_warm_up_compiles_the_production_signatures_once():
    kernels.warm_up()
    before = {f.__name__: len(f.signatures) for f in _KERNELS}
    assert all(n >= 1 for n in before.values())
    # a real check afterwards adds no new specialisation (warm-up used the same types)
    from mpv_planner.collision.checker import CheckerSettings, CollisionChecker
    from mpv_planner.model.scenario import load_scenario
    from mpv_planner.planning.graph import arcs
    from mpv_planner.planning.shortest_paths import masked_shortest_paths

    st_ = load_scenario("pick_and_place").setup()
    checker = CollisionChecker(st_.robot, st_.world, st_.cspace, CheckerSettings(threads=2))
    checker.are_valid(st_.start[None])
    checker.are_valid(np.repeat(st_.start[None], 40, axis=0))  # a threaded batch
    masked_shortest_paths(arcs(3, np.array([[0, 1], [1, 2]]), np.ones(2)), 0)
    after = {f.__name__: len(f.signatures) for f in _KERNELS}
    assert after == before


@settings(max_examples=150, deadline=None)
@given(st.integers(0, 2**31 - 1), st.integers(1, 12), st.integers(0, 40), st.integers(0, 40))
def test_cheapest_motions_equal_a_stable_sort_of_all_usable_motions(seed, k, lo, span):
    rng = np.random.default_rng(seed)
    N, M = 12, 40
    # few distinct values, so that ties are common
    da = rng.integers(0, 4, N).astype(float)
    db = rng.integers(0, 4, N).astype(float)
    da[rng.random(N) < 0.2] = np.inf
    tail, head = rng.integers(0, N, M), rng.integers(0, N, M)
    weight = rng.integers(1, 3, M).astype(float)
    motion_ok, node_ok = rng.random(M) < 0.7, rng.random(N) < 0.8
    hi = min(M, lo + span)
    got = kernels.cheapest_motions(da, db, tail, head, weight, motion_ok, node_ok, lo, hi, k)
    f = np.minimum(da[tail] + db[head], da[head] + db[tail]) + weight
    idx = np.arange(M)
    pool = idx[(idx >= lo) & (idx < hi) & motion_ok & node_ok[tail] & node_ok[head] & np.isfinite(f)]
    expected = pool[np.argsort(f[pool], kind="stable")][:k]
    assert got.tolist() == expected.tolist()


@pytest.mark.parametrize("chunks,lanes", [(1, 1), (1, 8), (2, 8), (3, 5), (7, 8), (2, 1)])
def test_threaded_batch_check_gives_the_serial_kernels_verdicts(chunks, lanes):
    from mpv_planner.collision.checker import CollisionChecker
    from mpv_planner.model.scenario import load_scenario

    st_ = load_scenario("object_displacement").setup()
    c = CollisionChecker(st_.robot, st_.world, st_.cspace)
    rng = np.random.default_rng(chunks)
    cs = c.cspace
    Q = np.clip(
        cs.interpolate(st_.start, st_.goal, rng.uniform(0, 1, 200)) + rng.normal(0, 0.2, (200, cs.dim)), *cs.bounds()
    )
    c.validity._refresh_static()
    tables = c.validity._tables()
    Qr = np.ascontiguousarray(cs.to_robot(Q))
    status, _, _ = kernels.check_batch(Qr, *tables, c.validity._order, lanes, chunks)
    R1, p1 = c.robot.fk_rp(Qr)
    Rw1, Cw1 = c.robot._primitive_poses_from(R1, p1)
    colliding, world, pairs, _ = kernels.broad_phase(R1, p1, Rw1, Cw1, Qr, *tables, c.validity._order)
    for_fcl = np.zeros(len(Q), dtype=bool)
    for_fcl[np.concatenate([world[:, 0], pairs[:, 0]])] = True
    free, hit, open_ = (status == kernels.FREE), (status == kernels.COLLIDING), (status == kernels.UNDECIDED)
    assert (free | hit | open_).all()
    # free: the serial pass finds no collision and leaves nothing for FCL
    assert not (colliding[free] | for_fcl[free]).any()
    # colliding: an exact collision, found by the serial pass too
    assert colliding[hit].all()
    # undecided (stopped at its first pair for FCL): the serial pass collides or asks FCL
    assert (colliding[open_] | for_fcl[open_]).all()
    assert free.any() and hit.any()


@pytest.mark.parametrize("module", ["broad", "batch", "distance", "certify", "packed", "deviation"])
def test_kernel_modules_record_the_digest_of_the_modules_they_compile_in(module):
    """numba keys a kernel's on-disk cache by its own file: a module whose kernels compile
    in functions of other files must change (its recorded digest) when they do."""
    import hashlib
    import importlib
    from pathlib import Path

    mod = importlib.import_module(f"mpv_planner.kernels.{module}")
    here = Path(mod.__file__).parent
    h = hashlib.sha256()
    for name in sorted(mod.DEPENDS):
        h.update((here / name).read_bytes())
    imported = {
        line.split()[1].rsplit(".", 1)[-1] + ".py"
        for line in Path(mod.__file__).read_text().splitlines()
        if line.startswith("from mpv_planner.kernels.")
    }
    assert imported <= set(mod.DEPENDS), f"{module}.py imports kernel modules missing from DEPENDS"
    assert mod.DEPENDS_DIGEST == h.hexdigest(), (
        f"a module {module}.py compiles in changed: set DEPENDS_DIGEST in kernels/{module}.py to {h.hexdigest()!r}"
    )
