import warnings

import pytest

from lingua_pddl.compiler import to_up_problem
from lingua_pddl.task import encode_task

from .conftest import task_for


@pytest.mark.parametrize(("domain", "goals", "length"), [
    ("humanoid", ["item_at(cup,shelf)"], 5),
    ("household", ["robot_at(kitchen)", "spoken(hi)"], 2 + 1),  # + the stage checkpoint
    ("warehouse", ["tote_at(tote_1,station_1)"], 4),
])
def test_up_problem_is_solved_by_a_up_engine_with_the_same_optimum(domain, goals, length):
    from unified_planning.engines import PlanGenerationResultStatus
    from unified_planning.shortcuts import OneshotPlanner

    problem = to_up_problem(encode_task(task_for(domain, *goals)))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        with OneshotPlanner(name="fast-downward-opt") as planner:
            result = planner.solve(problem)
    # UP reports SOLVED_OPTIMALLY only with a quality metric; fast-downward-opt is optimal anyway.
    assert result.status in (PlanGenerationResultStatus.SOLVED_OPTIMALLY,
                             PlanGenerationResultStatus.SOLVED_SATISFICING)
    assert len(result.plan.actions) == length


def test_up_problem_has_the_declared_structure():
    encoded = encode_task(task_for("warehouse", "tote_at(tote_1,station_1)"))
    problem = to_up_problem(encoded)
    assert {a.name for a in problem.actions} == {"drive_to", "pick_tote", "drop_tote", "charge"}
    assert problem.quality_metrics  # action costs
    drive = problem.action("drive_to")
    assert [p.name for p in drive.parameters] == ["destination", "from", "level", "lower"]
    assert problem.user_type("shelf").father.name == "location"
