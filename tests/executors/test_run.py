"""Execution: one test per event and policy branch, plus property tests with random failures."""

import threading
import time

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from lingua_pddl.executors import (
    CallbackExecutor,
    EventKind,
    ExecutionStatus,
    RecoveryPolicy,
    SimulatedExecutor,
    StepPolicy,
    dry_run,
    execute_plan,
)
from lingua_pddl.facts import parse_literal
from lingua_pddl.pipeline import find_plan
from lingua_pddl.validation import apply_step, bind_step

from ..conftest import task_for


def planned(domain, *goals):
    task = task_for(domain, *goals)
    result = find_plan(task, optimal=True)
    assert result.planned
    return task, result.steps


def kinds(report):
    return [e.kind for e in report.events]


def test_a_plain_run_completes_with_every_event():
    task, steps = planned("humanoid", "item_at(cup,shelf)")
    seen = []
    report = execute_plan(task, steps, SimulatedExecutor(), subscribers=[seen.append])
    assert report.status is ExecutionStatus.COMPLETED and report.replans == 0
    assert kinds(report)[0] is EventKind.PLAN_STARTED and kinds(report)[-1] is EventKind.COMPLETED
    assert kinds(report).count(EventKind.STEP_SUCCEEDED) == 5
    assert seen == list(report.events)  # subscribers get every event as it happens
    assert "item_at(cup,shelf)" in report.final_state
    started = [e for e in report.events if e.kind is EventKind.STEP_STARTED]
    assert [e.step_index for e in started] == [1, 2, 3, 4, 5]
    assert all(e.plan_id == "p1" for e in report.events)


def test_a_failed_step_is_retried():
    task, steps = planned("humanoid", "item_at(cup,shelf)")
    report = execute_plan(task, steps, SimulatedExecutor(fail_first={"pick_up_object": 1}))
    assert report.status is ExecutionStatus.COMPLETED
    assert EventKind.STEP_FAILED in kinds(report) and EventKind.RETRYING in kinds(report)
    assert report.replans == 0


def test_after_the_retries_the_planner_replans_from_the_observed_state():
    task, steps = planned("humanoid", "item_at(cup,shelf)")
    report = execute_plan(task, steps, SimulatedExecutor(fail_first={"pick_up_object": 2}))
    assert report.status is ExecutionStatus.COMPLETED and report.replans == 1
    replan = next(e for e in report.events if e.kind is EventKind.REPLANNING)
    # The robot is already balanced and at the table: the new plan starts with the pick.
    assert replan.plan[0].capability == "pick_up_object"
    assert replan.plan_id == "p2"


def test_backoff_waits_between_retries():
    task, steps = planned("humanoid", "robot_is_balanced")
    policy = RecoveryPolicy(default=StepPolicy(retries=2, backoff=0.05))
    start = time.monotonic()
    report = execute_plan(task, steps, SimulatedExecutor(fail_first={"stabilize_robot": 2}),
                          policy=policy)
    assert report.status is ExecutionStatus.COMPLETED
    assert time.monotonic() - start >= 0.05 + 0.1
    assert [e.error for e in report.events if e.kind is EventKind.RETRYING] == [
        "retry 1 of 2 in 0.05 s", "retry 2 of 2 in 0.1 s"]


def test_an_unrecoverable_failure_ends_failed_with_what_was_tried():
    task, steps = planned("humanoid", "item_at(cup,shelf)")
    report = execute_plan(task, steps, SimulatedExecutor(fail_first={"place_object": 999}),
                          policy=RecoveryPolicy(replan_budget=2))
    assert report.status is ExecutionStatus.FAILED and report.replans == 2
    assert "place_object failed" in report.reason and "replan budget 2" in report.reason
    assert kinds(report).count(EventKind.REPLANNING) == 2


def test_the_fallback_runs_when_replanning_cannot_help():
    task, steps = planned("humanoid", "item_at(cup,shelf)")
    report = execute_plan(task, steps, SimulatedExecutor(fail_first={"place_object": 999}),
                          policy=RecoveryPolicy(replan_budget=0, fallback="return_to_home"))
    assert report.status is ExecutionStatus.FAILED
    assert EventKind.FALLBACK in kinds(report)
    assert "robot_at(home)" in report.final_state
    assert "fallback return_to_home ran" in report.reason


