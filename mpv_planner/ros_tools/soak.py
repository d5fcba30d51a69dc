"""``mpv soak``: the node under load and faults, driven from a separate process over real topics.

It starts ``mpv_planner_node`` as a subprocess, ranks, queries (so that changes
re-plan), then runs each phase with a bounded number of messages and a timeout:

* ``moves``: one sphere moved ``burst`` times at ``rate_hz``;
* ``qos_latched``, ``qos_volatile``: ``qos_messages`` moves, one at a time, from latched
  (transient-local) publishers, then from rclpy's default (volatile) ones: the time from
  sending to the trajectory planned with it, for each kind, and whether each message
  was applied once;
* ``adds``: ``burst`` distinct spheres added at ``rate_hz`` (repeated ``repeats``
  times, each followed by one message deleting them: the RSS after each repetition
  shows whether memory stays flat);
* ``markers``: ``marker_rounds`` times one MarkerArray of ``markers`` spheres, then
  ``marker_queries`` calls of ``~/query`` with them in the world, then one message
  deleting them: receipt to applied (the node's figure), publishing to the status with
  them applied, the ``~/query`` answer time, and publishing the deletion to the next
  trajectory;
* ``flapping``: a joint locked and cleared alternately at ``flap_hz``;
* ``restart``: the node is killed (SIGKILL) and started again; a new latched publisher
  states the whole world in one message and the faults in another; the restarted node
  loads its ranking from ``roadmap.cache`` and must publish a valid trajectory.

During the bursts another thread calls ``~/query`` every ``query_period_s``. Every
trajectory the node publishes is checked with our own checker against the world and
C-space of exactly the messages the node had applied when it planned it. The figures:
catch-up time after the last message, ``~/query`` latency during the bursts, receipt to
applied time, apply time per change (in-process, 1000 obstacles), RSS per repetition,
and the time from start to the first valid trajectory after the restart. With ``--out
DIR`` they are written as the stamped artefact ``DIR/soak_report.json``, judged against
the node-load targets (:mod:`mpv_planner.ros_tools.soak_report`).
"""

from __future__ import annotations

import argparse
import json
import math
import os
import random
import sys
import tempfile
import threading
import time
from dataclasses import asdict, dataclass
from functools import partial
from pathlib import Path
from typing import Any

import numpy as np
import rclpy

import mpv_msgs_py as mm
from mpv_planner.model.changes import ClearJoint, LockJoint, MoveObstacle
from mpv_planner.model.scenario import load_scenario
from mpv_planner.model.world import Obstacle
from mpv_planner.ros.executor import HandOffExecutor
from mpv_planner.ros_tools.soak_client import NodeProcess, SentWorld, SoakClient
from mpv_planner.ros_tools.soak_report import SoakReport, print_report, write_soak_report


@dataclass(frozen=True)
class SoakSettings:
    """What ``mpv soak`` does (every count and time is bounded)."""

    scenario: str = "cluttered"
    """Scenario of the node."""
    samples: int = 500
    """Roadmap samples of the node's ranking."""
    burst: int = 500
    """Messages per burst (moves, adds)."""
    rate_hz: float = 100.0
    """Send rate of a burst [Hz]."""
    repeats: int = 3
    """Repetitions of the adds burst (RSS per repetition)."""
    markers: int = 10_000
    """Markers of the large message (0: skip)."""
    marker_rounds: int = 3
    """Large messages sent (each followed by ``~/query`` calls and one message deleting its markers)."""
    marker_queries: int = 5
    """``~/query`` calls with the large message's markers in the world, per round."""
    flaps: int = 100
    """Lock/clear messages of the flapping phase (0: skip)."""
    flap_hz: float = 50.0
    """Rate of the flapping [Hz]."""
    qos_messages: int = 20
    """Messages per publisher kind of the QoS phases (0: skip)."""
    restart: bool = True
    """Kill and restart the node at the end."""
    query_period_s: float = 0.1
    """``~/query`` period during the bursts [s]."""
    timeout_s: float = 60.0
    """Longest wait for the node in each phase [s]."""
    seed: int = 0
    """Seed of the obstacle positions."""


