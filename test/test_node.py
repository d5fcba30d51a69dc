"""The ROS node end to end: real topics and services inside one process (and one test
across processes), driven by a test client node.

Most tests use the ``cluttered`` scenario with a small roadmap (``roadmap.samples``
500) to keep the run short. Every planner node lives in its own namespace (its
``/joint_states`` remapped into it), so the nodes of different tests never hear each
other. One node ranked once (module fixture) serves every bad-input test: rejected
input must leave it exactly as it was, which is what those tests check.
"""

from __future__ import annotations

import contextlib
import itertools
import json
import math
import os
import random
import signal
import subprocess
import sys
import threading
import time
from collections.abc import Callable, Iterator
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml

rclpy = pytest.importorskip("rclpy")

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue  # noqa: E402
from json_contract import RECOVERY_JSON_FIELDS  # noqa: E402
from rcl_interfaces.srv import GetParameters, SetParameters  # noqa: E402
from rclpy.node import Node  # noqa: E402
from rclpy.parameter import Parameter  # noqa: E402
from sensor_msgs.msg import JointState  # noqa: E402
from std_msgs.msg import Int32  # noqa: E402
from std_srvs.srv import Trigger  # noqa: E402
from trajectory_msgs.msg import JointTrajectory  # noqa: E402
from visualization_msgs.msg import MarkerArray  # noqa: E402

import mpv_msgs_py as mm  # noqa: E402
from mpv_planner.collision.checker import CollisionChecker  # noqa: E402
from mpv_planner.model.changes import AddObstacle, LockJoint, apply_changes  # noqa: E402
from mpv_planner.model.scenario import load_scenario  # noqa: E402
from mpv_planner.model.settings import (
    PlannerSettings,  # noqa: E402
    SettingsError,  # noqa: E402
)
from mpv_planner.model.world import Obstacle  # noqa: E402
from mpv_planner.ros import census, params, worker  # noqa: E402
from mpv_planner.ros.executor import HandOffExecutor  # noqa: E402
from mpv_planner.ros.node import MPVPlannerNode  # noqa: E402

pytestmark = pytest.mark.ros

SAMPLES = 500
FRAME = "base_link"
TIMEOUT = 30.0
REPO = Path(__file__).resolve().parent.parent
_ns = itertools.count(1)


# --------------------------------------------------------------------------- harness


class Client(Node):
    """Test client: publishes inputs, calls services, records outputs of one planner node."""

    def __init__(self, context: Any, target: str, joint_states: str) -> None:
        super().__init__("test_client", context=context, namespace=target.rsplit("/", 1)[0] or "/")
        self.target = target
        self.cv = threading.Condition()
        self.trajectories: list[JointTrajectory] = []
        self.statuses: list[dict[str, mm.StatusEntry]] = []
        self.markers: list[MarkerArray] = []
        self.create_subscription(
            JointTrajectory, f"{target}/trajectory", self._store(self.trajectories), mm.LATCHED_QOS
        )
        self.create_subscription(
            DiagnosticArray,
            f"{target}/status",
            self._store(self.statuses, lambda m: {e.name: e for e in mm.read_status(m)}),
            mm.LATCHED_QOS,
        )
        self.create_subscription(MarkerArray, f"{target}/markers", self._store(self.markers), mm.LATCHED_QOS)
        self.obstacles = self.create_publisher(MarkerArray, f"{target}/obstacles", mm.INPUT_QOS)
        self.faults = self.create_publisher(DiagnosticArray, f"{target}/joint_faults", mm.INPUT_QOS)
        self.joint_states = self.create_publisher(JointState, joint_states, 10)
        self._rank = self.create_client(Trigger, f"{target}/rank")
        self._query = self.create_client(Trigger, f"{target}/query")
        self._set = self.create_client(SetParameters, f"{target}/set_parameters")
        self._get = self.create_client(GetParameters, f"{target}/get_parameters")

    def _store(self, into: list, convert: Callable[[Any], Any] = lambda m: m) -> Callable[[Any], None]:
        def callback(msg: Any) -> None:
            value = convert(msg)
            with self.cv:
                into.append(value)
                self.cv.notify_all()

        return callback

    def wait(self, predicate: Callable[[], Any], timeout: float = TIMEOUT) -> Any:
        deadline = time.monotonic() + timeout
        with self.cv:
            while True:
                value = predicate()
                if value:
                    return value
                left = deadline - time.monotonic()
                if left <= 0:
                    return value
                self.cv.wait(min(left, 0.05))

    def call_async(self, client: Any, request: Any) -> tuple[Any, threading.Event]:
        assert client.wait_for_service(timeout_sec=TIMEOUT), f"{client.srv_name} not available"
        future = client.call_async(request)
        done = threading.Event()
        future.add_done_callback(lambda _f: done.set())
        return future, done

    def call(self, client: Any, request: Any, timeout: float = 120.0) -> Any:
        future, done = self.call_async(client, request)
        assert done.wait(timeout), f"{client.srv_name} did not answer within {timeout} s"
        return future.result()

    def rank(self) -> tuple[bool, dict]:
        res = self.call(self._rank, Trigger.Request())
        return res.success, json.loads(res.message)

    def query(self) -> tuple[bool, dict]:
        res = self.call(self._query, Trigger.Request())
        return res.success, json.loads(res.message)

    def set_params(self, **values: Any) -> list:
        req = SetParameters.Request()
        req.parameters = [Parameter(k.replace("__", "."), value=v).to_parameter_msg() for k, v in values.items()]
        return list(self.call(self._set, req, 60.0).results)

    def get_params(self, *names: str) -> list:
        req = GetParameters.Request()
        req.names = list(names)
        answer = self.call(self._get, req).values
        values = [Parameter.from_parameter_msg(_as_msg(n, v)).value for n, v in zip(names, answer)]
        return [list(v) if not isinstance(v, (str, bytes, int, float, bool)) else v for v in values]

    def status(self) -> dict[str, mm.StatusEntry]:
        assert self.wait(lambda: self.statuses, 10.0), "no status received"
        with self.cv:
            return self.statuses[-1]

    def status_after(self, n: int, predicate: Callable[[dict], bool], timeout: float = TIMEOUT) -> dict | None:
        return self.wait(lambda: next((s for s in self.statuses[n:] if predicate(s)), None), timeout)


