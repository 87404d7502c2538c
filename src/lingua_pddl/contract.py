# SPDX-License-Identifier: MIT
"""The JSON contract of DESIGN.md for one instruction or goal.

What `--json`, the ROS planning node and other front ends print or send.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from lingua_pddl.facts import Atom, Literal
    from lingua_pddl.pipeline import InstructionResult
    from lingua_pddl.task import EncodedTask, PlanningTask


def json_number(x: float) -> int | float:
    """A number as JSON shows it: 3 rather than 3.0."""
    return int(x) if float(x).is_integer() else x


def goal_text(task: PlanningTask | None, lit: Literal) -> str:
    """A goal literal as text; a problem's goal formula is shown as the formula it stands for."""
    from lingua_pddl.task import GOAL_FACT

    formula = getattr(getattr(task, "world", None), "goal_formula", None)
    if formula is not None and lit.positive and lit.atom.predicate == GOAL_FACT:
        from lingua_pddl.formulas import formula_text

        return formula_text(formula)
    return str(lit)


def instruction_json(outcome: InstructionResult, instruction: str | None = None
                     ) -> dict[str, Any]:
    """The JSON object of the contract for one instruction (or, without one, a goal)."""
    spec, plan = outcome.spec, outcome.plan
    reason = plan.reason if plan is not None else spec.reason
    stages = outcome.task.stages if outcome.task is not None else spec.stages
    constraints = outcome.task.constraints if outcome.task is not None else spec.constraints
    return {
        "instruction": instruction,
        "status": outcome.status,
        "reason": reason,
        "goals": [[goal_text(outcome.task, lit) for lit in stage] for stage in stages],
        "bindings": dict(spec.bindings),
        "ambiguous": [a.to_json() for a in spec.ambiguous],
        "steps": [s.to_json() for s in plan.steps] if plan is not None else [],
        "cost": json_number(plan.cost) if plan is not None else 0,
        "planner": (plan.planner or None) if plan is not None else None,
        "backend": outcome.backend if instruction else None,
        "optimal": plan.optimal if plan is not None else False,
        "optimal_scope": plan.optimal_scope if plan is not None else None,
        "constraints": constraints.to_json(),
    }


def name_map_json(encoded: EncodedTask) -> dict[str, Any]:
    """What the symbols of an exported task stand for (`export`'s names.json)."""
    return {
        "values": {symbol: label for symbol, label in encoded.names.items()},
        "stage_actions": sorted(encoded.checkpoints),
        "fresh_actions": dict(sorted(encoded.variants.items())),
        "note": "stage actions mark ordered goal stages; fresh actions are copies of a "
                "capability that make a goal fact true after the previous stage",
    }


def plan_links(outcome: InstructionResult) -> list[dict[str, Any]]:
    """Why each step is there: which step's effect makes which precondition or goal fact true.

    `{"from": I, "to": J, "fact": f}`: step I (1-based; 0 = the start state) last made `f` true
    before step J needs it; `"to": "goal"` for a goal fact. A negative fact (`not f`) counts as
    made true by the step that deleted `f`. Conditions given as formulas are left out.
    """
    from lingua_pddl.validation import ground_atom

    plan, task = outcome.plan, outcome.task
    if plan is None or task is None or not plan.planned or plan.validation is None:
        return []
    states = plan.validation.states
    bindings = plan.validation.bindings
    if len(states) != len(plan.steps) + 1 or len(bindings) != len(plan.steps):
        return []

    def maker(atom: Atom, positive: bool, before: int) -> int:
        """The last step < `before` after which the literal holds and did not hold before."""
        for i in range(before - 1, 0, -1):
            now, then = atom in states[i], atom in states[i - 1]
            if (now and not then) if positive else (then and not now):
                return i
        return 0

    links: list[dict[str, Any]] = []
    for j, (step, binding) in enumerate(zip(plan.steps, bindings, strict=True), start=1):
        cap = task.domain.capability(step.capability)
        if cap is None:
            continue
        needs = [(a, True) for a in cap.preconditions]
        needs += [(a, False) for a in cap.negative_preconditions]
        for atom, positive in needs:
            ground = ground_atom(atom, binding)
            text = str(ground) if positive else f"not {ground}"
            links.append({"from": maker(ground, positive, j), "to": j, "fact": text})
    end = len(plan.steps) + 1
    for stage in task.stages:
        for lit in stage:
            links.append({"from": maker(lit.atom, lit.positive, end), "to": "goal",
                          "fact": goal_text(task, lit)})
    return links