def apply_benchmark(n: int = 1000, changes: int = 50, seed: int = 0) -> dict[str, float]:
    """Median and max time of ``MPVPlanner.apply`` of one move among ``n`` obstacles [ms] (in this process)."""
    from mpv_planner.planning.planner import MPVPlanner

    sc = load_scenario("cluttered")
    st = sc.setup()
    p = MPVPlanner(st.robot, st.world, st.cspace, sc.settings)
    rng = np.random.default_rng(seed)
    p.apply([_sphere(f"b{i}", rng) for i in range(n)])
    times = []
    for k in range(changes):
        ch = MoveObstacle(f"b{k % n}", tuple(rng.uniform([1.5, -2, 0], [3, 2, 0.2])))
        t = time.perf_counter()
        p.apply([ch])
        times.append(1e3 * (time.perf_counter() - t))
    return {"median": float(np.median(times)), "max": float(max(times)), "obstacles": float(n), "changes": changes}


def _sphere(name: str, rng: np.random.Generator, r: float = 0.01):
    from mpv_planner.model.changes import AddObstacle

    # beyond the planar arm's reach (about 1.05 m): the world grows, the problem stays solvable
    a, d = rng.uniform(-math.pi, math.pi), rng.uniform(1.4, 3.0)
    return AddObstacle(Obstacle(name, "sphere", (r,), (d * math.cos(a), d * math.sin(a), 0.1)))