def _as_msg(name: str, value: Any) -> Any:
    from rcl_interfaces.msg import Parameter as ParameterMsg

    return ParameterMsg(name=name, value=value)


class Ros:
    """One rclpy context and a spinning :class:`HandOffExecutor` (as ``main`` uses) shared by a test module."""

    def __init__(self, domain_id: int | None = None) -> None:
        self.context = rclpy.Context()
        kw = {} if domain_id is None else {"domain_id": domain_id}
        rclpy.init(context=self.context, args=[], **kw)
        self.executor = HandOffExecutor(num_threads=6, context=self.context)
        self.thread = threading.Thread(target=self.executor.spin, daemon=True)
        self.thread.start()
        self.nodes: list[Node] = []

    def add(self, node: Node) -> Node:
        self.nodes.append(node)
        self.executor.add_node(node)
        return node

    def planner(self, **params: Any) -> tuple[MPVPlannerNode, Client]:
        """A planner node in a fresh namespace with ``params`` (``__`` stands for ``.``) and its client."""
        ns = f"/t{next(_ns)}"
        values = {"scenario": "cluttered", "roadmap__samples": SAMPLES, **params}
        overrides = [Parameter(k.replace("__", "."), value=v) for k, v in values.items()]
        node = MPVPlannerNode(
            context=self.context,
            namespace=ns,
            parameter_overrides=overrides,
            cli_args=["--ros-args", "-r", f"/joint_states:={ns}/joint_states"],
        )
        self.add(node)
        client = self.add(Client(self.context, node.get_fully_qualified_name(), f"{ns}/joint_states"))
        client.status()
        return node, client

    @contextlib.contextmanager
    def session(self, **params: Any) -> Iterator[tuple[MPVPlannerNode, Client]]:
        """:meth:`planner`, and both nodes removed at the end, however the test ends."""
        node, client = self.planner(**params)
        try:
            yield node, client
        finally:
            self.remove(node)
            self.remove(client)

    def remove(self, node: Node) -> None:
        self.executor.remove_node(node)
        self.nodes.remove(node)
        node.destroy_node()

    def close(self) -> None:
        self.executor.shutdown(timeout_sec=10.0)
        self.thread.join(timeout=10.0)
        for n in reversed(self.nodes):
            n.destroy_node()
        rclpy.try_shutdown(context=self.context)


@pytest.fixture(scope="module")
def ros():
    r = Ros()
    yield r
    r.close()


@pytest.fixture(scope="module")
def scenario():
    return load_scenario("cluttered")


@pytest.fixture(scope="module")
def ranked(ros):
    """A ranked cluttered node with an active trajectory (shared by the bad-input tests)."""
    node, client = ros.planner()
    ok, data = client.rank()
    assert ok, data
    ok, data = client.query()
    assert ok, data
    assert client.wait(lambda: client.trajectories)
    return node, client


# --------------------------------------------------------------------------- helpers


def checker_for(scenario, changes=()):
    """The core checker of the scenario's world after ``changes`` (and that C-space)."""
    setup = scenario.setup()
    world, cspace, _ = apply_changes(setup.world, setup.cspace, list(changes), setup.start)
    return CollisionChecker(setup.robot, world, cspace, scenario.settings.collision), setup


def trajectory_arrays(msg: JointTrajectory) -> tuple[list[str], np.ndarray, np.ndarray, np.ndarray]:
    names, q, t = mm.read_joint_trajectory(msg)
    v = mm.read_joint_trajectory_velocities(msg)
    assert v is not None, "the trajectory carries velocities"
    return list(names), q, t, v


def assert_well_timed(msg: JointTrajectory, robot, scaling: float = 1.0) -> None:
    """Strictly increasing times; speeds (message and finite differences) within the limits."""
    names, q, t, v = trajectory_arrays(msg)
    assert msg.header.frame_id == FRAME
    assert len(t) >= 2 and t[0] == 0.0 and np.all(np.diff(t) > 0)
    vmax = np.array([robot.velocity_limits[robot.joint_index(j)] for j in names]) * scaling
    assert np.all(np.abs(v) <= vmax * (1 + 1e-9) + 1e-12)
    fd = np.abs(np.diff(q, axis=0)) / np.diff(t)[:, None]
    assert np.all(fd <= vmax * (1 + 1e-6) + 1e-9), f"finite-difference speed {fd.max()} > {vmax}"


