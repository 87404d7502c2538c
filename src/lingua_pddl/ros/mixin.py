# SPDX-License-Identifier: MIT
"""CapabilityMixin: lets a robot node declare its capabilities to the planning node.

Mix it into an rclpy `Node` and call `declare_capabilities(...)` in `__init__`. The mixin
registers the capabilities (with their action and service names made absolute in the node's
namespace) and the facts the node owns as soon as the planning node answers, re-registers them
whenever a planning node with a new session appears (a restart), and `report_facts` sends state
changes. Everything is asynchronous (one timer, futures with done-callbacks): nothing spins or
blocks inside a callback. `destroy_node` destroys the timer, the clients and the subscription.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Callable, Iterable, Sequence
from typing import Any

from lingua_pddl.domain import Capability
from lingua_pddl.errors import CapabilityError
from lingua_pddl.ros.protocol import (
    CAPABILITIES_TOPIC,
    REGISTER,
    SET_FACTS,
    UNREGISTER,
    CapabilitiesMessage,
    FactsRequest,
    RegisterRequest,
    Reply,
    UnregisterRequest,
    decode,
    encode,
)

logger = logging.getLogger(__name__)

REGISTER_RETRY_S = 5.0  # a registration unanswered this long is sent again


def absolute_targets(node: Any, capabilities: Iterable[Capability]) -> list[Capability]:
    """The capabilities with action and service names resolved in the node's namespace."""
    out = []
    for cap in capabilities:
        inv = cap.invoke
        if inv is not None and inv.ros_action:
            inv = inv.model_copy(update={"ros_action": node.resolve_topic_name(inv.ros_action)})
        elif inv is not None and inv.ros_service:
            inv = inv.model_copy(update={
                "ros_service": node.resolve_service_name(inv.ros_service)})
        out.append(cap.model_copy(update={"invoke": inv}))
    return out


