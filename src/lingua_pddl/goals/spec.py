# SPDX-License-Identifier: MIT
"""GoalSpec: what an instruction asks for, as goal stages, bindings and values."""

from __future__ import annotations

import enum
from collections.abc import Mapping
from dataclasses import dataclass, field

from lingua_pddl.constraints import NO_CONSTRAINTS, Constraints
from lingua_pddl.domain import ArgValue
from lingua_pddl.facts import Literal


class GoalStatus(enum.Enum):
    """How interpretation ended."""

    PLANNED = "planned"  # goal stages to plan for
    AMBIGUOUS = "ambiguous"  # a mention fits several objects; `ambiguous` lists them
    NOT_UNDERSTOOD = "not_understood"  # words that match no capability or object
    STOP = "stop"  # the user asked to stop, halt or cancel


@dataclass(frozen=True, slots=True)
class Ambiguity:
    """A mention that fits several objects."""

    mention: str
    candidates: tuple[str, ...]

    def question(self) -> str:
        """The question to ask back: "Which cup: red_cup or white_cup?"."""
        noun = self.mention.split()[-1] if self.mention.split() else self.mention
        names = self.candidates
        if not names:
            return f"Which {noun}?"
        listed = ", ".join(names[:-1]) + f" or {names[-1]}" if len(names) > 1 else names[0]
        return f"Which {noun}: {listed}?"

    def to_json(self) -> dict[str, object]:
        """As in the JSON contract: {"mention", "candidates"}."""
        return {"mention": self.mention, "candidates": list(self.candidates)}


@dataclass(frozen=True, slots=True, kw_only=True)
class GoalSpec:
    """The interpretation of one instruction.

    `stages` are reached in order; `bindings` map mentions to objects; `values` give parameter
    values the words fixed, per capability (`{"wave_hand": {"hand": "left"}}`); `unknown`
    lists the words that matched nothing (for `not_understood`); `mentioned` lists the objects
    the goal names, in order: what "it" and "there" mean next (the Session records them in
    the dialogue context; interpreters only read the context). `constraints` are what the
    words forbid ("don't touch the cup"); a planned spec may have them and no stages (a
    prohibition alone: nothing to do).
    """

    status: GoalStatus
    stages: tuple[tuple[Literal, ...], ...] = ()
    bindings: Mapping[str, str] = field(default_factory=dict)
    values: Mapping[str, Mapping[str, ArgValue]] = field(default_factory=dict)
    ambiguous: tuple[Ambiguity, ...] = ()
    unknown: tuple[str, ...] = ()
    reason: str | None = None
    explanation: tuple[str, ...] = ()
    mentioned: tuple[str, ...] = ()
    constraints: Constraints = NO_CONSTRAINTS
    interpreter: str = ""  # who read the words: "rules", a model backend's name
    # (0-based) stages that do an act again ("wave, and wave again"): see PlanningTask.
    repeated: tuple[int, ...] = ()