def rest_points(msg: JointTrajectory) -> np.ndarray:
    """The waypoints of the trajectory: the samples at rest."""
    _, q, _, v = trajectory_arrays(msg)
    return q[np.all(v == 0.0, axis=1)]


def distance_to_path(points: np.ndarray, path: np.ndarray) -> np.ndarray:
    """Distance of every point to the polyline ``path`` [rad]."""
    path = np.asarray(path, dtype=float)
    best = np.full(len(points), np.inf)
    for a, b in zip(path[:-1], path[1:]):
        d = b - a
        t = np.clip((points - a) @ d / max(float(d @ d), 1e-300), 0.0, 1.0)
        best = np.minimum(best, np.linalg.norm(points - (a + t[:, None] * d), axis=1))
    return best


def dedup(path: np.ndarray) -> np.ndarray:
    path = np.asarray(path, dtype=float)
    keep = [0] + [k for k in range(1, len(path)) if np.max(np.abs(path[k] - path[k - 1])) > 1e-12]
    return path[keep]


def without_collinear(path: np.ndarray) -> np.ndarray:
    """The waypoints where the path turns (and its ends): the rest points of a trajectory with max_deviation 0."""
    from mpv_planner.planning.blends import COLLINEAR_ANGLE, corner_angles

    if len(path) < 3:
        return path
    turns = corner_angles(path) >= COLLINEAR_ANGLE
    return path[np.concatenate([[True], turns, [True]])]


def world_values(status: dict) -> dict:
    w = status["world"].values
    return {k: w[k] for k in ("obstacles", "obstacle_count", "locked", "limited", "joint_names")}


def expect_rejected(client: Client, send: Callable[[], Any], words: tuple[str, ...]) -> dict:
    """Send bad input; check the ERROR status entry, unchanged world and no new trajectory."""
    before = world_values(client.status())
    n_traj, n_stat = len(client.trajectories), len(client.statuses)
    last = client.trajectories[-1] if client.trajectories else None
    out = send()
    status = client.status_after(n_stat, lambda s: s["input"].level == "ERROR")
    assert status is not None, "an ERROR status entry is published"
    text = status["input"].message.lower()
    assert all(w.lower() in text for w in words), status["input"].message
    time.sleep(0.3)
    assert world_values(client.status()) == before, "world and faults unchanged"
    assert len(client.trajectories) == n_traj, "no trajectory published"
    if last is not None:
        assert client.trajectories[-1] is last
    return out if isinstance(out, dict) else {"status": status, "result": out}


def sphere(name: str, xyz, r: float = 0.04) -> Obstacle:
    return Obstacle(name, "sphere", (r,), tuple(xyz))


# --------------------------------------------------------------------------- pure helpers


def test_effective_settings_keep_scenario_values_unless_a_parameter_is_set():
    base = PlannerSettings.from_dict(
        {"seed": 3, "roadmap": {"samples": 1500, "neighbours": 5}, "ranking": {"max_paths": 40}}
    )
    values = params.parameter_defaults()
    assert params.effective_settings(base, values) == base
    values.update({"seed": 7, "roadmap.samples": 400, "fallback.planner": "PRM", "query.time_limit": 2.0})
    s = params.effective_settings(base, values)
    got = (s.seed, s.roadmap.samples, s.roadmap.neighbours, s.fallback.planner, s.recovery.time_limit)
    assert got == (7, 400, 5, "PRM", 2.0)
    assert s.collision.padding == 0.0, "0: the scenario's"
    values["collision.padding"] = 0.02
    assert params.effective_settings(base, values).collision.padding == 0.02
    assert s.collision.gate == "certified", "empty: the scenario's"
    values["collision.gate"] = "sampled"
    assert params.effective_settings(base, values).collision.gate == "sampled"


def test_trajectory_parameters_keep_the_scenario_group_unless_set():
    from mpv_planner.model.trajectory_settings import TrajectorySettings

    values = params.parameter_defaults()
    assert params.effective_trajectory(TrajectorySettings(), values) == TrajectorySettings()
    scenario = TrajectorySettings(max_deviation=0.0, velocity_scaling=0.5, acceleration_limit=1.0)
    assert params.effective_trajectory(scenario, values) == scenario
    values.update({"trajectory.max_deviation": 0.2, "trajectory.acceleration_limit": 3.0})
    assert params.effective_trajectory(scenario, values) == TrajectorySettings(0.2, 0.5, 3.0)
    values["trajectory.max_deviation"] = 0.0  # 0 is a value (stop at every waypoint), not "the scenario's"
    assert params.effective_trajectory(TrajectorySettings(), values).max_deviation == 0.0


def test_a_node_without_a_scenario_times_with_the_trajectory_defaults():
    from mpv_planner.model.trajectory_settings import TrajectorySettings

    values = params.parameter_defaults()
    values["scenario"] = ""
    assert params.load_configuration(values).trajectory == TrajectorySettings()
    values["scenario"] = "cluttered"
    assert params.load_configuration(values).trajectory == load_scenario("cluttered").trajectory


