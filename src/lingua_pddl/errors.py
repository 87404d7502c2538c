# SPDX-License-Identifier: MIT
"""The exception hierarchy of lingua_pddl; no other module defines exceptions."""

from __future__ import annotations


class LinguaPddlError(Exception):
    """Base class of every error lingua_pddl raises on purpose."""


class CapabilityError(LinguaPddlError, ValueError):
    """A bad domain, capability, world or goal: a file or a spec the user wrote.

    Attributes:
        source: the file (or other origin) the bad item came from, when known.
        item: the offending item (capability, predicate, type, object, fact).
        fix: what to change, in one sentence.
    """

    def __init__(self, message: str, *, source: str | None = None, item: str | None = None,
                 fix: str | None = None) -> None:
        self.detail = message
        self.source = source
        self.item = item
        self.fix = fix
        super().__init__(self._render())

    def _render(self) -> str:
        text = self.detail
        if self.item and self.item not in text:
            text = f"{self.item}: {text}"
        if self.fix:
            text = f"{text} ({self.fix})"
        if self.source:
            text = f"{self.source}: {text}"
        return text

    def with_source(self, source: str) -> CapabilityError:
        """Return the same error, naming the file it came from."""
        if self.source:
            return self
        return CapabilityError(self.detail, source=source, item=self.item, fix=self.fix)


class PddlSyntaxError(CapabilityError):
    """PDDL text that cannot be read; `line` is 1-based when known."""

    def __init__(self, message: str, *, source: str | None = None, line: int | None = None,
                 fix: str | None = None) -> None:
        self.line = line
        where = f"line {line}: " if line else ""
        super().__init__(f"{where}{message}", source=source, fix=fix)


class InterpretationError(LinguaPddlError):
    """Unusable interpreter output.

    Attributes:
        response: the raw text that could not be used.
        issues: every problem found, so that they can be fed back into a re-prompt.
    """

    def __init__(self, message: str, *, response: str = "", issues: tuple[str, ...] = ()) -> None:
        self.response = response
        self.issues = issues
        super().__init__(message)


class RunningError(CapabilityError):
    """A plan is still running: a session runs one at a time (wait for it, or cancel it)."""


class BackendUnavailableError(LinguaPddlError, ImportError):
    """A backend, planner or engine that is not installed or not reachable; says what to do."""

    def __init__(self, message: str, *, install: str | None = None) -> None:
        self.install = install
        super().__init__(f"{message} ({install})" if install else message)


class PlanningError(LinguaPddlError):
    """A planner that crashed or misbehaved; never used for 'unsolvable' or 'timeout'."""


class ExecutionError(LinguaPddlError):
    """An executor failure that cannot be recovered from."""


class HallucinationError(InterpretationError):
    """An interpretation that names predicates, objects or capabilities the domain lacks."""


class BackendError(LinguaPddlError):
    """A language-model backend failed to answer (transient: it may be retried)."""


class BackendTimeoutError(BackendError):
    """The backend did not answer within the timeout."""


class RateLimitError(BackendError):
    """The backend refused for now (HTTP 429)."""


class ModelNotFoundError(BackendUnavailableError):
    """The backend answers but does not have the model; never retried. `install` has the fix."""


class UnsatisfiablePreconditionError(PlanningError):
    """A step whose preconditions cannot be made true (used by executors)."""


class StepTimeoutError(ExecutionError):
    """A step that ran past its timeout."""


class StepFailedError(ExecutionError):
    """A step that the robot reported as failed."""
