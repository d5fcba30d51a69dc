"""The managed ``mpv_planner`` node: an ``rclpy.lifecycle`` node (``mpv_planner_node --managed``).

It starts unconfigured with its parameters declared and follows the ROS 2 managed-node
convention, driven over ``~/change_state`` and ``~/get_state`` (``lifecycle_msgs``), as
a launch system, ``nav2_lifecycle_manager`` or an operator does:

* configure: loads the kernels, the robot, the world, the C-space and the ranking from
  ``roadmap.cache`` (when its key matches), opens the recording and creates the output
  publishers. Bad parameters fail the transition (back to unconfigured, the reason logged).
* activate: starts the change worker, creates the input subscriptions, ``/joint_states``,
  ``~/rank`` and ``~/query`` and the ``/diagnostics`` timer, and publishes status and
  markers; with a ranking (from the cache or served before) it re-plans at once.
* deactivate: the subscriptions, services and timer are destroyed and the worker
  stops (queued input is dropped; latched publishers bring their history back at the
  next activation); the planning state and the last trajectory stay.
* cleanup: the planning state and the publishers are dropped (back to unconfigured).
* shutdown: from any state, everything is released.

Parameters can be set in every state; unconfigured, each value is only checked on its
own and takes effect at configure.
"""

from __future__ import annotations

from typing import Any

from rclpy.lifecycle import LifecycleNode, LifecycleState, TransitionCallbackReturn

import mpv_msgs_py as mm
from mpv_planner.errors import MpvError
from mpv_planner.ros.params import PARAMETERS, declare_parameters
from mpv_planner.ros.wiring import PlannerWiring


class ManagedPlannerNode(PlannerWiring, LifecycleNode):
    """The planner as a managed (lifecycle) node; see the module docstring.

    Args:
        node_name: node name (default ``mpv_planner``).
        **kwargs: passed to :class:`rclpy.lifecycle.LifecycleNode`.
    """

    def __init__(self, node_name: str = mm.NODE_NAME, **kwargs: Any) -> None:  # noqa: D107
        LifecycleNode.__init__(self, node_name, **kwargs)
        self.init_wiring()
        declare_parameters(self)
        self.add_on_set_parameters_callback(self.on_set_parameters)

    def _values(self) -> dict[str, Any]:
        return {p.name: self.get_parameter(p.name).value for p in PARAMETERS}

    def on_configure(self, state: LifecycleState) -> TransitionCallbackReturn:
        """Load kernels, robot, world and ranking; create the publishers."""
        try:
            s = self.configure_planner(self._values())
        except MpvError as e:
            self.get_logger().error(f"configure failed: {e}")
            return TransitionCallbackReturn.FAILURE
        cfg = s.cfg
        self.get_logger().info(
            f"configured: robot {cfg.robot.name}, scenario {cfg.scenario_name or '(none)'}; "
            f"{'ranked (from cache)' if s.planner.is_ranked else 'call ~/rank once active'}"
        )
        return TransitionCallbackReturn.SUCCESS

    def on_activate(self, state: LifecycleState) -> TransitionCallbackReturn:
        """Subscriptions, services and publishing live."""
        self.activate_io()
        return super().on_activate(state)

    def on_deactivate(self, state: LifecycleState) -> TransitionCallbackReturn:
        """Subscriptions and services gone, publishing stopped; the planning state stays."""
        self.deactivate_io()
        return super().on_deactivate(state)

    def on_cleanup(self, state: LifecycleState) -> TransitionCallbackReturn:
        """Back to unconfigured: the planning state and the publishers are dropped."""
        self.cleanup_planner()
        return TransitionCallbackReturn.SUCCESS

    def on_shutdown(self, state: LifecycleState) -> TransitionCallbackReturn:
        """Release everything (from any state)."""
        self.cleanup_planner()
        return TransitionCallbackReturn.SUCCESS

    def on_error(self, state: LifecycleState) -> TransitionCallbackReturn:
        """A transition raised: release everything and go back to unconfigured."""
        self.cleanup_planner()
        return TransitionCallbackReturn.SUCCESS

    def destroy_node(self) -> None:
        """Stop the change worker, close the recording, then destroy the node."""
        self._destroying = True
        self.cleanup_planner()
        super().destroy_node()