def test_check_parameter_rejects_out_of_range_values_with_a_reason():
    for name, value in [
        ("trajectory.velocity_scaling", 0.0),
        ("trajectory.velocity_scaling", 1.5),
        ("trajectory.acceleration_limit", 0.0),
        ("trajectory.max_deviation", -0.5),
        ("fallback.planner", "Dijkstra"),
        ("roadmap.samples", -1),
        ("goal", [0.0, float("nan")]),
        ("planning_joints", ["a", "a"]),
        ("trajectory.splice_lead", -0.1),
        ("trajectory.splice_lead", float("inf")),
        ("trajectory.splice_lead", 6.0),
        ("collision.padding", -0.1),
        ("collision.padding", float("nan")),
        ("collision.padding", 2.0),
        ("joint_states.held_tolerance", -0.001),
        ("joint_states.held_tolerance", float("inf")),
    ]:
        with pytest.raises(SettingsError, match=name.replace(".", r"\.")):
            params.check_parameter(name, value)
    params.check_parameter("trajectory.velocity_scaling", 1.0)
    params.check_parameter("trajectory.max_deviation", -1.0)  # the scenario's
    params.check_parameter("trajectory.max_deviation", 0.0)
    params.check_parameter("fallback.planner", "")
    params.check_parameter("trajectory.splice_lead", 0.5)


def test_collision_gate_is_refused_naming_the_bad_value_and_the_valid_options():
    with pytest.raises(SettingsError, match=r"'collision\.gate': must be empty .* certified, sampled, got 'proven'"):
        params.check_parameter("collision.gate", "proven")
    for ok in ("", "certified", "sampled"):
        params.check_parameter("collision.gate", ok)


def test_start_is_the_parameter_then_the_joint_state_then_the_default():
    p, js, d = np.array([1.0]), np.array([2.0]), np.array([3.0])
    assert params.choose_start(p, js, d)[1] == "parameter"
    assert params.choose_start(None, js, d)[0][0] == 2.0
    q, source = params.choose_start(None, None, d)
    assert source == "default" and q[0] == 3.0


def test_display_work_waits_for_quiet_input_but_at_most_the_max_delay():
    assert worker.display_wait(since=10.0, now=10.0, quiet=0.05, max_delay=1.0) == 0.05
    assert worker.display_wait(since=10.0, now=10.5, quiet=0.05, max_delay=1.0) == 0.05
    assert worker.display_wait(since=10.0, now=10.98, quiet=0.05, max_delay=1.0) == pytest.approx(0.02)
    assert worker.display_wait(since=10.0, now=11.0, quiet=0.05, max_delay=1.0) == 0.0
    assert worker.display_wait(since=10.0, now=13.0, quiet=0.05, max_delay=1.0) == 0.0


# --------------------------------------------------------------------------- executor


def test_hand_off_executor_runs_each_callback_once_and_hands_it_to_its_pool_once(monkeypatch):
    context = rclpy.Context()
    rclpy.init(context=context, args=[])
    executor = HandOffExecutor(num_threads=2, context=context)
    pool = executor._executor
    handed = []
    submit = ThreadPoolExecutor.submit

    def counting_submit(self, fn, /, *args, **kwargs):
        if self is pool:
            handed.append(fn)
        return submit(self, fn, *args, **kwargs)

    monkeypatch.setattr(ThreadPoolExecutor, "submit", counting_submit)
    node = Node("hand_off", context=context, namespace=f"/t{next(_ns)}")
    received, cv = [], threading.Condition()

    def on_message(msg: Int32) -> None:
        with cv:
            received.append(msg.data)
            cv.notify_all()

    node.create_subscription(Int32, "numbers", on_message, 100)
    publisher = node.create_publisher(Int32, "numbers", 100)
    executor.add_node(node)
    spinner = threading.Thread(target=executor.spin, daemon=True)
    spinner.start()
    try:
        for i in range(20):
            publisher.publish(Int32(data=i))
            with cv:
                assert cv.wait_for(lambda: len(received) > i, TIMEOUT), f"message {i} not received"
        assert received == list(range(20))
        # rclpy's own MultiThreadedExecutor hands a queued callback to its pool again and again
        assert len(handed) == 20, f"{len(handed)} pool work items for 20 callbacks"
    finally:
        executor.shutdown(timeout_sec=10.0)
        spinner.join(timeout=10.0)
        node.destroy_node()
        rclpy.try_shutdown(context=context)


# --------------------------------------------------------------------------- behaviour


def test_query_before_any_ranking_fails_with_reason(ros):
    with ros.session() as (node, client):
        out = expect_rejected(client, client.query, ("query", "no ranking"))
        ok, data = out["result"]
        assert not ok and "rank" in data["reason"]


