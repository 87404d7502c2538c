# SPDX-License-Identifier: MIT
"""The wire protocol between lingua-pddl's ROS 2 nodes: names, and versioned JSON messages.

Custom `.msg`/`.srv` types cannot be generated from what installs from PyPI, so every topic is a
`std_msgs/msg/String` and every service a `test_msgs/srv/BasicTypes` (request: `string_value`;
response: `bool_value` for success and `string_value`), each carrying one JSON object with
`"schema": "lingua-pddl/ros/1"`. Every message is validated on receipt with the models below;
anything else is refused with a one-line reason. This module does not import rclpy.

Names are relative to the namespace of the nodes (`--namespace robot1` gives `/robot1/lingua/plan`).
"""

from __future__ import annotations

import json
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationError

from lingua_pddl.domain import first_error_message
from lingua_pddl.errors import CapabilityError

SCHEMA = "lingua-pddl/ros/1"
TOPIC_TYPE = "std_msgs/msg/String"
SERVICE_TYPE = "test_msgs/srv/BasicTypes"

# Services of the planning node.
REGISTER = "lingua/register_capability"
UNREGISTER = "lingua/unregister_capability"
PLAN = "lingua/plan"
SET_FACTS = "lingua/set_facts"
GET_WORLD = "lingua/get_world"
# Service of the executor node.
CANCEL = "lingua/cancel"
# Topics.
PLAN_TOPIC = "lingua/plan"  # the current plan (planning node -> executor)
CAPABILITIES_TOPIC = "lingua/capabilities"  # latched: vocabulary + registered capabilities
STATUS_TOPIC = "lingua/status"  # execution events (executor -> everyone), kept for late joiners
STATUS_HISTORY = 500


class Message(BaseModel):
    """Base of every message: the schema tag, and no unknown fields."""

    model_config = ConfigDict(extra="forbid", frozen=True)
    schema_: Literal["lingua-pddl/ros/1"] = Field(default="lingua-pddl/ros/1", alias="schema")


class RegisterRequest(Message):
    """Declare (or, with `update`, replace) capabilities of one robot node.

    `capabilities` are entries as in a domain file; `facts` are the facts the node owns now
    (every fact of its `owns` predicates is replaced by them).
    """

    owner: str
    capabilities: list[dict[str, Any]]
    owns: list[str] = []
    facts: list[str] = []
    update: bool = False


class UnregisterRequest(Message):
    """Withdraw capabilities of a node (all of them when `names` is empty)."""

    owner: str
    names: list[str] = []


class PlanRequest(Message):
    """Plan from text or from goal stages; `execute` sends the plan to the executor."""

    text: str | None = None
    goals: list[list[str]] = []
    execute: bool = True
    tags: list[str] = []
    backend: str | None = None
    optimal: bool = False
    avoid: list[str] = []  # steps no plan may take: "pick_up(object=cup)"
    never: list[str] = []  # facts never to change: "holding(cup)", "not fan_off"


class FactsRequest(Message):
    """Make facts true (`set`) and false (`clear`) in the planning node's world."""

    set: list[str] = []
    clear: list[str] = []
    source: str = ""


class CancelRequest(Message):
    """Cancel the running plan (or only the plan called `plan_id`)."""

    plan_id: str | None = None


class Reply(Message):
    """A service reply: ok, a one-line error and its kind, and a payload.

    `kind` is `bad_input` (the request, a capability or a fact is wrong: fix it and send again)
    or `environment` (a node that is missing or busy: start it, or wait).
    """

    ok: bool
    error: str = ""
    kind: Literal["", "bad_input", "environment"] = ""
    data: dict[str, Any] = {}


class PlanMessage(Message):
    """A plan for the executor: its steps, the goal stages, and the world it starts from."""

    plan_id: str
    session: str
    steps: list[dict[str, Any]]
    stages: list[list[str]]
    world: dict[str, Any]
    tags: list[str] = []
    avoid: list[str] = []  # the prohibitions the plan keeps (the executor checks them too)
    never: list[str] = []


class CapabilitiesMessage(Message):
    """The vocabulary (types, predicates, constants) and every registered capability."""

    session: str
    domain: dict[str, Any]
    owners: dict[str, str]  # capability -> owning node


class StatusMessage(Message):
    """One execution event of a plan; the last one (`final`) carries the report."""

    plan_id: str
    event: dict[str, Any]
    final: bool = False
    report: dict[str, Any] | None = None
    observed: bool = False  # the report's final_state is what the robot was seen in


def encode(message: Message) -> str:
    """The JSON text of a message."""
    return json.dumps(message.model_dump(mode="json", by_alias=True))


def decode(text: str, model: type[Message], where: str) -> Any:
    """Read and check one message.

    Raises:
        CapabilityError: one line naming where it came from and what is wrong.
    """
    try:
        data = json.loads(text)
    except json.JSONDecodeError as e:
        raise CapabilityError(f"{where}: not JSON ({e.msg})",
                              fix=f"send a JSON object with \"schema\": \"{SCHEMA}\"") from None
    if not isinstance(data, dict):
        raise CapabilityError(f"{where}: expected a JSON object", fix="send an object")
    if data.get("schema") != SCHEMA:
        raise CapabilityError(f"{where}: schema {data.get('schema')!r} is not {SCHEMA!r}",
                              fix=f"add \"schema\": \"{SCHEMA}\"")
    try:
        return model.model_validate(data)
    except ValidationError as e:
        raise CapabilityError(f"{where}: {first_error_message(e)}",
                              fix=f"see lingua_pddl.ros.protocol.{model.__name__}") from None
