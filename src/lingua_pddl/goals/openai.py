# SPDX-License-Identifier: MIT
"""OpenAI and every OpenAI-compatible server, through the official client.

vLLM, llama.cpp's server, LM Studio and Ollama's /v1 all speak it; the reply is constrained by
JSON-schema structured output.
"""

from __future__ import annotations

import os
from typing import Any

from lingua_pddl.errors import (
    BackendError,
    BackendTimeoutError,
    BackendUnavailableError,
    ModelNotFoundError,
    RateLimitError,
)
from lingua_pddl.goals.backend import Message, import_client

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
        except openai.NotFoundError as e:
            raise ModelNotFoundError(f"model {self.model!r} not found at {where}: {e.message}",
                                     install="check --model, or load the model on the server"
                                     ) from None
        except openai.RateLimitError as e:
            raise RateLimitError(f"{where} is rate limiting: {e.message}") from None
        except openai.APITimeoutError:
            raise BackendTimeoutError(f"{where} did not answer in time") from None
        except openai.AuthenticationError as e:
            raise BackendUnavailableError(f"{where} refused the API key: {e.message}",
                                          install="set OPENAI_API_KEY") from None
        except openai.APIConnectionError:
            raise BackendUnavailableError(f"cannot reach {where}",
                                          install="start the server or check --base-url"
                                          ) from None
        except openai.APIStatusError as e:
            if e.status_code >= 500:
                raise BackendError(f"{where} failed with HTTP {e.status_code}") from None
            raise BackendUnavailableError(f"{where} refused the request: HTTP {e.status_code} "
                                          f"{e.message}", install="check the server") from None
        return response.choices[0].message.content or ""
