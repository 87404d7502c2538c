# SPDX-License-Identifier: MIT
"""Language-model backends: the protocol, the registry, retries and the repair loop.

Replies are constrained by the domain's JSON schema where the backend supports it, and always
checked again; invalid replies go back to the model in repair turns.
"""

from __future__ import annotations

import functools
import logging
import random
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, Protocol, TypeVar

from lingua_pddl.domain import Domain
from lingua_pddl.errors import (
    BackendError,
    BackendTimeoutError,
    BackendUnavailableError,
    InterpretationError,
    ModelNotFoundError,
    RateLimitError,
)
from lingua_pddl.goals.context import DialogueContext
from lingua_pddl.goals.spec import GoalSpec, GoalStatus
from lingua_pddl.world import World

logger = logging.getLogger(__name__)

Message = dict[str, str]  # {"role": "system" | "user" | "assistant", "content": text}
T = TypeVar("T")


class GoalBackend(Protocol):
    """Completes a chat with a JSON reply constrained by a schema."""

    name: str

    def complete(self, messages: list[Message], schema: dict[str, Any]) -> str:
        """Return the model's reply text.

        Raises:
            BackendTimeoutError, RateLimitError, BackendError: transient failures (retried).
            ModelNotFoundError: the model is missing (never retried; says how to get it).
            BackendUnavailableError: the client package is missing or the server unreachable.
        """
        ...


# What a client library raises on a body that is not its protocol's reply (not JSON, a list, a
# field missing or of the wrong type): the server's fault, reported as a BackendError.
NOT_THE_PROTOCOL = (ValueError, TypeError, KeyError, IndexError, AttributeError)


@dataclass(frozen=True, slots=True, kw_only=True)
class RetryPolicy:
    """Exponential backoff with jitter for transient backend failures."""

    attempts: int = 3
    base: float = 0.5
    cap: float = 8.0

    def delay(self, attempt: int) -> float:
        """Seconds to wait before retry number `attempt` (1-based): full jitter."""
        return float(random.uniform(0, min(self.cap, self.base * 2 ** (attempt - 1))))


def with_retries(call: Callable[[], T], policy: RetryPolicy,
                 sleep: Callable[[float], None] = time.sleep,
                 deadline: float | None = None) -> T:
    """Run `call`, retrying timeouts, rate limits and server errors; a missing model is not.

    No retry starts after `deadline` (a `time.monotonic()` value), and no wait runs past it.
    """
    for attempt in range(1, policy.attempts + 1):
        try:
            return call()
        except (BackendTimeoutError, RateLimitError, BackendError) as e:
            left = None if deadline is None else deadline - time.monotonic()
            if attempt == policy.attempts or (left is not None and left <= 0):
                raise
            wait = policy.delay(attempt) if left is None else min(policy.delay(attempt), left)
            logger.warning("backend failed (%s); retry %d in %.2f s", e, attempt, wait)
            sleep(wait)
    raise AssertionError("unreachable")


def interpret_with_model(backend: GoalBackend, text: str, domain: Domain, world: World, *,
                         repairs: int = 2, policy: RetryPolicy | None = None,
                         context: DialogueContext | None = None,
                         deadline: float | None = None) -> GoalSpec:
    """Ask a model for the GoalSpec of `text`, repairing invalid replies up to `repairs` times.

    Every problem of a reply (unknown predicate or object, arity, type, range, contradiction)
    goes back to the model in one repair turn. With a dialogue `context`, the instruction
    carries what "it", "them", "there", "here" and "back" refer to. When the replies stay
    invalid, the result is `not_understood` listing every problem. No call, retry or repair
    turn starts after `deadline` (a `time.monotonic()` value).

    Raises:
        BackendUnavailableError, ModelNotFoundError: not retried.
        BackendError: when transient failures outlast the retries.
        BackendTimeoutError: when the deadline passes before a usable reply.
    """
    from lingua_pddl.goals.prompts import context_lines, repair_prompt, system_prompt, user_prompt
    from lingua_pddl.goals.schema import goal_schema, parse_goal_json

    policy = policy or RetryPolicy()
    schema = goal_schema(domain, world)
    messages: list[Message] = [{"role": "system", "content": system_prompt(domain, world)},
                               {"role": "user",
                                "content": user_prompt(text, context_lines(domain, context))}]
    issues: tuple[str, ...] = ()
    for turn in range(repairs + 1):
        if deadline is not None and time.monotonic() >= deadline:
            raise BackendTimeoutError(f"the {backend.name} backend gave no usable reply within "
                                      "the time allowed (--timeout)")
        reply = with_retries(functools.partial(backend.complete, list(messages), schema), policy,
                             deadline=deadline)
        try:
            return parse_goal_json(reply, domain, world)
        except InterpretationError as e:
            issues = e.issues or (str(e),)
            logger.info("reply %d from %s is unusable: %s", turn + 1, backend.name,
                        "; ".join(issues))
            messages = [*messages, {"role": "assistant", "content": reply},
                        {"role": "user", "content": repair_prompt(issues)}]
    return GoalSpec(status=GoalStatus.NOT_UNDERSTOOD, unknown=(),
                    reason=f"the {backend.name} reply stayed invalid after {repairs} repair(s): "
                    + "; ".join(issues))