class CapabilityMixin:
    """Declares a node's capabilities and owned facts, and keeps them declared."""

    def declare_capabilities(self, capabilities: Sequence[Capability], *,
                             owns: Iterable[str] = (),
                             facts: Callable[[], Iterable[str]] = lambda: (),
                             period: float = 0.5) -> None:
        """Start declaring `capabilities` (and `facts()` of the `owns` predicates).

        Args:
            capabilities: what this node can do, with `invoke` naming its actions and services.
            owns: predicates whose facts this node reports (they replace the planner's).
            facts: returns the node's current facts of those predicates.
            period: seconds between checks that the declaration is current.
        """
        from std_msgs.msg import String
        from test_msgs.srv import BasicTypes

        from lingua_pddl.ros.qos import latched

        node: Any = self
        self._lingua_caps = absolute_targets(node, capabilities)
        self._lingua_owns = list(owns)
        self._lingua_facts = facts
        self._lingua_session: str | None = None  # the planner session we are registered with
        self._lingua_pending: Any = None  # the registration call awaiting its reply
        self._lingua_sent_at = 0.0
        self._lingua_error = ""
        self._lingua_register = node.create_client(BasicTypes, REGISTER)
        self._lingua_set_facts = node.create_client(BasicTypes, SET_FACTS)
        self._lingua_unregister = node.create_client(BasicTypes, UNREGISTER)
        self._lingua_sub = node.create_subscription(String, CAPABILITIES_TOPIC,
                                                    self._lingua_on_capabilities, latched())
        self._lingua_timer = node.create_timer(period, self._lingua_tick)

    def _lingua_name(self) -> str:
        return str(self.get_fully_qualified_name())  # type: ignore[attr-defined]

    @property
    def registered_session(self) -> str | None:
        """The planning node session this node's capabilities are registered with."""
        return self._lingua_session

    @property
    def registration_error(self) -> str:
        """Why the last registration was refused ('' when it was not)."""
        return self._lingua_error

    def _lingua_on_capabilities(self, msg: Any) -> None:
        try:
            message = decode(msg.data, CapabilitiesMessage, CAPABILITIES_TOPIC)
        except CapabilityError as e:
            logger.warning("ignoring a capabilities message: %s", e)
            return
        mine = self._lingua_name()
        missing = any(message.owners.get(c.name) != mine for c in self._lingua_caps)
        if message.session != self._lingua_session or missing:
            self._lingua_session = None  # a new planning node (or one that forgot us)

    def _lingua_tick(self) -> None:
        if self._lingua_session is not None:
            return
        if self._lingua_pending is not None:
            if time.monotonic() - self._lingua_sent_at < REGISTER_RETRY_S:
                return
            # A request sent to a planning node that went away, or whose reply was lost while
            # the new one was still being discovered, is never answered: send it again.
            self._lingua_register.remove_pending_request(self._lingua_pending)
            self._lingua_pending = None
        if not self._lingua_register.service_is_ready():
            return
        from test_msgs.srv import BasicTypes

        request = RegisterRequest(owner=self._lingua_name(),
                                  capabilities=[c.model_dump(mode="json")
                                                for c in self._lingua_caps],
                                  owns=self._lingua_owns, facts=list(self._lingua_facts()))
        future = self._lingua_register.call_async(BasicTypes.Request(string_value=encode(request)))
        self._lingua_pending = future
        self._lingua_sent_at = time.monotonic()
        future.add_done_callback(self._lingua_registered)

    def _lingua_registered(self, future: Any) -> None:
        if future is not self._lingua_pending:
            return  # the answer to a request already given up on
        self._lingua_pending = None
        try:
            reply = decode(future.result().string_value, Reply, REGISTER)
        except Exception as e:  # a planner that went away mid-call, or a bad reply
            logger.warning("registration got no usable reply: %s", e)
            return
        if not reply.ok:
            if reply.error != self._lingua_error:
                logger.error("registration refused: %s", reply.error)
            self._lingua_error = reply.error
            # Not asked again until this planning node restarts or forgets us.
            self._lingua_session = reply.data.get("session")
            return
        self._lingua_error = ""
        self._lingua_session = str(reply.data.get("session"))
        logger.info("registered %d capabilities with planner session %s",
                    len(self._lingua_caps), self._lingua_session)

    def report_facts(self, make_true: Iterable[str] = (), make_false: Iterable[str] = ()) -> None:
        """Tell the planning node what changed (asynchronously; dropped when none is up)."""
        if not self._lingua_set_facts.service_is_ready():
            return
        from test_msgs.srv import BasicTypes

        request = FactsRequest(set=list(make_true), clear=list(make_false),
                               source=self._lingua_name())
        future = self._lingua_set_facts.call_async(
            BasicTypes.Request(string_value=encode(request)))
        future.add_done_callback(self._lingua_reported)

    def _lingua_reported(self, future: Any) -> None:
        try:
            reply = decode(future.result().string_value, Reply, SET_FACTS)
        except Exception as e:
            logger.warning("fact report got no usable reply: %s", e)
            return
        if not reply.ok:
            logger.error("fact report refused: %s", reply.error)

    def withdraw_capabilities(self) -> None:
        """Unregister this node's capabilities (asynchronously; e.g. before shutting down)."""
        if not self._lingua_unregister.service_is_ready():
            return
        from test_msgs.srv import BasicTypes

        request = UnregisterRequest(owner=self._lingua_name())
        self._lingua_unregister.call_async(BasicTypes.Request(string_value=encode(request)))

    def destroy_capabilities(self) -> None:
        """Destroy the mixin's timer, clients and subscription (called by destroy_node)."""
        node: Any = self
        if getattr(self, "_lingua_timer", None) is None:
            return
        node.destroy_timer(self._lingua_timer)
        for client in (self._lingua_register, self._lingua_set_facts, self._lingua_unregister):
            node.destroy_client(client)
        node.destroy_subscription(self._lingua_sub)
        self._lingua_timer = None

    def destroy_node(self) -> None:
        """Destroy what the mixin created, then the node."""
        self.destroy_capabilities()
        super().destroy_node()  # type: ignore[misc]
