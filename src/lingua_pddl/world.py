# SPDX-License-Identifier: MIT
"""The world: typed objects (with aliases and attributes) and the facts true now."""

from __future__ import annotations

import difflib
from collections.abc import Iterable, Mapping
from dataclasses import field
from typing import TYPE_CHECKING, Any

from lingua_pddl.domain import (
    VALUE_TYPES,
    ArgValue,
    Domain,
    named_entries,
    record,
    shape_checked,
    value_label,
)
from lingua_pddl.errors import CapabilityError
from lingua_pddl.facts import Atom, Literal, parse_atom, parse_literal
from lingua_pddl.names import check_name
from lingua_pddl.records import Record

if TYPE_CHECKING:  # imported where a world has a goal formula
    from lingua_pddl.formulas import Formula

# Bound when pydantic first reads the annotations (see records.py).
LAZY_ANNOTATIONS = {"Formula": "lingua_pddl.formulas"}


@record
class WorldObject(Record):
    """An object of a declared type; aliases and attributes ("colour": "red") help the words."""

    name: str
    type: str
    aliases: tuple[str, ...] = ()
    attributes: dict[str, str] = field(default_factory=dict)
    description: str = ""


@record
class World(Record):
    """Objects and the facts that are true now (everything else is false)."""

    objects: tuple[WorldObject, ...] = ()
    facts: tuple[Atom, ...] = ()
    goals: tuple[tuple[Literal, ...], ...] = ()  # an optional default goal, stage by stage
    # Read from PDDL: static numeric values `(= (road-length a b) 5)` as (function term, value),
    # and a goal that is not a conjunction of literals (checked as a formula, with `goals`).
    values: tuple[tuple[Atom, float], ...] = ()
    goal_formula: Formula | None = None

    @classmethod
    @shape_checked
    def _before(cls, data: Any) -> Any:
        if not isinstance(data, dict):
            return data
        data = dict(data)
        objects = data.get("objects")
        if isinstance(objects, Mapping):  # {table: location, red_cup: {type: item, ...}}
            data["objects"] = named_entries(objects, "type")
        facts = data.get("facts") or ()
        if not isinstance(facts, list | tuple):
            raise ValueError("facts must be a list of facts, e.g. [\"robot_at(door)\"]")
        data["facts"] = tuple(parse_atom(f) if isinstance(f, str) else f for f in facts)
        goal = data.pop("goal", None)
        if goal is not None:
            stages = goal if isinstance(goal, list) and goal and isinstance(goal[0], list) \
                else [goal]
            data["goals"] = tuple(
                tuple(parse_literal(f) if isinstance(f, str) else f
                      for f in ([stage] if isinstance(stage, str) else stage))
                for stage in stages)
        return data

    def object(self, name: str) -> WorldObject | None:
        """Return the object called `name`, or None."""
        return next((o for o in self.objects if o.name == name), None)

    def with_facts(self, facts: Iterable[Atom]) -> World:
        """Return this world with `facts` as the true facts."""
        return self.model_copy(update={"facts": tuple(sorted(set(facts)))})


def world_objects(domain: Domain, world: World) -> dict[str, str]:
    """Map every object name (world objects and domain constants) to its type."""
    types = {c.name: c.type for c in domain.constants}
    types.update({o.name: o.type for o in world.objects})
    return types


def check_world(domain: Domain, world: World) -> None:
    """Check a world against its domain: names, types, facts, constants.

    Raises:
        CapabilityError: naming the first bad object or fact and the fix.
    """
    declared = {t.name for t in domain.types} | {"object"}
    seen: dict[str, str] = {}
    for obj in world.objects:
        check_name(obj.name, "object")
        if obj.name in seen:
            raise CapabilityError(f"object {obj.name!r} is declared twice",
                                  fix="keep one declaration")
        if obj.type not in declared:
            close = difflib.get_close_matches(obj.type, sorted(declared), n=1)
            hint = f" (did you mean {close[0]!r}?)" if close else ""
            raise CapabilityError(f"object {obj.name!r} has unknown type {obj.type!r}{hint}",
                                  fix="use a type the domain declares")
        seen[obj.name] = obj.type
    for const in domain.constants:
        if const.name in seen and not domain.is_subtype(seen[const.name], const.type):
            raise CapabilityError(f"object {const.name!r} is a {seen[const.name]}, the domain "
                                  f"names it as a {const.type}", fix="use the domain's type")
    objects = world_objects(domain, world)
    for atom in world.facts:
        resolve_atom(domain, world, atom, where="world fact", objects=objects)
    for stage in world.goals:
        for lit in stage:
            resolve_atom(domain, world, lit.atom, where="goal", objects=objects)
    if world.values:
        functions = {f.name: f for f in domain.functions}
        for term, _ in world.values:
            function = functions.get(term.predicate)
            if function is None or len(function.args) != len(term.args):
                raise CapabilityError(f"value of {term}: not a declared function of "
                                      f"{len(term.args)} argument(s)",
                                      fix="declare it under :functions in the domain")
            for arg in term.args:
                if arg not in objects:
                    raise CapabilityError(f"value of {term}: unknown object {arg!r}",
                                          fix="declare it under :objects")
    if world.goal_formula is not None:
        from lingua_pddl.formulas import formula_atoms, free_names

        for name in sorted(free_names(world.goal_formula)):
            if name not in objects:
                raise CapabilityError(f"goal {world.goal_formula}: unknown object {name!r}",
                                      fix="declare it under :objects, or quantify it")
        for atom in formula_atoms(world.goal_formula):
            pred = domain.predicate(atom.predicate)
            if pred is None or len(pred.args) != len(atom.args):
                raise CapabilityError(f"goal {world.goal_formula}: {atom} is not a declared "
                                      "predicate with that many arguments",
                                      fix="use the domain's predicates")


