"""Fast Downward as lingua-plan runs it: a forked child that translates in-process, then becomes
the search binary; the driver where there is no fork."""

import os
import subprocess
import time

import pytest

from lingua_pddl.plan_files import read_ipc_plan
from lingua_pddl.planners import fast_downward as fd
from lingua_pddl.planners.base import PlanStatus

from .conftest import ROOT

pytestmark = pytest.mark.planner("fast-downward")

SUITE = ROOT / "benchmarks" / "data" / "ipc_suite"


def run(tmp_path, folder, problem, *, optimal=False, timeout=30.0):
    start = time.monotonic()
    proc = fd.start_driver(tmp_path, optimal, str(SUITE / folder / "domain.pddl"),
                           str(SUITE / folder / problem), timeout=timeout)
    return proc, fd.finish_driver(proc, tmp_path, timeout, optimal, start)


def test_the_forked_planner_translates_in_process_and_searches(tmp_path):
    proc, result = run(tmp_path, "gripper", "prob01.pddl")
    assert isinstance(proc, fd.ForkedPlanner)
    assert result.status is PlanStatus.PLANNED and result.actions
    assert {name for name, _ in result.actions} <= {"move", "pick", "drop"}
    log = (tmp_path / "output.log").read_text()
    assert "Done!" in log and "Solution found" in log  # the translator's, then the search's


def test_optimal_gives_the_same_length_as_the_driver(tmp_path):
    ours, theirs = tmp_path / "ours", tmp_path / "driver"
    ours.mkdir()
    theirs.mkdir()
    _, forked = run(ours, "blocks", "probBLOCKS-4-1.pddl", optimal=True)
    cmd = fd.driver_command(fd.driver_path(), True, str(SUITE / "blocks" / "domain.pddl"),
                            str(SUITE / "blocks" / "probBLOCKS-4-1.pddl"))
    subprocess.run(cmd, cwd=theirs, capture_output=True, check=True, timeout=60)
    driver_plan = read_ipc_plan((theirs / "plan.txt").read_text())
    assert forked.status is PlanStatus.PLANNED
    assert len(forked.actions) == len(driver_plan)


def test_a_bad_problem_is_the_translators_input_error_not_a_traceback(tmp_path, capfd):
    problem = tmp_path / "bad.pddl"
    problem.write_text("(define (problem p) (:domain gripper) (:objects a) (:init (at-robby))")
    start = time.monotonic()
    proc = fd.start_driver(tmp_path, False, str(SUITE / "gripper" / "domain.pddl"),
                           str(problem), timeout=30)
    result = fd.finish_driver(proc, tmp_path, 30, False, start)
    assert result.status is PlanStatus.ERROR
    assert proc.returncode != 0 and "exit code" in result.reason
    assert "Traceback" not in capfd.readouterr().err  # the child's output went to its log


def test_a_timeout_stops_the_whole_child(tmp_path):
    proc, result = run(tmp_path, "floortile-opt14-strips", "p01-4-3-2.pddl", optimal=True,
                       timeout=0.5)
    assert result.status is PlanStatus.TIMEOUT
    with pytest.raises(ProcessLookupError):
        os.killpg(proc.pid, 0)  # no process of its group is left


def test_without_fork_the_driver_runs(tmp_path, monkeypatch):
    monkeypatch.delattr(os, "fork")
    proc, result = run(tmp_path, "gripper", "prob01.pddl")
    assert not isinstance(proc, fd.ForkedPlanner)
    assert result.status is PlanStatus.PLANNED and result.actions


def test_killed_at_once_the_child_dies_before_it_made_its_group(tmp_path):
    from lingua_pddl.planners.base import kill_process_group

    for _ in range(5):  # right after the fork: mostly before the child's setsid
        proc = fd.start_driver(tmp_path, False, str(SUITE / "gripper" / "domain.pddl"),
                               str(SUITE / "gripper" / "prob01.pddl"), timeout=30)
        kill_process_group(proc.pid)
        proc.communicate()
        assert proc.returncode is not None and proc.returncode != 0
