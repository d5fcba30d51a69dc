"""The node's change inputs heard from both kinds of publisher, each message applied once.

``~/obstacles`` and ``~/joint_faults`` are subscribed twice (:func:`subscribe_input`):
transient-local (:data:`mpv_msgs_py.INPUT_QOS`: latched publishers and the history they
keep) and volatile (:data:`mpv_msgs_py.INPUT_VOLATILE_QOS`: every reliable publisher,
rclpy's default one included). A latched publisher matches both subscriptions, so each
of its messages arrives twice; :class:`SampleFilter` lets the first copy through and
drops the second.

A sample is known by its source timestamp and publication sequence number (the
``MessageInfo`` rclpy passes to a two-argument callback; rclpy on Jazzy gives no
publisher GID). Both copies of one sample carry the same pair; two publishers would
need to write in the same nanosecond with the same sequence number to collide.

Both subscriptions of a topic are in one mutually exclusive callback group, so their
callbacks run one at a time. Each subscription delivers a publisher's samples in order,
so the first copies do too: a publisher's messages are applied in the order it sent them.

A publisher that matches neither (best effort) is reported through the volatile
subscription's incompatible-QoS event (the transient-local one's events are ignored:
a volatile publisher is incompatible with it by design and heard by the other).
"""

from __future__ import annotations

import collections
import threading
from collections.abc import Callable
from typing import Any

from rclpy.callback_groups import CallbackGroup
from rclpy.event_handler import QoSRequestedIncompatibleQoSInfo, SubscriptionEventCallbacks
from rclpy.node import Node
from rclpy.qos import QoSPolicyKind

import mpv_msgs_py as mm

SEEN_SAMPLES = 4 * mm.INPUT_DEPTH
"""Samples a :class:`SampleFilter` remembers: the two copies of a sample are at most two queue depths apart."""


class SampleFilter:
    """Lets the first copy of each sample through (thread-safe, bounded memory).

    Args:
        remember: how many samples are remembered (the oldest is forgotten first).
    """

    def __init__(self, remember: int = SEEN_SAMPLES) -> None:  # noqa: D107 - documented on the class
        self._seen: collections.OrderedDict[tuple, None] = collections.OrderedDict()
        self._remember = remember
        self._lock = threading.Lock()
        self.duplicates = 0
        """Second copies dropped so far."""

    @staticmethod
    def key(info: Any) -> tuple | None:
        """The identity of a sample from its ``MessageInfo`` (a dict in rclpy), or None when it has none."""
        get = info.get if isinstance(info, dict) else lambda k: getattr(info, k, None)
        ts, seq = get("source_timestamp"), get("publication_sequence_number")
        if not ts:
            return None
        return (int(ts), seq, get("publisher_gid"))

    def first(self, info: Any) -> bool:
        """Whether this is the first copy of its sample (a sample without identity always is)."""
        key = self.key(info)
        if key is None:
            return True
        with self._lock:
            if key in self._seen:
                self.duplicates += 1
                return False
            self._seen[key] = None
            if len(self._seen) > self._remember:
                self._seen.popitem(last=False)
            return True


def incompatible_sentence(topic: str, info: QoSRequestedIncompatibleQoSInfo) -> str:
    """The ``qos`` status sentence of a publisher that cannot be heard on ``topic``."""
    try:
        policy = QoSPolicyKind(int(info.last_policy_kind)).name
    except ValueError:
        policy = str(info.last_policy_kind)
    return (
        f"{info.total_count} publisher(s) on {topic} offer an incompatible {policy} policy: their messages "
        f"are NOT received (publish reliable; volatile or transient-local durability both work)"
    )


def subscribe_input(
    node: Node,
    msg_type: Any,
    topic: str,
    callback: Callable[[Any], None],
    group: CallbackGroup,
    on_incompatible: Callable[[str, str], None],
    raw: bool = False,
    seen: SampleFilter | None = None,
) -> tuple[list[Any], SampleFilter]:
    """Subscribe ``topic`` transient-local and volatile; ``callback`` gets each sample once.

    Args:
        node: the node.
        msg_type: message type.
        topic: topic name (``~/`` names expand as usual).
        callback: called with the message (bytes when ``raw``), once per sample.
        group: callback group of both subscriptions (mutually exclusive).
        on_incompatible: called with the expanded topic name and a sentence when a
            publisher cannot be heard.
        raw: pass the serialized bytes.
        seen: the filter of an earlier pair of this topic's subscriptions (a node
            re-activated: the latched history it gets again was applied already); None:
            a new one.

    Returns:
        The two subscriptions (transient-local first) and their filter.
    """
    if seen is None:
        seen = SampleFilter()

    def first_copies(msg: Any, info: Any) -> None:
        if seen.first(info):
            callback(msg)

    deliver: Any = first_copies  # rclpy passes MessageInfo to a two-argument callback

    subs: list[Any] = []

    def report(info: QoSRequestedIncompatibleQoSInfo) -> None:
        name = subs[1].topic_name if len(subs) > 1 else topic
        on_incompatible(name, incompatible_sentence(name, info))

    subs.append(
        node.create_subscription(
            msg_type,
            topic,
            deliver,
            mm.INPUT_QOS,
            callback_group=group,
            raw=raw,
            # a volatile publisher never matches it (the volatile subscription hears it):
            # no rclpy default warning for that
            event_callbacks=SubscriptionEventCallbacks(incompatible_qos=lambda _info: None),
        )
    )
    subs.append(
        node.create_subscription(
            msg_type,
            topic,
            deliver,
            mm.INPUT_VOLATILE_QOS,
            callback_group=group,
            raw=raw,
            event_callbacks=SubscriptionEventCallbacks(incompatible_qos=report),
        )
    )
    return subs, seen