class Soak:
    """One soak run against a node process (see the module docstring).

    Args:
        settings: what to do.
        workdir: directory for the cache and the node's log.
        domain_id: ROS domain of the node and the client (apart from anything else running).
    """

    def __init__(self, settings: SoakSettings, workdir: Path, domain_id: int) -> None:
        self.s = settings
        sc = load_scenario(settings.scenario)
        self.frame = sc.world_frame
        self.model = SentWorld(sc.setup(), sc.settings.collision.resolution)
        self.report = SoakReport()
        self.rng = np.random.default_rng(settings.seed)
        self.node = NodeProcess(
            "mpv_soak",
            {
                "scenario": settings.scenario,
                "roadmap.samples": settings.samples,
                "roadmap.cache": str(workdir / "roadmap.npz"),
            },
            workdir / "node.log",
            env={"ROS_DOMAIN_ID": str(domain_id)},
        )
        self.context = rclpy.Context()
        rclpy.init(context=self.context, args=[], domain_id=domain_id)
        self.executor = HandOffExecutor(num_threads=3, context=self.context)
        self.client = SoakClient(self.context, "/mpv_soak", self.model)
        self.executor.add_node(self.client)
        self._spin = threading.Thread(target=self.executor.spin, daemon=True)
        self._checked = 0

    # ------------------------------------------------------------------ helpers
    def _phase(self, name: str, send: Any, n_msgs: int, rate: float) -> dict[str, Any]:
        """Send ``n_msgs`` messages at ``rate`` with ``send(i)`` while querying; wait for the catch-up."""
        c = self.client
        n_stat = len(c.statuses)
        latencies: list[float] = []
        stop = threading.Event()

        def query_loop() -> None:
            while not stop.is_set():
                ok, _, dt = c.call("query", timeout=self.s.timeout_s)
                latencies.append(dt)
                stop.wait(self.s.query_period_s)

        q = threading.Thread(target=query_loop, daemon=True)
        q.start()
        t0 = time.perf_counter()
        last = t0
        for i in range(n_msgs):
            delay = t0 + i / rate - time.perf_counter()
            if delay > 0:
                time.sleep(delay)
            last = send(i)
        stop.set()
        q.join(timeout=self.s.timeout_s)
        done = c.wait(lambda: c.caught_up(n_stat), self.s.timeout_s)
        applied_s = self._apply_times(n_stat)
        out = {
            "messages": n_msgs,
            "send_s": last - t0,
            "caught_up": bool(done),
            "catch_up_s": (done[0] - last) if done else float("nan"),
            "query": latencies,
            "receipt_to_applied": applied_s,
            "applied_at_catch_up_s": float(done[1]["world"].values.get("last_apply_s", "nan")) if done else math.nan,
            "apply_parts_at_catch_up": json.loads(done[1]["world"].values.get("last_apply_parts", "{}"))
            if done
            else {},
            "rss_mib": self.node.rss_mib(),
        }
        self.report.phases[name] = out
        return out

    def _apply_times(self, since: int) -> list[float]:
        """Receipt-to-applied time of each batch applied from status ``since`` on [s].

        Only a status whose ``applied`` counts grew reports a new batch: the others (after
        a query, the census) repeat the last batch's figure.
        """
        c = self.client
        with c.cv:
            statuses = [s for _, s in c.statuses[max(0, since - 1) :]]
        out, before = [], c.applied(statuses[0]) if since > 0 and statuses else {}
        for s in statuses[1:] if since > 0 else statuses:
            now = c.applied(s)
            if now != before:
                out.append(float(s["world"].values.get("last_apply_s", "nan")))
            before = now
        return out

    def _check_new_trajectories(self) -> None:
        """Check every trajectory received since the last call against the world sent."""
        c = self.client
        c.wait(lambda: False, 0.3)  # let the statuses of the last publications arrive
        with c.cv:
            todo = c.trajectories[self._checked :]
            self._checked = len(c.trajectories)
        for _, msg in todo:
            applied = c.applied_of(msg)
            self.report.trajectories += 1
            why = "no status entry describes it" if applied is None else self.model.check(msg, applied)
            if why:
                self.report.invalid.append(why)

    # ------------------------------------------------------------------ phases
    def run(self) -> SoakReport:
        """Run every phase; the node is stopped at the end whatever happens."""
        s, c = self.s, self.client
        self.report.apply_ms = apply_benchmark()
        self._spin.start()
        self.node.start()
        try:
            ok, data, _ = c.call("rank", timeout=max(120.0, s.timeout_s))
            if not ok:
                raise RuntimeError(f"~/rank failed: {data}\n{self.node.output()[-3000:]}")
            ok, data, _ = c.call("query", timeout=s.timeout_s)
            if not ok:
                raise RuntimeError(f"~/query failed: {data}")
            self._moves()
            self._qos()
            self._adds()
            self._markers()
            self._flapping()
            self._check_new_trajectories()
            if s.restart:
                self._restart()
                self._check_new_trajectories()
        finally:
            self.node.stop()
            self.executor.shutdown(timeout_sec=10.0)
            self.client.destroy_node()
            rclpy.try_shutdown(context=self.context)
        return self.report

    def _moves(self) -> None:
        add = _sphere("soak/mover", self.rng, r=0.03)
        self.client.send_obstacles(mm.create_obstacle_markers([add.obstacle], self.frame))

        def send(i: int) -> float:
            a = 2 * math.pi * i / self.s.burst
            ob = Obstacle("soak/mover", "sphere", (0.03,), (1.5 * math.cos(a), 1.5 * math.sin(a), 0.1))
            return self.client.send_obstacles(mm.create_obstacle_markers([ob], self.frame))

        self._phase("moves", send, self.s.burst, self.s.rate_hz)
        self._check_new_trajectories()

    def _qos(self) -> None:
        c, n_msgs = self.client, self.s.qos_messages
        if n_msgs <= 0:
            return
        for kind in ("latched", "volatile"):
            c.new_publishers(kind)
            matched = 2 if kind == "latched" else 1  # a latched publisher matches both subscriptions
            c.wait(lambda: c.obstacles_pub.get_subscription_count() >= matched, self.s.timeout_s)
            latencies: list[float] = []
            once, k_start = True, len(c.trajectories)
            for i in range(n_msgs):
                want = len(self.model.obstacles) + 1
                k0 = len(c.trajectories)
                a = 2 * math.pi * i / n_msgs
                ob = Obstacle("soak/qos", "sphere", (0.03,), (1.6 * math.cos(a), 1.6 * math.sin(a), 0.1))
                sent = c.send_obstacles(mm.create_obstacle_markers([ob], self.frame))
                got = c.wait(self._trajectory_with(k0, want), self.s.timeout_s)
                if got is None:
                    break
                latencies.append(got[0] - sent)
                once = once and got[1]["obstacles"] == want
            self.report.phases[f"qos_{kind}"] = {
                "messages": n_msgs,
                "send_to_trajectory": latencies,
                "applied_once": once,
                "trajectories": len(c.trajectories) - k_start,
                "caught_up": len(latencies) == n_msgs,
                "rss_mib": self.node.rss_mib(),
            }
        c.new_publishers("latched")

    def _adds(self) -> None:
        for rep in range(self.s.repeats):
            names = [f"soak/add{rep}_{i}" for i in range(self.s.burst)]

            def send(i: int, names: list[str] = names) -> float:
                ob = _sphere(names[i], self.rng).obstacle
                return self.client.send_obstacles(mm.create_obstacle_markers([ob], self.frame))

            out = self._phase(f"adds#{rep + 1}", send, self.s.burst, self.s.rate_hz)
            done = self.client.caught_up()
            world = set(json.loads(done[1]["world"].values["obstacles"])) if done else set()
            out["all_in_world"] = set(names) <= world
            self._check_new_trajectories()
            self.client.send_obstacles(mm.create_obstacle_deletions(names, self.frame))
            self.client.wait(lambda: self.client.caught_up(), self.s.timeout_s)

    def _markers(self) -> None:
        if not self.s.markers:
            return
        c, timeout, nan = self.client, self.s.timeout_s, math.nan
        out: dict[str, Any] = {
            "markers": self.s.markers,
            "rounds": self.s.marker_rounds,
            "receipt_to_applied": [],
            "publish_to_applied": [],
            "apply_parts": [],
            "query": [],
            "obstacles_at_query": 0,
            "delete_receipt_to_applied": [],
            "delete_to_trajectory": [],
            "caught_up": True,
        }
        self.report.phases["markers"] = out
        for r in range(self.s.marker_rounds):
            names = [f"soak/m{r}_{i}" for i in range(self.s.markers)]
            msg = mm.create_obstacle_markers([_sphere(n, self.rng, r=0.005).obstacle for n in names], self.frame)
            n_stat = len(c.statuses)
            sent = c.send_obstacles(msg)
            done = c.wait(partial(c.caught_up, n_stat), timeout)
            world = done[1]["world"].values if done else {}
            out["publish_to_applied"].append(done[0] - sent if done else nan)
            out["receipt_to_applied"].append(float(world.get("last_apply_s", "nan")))
            out["apply_parts"].append(json.loads(world.get("last_apply_parts", "{}")))
            out["obstacles_at_query"] = int(world.get("obstacle_count", 0))
            for _ in range(self.s.marker_queries):
                ok, _, dt = c.call("query", timeout=timeout)
                out["query"].append(dt if ok else nan)
            self._check_new_trajectories()
            k0, n_stat = len(c.trajectories), len(c.statuses)
            sent = c.send_obstacles(mm.create_obstacle_deletions(names, self.frame))
            got = c.wait(self._trajectory_with(k0, len(self.model.obstacles)), timeout)
            out["delete_to_trajectory"].append(got[0] - sent if got else nan)
            done = c.wait(partial(c.caught_up, n_stat), timeout)
            out["delete_receipt_to_applied"].append(
                float(done[1]["world"].values.get("last_apply_s", "nan")) if done else nan
            )
            out["caught_up"] = out["caught_up"] and bool(done) and bool(got)
            self._check_new_trajectories()
        out["rss_mib"] = self.node.rss_mib()

    def _trajectory_with(self, k0: int, want: int) -> Any:
        """A predicate: the first trajectory from index ``k0`` planned with ``want`` obstacle messages applied."""
        c = self.client

        def planned() -> tuple[float, dict] | None:
            for t, msg in c.trajectories[k0:]:
                applied = c.applied_of(msg)
                if applied is not None and applied.get("obstacles", 0) >= want:
                    return t, applied
            return None

        return planned

    def _flapping(self) -> None:
        if not self.s.flaps:
            return
        joint = self.model.setup.cspace.joint_names[-1]
        value = float(self.model.setup.start[-1])

        def send(i: int) -> float:
            return self.client.send_faults([LockJoint(joint, value)] if i % 2 == 0 else [ClearJoint(joint)])

        self._phase("flapping", send, self.s.flaps, self.s.flap_hz)
        self._check_new_trajectories()

    def _restart(self) -> None:
        c, model = self.client, self.model
        world = model.world(len(model.obstacles))
        joint = model.setup.cspace.joint_names[-1]
        self.node.kill()
        model.reset()
        c.new_publishers()  # the killed node's input history is not what the new one must see
        n_traj, n_stat = len(c.trajectories), len(c.statuses)
        self.node.start()
        state = mm.create_obstacle_markers(list(world), self.frame)
        state.markers.insert(0, mm.create_delete_all(self.frame).markers[0])
        c.send_obstacles(state)  # the whole world in one latched message
        c.send_faults([LockJoint(joint, float(model.setup.start[-1]))])

        def first_valid() -> tuple[float, Any] | None:
            for t, msg in c.trajectories[n_traj:]:
                applied = c.applied_of(msg)
                if applied == {"obstacles": 1, "joint_faults": 1} and not model.check(msg, applied):
                    return t, msg
            return None

        found = c.wait(first_valid, max(self.s.timeout_s, 120.0))
        self.report.phases["restart"] = {
            "caught_up": bool(found),
            "start_to_first_valid_s": (found[0] - self.node.started) if found else float("nan"),
            "from_cache": any(s["roadmap"].values.get("from_cache") == "true" for _, s in c.statuses[n_stat:]),
            "rss_mib": self.node.rss_mib(),
        }


