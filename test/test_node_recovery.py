"""The node recovers from the robot's current state: it keeps the rest of the active path.

A ``/joint_states`` halfway along the active trajectory, then an obstacle ahead: the
published recovery starts at that state, never goes back over the travelled part and
re-joins the rest of the active path.
"""

from __future__ import annotations

import time

import numpy as np
import pytest

pytest.importorskip("rclpy")

from test_node import FRAME, SAMPLES, Ros, checker_for, dedup, rest_points, without_collinear  # noqa: E402

import mpv_msgs_py as mm  # noqa: E402
from mpv_planner.model.changes import AddObstacle  # noqa: E402
from mpv_planner.model.world import Obstacle  # noqa: E402
from mpv_planner.planning.planner import MPVPlanner  # noqa: E402

pytestmark = pytest.mark.ros


@pytest.fixture(scope="module")
def ros():
    r = Ros()
    yield r
    r.close()


def _halfway(path: np.ndarray) -> tuple[np.ndarray, int]:
    """The point at half the path's length, and the index of the segment it lies on."""
    seg = np.linalg.norm(np.diff(path, axis=0), axis=1)
    cum = np.concatenate([[0.0], np.cumsum(seg)])
    half = 0.5 * cum[-1]
    i = int(np.searchsorted(cum, half, side="right") - 1)
    t = (half - cum[i]) / seg[i] if seg[i] > 0 else 0.0
    return path[i] + t * (path[i + 1] - path[i]), i


def _unshortened_cluttered(tmp_path) -> str:
    """The cluttered scenario with rank-time and recovery shortening off, as a YAML file.

    The active path is then the roadmap path, with a vertex per roadmap node: a segment
    ahead can be blocked with vertices of the active path after it left to re-join (a
    shortened path has a handful of vertices, often none between a blocked segment and
    the goal, and a shortened recovery jumps over the ones it can).
    """
    import yaml

    from mpv_planner.model.resources import scenario_path

    data = yaml.safe_load(scenario_path("cluttered").read_text())
    data["planner"].setdefault("ranking", {})["shorten"] = False
    data["planner"].setdefault("recovery", {})["shorten"] = False
    out = tmp_path / "cluttered_unshortened.yaml"
    out.write_text(yaml.safe_dump(data))
    return str(out)


def test_recovery_from_the_current_state_rejoins_the_rest_of_the_active_path(ros, tmp_path):
    from mpv_planner.model.scenario import load_scenario

    path = _unshortened_cluttered(tmp_path)
    scenario = load_scenario(path)
    assert not scenario.settings.ranking.shorten and not scenario.settings.recovery.shorten
    # max_deviation 0: the trajectory stops at every waypoint, so its rest points are the path
    with ros.session(scenario=path, trajectory__max_deviation=0.0) as (node, client):
        assert client.rank()[0]
        ok, data = client.query()
        assert ok, data
        first = client.wait(lambda: client.trajectories and client.trajectories[-1])
        active = dedup(rest_points(first))
        chk0, setup = checker_for(scenario)
        here, seg = _halfway(active)
        assert chk0.is_valid(here)
        client.joint_states.publish(mm.create_joint_state(setup.cspace.joint_names, here))
        time.sleep(0.3)
        # an obstacle at the end effector halfway along a segment ahead, clear of the current
        # state, where the core planner (same roadmap, same reference) repairs locally
        robot = setup.robot
        core = MPVPlanner(
            setup.robot, setup.world, setup.cspace, scenario.settings.replace(roadmap={"samples": SAMPLES})
        )
        core.rank(setup.start, setup.goal)
        ahead = None
        for k in range(seg + 1, len(active) - 2):
            m = 0.5 * (active[k] + active[k + 1])
            tip = robot.fk_rp(setup.cspace.to_robot(m[None]))[1][0, robot.link_index("tool_link")]
            ob = Obstacle("ahead", "cylinder", (0.03, 0.6), (float(tip[0]), float(tip[1]), 0.3))
            core.reset()
            core.reference = active.copy()
            core.apply(AddObstacle(ob))
            if not core.checker.is_valid(here):
                continue
            r = core.recover(start=here)
            rest = active[k + 2 : -1]
            if r.method == "local" and (np.linalg.norm(r.path[:, None] - rest[None], axis=2).min(axis=0) < 1e-9).any():
                ahead = (k, ob, core.checker, r)
                break
        assert ahead is not None, "no segment ahead to block"
        k, ob, chk, expected = ahead
        n = len(client.trajectories)
        client.obstacles.publish(mm.create_obstacle_markers([ob], FRAME))
        msg = client.wait(lambda: len(client.trajectories) > n and client.trajectories[-1])
        assert msg, "a recovery is published"
        new = dedup(rest_points(msg))
        np.testing.assert_allclose(new[0], here, atol=1e-9)  # starts at the current state
        np.testing.assert_allclose(new[-1], setup.goal, atol=1e-9)
        assert chk.path_valid(new) and chk.midpoints_valid(new[:-1], new[1:]).all()
        # never back over the travelled part: no waypoint before the current state again
        travelled = active[: seg + 1]
        dist = np.linalg.norm(new[1:, None, :] - travelled[None], axis=2)
        assert np.all(dist > 1e-9)
        # re-joins the rest: a waypoint of the active path after the blocked segment (not
        # the goal, which every path ends at) is kept
        rest = active[k + 2 : -1]
        kept = np.linalg.norm(new[:, None, :] - rest[None], axis=2).min(axis=0) < 1e-9
        assert kept.any(), "the recovery re-joins the rest of the active path"
        # the node used the active trajectory as the reference and the joint state as start
        # (a trajectory passes collinear waypoints without stopping, so they are no rest points)
        np.testing.assert_allclose(new, without_collinear(dedup(expected.path)), atol=1e-9)
