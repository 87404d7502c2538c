# SPDX-License-Identifier: MIT
"""Prohibitions on a plan: steps it must not take, facts it must never change.

"don't pick up the bottle" and "keep the fan off while you ..." are not goals: they limit how
a goal may be reached. A `Constraints` value holds them for one task:

- `avoid`: step patterns, `capability` or `capability(param=value, ...)`: no step of that
  capability whose arguments have those values (parameters not named may be anything);
- `never`: literals; `holding(bottle)` may never become true along the plan, `not
  fan_off` (written `not FACT`) may never become false: the fact is kept;
- `until`: such literals that hold only until goal stage k is reached, written `FACT until
  stage K` ("don't come back to the dock until you've scanned the racks": never
  `robot_at(dock)` until stage 1, the scans, is reached).

The planner obeys them (task.py compiles them into the actions), the validator checks them
(validation.py), and a goal that needs what they forbid is `unsolvable` with the reason. The
text syntax is the one `--avoid` and `--never` take and `--json` prints.
"""

from __future__ import annotations

import difflib
import re
from collections.abc import Iterable, Mapping
from collections.abc import Set as AbstractSet
from dataclasses import dataclass
from typing import TYPE_CHECKING

from lingua_pddl.errors import CapabilityError
from lingua_pddl.facts import Atom, Literal, parse_literal, split_top_level

if TYPE_CHECKING:  # the command line imports this module: the model loads when it is used
    from lingua_pddl.domain import Domain
    from lingua_pddl.world import World

_PATTERN = re.compile(r"\s*([A-Za-z_][\w-]*)\s*(?:\((.*)\))?\s*", re.S)
_UNTIL = re.compile(r"(.*\S)\s+until\s+stage\s+(-?\d+)\s*", re.S | re.I)


@dataclass(frozen=True, slots=True, order=True)
class StepPattern:
    """Steps of `capability` whose arguments have the given values (`args`: name, label)."""

    capability: str
    args: tuple[tuple[str, str], ...] = ()

    def __str__(self) -> str:
        if not self.args:
            return self.capability
        # Positional arguments (read, not yet checked against the capability) show as given.
        inner = ", ".join(v if k.startswith("#") else f"{k}={v}" for k, v in self.args)
        return f"{self.capability}({inner})"

    def matches(self, capability: str, args: Mapping[str, object]) -> bool:
        """True when a step of `capability` with these arguments is one this pattern forbids.

        `args` may hold the robot's and the planning-only arguments; values compare as labels.
        """
        if capability != self.capability:
            return False
        return all(name in args and _label(args[name]) == _label(value)
                   for name, value in self.args)


def _label(value: object) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float) and value.is_integer():
        return str(int(value))
    return str(value).strip().lower()


