# SPDX-License-Identifier: MIT
"""The QoS profiles of lingua-pddl's topics (see README.md in this folder)."""

from __future__ import annotations

from typing import Any

from lingua_pddl.ros.protocol import STATUS_HISTORY


def latched() -> Any:
    """Reliable, transient local, depth 1: a late joiner gets the last message (capabilities)."""
    from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy

    return QoSProfile(depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL,
                      reliability=ReliabilityPolicy.RELIABLE)


def status() -> Any:
    """Reliable, transient local, a long history: a late follower still sees a plan's events."""
    from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy

    return QoSProfile(depth=STATUS_HISTORY, durability=DurabilityPolicy.TRANSIENT_LOCAL,
                      reliability=ReliabilityPolicy.RELIABLE)


def reliable() -> Any:
    """Reliable and volatile: plans are for whoever listens now, never replayed."""
    from rclpy.qos import QoSProfile, ReliabilityPolicy

    return QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE)