def test_per_capability_policy_and_step_timeout():
    task, steps = planned("humanoid", "robot_at(table)")
    policy = RecoveryPolicy(capabilities={"navigate_to_location": StepPolicy(timeout=0.05,
                                                                             retries=0)},
                            replan_budget=0)
    report = execute_plan(task, steps, SimulatedExecutor(durations={"navigate_to_location": 5}),
                          policy=policy)
    assert report.status is ExecutionStatus.FAILED
    assert EventKind.STEP_TIMED_OUT in kinds(report)
    assert EventKind.RETRYING not in kinds(report)


def test_a_step_whose_preconditions_no_longer_hold_is_never_started():
    task, steps = planned("humanoid", "item_at(cup,shelf)")
    # The cup slips out of the hand while walking: the robot reports it.
    executor = SimulatedExecutor(observe={"navigate_to_location": (
        parse_literal("not holding(cup)"), parse_literal("item_at(cup,kitchen)"),
        parse_literal("arm_is_free"))})
    report = execute_plan(task, steps, executor, policy=RecoveryPolicy(replan_budget=0))
    place_started = [e for e in report.events if e.kind is EventKind.STEP_STARTED
                     and e.capability == "place_object"]
    assert not place_started
    failed = next(e for e in report.events if e.kind is EventKind.STEP_FAILED)
    assert "does not hold in the observed state" in failed.error
    assert "item_at(cup,kitchen)" in report.final_state  # observed facts override


def test_observed_facts_let_the_replanner_recover():
    task, steps = planned("humanoid", "item_at(cup,shelf)")
    slips = {"count": 0}

    class Slippy(SimulatedExecutor):
        def run_step(self, step, **kw):
            outcome = super().run_step(step, **kw)
            if step.capability == "navigate_to_location" and slips["count"] == 1:
                slips["count"] += 1
                from lingua_pddl.executors import StepOutcome

                return StepOutcome(success=True, observed=(
                    parse_literal("not holding(cup)"), parse_literal("item_at(cup,kitchen)"),
                    parse_literal("arm_is_free")))
            if step.capability == "navigate_to_location":
                slips["count"] += 1
            return outcome

    report = execute_plan(task, steps, Slippy())
    assert report.status is ExecutionStatus.COMPLETED and report.replans == 1
    assert "item_at(cup,shelf)" in report.final_state


def test_cancel_in_the_middle_of_a_step():
    task, steps = planned("humanoid", "robot_at(table)")
    cancel = threading.Event()
    timer = threading.Timer(0.1, cancel.set)
    timer.start()
    start = time.monotonic()
    report = execute_plan(task, steps, SimulatedExecutor(hang=frozenset({"stabilize_robot"})),
                          cancel=cancel)
    assert time.monotonic() - start < 10  # the step hangs for ever: cancel stops it
    assert report.status is ExecutionStatus.CANCELLED and report.stopped_at == 1
    assert kinds(report)[-1] is EventKind.CANCELLED
    assert "robot_is_balanced" not in report.final_state


def test_confirmation_before_tagged_capabilities(humanoid):
    task, steps = planned("humanoid", "waved")
    domain = task.domain.with_capabilities(
        c.model_copy(update={"requires_confirmation": c.name == "wave_hand"})
        for c in task.domain.capabilities)
    from dataclasses import replace

    task = replace(task, domain=domain)
    asked = []
    report = execute_plan(task, steps, SimulatedExecutor(),
                          confirm=lambda step: asked.append(step.capability) or False)
    assert asked == ["wave_hand"] and report.status is ExecutionStatus.CANCELLED
    assert "not confirmed" in report.reason
    report = execute_plan(task, steps, SimulatedExecutor(), confirm=lambda step: True)
    assert report.status is ExecutionStatus.COMPLETED