@dataclass(frozen=True, slots=True, kw_only=True)
class Constraints:
    """What a plan must not do: steps to avoid, facts never to change (see the module)."""

    avoid: tuple[StepPattern, ...] = ()
    never: tuple[Literal, ...] = ()
    until: tuple[tuple[Literal, int], ...] = ()  # (literal, k): never, until stage k is reached

    def __bool__(self) -> bool:
        return bool(self.avoid or self.never or self.until)

    def merged(self, other: Constraints) -> Constraints:
        """Both sets of prohibitions, each once, in order."""
        return Constraints(avoid=tuple(dict.fromkeys((*self.avoid, *other.avoid))),
                           never=tuple(dict.fromkeys((*self.never, *other.never))),
                           until=tuple(dict.fromkeys((*self.until, *other.until))))

    def nevers(self) -> list[str]:
        """The `never` texts: "holding(cup)", "robot_at(dock) until stage 1"."""
        return [str(lit) for lit in self.never] + [f"{lit} until stage {k}"
                                                   for lit, k in self.until]

    def to_json(self) -> dict[str, list[str]]:
        """As `--json` shows them: {"avoid": ["pick_up(object=cup)"], "never": ["lit", ...]}."""
        return {"avoid": [str(p) for p in self.avoid], "never": self.nevers()}

    def describe(self) -> str:
        """One line for people: "avoid pick_up(object=cup); never holding(cup)"."""
        parts = [f"avoid {p}" for p in self.avoid] + [f"never {n}" for n in self.nevers()]
        return "; ".join(parts)

    def after(self, reached: int) -> Constraints:
        """These prohibitions for the goal stages left once `reached` stages are reached.

        Stage numbers count from the first stage left; one lifted already is gone.
        """
        if not self.until or not reached:
            return self
        return Constraints(avoid=self.avoid, never=self.never, until=tuple(
            (lit, k - reached) for lit, k in self.until if k > reached))

    def lasting(self, stages: int) -> Constraints:
        """These prohibitions for a task of `stages` goal stages.

        One that holds until the last stage (or a later one) holds along the whole plan.
        """
        if not self.until:
            return self
        whole = tuple(lit for lit, k in self.until if k >= stages)
        return Constraints(avoid=self.avoid, never=tuple(dict.fromkeys((*self.never, *whole))),
                           until=tuple((lit, k) for lit, k in self.until if k < stages))

    def violation(self, capability: str, binding: Mapping[str, object],
                  before: AbstractSet[Atom], added: AbstractSet[Atom],
                  deleted: AbstractSet[Atom], reached: int = 0) -> str | None:
        """Why a step breaks these prohibitions, or None when it keeps them.

        `binding` holds the step's arguments (planning-only ones too); `before` is the state
        before it, `added` and `deleted` what its effects add and delete there; `reached` is
        how many goal stages were reached before it.
        """
        for pattern in self.avoid:
            if pattern.matches(capability, binding):
                return f"it is to be avoided ({pattern})"
        scoped = [(lit, f" before goal stage {k} is reached") for lit, k in self.until
                  if k > reached]
        for lit, when in [*((lit, "") for lit in self.never), *scoped]:
            if lit.positive and lit.atom in added and lit.atom not in before:
                return f"it makes {lit.atom} true, which must never happen{when}"
            if not lit.positive and lit.atom in before and lit.atom in deleted and \
                    lit.atom not in added:
                return f"it makes {lit.atom} false, which must be kept{when}"
        return None


# No prohibitions (an immutable value: a safe default everywhere).
NO_CONSTRAINTS = Constraints()


def parse_step_pattern(text: str) -> StepPattern:
    """Parse `capability` or `capability(param=value, ...)` (values as the output prints them).

    Raises:
        CapabilityError: when the text is not of that form.
    """
    m = _PATTERN.fullmatch(text)
    if not m:
        raise CapabilityError(f"cannot read step {text.strip()!r}",
                              fix="write CAPABILITY or CAPABILITY(param=value, ...)")
    args: list[tuple[str, str]] = []
    positional: list[str] = []
    for part in split_top_level(m.group(2) or ""):
        key, sep, value = part.partition("=")
        value = value.strip()
        if len(value) >= 2 and value[0] == value[-1] and value[0] in "\"'":
            value = value[1:-1]
        if not sep:
            positional.append(key.strip())
        elif not key.strip() or not value:
            raise CapabilityError(f"cannot read argument {part!r} of {text.strip()!r}",
                                  fix="write param=value")
        else:
            args.append((key.strip(), value))
    if positional and args:
        raise CapabilityError(f"step {text.strip()!r} mixes named and positional arguments",
                              fix="write every argument as param=value")
    pattern = StepPattern(m.group(1).lower(), tuple(args))
    if positional:
        # Positional values are resolved against the robot's parameters in `check_constraints`.
        return StepPattern(pattern.capability, tuple((f"#{i}", v)
                                                     for i, v in enumerate(positional)))
    return pattern


