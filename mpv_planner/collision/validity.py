"""State validity: whether configurations are inside the C-space's bounds and free of
collision (OMPL's ``StateValidityChecker``), batched over configurations.

Every state, batched or single, goes through one fused compiled pass
(:func:`mpv_planner.kernels.check_batch` / :func:`~mpv_planner.kernels.check_serial` /
:func:`~mpv_planner.kernels.check_one`): forward kinematics of the links the locks
leave free (links held by the locks are posed once per change of the C-space, and
checked against as fixed geometry), a conservative broad phase (link and primitive
bounding spheres against boxes, then the separating-axis test of the boxes) that
computes a primitive's pose only when a test reaches it, runs the tests that collide
most often first and stops a state at its first collision; box–box pairs are decided
exactly by the separating-axis test, the other pairs by GJK on their true shapes
(:mod:`mpv_planner.kernels.gjk`), and FCL is called only for the pairs GJK cannot
settle: shapes within a micrometre of touching, and, under ``mesh_model="triangles"``,
mesh pieces whose convex hulls overlap (their triangles decide). The broad phase never
discards a colliding pair, so the verdicts are those of FCL (or of the exact tests) on
every pair.

The kernels read the robot's and the scene's tables packed once per change of world or
C-space (:func:`mpv_planner.kernels.pack`); the robot's tables are built in
:mod:`.tables`, the obstacles in :mod:`.obstacles`, FCL geometry in :mod:`.geometry`
and the allowed pairs in :mod:`.acm`.
"""

from __future__ import annotations

import threading
from collections.abc import Iterable

import fcl
import numba
import numpy as np

from mpv_planner import kernels
from mpv_planner.collision import packed
from mpv_planner.collision.acm import allowed_pairs
from mpv_planner.collision.geometry import fcl_geometry, link_meshes
from mpv_planner.collision.joint_cells import joint_cells, no_cells
from mpv_planner.collision.obstacles import ObstacleTable
from mpv_planner.collision.settings import CheckerSettings, CollisionStats
from mpv_planner.collision.tables import pack_tables, robot_tables
from mpv_planner.errors import ConfigurationError
from mpv_planner.model.cspace import ConfigurationSpace
from mpv_planner.model.robot import RobotModel
from mpv_planner.model.world import World

_MARGIN = 1e-9
_SAT_MARGIN = 1e-6
"""Slack of the conservative box filters [m]: boxes closer than this count as overlapping,
so rounding never drops a colliding pair (the exact box-box test uses none)."""
_CHUNK = 4096
"""Most states per compiled batch."""
_RESORT = 256
"""States checked between two re-orderings of the broad phase's tests by their collision
counts (:meth:`CollisionChecker._learn_order`): a sort of a few hundred tests costs about
one state's check."""
_PARALLEL_MIN = 16
_PARALLEL_WORK = 4096
"""A batch is split across threads from ``_PARALLEL_MIN`` states and ``_PARALLEL_WORK``
primitive-states (states times robot primitives) on: below that a parallel launch
(20-30 µs here) costs more than it saves. Measured on a 2-core machine: the PR2 (197
primitives, threaded from 16 states) gains from 16 states, the youBot (42, threaded from
98) from about 128."""
_LAUNCH_LOCK = threading.Lock()
_SERIALIZE_LAUNCHES: bool | None = None  # None until the first launch names numba's threading layer


def _parallel(kernel, *args):
    """Call a ``parallel=True`` kernel, one launch at a time if numba's threading layer
    needs it (its "workqueue" fallback aborts on concurrent launches from several
    threads; the OpenMP and TBB layers do not)."""
    global _SERIALIZE_LAUNCHES
    if _SERIALIZE_LAUNCHES is False:
        return kernel(*args)
    with _LAUNCH_LOCK:
        out = kernel(*args)
        _SERIALIZE_LAUNCHES = numba.threading_layer() == "workqueue"
    return out