def _without_domain(argv: list[str]) -> list[str]:
    """The command line as typed, without ``--domain`` (a free choice, not a setting): what the stamp names."""
    out, skip = [], False
    for a in argv:
        if skip or a.startswith("--domain="):
            skip = False
            continue
        skip = a == "--domain"
        if not skip:
            out.append(a)
    return out


def main(args: argparse.Namespace) -> int:
    """``mpv soak``: run, print the figures (with ``--out``, write them as the artefact
    ``soak_report``); 0 when every trajectory was valid and every phase caught up."""
    settings = SoakSettings(
        scenario=args.scenario,
        samples=args.samples,
        burst=args.burst,
        rate_hz=args.rate,
        repeats=args.repeats,
        markers=args.markers,
        marker_rounds=args.marker_rounds,
        flaps=args.flaps,
        qos_messages=args.qos_messages,
        restart=not args.no_restart,
        timeout_s=args.timeout,
        seed=args.seed,
    )
    # a domain of its own, discovery on this host only: other ROS processes are left alone
    os.environ.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    domain = args.domain if args.domain is not None else random.randint(101, 215)
    print(f"mpv soak: node process on ROS domain {domain}", flush=True)
    with tempfile.TemporaryDirectory(prefix="mpv_soak_") as tmp:
        soak = Soak(settings, Path(tmp), domain)
        try:
            report = soak.run()
        finally:
            if args.log:
                Path(args.log).write_text(soak.node.output())
    print_report(report, asdict(settings))
    if getattr(args, "out", None):
        command = " ".join(["mpv", *_without_domain(sys.argv[1:])])
        path = write_soak_report(report, asdict(settings), command, Path(args.out))
        print(f"wrote {path}", file=sys.stderr)
    return 0 if report.ok else 1