def test_query_publishes_timed_trajectory_over_movable_joints(ros, scenario):
    with ros.session() as (node, client):
        ok, rank = client.rank()
        assert ok and rank["success"] and rank["ranked_paths"] > 0 and not rank["from_cache"]
        ok, data = client.query()
        assert ok, data
        assert RECOVERY_JSON_FIELDS <= set(data), RECOVERY_JSON_FIELDS - set(data)
        assert data["method"] == "kept" and data["joint_names"] == ["joint1", "joint2", "joint3"]
        assert data["locked"] == {} and len(data["obstacles"]) == len(scenario.obstacles)
        msg = client.wait(lambda: client.trajectories and client.trajectories[-1])
        assert list(msg.joint_names) == data["joint_names"]
        assert_well_timed(msg, node.robot)
        chk, setup = checker_for(scenario)
        _, q, _, _ = trajectory_arrays(msg)
        np.testing.assert_allclose(q[0], setup.start)
        np.testing.assert_allclose(q[-1], setup.goal)
        # corners are blended within trajectory.max_deviation (0.1 rad) of the waypoints
        assert distance_to_path(q, dedup(data["path"])).max() <= 0.1 + 1e-9
        assert chk.path_valid(setup.cspace.lift(q))
        status = client.status()
        assert status["roadmap"].level == "OK" and status["recovery"].values["method"] == "kept"
        assert status["trajectory"].values["valid"] == "true"
        # the answer and the status report the trajectory's duration and the vertices it is timed through
        got = data["trajectory"]
        t_end = msg.points[-1].time_from_start
        assert got["duration_s"] == pytest.approx(t_end.sec + 1e-9 * t_end.nanosec)
        assert 2 <= got["vertices"] <= len(data["path"])
        assert status["trajectory"].values["vertices"] == str(got["vertices"])
        markers = client.wait(lambda: client.markers and mm.read_active_path(client.markers[-1]) and client.markers[-1])
        # the active path is drawn on its own unless it is a ranked path (kept: the reference)
        assert len(mm.read_path_markers(markers)) == rank["ranked_paths"] + 1


def test_the_scenario_trajectory_group_times_the_trajectory_until_the_parameter_is_set(ros, tmp_path):
    from mpv_planner.model.resources import scenario_path

    data = yaml.safe_load(scenario_path("cluttered").read_text())
    data["trajectory"] = {"max_deviation": 0.0}  # stop at every waypoint
    path = tmp_path / "cluttered_stopping.yaml"
    path.write_text(yaml.safe_dump(data))
    with ros.session(scenario=str(path)) as (node, client):
        assert client.get_params("trajectory.max_deviation") == [-1.0]
        assert client.rank()[0]
        ok, data = client.query()
        assert ok, data
        msg = client.wait(lambda: client.trajectories and client.trajectories[-1])
        corners = without_collinear(dedup(data["path"]))
        assert len(corners) > 2, "the path turns"
        np.testing.assert_allclose(rest_points(msg), corners, atol=1e-12)  # the scenario's 0: a stop at each
        (result,) = client.set_params(trajectory__max_deviation=0.1)
        assert result.successful, result.reason
        n = len(client.trajectories)
        ok, data = client.query()
        assert ok, data
        msg = client.wait(lambda: len(client.trajectories) > n and client.trajectories[-1])
        assert len(rest_points(msg)) < len(without_collinear(dedup(data["path"]))), "the parameter's blends"


def test_joint_lock_and_obstacles_republish_trajectory_without_the_locked_joint(ros, scenario):
    # max_deviation 0: the trajectory stops at every waypoint, so its rest points are the path
    with ros.session(trajectory__max_deviation=0.0) as (node, client):
        assert client.rank()[0]
        chk0, setup = checker_for(scenario)
        here = setup.start.copy()
        here[2] = 0.1  # the robot stands with its wrist slightly bent: start of the queries, lock value
        assert chk0.is_valid(here)
        client.joint_states.publish(mm.create_joint_state(setup.cspace.joint_names, here))
        time.sleep(0.3)
        ok, data = client.query()
        assert ok and data["start_source"] == "joint_states", data
        n = len(client.trajectories)
        obstacles = [c.obstacle for c in scenario.changes if isinstance(c, AddObstacle)]
        client.obstacles.publish(mm.create_obstacle_markers(obstacles, FRAME))
        client.faults.publish(mm.create_joint_faults([LockJoint("joint3")]))  # no position: the joint state's
        triggers = ("joint_faults", "obstacles, joint_faults")
        status = client.status_after(
            0,
            lambda s: (
                s["world"].values["locked"] == '{"joint3": 0.1}'
                and s["world"].values["obstacle_count"] == str(len(setup.world) + 2)
                and s["recovery"].values.get("trigger") in triggers
            ),
        )
        assert status is not None, client.status()
        msg = client.wait(
            lambda: (
                len(client.trajectories) > n
                and list(client.trajectories[-1].joint_names) == ["joint1", "joint2"]
                and client.trajectories[-1]
            )
        )
        assert msg, "a trajectory without the locked joint is republished"
        assert status["trajectory"].level == "OK"
        assert_well_timed(msg, node.robot)
        changes = [*(AddObstacle(o) for o in obstacles), LockJoint("joint3", 0.1)]
        chk, setup = checker_for(scenario, changes)
        _, q, _, _ = trajectory_arrays(msg)
        np.testing.assert_allclose(q[0], here[:2])
        assert chk.path_valid(chk.cspace.lift(q)), "valid in the changed world"
        ok, data = client.query()  # the same recovery, reported as JSON
        assert ok and data["joint_names"] == ["joint1", "joint2"] and data["locked"] == {"joint3": 0.1}
        # a trajectory passes collinear waypoints without stopping, so they are no rest points
        np.testing.assert_allclose(rest_points(msg), without_collinear(dedup(data["path"])), atol=1e-12)
        assert {o["name"] for o in data["obstacles"]} >= {o.name for o in obstacles}


