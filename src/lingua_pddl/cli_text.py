# SPDX-License-Identifier: MIT
"""What the command line prints for people: plans, outcomes, readings, live progress.

The `*_text` functions return the text and `cli` prints it. The progress printer, the spinner
and the confirmation prompt write to the terminal themselves (stderr, and stdin's prompt) while
a run goes on: they are the command line's own, and no library module uses them.
"""

from __future__ import annotations

import contextlib
import itertools
import sys
import threading
import time
from collections.abc import Callable, Iterator, Sequence
from typing import TYPE_CHECKING

from lingua_pddl import contract

if TYPE_CHECKING:
    from lingua_pddl.executors import ExecutionEvent, ExecutionReport
    from lingua_pddl.lint import Finding
    from lingua_pddl.loading import DomainBundle
    from lingua_pddl.pipeline import InstructionResult, PlanResult
    from lingua_pddl.plan import Step
    from lingua_pddl.task import PlanningTask
    from lingua_pddl.validation import ValidationReport


def explanation_text(outcome: InstructionResult) -> str:
    """How each word of the instruction was read (`--explain`)."""
    lines = outcome.spec.explanation or ("(no interpretation: the goal was given as facts)",)
    return "\n".join(["reading:", *(f"  {line}" for line in lines)])


def outcome_text(outcome: InstructionResult) -> str:
    """The bindings and the plan of an instruction, or why there is no plan."""
    if outcome.plan is None:
        return f"{outcome.spec.status.value}: {outcome.spec.reason}"
    assert outcome.task is not None  # a plan is always made for a task
    lines = []
    if outcome.spec.bindings:
        shown = ", ".join(f"{k} → {v}" for k, v in outcome.spec.bindings.items())
        lines.append(f"bindings: {shown}")
    lines.append(plan_text(outcome.task, outcome.plan))
    return "\n".join(lines)


def plan_text(task: PlanningTask, result: PlanResult) -> str:
    """The goal and the numbered steps of a plan (or its status and reason)."""
    from lingua_pddl.plan import format_step
    from lingua_pddl.planners.base import PlanStatus

    goals = " then ".join(", ".join(contract.goal_text(task, lit) for lit in stage)
                          for stage in task.stages)
    lines = [f"goal: {goals}"] if task.stages else []
    if task.constraints:
        lines.append(f"keeping to: {task.constraints.describe()}")
    if result.status is not PlanStatus.PLANNED:
        lines.append(f"{result.status.value}: {result.reason}")
    elif not result.steps and not task.stages:
        lines.append("nothing to do")
    elif not result.steps:
        lines.append("the goal already holds: nothing to do")
    else:
        n = len(result.steps)
        lines.append(f"plan: {n} step{'s' if n != 1 else ''}, cost "
                     f"{contract.json_number(result.cost)}, "
                     f"{result.planner}{' (optimal)' if result.optimal else ''}")
        lines.extend(f"  {i}. {format_step(s.capability, s.args, prerequisite=s.prerequisite)}"
                     for i, s in enumerate(result.steps, start=1))
    return "\n".join(lines)


def execution_text(report: ExecutionReport) -> str:
    """How a run ended: its status, why, and how often it replanned."""
    reason = f" ({report.reason})" if report.reason else ""
    return f"execution: {report.status.value}{reason}, {report.replans} replans"


def validation_text(report: ValidationReport, steps: int, cost: float) -> str:
    """A plan file's verdict (`validate`): valid with its size and cost, or why not."""
    return f"valid: {steps} steps, cost {cost}" if report.valid else f"invalid: {report.message}"


def findings_text(source: str, findings: Sequence[Finding]) -> str:
    """What `check` found in a domain, one line each (or that it found nothing)."""
    if not findings:
        return f"{source}: no findings"
    return "\n".join(f"{source}: {'warning: ' if f.severity == 'warning' else ''}{f.kind}: "
                     f"{f.message}" for f in findings)


def domain_text(name: str, bundle: DomainBundle) -> str:
    """One bundled domain in `domains`: its size, its world's and its description."""
    d = bundle.domain
    world = f", {len(bundle.world.objects)} objects" if bundle.world else ""
    return f"{name:12} {len(d.capabilities)} capabilities{world}  {d.description}"


def progress_printer() -> Callable[[ExecutionEvent], None]:
    """Live progress on stderr: the current step, elapsed time, retries and replans."""
    start = time.monotonic()
    counts = {"retries": 0, "replans": 0}

    def show(event: ExecutionEvent) -> None:
        kind = event.kind.value
        if kind == "retrying":
            counts["retries"] += 1
        if kind == "replanning":
            counts["replans"] += 1
        what = f"{kind.replace('_', ' ')}"
        if event.capability:
            what += f" {event.step_index or ''} {event.capability}"
        if event.error and kind != "step_progress":
            what += f": {event.error}"
        print(f"  [{time.monotonic() - start:6.2f} s | retries {counts['retries']} | replans "
              f"{counts['replans']}] {what}", file=sys.stderr, flush=True)

    return show


@contextlib.contextmanager
def spinner(show: bool) -> Iterator[None]:
    """A spinner on stderr while a model answers (only on a terminal)."""
    if not show or not sys.stderr.isatty():
        yield
        return
    done = threading.Event()

    def spin() -> None:
        for frame in itertools.cycle("|/-\\"):
            if done.wait(0.1):
                break
            sys.stderr.write(f"\r{frame} interpreting...")
            sys.stderr.flush()
        sys.stderr.write("\r" + " " * 20 + "\r")

    thread = threading.Thread(target=spin, daemon=True)
    thread.start()
    try:
        yield
    finally:
        done.set()
        thread.join()


def ask_confirmation(step: Step) -> bool:
    """A yes/no prompt on a terminal before a step that needs it; without one, the answer is no."""
    if not sys.stdin.isatty():
        print(f"{step} needs confirmation and there is no terminal to ask: not run",
              file=sys.stderr)
        return False
    answer = input(f"run {step}? [y/N] ").strip().lower()
    return answer in ("y", "yes")
