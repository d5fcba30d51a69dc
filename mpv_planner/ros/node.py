"""The ``mpv_planner`` ROS 2 node: the plain node, and the entry point of both kinds.

:class:`MPVPlannerNode` configures and activates itself in its constructor;
``mpv_planner_node --managed`` runs :class:`~mpv_planner.ros.managed.ManagedPlannerNode`
instead, an ``rclpy.lifecycle`` node driven over the ``lifecycle_msgs`` services. Both
are wired by :class:`~mpv_planner.ros.wiring.PlannerWiring` to a
:class:`~mpv_planner.ros.session.PlannerSession`. Interface (names and QoS from
:mod:`mpv_msgs_py`; see ``docs/design.md``, "ROS interface"):

* ``~/rank`` (std_srvs/Trigger): roadmap, diverse paths and ranking for the current
  start, goal, world and faults; response ``message`` = JSON of
  :meth:`RankResult.as_dict` plus ``success`` (and ``reason`` on failure).
* ``~/query`` (std_srvs/Trigger): Algorithm 2 in the current C-space, publishes
  ``~/trajectory``; response ``message`` = :meth:`RecoveryResult.to_dict` JSON.
* ``~/obstacles`` (MarkerArray), ``~/joint_faults`` (DiagnosticArray): C-space changes,
  each subscribed twice, reliable transient-local and reliable volatile (keep last
  1000), so that latched and default (volatile) publishers are both heard, each
  message applied once (:mod:`mpv_planner.ros.inputs`). A latched publisher's history
  reaches a restarted node, which gets the world and the faults back. Each accepted
  message is applied atomically; when the node serves (a query succeeded, or a ranking
  was loaded from ``roadmap.cache`` at start-up) recovery runs at once and
  ``~/trajectory`` is republished. A best-effort publisher is reported on ``~/status``.
* ``/joint_states``: the current configuration (query start when ``start`` is empty,
  lock position of a fault that gives none), and the joints outside the planning group:
  held where it measures them, a move beyond ``joint_states.held_tolerance`` applied as
  a change of the C-space (:mod:`mpv_planner.ros.joint_state`).
* ``~/trajectory``, ``~/status``, ``~/markers``: latched outputs; ``/diagnostics``: the
  status entries as ``<node>: <entry>`` with the robot as ``hardware_id``, on every
  change and once a second.
* ``record.path`` (parameter): when set, every published output and every received
  ``~/obstacles`` and ``~/joint_faults`` message is written to that MCAP file
  (:class:`mpv_planner.ros.recording.McapRecorder`, imported only then).

Threading (spin the node with a multi-threaded executor of at least 3 threads; use
:class:`~mpv_planner.ros.executor.HandOffExecutor`, as :func:`main` does):

* ``~/rank`` and ``~/query`` are in one :class:`ReentrantCallbackGroup`
  (:mod:`mpv_planner.ros.services`).
* ``~/obstacles`` and ``~/joint_faults`` share one mutually exclusive group, so
  messages are queued in arrival order; their callbacks only convert and queue.
* The change worker thread applies queued input in batches (:mod:`mpv_planner.ros.worker`).
* ``PlannerSession.lock`` serialises everything that touches the planner.
"""

from __future__ import annotations

import sys
from collections.abc import Sequence
from typing import Any

import rclpy
import rclpy.exceptions
from rclpy.executors import ExternalShutdownException
from rclpy.node import Node

import mpv_msgs_py as mm
from mpv_planner.blas import limit_blas_threads
from mpv_planner.errors import MpvError
from mpv_planner.model.robot import RobotModel
from mpv_planner.ros.executor import HandOffExecutor
from mpv_planner.ros.params import declare_parameters
from mpv_planner.ros.session import PlannerSession
from mpv_planner.ros.wiring import PlannerWiring

__all__ = ["MPVPlannerNode", "HandOffExecutor", "main"]


class MPVPlannerNode(PlannerWiring, Node):
    """ROS 2 node serving Minimal Path Violation planning (see the module docstring).

    Args:
        node_name: node name (default ``mpv_planner``).
        **kwargs: passed to :class:`rclpy.node.Node` (``context``, ``namespace``,
            ``parameter_overrides``, ``cli_args`` ...).

    Attributes:
        session: the planning state (:class:`~mpv_planner.ros.session.PlannerSession`).
        worker: the change worker (:class:`~mpv_planner.ros.worker.ChangeWorker`).

    Raises:
        MpvError: the initial parameters do not describe a usable robot, scenario or
            C-space (the message says which).
    """

    session: PlannerSession

    def __init__(self, node_name: str = mm.NODE_NAME, **kwargs: Any) -> None:
        Node.__init__(self, node_name, **kwargs)
        self.init_wiring()
        s = self.configure_planner(declare_parameters(self))
        self.activate_io()
        self.add_on_set_parameters_callback(self.on_set_parameters)
        cfg = s.cfg
        self.get_logger().info(
            f"ready: robot {cfg.robot.name} ({cfg.cspace.dim} planning joints), "
            f"scenario {cfg.scenario_name or '(none)'}, world frame {cfg.world_frame}, "
            f"{len(cfg.world)} obstacles; {'ranked (from cache)' if s.planner.is_ranked else 'call ~/rank'}"
        )

    @property
    def robot(self) -> RobotModel:
        """The robot model in use."""
        return self.session.cfg.robot

    @property
    def world_frame(self) -> str:
        """The planning frame (URDF root link): obstacle markers must be given in it."""
        return self.session.cfg.world_frame

    def destroy_node(self) -> None:
        """Stop the change worker, close the recording, then destroy the node."""
        self._destroying = True
        if getattr(self, "_outputs", None) is not None:
            self.cleanup_planner()
        super().destroy_node()


def main(args: Sequence[str] | None = None) -> int:
    """Entry point of ``mpv_planner_node [--managed] --ros-args -p name:=value ...``.

    ``--managed`` runs the lifecycle node (:class:`~mpv_planner.ros.managed.ManagedPlannerNode`),
    which waits unconfigured for ``~/change_state``.
    """
    argv = list(sys.argv if args is None else args)
    managed = "--managed" in argv
    argv = [a for a in argv if a != "--managed"]
    limit_blas_threads()
    rclpy.init(args=argv)
    node: Any = None
    code = 0
    try:
        if managed:
            from mpv_planner.ros.managed import ManagedPlannerNode

            node = ManagedPlannerNode()
        else:
            node = MPVPlannerNode()
        executor = HandOffExecutor(num_threads=4)
        executor.add_node(node)
        executor.spin()
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    except (MpvError, rclpy.exceptions.ParameterException) as e:
        print(f"mpv_planner_node: error: {e}", file=sys.stderr)
        code = 1
    except Exception:
        if rclpy.ok():
            raise
        # SIGINT while starting up (before the executor spins): rclpy already shut the
        # context down, so building the executor fails; that is a shutdown, not an error
    finally:
        if node is not None:
            node.destroy_node()
        rclpy.try_shutdown()
    return code


if __name__ == "__main__":
    sys.exit(main())
