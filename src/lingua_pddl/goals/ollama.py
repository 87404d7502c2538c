# SPDX-License-Identifier: MIT
"""Ollama through the official client: host from OLLAMA_HOST, the JSON schema as `format`."""

from __future__ import annotations

import json
import os
import urllib.error
import urllib.request
from typing import Any

from lingua_pddl.errors import (
    BackendError,
    BackendTimeoutError,
    BackendUnavailableError,
    ModelNotFoundError,
    RateLimitError,
)
from lingua_pddl.goals.backend import NOT_THE_PROTOCOL, Message, import_client

DEFAULT_MODEL = "llama3.1"
DEFAULT_HOST = "http://127.0.0.1:11434"


def ollama_host(host: str | None = None) -> str:
    """The Ollama server: `host`, else OLLAMA_HOST, else the local default."""
    value = host or os.environ.get("OLLAMA_HOST") or DEFAULT_HOST
    return value if "://" in value else f"http://{value}"


def has_model(host: str | None, model: str, timeout: float = 0.5) -> bool:
    """True when an Ollama server answers at `host` and has `model` (for --backend auto)."""
    try:
        with urllib.request.urlopen(f"{ollama_host(host)}/api/tags", timeout=timeout) as reply:
            names = {m.get("name", "") for m in json.load(reply).get("models", [])}
    except (OSError, ValueError, urllib.error.URLError):
        return False
    return model in names or f"{model}:latest" in names


class OllamaGoalBackend:
    """Ollama's /api/chat with structured output."""

    name = "ollama"

    def __init__(self, model: str = DEFAULT_MODEL, host: str | None = None,
                 timeout: float = 30.0) -> None:
        self.ollama = import_client("ollama", "ollama")
        self.httpx = import_client("httpx", "ollama")
        self.model = model
        self.host = ollama_host(host)
        self.client = self.ollama.Client(host=self.host, timeout=timeout)

    def complete(self, messages: list[Message], schema: dict[str, Any]) -> str:
        """One chat turn; see GoalBackend."""
        try:
            response = self.client.chat(model=self.model, messages=messages, format=schema,
                                        options={"temperature": 0})
            return str(response.message.content or "")
        except self.ollama.ResponseError as e:
            if e.status_code == 404:
                raise ModelNotFoundError(f"Ollama at {self.host} has no model {self.model!r}",
                                         install=f"ollama pull {self.model}") from None
            if e.status_code == 429:
                raise RateLimitError(f"Ollama is busy: {e.error}") from None
            if e.status_code >= 500:
                raise BackendError(f"Ollama failed with HTTP {e.status_code}: {e.error}"
                                   ) from None
            raise BackendUnavailableError(f"Ollama refused the request: {e.error}",
                                          install="check the model and the request") from None
        except self.httpx.TimeoutException:
            raise BackendTimeoutError(f"Ollama at {self.host} did not answer in time") from None
        except (self.httpx.ConnectError, ConnectionError):
            raise BackendUnavailableError(f"cannot reach Ollama at {self.host}",
                                          install="start it with `ollama serve` or set "
                                          "OLLAMA_HOST") from None
        except NOT_THE_PROTOCOL as e:  # a 200 whose body is no chat reply
            raise BackendError(f"Ollama at {self.host} answered with something that is not a "
                               f"chat reply ({type(e).__name__}: {str(e)[:100]})") from None
