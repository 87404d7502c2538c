# SPDX-License-Identifier: MIT
"""OpenAI and every OpenAI-compatible server, through the official client.

vLLM, llama.cpp's server, LM Studio and Ollama's /v1 all speak it; the reply is constrained by
JSON-schema structured output.
"""

from __future__ import annotations

import os
from typing import Any

from lingua_pddl.errors import BackendError
from lingua_pddl.goals.backend import NOT_THE_PROTOCOL, Message, import_client, sdk_error

DEFAULT_MODEL = "gpt-4o-mini"


class OpenAIGoalBackend:
    """Chat completions with `response_format: json_schema`."""

    name = "openai"

    def __init__(self, model: str = DEFAULT_MODEL, base_url: str | None = None,
                 api_key: str | None = None, timeout: float = 30.0) -> None:
        openai = import_client("openai", "openai")
        self.openai = openai
        self.model = model
        self.base_url = base_url or os.environ.get("OPENAI_BASE_URL")
        self.client = openai.OpenAI(base_url=self.base_url,
                                    api_key=api_key or os.environ.get("OPENAI_API_KEY") or "none",
                                    timeout=timeout, max_retries=0)

    def complete(self, messages: list[Message], schema: dict[str, Any]) -> str:
        """One chat completion; see GoalBackend."""
        openai = self.openai
        where = self.base_url or "api.openai.com"
        try:
            response = self.client.chat.completions.create(
                model=self.model, messages=messages, temperature=0,
                response_format={"type": "json_schema",
                                 "json_schema": {"name": "goal_spec", "schema": schema}})
            return str(response.choices[0].message.content or "")
        except openai.APIError as e:
            raise sdk_error(openai, e, where, model=self.model, key_env="OPENAI_API_KEY",
                            unreachable_fix="start the server or check --base-url") from None
        except NOT_THE_PROTOCOL as e:  # a 200 whose body is no chat completion
            raise BackendError(f"{where} answered with something that is not a chat "
                               f"completion ({type(e).__name__}: {str(e)[:100]})") from None