def test_burst_of_obstacle_messages_is_fully_applied_and_last_trajectory_is_valid(ros, scenario):
    with ros.session() as (node, client):
        assert client.rank()[0] and client.query()[0]
        n_traj, n_stat = len(client.trajectories), len(client.statuses)
        burst = [
            sphere(f"burst/{i + 1}", (1.05 * math.cos(a), 1.05 * math.sin(a), 0.1))
            for i, a in enumerate((-2.6, -1.9, -0.4, 2.2, 3.0))
        ]
        for ob in burst:
            client.obstacles.publish(mm.create_obstacle_markers([ob], FRAME))
        total = str(len(scenario.obstacles) + len(burst))
        status = client.status_after(
            n_stat,
            lambda s: (
                s["world"].values["obstacle_count"] == total
                and s["recovery"].values.get("recoveries", "0") != "0"
                and s["recovery"].values.get("trigger", "") != "~/query"
            ),
        )
        assert status is not None, client.status()
        assert set(json.loads(status["world"].values["obstacles"])) >= {o.name for o in burst}
        time.sleep(0.3)
        assert status["recovery"].level != "ERROR", status["recovery"].message
        assert len(client.trajectories) > n_traj
        assert len(client.trajectories) - n_traj <= len(burst)
        chk, setup = checker_for(scenario, [AddObstacle(o) for o in burst])
        _, q, _, _ = trajectory_arrays(client.trajectories[-1])
        assert chk.path_valid(setup.cspace.lift(q)), "the last trajectory is valid in the final world"


def record_publications(node: MPVPlannerNode, client: Client) -> list[tuple[str, Any]]:
    """``(output, message)`` of every later publication of the node, in publishing order.

    First waits until the markers a query leaves to the change worker are drawn, so that
    only what the test does next is recorded.
    """
    assert client.wait(lambda: client.markers and mm.read_active_path(client.markers[-1]))
    assert client.wait(lambda: not node.session.markers_owed)
    time.sleep(0.2)
    published: list[tuple[str, Any]] = []
    for name, pub in (("trajectory", node._traj_pub), ("status", node._status_pub), ("markers", node._markers_pub)):

        def publish(msg: Any, _name: str = name, _publish: Callable[[Any], None] = pub.publish) -> None:
            published.append((_name, msg))
            _publish(msg)

        pub.publish = publish
    return published


def test_trajectory_is_published_before_its_status_and_census_and_markers_come_later(ros, scenario):
    with ros.session() as (node, client):
        assert client.rank()[0] and client.query()[0]
        with node.session.lock:
            recoveries = node.session.recoveries
        published = record_publications(node, client)
        obstacle = next(c.obstacle for c in scenario.changes if isinstance(c, AddObstacle))
        client.obstacles.publish(mm.create_obstacle_markers([obstacle], FRAME))
        assert client.wait(lambda: any(name == "markers" for name, _ in published)), "markers follow"
        names = [name for name, _ in published]
        assert names[:2] == ["trajectory", "status"], names
        status = {e.name: e for e in mm.read_status(published[1][1])}
        assert status["recovery"].values["recoveries"] == str(recoveries + 1)
        assert status["recovery"].values["trigger"] == "obstacles"
        assert status["trajectory"].level == "OK" and status["trajectory"].values["valid"] == "true"
        assert status["recovery"].values["valid_paths"] == "-1", "the census is not in the way of the status"
        counted = next(
            k
            for k, (name, msg) in enumerate(published)
            if name == "status" and {e.name: e for e in mm.read_status(msg)}["recovery"].values["valid_paths"] != "-1"
        )
        assert 1 < counted < names.index("markers"), names
        markers = published[names.index("markers")][1]
        assert mm.read_active_path(markers) is not None
        assert names.count("trajectory") == 1


def test_markers_give_way_to_waiting_input_and_resume_where_they_stopped(ros):
    with ros.session() as (node, client):
        ok, rank = client.rank()
        assert ok and rank["ranked_paths"] > 3 and client.query()[0]
        published = record_publications(node, client)
        asked = itertools.count()
        with node.session.lock:  # keeps the change worker out meanwhile
            node.session.paths.cache = None
            assert node.session.publish_markers(stop=lambda: next(asked) >= 3) is False
            assert published == [] and len(node.session.paths.cache[1]) == 3, "nothing published, the work done is kept"
            assert node.session.publish_markers(stop=lambda: False) is True
        ((name, msg),) = published
        assert name == "markers" and len(mm.read_path_markers(msg)) == rank["ranked_paths"] + (
            node.session.active.method != "ranked"
        )


def test_yielding_checker_gives_the_checkers_answers_in_batches_and_stops_when_input_waits(scenario):
    chk, setup = checker_for(scenario)
    rng = np.random.default_rng(3)
    lo, hi = setup.cspace.nominal_lower, setup.cspace.nominal_upper
    Q = rng.uniform(lo, hi, size=(41, len(lo)))
    asked = []
    view = census.YieldingChecker(chk, lambda: asked.append(1) and False, states=8, motions=3)
    np.testing.assert_array_equal(view.are_valid(Q), chk.are_valid(Q))
    np.testing.assert_array_equal(view.motions_valid(Q[:-1], Q[1:]), chk.motions_valid(Q[:-1], Q[1:]))
    assert view.path_valid(Q[:5]) == chk.path_valid(Q[:5]) and view.is_valid(Q[0]) == chk.is_valid(Q[0])
    assert len(view.are_valid(Q[:0])) == 0 and len(view.motions_valid(Q[:0], Q[:0])) == 0
    assert len(asked) >= 41 // 8 + 40 // 3, "asked before every batch"
    assert view.cspace is chk.cspace and view.stats is chk.stats
    stopping = census.YieldingChecker(chk, lambda: True)
    with pytest.raises(census.GiveWay):
        stopping.motions_valid(Q[:-1], Q[1:])
    # a lazy search's progress goes through the batches into the caller's array
    got, expected = np.zeros(40, dtype=np.int64), np.zeros(40, dtype=np.int64)
    ok, decided = view.motions_status(Q[:-1], Q[1:], stop_at_first_invalid=True, verified=got)
    A, B = Q[:-1], Q[1:]
    parts = [
        chk.motions_status(A[i : i + 3], B[i : i + 3], stop_at_first_invalid=True, verified=expected[i : i + 3])
        for i in range(0, 40, 3)
    ]
    np.testing.assert_array_equal(ok, np.concatenate([v for v, _ in parts]))
    np.testing.assert_array_equal(decided, np.concatenate([d for _, d in parts]))
    np.testing.assert_array_equal(got, expected)
    assert got.any(), "some batch stopped early and left progress"


