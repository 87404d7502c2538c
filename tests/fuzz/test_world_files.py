"""World files (`--problem` YAML/JSON) against a bundled domain: a task, or a one-line error.

The CLI reads `--problem` with load_world, then builds the task with make_task; both are here.
"""

from __future__ import annotations

import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

from lingua_pddl.errors import CapabilityError
from lingua_pddl.loading import load_domain, load_world
from lingua_pddl.task import PlanningTask, make_task
from lingua_pddl.world import World

from .contract import FUZZ, answer, scratch, write
from .strategies import (
    dump_json,
    dump_yaml,
    fact_texts,
    file_bytes,
    mutated,
    plausible_worlds,
    values,
    world_files,
)

WORLDS = [(load_domain(name).domain, yaml.safe_load(path.read_text(encoding="utf-8")))
          for name, path in world_files()]
ORIGINALS = [path.read_bytes() for _, path in world_files()]
HOUSEHOLD = load_domain("household").domain
HOUSEHOLD_OBJECTS = [o.name for o in load_domain("household").world.objects]
household_worlds = plausible_worlds(
    HOUSEHOLD_OBJECTS, st.sampled_from(["place", "item", "object", "text", "nosuch"]),
    fact_texts([p.name for p in HOUSEHOLD.predicates], HOUSEHOLD_OBJECTS))


def load(domain, path):
    world = answer(lambda: load_world(path, domain))
    if isinstance(world, World):
        task = answer(lambda: make_task(domain, world, world.goals))
        assert isinstance(task, (PlanningTask, CapabilityError))
    else:
        assert isinstance(world, CapabilityError)


@st.composite
def mutated_worlds(draw):
    domain, data = draw(st.sampled_from(WORLDS))
    return domain, draw(mutated(data))


@settings(FUZZ, max_examples=200)
@given(mutated_worlds())
def test_mutated_yaml_world(case):
    domain, data = case
    with scratch() as folder:
        load(domain, write(folder, "world.yaml", dump_yaml(data)))


@settings(FUZZ, max_examples=100)
@given(mutated_worlds())
def test_mutated_json_world(case):
    domain, data = case
    with scratch() as folder:
        load(domain, write(folder, "world.json", dump_json(data)))


@settings(FUZZ, max_examples=250)
@given(household_worlds, st.sampled_from(["world.yaml", "world.json"]))
def test_plausible_world(data, name):
    """Shaped like a real world file, with wrong-typed values anywhere."""
    with scratch() as folder:
        text = dump_json(data) if name.endswith("json") else dump_yaml(data)
        load(HOUSEHOLD, write(folder, name, text))


@settings(FUZZ, max_examples=80)
@given(st.fixed_dictionaries({}, optional={"objects": values, "facts": values, "goal": values,
                                           "world": values}))
def test_wrong_typed_world_fields(data):
    with scratch() as folder:
        load(HOUSEHOLD, write(folder, "world.yaml", dump_yaml(data)))


@settings(FUZZ, max_examples=60)
@given(file_bytes(ORIGINALS), st.sampled_from(["w.yaml", "w.json", "w.yml", "w"]))
def test_bytes_as_world(data, name):
    with scratch() as folder:
        load(HOUSEHOLD, write(folder, name, data))
