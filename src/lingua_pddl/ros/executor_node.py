# SPDX-License-Identifier: MIT
"""The executor node: re-validates plans from the plan topic and runs them on ROS 2 servers.

A plan arriving on the topic is checked before anything is dispatched: every step must be a
capability some robot registered (as the latched capabilities topic says), its arguments must
fit their types and ranges, and the plan must be valid from the world it was made for. Plans
run one at a time in a worker thread through `execute_plan` with the RosExecutor (so retries,
replanning from the observed state and the replan budget are the execution layer's); every
event goes to the status topic with the plan id, the last one with the report. `lingua/cancel`
cancels the running plan, and with it the goal running on the action server.
"""

from __future__ import annotations

import logging
import queue
import threading
from typing import Any

from lingua_pddl.constraints import parse_constraints
from lingua_pddl.domain import Domain, first_error_message
from lingua_pddl.errors import CapabilityError
from lingua_pddl.executors.base import EventKind, ExecutionEvent
from lingua_pddl.executors.run import RecoveryPolicy, execute_plan
from lingua_pddl.facts import parse_literal
from lingua_pddl.plan import Step
from lingua_pddl.ros.executor import RosExecutor, check_arguments
from lingua_pddl.ros.protocol import (
    CANCEL,
    CAPABILITIES_TOPIC,
    PLAN_TOPIC,
    STATUS_TOPIC,
    CancelRequest,
    CapabilitiesMessage,
    PlanMessage,
    Reply,
    StatusMessage,
    decode,
    encode,
)
from lingua_pddl.task import PlanningTask, make_task
from lingua_pddl.world import World, check_world

logger = logging.getLogger(__name__)


def check_plan(domain: Domain | None,
               message: PlanMessage) -> tuple[PlanningTask, tuple[Step, ...]]:
    """Re-validate a plan from the topic against the registered capabilities.

    Raises:
        CapabilityError: one line saying why the plan is refused.
    """
    where = f"plan {message.plan_id}"
    if domain is None:
        raise CapabilityError(f"{where}: no capabilities are known yet",
                              fix="wait for the planning node's capabilities topic")
    steps = []
    for i, raw in enumerate(message.steps, 1):
        name = raw.get("capability")
        cap = domain.capability(str(name))
        if cap is None:
            raise CapabilityError(f"{where} step {i}: capability {name!r} is not declared by "
                                  "any robot", fix="plan only with registered capabilities")
        args = raw.get("args") or {}
        if not isinstance(args, dict):
            raise CapabilityError(f"{where} step {i}: args must be an object", fix="send {}")
        prerequisite = raw.get("prerequisite", False)
        if not isinstance(prerequisite, bool):
            raise CapabilityError(f"{where} step {i}: prerequisite must be true or false",
                                  fix="send the step as the planning node does")
        # The flag is kept so that the run's events show the plan as it was planned.
        step = Step(capability=cap.name, args=args, prerequisite=prerequisite)
        check_arguments(cap, step)
        steps.append(step)
    try:
        world = World.model_validate(message.world)
        check_world(domain, world)
        stages = tuple(tuple(parse_literal(f) for f in stage) for stage in message.stages)
        task = make_task(domain, world, stages, tags=tuple(message.tags),
                         constraints=parse_constraints(message.avoid, message.never))
    except CapabilityError as e:
        raise CapabilityError(f"{where}: {e.detail}", fix=e.fix) from None
    except ValueError as e:
        raise CapabilityError(f"{where}: {first_error_message(e)}",
                              fix="send a world as the planning node does") from None
    from lingua_pddl.pipeline import validate_task_plan

    report = validate_task_plan(task, steps)
    if not report.valid:
        raise CapabilityError(f"{where} is not valid: {report.message}",
                              fix="replan from the current world")
    return task, tuple(steps)


