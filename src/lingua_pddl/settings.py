# SPDX-License-Identifier: MIT
"""How a front end plans: one frozen value, built once, handed to a Session.

The command line, the ROS planning node and any other front end build a `PlanSettings` from
their options (`backend_options` checks the backend's own ones) instead of passing keyword
lists along.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

from lingua_pddl.constraints import NO_CONSTRAINTS, Constraints
from lingua_pddl.errors import CapabilityError

# `plan`, `chat`, the planning node and replanning after a failed step try an optimal search
# this long before the fast one (robot instructions are small: users expect the shortest plan);
# `solve` does not.
OPTIMAL_FIRST = 1.0
DEFAULT_TIMEOUT = 60.0


@dataclass(frozen=True)
class PlanSettings:
    """The planner, the interpreter backend and their limits for every instruction.

    `timeout` bounds one instruction (the model's answer and the planner); `tags` restrict
    the capabilities the interpreter and the planner may use (any of them, or all with
    `match_all`); `constraints` are prohibitions every plan keeps, besides those the words of
    an instruction give (`--avoid`, `--never`).
    """

    planner: str = "auto"
    optimal: bool = False
    timeout: float | None = DEFAULT_TIMEOUT
    optimal_first: float = OPTIMAL_FIRST
    backend: str = "rules"
    backend_options: Mapping[str, object] = field(default_factory=dict)
    repairs: int = 2
    tags: tuple[str, ...] = ()
    match_all: bool = False
    constraints: Constraints = NO_CONSTRAINTS


def backend_options(backend: str, *, model: str | None = None, timeout: float | None = None,
                    base_url: str | None = None, host: str | None = None,
                    replies: str | None = None) -> dict[str, object]:
    """The options of an interpreter backend, checked: what a front end passes to it.

    Raises:
        CapabilityError: when the backend needs an option that is missing (the scripted
            backend's replies, llama.cpp's model file).
    """
    if backend.endswith("scripted"):
        if not replies:
            raise CapabilityError("the scripted backend needs --replies FILE",
                                  fix="give a JSON list of recorded replies")
        return {"replies": replies}
    if backend.endswith("llamacpp") and not model:
        raise CapabilityError("the llamacpp backend needs --model PATH.gguf",
                              fix="give the path of a GGUF model file")
    options: dict[str, object] = {"model": model, "timeout": timeout}
    if backend.endswith(("openai", "anthropic")):
        options["base_url"] = base_url
    if backend.endswith(("ollama", "auto")):
        options["host"] = host
    return options
