import pytest

from lingua_pddl.errors import CapabilityError
from lingua_pddl.pddl_text import load_pddl_domain
from lingua_pddl.plan_files import read_ipc_plan, write_ipc_plan
from lingua_pddl.planners.base import PlanStatus
from lingua_pddl.solving import solve_files

from .conftest import ROOT

SUITE = ROOT / "benchmarks" / "data" / "ipc_suite"
PLANNER_OUTPUT = ("(MOVE rooma roomb)\n; cost = 1 (unit cost)\nFound plan:\n\n()\n"
                  "(pick ball1 rooma left)\n")


def test_one_reader_for_planner_output_and_user_files():
    assert read_ipc_plan(PLANNER_OUTPUT) == [("move", ("rooma", "roomb")),
                                             ("pick", ("ball1", "rooma", "left"))]
    with pytest.raises(CapabilityError, match="line 3: expected"):
        read_ipc_plan(PLANNER_OUTPUT, source="plan.txt")
    with pytest.raises(CapabilityError, match="line 1: empty step"):
        read_ipc_plan("()\n", source="plan.txt")


def test_solve_files_writes_what_it_reads_back():
    domain_file, problem = SUITE / "gripper" / "domain.pddl", SUITE / "gripper" / "prob01.pddl"
    solved = solve_files(domain_file, problem, planner="pyperplan", timeout=30)
    assert solved.result.status is PlanStatus.PLANNED and solved.auto_reason is None
    text = write_ipc_plan(solved.domain, solved.result.steps, solved.result.cost)
    assert text.endswith(f"; cost = {len(solved.result.steps)} (unit cost)\n")
    assert len(read_ipc_plan(text)) == len(solved.result.steps)
    assert load_pddl_domain(domain_file).name == solved.domain.name


def test_auto_says_why_it_chose(tmp_path):
    solved = solve_files(SUITE / "blocks" / "domain.pddl",
                         SUITE / "blocks" / "probBLOCKS-4-1.pddl", timeout=30)
    assert solved.result.planned and solved.auto_reason


def test_a_problem_without_a_goal_is_a_one_line_error(tmp_path):
    problem = tmp_path / "p.pddl"
    problem.write_text("(define (problem p) (:domain gripper-strips) (:objects rooma)"
                       " (:init (room rooma) (at-robby rooma)))")
    with pytest.raises(CapabilityError, match="no goal"):
        solve_files(SUITE / "gripper" / "domain.pddl", problem, timeout=30)