def test_census_gives_way_to_waiting_input_and_then_counts_as_the_planner_does(ros):
    with ros.session() as (node, client):
        assert client.rank()[0] and client.query()[0]
        published = record_publications(node, client)
        with node.session.lock:  # keeps the change worker out meanwhile
            p = node.session.planner
            state = node.session.census_key()
            node.session.last_census = None
            assert census.run_census(node.session, state, stop=lambda: True) is False
            assert node.session.last_census is None and published == [], "interrupted: nothing counted or published"
            assert census.run_census(node.session, state, stop=lambda: False) is True
            expected = p.recover(node.session.start()[0], node.session.goal(), census=True)
        got = node.session.last_census
        assert (got.valid_paths, got.feasible, got.mpv_bound) == (
            expected.valid_paths,
            expected.feasible,
            expected.mpv_bound,
        )
        assert got.valid_paths >= 1
        ((name, msg),) = published
        status = {e.name: e for e in mm.read_status(msg)}
        assert name == "status" and status["recovery"].values["valid_paths"] == str(expected.valid_paths)
        assert client.query()[0]  # the same planner and checker, a new trajectory: the old census is moot
        with node.session.lock:
            node.session.last_census = None
            assert (
                census.run_census(node.session, state, stop=lambda: False) is True and node.session.last_census is None
            )


def test_failed_recovery_keeps_the_last_trajectory_and_reports_it_invalid(ros, scenario):
    with ros.session() as (node, client):
        assert client.rank()[0] and client.query()[0]
        chk, setup = checker_for(scenario)
        a = float(setup.goal[0])
        blocker = sphere("on_goal", (0.8 * math.cos(a), 0.8 * math.sin(a), 0.1), r=0.06)
        n_traj, n_stat = len(client.trajectories), len(client.statuses)
        last = client.trajectories[-1]
        client.obstacles.publish(mm.create_obstacle_markers([blocker], FRAME))
        status = client.status_after(n_stat, lambda s: s["recovery"].level == "ERROR")
        assert status is not None and "goal" in status["recovery"].message
        assert status["input"].level == "OK", "the obstacle itself was valid input and is in the world"
        assert "on_goal" in json.loads(status["world"].values["obstacles"])
        assert status["trajectory"].level == "ERROR" and status["trajectory"].values["valid"] == "false"
        time.sleep(0.3)
        assert len(client.trajectories) == n_traj and client.trajectories[-1] is last, "nothing published"
        client.obstacles.publish(mm.create_obstacle_deletions(["on_goal"], FRAME))  # cleared: plan again
        assert client.wait(lambda: len(client.trajectories) > n_traj)
        status = client.status_after(
            n_stat,
            lambda s: (
                s["trajectory"].level == "OK"
                and s["recovery"].level != "ERROR"
                and "on_goal" not in s["world"].values["obstacles"]
            ),
        )
        assert status is not None, client.status()


def test_rank_keeps_the_node_responsive_and_refuses_a_concurrent_rank(ros):
    with ros.session() as (node, client):
        assert client.rank()[0] and client.query()[0]
        assert all(r.successful for r in client.set_params(roadmap__samples=1500))
        n_stat = len(client.statuses)
        future, done = client.call_async(client._rank, Trigger.Request())
        assert client.status_after(n_stat, lambda s: s["roadmap"].values.get("ranking") == "true", 10.0)
        ok, data = client.query()  # served by the previous ranking meanwhile
        assert ok and data["method"] == "kept"
        assert client.get_params("roadmap.samples") == [1500]
        res = client.call(client._rank, Trigger.Request(), 10.0)
        assert not res.success and json.loads(res.message)["reason"] == "ranking already in progress"
        assert not done.is_set(), "the first ranking is still running while the node answered"
        assert done.wait(120.0)
        data = json.loads(future.result().message)
        assert future.result().success and data["roadmap_nodes"] == 1502
        assert client.status()["roadmap"].values["roadmap_nodes"] == "1502"
        assert client.query()[0]


