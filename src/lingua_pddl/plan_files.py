# SPDX-License-Identifier: MIT
"""Plans in files: IPC plan text (`(action arg ...)` lines) and the JSON of `plan --json`.

One reader of IPC plan text serves the planners' output (Fast Downward's plan.txt, pyperplan's
.soln: lines that are not steps are skipped) and the user's files (`validate`: such a line is an
error naming the file and the line); one writer gives `solve`'s output.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import TYPE_CHECKING

from lingua_pddl.errors import CapabilityError

if TYPE_CHECKING:
    from lingua_pddl.domain import Domain
    from lingua_pddl.plan import Step
    from lingua_pddl.task import PlanningTask


def read_ipc_plan(text: str, source: str | None = None) -> list[tuple[str, tuple[str, ...]]]:
    """The steps of IPC plan text as (action, arguments), lower-case; `;` starts a comment.

    With a `source` (a user's file), a line that is not a step is an error; without one
    (a planner's output), it is skipped.

    Raises:
        CapabilityError: (with a `source` only) naming the line and the fix.
    """
    actions = []
    for n, line in enumerate(text.splitlines(), start=1):
        line = line.split(";", 1)[0].strip()
        if not line:
            continue
        parts = line[1:-1].lower().split() if line.startswith("(") and line.endswith(")") \
            else None
        if not parts:
            if source is None:
                continue
            if parts is None:
                raise CapabilityError(f"line {n}: expected (action arg ...), got {line!r}",
                                      source=source, fix="one IPC step per line")
            raise CapabilityError(f"line {n}: empty step", source=source,
                                  fix="write (action arg ...)")
        actions.append((parts[0], tuple(parts[1:])))
    return actions


def ipc_step(domain: Domain, step: Step) -> str:
    """A step in IPC plan format: `(action arg1 arg2)` in PDDL parameter order."""
    cap = domain.capability(step.capability)
    values = {**step.planning_args, **step.args}
    args = [str(values[p.name]) for p in cap.pddl_parameters()] if cap else []
    return f"({' '.join([step.capability, *args])})"


def write_ipc_plan(domain: Domain, steps: tuple[Step, ...] | list[Step], cost: float) -> str:
    """IPC plan text with the `; cost = N (unit cost|general cost)` line planners write."""
    from lingua_pddl.contract import json_number

    lines = [ipc_step(domain, s) for s in steps]
    unit = all(c.cost == 1 and c.cost_expr is None for c in domain.capabilities)
    lines.append(f"; cost = {json_number(cost)} ({'unit' if unit else 'general'} cost)")
    return "\n".join(lines) + "\n"


def load_plan_steps(path: Path, task: PlanningTask) -> list[Step]:
    """Read a plan: JSON (plan --json output or a list of steps) or IPC `(action a b)` lines.

    Raises:
        CapabilityError: for an unreadable file or a malformed step.
    """
    from lingua_pddl.files import read_text
    from lingua_pddl.pipeline import decode_actions
    from lingua_pddl.plan import Step
    from lingua_pddl.planners.base import PlanStatus, SearchResult
    from lingua_pddl.task import encode_task

    text = read_text(path, "plan")
    stripped = text.lstrip()
    if stripped.startswith(("{", "[")):
        try:
            data = json.loads(text)
        except json.JSONDecodeError as e:
            raise CapabilityError(f"line {e.lineno}: invalid JSON: {e.msg}", source=str(path),
                                  fix="fix the JSON syntax") from None
        except RecursionError:
            raise CapabilityError("JSON nested too deeply", source=str(path),
                                  fix="write steps as in plan --json") from None
        items = data.get("steps", []) if isinstance(data, dict) else data
        if not isinstance(items, list):
            raise CapabilityError(f"'steps' is {type(items).__name__}, not a list of steps",
                                  source=str(path), fix="write steps as in plan --json")
        steps = []
        for i, item in enumerate(items, start=1):
            if not isinstance(item, dict) or not isinstance(item.get("capability"), str) or \
                    not isinstance(item.get("args", {}), dict):
                raise CapabilityError(f"step {i} is not {{'capability': NAME, 'args': {{...}}}}",
                                      source=str(path), fix="write steps as in plan --json")
            steps.append(Step(capability=item["capability"], args=dict(item.get("args", {}))))
        return steps
    actions = read_ipc_plan(text, source=str(path))
    encoded = encode_task(task)
    for name, args in actions:
        cap = task.domain.capability(name)
        if cap is not None and len(args) != len(cap.pddl_parameters()):
            raise CapabilityError(f"({name} {' '.join(args)}) has {len(args)} arguments, "
                                  f"{name} takes {len(cap.pddl_parameters())}", source=str(path),
                                  fix="parameters: " + ", ".join(
                                      p.name for p in cap.pddl_parameters()))
    result = SearchResult(status=PlanStatus.PLANNED, planner="file", actions=tuple(actions))
    return decode_actions(encoded, result)
