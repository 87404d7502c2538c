# SPDX-License-Identifier: MIT
"""A mock robot: a domain's capabilities as real ROS 2 action and service servers.

It keeps its own simulated world (from the domain's world), checks each goal's preconditions
against it as a real robot's controllers would, takes a simulated time with feedback, can be
told to fail (the first N goals of a capability) or to leave a server down, honours cancel
requests, and reports the facts it observed: in each result (a JSON list, as `invoke.result`
maps it) and to the planning node (the CapabilityMixin). It declares its capabilities and owns
every predicate of its world.
"""

from __future__ import annotations

import functools
import json
import logging
import threading
import time
from collections.abc import Mapping
from typing import Any

from lingua_pddl.domain import Capability, Domain
from lingua_pddl.errors import CapabilityError
from lingua_pddl.facts import Atom
from lingua_pddl.plan import Step
from lingua_pddl.ros.interfaces import field_type, import_interface, read_goal, set_field
from lingua_pddl.ros.mixin import CapabilityMixin
from lingua_pddl.validation import apply_step, bind_step, violated_precondition
from lingua_pddl.world import World, world_objects

logger = logging.getLogger(__name__)


def _changes(before: frozenset[Atom], after: frozenset[Atom]) -> list[str]:
    return [str(a) for a in sorted(after - before)] + \
        [f"not {a}" for a in sorted(before - after)]


def make_mock_robot(domain: Domain, world: World, *, namespace: str = "",
                    node_name: str = "mock_robot", duration: float = 0.3,
                    durations: Mapping[str, float] | None = None,
                    fail_first: Mapping[str, int] | None = None,
                    down: frozenset[str] = frozenset(), context: Any = None) -> Any:
    """Build the mock robot node (rclpy must be initialised, or `context` given)."""
    from rclpy.node import Node

    class MockRobot(CapabilityMixin, Node):
        def __init__(self) -> None:
            from rclpy.action.server import ActionServer, CancelResponse, GoalResponse
            from rclpy.callback_groups import ReentrantCallbackGroup

            super().__init__(node_name, namespace=namespace, context=context)
            self.domain = domain
            self.objects = world_objects(domain, world)
            self.state = frozenset(world.facts)
            self.lock = threading.Lock()
            self.fail_left = dict(fail_first or {})
            self.durations = dict(durations or {})
            self.duration = duration
            self.action_servers: list[Any] = []
            self.served: list[Any] = []
            group = ReentrantCallbackGroup()
            for cap in domain.capabilities:
                inv = cap.invoke
                if inv is None or inv.interface is None or cap.name in down:
                    continue
                cls = import_interface(inv.interface)
                if inv.ros_action:
                    self.action_servers.append(ActionServer(
                        self, cls, inv.ros_action,
                        execute_callback=functools.partial(self._execute, cap, cls),
                        goal_callback=lambda _goal: GoalResponse.ACCEPT,
                        cancel_callback=lambda _handle: CancelResponse.ACCEPT,
                        callback_group=group))
                elif inv.ros_service:
                    self.served.append(self.create_service(
                        cls, inv.ros_service, functools.partial(self._serve, cap),
                        callback_group=group))
            predicates = sorted({p.name for p in domain.predicates})
            self.declare_capabilities(domain.capabilities, owns=predicates,
                                      facts=lambda: [str(a) for a in sorted(self.state)])

        def _say(self, text: str) -> None:
            # What the robot does goes to the ROS log (stderr), one line each, so that a person
            # (or a test reading the process output) sees it.
            self.get_logger().info(text)

        def _begin(self, cap: Capability, message: Any) -> tuple[Step, dict[str, str]]:
            args = read_goal(cap, message)
            step = Step(capability=cap.name, args=args)
            with self.lock:
                binding = bind_step(self.domain, self.objects, self.state, step)
                violated = violated_precondition(cap, binding, self.state)
                if violated is not None:
                    raise CapabilityError(f"{cap.name}: {violated} does not hold on the robot")
                left = self.fail_left.get(cap.name, 0)
                if left > 0:
                    self.fail_left[cap.name] = left - 1
                    raise CapabilityError(f"{cap.name}: simulated failure")
            return step, binding

        def _finish(self, cap: Capability, binding: dict[str, str]) -> list[str]:
            with self.lock:
                before = self.state
                self.state = apply_step(cap, binding, self.state)
                changes = _changes(before, self.state)
            self.report_facts([c for c in changes if not c.startswith("not ")],
                              [c[4:] for c in changes if c.startswith("not ")])
            return changes

        def _result(self, cap: Capability, result: Any, ok: bool, text: str) -> Any:
            inv = cap.invoke
            assert inv is not None
            fields = dict(inv.result)
            if "success" in fields:
                set_field(result, fields["success"], ok, "mock result")
            if "facts" in fields:
                set_field(result, fields["facts"], text, "mock result")
            if "error" in fields and not ok:
                set_field(result, fields["error"], text, "mock result")
            return result

        def _execute(self, cap: Capability, cls: Any, handle: Any) -> Any:
            inv = cap.invoke
            assert inv is not None
            try:
                step, binding = self._begin(cap, handle.request)
            except CapabilityError as e:
                self._say(f"refused {cap.name}: {e}")
                handle.abort()
                return self._result(cap, cls.Result(), False, str(e))
            self._say(f"executing {step}")
            total = self.durations.get(cap.name, self.duration)
            start = time.monotonic()
            while (elapsed := time.monotonic() - start) < total:
                if handle.is_cancel_requested:
                    self._say(f"cancel requested: {cap.name}")
                    handle.canceled()
                    return self._result(cap, cls.Result(), False, "[]")
                if inv.feedback:
                    feedback = cls.Feedback()
                    percent = min(100.0, 100 * elapsed / total)
                    numeric = field_type(feedback, inv.feedback, "feedback") != "string"
                    set_field(feedback, inv.feedback,
                              percent if numeric else f"{cap.name} {percent:.0f}%", "feedback")
                    handle.publish_feedback(feedback)
                time.sleep(min(0.05, total / 10))
            changes = self._finish(cap, binding)
            self._say(f"done {step}: {', '.join(changes) or 'no change'}")
            handle.succeed()
            return self._result(cap, cls.Result(), True, json.dumps(changes))

        def _serve(self, cap: Capability, request: Any, response: Any) -> Any:
            try:
                step, binding = self._begin(cap, request)
            except CapabilityError as e:
                self._say(f"refused {cap.name}: {e}")
                return self._result(cap, response, False, str(e))
            time.sleep(self.durations.get(cap.name, self.duration))
            changes = self._finish(cap, binding)
            self._say(f"done {step}: {', '.join(changes) or 'no change'}")
            return self._result(cap, response, True, json.dumps(changes))

        def destroy_node(self) -> None:
            for server in self.action_servers:
                server.destroy()
            for service in self.served:
                self.destroy_service(service)
            super().destroy_node()

    return MockRobot()