def test_callbacks_executor():
    task, steps = planned("humanoid", "robot_at(table)")
    calls = []
    executor = CallbackExecutor(callbacks={
        "stabilize_robot": lambda: calls.append("stabilize") or True,
        "navigate_to_location": lambda location_name, speed: (
            calls.append(("navigate", location_name, speed)) or (True, ["robot_at(table)"]))})
    report = execute_plan(task, steps, executor)
    assert report.status is ExecutionStatus.COMPLETED
    assert calls == ["stabilize", ("navigate", "table", 0.5)]


def test_an_unreachable_robot_never_counts_as_success():
    task, steps = planned("humanoid", "robot_at(table)")
    report = execute_plan(task, steps, CallbackExecutor(callbacks={}),
                          policy=RecoveryPolicy(replan_budget=1))
    assert report.status is ExecutionStatus.FAILED
    assert "no callable for stabilize_robot" in report.reason
    assert "robot_is_balanced" not in report.final_state


def test_a_raising_callback_is_a_failed_step():
    task, steps = planned("humanoid", "robot_is_balanced")

    def broken():
        raise RuntimeError("motor fault")

    report = execute_plan(task, steps, CallbackExecutor(callbacks={"stabilize_robot": broken}),
                          policy=RecoveryPolicy(replan_budget=0))
    assert "RuntimeError: motor fault" in report.reason


def test_dry_run_simulates_without_a_robot():
    task, steps = planned("household", "item_at(red_cup,user)")
    assert dry_run(task, steps).status is ExecutionStatus.COMPLETED
    assert dry_run(task, steps[1:]).status is ExecutionStatus.FAILED


def test_report_json_has_the_contract_fields():
    task, steps = planned("humanoid", "robot_at(table)")
    obj = execute_plan(task, steps, SimulatedExecutor()).to_json()
    assert set(obj) >= {"status", "events", "replans", "final_state"}
    assert obj["events"][0]["event"] == "plan_started"


CASES = [("humanoid", ["item_at(cup,shelf)"]), ("humanoid", ["robot_at(door)", "said(hi)"]),
         ("household", ["item_at(red_cup,user)"]), ("warehouse", ["tote_at(tote_1,station_1)"]),
         ("drone", ["inspected(tower), landed"])]


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.sampled_from(CASES), st.floats(0, 0.6), st.integers(0, 1000), st.integers(0, 3))
def test_random_failures_end_reached_or_with_a_reason(case, p, seed, budget):
    domain, goals = case
    task, steps = planned(domain, *goals)
    executor = SimulatedExecutor(fail_probability=p, seed=seed)
    starts = []

    def check(event):
        if event.kind is EventKind.STEP_STARTED:
            starts.append(event)

    report = execute_plan(task, steps, executor, subscribers=[check],
                          policy=RecoveryPolicy(replan_budget=budget))
    assert report.replans <= budget
    if report.status is ExecutionStatus.COMPLETED:
        for stage in task.stages:
            for lit in stage:
                assert (str(lit.atom) in report.final_state) == lit.positive
    else:
        assert report.status is ExecutionStatus.FAILED and report.reason
    # The observed state is what the simulation implies: replay the succeeded steps.
    state = frozenset(task.world.facts)
    objects = {c.name: c.type for c in task.domain.constants}
    objects.update({o.name: o.type for o in task.world.objects})
    succeeded = [e for e in report.events if e.kind is EventKind.STEP_SUCCEEDED]
    plans = {e.plan_id: e.plan for e in report.events if e.plan}
    for event in succeeded:
        step = plans[event.plan_id][event.step_index - 1]
        cap = task.domain.capability(step.capability)
        binding = bind_step(task.domain, objects, state, step)
        state = apply_step(cap, binding, state)
    assert frozenset(str(a) for a in state) == report.final_state


def test_no_step_starts_with_a_false_precondition():
    task, steps = planned("humanoid", "item_at(cup,shelf)")
    # Even with the world changing under it (observed slips), the runner checks first.
    executor = SimulatedExecutor(observe={"stabilize_robot": (
        parse_literal("not robot_is_balanced"),)})
    report = execute_plan(task, steps, executor, policy=RecoveryPolicy(replan_budget=2))
    started = [e.capability for e in report.events if e.kind is EventKind.STEP_STARTED]
    assert "navigate_to_location" not in started
    assert report.status is ExecutionStatus.FAILED
