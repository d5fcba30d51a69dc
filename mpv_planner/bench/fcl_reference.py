"""A collision reference independent of the compiled kernels: brute-force python-fcl on the
robot's URDF collision geometry, for tests and benchmarks that check what the planner returns."""

from __future__ import annotations

import fcl
import numpy as np
import yourdfpy

from mpv_planner.errors import RobotModelError
from mpv_planner.model.meshes import read_mesh
from mpv_planner.model.robot import RobotModel
from mpv_planner.model.uris import resolve_uri
from mpv_planner.model.world import Obstacle

__all__ = ["ReferenceChecker", "path_contacts"]


class ReferenceChecker:
    """Brute-force FCL on the URDF's true geometry: every collision element of every
    link (a mesh as one BVH of the whole file, read again here), every obstacle, every
    link pair outside ``allowed``. Bounding spheres of the elements (all vertices
    inside) skip the pairs that cannot touch.

    Args:
        robot: the robot (its URDF is read again from :attr:`RobotModel.source`).
        obstacles: the world's obstacles.
        allowed: link index pairs ``(i, j)``, i < j, never checked against each other.

    Raises:
        RobotModelError: the robot has no URDF file (built from XML alone).
    """

    def __init__(self, robot: RobotModel, obstacles: list[Obstacle], allowed: frozenset) -> None:
        if robot.source is None:
            raise RobotModelError(f"robot {robot.name!r} has no URDF file to read the reference geometry from")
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
        links = np.array([e[0] for e in self.elements], dtype=np.int64)
        self._radius = np.array([e[3] for e in self.elements], dtype=float)
        self._ob_centre = np.array([c for _, c, _ in self.obstacles], dtype=float).reshape(-1, 3)
        self._ob_radius = np.array([r for _, _, r in self.obstacles], dtype=float)
        lo, hi = np.minimum.outer(links, links), np.maximum.outer(links, links)
        allowed_pair = np.array(
            [[(int(a), int(b)) in allowed for a, b in zip(ra, rb, strict=True)] for ra, rb in zip(lo, hi, strict=True)],
            dtype=bool,
        ).reshape(len(links), len(links))
        # each element pair once (i < j), never within a link or an allowed pair
        self._checked = np.triu(links[:, None] != links[None], 1) & ~allowed_pair

    def colliding(self, q: np.ndarray) -> bool:
        """Whether robot configuration ``q`` collides (world or self).

        Bounding spheres screen the element pairs in one array operation; FCL decides
        every pair they do not separate.
        """
        T = self.robot.fk(q)[0]
        centres = np.empty((len(self.elements), 3))
        for i, (link, origin, obj, _) in enumerate(self.elements):
            P = T[link] @ origin
            obj.setRotation(P[:3, :3])
            obj.setTranslation(P[:3, 3])
            centres[i] = P[:3, 3]
        if self.obstacles:
            d = np.linalg.norm(centres[:, None] - self._ob_centre[None], axis=-1)
            for i, k in np.argwhere(d <= self._radius[:, None] + self._ob_radius[None] + 1e-6).tolist():
                if fcl.collide(self.elements[i][2], self.obstacles[k][0], self.req) > 0:
                    return True
        d = np.linalg.norm(centres[:, None] - centres[None], axis=-1)
        near = self._checked & (d <= self._radius[:, None] + self._radius[None] + 1e-6)
        for i, j in np.argwhere(near).tolist():
            if fcl.collide(self.elements[i][2], self.elements[j][2], self.req) > 0:
                return True
        return False


def path_contacts(checker, path: np.ndarray, step: float) -> int:
    """States of ``path`` (full configurations of ``checker``'s C-space), densified at most
    ``step`` [rad] apart, that collide under a :class:`ReferenceChecker` of the checker's
    robot, world and allowed pairs.

    Notes:
        O(L / step) states, each O(E (O + E)) FCL calls at worst for E collision
        elements and O obstacles (bounding spheres skip most).
    """
    from mpv_planner.planning.metrics import densify

    cs = checker.cspace
    ref = ReferenceChecker(checker.robot, list(checker.world), frozenset(checker.allowed))
    D = densify(np.atleast_2d(np.asarray(path, dtype=float)), step, cs.distance, cs.interpolate)
    return sum(ref.colliding(q) for q in cs.to_robot(D))
