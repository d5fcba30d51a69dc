"""What the node's ``~/rank`` and ``~/query`` services do, as functions of a session.

Each returns ``(success, data)``; the node sends ``data`` as the JSON ``message`` of the
``std_srvs/Trigger`` response.

* ``~/query``: Algorithm 2 in the current C-space under the session lock; publishes
  ``~/trajectory`` and makes changes re-plan at once from then on. The count of valid
  ranked paths in the answer gives way to queued input and stops after
  :data:`QUERY_CENSUS_S` (then ``valid_paths`` is -1 and the change worker counts it
  for ``~/status``).
* ``~/rank``: roadmap, diverse paths and ranking on a *new* planner built from a
  snapshot of the world and C-space (the joints outside the planning group held where
  ``/joint_states`` last measured them), without holding the session lock: the old ranking
  keeps serving queries and changes until the new one is installed (under the lock,
  with every change accepted meanwhile replayed onto it). A second ``~/rank`` while one
  runs is answered at once with "ranking already in progress".
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from typing import Any

from mpv_planner.errors import MpvError
from mpv_planner.planning.planner import MPVPlanner
from mpv_planner.ros import reconfigure
from mpv_planner.ros.census import with_census
from mpv_planner.ros.session import PlannerSession

QUERY_CENSUS_S = 0.05
"""Longest ``~/query`` spends counting valid ranked paths for its answer [s]; past it the answer says
``valid_paths`` -1 and the change worker counts for ``~/status`` (10,003 obstacles: seconds)."""


def failed(session: PlannerSession, source: str, reason: str) -> tuple[bool, dict[str, Any]]:
    """Log and report a failed service call."""
    session.log.error(f"{source} failed: {reason}")
    with session.lock:
        session.set_input(source, False, reason)
        session.publish_status()
    return False, {"success": False, "reason": reason}


def query(session: PlannerSession, stop: Callable[[], bool] = lambda: False) -> tuple[bool, dict[str, Any]]:
    """Serve ``~/query``: recover, publish the trajectory, answer with the recovery JSON.

    Args:
        session: the node's state.
        stop: whether input is waiting (the count of valid ranked paths then gives way).
    """
    s = session
    with s.service_lock():
        if not s.planner.is_ranked:
            reason = "no ranking yet: call ~/rank first" + (" (ranking in progress)" if s.ranking else "")
            return failed(s, "~/query", reason)
        result, published = s.recover_and_publish("~/query", census=False)
        if published and result is not None:
            deadline = time.perf_counter() + QUERY_CENSUS_S
            result = with_census(s, result, lambda: stop() or time.perf_counter() > deadline)
            s.census_owed = s.last_census is None  # not counted in time: the change worker counts it
        if not published or result is None or s.active is None:
            data: dict[str, Any] = {"success": False, "reason": s.recovery_error}
            if result is not None:
                data = {"success": False, **s.recovery_json(result), "reason": s.recovery_error}
            s.set_input("~/query", False, s.recovery_error)
            s.publish_status()
            return False, data
        s.serving = True
        s.set_input("~/query", True, f"{result.method} path published")
        s.markers_owed = True  # drawn by the change worker, after the answer
        data = {
            "success": True,
            **s.recovery_json(result),
            "path_rank": int(result.path_rank),
            "start_source": s.start()[1],
            "trajectory": {
                "joint_names": list(s.active.joint_names),
                "points": s.active.points,
                "duration_s": s.active.duration,
                "vertices": s.active.vertices,
            },
        }
        s.publish_status()
    return True, data


def rank(session: PlannerSession, rank_lock: threading.Lock) -> tuple[bool, dict[str, Any]]:
    """Serve ``~/rank`` (one at a time: ``rank_lock`` held means one is running)."""
    s = session
    if not rank_lock.acquire(blocking=False):
        s.log.warn("~/rank refused: ranking already in progress")
        return False, {"success": False, "reason": "ranking already in progress"}
    try:
        return _rank(s)
    finally:
        with s.lock:
            s.journal = None
            if s.ranking:
                s.ranking = False
                s.publish_status()
        rank_lock.release()


def _rank(s: PlannerSession) -> tuple[bool, dict[str, Any]]:
    with s.lock:
        cfg, generation = s.cfg, s.generation
        old = s.planner
        world, cspace = old.world.copy(), old.cspace.copy()
        measured = s.joint_states.measured_held(cspace)
        if measured:  # the joints outside the planning group: where /joint_states last measured them
            cspace.hold(measured)
        held = cspace.held_joints()
        settings = s.settings()
        start, src = s.start()
        goal = s.goal()
        if goal is None:
            return failed(s, "~/rank", "no goal: set the goal parameter or a scenario")
        start, goal = cspace.constrain(start), cspace.constrain(goal)
        s.journal = []
        s.ranking = True
        s.publish_status()
    s.log.info(
        f"ranking: {settings.roadmap.samples} samples, K={settings.roadmap.neighbours}, "
        f"n={settings.ranking.max_paths} (start from {src}) ..."
    )
    try:  # the slow part, without the lock: the old ranking keeps serving
        planner = MPVPlanner(cfg.robot, world, cspace, settings)
        rr = planner.rank(start, goal)
    except MpvError as e:
        s.ranking = False
        return failed(s, "~/rank", str(e))
    with s.lock:
        s.ranking = False
        if generation != s.generation:
            return failed(s, "~/rank", "the robot or scenario changed while ranking; ranking discarded")
        try:
            if s.journal:
                planner.apply(list(s.journal))
        except MpvError as e:  # cannot happen: the same changes were accepted by the old planner
            return failed(s, "~/rank", f"cannot replay changes onto the new ranking: {e}")
        planner.time_limit = old.time_limit
        planner.settings = planner.settings.replace(
            fallback={"planner": old.settings.fallback.planner, "time_limit": old.settings.fallback.time_limit}
        )
        s.planner = planner  # atomic switch to the new ranking
        s.state += 1
        s.rank_held = held
        s.joint_states.set_in_force(planner.cspace)
        s.rank_result = rr
        s.initial_path = planner.initial_path().copy()
        s.paths.forget()
        cache = reconfigure.cache_path(s)
        saved = None
        if cache:
            try:
                planner.save(cache)
                saved = cache
                s.cache_note = f"saved {cache}"
            except (MpvError, OSError) as e:
                s.cache_note = f"cannot save {cache}: {e}"
                s.log.error(f"cannot save the roadmap cache {cache}: {e}")
        s.set_input("~/rank", True, f"{rr.ranked_paths} ranked paths")
        s.publish_status()
        s.publish_markers()
    s.log.info(
        f"ranked: {rr.roadmap_nodes} roadmap nodes, {rr.ranked_paths} ranked paths in {rr.time_s:.2f} s"
        + (f"; saved to {saved}" if saved else "")
    )
    return True, {"success": True, **rr.as_dict(), "start_source": src, "held_joints": held, "cache": saved}
