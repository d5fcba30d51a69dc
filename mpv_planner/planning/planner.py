"""The MPV planner facade: rank once, apply changes, recover fast.

>>> planner = MPVPlanner(robot, world, cspace, settings)
>>> planner.rank(start, goal)          # roadmap, topology, diverse paths, Algorithm 1
>>> planner.apply([LockJoint("joint2", 0.3), AddObstacle(...)])
>>> result = planner.recover()         # Algorithm 2, valid in the changed C-space
>>> planner.reference                  # the path the robot follows: result.path now

The planner never imports rclpy; the ROS node and the CLI drive it.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import replace
from pathlib import Path

import numpy as np
from scipy.spatial import cKDTree

from mpv_planner.collision.checker import CollisionChecker
from mpv_planner.collision.obstacles import changed_obstacles
from mpv_planner.collision.records import record_of
from mpv_planner.errors import PlanningError, RoadmapError
from mpv_planner.model.changes import Change, SetGoal, apply_changes, changed_goal
from mpv_planner.model.cspace import ConfigurationSpace
from mpv_planner.model.robot import RobotModel
from mpv_planner.model.settings import PlannerSettings
from mpv_planner.model.world import World
from mpv_planner.planning.connection import connect_start_goal
from mpv_planner.planning.diverse import DiverseSettings, coarsely_diverse_paths
from mpv_planner.planning.graph import path_edges
from mpv_planner.planning.path_metric import path_metric
from mpv_planner.planning.path_shortening import shorten_ranked_paths
from mpv_planner.planning.rank_result import RankResult, rank_result, shortfall_reason
from mpv_planner.planning.ranking import RankedPaths, rank_paths
from mpv_planner.planning.ranking_file import load_ranking, save_ranking
from mpv_planner.planning.recovery import Deadline, RankedSet, RecoveryResult, recover
from mpv_planner.planning.roadmap import VALID, Roadmap, kdtree_coordinates, roadmap_key
from mpv_planner.planning.sampling import SamplerMix
from mpv_planner.planning.topology import critical_points, morse_function, topology_graph

_CLEARANCE_CAP = 10.0  # [m] stand-in for "no obstacle in range" (f must be finite)


class MPVPlanner:
    """Minimal Path Violation planner over one robot, world and C-space.

    Args:
        robot: the robot model.
        world: the initial world (copied).
        cspace: the initial C-space (copied); its faults define the ranking C-space.
        settings: planner settings.

    Attributes:
        world, cspace: the current (possibly changed) world and C-space.
        checker: collision checker of the current C-space.
        roadmap: the roadmap after :meth:`rank`.
        ranked: ranked paths (Algorithm 1) after :meth:`rank`: the roadmap paths.
        paths: the ranked paths as the robot follows them (full configurations, rank
            order): shortened inside their corridors when ``ranking.shorten`` is on
            (:func:`~mpv_planner.planning.path_shortening.shorten_ranked_paths`), else
            the roadmap paths.
        time_limit: query time limit in force [s], or None.
        reference: the active path (full configurations): ``paths[0]`` after
            :meth:`rank`, then the path of the last successful :meth:`recover`; recovery
            keeps as much of it as the changed C-space allows. Assign a path to make it
            the active one (e.g. a trajectory executed from elsewhere).
        query_goal: the goal recovery plans to: the ranking goal with every
            :class:`SetGoal` applied since.
    """

    def __init__(
        self,
        robot: RobotModel,
        world: World,
        cspace: ConfigurationSpace,
        settings: PlannerSettings | None = None,
    ) -> None:
        self.robot = robot
        self.settings = settings or PlannerSettings()
        self.world = world.copy()
        self.cspace = cspace.copy()
        self.checker = CollisionChecker(robot, self.world, self.cspace, self.settings.collision)
        self.time_limit: float | None = self.settings.recovery.time_limit
        self.roadmap: Roadmap | None = None
        self.ranked: RankedPaths | None = None
        self.paths: list[np.ndarray] = []
        self.ranked_set: RankedSet | None = None
        self.rank_result: RankResult | None = None
        self.start: np.ndarray | None = None
        self.goal: np.ndarray | None = None
        self.reference: np.ndarray | None = None
        self.query_goal: np.ndarray | None = None
        self._rank_world = self.world.copy()
        self._rank_cspace = self.cspace.copy()

    # ------------------------------------------------------------------ ranking
    def key(self, start: np.ndarray, goal: np.ndarray) -> dict:
        """Identity of a ranking for ``start``/``goal`` in the current world (for caches)."""
        key = {
            **self.settings.ranking_key(),
            "locked": self.cspace.locked,
            "limited": {j: list(v) for j, v in self.cspace.limited.items()},
        }
        return roadmap_key(self.robot, self.world, self.cspace, key, start, goal)

    def rank(self, start: np.ndarray, goal: np.ndarray) -> RankResult:
        """Build the roadmap, topology, diverse paths and ranking (Algorithm 1).

        Args:
            start, goal: full configurations.

        Returns:
            A :class:`RankResult` with sizes and timings.

        Raises:
            PlanningError: start or goal invalid or outside limits (the message says
                which and why), or start and goal not connected by the roadmap, its
                growth, or the fallback planner within ``ranking.time_limit``.
        """
        cs, checker, s = self.cspace, self.checker, self.settings
        rs, ks = s.roadmap, s.ranking
        start = cs.check_full(start, "start").copy()
        goal = cs.check_full(goal, "goal").copy()
        for what, q in (("start", start), ("goal", goal)):
            if not checker.is_valid(q):
                raise PlanningError(f"{what} configuration is invalid: {checker.explain(q)}")
        checks0 = checker.stats.states
        t0 = time.perf_counter()
        try:
            roadmap = Roadmap.build(
                checker,
                start,
                goal,
                rs.samples,
                rs.neighbours,
                s.seed,
                key=self.key(start, goal),
                sampler=SamplerMix(rs.sampler, rs.sampler_sigma),
            )
            # a sparse roadmap may miss the passage between start and goal: grow it, then
            # let the fallback planner bridge its components, so that ranking succeeds
            # wherever a complete planner does within ranking.time_limit
            connection = connect_start_goal(roadmap, checker, s, t0)
        except RoadmapError as e:
            raise PlanningError(str(e)) from e
        t1 = time.perf_counter()
        N = roadmap.n_nodes
        topo = topology_graph(N, roadmap.edges, keep=(roadmap.start, roadmap.goal))
        kept_mask = np.zeros(N, dtype=bool)
        kept_mask[topo.kept] = True
        clearance = np.zeros(N)
        c = checker.clearances(roadmap.nodes[topo.kept])
        clearance[topo.kept] = np.minimum(c, _CLEARANCE_CAP)
        # density radius: the typical edge length unless set
        eps = ks.density_radius
        if eps is None:
            eps = float(np.median(roadmap.lengths)) if roadmap.n_edges else 1.0
        X, box = kdtree_coordinates(cs, roadmap.nodes)
        delta = cKDTree(X, boxsize=box).query_ball_point(X, r=eps, return_length=True) - 1
        f = morse_function(roadmap.nodes, clearance, eps, ks.clearance_scale, delta=delta)
        crit = critical_points(N, roadmap.edges, f, ks.persistence, node_mask=kept_mask)
        t2 = time.perf_counter()
        try:
            diverse = coarsely_diverse_paths(
                roadmap.nodes,
                roadmap.edges,
                roadmap.lengths,
                roadmap.start,
                roadmap.goal,
                crit.indices,
                DiverseSettings(max_paths=ks.max_paths, tau=ks.frechet_threshold, seed=s.seed),
                cspace=cs,
            )
        except PlanningError as e:
            raise PlanningError(f"cannot rank: {e} (try more roadmap samples)") from e
        shortfall = "" if len(diverse.paths) >= ks.max_paths else shortfall_reason(diverse, ks.max_paths, connection)
        t3 = time.perf_counter()
        D = float(cs.distance(start, goal))
        ranked = rank_paths(
            diverse.paths,
            roadmap.nodes,
            roadmap.edges,
            roadmap.lengths,
            roadmap.visibility,
            roadmap.k,
            D,
            distance=cs.distance,
        )
        t4 = time.perf_counter()
        raw = [roadmap.nodes[p] for p in ranked.paths]
        paths, levels = raw, [0] * len(raw)
        if s.ranking.shorten:
            paths, levels = shorten_ranked_paths(
                raw,
                checker,
                diverse.tau,
                rng=np.random.default_rng(s.seed),
                time_limit=s.ranking.shorten_time,
                metric=path_metric(s.ranking.shorten_metric, self.robot, checker.cspace),
            )
        t5 = time.perf_counter()
        self._install(roadmap, ranked, start, goal, paths)
        self.rank_result = self._rank_result(
            ranked,
            sum(1 for v in levels if v > 0),
            diverse.tau,
            roadmap_time_s=t1 - t0,
            topology_time_s=t2 - t1,
            diverse_time_s=t3 - t2,
            ranking_time_s=t4 - t3,
            shortening_time_s=t5 - t4,
            time_s=t5 - t0,
            checks=checker.stats.states - checks0,
            requested_paths=ks.max_paths,
            shortfall=shortfall,
            connection=connection.how,
            growth_steps=connection.growth_steps,
            planner_time_s=connection.planner_time_s,
            inserted_nodes=connection.inserted_nodes,
            topology_nodes=int(topo.kept.size),
            critical_points=int(crit.indices.size),
            diverse_paths=len(diverse.paths),
        )
        return self.rank_result

    def _rank_result(
        self, ranked: RankedPaths, shortened: int, tau: float, **fields: float | int | bool | str
    ) -> RankResult:
        """The :class:`RankResult` of the installed ranking: sizes and costs, with ``fields``."""
        assert self.roadmap is not None  # set by _install
        return rank_result(self.roadmap, ranked, self.paths, self.cspace, shortened, tau, **fields)

    def _install(
        self, roadmap: Roadmap, ranked: RankedPaths, start: np.ndarray, goal: np.ndarray, followed: list[np.ndarray]
    ) -> None:
        lookup = roadmap.edge_lookup()
        paths = [np.asarray(p, dtype=np.int64) for p in ranked.paths]
        self.roadmap = roadmap
        self.ranked = ranked
        self.ranked_set = RankedSet(paths, [path_edges(p.tolist(), lookup) for p in paths], int(ranked.n_nodes[0]))
        self.paths = [np.array(p, dtype=float) for p in followed]
        self.start, self.goal = start, goal
        self.reference = self.paths[0].copy()
        self.query_goal = goal.copy()
        self._rank_world = self.world.copy()
        self._rank_cspace = self.cspace.copy()
        roadmap.reset_marks(valid=True)
        if self.settings.recovery.incremental:
            # the ranked paths are valid here: their states, and their motions at the
            # resolution (a kept roadmap edge was never checked at the midpoints); the
            # active one's midpoints are checked once now, so that the first recovery
            # after a change checks them only against what changed
            record = record_of(self.checker)
            for k in reversed(range(len(self.paths))):  # the active one last: the ledger keeps the newest
                path = self.paths[k]
                mid = k == 0 and len(path) > 1 and bool(self.checker.midpoints_valid(path[:-1], path[1:]).all())
                roadmap.ledger.add_path(path, record, midpoints=mid)

    @property
    def is_ranked(self) -> bool:
        """Whether a ranking exists."""
        return self.ranked_set is not None

    def initial_path(self) -> np.ndarray:
        """The top-ranked path as the robot follows it (full configurations; shortened
        when ``ranking.shorten`` is on).

        Raises:
            PlanningError: before :meth:`rank`.
        """
        self._require_ranking()
        return self.paths[0]

    def ranked_configurations(self) -> list[np.ndarray]:
        """Every ranked path as the robot would follow it (full configurations), in rank order."""
        self._require_ranking()
        return list(self.paths)

    def roadmap_paths(self) -> list[np.ndarray]:
        """Every ranked path as its roadmap polyline (full configurations), in rank order (Table I)."""
        roadmap, ranked_set, _, _ = self._require_ranking()
        return [roadmap.nodes[p] for p in ranked_set.paths]

    def _require_ranking(self) -> tuple[Roadmap, RankedSet, np.ndarray, np.ndarray]:
        """The roadmap, ranked set, start and goal of the ranking, or PlanningError."""
        if self.roadmap is None or self.ranked_set is None or self.start is None or self.goal is None:
            raise PlanningError("no ranking yet: call rank() (the ~/rank service) first")
        return self.roadmap, self.ranked_set, self.start, self.goal

    # ------------------------------------------------------------------ changes
    def apply(self, changes: Change | Sequence[Change], current: np.ndarray | None = None) -> None:
        """Apply C-space changes atomically (all or none).

        Args:
            changes: one change or a sequence, applied in order. A :class:`SetGoal`
                changes :attr:`query_goal`.
            current: the robot's current full configuration (for locks without a value);
                defaults to the ranking start.

        Raises:
            MpvError: (a subclass) for an invalid change; the planner is unchanged.
        """
        batch: list[Change] = list(changes) if isinstance(changes, Sequence) else [changes]
        if current is None:
            current = self.start
        applied = apply_changes(self.world, self.cspace, batch, current, self.time_limit)
        if self.query_goal is not None and any(isinstance(c, SetGoal) for c in batch):
            self.query_goal = changed_goal(self.query_goal, applied.cspace, batch)
        self._set_state(applied.world, applied.cspace, applied.time_limit, changed_obstacles(batch))

    def reset(self) -> None:
        """Return to the world, C-space and goal the ranking was built in (no faults since).

        The active path (:attr:`reference`) stays: it is what the robot follows.
        """
        self.query_goal = None if self.goal is None else self.goal.copy()
        self._set_state(self._rank_world.copy(), self._rank_cspace.copy(), self.settings.recovery.time_limit)

    def _set_state(
        self, world: World, cspace: ConfigurationSpace, time_limit: float | None, changed: set[str] | None = None
    ) -> None:
        """Install a changed world and C-space; the checker re-reads only the ``changed`` obstacles (all: None).

        The roadmap's valid marks are recorded as valid in the world and C-space they
        were decided in (:class:`~mpv_planner.collision.records.ValidityLedger`), so that
        recovery checks them again only against what changed since.
        """
        if self.roadmap is not None and self.settings.recovery.incremental:
            rm = self.roadmap
            rm.ledger.carry(rm.node_mark == VALID, rm.edge_mark == VALID, record_of(self.checker))
        self.checker.set_world(world, changed)
        self.checker.cspace = cspace
        self.world, self.cspace, self.time_limit = world, cspace, time_limit
        if self.roadmap is not None:
            # the held joints' links are geometry every mark was decided with
            same = (
                world.same_obstacles(self._rank_world)
                and cspace.locked == self._rank_cspace.locked
                and cspace.limited == self._rank_cspace.limited
                and np.array_equal(np.asarray(cspace.reference), np.asarray(self._rank_cspace.reference))
            )
            self.roadmap.reset_marks(valid=same)

    # ------------------------------------------------------------------ recovery
    def recover(
        self, start: np.ndarray | None = None, goal: np.ndarray | None = None, census: bool = True
    ) -> RecoveryResult:
        """Algorithm 2 in the current C-space.

        The reference is :attr:`reference` (the active path), cut at its point nearest
        ``start``; a successful recovery becomes the new :attr:`reference`.

        Args:
            start: full start configuration (the robot's current one); default the
                ranking start.
            goal: full goal; default :attr:`query_goal`.
            census: also count the valid ranked paths (timed separately).

        Returns:
            A :class:`~mpv_planner.planning.recovery.RecoveryResult`.

        Raises:
            PlanningError: before :meth:`rank`, or start/goal invalid in the current C-space.
        """
        result = self._recover(start, goal, self.checker, census=census, fallback=True)
        if result.success:
            self.reference = result.path.copy()
            if self.settings.recovery.incremental and self.roadmap is not None:
                # a returned path is valid at the guarantee: states, motions, midpoints
                self.roadmap.ledger.add_path(self.reference, record_of(self.checker), midpoints=True)
        return result

    def census(
        self, start: np.ndarray | None = None, goal: np.ndarray | None = None, checker: CollisionChecker | None = None
    ) -> RecoveryResult:
        """Recovery with the count of valid ranked paths, without the fallback planner.

        For status displays: the roadmap's marks make it quick after a recovery, and
        ``checker`` may be a wrapper of :attr:`checker` that interrupts the count (the
        node's yields to new input). A fallback path is not counted (``failed``). It
        leaves :attr:`reference` as it is.

        Raises:
            PlanningError: before :meth:`rank`, or start/goal invalid in the current C-space.
        """
        return self._recover(start, goal, checker or self.checker, census=True, fallback=False)

    def _recover(
        self,
        start: np.ndarray | None,
        goal: np.ndarray | None,
        checker: CollisionChecker,
        *,
        census: bool,
        fallback: bool,
    ) -> RecoveryResult:
        roadmap, ranked_set, s0, g0 = self._require_ranking()
        s = self.settings
        if goal is None:
            goal = g0 if self.query_goal is None else self.query_goal
        recovery = s.recovery if fallback else replace(s.recovery, shortcut=False)
        return recover(
            roadmap,
            ranked_set,
            checker,
            s0 if start is None else start,
            goal,
            recovery,
            s.fallback if fallback else None,
            seed=s.seed,
            reference=self.reference,
            deadline=Deadline.after(self.time_limit or None),
            census_paths=census,
        )

    # ------------------------------------------------------------------ persistence
    def save(self, path: str | Path) -> None:
        """Save roadmap and ranking to ``path`` (.npz) with their key.

        Raises:
            PlanningError: before :meth:`rank`.
        """
        roadmap, _, start, goal = self._require_ranking()
        if self.ranked is None:
            raise PlanningError("no ranking yet: call rank() (the ~/rank service) first")
        rr = self.rank_result
        save_ranking(
            path, roadmap, self.ranked, self.paths, start, goal, (rr.shortened_paths, rr.tau) if rr else (0, 0.0)
        )

    def load(self, path: str | Path, start: np.ndarray, goal: np.ndarray) -> RankResult:
        """Load a ranking saved by :meth:`save` for ``start``/``goal`` in the current world.

        Raises:
            RoadmapError: missing file, or a key that differs (robot, world, C-space,
                settings, start or goal changed): never a silently stale roadmap.
        """
        t0 = time.perf_counter()
        start = self.cspace.check_full(start, "start")
        goal = self.cspace.check_full(goal, "goal")
        saved = load_ranking(path, self.key(start, goal))
        ranked, paths = saved.ranked, saved.ranked.paths
        self._install(saved.roadmap, ranked, start, goal, saved.followed)
        self.rank_result = self._rank_result(
            ranked,
            saved.shortened_paths,
            saved.tau,
            topology_nodes=-1,
            critical_points=-1,
            diverse_paths=len(paths),
            roadmap_time_s=saved.roadmap.build_time,
            topology_time_s=0.0,
            diverse_time_s=0.0,
            ranking_time_s=0.0,
            shortening_time_s=0.0,
            time_s=time.perf_counter() - t0,
            checks=0,
            from_cache=True,
            requested_paths=self.settings.ranking.max_paths,
            shortfall=""
            if len(paths) >= self.settings.ranking.max_paths
            else f"{len(paths)} of {self.settings.ranking.max_paths} paths: the saved ranking holds no more",
        )
        return self.rank_result
