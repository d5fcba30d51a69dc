"""Real robots from the ``example-robot-data`` wheel (the ``robots`` extra), loaded from
its files unmodified, and a pure-FCL reference checker on their true geometry."""

from __future__ import annotations

from functools import cache

import fcl
import numpy as np
import pytest
import yourdfpy

from mpv_planner.errors import RobotModelError
from mpv_planner.model.meshes import read_mesh
from mpv_planner.model.robot import RobotModel, load_robot
from mpv_planner.model.uris import find_package, resolve_uri
from mpv_planner.model.world import Obstacle

ERD = "package://example-robot-data/robots/"
URDFS = {
    "panda": ERD + "panda_description/urdf/panda.urdf",
    "ur5": ERD + "ur_description/urdf/ur5_robot.urdf",
    "pr2": ERD + "pr2_description/urdf/pr2.urdf",
    "baxter": ERD + "baxter_description/urdf/baxter.urdf",
}
"""The mesh robots of the tests and benchmarks, by short name."""
SRDFS = {"baxter": ERD + "baxter_description/srdf/baxter_manipulation.srdf"}
"""SRDFs used with them: Baxter's collision meshes overlap in most configurations
(its SRDF disables those pairs as "User"); the others get a computed ACM."""


def require_example_robot_data() -> None:
    """Skip the calling test when the ``example-robot-data`` wheel is not installed."""
    try:
        find_package("example-robot-data")
    except RobotModelError:
        pytest.skip("example-robot-data is not installed (pip install -e '.[robots]')")


@cache
def real_robot(name: str) -> RobotModel:
    """One of :data:`URDFS`, loaded once per test session."""
    require_example_robot_data()
    return load_robot(URDFS[name], srdf=SRDFS.get(name))


def near_obstacles(robot: RobotModel, n: int, seed: int, mesh_model: str = "triangles") -> list[Obstacle]:
    """``n`` boxes, spheres and cylinders placed 0.1-0.3 m from the origins of moving
    links in random configurations, so that random states often touch them; one that
    touches the robot (its meshes as ``mesh_model``) in more than a third of 60 random
    states (a link that never moves) is drawn again."""
    from mpv_planner.collision.checker import CheckerSettings, CollisionChecker
    from mpv_planner.model.cspace import ConfigurationSpace
    from mpv_planner.model.world import World

    rng = np.random.default_rng(seed)
    moving = sorted({p.link for p in robot.primitives if robot.link_joints[p.link]})
    cspace = ConfigurationSpace.from_robot(robot)
    probe = rng.uniform(robot.lower, robot.upper, size=(60, robot.dof))
    out: list[Obstacle] = []
    for _attempt in range(50 * n):
        if len(out) == n:
            break
        q = rng.uniform(robot.lower, robot.upper)
        _, p = robot.fk_rp(q)
        direction = rng.normal(size=3)
        offset = direction / np.linalg.norm(direction) * rng.uniform(0.1, 0.3)
        centre = p[0, moving[rng.integers(len(moving))]] + offset
        kind = ("box", "sphere", "cylinder")[len(out) % 3]
        size: tuple[float, ...]
        if kind == "box":
            size = tuple(rng.uniform(0.02, 0.12, 3))
        elif kind == "sphere":
            size = (float(rng.uniform(0.02, 0.06)),)
        else:
            size = (float(rng.uniform(0.01, 0.05)), float(rng.uniform(0.05, 0.2)))
        rpy = tuple(rng.uniform(-np.pi, np.pi, 3))
        ob = Obstacle(f"o{len(out)}", kind, size, tuple(centre), rpy)
        world = World.from_obstacles([ob], frame=robot.root_link)
        checker = CollisionChecker(
            robot, world, cspace, CheckerSettings(self_collision=False, threads=1, mesh_model=mesh_model)
        )
        if checker.are_valid(probe).mean() >= 2 / 3:
            out.append(ob)
    return out


class ReferenceChecker:
    """Brute-force FCL on the URDF's true geometry: every collision element of every
    link (a mesh as one BVH of the whole file, read again here), every obstacle, every
    link pair outside ``allowed``. Bounding spheres of the elements (all vertices
    inside) skip the pairs that cannot touch."""

    def __init__(self, robot: RobotModel, obstacles: list[Obstacle], allowed: frozenset) -> None:
        urdf = yourdfpy.URDF.load(
            robot.source, build_scene_graph=False, load_meshes=False, build_collision_scene_graph=False
        )
        base = robot.source.rsplit("/", 1)[0]
        self.robot = robot
        self.elements = []  # (link index, origin 4x4, fcl object, radius)
        for lk in urdf.robot.links:
            for c in lk.collisions:
                g = c.geometry
                T = np.eye(4) if c.origin is None else np.asarray(c.origin, dtype=float)
                if g.mesh is not None:
                    scale = np.ones(3) if g.mesh.scale is None else np.broadcast_to(g.mesh.scale, (3,))
                    v, f = read_mesh(resolve_uri(g.mesh.filename, base), scale, link=lk.name, uri=g.mesh.filename)
                    geom = fcl.BVHModel()
                    geom.beginModel(len(v), len(f))
                    geom.addSubModel(v, f)
                    geom.endModel()
                    radius = float(np.linalg.norm(v, axis=1).max())
                elif g.box is not None:
                    geom, radius = fcl.Box(*g.box.size), 0.5 * float(np.linalg.norm(g.box.size))
                elif g.sphere is not None:
                    geom, radius = fcl.Sphere(g.sphere.radius), float(g.sphere.radius)
                else:
                    r, length = g.cylinder.radius, g.cylinder.length
                    geom, radius = fcl.Cylinder(r, length), float(np.hypot(r, length / 2))
                self.elements.append((robot.link_index(lk.name), T, fcl.CollisionObject(geom), radius))
        self.obstacles = [
            (
                fcl.CollisionObject(
                    fcl.Box(*o.size)
                    if o.shape == "box"
                    else fcl.Sphere(o.size[0])
                    if o.shape == "sphere"
                    else fcl.Cylinder(*o.size),
                    fcl.Transform(o.rotation, np.asarray(o.xyz, dtype=float)),
                ),
                np.asarray(o.xyz, dtype=float),
                o.bounding_radius,
            )
            for o in obstacles
        ]
        self.allowed = allowed
        self.req = fcl.CollisionRequest()

    def colliding(self, q: np.ndarray) -> bool:
        """Whether robot configuration ``q`` collides (world or self)."""
        T = self.robot.fk(q)[0]
        centres = []
        for link, origin, obj, _ in self.elements:
            P = T[link] @ origin
            obj.setRotation(P[:3, :3])
            obj.setTranslation(P[:3, 3])
            centres.append(P[:3, 3])
        for i, (_, _, obj, r) in enumerate(self.elements):
            for ob, c, ro in self.obstacles:
                if np.linalg.norm(centres[i] - c) <= r + ro + 1e-6 and fcl.collide(obj, ob, self.req) > 0:
                    return True
        n = len(self.elements)
        for i in range(n):
            li, _, oi, ri = self.elements[i]
            for j in range(i + 1, n):
                lj, _, oj, rj = self.elements[j]
                if li == lj or (min(li, lj), max(li, lj)) in self.allowed:
                    continue
                if np.linalg.norm(centres[i] - centres[j]) <= ri + rj + 1e-6 and fcl.collide(oi, oj, self.req) > 0:
                    return True
        return False
