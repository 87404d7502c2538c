# SPDX-License-Identifier: MIT
"""What one instruction has established so far: a value passed from clause to clause.

The rules interpreter reads an instruction clause by clause; each step takes a `Turn` and
returns a new one, never changing the one it was given. So a reading that does not work out
(two clauses that were one request, a clause that is two requests said without "and") is
simply dropped: the turn before it is still there. Inside one step the changes are made on a
`Draft`, a mutable copy, which `Draft.done()` freezes again.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType

from lingua_pddl.constraints import NO_CONSTRAINTS, Constraints, StepPattern
from lingua_pddl.domain import ArgValue
from lingua_pddl.facts import Atom, Literal
from lingua_pddl.goals.context import DialogueContext
from lingua_pddl.goals.readings import Reading
from lingua_pddl.goals.spec import Ambiguity


@dataclass(frozen=True, slots=True)
class Stage:
    """A goal stage with the words it came from.

    `taken` is the object a "take" stage takes, so that "pick up X and put it on Y" is one
    stage (putting X there needs taking it); `repeat` marks a stage said again on purpose
    ("wave, and wave again"), which is kept even when it equals the one before.
    """

    literals: tuple[Literal, ...]
    source: str
    taken: tuple[str, ...] = ()
    repeat: bool = False


@dataclass(frozen=True, slots=True, kw_only=True)
class Turn:
    """The state of one instruction's reading after some of its clauses (see the module)."""

    context: DialogueContext
    facts: frozenset[Atom]  # the world as the clauses so far leave it
    location: str | None  # where the robot is then
    start: str | None  # where it was when the instruction began
    recent: tuple[str, ...] = ()  # objects, newest last
    recent_set: tuple[str, ...] = ()  # the last mention of several objects ("them")
    place: str | None = None  # the last place named ("there")
    nearby: tuple[str, ...] = ()  # owners named in this clause ("Ms. Ito's scarf ... to her")
    named_place: str | None = None  # a place an earlier clause of this instruction named
    owners: tuple[str, ...] = ()  # possessors named ("Mrs. Ward's frame")
    stages: tuple[Stage, ...] = ()
    bindings: Mapping[str, str] = field(default_factory=dict)
    values: Mapping[str, Mapping[str, ArgValue]] = field(default_factory=dict)
    ambiguous: tuple[Ambiguity, ...] = ()
    unknown: tuple[str, ...] = ()
    problems: tuple[str, ...] = ()
    explanation: tuple[str, ...] = ()
    previous: Reading | None = None  # the reading of the last clause that asked for something
    constraints: Constraints = NO_CONSTRAINTS  # what the clauses so far forbid
    parts: tuple[str, ...] = ()  # words of the robot's own parts named so far ("the magnet")

    def draft(self) -> Draft:
        """A mutable copy to make one step's changes on."""
        return Draft(context=self.context, facts=set(self.facts), location=self.location,
                     start=self.start, recent=list(self.recent), recent_set=self.recent_set,
                     place=self.place, nearby=self.nearby, named_place=self.named_place,
                     owners=list(self.owners), stages=list(self.stages),
                     bindings=dict(self.bindings),
                     values={k: dict(v) for k, v in self.values.items()},
                     ambiguous=list(self.ambiguous), unknown=list(self.unknown),
                     problems=list(self.problems), explanation=list(self.explanation),
                     previous=self.previous, constraints=self.constraints, parts=self.parts)

    def failed_since(self, before: Turn) -> bool:
        """True when the steps from `before` to this turn left words, problems or questions."""
        return (len(self.unknown) > len(before.unknown) or len(self.problems) > len(
            before.problems) or len(self.ambiguous) > len(before.ambiguous))

    def explained(self, line: str) -> Turn:
        """This turn with one more line of explanation."""
        return dataclasses.replace(self, explanation=(*self.explanation, line))


@dataclass(slots=True, kw_only=True)
class Draft:
    """A `Turn` being changed by one step (the same fields, mutable)."""

    context: DialogueContext
    facts: set[Atom]
    location: str | None
    start: str | None
    recent: list[str]
    recent_set: tuple[str, ...]
    place: str | None
    nearby: tuple[str, ...]
    named_place: str | None
    owners: list[str]
    stages: list[Stage]
    bindings: dict[str, str]
    values: dict[str, dict[str, ArgValue]]
    ambiguous: list[Ambiguity]
    unknown: list[str]
    problems: list[str]
    explanation: list[str]
    previous: Reading | None
    constraints: Constraints
    parts: tuple[str, ...] = ()
    # Set while a prohibition is read: what the clause asks for becomes a constraint.
    forbidding: bool = False
    # Set while a clause said again is read ("wave again"): its stages are an act repeated.
    repeating: bool = False
    # Set while what holds until a later clause is read ("keep the arm folded until ..."):
    # its facts are collected in `pending`, to hold when that clause's stage is reached.
    holding: bool = False
    pending: list[Literal] = field(default_factory=list)
    # Set while a clause that puts something down where the robot is is read ("put it down",
    # "drop it"): a destination the words leave open is the robot's place.
    down_here: bool = False

    def done(self) -> Turn:
        """The changes as a new Turn."""
        return Turn(context=self.context, facts=frozenset(self.facts), location=self.location,
                    start=self.start, recent=tuple(self.recent), recent_set=self.recent_set,
                    place=self.place, nearby=self.nearby, named_place=self.named_place,
                    owners=tuple(self.owners), stages=tuple(self.stages),
                    bindings=MappingProxyType(dict(self.bindings)),
                    values={k: MappingProxyType(dict(v)) for k, v in self.values.items()},
                    ambiguous=tuple(self.ambiguous), unknown=tuple(self.unknown),
                    problems=tuple(self.problems), explanation=tuple(self.explanation),
                    previous=self.previous, constraints=self.constraints, parts=self.parts)

    def forbid(self, literals: tuple[Literal, ...] | list[Literal], source: str) -> None:
        """What `literals` make happen must not happen: each becomes a `never` constraint."""
        found = tuple(dict.fromkeys(literals))
        self.constraints = self.constraints.merged(Constraints(never=found))
        self.explanation.append(f"{source!r}: not to be done -> never "
                                f"{', never '.join(str(x) for x in found)}")

    def avoid(self, patterns: list[StepPattern], source: str, why: str) -> None:
        """No step of `patterns` may be in the plan: each becomes an `avoid` constraint."""
        found = tuple(dict.fromkeys(patterns))
        self.constraints = self.constraints.merged(Constraints(avoid=found))
        self.explanation.append(f"{source!r}: {why} -> avoid {', '.join(map(str, found))}")

    def remember(self, name: str) -> None:
        """`name` was mentioned now: it is what "it" means next."""
        if name in self.recent:
            self.recent.remove(name)
        self.recent.append(name)


# What either a Turn or a Draft offers to a function that only reads it.
TurnState = Turn | Draft
