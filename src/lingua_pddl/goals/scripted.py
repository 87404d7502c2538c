# SPDX-License-Identifier: MIT
"""The scripted backend: replays recorded replies in order (tests, demos, CI)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from lingua_pddl.errors import BackendUnavailableError, CapabilityError
from lingua_pddl.files import read_text


class ScriptedGoalBackend:
    """Returns the next recorded reply on every call; the requests it got are kept."""

    name = "scripted"

    def __init__(self, replies: list[str]) -> None:
        self.replies = list(replies)
        self.requests: list[list[dict[str, str]]] = []

    @classmethod
    def from_file(cls, path: str | Path) -> ScriptedGoalBackend:
        """Replies from a JSON file: a list of reply objects or strings.

        Raises:
            CapabilityError: when the file cannot be read or is not a list.
        """
        text = read_text(Path(path), "scripted replies")
        try:
            data = json.loads(text)
        except RecursionError:
            raise CapabilityError("scripted replies nested too deeply", source=str(path),
                                  fix="give a JSON list of replies") from None
        except json.JSONDecodeError as e:
            raise CapabilityError(f"line {e.lineno}: invalid JSON in scripted replies: {e.msg}",
                                  source=str(path), fix="give a JSON list of replies") from None
        if not isinstance(data, list):
            raise CapabilityError("scripted replies must be a JSON list", source=str(path),
                                  fix="write [{...}, ...]")
        return cls([r if isinstance(r, str) else json.dumps(r) for r in data])

    def complete(self, messages: list[dict[str, str]], schema: dict[str, Any]) -> str:
        """The next recorded reply.

        Raises:
            BackendUnavailableError: when the replies are used up (never retried).
        """
        self.requests.append(list(messages))
        if not self.replies:
            raise BackendUnavailableError("the scripted backend has no replies left",
                                          install="record more replies")
        return self.replies.pop(0)
