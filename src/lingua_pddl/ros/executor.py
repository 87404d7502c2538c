# SPDX-License-Identifier: MIT
"""RosExecutor: runs steps as ROS 2 actions and services, fitting the executor protocol.

Each capability names its action or service, its type and the mapping of arguments to fields
(`invoke` in the domain). Arguments are type- and range-checked against the capability before
anything is sent. The step waits at most its timeout; a cancel of the run cancels the running
goal on the action server; feedback becomes progress; a server that does not answer fails the
step (never a success). The node must be spun by an executor in another thread: this class only
waits on futures, it never spins.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from typing import Any

from lingua_pddl.domain import Capability, Domain
from lingua_pddl.errors import CapabilityError, LinguaPddlError
from lingua_pddl.executors.base import StepOutcome
from lingua_pddl.plan import Step
from lingua_pddl.ros.interfaces import (
    check_mapping,
    fill_goal,
    get_field,
    import_interface,
    read_result,
)

POLL = 0.01  # seconds between looks at a future
# action_msgs/msg/GoalStatus codes
_STATUS = {0: "unknown", 1: "accepted", 2: "executing", 3: "canceling", 4: "succeeded",
           5: "canceled", 6: "aborted"}
_SUCCEEDED = 4


def check_arguments(cap: Capability, step: Step) -> dict[str, Any]:
    """Every robot argument with its default, type- and range-checked; nothing undeclared.

    Raises:
        CapabilityError: naming the capability, the argument and what is wrong.
    """
    robot = {p.name: p for p in cap.robot_parameters()}
    for name in step.args:
        if name not in robot:
            raise CapabilityError(f"step {step}: {cap.name} takes no argument {name!r}",
                                  fix=f"arguments: {', '.join(robot) or 'none'}")
    out: dict[str, Any] = {}
    for name, param in robot.items():
        value = step.args.get(name, param.default)
        if value is None:
            raise CapabilityError(f"step {step}: argument {name!r} is missing",
                                  fix="the plan must give every robot argument")
        if param.is_value:
            try:
                value = param.check_value(value)
            except CapabilityError as e:
                raise CapabilityError(f"step {step}: {e.detail}", fix="send a valid value"
                                      ) from None
        elif not isinstance(value, str):
            raise CapabilityError(f"step {step}: argument {name!r} must be an object name, got "
                                  f"{value!r}", fix="send the object's name")
        out[name] = value
    return out


class RosExecutor:
    """Runs steps on ROS 2 action and service servers through `node`."""

    name = "ros"

    def __init__(self, node: Any, domain: Domain, *, connect_timeout: float = 2.0,
                 cancel_wait: float = 3.0) -> None:
        from rclpy.callback_groups import ReentrantCallbackGroup

        self.node = node
        self.domain = domain
        self.connect_timeout = connect_timeout
        self.cancel_wait = cancel_wait
        self._group = ReentrantCallbackGroup()
        self._clients: dict[tuple[str, str], Any] = {}
        self._lock = threading.Lock()

    def _client(self, cap: Capability) -> tuple[Any, Any]:
        """(client, interface class), created once per target and type."""
        inv = cap.invoke
        assert inv is not None and inv.interface is not None and inv.ros_target is not None
        cls = import_interface(inv.interface)
        is_action = inv.ros_action is not None
        if is_action:
            check_mapping(cap, cls.Goal, cls.Result, cls.Feedback)
        else:
            check_mapping(cap, cls.Request, cls.Response, None)
        key = (inv.ros_target, inv.interface)
        with self._lock:
            client = self._clients.get(key)
            if client is None:
                if is_action:
                    client = _action_client(self.node, cls, inv.ros_target, self._group)
                else:
                    client = self.node.create_client(cls, inv.ros_target,
                                                     callback_group=self._group)
                self._clients[key] = client
        return client, cls

    def close(self) -> None:
        """Destroy every client."""
        with self._lock:
            for client in self._clients.values():
                client.destroy()
            self._clients.clear()

    def run_step(self, step: Step, *, timeout: float, cancel: threading.Event,
                 progress: Callable[[str], None]) -> StepOutcome:
        """Send the step to its action or service and wait for the answer (see Executor)."""
        cap = self.domain.capability(step.capability)
        if cap is None:
            return StepOutcome(success=False, error=f"{step.capability} is not a registered "
                               "capability")
        inv = cap.invoke
        if inv is None or inv.ros_target is None:
            return StepOutcome(success=False, error=f"{cap.name} declares no ROS 2 action or "
                               "service (invoke.ros_action / invoke.ros_service)")
        if inv.interface is None:
            return StepOutcome(success=False, error=f"{cap.name} declares no interface type "
                               "(invoke.interface, e.g. nav2_msgs/action/NavigateToPose)")
        try:
            args = check_arguments(cap, step)
            client, cls = self._client(cap)
        except LinguaPddlError as e:
            return StepOutcome(success=False, error=str(e))
        deadline = time.monotonic() + timeout
        if inv.ros_action is not None:
            return self._run_action(cap, args, client, cls, deadline, cancel, progress)
        return self._run_service(cap, args, client, cls, deadline, cancel)

    def _wait(self, future: Any, deadline: float, cancel: threading.Event) -> str:
        """'done', 'cancelled' or 'timeout'."""
        while not future.done():
            if cancel.is_set():
                return "cancelled"
            if time.monotonic() >= deadline:
                return "timeout"
            time.sleep(POLL)
        return "done"

    def _connect(self, cap: Capability, args: dict[str, Any], server: str,
                 is_ready: Callable[[], bool], make: Callable[[], Any], deadline: float,
                 cancel: threading.Event) -> Any:
        """The filled goal or request once the server answers; else the failed outcome."""
        limit = min(deadline, time.monotonic() + self.connect_timeout)
        while not is_ready():
            if cancel.is_set():
                return StepOutcome(success=False, cancelled=True, error="cancelled")
            if time.monotonic() >= limit:
                return StepOutcome(success=False, error=f"{server} is not available (no answer "
                                   f"within {self.connect_timeout:g} s; is the robot node "
                                   "running?)")
            time.sleep(POLL * 5)
        try:
            return fill_goal(cap, args, make())
        except CapabilityError as e:
            return StepOutcome(success=False, error=str(e))

    def _run_action(self, cap: Capability, args: dict[str, Any], client: Any, cls: Any,
                    deadline: float, cancel: threading.Event,
                    progress: Callable[[str], None]) -> StepOutcome:
        inv = cap.invoke
        assert inv is not None and inv.ros_action is not None
        target = self.node.resolve_topic_name(inv.ros_action)
        goal = self._connect(cap, args, f"action server {target}", client.server_is_ready,
                             cls.Goal, deadline, cancel)
        if isinstance(goal, StepOutcome):
            return goal

        def on_feedback(message: Any) -> None:
            if inv.feedback:
                try:
                    value = get_field(message.feedback, inv.feedback, "feedback")
                except CapabilityError:
                    return
                text = f"{value:.3g}" if isinstance(value, float) else str(value)
                if text:
                    progress(text)

        sent = client.send_goal_async(goal, feedback_callback=on_feedback)
        state = self._wait(sent, deadline, cancel)
        if state != "done":
            sent.cancel()
            return StepOutcome(success=False, cancelled=state == "cancelled",
                               timed_out=state == "timeout",
                               error=f"{target} did not accept the goal in time"
                               if state == "timeout" else "cancelled")
        handle = sent.result()
        if handle is None or not handle.accepted:
            return StepOutcome(success=False, error=f"{target} rejected the goal")
        result_future = handle.get_result_async()
        state = self._wait(result_future, deadline, cancel)
        if state != "done":
            handle.cancel_goal_async()
            # The server answers a cancel with its result; give it a moment to say what it saw.
            self._wait(result_future, time.monotonic() + self.cancel_wait, threading.Event())
            observed: tuple[Any, ...] = ()
            if result_future.done():
                try:
                    _, observed, _ = read_result(cap, result_future.result().result)
                except CapabilityError:
                    observed = ()
            if state == "cancelled":
                return StepOutcome(success=False, cancelled=True, observed=observed,
                                   error=f"cancelled; cancel sent to {target}")
            return StepOutcome(success=False, timed_out=True, observed=observed,
                               error=f"{target} did not finish in time; goal cancelled")
        response = result_future.result()
        try:
            ok, observed, error = read_result(cap, response.result)
        except CapabilityError as e:
            return StepOutcome(success=False, error=str(e))
        status = _STATUS.get(response.status, str(response.status))
        if response.status != _SUCCEEDED or ok is False:
            return StepOutcome(success=False, observed=observed,
                               error=error or f"{target} ended the goal: {status}")
        return StepOutcome(success=True, observed=observed)

    def _run_service(self, cap: Capability, args: dict[str, Any], client: Any, cls: Any,
                     deadline: float, cancel: threading.Event) -> StepOutcome:
        inv = cap.invoke
        assert inv is not None and inv.ros_service is not None
        target = self.node.resolve_service_name(inv.ros_service)
        request = self._connect(cap, args, f"service {target}", client.service_is_ready,
                                cls.Request, deadline, cancel)
        if isinstance(request, StepOutcome):
            return request
        future = client.call_async(request)
        state = self._wait(future, deadline, cancel)
        if state != "done":
            client.remove_pending_request(future)
            return StepOutcome(success=False, cancelled=state == "cancelled",
                               timed_out=state == "timeout",
                               error="cancelled" if state == "cancelled"
                               else f"{target} did not answer in time")
        try:
            ok, observed, error = read_result(cap, future.result())
        except CapabilityError as e:
            return StepOutcome(success=False, error=str(e))
        if ok is False:
            return StepOutcome(success=False, observed=observed,
                               error=error or f"{target} answered: failed")
        return StepOutcome(success=True, observed=observed)


def _action_client(node: Any, action_type: Any, name: str, group: Any) -> Any:
    """An rclpy ActionClient made safe to create while its node spins in another thread.

    rclpy's constructor adds the client to the node's waitables before it creates the lock its
    `is_ready` takes, so an executor thread that reaches it in between fails with
    "'ActionClient' object has no attribute '_lock'" (seen once in the one-command demo test).
    The lock exists here before the constructor runs.
    """
    import threading

    from rclpy.action.client import ActionClient

    class _Client(ActionClient):  # type: ignore[type-arg]
        def __init__(self) -> None:
            self._lock = threading.Lock()
            super().__init__(node, action_type, name, callback_group=group)

    return _Client()

