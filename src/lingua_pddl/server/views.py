# SPDX-License-Identifier: MIT
"""The JSON views of the API: the domain, the world, and why each step of a plan is there."""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

from lingua_pddl import contract
from lingua_pddl.errors import CapabilityError

if TYPE_CHECKING:
    from lingua_pddl.domain import Capability, Domain, Param
    from lingua_pddl.facts import Literal
    from lingua_pddl.world import World


def domain_json(domain: Domain) -> dict[str, Any]:
    """`GET /api/domain`: types, predicates and every capability with its conditions."""
    return {
        "name": domain.name,
        "description": domain.description,
        "types": [{"name": t.name, "parent": t.parent} for t in domain.types],
        "predicates": [{"name": p.name, "args": list(p.args), "description": p.description}
                       for p in domain.predicates],
        "capabilities": [capability_json(c) for c in domain.capabilities],
    }


def capability_json(cap: Capability) -> dict[str, Any]:
    """One capability: parameters, preconditions and effects as fact text, tags and cost."""
    preconditions = [str(a) for a in cap.preconditions]
    preconditions += [f"not {a}" for a in cap.negative_preconditions]
    if cap.condition is not None:
        from lingua_pddl.formulas import formula_text

        preconditions.append(formula_text(cap.condition))
    effects = [str(a) for a in cap.add_effects] + [f"not {a}" for a in cap.delete_effects]
    return {
        "name": cap.name,
        "description": cap.description,
        "parameters": [_param_json(p) for p in cap.parameters],
        "preconditions": preconditions,
        "effects": effects,
        "tags": list(cap.tags),
        "cost": contract.json_number(cap.cost),
        "requires_confirmation": cap.requires_confirmation,
    }


def _param_json(param: Param) -> dict[str, Any]:
    return {"name": param.name, "type": param.type, "default": param.default,
            "choices": list(param.choices) if param.choices is not None else None,
            "planning_only": param.planning_only, "description": param.description}


def world_json(observed: World, planned: World, version: int) -> dict[str, Any]:
    """`GET /api/world`: the objects with their types and the facts observed true now.

    `planned_facts` are those the next instruction is planned on: in a dialogue, the world the
    last plan predicted (not yet run), else the observed facts again.
    """
    return {"objects": {o.name: o.type for o in observed.objects},
            "facts": sorted(str(a) for a in observed.facts),
            "planned_facts": sorted(str(a) for a in planned.facts), "version": version}


def observed_literals(facts: Sequence[str]) -> list[Literal]:
    """Observed facts as text, read: the facts true now (a negated one is refused).

    Raises:
        CapabilityError: for text that is not a fact, or a negated fact.
    """
    from lingua_pddl.facts import parse_literal

    out = []
    for text in facts:
        lit = parse_literal(text)
        if not lit.positive:
            raise CapabilityError(f"observed fact {text!r} is negated",
                                  fix="list the facts that are true; the rest are false")
        out.append(lit)
    return out