class StateValidity:
    """Validity of configurations in one C-space and world (see the module).

    Args:
        robot: the robot model.
        world: obstacles (read when built: call :meth:`set_world` after the world changes).
        cspace: the C-space whose bounds, locks and restrictions define validity
            (read live: edits of the C-space apply at once).
        settings: resolution and self-collision options.
        allowed: allowed self-collision link pairs; computed (and cached) by default.
        stats: the counters to add the checks to.

    For one thread at a time (its FCL objects are posed in place per query).
    """

    def __init__(
        self,
        robot: RobotModel,
        world: World,
        cspace: ConfigurationSpace,
        settings: CheckerSettings | None = None,
        allowed: Iterable[tuple[int, int]] | None = None,
        stats: CollisionStats | None = None,
    ) -> None:
        self.robot = robot
        self.cspace = cspace
        self.settings = settings or CheckerSettings()
        self.stats = stats if stats is not None else CollisionStats()
        prims = robot.primitives
        hulls = self.settings.mesh_model == "hulls"
        model = self.settings.mesh_model
        self._prim_objs = [fcl.CollisionObject(fcl_geometry(p, model), fcl.Transform()) for p in prims]
        self._prim_objs2 = [fcl.CollisionObject(fcl_geometry(p, model), fcl.Transform()) for p in prims]
        # links made of mesh pieces only: FCL decides such a link once per state and
        # partner, on all its triangles, instead of once per pair of pieces
        meshes = {} if hulls else link_meshes(robot)
        self._link_objs = {k: fcl.CollisionObject(m, fcl.Transform()) for k, m in meshes.items()}
        self._link_objs2 = {k: fcl.CollisionObject(m, fcl.Transform()) for k, m in meshes.items()}
        self._prim_link = [p.link for p in prims]
        self._prim_inv = [(p.origin[:3, :3].T.copy(), p.origin[:3, 3].copy()) for p in prims]
        if allowed is None:
            allowed = (
                allowed_pairs(robot, self.settings.allowed_samples, mesh_model=model)
                if self.settings.self_collision
                else ()
            )
        self.allowed = frozenset(tuple(sorted(a)) for a in allowed)
        t = robot_tables(robot, self.allowed, self.settings.self_collision)
        self._prim_radius, self._prim_half, self._prim_shape = t.prim_radius, t.prim_half, t.prim_shape
        self._hull_v, self._hull_off = t.hull_v, t.hull_off
        self._self_a, self._self_b, self._lp_a, self._lp_b = t.self_a, t.self_b, t.lp_a, t.lp_b
        self._glinks, self._glink_c, self._glink_r = t.glinks, t.glink_c, t.glink_r
        self._glink_box_c, self._glink_box_h, self._glink_prims = t.glink_box_c, t.glink_box_h, t.glink_prims
        self._lp_ga, self._lp_gb = t.lp_ga, t.lp_gb
        self._cells = joint_cells(robot, t, model) if self.settings.joint_cells else no_cells(len(t.lp_a))
        self._prim_is_mesh = self._prim_shape == kernels.MESH
        if hulls:  # the kernels decide a piece with hull vertices exactly, as its hull
            has_hull = np.diff(self._hull_off) > 0
            self._prim_shape = np.where(self._prim_is_mesh & has_hull, kernels.HULL, self._prim_shape)
        self._req = fcl.CollisionRequest()
        self._dreq = fcl.DistanceRequest()
        # pairs and links whose verdict cannot change in the current C-space (see
        # _refresh_static); all checked until the first query says otherwise
        self._lp_active = np.ones(len(self._lp_a), dtype=bool)
        self._glink_world = np.ones(len(self._glinks), dtype=bool)
        self._static_for: tuple | None = None
        # the order of the broad phase's tests (geometry link g against the world: g;
        # link pair k: G + k), most often colliding first, from the counts of the tests
        # that found each collision (see _learn_order)
        n_tests = len(self._glinks) + len(self._lp_a)
        self._order = np.arange(n_tests, dtype=np.int64)
        self._hits = np.zeros(n_tests, dtype=np.int64)
        self._unsorted = 0
        self.travel_cache: np.ndarray | None = None
        """The certified check's travel table (:func:`~.certified.travel_of`), once built."""
        # links held by the locks, posed once per change of the C-space (see _refresh_static)
        L, P = len(robot.link_names), len(prims)
        self._held_link = np.zeros(L, dtype=bool)
        self._held_RL = np.tile(np.eye(3), (L, 1, 1))
        self._held_pL = np.zeros((L, 3))
        self._held_Rw = np.tile(np.eye(3), (P, 1, 1))
        self._held_Cw = np.zeros((P, 3))
        self._packed: tuple | None = None  # the kernels' tables, packed per change (see _tables)
        self._one: tuple | None = None  # check_one's Data buffers (work, iwork)
        # _valid_one's robot configuration, verdict and hit test: views of check_one's
        # buffers once packed (the configuration is the C-space reference until then)
        self._one_status = np.zeros(1, dtype=np.int8)
        self._one_hit = np.full(1, -1, dtype=np.int64)
        self._one_q = np.zeros((1, robot.dof))
        self.set_world(world)

    def _threads(self) -> int:
        # numba's count is per calling thread (numba.set_num_threads), so it is read per batch
        return self.settings.threads or numba.get_num_threads()

    @property
    def self_pairs(self) -> list[tuple[int, int]]:
        """Primitive index pairs checked for self-collision."""
        return list(zip(self._self_a.tolist(), self._self_b.tolist()))

    def set_world(self, world: World, changed: Iterable[str] | None = None) -> None:
        """Use the obstacles of ``world`` from now on.

        Args:
            world: the obstacles.
            changed: names of the obstacles that differ from the world the checker had
                (added, moved, replaced or removed); only those are re-read, in
                O(len(changed)) (:class:`~mpv_planner.collision.obstacles.ObstacleTable`).
                None re-reads them all.
        """
        self.world = world
        self.world_version = world.version
        table = getattr(self, "_table", None)
        if table is None:
            table = self._table = ObstacleTable()
            changed = None
        table.sync(world, changed)
        self._obstacles = table.obstacles
        self._obs_objs = table.objects
        self._obs_R, self._obs_c, self._obs_half, self._obs_shape = table.R, table.c, table.half, table.shape
        self._obs_radius, self._obs_c_local = table.radius, table.c_local
        self._obs_R_cat = table.R_cat()
        self._obs_is_cyl = self._obs_shape == kernels.CYLINDER
        self._obs_is_sph = self._obs_shape == kernels.SPHERE
        self._obs_round = self._obs_is_cyl | self._obs_is_sph
        self._packed = None
        self._one = None

    def _refresh_static(self) -> None:
        """Skip the checks whose verdict is the same for every configuration.

        With joints locked, two links whose kinematic paths differ only by locked (or
        non-planning) joints keep their relative pose, and a link moved by no free joint
        keeps its pose in the world: their verdict is one and the same for every state
        of the C-space. They are evaluated once, at one configuration; when all of them
        are free there they are skipped from then on, otherwise (every state would
        collide) they stay checked. Exact: no verdict changes. Recomputed when the
        C-space (locks) or the world changes.
        """
        sig = (id(self.cspace), self.cspace.version, self.world_version, len(self._obstacles))
        if sig == self._static_for:
            return
        self._static_for = sig
        self._packed = None
        self._one = None
        self._one_q = np.array(self.cspace.reference, dtype=float).reshape(1, -1)
        self._lp_active[:] = True
        self._glink_world[:] = True
        free = set(self.cspace.free_joints)
        lj = self.robot.link_joints
        self._fold_held(free)
        const_lp = np.array(
            [not ((lj[a] ^ lj[b]) & free) for a, b in zip(self._lp_a.tolist(), self._lp_b.tolist())], dtype=bool
        )
        static = np.array([not (lj[g] & free) for g in self._glinks.tolist()], dtype=bool)
        if not len(self._obstacles):
            static[:] = False
        if not (const_lp.any() or static.any()):
            return
        q0 = self.cspace.constrain((self.cspace.lower + self.cspace.upper) / 2.0)
        if self._collision_free(q0[None], lp_active=const_lp, glink_world=static)[0]:
            self._lp_active[const_lp] = False
            self._glink_world[static] = False

    def _fold_held(self, free: set[str]) -> None:
        """Pose the links that no free joint moves, and their primitives, once.

        A link whose kinematic chain has no free joint (every joint on it locked or not
        a planning joint) has one pose in every state of the C-space: the fused kernel
        copies it in instead of running its forward kinematics and primitive poses per
        state, so that self-collision against a held arm is a test against fixed
        geometry whose bounding spheres and boxes are already placed. Exact for states
        that hold the locks (every state :meth:`are_valid` accepts: a locked joint's
        bounds are its lock value, within the bounds tolerance).
        """
        lj = self.robot.link_joints
        held = np.array([not (lj[i] & free) for i in range(len(lj))], dtype=bool)
        self._held_link[:] = held
        if not held.any() or not self.robot.primitives:
            return
        q0 = self.cspace.constrain((self.cspace.lower + self.cspace.upper) / 2.0)
        RL, pL = self.robot.fk_rp(self.cspace.to_robot(q0[None]))
        Rw, Cw = self.robot._primitive_poses_from(RL, pL)
        self._held_RL[:], self._held_pL[:] = RL[0], pL[0]
        self._held_Rw[:], self._held_Cw[:] = Rw[0], Cw[0]

    def _learn_order(self, hit_by: np.ndarray) -> None:
        """Count the tests that found collisions (``hit_by``: test id per state, -1 for
        none) and, every ``_RESORT`` states, order the tests by that count, most often
        colliding first: a colliding state then usually stops at its first tests. The
        order changes the work, never a verdict."""
        hit = hit_by[hit_by >= 0]
        if hit.size:
            self._hits += np.bincount(hit, minlength=self._hits.size)
        self._checked(hit_by.size)

    def _checked(self, states: int) -> None:
        """Count ``states`` more states checked (their collisions already counted in
        ``_hits``) and re-order the tests once ``_RESORT`` have been since the last time."""
        self._unsorted += states
        if self._unsorted >= _RESORT:
            self._unsorted = 0
            self._order[:] = np.argsort(-self._hits, kind="stable")

    def _tables(self) -> tuple:
        """The kernels' tables packed (:func:`kernels.pack`: ``fb, ib, bb, meta``), with the
        tests that can change their verdict: built once per change of world or C-space."""
        if self._packed is None:
            self._packed = self._pack(self._lp_active, self._glink_world)
        return self._packed

    def _pack(self, lp_active: np.ndarray, glink_world: np.ndarray) -> tuple:
        """The kernels' tables packed (:func:`~mpv_planner.collision.tables.pack_tables`),
        checking the link pairs ``lp_active`` and the geometry links ``glink_world``
        against the world."""
        return pack_tables(self, lp_active, glink_world, _MARGIN, _SAT_MARGIN)

    def _pose(self, p: int, R: np.ndarray, c: np.ndarray, which: int):
        """The FCL object that stands for primitive ``p`` posed at (R, c), and the key that
        identifies what it covers: its whole link's triangles for a mesh-only link."""
        link = self._prim_link[p]
        if link in self._link_objs:
            ob = (self._link_objs if which == 0 else self._link_objs2)[link]
            oRt, op = self._prim_inv[p]
            RL = R @ oRt  # the link pose from the primitive's: T_link = T_prim T_origin^-1
            ob.setRotation(RL)
            ob.setTranslation(c - RL @ op)
            return ob, ("link", link)
        ob = (self._prim_objs if which == 0 else self._prim_objs2)[p]
        ob.setRotation(R)
        ob.setTranslation(c)
        return ob, ("prim", p)

    def _narrow(self, world: np.ndarray, pairs: np.ndarray, Rw, Cw, colliding: np.ndarray) -> None:
        """FCL on the pairs the broad phase left open, skipping states already colliding
        and pairs whose link-level check was already made."""
        obs, req = self._obs_objs, self._req
        n = 0
        done: set = set()
        for s, p, o in world.tolist():
            if colliding[s]:
                continue
            link = self._prim_link[p]
            if link in self._link_objs:
                if (s, link, o) in done:
                    continue
                done.add((s, link, o))
            ob, _ = self._pose(p, Rw[s, p], Cw[s, p], 0)
            n += 1
            if fcl.collide(ob, obs[o], req, fcl.CollisionResult()) > 0:
                colliding[s] = True
        for s, a, b in pairs.tolist():
            if colliding[s]:
                continue
            la, lb = self._prim_link[a], self._prim_link[b]
            ka = la if la in self._link_objs else -1 - a
            kb = lb if lb in self._link_objs else -1 - b
            if (s, ka, kb) in done:
                continue
            done.add((s, ka, kb))
            oa, _ = self._pose(a, Rw[s, a], Cw[s, a], 0)
            ob, _ = self._pose(b, Rw[s, b], Cw[s, b], 1)
            n += 1
            if fcl.collide(oa, ob, req, fcl.CollisionResult()) > 0:
                colliding[s] = True
        self.stats.narrow += n

    def _collision_free(
        self, Q_full: np.ndarray, lp_active: np.ndarray | None = None, glink_world: np.ndarray | None = None
    ) -> np.ndarray:
        """Collision verdicts (True = free) for full configurations that hold the locks.

        Args:
            Q_full: (B, n) full configurations, locked joints at their lock values
                (within the bounds tolerance); other bounds ignored.
            lp_active: link pairs to check for self-collision; default those whose
                verdict can change (:meth:`_refresh_static`).
            glink_world: geometry links to check against the world; default likewise.

        Notes:
            By default every state goes through the fused kernel
            (:func:`kernels.check_batch` on ``settings.threads`` threads for a large
            batch, :func:`kernels.check_serial` for a small one): forward kinematics
            of the links the locks leave free, lazy primitive poses, the tests most
            often colliding first. Two boxes are decided there by the exact
            separating-axis test, other pairs by GJK; a state with a pair GJK leaves
            undecided (near touching, or mesh pieces whose hulls overlap under the
            triangle model) goes through :meth:`_with_fcl`. With explicit masks, every state goes through
            :meth:`_with_fcl` (no held links are folded).
        """
        B = len(Q_full)
        if B == 0 or not self.robot.primitives:
            return np.ones(B, dtype=bool)
        Q_robot = self.cspace.to_robot(Q_full)
        if lp_active is not None and glink_world is not None:
            return ~self._with_fcl(Q_robot, self._pack(lp_active, glink_world))
        self._refresh_static()
        tables = self._tables()
        Q_robot = np.ascontiguousarray(Q_robot)
        chunks = 1
        if B >= _PARALLEL_MIN and B * len(self._prim_radius) >= _PARALLEL_WORK:
            chunks = max(1, min(self._threads(), B // (_PARALLEL_MIN // 2)))
        if chunks > 1:
            status, exact, hit_by = _parallel(
                kernels.check_batch, Q_robot, *tables, self._order, self.settings.lanes, chunks
            )
        else:
            # one chunk: no parallel launch (whose idle workers also spin for a while)
            status = np.empty(B, dtype=np.int8)
            hit_by = np.empty(B, dtype=np.int64)
            exact = kernels.check_serial(Q_robot, *tables, self._order, self.settings.lanes, status, hit_by)
        self._learn_order(hit_by)
        self.stats.exact += exact
        colliding = status == kernels.COLLIDING
        todo = np.flatnonzero(status == kernels.UNDECIDED)
        if todo.size:
            colliding[todo] = self._with_fcl(Q_robot[todo], tables)
        return ~colliding

    def _with_fcl(self, Q_robot: np.ndarray, tables: tuple) -> np.ndarray:
        """Collision verdicts (True = colliding) of robot configurations with FCL on the
        pairs the broad phase leaves open: every pose computed
        (:func:`kernels.broad_phase`), then :meth:`_narrow`."""
        RL, pL = self.robot.fk_rp(np.ascontiguousarray(Q_robot))
        Rw, Cw = self.robot._primitive_poses_from(RL, pL)
        colliding, world, pairs, exact = kernels.broad_phase(
            RL, pL, Rw, Cw, np.ascontiguousarray(Q_robot), *tables, self._order
        )
        self.stats.exact += exact
        if len(world) or len(pairs):
            self._narrow(world, pairs, Rw, Cw, colliding)
        return colliding

    def _valid_one(self, q_full: np.ndarray) -> bool:
        """Validity of one full configuration of the right size: one compiled call
        (:func:`kernels.check_one`: finite, bounds, fused check) into preallocated
        buffers, FCL only if the kernel leaves the state undecided.

        Raises:
            ConfigurationError: non-finite values.
        """
        if not self.robot.primitives:
            return bool(self.cspace.within_bounds(self.cspace.check_full(q_full)))
        self._refresh_static()
        one = self._one
        if one is None:
            robot = self.robot
            L, P = len(robot.link_names), len(robot.primitives)
            work, iwork = kernels.one_buffers(L, P, len(self._glinks), self._glink_prims.shape[1], robot.dof)
            qr, self._one_status, self._one_hit = kernels.one_views(work, iwork, robot.dof)
            qr[:] = self._one_q  # the reference values of the non-planning joints
            self._one_q = qr
            one = self._one = (work, iwork)
        status, hit = self._one_status, self._one_hit
        Q_robot = self._one_q
        exact = kernels.check_one(q_full, *self._tables(), self._order, *one)
        if exact < 0:
            if exact == -1:
                self.cspace.check_full(q_full)  # raises, naming the values
            return False
        self.stats.exact += exact
        h = int(hit[0])
        if h >= 0:
            self._hits[h] += 1
        self._checked(1)
        verdict = int(status[0])
        if verdict == kernels.UNDECIDED:
            return not bool(self._with_fcl(Q_robot, self._tables())[0])
        return verdict == kernels.FREE

    def are_valid(self, Q: np.ndarray) -> np.ndarray:
        """Validity of a batch of full configurations.

        Args:
            Q: (B, n) full configurations (planning joints).

        Returns:
            (B,) bool: inside the current bounds and collision-free.

        Raises:
            ConfigurationError: wrong shape or non-finite values.
        """
        Q = np.atleast_2d(np.asarray(Q, dtype=float))
        if packed.applies(self):
            got = packed.states_free(self, Q)
            if got is not None:
                return got[0]
        Q = self.cspace.check_full(Q)
        out = self.cspace.within_bounds(Q)
        self.stats.states += len(Q)
        idx = np.flatnonzero(out)
        for start in range(0, idx.size, _CHUNK):
            part = idx[start : start + _CHUNK]
            out[part] = self._collision_free(Q[part])
        if self.settings.padding > 0.0:
            idx = np.flatnonzero(out)
            out[idx] = self._clear(Q[idx])
        return out

    def _clear(self, Q_full: np.ndarray) -> np.ndarray:
        """Whether each collision-free full configuration keeps the padding from the
        obstacles and the links it may hit (:func:`kernels.states_clear`)."""
        if not len(Q_full) or not self.robot.primitives:
            return np.ones(len(Q_full), dtype=bool)
        self._refresh_static()
        Qr = np.ascontiguousarray(self.cspace.to_robot(Q_full))
        return kernels.states_clear(Qr, *self._tables(), float(self.settings.padding))

    def is_valid(self, q: np.ndarray) -> bool:
        """Validity of one full configuration (see :meth:`are_valid`)."""
        q = np.asarray(q, dtype=float)
        if q.ndim != 1:
            raise ConfigurationError(f"is_valid takes one configuration, got shape {q.shape}")
        if q.shape != (self.cspace.dim,):
            self.cspace.check_full(q)  # raises, naming the sizes
        if not q.flags.c_contiguous:
            q = q.copy()  # one compiled specialisation, for contiguous vectors
        self.stats.states += 1
        if self.settings.padding > 0.0:
            return self._valid_one(q) and bool(self._clear(q[None])[0])
        return self._valid_one(q)

    def explain(self, q: np.ndarray) -> str:
        """Why one configuration is invalid (for error messages), or ``"valid"``."""
        q = self.cspace.check_full(np.asarray(q, dtype=float))
        out = self.cspace.out_of_bounds_joints(q)
        if out:
            return f"joints outside their current limits: {out}"
        Rw, Cw = self.robot.primitive_poses(self.cspace.to_robot(q[None]))
        names = self.robot.link_names
        hits = []
        for p, prim in enumerate(self.robot.primitives):
            ob = self._prim_objs[p]
            ob.setRotation(Rw[0, p])
            ob.setTranslation(Cw[0, p])
            for o, obst in enumerate(self._obstacles):
                if fcl.collide(ob, self._obs_objs[o], self._req, fcl.CollisionResult()) > 0:
                    hits.append(f"link {names[prim.link]} hits obstacle {obst.name}")
        for a, b in self.self_pairs:
            oa, ob = self._prim_objs[a], self._prim_objs2[b]
            oa.setRotation(Rw[0, a])
            oa.setTranslation(Cw[0, a])
            ob.setRotation(Rw[0, b])
            ob.setTranslation(Cw[0, b])
            if fcl.collide(oa, ob, self._req, fcl.CollisionResult()) > 0:
                prims = self.robot.primitives
                hits.append(f"self-collision {names[prims[a].link]} / {names[prims[b].link]}")
        return "; ".join(sorted(set(hits))) if hits else "valid"
