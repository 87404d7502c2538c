# SPDX-License-Identifier: MIT
"""Dialogue context: what earlier turns leave behind for the next one."""

from __future__ import annotations

from dataclasses import dataclass, field

from lingua_pddl.world import World


@dataclass(slots=True)
class DialogueContext:
    """The world after the previous plan, what was mentioned last, and where the robot was.

    `previous_location` is where the robot stood before the last turn moved it ("go back");
    `mentioned` lists objects in the order they were last mentioned (newest last).
    """

    world: World
    mentioned: list[str] = field(default_factory=list)
    previous_location: str | None = None
    start_location: str | None = None

    def mention(self, name: str) -> None:
        """Record that `name` was mentioned now."""
        if name in self.mentioned:
            self.mentioned.remove(name)
        self.mentioned.append(name)
