# SPDX-License-Identifier: MIT
"""llama.cpp in process (llama-cpp-python, a GGUF file), the JSON schema as a grammar."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from lingua_pddl.errors import BackendUnavailableError
from lingua_pddl.goals.backend import Message, import_client


class LlamaCppGoalBackend:
    """A local GGUF model; every reply is constrained by the schema's grammar."""

    name = "llamacpp"

    def __init__(self, model: str, n_ctx: int = 4096, max_tokens: int = 384,
                 timeout: float | None = None) -> None:
        llama_cpp = import_client("llama_cpp", "llamacpp")
        path = Path(model)
        if not path.is_file():
            raise BackendUnavailableError(f"no GGUF model file at {model}",
                                          install="give --model PATH/TO/MODEL.gguf")
        self.model = str(path)
        self.max_tokens = max_tokens
        self.llm = llama_cpp.Llama(model_path=self.model, n_ctx=n_ctx, verbose=False, seed=0)
        del timeout  # in process: nothing to time out against

    def complete(self, messages: list[Message], schema: dict[str, Any]) -> str:
        """One constrained chat completion; see GoalBackend."""
        response = self.llm.create_chat_completion(
            messages=messages, temperature=0, max_tokens=self.max_tokens,
            response_format={"type": "json_object", "schema": schema})
        return str(response["choices"][0]["message"]["content"] or "")