def resolve_atom(domain: Domain, world: World, atom: Atom, where: str = "fact",
                 objects: Mapping[str, str] | None = None) -> Atom:
    """Return `atom` with object names checked and value arguments in canonical form.

    Args:
        domain: the domain declaring the predicate.
        world: the world whose objects the atom names.
        atom: the atom to check.
        where: what the atom is, for messages ("goal", "world fact").
        objects: `world_objects(domain, world)`, when the caller has it already.

    Raises:
        CapabilityError: for an unknown predicate or object, a wrong arity or a wrong type.
    """
    pred = domain.predicate(atom.predicate)
    if pred is None:
        names = [p.name for p in domain.predicates]
        close = difflib.get_close_matches(atom.predicate, names, n=1)
        hint = f" (did you mean {close[0]!r}?)" if close else ""
        raise CapabilityError(f"{where} {atom}: unknown predicate {atom.predicate!r}{hint}",
                              fix=f"use one of: {', '.join(names)}")
    if len(atom.args) != len(pred.args):
        raise CapabilityError(f"{where} {atom}: predicate {pred.name!r} takes "
                              f"{len(pred.args)} argument(s), got {len(atom.args)}",
                              fix=f"write {pred.name}({', '.join(pred.args)})")
    if objects is None:
        objects = world_objects(domain, world)
    args: list[str] = []
    for arg, want in zip(atom.args, pred.args):
        if want in VALUE_TYPES:
            args.append(value_label(_value(arg, want, atom, where), want))
            continue
        name = arg.lower()
        got = objects.get(name)
        if got is None:
            of_type = sorted(o for o, t in objects.items() if domain.is_subtype(t, want))
            close = difflib.get_close_matches(name, of_type, n=1)
            hint = f" (did you mean {close[0]!r}?)" if close else ""
            raise CapabilityError(f"{where} {atom}: unknown object {arg!r}{hint}",
                                  fix=f"objects of type {want}: {', '.join(of_type) or 'none'}")
        # In PDDL every type is an object, values too (our STRIPS export's `lingua-same`).
        if not domain.is_subtype(got, want) and not (domain.from_pddl and want == "object"):
            raise CapabilityError(f"{where} {atom}: {name!r} is a {got}, "
                                  f"{pred.name!r} wants a {want}", fix="use another object")
        args.append(name)
    return Atom(atom.predicate, tuple(args))


def _value(arg: str, value_type: str, atom: Atom, where: str) -> ArgValue:
    try:
        if value_type in ("int", "float"):
            return float(arg)
        if value_type == "bool":
            if arg.lower() not in ("true", "false"):
                raise ValueError(arg)
            return arg.lower() == "true"
    except ValueError:
        raise CapabilityError(f"{where} {atom}: {arg!r} is not a {value_type}",
                              fix=f"give a {value_type} value") from None
    return arg


def resolve_goals(domain: Domain, world: World,
                  stages: Iterable[Iterable[Literal]]) -> tuple[tuple[Literal, ...], ...]:
    """Check goal stages against the domain and world; return them in canonical form.

    Raises:
        CapabilityError: for the first bad literal, or an empty stage.
    """
    resolved = []
    objects = world_objects(domain, world)
    for stage in stages:
        lits = tuple(Literal(resolve_atom(domain, world, lit.atom, where="goal", objects=objects),
                             lit.positive) for lit in stage)
        if not lits:
            raise CapabilityError("a goal stage is empty", fix="give at least one fact")
        positive = {lit.atom for lit in lits if lit.positive}
        for lit in lits:
            if not lit.positive and lit.atom in positive:
                raise CapabilityError(f"goal asks for {lit.atom} and not {lit.atom} at once",
                                      fix="drop one of them")
        resolved.append(lits)
    return tuple(resolved)
