# SPDX-License-Identifier: MIT
"""`serve --executor ros`: the API over a ROS 2 robot's planning node, executor and status topic.

The robot's session is the planning node's (one per namespace): instructions go to its plan
service, observed facts to its set-facts service, the world comes from its get-world service
and the capabilities from its latched capabilities topic (what the robots registered). A plan is
executed by asking the planning node to plan its goal stages again on the world of now and send
the plan to the executor node; every execution on the status topic is followed, also those that
another client started (`lingua-plan ros send`), and cancelled through the executor's service.
"""

from __future__ import annotations

import collections
import contextlib
import logging
import queue
import threading
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

from typing_extensions import override

from lingua_pddl.errors import BackendUnavailableError, CapabilityError
from lingua_pddl.server import views
from lingua_pddl.server.hub import Busy, Execution, Hub

if TYPE_CHECKING:
    from lingua_pddl.constraints import Constraints
    from lingua_pddl.domain import Domain
    from lingua_pddl.ros.protocol import Message, Reply, StatusMessage

logger = logging.getLogger(__name__)

SEEN = 5000  # status messages remembered, to drop the repeats of a late-joining history


class RosHub(Hub):
    """The planning node of one namespace behind the API."""

    def __init__(self, namespace: str, domain: Domain, *, timeout: float = 60.0,
                 connect_timeout: float = 10.0) -> None:
        from std_msgs.msg import String

        from lingua_pddl.ros import qos
        from lingua_pddl.ros.client import PlannerClient
        from lingua_pddl.ros.protocol import CAPABILITIES_TOPIC, GET_WORLD

        super().__init__()
        self.namespace = namespace
        self.timeout = timeout
        self._vocabulary = domain  # shown until the planning node publishes its capabilities
        self._domain: Domain | None = None
        self._domain_json: dict[str, Any] | None = None
        self.client = PlannerClient(namespace)
        self.client.node.create_subscription(String, CAPABILITIES_TOPIC, self._on_capabilities,
                                             qos.latched())
        if not self.client.wait_for_service(GET_WORLD, connect_timeout):
            where = self.client.node.resolve_service_name(GET_WORLD)
            self.client.close()
            raise BackendUnavailableError(f"no planning node offers {where} (same "
                                          "ROS_DOMAIN_ID and --namespace?)",
                                          install="start one: lingua-plan ros demo")
        self._stopping = threading.Event()
        self._seen: collections.OrderedDict[str, None] = collections.OrderedDict()
        threading.Thread(target=self._follow, daemon=True, name="lingua-ros-status").start()

    # -- reading ---------------------------------------------------------------------------------

    @override
    def domain_json(self) -> dict[str, Any]:
        with self._lock:
            if self._domain_json is None:
                self._domain_json = views.domain_json(self._domain or self._vocabulary)
            return self._domain_json

    @override
    def world_json(self) -> dict[str, Any]:
        from lingua_pddl.world import World

        data = self._call_get_world()
        world = World.model_validate(data["world"])
        # The planning node plans each request on the world its robots report: the facts the
        # next instruction is planned on are the observed ones.
        return views.world_json(world, world, self.world_version)

    @override
    def check_fail(self, fail: dict[str, int]) -> dict[str, int]:
        raise CapabilityError("'fail' injects failures only in simulation",
                              fix="leave it out with --executor ros (a mock robot takes --fail)")

    # -- planning --------------------------------------------------------------------------------

    @override
    def plan_text(self, text: str, constraints: Constraints | None = None) -> dict[str, Any]:
        from lingua_pddl.ros.protocol import PlanRequest

        obj = self._plan_request(PlanRequest(text=text, execute=False,
                                             **_constraint_fields(constraints)))
        self._stop_if_asked(obj)
        return obj

    @override
    def plan_goals(self, goals: Sequence[str], constraints: Constraints | None = None
                   ) -> dict[str, Any]:
        from lingua_pddl.facts import parse_goal
        from lingua_pddl.ros.protocol import PlanRequest

        stages = [[str(lit) for lit in parse_goal(g)] for g in goals]
        return self._plan_request(PlanRequest(goals=stages, execute=False,
                                              **_constraint_fields(constraints)))

    def _plan_request(self, request: Message) -> dict[str, Any]:
        from lingua_pddl.ros.protocol import PLAN

        data = self._checked(self.client.call(PLAN, request, self.timeout))
        obj = dict(data["result"])
        obj["links"] = list(data.get("links", []))
        obj["explanation"] = list(data.get("explanation", []))
        return self._keep(obj, None)

    # -- the world -------------------------------------------------------------------------------

    @override
    def observe(self, facts: Sequence[str]) -> dict[str, Any]:
        from lingua_pddl.ros.protocol import SET_FACTS, FactsRequest

        wanted = {str(lit.atom) for lit in views.observed_literals(facts)}
        now = set(self._call_get_world()["facts"])
        request = FactsRequest(set=sorted(wanted - now), clear=sorted(now - wanted),
                               source="the dashboard")
        self._checked(self.client.call(SET_FACTS, request, self.timeout))
        self._world_changed()
        return self.world_json()

    # -- executing -------------------------------------------------------------------------------

    @override
    def execute(self, plan_id: str, fail: dict[str, int] | None = None) -> dict[str, Any]:
        from lingua_pddl.ros.protocol import PLAN, PlanRequest

        obj = self._planned(plan_id)
        if fail:
            self.check_fail(fail)
        request = PlanRequest(goals=[list(stage) for stage in obj["goals"]], execute=True)
        reply = self.client.call(PLAN, request, self.timeout)
        if not reply.ok and "still running" in reply.error:  # the node's word for busy
            raise Busy(reply.error)
        data = self._checked(reply)
        if data["result"]["status"] != "planned" or not data.get("plan_id"):
            raise CapabilityError(f"the planning node could not plan {plan_id} again on the "
                                  f"world of now: {data['result'].get('reason')}",
                                  fix="plan again")
        execution = self._execution(str(data["plan_id"]), plan_id)
        self._announce(execution)
        return execution.to_json()

    @override
    def cancel(self, execution_id: str) -> dict[str, Any]:
        execution = self._find(execution_id)
        if execution.status == "running":
            self._checked(self.client.cancel(execution_id, timeout=self.timeout))
            execution.ended.wait(30)
        return self.execution_json(execution_id)

    def _execution(self, execution_id: str, plan_id: str | None) -> Execution:
        """The execution of a ROS plan id (made on its first sight: a request or an event)."""
        with self._lock:
            execution = self._executions.get(execution_id)
            if execution is None:
                execution = Execution(id=execution_id, plan_id=plan_id)
                self._add_execution(execution)
            elif execution.plan_id is None:
                execution.plan_id = plan_id
            return execution

    def _follow(self) -> None:
        """Every status message: an executor event of a run, and at the end its report."""
        from lingua_pddl.ros.protocol import encode

        while not self._stopping.is_set():
            try:
                status = self.client.statuses.get(timeout=0.2)
            except queue.Empty:
                continue
            key = encode(status)
            if key in self._seen:  # a late-joining history repeats what came live
                continue
            self._seen[key] = None
            while len(self._seen) > SEEN:
                self._seen.popitem(last=False)
            try:
                self._on_status(status)
            except Exception:  # one bad message must not stop following the others
                logger.exception("status message of plan %s not followed", status.plan_id)

    def _on_status(self, status: StatusMessage) -> None:
        execution = self._execution(status.plan_id, None)
        self._event(execution, dict(status.event))
        if status.final:
            report = status.report or {}
            self._ended(execution, str(report.get("status", "failed")),
                        report.get("reason") or None, int(report.get("replans", 0)),
                        [str(f) for f in report.get("final_state", [])])

    def _on_capabilities(self, msg: Any) -> None:
        from lingua_pddl.domain import Domain
        from lingua_pddl.ros.protocol import CAPABILITIES_TOPIC, CapabilitiesMessage, decode

        with contextlib.suppress(CapabilityError, ValueError):
            message = decode(msg.data, CapabilitiesMessage, CAPABILITIES_TOPIC)
            domain = Domain.model_validate(message.domain)
            with self._lock:
                self._domain, self._domain_json = domain, None

    def _call_get_world(self) -> dict[str, Any]:
        from lingua_pddl.ros.protocol import GET_WORLD

        return self._checked(self.client.call(GET_WORLD, None, self.timeout))

    @staticmethod
    def _checked(reply: Reply) -> dict[str, Any]:
        """The reply's data; its error as the exception the API maps to a status."""
        if reply.ok:
            return dict(reply.data)
        if reply.kind == "bad_input":
            raise CapabilityError(reply.error, fix="see the planning node's reason")
        raise BackendUnavailableError(reply.error)

    @override
    def close(self) -> None:
        self._stopping.set()
        super().close()
        self.client.close()


def _constraint_fields(constraints: Constraints | None) -> dict[str, list[str]]:
    """The prohibitions as a plan request's `avoid` and `never` fields."""
    return constraints.to_json() if constraints else {}
