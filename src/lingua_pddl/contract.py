# SPDX-License-Identifier: MIT
"""The JSON contract of DESIGN.md for one instruction or goal.

What `--json`, the ROS planning node and other front ends print or send.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from lingua_pddl.facts import Literal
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
    return {
        "instruction": instruction,
        "status": outcome.status,
        "reason": reason,
        "goals": [[goal_text(outcome.task, lit) for lit in stage] for stage in stages],
        "bindings": dict(spec.bindings),
        "ambiguous": [a.to_json() for a in spec.ambiguous],
        "steps": [s.to_json() for s in plan.steps] if plan is not None else [],
        "cost": json_number(plan.cost) if plan is not None else 0,
        "planner": plan.planner if plan is not None else None,
        "backend": outcome.backend if instruction else None,
        "optimal": plan.optimal if plan is not None else False,
        "optimal_scope": plan.optimal_scope if plan is not None else None,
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