def test_roadmap_cache_is_loaded_when_its_key_matches_and_ignored_otherwise(ros, tmp_path):
    cache = str(tmp_path / "cluttered.npz")
    with ros.session(roadmap__cache=cache) as (node, client):
        ok, data = client.rank()
        assert ok and data["cache"] == cache and Path(cache).exists()

    with ros.session(roadmap__cache=cache) as (node, client):
        roadmap = client.status()["roadmap"]
        assert roadmap.values["from_cache"] == "true" and roadmap.values["cache"] == f"loaded {cache}"
        ok, res = client.query()
        assert ok and res["method"] == "kept"

    text = yaml.safe_load((REPO / "config" / "cluttered.yaml").read_text())
    text["obstacles"][0]["xyz"][0] += 0.05  # a different world
    moved = tmp_path / "cluttered_moved.yaml"
    moved.write_text(yaml.safe_dump(text))
    with ros.session(scenario=str(moved), roadmap__cache=cache) as (node, client):
        roadmap = client.status()["roadmap"]
        assert roadmap.level == "WARN" and roadmap.values["cache"].startswith("ignored")
        assert "world" in roadmap.values["cache"]
        ok, res = client.query()
        assert not ok and "no ranking" in res["reason"]


# --------------------------------------------------------------------------- bad input


def test_unknown_joint_fault_is_rejected(ranked):
    _, client = ranked
    expect_rejected(
        client,
        lambda: client.faults.publish(mm.create_joint_faults([LockJoint("joint9", 0.0)])),
        ("joint_faults", "unknown joint", "joint9"),
    )


def test_nan_fault_position_is_rejected(ranked):
    _, client = ranked
    msg = DiagnosticArray()
    st = DiagnosticStatus(name="joint2", level=DiagnosticStatus.ERROR, message="locked")
    st.values = [KeyValue(key="mode", value="locked"), KeyValue(key="position", value="nan")]
    msg.status = [st]
    expect_rejected(client, lambda: client.faults.publish(msg), ("joint2", "finite"))


def test_lock_outside_the_joint_limits_is_rejected(ranked):
    _, client = ranked
    expect_rejected(
        client,
        lambda: client.faults.publish(mm.create_joint_faults([LockJoint("joint2", 3.0)])),
        ("joint_faults", "outside", "joint2"),
    )


def test_negative_marker_size_is_rejected(ranked):
    _, client = ranked
    msg = mm.create_obstacle_markers([sphere("bad", (0.0, 0.5, 0.1))], FRAME)
    msg.markers[0].scale.x = msg.markers[0].scale.y = msg.markers[0].scale.z = -0.1
    expect_rejected(client, lambda: client.obstacles.publish(msg), ("obstacles", "scale must be positive"))


def test_wrong_marker_frame_is_rejected(ranked):
    _, client = ranked
    msg = mm.create_obstacle_markers([sphere("elsewhere", (0.0, 0.5, 0.1))], "map")
    expect_rejected(client, lambda: client.obstacles.publish(msg), ("obstacles", "map", FRAME))


def test_goal_in_collision_is_rejected_by_the_parameter_callback(ranked, scenario):
    _, client = ranked
    chk, setup = checker_for(scenario)
    straight = (np.array([a, 0.0, 0.0]) for a in np.linspace(-3.0, 3.0, 121))
    bad = next(q for q in straight if not chk.is_valid(q))  # the extended arm on a pillar
    out = expect_rejected(client, lambda: client.set_params(goal=[float(x) for x in bad]), ("goal", "invalid"))
    (result,) = out["result"]
    assert not result.successful and "obstacle" in result.reason
    assert client.get_params("goal") == [[]]


def test_zero_velocity_scaling_is_rejected_by_the_parameter_callback(ranked):
    _, client = ranked
    out = expect_rejected(
        client, lambda: client.set_params(trajectory__velocity_scaling=0.0), ("parameters", "velocity_scaling")
    )
    (result,) = out["result"]
    assert not result.successful and "(0, 1]" in result.reason
    assert client.get_params("trajectory.velocity_scaling") == [-1.0]  # still the scenario's


# --------------------------------------------------------------------------- processes


def test_node_process_ranks_queries_publishes_and_exits_cleanly_on_sigint(tmp_path, monkeypatch):
    domain = random.randint(30, 200)
    env = os.environ.copy()  # keeps LD_LIBRARY_PATH (the ROS wheels need it)
    env.update(
        ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST",
        ROS_DOMAIN_ID=str(domain),
        PYTHONPATH=os.pathsep.join(filter(None, [str(REPO), env.get("PYTHONPATH")])),
    )
    log = open(tmp_path / "node.log", "w+")
    proc = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "mpv_planner.ros.node",
            "--ros-args",
            "-p",
            "scenario:=cluttered",
            "-p",
            "roadmap.samples:=400",
        ],
        env=env,
        stdout=log,
        stderr=subprocess.STDOUT,
        cwd=str(tmp_path),
    )
    monkeypatch.setenv("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    ros = Ros(domain_id=domain)
    try:
        client = ros.add(Client(ros.context, "/mpv_planner", "/joint_states"))
        ok, rank = client.rank()
        assert ok and rank["roadmap_nodes"] == 402
        ok, data = client.query()
        assert ok and data["method"] != "failed"
        msg = client.wait(lambda: client.trajectories and client.trajectories[-1])
        assert msg and list(msg.joint_names) == data["joint_names"] and len(msg.points) >= 2
    finally:
        ros.close()
        proc.send_signal(signal.SIGINT)
        try:
            code = proc.wait(timeout=30)
        except subprocess.TimeoutExpired:
            proc.kill()
            code = proc.wait()
        log.seek(0)
        output = log.read()
        log.close()
    assert code == 0, f"exit code {code}; output:\n{output}"
    assert "Traceback" not in output, output
