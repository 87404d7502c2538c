# SPDX-License-Identifier: MIT
"""Domain lint for `lingua-plan check`.

It finds predicates nothing produces, capabilities that can never apply in the world, and
unused types.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

from lingua_pddl.domain import VALUE_TYPES, Domain
from lingua_pddl.grounding import ground_task
from lingua_pddl.task import encode_task, make_task
from lingua_pddl.world import World

# Stands for "some value" of each value type, so that capabilities taking a message or a
# duration are judged on their other preconditions.
_ANY_VALUE = "lint-any-value"


@dataclass(frozen=True, slots=True)
class Finding:
    """One lint finding: its kind, the item it is about, and what to do."""

    kind: str  # "unproduced-predicate", "never-applies", "unused-type"
    item: str
    message: str

    def to_json(self) -> dict[str, str]:
        """The finding as a JSON object."""
        return {"kind": self.kind, "item": self.item, "message": self.message}


def lint_domain(domain: Domain, world: World | None = None) -> list[Finding]:
    """Return the lint findings for a domain (and its world, when given).

    Raises:
        CapabilityError: when the world does not fit the domain.
    """
    findings: list[Finding] = []
    produced = {a.predicate for c in domain.capabilities for a in c.add_effects}
    in_world = {a.predicate for a in world.facts} if world else set()
    for cap in domain.capabilities:
        for atom in cap.preconditions:
            if atom.predicate not in produced and atom.predicate not in in_world:
                where = "the world never has it" if world else "no world is given"
                findings.append(Finding(
                    "unproduced-predicate", atom.predicate,
                    f"{cap.name} needs {atom}, but no capability makes {atom.predicate} true "
                    f"and {where}"))
    used: set[str] = set()
    for p in domain.predicates:
        used.update(p.args)
    for cap in domain.capabilities:
        used.update(p.type for p in cap.parameters)
    used.update(c.type for c in domain.constants)
    if world:
        used.update(o.type for o in world.objects)
    used_with_ancestors = {a for t in used for a in domain.ancestors(t)}
    for t in domain.types:
        if t.name not in used_with_ancestors:
            findings.append(Finding("unused-type", t.name,
                                    f"type {t.name} is declared but nothing uses it"))
    if world is not None:
        findings += _never_applies(domain, world)
    return list(dict.fromkeys(findings))


def _never_applies(domain: Domain, world: World) -> list[Finding]:
    encoded = encode_task(make_task(domain, world, ()))
    value_types = sorted({p.type for c in domain.capabilities for p in c.pddl_parameters()
                          if p.type in VALUE_TYPES})
    encoded = dataclasses.replace(encoded, objects=(
        *encoded.objects, *((f"{_ANY_VALUE}-{t}", t) for t in value_types)))
    ground = ground_task(encoded, prune=False)
    applies = {a.capability for a in ground.actions}
    out = []
    for cap in domain.capabilities:
        if cap.name not in applies:
            out.append(Finding("never-applies", cap.name,
                               f"{cap.name} can never apply in this world, even ignoring what "
                               "steps undo: check its preconditions and parameter types"))
    return out