def parse_constraints(avoid: Iterable[str] = (), never: Iterable[str] = ()) -> Constraints:
    """Constraints from their text (`--avoid`, `--never`), not yet checked against a domain.

    Raises:
        CapabilityError: for a step or fact that does not parse.
    """
    plain: list[Literal] = []
    until: list[tuple[Literal, int]] = []
    for text in never:
        m = _UNTIL.fullmatch(text)
        if m is None:
            plain.append(parse_literal(text))
        elif int(m.group(2)) < 1:
            raise CapabilityError(f"never {text.strip()!r}: stages count from 1",
                                  fix="write FACT until stage K with K >= 1")
        else:
            until.append((parse_literal(m.group(1)), int(m.group(2))))
    return Constraints(avoid=tuple(parse_step_pattern(t) for t in avoid), never=tuple(plain),
                       until=tuple(until))


def check_constraints(domain: Domain, world: World, constraints: Constraints) -> Constraints:
    """The constraints checked against a domain and world, with values in canonical form.

    Raises:
        CapabilityError: for an unknown capability, parameter, object or predicate, a value
            out of range, or a derived fact (it changes with others; forbid those instead).
    """
    if not constraints:
        return constraints
    from lingua_pddl.world import resolve_atom, world_objects

    objects = world_objects(domain, world)
    avoid = tuple(_check_pattern(domain, objects, p) for p in constraints.avoid)
    derived = {r.head.predicate for r in domain.derived}

    def checked(lit: Literal) -> Literal:
        atom = resolve_atom(domain, world, lit.atom, where="never", objects=objects)
        if atom.predicate in derived:
            raise CapabilityError(f"never {lit}: {atom.predicate} is derived from other facts",
                                  item=str(lit), fix="forbid the facts it is derived from")
        return Literal(atom, lit.positive)

    never = [checked(lit) for lit in constraints.never]
    until = [(checked(lit), k) for lit, k in constraints.until]
    return Constraints(avoid=tuple(dict.fromkeys(avoid)), never=tuple(dict.fromkeys(never)),
                       until=tuple(dict.fromkeys(until)))


def _check_pattern(domain: Domain, objects: Mapping[str, str], pattern: StepPattern
                   ) -> StepPattern:
    from lingua_pddl.domain import value_label

    cap = domain.capability(pattern.capability)
    if cap is None:
        names = [c.name for c in domain.capabilities]
        close = difflib.get_close_matches(pattern.capability, names, n=1)
        hint = f" (did you mean {close[0]!r}?)" if close else ""
        raise CapabilityError(f"avoid {pattern}: unknown capability "
                              f"{pattern.capability!r}{hint}",
                              fix=f"use one of: {', '.join(names)}")
    robot = cap.robot_parameters()
    args: list[tuple[str, str]] = []
    for key, value in pattern.args:
        if key.startswith("#"):
            index = int(key[1:])
            if index >= len(robot):
                raise CapabilityError(f"avoid {pattern}: {cap.name} takes {len(robot)} "
                                      "argument(s)", fix=f"write {cap.signature()}")
            key = robot[index].name
        param = cap.param(key)
        if param is None:
            raise CapabilityError(f"avoid {pattern}: {cap.name} has no parameter {key!r}",
                                  fix=f"use: {', '.join(p.name for p in cap.parameters)}")
        if param.is_value:
            value = value_label(param.check_value(value), param.type)
        else:
            value = value.lower()
            got = objects.get(value)
            if got is None or not domain.is_subtype(got, param.type):
                of_type = sorted(o for o, t in objects.items()
                                 if domain.is_subtype(t, param.type))
                close = difflib.get_close_matches(value, of_type, n=1)
                hint = f" (did you mean {close[0]!r}?)" if close else ""
                raise CapabilityError(f"avoid {pattern}: {value!r} is not an object of type "
                                      f"{param.type}{hint}",
                                      fix=f"objects of type {param.type}: "
                                          f"{', '.join(of_type) or 'none'}")
        args.append((key, value))
    return StepPattern(cap.name, tuple(sorted(dict(args).items())))
