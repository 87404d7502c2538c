# SPDX-License-Identifier: MIT
"""The planning node: capability registry, world facts, planning from text, plan publication.

Services (JSON, see `protocol`): register/unregister a capability, plan (text or goal facts),
set facts, get the world. Topics: the current plan (to the executor), the capabilities
(latched, on every change) and, subscribed, the executor's status (its final state becomes the
world). Planning runs in its own reentrant callback group, so a slow model call never blocks
registrations or fact updates (those share one mutually exclusive group); nothing spins inside
a callback.
"""

from __future__ import annotations

import itertools
import logging
import threading
import time
from collections.abc import Callable, Mapping
from typing import Any

from lingua_pddl.constraints import parse_constraints
from lingua_pddl.contract import plan_links
from lingua_pddl.domain import Domain
from lingua_pddl.errors import BackendUnavailableError, CapabilityError, LinguaPddlError
from lingua_pddl.facts import parse_literal
from lingua_pddl.ros.protocol import (
    CAPABILITIES_TOPIC,
    GET_WORLD,
    PLAN,
    PLAN_TOPIC,
    REGISTER,
    SET_FACTS,
    STATUS_TOPIC,
    UNREGISTER,
    FactsRequest,
    Message,
    PlanMessage,
    PlanRequest,
    RegisterRequest,
    Reply,
    StatusMessage,
    UnregisterRequest,
    decode,
    encode,
)
from lingua_pddl.ros.state import PlannerState
from lingua_pddl.session import Session
from lingua_pddl.settings import PlanSettings
from lingua_pddl.world import World

logger = logging.getLogger(__name__)

# Seconds a plan waits for the executor node to be discovered before it is refused.
EXECUTOR_DISCOVERY_S = 3.0


def plan_request(state: PlannerState, request: PlanRequest,
                 session: Session) -> tuple[dict[str, Any], Any]:
    """Plan for a request on the current snapshot: (the CLI's JSON object, the outcome).

    The `session` keeps the conversation, as `chat` does: text requests carry over mentions
    ("it", "the cup" just named) and where the robot stood before it moved ("go back"); what
    the robots report replaces what the last plan predicted.
    """
    from lingua_pddl.contract import instruction_json

    domain, world = state.snapshot()
    session.observe(world, domain=domain)
    tags = tuple(request.tags)
    constraints = parse_constraints(request.avoid, request.never)
    if request.text:
        outcome = session.instruct(request.text, optimal=request.optimal, tags=tags,
                                   backend=request.backend or None, constraints=constraints)
    elif request.goals or constraints:
        stages = tuple(tuple(parse_literal(f) for f in stage) for stage in request.goals)
        outcome = session.plan_goals(stages, optimal=request.optimal, tags=tags,
                                     constraints=constraints)
    else:
        raise CapabilityError("plan request: neither text nor goals",
                              fix='send {"text": "..."} or {"goals": [["fact"]]}')
    return instruction_json(outcome, request.text), outcome


