import dataclasses

import pytest

from lingua_pddl.grounding import ground_task
from lingua_pddl.pddl_text import write_domain_pddl
from lingua_pddl.planners.pyperplan import PyperplanPlanner
from lingua_pddl.strips import compile_to_strips
from lingua_pddl.task import encode_task

from .conftest import task_for


@pytest.mark.parametrize(("domain", "goals"), [
    ("warehouse", ["tote_at(tote_1,station_1)"]),
    ("humanoid", ["not item_at(cup,table)"]),
    ("humanoid", ["robot_at(door)", "said(hello)"]),
    ("drone", ["inspected(tower), landed"]),
])
def test_strips_compilation_keeps_the_optimal_length(domain, goals):
    encoded = encode_task(task_for(domain, *goals))
    plain = compile_to_strips(encoded)
    text = write_domain_pddl(plain)
    assert ":negative-preconditions" not in text and ":equality" not in text
    assert ":action-costs" not in text
    unit = dataclasses.replace(encoded, unit_cost=True)
    a = PyperplanPlanner().solve(unit, optimal=True)
    b = PyperplanPlanner().solve(plain, optimal=True)
    assert len(a.actions) == len(b.actions)
    assert not any(a.negative_preconditions for a in plain.domain.capabilities)
    assert ground_task(plain).actions