def make_executor_node(*, namespace: str = "", node_name: str = "lingua_executor",
                       policy: RecoveryPolicy | None = None, planner: str = "auto",
                       planner_timeout: float = 30.0, connect_timeout: float = 2.0) -> Any:
    """Build the executor node (rclpy must be initialised)."""
    from rclpy.callback_groups import MutuallyExclusiveCallbackGroup
    from rclpy.node import Node
    from std_msgs.msg import String
    from test_msgs.srv import BasicTypes

    from lingua_pddl.ros import qos

    latched, status_qos, reliable = qos.latched(), qos.status(), qos.reliable()

    class ExecutorNode(Node):
        def __init__(self) -> None:
            super().__init__(node_name, namespace=namespace)
            self.domain: Domain | None = None
            self.lock = threading.Lock()
            self.plans: queue.Queue[tuple[PlanMessage, PlanningTask, tuple[Step, ...]] | None] \
                = queue.Queue()
            self.current: tuple[str, threading.Event] | None = None
            self.seen: set[str] = set()
            group = MutuallyExclusiveCallbackGroup()
            self.status_pub = self.create_publisher(String, STATUS_TOPIC, status_qos)
            self.create_subscription(String, CAPABILITIES_TOPIC, self._on_capabilities, latched,
                                     callback_group=group)
            self.create_subscription(String, PLAN_TOPIC, self._on_plan, reliable,
                                     callback_group=group)
            self.create_service(BasicTypes, CANCEL, self._cancel, callback_group=group)
            self.executor_ = RosExecutor(self, Domain(name="empty"),
                                         connect_timeout=connect_timeout)
            self.worker = threading.Thread(target=self._work, name="lingua-executor",
                                           daemon=True)
            self.worker.start()

        def _on_capabilities(self, msg: Any) -> None:
            try:
                message = decode(msg.data, CapabilitiesMessage, CAPABILITIES_TOPIC)
                domain = Domain.model_validate(message.domain)
            except (CapabilityError, ValueError) as e:
                self.get_logger().warning(f"ignoring a capabilities message: {e}")
                return
            with self.lock:
                self.domain = domain

        def _publish(self, plan_id: str, event: dict[str, Any], final: bool = False,
                     report: dict[str, Any] | None = None, observed: bool = False) -> None:
            message = StatusMessage(plan_id=plan_id, event=event, final=final, report=report,
                                    observed=observed)
            self.status_pub.publish(String(data=encode(message)))

        def _on_plan(self, msg: Any) -> None:
            try:
                message = decode(msg.data, PlanMessage, PLAN_TOPIC)
            except CapabilityError as e:
                self.get_logger().error(f"refused a plan: {e}")
                return
            if message.plan_id in self.seen:
                return
            self.seen.add(message.plan_id)
            with self.lock:
                domain = self.domain
            try:
                task, steps = check_plan(domain, message)
            except CapabilityError as e:
                self.get_logger().error(f"refused: {e}")
                event = ExecutionEvent(kind=EventKind.FAILED, plan_id="p1",
                                       error=f"refused: {e}").to_json()
                self._publish(message.plan_id, event, final=True,
                              report={"status": "failed", "reason": str(e), "events": [event],
                                      "replans": 0, "final_state": []})
                return
            self.plans.put((message, task, steps))

        def _cancel(self, request: Any, response: Any) -> Any:
            try:
                wanted = decode(request.string_value or '{"schema": "lingua-pddl/ros/1"}',
                                CancelRequest, CANCEL).plan_id
                current = self.current
                if current is None or (wanted is not None and wanted != current[0]):
                    reply = Reply(ok=False, error="no such plan is running")
                else:
                    current[1].set()
                    reply = Reply(ok=True, data={"plan_id": current[0]})
            except CapabilityError as e:
                reply = Reply(ok=False, error=str(e))
            response.bool_value = reply.ok
            response.string_value = encode(reply)
            return response

        def _work(self) -> None:
            while True:
                item = self.plans.get()
                if item is None:
                    return
                message, task, steps = item
                cancel = threading.Event()
                self.current = (message.plan_id, cancel)
                self.executor_.domain = task.full_domain or task.domain

                # Events go out exactly as the simulated run reports them (`--events jsonl`);
                # their `plan_id` is the revision within the run (p1, then p2 after a replan).
                def publish(event: ExecutionEvent, plan_id: str = message.plan_id) -> None:
                    if event.kind not in (EventKind.COMPLETED, EventKind.FAILED,
                                          EventKind.CANCELLED):
                        self._publish(plan_id, event.to_json())

                try:
                    report = execute_plan(task, steps, self.executor_, policy=policy,
                                          subscribers=[publish], cancel=cancel, planner=planner,
                                          planner_timeout=planner_timeout)
                    self._publish(message.plan_id, report.events[-1].to_json(), final=True,
                                  report=report.to_json(), observed=True)
                except Exception as e:  # a bug must still end the plan on the topic
                    logger.exception("plan %s crashed", message.plan_id)
                    event = ExecutionEvent(kind=EventKind.FAILED, plan_id="p1",
                                           error=f"executor error: {e}").to_json()
                    self._publish(message.plan_id, event, final=True,
                                  report={"status": "failed", "reason": str(e), "events": [event],
                                          "replans": 0, "final_state": []})
                finally:
                    self.current = None

        def destroy_node(self) -> None:
            self.plans.put(None)
            if self.current is not None:
                self.current[1].set()
            self.worker.join(timeout=5)
            self.executor_.close()
            super().destroy_node()

    return ExecutorNode()