def _scripted(**options: Any) -> GoalBackend:
    from lingua_pddl.goals.scripted import ScriptedGoalBackend

    return ScriptedGoalBackend.from_file(options["replies"])


def _ollama(**options: Any) -> GoalBackend:
    from lingua_pddl.goals.ollama import OllamaGoalBackend

    return OllamaGoalBackend(**options)


def _openai(**options: Any) -> GoalBackend:
    from lingua_pddl.goals.openai import OpenAIGoalBackend

    return OpenAIGoalBackend(**options)


def _anthropic(**options: Any) -> GoalBackend:
    from lingua_pddl.goals.anthropic import AnthropicGoalBackend

    return AnthropicGoalBackend(**options)


def _llamacpp(**options: Any) -> GoalBackend:
    from lingua_pddl.goals.llamacpp import LlamaCppGoalBackend

    return LlamaCppGoalBackend(**options)


# CLI name -> factory(**options). "rules" and "auto" are handled by the pipeline.
BACKENDS: dict[str, Callable[..., GoalBackend]] = {
    "scripted": _scripted,
    "ollama": _ollama,
    "openai": _openai,
    "anthropic": _anthropic,
    "llamacpp": _llamacpp,
}


def get_backend(name: str, **options: Any) -> GoalBackend:
    """Build the backend called `name` with its options (model, host, timeout...).

    Raises:
        BackendUnavailableError: for an unknown name or a client package that is missing.
    """
    factory = BACKENDS.get(name)
    if factory is None:
        raise BackendUnavailableError(f"unknown backend {name!r}",
                                      install=f"use one of: rules, auto, {', '.join(BACKENDS)}")
    return factory(**{k: v for k, v in options.items() if v is not None})


def sdk_error(sdk: Any, error: Exception, where: str, *, model: str, key_env: str,
              unreachable_fix: str) -> Exception:
    """Our error for a failure of an official Stainless-generated client (openai, anthropic).

    Both clients raise the same families: not found, rate limit, timeout, authentication,
    connection, other HTTP status. Timeouts, rate limits and 5xx are retried by the caller.
    """
    message = getattr(error, "message", str(error))
    if isinstance(error, sdk.NotFoundError):
        return ModelNotFoundError(f"model {model!r} not found at {where}: {message}",
                                  install="check --model, or load the model on the server")
    if isinstance(error, sdk.RateLimitError):
        return RateLimitError(f"{where} is rate limiting: {message}")
    if isinstance(error, sdk.APITimeoutError):  # a subclass of APIConnectionError: first
        return BackendTimeoutError(f"{where} did not answer in time")
    if isinstance(error, sdk.AuthenticationError):
        return BackendUnavailableError(f"{where} refused the API key: {message}",
                                       install=f"set {key_env}")
    if isinstance(error, sdk.APIConnectionError):
        return BackendUnavailableError(f"cannot reach {where}", install=unreachable_fix)
    status = getattr(error, "status_code", 0)
    if status >= 500:
        return BackendError(f"{where} failed with HTTP {status}")
    return BackendUnavailableError(f"{where} refused the request: HTTP {status} {message}",
                                   install="check the server and the request")


def import_client(module: str, extra: str) -> Any:
    """Import an optional client package, or say which extra installs it."""
    import importlib

    try:
        return importlib.import_module(module)
    except ImportError as e:
        raise BackendUnavailableError(f"the {module} client is not installed",
                                      install=f"pip install 'lingua-pddl[{extra}]'") from e
