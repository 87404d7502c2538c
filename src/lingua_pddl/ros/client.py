# SPDX-License-Identifier: MIT
"""PlannerClient: call the planning node's services and follow a plan on the status topic.

Used by `lingua-plan ros send`. It spins its own node in a background thread and waits on
futures and queues, so it can be used from plain (non-ROS) code.
"""

from __future__ import annotations

import contextlib
import os
import queue
import threading
import time
from collections.abc import Callable
from typing import Any

from lingua_pddl.errors import BackendUnavailableError, CapabilityError
from lingua_pddl.ros.protocol import (
    CANCEL,
    GET_WORLD,
    PLAN,
    SCHEMA,
    STATUS_TOPIC,
    CancelRequest,
    Message,
    Reply,
    StatusMessage,
    decode,
    encode,
)

SAFE_TO_RESEND = frozenset({GET_WORLD, CANCEL})
RESEND_S = 2.0  # seconds before an unanswered query is sent again


class PlannerClient:
    """A small node that talks to one namespace's planning and executor nodes."""

    def __init__(self, namespace: str = "") -> None:
        import rclpy
        from rclpy.executors import SingleThreadedExecutor
        from rclpy.node import Node
        from std_msgs.msg import String
        from test_msgs.srv import BasicTypes

        from lingua_pddl.ros.qos import status

        self.context = rclpy.Context()
        rclpy.init(context=self.context)
        self.node = Node(f"lingua_client_{os.getpid()}", namespace=namespace,
                         context=self.context)
        self.statuses: queue.Queue[StatusMessage] = queue.Queue()
        self.node.create_subscription(String, STATUS_TOPIC, self._on_status, status())
        self.clients: dict[str, Any] = {name: self.node.create_client(BasicTypes, name)
                        for name in (PLAN, GET_WORLD, CANCEL)}
        self.executor = SingleThreadedExecutor(context=self.context)
        self.executor.add_node(self.node)
        self.thread = threading.Thread(target=self._spin, daemon=True)
        self.thread.start()

    def _spin(self) -> None:
        from rclpy.executors import ExternalShutdownException

        with contextlib.suppress(ExternalShutdownException):
            self.executor.spin()

    def _on_status(self, msg: Any) -> None:
        with contextlib.suppress(CapabilityError):
            self.statuses.put(decode(msg.data, StatusMessage, STATUS_TOPIC))

    def wait_for_service(self, service: str, timeout: float) -> bool:
        """Wait until a node offering `service` is discovered; False when none is in `timeout`.

        This only waits for discovery (DDS finds a running node on the same host in well under
        a second); it sends nothing.
        """
        client = self.clients[service]
        deadline = time.monotonic() + timeout
        while not client.service_is_ready():
            if time.monotonic() >= deadline:
                return False
            time.sleep(0.01)
        return True

    def call(self, service: str, message: Message | None, timeout: float) -> Reply:
        """Call one service and return its reply.

        A query that changes nothing (`GET_WORLD`, `CANCEL`) is sent again when its reply does
        not come within `RESEND_S`: a request that reached a node just before it went away, or
        whose reply was lost while a restarted node was being discovered, is never answered.
        A plan request is sent once.

        Raises:
            BackendUnavailableError: when no node offers the service within `timeout`.
            CapabilityError: when the reply is not a protocol reply.
        """
        from test_msgs.srv import BasicTypes

        client = self.clients[service]
        name = self.node.resolve_service_name(service)
        deadline = time.monotonic() + timeout
        text = encode(message) if message is not None else f'{{"schema": "{SCHEMA}"}}'
        resend = RESEND_S if service in SAFE_TO_RESEND else None
        future = None
        sent = 0.0
        while future is None or not future.done():
            now = time.monotonic()
            if now > deadline:
                if future is None:
                    raise BackendUnavailableError(
                        f"no node offers {name} (is `lingua-plan ros demo` running, with the "
                        "same ROS_DOMAIN_ID and --namespace?)", install="lingua-plan ros demo")
                client.remove_pending_request(future)
                raise BackendUnavailableError(f"{name} did not answer in {timeout:g} s",
                                              install="check the planning node's log")
            if future is not None and resend is not None and now - sent > resend:
                client.remove_pending_request(future)
                future = None
            if future is None and client.service_is_ready():
                future = client.call_async(BasicTypes.Request(string_value=text))
                sent = now
            time.sleep(0.01)
        reply: Reply = decode(future.result().string_value, Reply, name)
        return reply

    def cancel(self, plan_id: str | None, timeout: float = 5.0) -> Reply:
        """Ask the executor to cancel a plan."""
        return self.call(CANCEL, CancelRequest(plan_id=plan_id), timeout)

    def follow(self, plan_id: str, on_event: Callable[[dict[str, Any]], None],
               timeout: float) -> StatusMessage | None:
        """Call `on_event` for each event of `plan_id` until its final one (None on timeout)."""
        deadline = time.monotonic() + timeout
        seen: set[str] = set()
        while time.monotonic() < deadline:
            try:
                status = self.statuses.get(timeout=0.1)
            except queue.Empty:
                continue
            if status.plan_id != plan_id:
                continue
            key = encode(status)
            if key in seen:  # a late-joining history can repeat what was delivered live
                continue
            seen.add(key)
            on_event(status.event)
            if status.final:
                return status
        return None

    def close(self) -> None:
        """Stop spinning and shut this client's context down."""
        self.executor.shutdown(timeout_sec=1)
        self.node.destroy_node()
        self.context.try_shutdown()
        self.thread.join(timeout=2)
