# SPDX-License-Identifier: MIT
"""Plans as values: steps (ground capabilities with the arguments the robot receives)."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

from lingua_pddl.domain import ArgValue


@dataclass(frozen=True, slots=True, kw_only=True)
class Step:
    """One ground capability in a plan.

    `args` holds every parameter sent to the robot, defaults included; `planning_args` holds the
    planning-only objects (never sent). `prerequisite` marks steps added only to make later steps
    applicable, not to reach a goal fact directly.
    """

    capability: str
    args: Mapping[str, ArgValue] = field(default_factory=dict)
    planning_args: Mapping[str, str] = field(default_factory=dict)
    prerequisite: bool = False

    def __str__(self) -> str:
        inner = ", ".join(f"{k}={v}" for k, v in self.args.items())
        return f"{self.capability}({inner})"

    def to_json(self) -> dict[str, object]:
        """The step as in the JSON contract: capability, args, prerequisite."""
        return {"capability": self.capability, "args": dict(self.args),
                "prerequisite": self.prerequisite}


def format_step(capability: str, args: Mapping[str, object], *,
                prerequisite: bool = False) -> str:
    """A step as the command line prints it.

    `name(k=v, ...)`, or the bare name for a step without arguments (`stabilize_robot`), with
    `  ← prerequisite` after a step that only makes later steps applicable. `lingua-plan plan`
    and `lingua-plan ros send` print steps with this, so both read the same.
    """
    inner = ", ".join(f"{k}={v}" for k, v in args.items())
    mark = "  ← prerequisite" if prerequisite else ""
    return f"{capability}({inner}){mark}" if inner else f"{capability}{mark}"