def make_planning_node(domain: Domain, world: World, *, namespace: str = "",
                       node_name: str = "lingua_planner", backend: str = "rules",
                       planner: str = "auto", timeout: float = 60.0,
                       backend_options: Mapping[str, object] | None = None,
                       repairs: int = 2) -> Any:
    """Build the planning node (rclpy must be initialised).

    Args:
        domain: the vocabulary (types, predicates, constants); capabilities come from robots.
        world: the objects and the facts true at start (robots replace the facts they own).
        namespace: the robot namespace of every topic and service.
        node_name: the node's name.
        backend: the interpreter for text (rules, ollama, ...), unless a request names one.
        planner: the planner.
        timeout: planner seconds.
        backend_options: model, host, base_url... for the backend.
        repairs: repair turns for an invalid model reply.
    """
    from rclpy.callback_groups import MutuallyExclusiveCallbackGroup, ReentrantCallbackGroup
    from rclpy.node import Node
    from std_msgs.msg import String
    from test_msgs.srv import BasicTypes

    from lingua_pddl.ros import qos

    latched, status_qos, reliable = qos.latched(), qos.status(), qos.reliable()

    class PlanningNode(Node):
        def __init__(self) -> None:
            super().__init__(node_name, namespace=namespace)
            self.state = PlannerState(domain, world)
            self.ids = (f"{self.state.session[:6]}-{n}" for n in itertools.count(1))
            self.running: str | None = None  # the plan sent to the executor and not finished
            self.sent: set[str] = set()
            self.lock = threading.Lock()
            self.session = Session(domain, world, PlanSettings(  # one per robot
                planner=planner, timeout=timeout, backend=backend,
                backend_options=dict(backend_options or {}), repairs=repairs))
            self.dialogue = threading.Lock()  # text requests read and update it in turn
            fast = MutuallyExclusiveCallbackGroup()
            slow = ReentrantCallbackGroup()
            self.plan_pub = self.create_publisher(String, PLAN_TOPIC, reliable)
            self.caps_pub = self.create_publisher(String, CAPABILITIES_TOPIC, latched)
            self.create_subscription(String, STATUS_TOPIC, self._on_status, status_qos,
                                     callback_group=fast)
            for name, handler, group in ((REGISTER, self._register, fast),
                                         (UNREGISTER, self._unregister, fast),
                                         (SET_FACTS, self._set_facts, fast),
                                         (GET_WORLD, self._get_world, fast),
                                         (PLAN, self._plan, slow)):
                self.create_service(BasicTypes, name, self._handler(name, handler),
                                    callback_group=group)
            self._publish_capabilities()
            self.get_logger().info(f"planning node up, session {self.state.session}")

        def _handler(self, name: str, work: Callable[[str], dict[str, Any]]) -> Any:
            def serve(request: Any, response: Any) -> Any:
                try:
                    data = work(request.string_value)
                    reply = Reply(ok=True, data=data)
                except LinguaPddlError as e:
                    self.get_logger().warning(f"{name}: {e}")
                    kind = "bad_input" if isinstance(e, CapabilityError) else "environment"
                    reply = Reply(ok=False, error=str(e), kind=kind,
                                  data={"session": self.state.session})
                response.bool_value = reply.ok
                response.string_value = encode(reply)
                return response

            return serve

        def _publish_capabilities(self) -> None:
            self.caps_pub.publish(String(data=encode(self.state.capabilities_message())))

        def _register(self, text: str) -> dict[str, Any]:
            request = decode(text, RegisterRequest, REGISTER)
            names = self.state.register(request)
            self.get_logger().info(f"registered {', '.join(names)} from {request.owner}")
            self._publish_capabilities()
            return {"registered": names, "session": self.state.session}

        def _unregister(self, text: str) -> dict[str, Any]:
            request = decode(text, UnregisterRequest, UNREGISTER)
            removed = self.state.unregister(request)
            self._publish_capabilities()
            return {"unregistered": removed, "session": self.state.session}

        def _set_facts(self, text: str) -> dict[str, Any]:
            request = decode(text, FactsRequest, SET_FACTS)
            self.state.set_facts(request.set, request.clear,
                                 where=f"fact from {request.source or 'set_facts'}")
            return {"session": self.state.session}

        def _get_world(self, text: str) -> dict[str, Any]:
            if text.strip():
                decode(text, Message, GET_WORLD)
            domain, world = self.state.snapshot()
            return {"session": self.state.session, "world": world.model_dump(mode="json"),
                    "facts": [str(a) for a in world.facts],
                    "capabilities": [c.name for c in domain.capabilities],
                    "owners": self.state.owners(), "running": self.running}

        def _plan(self, text: str) -> dict[str, Any]:
            request = decode(text, PlanRequest, PLAN)
            with self.lock:
                if self.running is not None and self.plan_pub.get_subscription_count() == 0:
                    self.running = None  # the executor that ran it is gone
                if request.execute and self.running is not None:
                    raise BackendUnavailableError(f"plan {self.running} is still running",
                                                  install="wait for it, or cancel it "
                                                  "(lingua/cancel)")
            with self.dialogue:
                obj, outcome = plan_request(self.state, request, self.session)
            # Why each step is there, and how the words were read (for the dashboard).
            data: dict[str, Any] = {"result": obj, "plan_id": None,
                                    "session": self.state.session,
                                    "links": plan_links(outcome),
                                    "explanation": list(outcome.spec.explanation)}
            if obj["status"] != "planned" or not request.execute:
                return data
            # An executor that has just started may not be discovered yet: give it a moment
            # (discovery runs on DDS's own threads; this callback has its own group).
            deadline = time.monotonic() + EXECUTOR_DISCOVERY_S
            while self.plan_pub.get_subscription_count() == 0 and time.monotonic() < deadline:
                time.sleep(0.05)
            if self.plan_pub.get_subscription_count() == 0:
                raise BackendUnavailableError(f"no executor listens on "
                                              f"{self.resolve_topic_name(PLAN_TOPIC)}",
                                              install="start one: lingua-plan ros executor")
            task = outcome.task
            plan_id = next(self.ids)
            message = PlanMessage(plan_id=plan_id, session=self.state.session,
                                  steps=obj["steps"],
                                  stages=[[str(lit) for lit in stage] for stage in task.stages],
                                  world=task.world.model_dump(mode="json"),
                                  tags=list(request.tags), **task.constraints.to_json())
            with self.lock:
                self.running = plan_id
                self.sent.add(plan_id)
            self.plan_pub.publish(String(data=encode(message)))
            data["plan_id"] = plan_id
            return data

        def _on_status(self, msg: Any) -> None:
            try:
                status = decode(msg.data, StatusMessage, STATUS_TOPIC)
            except CapabilityError as e:
                self.get_logger().warning(f"ignoring a status message: {e}")
                return
            if not status.final or status.plan_id not in self.sent:
                return
            with self.lock:
                self.sent.discard(status.plan_id)
                if self.running == status.plan_id:
                    self.running = None
            if status.report is not None and status.observed:
                try:
                    self.state.replace_facts(status.report.get("final_state", []),
                                             f"final state of plan {status.plan_id}")
                except CapabilityError as e:
                    self.get_logger().warning(f"final state not applied: {e}")

    return PlanningNode()
