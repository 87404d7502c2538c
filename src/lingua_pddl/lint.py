# SPDX-License-Identifier: MIT
"""Domain lint for `lingua-plan check`.

It finds predicates nothing produces, capabilities that can never apply in the world, and
unused types (errors); and vocabulary problems the rules interpreter would meet (warnings): a
capability no phrase, name or lexicon verb can reach, a phrase another capability's reading
shadows, two capabilities with the same trigger, objects that share an alias and nothing else.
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
    """One lint finding: its kind, the item it is about, and what to do.

    Errors ("unproduced-predicate", "never-applies", "unused-type") make `check` exit 10;
    warnings about the vocabulary ("unreachable-capability", "shadowed-phrase",
    "same-trigger", "indistinct-objects") do not.
    """

    kind: str
    item: str
    message: str
    severity: str = "error"  # error | warning

    def to_json(self) -> dict[str, str]:
        """The finding as a JSON object."""
        return {"kind": self.kind, "item": self.item, "message": self.message,
                "severity": self.severity}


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
        if not domain.from_pddl:
            findings += vocabulary_findings(domain, world)
    return list(dict.fromkeys(findings))


def vocabulary_findings(domain: Domain, world: World) -> list[Finding]:
    """Warnings about the words of a domain, found by reading its own phrases back."""
    from lingua_pddl.goals.context import DialogueContext
    from lingua_pddl.goals.lexicon import SYNSETS
    from lingua_pddl.goals.rules import RulesInterpreter
    from lingua_pddl.goals.samples import phrase_samples
    from lingua_pddl.goals.words import base_forms

    out: list[Finding] = []
    reader = RulesInterpreter(domain, world)
    reached: set[str] = set()
    for sample in phrase_samples(domain, world):
        context = DialogueContext(world=world)
        if sample.referent:
            context.mention(sample.referent)
        read = reader.capability_for(sample.text, context)
        if read == sample.capability:
            reached.add(sample.capability)
        elif read is not None:
            out.append(Finding(
                "shadowed-phrase", sample.capability,
                f"{sample.capability}'s phrase {sample.phrase!r} ({sample.text!r}) reads as "
                f"{read}: reword it, or make {read}'s phrases more specific", "warning"))
    verbs = {m.split()[0] for members in SYNSETS.values() for m in members}
    for cap in domain.capabilities:
        if cap.name in reached or cap.phrases:
            continue
        said = [t.verb[0] for t in reader.vocab.templates if t.capability == cap.name
                and t.source in ("name", "description")]
        roles = reader.vocab.roles.get(cap.name)
        known = any(base_forms(w) & verbs for w in said) or (
            roles is not None and bool(roles.move or roles.take or roles.put))
        if not known:
            out.append(Finding(
                "unreachable-capability", cap.name,
                f"nothing in {cap.name}'s name or description is a verb users say, and it "
                "has no phrases: add phrases such as \"verb the {param}\"", "warning"))
    out += _same_triggers(domain, reader)
    out += _indistinct_objects(world)
    return out


def _same_triggers(domain: Domain, reader: object) -> list[Finding]:
    from lingua_pddl.goals.rules import RulesInterpreter

    assert isinstance(reader, RulesInterpreter)
    seen: dict[tuple[tuple[str, ...], tuple[str, ...]], list[tuple[str, tuple[str, ...]]]] = {}
    for template in reader.vocab.templates:
        if template.source != "phrase":
            continue
        cap = domain.capability(template.capability)
        assert cap is not None
        types = tuple(p.type for name, _ in template.slots for p in cap.parameters
                      if p.name == name and not p.is_value)
        seen.setdefault((template.verb, template.literals), []).append((cap.name, types))
    out = []
    for (verb, literals), users in seen.items():
        names = sorted({name for name, _ in users})
        if len(names) < 2:
            continue
        first, second = (next(t for n, t in users if n == name) for name in names[:2])
        overlap = len(first) == len(second) and all(
            domain.is_subtype(a, b) or domain.is_subtype(b, a) for a, b in zip(first, second))
        if overlap:
            words = " ".join((*verb, *literals))
            out.append(Finding(
                "same-trigger", names[0],
                f"{' and '.join(names)} have the same phrase words ({words!r}) for objects of "
                "the same types: only the words around them can tell them apart", "warning"))
    return out


def _indistinct_objects(world: World) -> list[Finding]:
    by_alias: dict[str, list[str]] = {}
    objects = {o.name: o for o in world.objects}
    # What the facts say about each object, with the object itself left out: "the door of
    # room 12" tells door_12 from door_14.
    said: dict[str, set[tuple[str, tuple[str, ...]]]] = {}
    for fact in world.facts:
        for arg in fact.args:
            if arg in objects:
                said.setdefault(arg, set()).add(
                    (fact.predicate, tuple("_" if a == arg else a for a in fact.args)))
    for obj in world.objects:
        for alias in obj.aliases:
            by_alias.setdefault(alias.lower(), []).append(obj.name)
    out = []
    for alias, names in sorted(by_alias.items()):
        if len(names) < 2:
            continue
        groups: dict[tuple[object, ...], list[str]] = {}
        for name in names:
            obj = objects[name]
            groups.setdefault((obj.type, tuple(sorted(obj.attributes.items())),
                               tuple(sorted(said.get(name, set())))), []).append(name)
        for same in groups.values():
            if len(same) > 1:
                out.append(Finding(
                    "indistinct-objects", same[0],
                    f"{', '.join(same)} share the alias {alias!r} and no attribute or fact "
                    "tells them apart: users can only name them by name (add attributes such "
                    "as colour or position)", "warning"))
    return out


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
