# SPDX-License-Identifier: MIT
"""The Interpreter interface and its implementations: the rules, a model, "rules, then model".

    interpreter = make_interpreter("rules+ollama", {"model": "llama3.1"})
    spec = interpreter.interpret("go to the table", domain, world, context)

An interpreter turns text into a GoalSpec for a domain and world; it never chooses actions.
A front end chooses one once (the `PlanSettings` backend) and a Session keeps it, so what it
builds per domain and world (the rules' object index, a loaded model) is built once.
"""

from __future__ import annotations

import dataclasses
import logging
import time
from collections.abc import Mapping
from typing import Protocol, cast

from lingua_pddl.domain import Domain
from lingua_pddl.goals.context import DialogueContext
from lingua_pddl.goals.rules import RulesInterpreter
from lingua_pddl.goals.spec import GoalSpec, GoalStatus
from lingua_pddl.world import World, world_objects

logger = logging.getLogger(__name__)

# Backends that run in this process: built once and kept (a loaded model; recorded replies
# replayed in order over a conversation). Network clients are built per instruction, each
# with the time left of its deadline.
_KEPT = frozenset({"llamacpp", "scripted"})


class Interpreter(Protocol):
    """Text to GoalSpec for a domain and world (and the dialogue so far)."""

    name: str

    def interpret(self, text: str, domain: Domain, world: World,
                  context: DialogueContext | None = None, *,
                  deadline: float | None = None) -> GoalSpec:
        """Interpret one instruction; `spec.interpreter` says who read it.

        `deadline` is a `time.monotonic()` value no model call may run past.

        Raises:
            BackendUnavailableError: for a model backend that is missing or unreachable.
            BackendError: when a model backend keeps failing after retries.
        """
        ...


class ModelInterpreter:
    """A language-model backend: schema, repair turns, retries, and a check against the words.

    A reply whose goal names an object no word of the instruction (nor the dialogue) refers
    to is not planned as it is: the rules' reading of the same words decides when it plans,
    else the answer is a question ("Did you mean the charging dock?"). See evidence.py.
    """

    def __init__(self, backend: str, options: Mapping[str, object] | None = None, *,
                 repairs: int = 2, rules: RulesInterpreter | None = None) -> None:
        self.name = backend
        self.options = dict(options or {})
        self.repairs = repairs
        self.rules = rules or RulesInterpreter()
        self._engine: object | None = None

    def interpret(self, text: str, domain: Domain, world: World,
                  context: DialogueContext | None = None, *,
                  deadline: float | None = None) -> GoalSpec:
        """See Interpreter."""
        from lingua_pddl.goals.backend import GoalBackend, get_backend, interpret_with_model

        context = context or DialogueContext(world=world)
        engine = self._engine
        if engine is None:
            options = dict(self.options)
            if deadline is not None and "timeout" in options:
                left = max(0.1, deadline - time.monotonic())
                given = options["timeout"]
                options["timeout"] = min(float(given), left) if isinstance(
                    given, (int, float)) else left
            engine = get_backend(self.name, **options)
            if self.name in _KEPT:
                self._engine = engine
        spec = interpret_with_model(cast(GoalBackend, engine), text, domain, world,
                                    repairs=self.repairs, context=context, deadline=deadline)
        return self.against_words(text, domain, world, context,
                                  dataclasses.replace(spec, interpreter=self.name))

    def against_words(self, text: str, domain: Domain, world: World,
                      context: DialogueContext, spec: GoalSpec) -> GoalSpec:
        """A model's reading of `text`, checked against the words (see the class)."""
        from lingua_pddl.goals.evidence import unreferenced_objects

        if spec.status is not GoalStatus.PLANNED:
            return spec
        reader = self.rules.reader(domain, world)
        stray = unreferenced_objects(reader.scene, text, spec, context)
        if stray:
            return self._unsupported(text, domain, world, context, spec, stray)
        # What the model's goal names is what "it" and "there" mean next, as with the rules.
        objects = world_objects(domain, world)
        return dataclasses.replace(spec, mentioned=tuple(
            arg for stage in spec.stages for lit in stage for arg in lit.atom.args
            if arg in objects))

    def _unsupported(self, text: str, domain: Domain, world: World, context: DialogueContext,
                     spec: GoalSpec, stray: tuple[str, ...]) -> GoalSpec:
        """A model goal naming objects no word refers to: the rules decide, or a question."""
        from lingua_pddl.goals.spec import Ambiguity

        named = ", ".join(stray)
        rules = self.rules.interpret(text, domain, world, context)
        note = (f"the {self.name} reply's goal names {named}, which no word of the "
                "instruction refers to")
        if rules.status is GoalStatus.PLANNED:
            logger.warning("%s: the rules' reading of the same words is used", note)
            return dataclasses.replace(
                rules, interpreter="rules",
                explanation=(*rules.explanation, f"{note}; the rules' reading is used"))
        question = "Did you mean " + " or ".join(f"the {o.replace('_', ' ')}"
                                                 for o in stray) + "?"
        return GoalSpec(status=GoalStatus.AMBIGUOUS, interpreter=self.name,
                        ambiguous=tuple(Ambiguity(mention=o.replace("_", " "), candidates=(o,))
                                        for o in stray),
                        reason=f"{question} ({note})", explanation=(note,))


class FallbackInterpreter:
    """One interpreter, then another when the first does not understand ("rules+ollama")."""

    def __init__(self, first: Interpreter, then: Interpreter) -> None:
        self.first = first
        self.then = then
        self.name = f"{first.name}+{then.name}"

    def interpret(self, text: str, domain: Domain, world: World,
                  context: DialogueContext | None = None, *,
                  deadline: float | None = None) -> GoalSpec:
        """See Interpreter."""
        spec = self.first.interpret(text, domain, world, context, deadline=deadline)
        if spec.status is not GoalStatus.NOT_UNDERSTOOD:
            return spec
        return self.then.interpret(text, domain, world, context, deadline=deadline)


def make_interpreter(backend: str = "rules", options: Mapping[str, object] | None = None, *,
                     repairs: int = 2) -> Interpreter:
    """The interpreter a backend name means: `rules`, `auto`, a model backend or `rules+NAME`.

    `auto` is decided here, once: Ollama when a server answers with the model, else the rules
    (logged). One RulesInterpreter is shared by the rules and the model's word check.

    Raises:
        BackendUnavailableError: for an unknown backend name.
    """
    from lingua_pddl.errors import BackendUnavailableError
    from lingua_pddl.goals.backend import BACKENDS

    options = dict(options or {})
    rules = RulesInterpreter()
    if backend == "auto":
        from lingua_pddl.goals.ollama import DEFAULT_MODEL, has_model

        model = str(options.get("model") or DEFAULT_MODEL)
        host = options.get("host")
        backend = "ollama" if has_model(str(host) if host else None, model) else "rules"
        logger.warning("backend auto: using %s", backend if backend == "rules"
                       else f"ollama ({model})")
    first, _, then = backend.partition("+")
    for name in (first, then):
        if name and name != "rules" and name not in BACKENDS:
            raise BackendUnavailableError(
                f"unknown backend {name!r}", install=f"use one of: rules, auto, "
                f"{', '.join(BACKENDS)}, or rules+NAME")
    if first == "rules":
        if not then:
            return rules
        return FallbackInterpreter(rules, ModelInterpreter(then, options,
                                                                  repairs=repairs, rules=rules))
    return ModelInterpreter(first, options, repairs=repairs, rules=rules)
