"""Plan files as `lingua-plan validate` reads them: a validation report, or a one-line error.

The CLI reads the file with load_plan_steps, then validates with validate_task_plan.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from lingua_pddl.errors import CapabilityError
from lingua_pddl.facts import parse_goal
from lingua_pddl.loading import load_domain
from lingua_pddl.pipeline import plan_cost, validate_task_plan
from lingua_pddl.plan_files import load_plan_steps
from lingua_pddl.task import make_task
from lingua_pddl.validation import ValidationReport

from .contract import FUZZ, answer, scratch, write
from .strategies import WORDS, dump_json, file_bytes, keys, mutated, scalars, values

BUNDLE = load_domain("household")
TASK = make_task(BUNDLE.domain, BUNDLE.world, tuple(
    parse_goal(g) for g in ("item_at(red_cup,user)", "waited(10)", "spoken(hello)")))
# The plan `plan --json` prints for TASK, and the same plan in IPC format.
PLAN_JSON = {"status": "planned", "steps": [
    {"capability": "navigate_to", "args": {"location": "coffee_table"}, "prerequisite": True},
    {"capability": "look_at", "args": {"object": "red_cup"}, "prerequisite": True},
    {"capability": "pick_up", "args": {"object": "red_cup"}, "prerequisite": True},
    {"capability": "navigate_to", "args": {"location": "user"}, "prerequisite": True},
    {"capability": "place", "args": {"object": "red_cup", "location": "user"}},
    {"capability": "wait", "args": {"duration": 10.0}},
    {"capability": "speak", "args": {"text": "hello"}}], "cost": 7}
PLAN_IPC = ["(navigate_to coffee_table living_room)", "(look_at red_cup coffee_table)",
            "(pick_up red_cup coffee_table)", "(navigate_to user coffee_table)",
            "(place red_cup user)", "(wait v10)", "(speak hello)", "; cost = 7 (unit cost)"]
CAPABILITIES = [c.name for c in BUNDLE.domain.capabilities]
PARAMETERS = sorted({p.name for c in BUNDLE.domain.capabilities for p in c.parameters})
OBJECTS = [o.name for o in BUNDLE.world.objects]


def validate(path: Path) -> None:
    steps = answer(lambda: load_plan_steps(path, TASK))
    if isinstance(steps, CapabilityError):
        return
    report = answer(lambda: validate_task_plan(TASK, steps))
    assert isinstance(report, (ValidationReport, CapabilityError))
    if isinstance(report, ValidationReport):  # the CLI prints the cost of every plan it read
        answer(lambda: plan_cost(TASK.domain, list(steps)))


step_objects = st.fixed_dictionaries(
    {"capability": st.sampled_from(CAPABILITIES) | scalars},
    optional={"args": st.dictionaries(st.sampled_from(PARAMETERS) | keys,
                                      st.sampled_from(OBJECTS) | values, max_size=3) | values,
              "planning_args": values, "prerequisite": values})
plan_data = st.one_of(
    values,
    st.lists(step_objects | values, max_size=4),
    st.fixed_dictionaries({"steps": values | st.lists(step_objects | values, max_size=4)}),
    mutated(PLAN_JSON),
    mutated(PLAN_JSON["steps"]),
)


@settings(FUZZ, max_examples=200)
@given(plan_data)
def test_json_plan(data):
    with scratch() as folder:
        validate(write(folder, "plan.json", dump_json(data)))


@st.composite
def ipc_texts(draw):
    lines = list(PLAN_IPC)
    for _ in range(draw(st.integers(1, 3))):
        at = draw(st.integers(0, len(lines)))
        tokens = st.sampled_from(CAPABILITIES + OBJECTS + WORDS + ["(", ")", ";", "v10"])
        line = draw(st.lists(tokens, max_size=4).map(" ".join))
        op = draw(st.sampled_from(["replace", "insert", "wrap", "delete"]))
        if op == "replace" and at < len(lines):
            lines[at] = line
        elif op == "wrap":
            lines.insert(at, "(" + line + ")")
        elif op == "delete" and at < len(lines):
            del lines[at]
        else:
            lines.insert(at, line)
    return draw(st.sampled_from(["\n", "\r\n", "\r", " "])).join(lines)


@settings(FUZZ, max_examples=150)
@given(ipc_texts(), st.sampled_from(["plan.txt", "plan", "plan.json", "sas_plan"]))
def test_ipc_plan(text, name):
    with scratch() as folder:
        validate(write(folder, name, text))


@settings(FUZZ, max_examples=60)
@given(file_bytes([dump_json(PLAN_JSON).encode(), "\n".join(PLAN_IPC).encode()]))
def test_bytes_as_plan(data):
    with scratch() as folder:
        validate(write(folder, "plan.json", data))


@pytest.mark.parametrize("text", [
    '{"steps": 5}', '{"steps": null}', '{"steps": "abc"}', '{"steps": {"a": 1}}', "[5]",
    '[{"capability": "wait", "args": {"duration": [1]}}]',
    '[{"capability": "wait", "args": {"duration": {"x": 1}}}]',
    '[{"capability": "navigate_to", "args": {"location": 5}}]',
    '[{"capability": "navigate_to", "args": {"location": ["user"]}}]',
    '[{"capability": "speak", "args": {"text": null}}]',
    '[{"capability": "wait", "args": {"duration": "nan"}}]', "{", "[", "()", "(wait)",
    "(WAIT V10)", "(navigate_to user coffee_table extra)", "[" * 5000 + "]" * 5000,
    '{"steps": ' * 3000 + "[]" + "}" * 3000,
])
def test_odd_plans(text):
    with scratch() as folder:
        validate(write(folder, "plan.json" if text[:1] in "{[" else "plan.txt", text))
