# SPDX-License-Identifier: MIT
"""Anthropic through the official client: tool use with the JSON schema as `input_schema`."""

from __future__ import annotations

import json
import os
from typing import Any

from lingua_pddl.errors import BackendError
from lingua_pddl.goals.backend import NOT_THE_PROTOCOL, Message, import_client, sdk_error

DEFAULT_MODEL = "claude-3-5-haiku-latest"
TOOL = "set_goal"


class AnthropicGoalBackend:
    """Messages API; the reply is the input of a forced `set_goal` tool call."""

    name = "anthropic"

    def __init__(self, model: str = DEFAULT_MODEL, base_url: str | None = None,
                 api_key: str | None = None, timeout: float = 30.0) -> None:
        anthropic = import_client("anthropic", "anthropic")
        self.anthropic = anthropic
        self.model = model
        self.base_url = base_url or os.environ.get("ANTHROPIC_BASE_URL")
        self.client = anthropic.Anthropic(
            base_url=self.base_url, api_key=api_key or os.environ.get("ANTHROPIC_API_KEY")
            or "none", timeout=timeout, max_retries=0)

    def complete(self, messages: list[Message], schema: dict[str, Any]) -> str:
        """One message with a forced tool call; see GoalBackend."""
        anthropic = self.anthropic
        system = "\n".join(m["content"] for m in messages if m["role"] == "system")
        chat = [m for m in messages if m["role"] != "system"]
        where = self.base_url or "api.anthropic.com"
        try:
            response = self.client.messages.create(
                model=self.model, max_tokens=1024, system=system, messages=chat,
                tools=[{"name": TOOL, "description": "Record the goal of the instruction.",
                        "input_schema": schema}],
                tool_choice={"type": "tool", "name": TOOL})
            for block in response.content:
                if block.type == "tool_use":
                    return json.dumps(block.input)
            return "".join(str(getattr(b, "text", "")) for b in response.content)
        except anthropic.APIError as e:
            raise sdk_error(anthropic, e, where, model=self.model, key_env="ANTHROPIC_API_KEY",
                            unreachable_fix="check the network or --base-url") from None
        except NOT_THE_PROTOCOL as e:  # a 200 whose body is no message
            raise BackendError(f"{where} answered with something that is not a message "
                               f"({type(e).__name__}: {str(e)[:100]})") from None
