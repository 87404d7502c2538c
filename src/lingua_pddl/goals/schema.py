# SPDX-License-Identifier: MIT
"""The JSON a language model must produce, its per-domain JSON schema, and its parser.

The schema is generated for each domain and world (predicates with their arities, the objects of
each type as enums, value ranges), so that constrained decoding keeps a model inside the domain;
`parse_goal_json` checks every reply again with pydantic and collects every problem, so that they
can all go back to the model in one repair turn.
"""

from __future__ import annotations

import json
import re
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationError

from lingua_pddl.domain import VALUE_TYPES, Domain, value_label
from lingua_pddl.errors import CapabilityError, HallucinationError, InterpretationError
from lingua_pddl.facts import Atom
from lingua_pddl.facts import Literal as FactLiteral
from lingua_pddl.goals.spec import Ambiguity, GoalSpec, GoalStatus
from lingua_pddl.world import World, world_objects


class _Model(BaseModel):
    model_config = ConfigDict(extra="forbid")


class FactJson(_Model):
    """One goal fact as the model writes it."""

    predicate: str
    args: list[str | float | int | bool] = Field(default_factory=list)
    negated: bool = False


class BindingJson(_Model):
    """A mention and the object it names."""

    mention: str
    object: str


class AmbiguityJson(_Model):
    """A mention that fits several objects."""

    mention: str
    candidates: list[str]


class ValueJson(_Model):
    """A parameter value the words fix."""

    capability: str
    parameter: str
    value: str | float | int | bool


class GoalSpecJson(_Model):
    """The reply: status, ordered stages of facts, bindings, ambiguities and values."""

    status: Literal["planned", "ambiguous", "not_understood", "stop"]
    stages: list[list[FactJson]] = Field(default_factory=list)
    bindings: list[BindingJson] = Field(default_factory=list)
    ambiguous: list[AmbiguityJson] = Field(default_factory=list)
    values: list[ValueJson] = Field(default_factory=list)
    reason: str | None = None


def goal_schema(domain: Domain, world: World) -> dict[str, Any]:
    """The JSON schema of a reply for this domain and world."""
    objects = world_objects(domain, world)

    def arg_schema(type_name: str) -> dict[str, Any]:
        if type_name in ("int", "float"):
            return {"type": "number"}
        if type_name == "bool":
            return {"type": "boolean"}
        if type_name in VALUE_TYPES:
            return {"type": "string"}
        names = sorted(o for o, t in objects.items() if domain.is_subtype(t, type_name))
        return {"type": "string", "enum": names}

    facts = []
    for pred in domain.predicates:
        args: dict[str, Any] = {"type": "array", "minItems": len(pred.args),
                                "maxItems": len(pred.args)}
        if pred.args:
            args["prefixItems"] = [arg_schema(t) for t in pred.args]
            args["items"] = False
        facts.append({"type": "object", "additionalProperties": False,
                      "required": ["predicate", "args"],
                      "properties": {"predicate": {"const": pred.name},
                                     "args": args, "negated": {"type": "boolean"}}})
    names = sorted(objects)
    return {
        "type": "object",
        "additionalProperties": False,
        "required": ["status", "stages"],
        "properties": {
            "status": {"enum": ["planned", "ambiguous", "not_understood", "stop"]},
            "stages": {"type": "array", "items": {"type": "array", "items": {"anyOf": facts}}},
            "bindings": {"type": "array", "items": {
                "type": "object", "additionalProperties": False,
                "required": ["mention", "object"],
                "properties": {"mention": {"type": "string"},
                               "object": {"type": "string", "enum": names}}}},
            "ambiguous": {"type": "array", "items": {
                "type": "object", "additionalProperties": False,
                "required": ["mention", "candidates"],
                "properties": {"mention": {"type": "string"},
                               "candidates": {"type": "array",
                                              "items": {"type": "string", "enum": names}}}}},
            "values": {"type": "array", "items": {
                "type": "object", "additionalProperties": False,
                "required": ["capability", "parameter", "value"],
                "properties": {"capability": {"enum": [c.name for c in domain.capabilities]},
                               "parameter": {"type": "string"},
                               "value": {"type": ["string", "number", "boolean"]}}}},
            "reason": {"type": ["string", "null"]},
        },
    }


_FENCE = re.compile(r"```(?:json)?\s*(.*?)```", re.S)


def extract_json(text: str) -> str:
    """The JSON object in a reply, also when wrapped in prose or a code fence."""
    fenced = _FENCE.search(text)
    if fenced:
        text = fenced.group(1)
    start = text.find("{")
    if start < 0:
        return text.strip()
    depth, quote, escape = 0, False, False
    for i in range(start, len(text)):
        ch = text[i]
        if quote:
            if escape:
                escape = False
            elif ch == "\\":
                escape = True
            elif ch == '"':
                quote = False
        elif ch == '"':
            quote = True
        elif ch == "{":
            depth += 1
        elif ch == "}":
            depth -= 1
            if depth == 0:
                return text[start:i + 1]
    return text[start:]


def parse_goal_json(text: str, domain: Domain, world: World) -> GoalSpec:
    """Parse and check a reply; every problem is collected.

    Raises:
        InterpretationError: for JSON that is malformed or does not fit the reply model.
        HallucinationError: for predicates, objects or capabilities the domain lacks, wrong
            arities, out-of-range values, or a stage that contradicts itself; `issues` lists all.
    """
    raw = extract_json(text)
    try:
        data = json.loads(raw)
    except json.JSONDecodeError as e:
        raise InterpretationError(f"the reply is not JSON: {e.msg} at character {e.pos}",
                                  response=text, issues=(f"not JSON: {e.msg}",)) from None
    except RecursionError:
        raise InterpretationError("the reply is JSON nested too deeply", response=text,
                                  issues=("JSON nested too deeply",)) from None
    try:
        reply = GoalSpecJson.model_validate(data)
    except ValidationError as e:
        problems = tuple(f"{'.'.join(str(x) for x in err['loc'])}: {err['msg']}"
                         for err in e.errors())
        raise InterpretationError("the reply does not fit the schema: " + "; ".join(problems),
                                  response=text, issues=problems) from None
    issues: list[str] = []
    objects = world_objects(domain, world)
    stages: list[tuple[FactLiteral, ...]] = []
    for k, stage in enumerate(reply.stages, start=1):
        lits: list[FactLiteral] = []
        for fact in stage:
            lit = _check_fact(fact, domain, objects, issues, k)
            if lit is not None:
                lits.append(lit)
        positive = {lit.atom for lit in lits if lit.positive}
        for lit in lits:
            if not lit.positive and lit.atom in positive:
                issues.append(f"stage {k} asks for {lit.atom} and not {lit.atom}")
        if lits:
            stages.append(tuple(lits))
    bindings: dict[str, str] = {}
    for b in reply.bindings:
        if b.object not in objects:
            issues.append(f"binding {b.mention!r}: unknown object {b.object!r}")
        else:
            bindings[b.mention] = b.object
    ambiguous = []
    for a in reply.ambiguous:
        unknown = [c for c in a.candidates if c not in objects]
        if unknown:
            issues.append(f"ambiguous {a.mention!r}: unknown objects {', '.join(unknown)}")
        ambiguous.append(Ambiguity(mention=a.mention, candidates=tuple(a.candidates)))
    values: dict[str, dict[str, Any]] = {}
    for v in reply.values:
        cap = domain.capability(v.capability)
        param = cap.param(v.parameter) if cap else None
        if cap is None:
            issues.append(f"value for unknown capability {v.capability!r}")
        elif param is None or not param.is_value:
            issues.append(f"{v.capability} has no value parameter {v.parameter!r}")
        else:
            try:
                values.setdefault(cap.name, {})[param.name] = param.check_value(v.value)
            except CapabilityError as e:  # out of range, not a choice
                issues.append(str(e))
    status = GoalStatus(reply.status)
    if status is GoalStatus.PLANNED and not stages and not issues:
        issues.append("status is planned but there are no goal stages")
    if status is GoalStatus.AMBIGUOUS and not ambiguous:
        issues.append("status is ambiguous but no ambiguous mention is listed")
    issues += [f"ambiguous mention {a.mention!r} lists no candidates" for a in ambiguous
               if not a.candidates]
    if issues:
        raise HallucinationError("the reply does not fit the domain: " + "; ".join(issues),
                                 response=text, issues=tuple(issues))
    reason = reply.reason
    if status is GoalStatus.AMBIGUOUS and not reason:
        reason = " ".join(a.question() for a in ambiguous)
    return GoalSpec(status=status, stages=tuple(stages) if status is GoalStatus.PLANNED else (),
                    bindings=bindings, values=values, ambiguous=tuple(ambiguous), reason=reason)


def _check_fact(fact: FactJson, domain: Domain, objects: dict[str, str], issues: list[str],
                stage: int) -> FactLiteral | None:
    pred = domain.predicate(fact.predicate)
    if pred is None:
        issues.append(f"stage {stage}: unknown predicate {fact.predicate!r} (use one of: "
                      f"{', '.join(p.name for p in domain.predicates)})")
        return None
    if len(fact.args) != len(pred.args):
        issues.append(f"stage {stage}: {fact.predicate} takes {len(pred.args)} argument(s), "
                      f"got {len(fact.args)}")
        return None
    args = []
    ok = True
    for value, type_name in zip(fact.args, pred.args):
        if type_name in VALUE_TYPES:
            try:
                args.append(value_label(value, type_name))
            except (TypeError, ValueError):
                issues.append(f"stage {stage}: {fact.predicate} needs a {type_name}, got "
                              f"{value!r}")
                ok = False
            continue
        name = str(value).lower()
        if name not in objects:
            issues.append(f"stage {stage}: unknown object {value!r} in {fact.predicate}")
            ok = False
        elif not domain.is_subtype(objects[name], type_name):
            issues.append(f"stage {stage}: {name} is a {objects[name]}, {fact.predicate} needs "
                          f"a {type_name}")
            ok = False
        else:
            args.append(name)
    if not ok:
        return None
    return FactLiteral(Atom(pred.name, tuple(args)), positive=not fact.negated)


def spec_to_json(spec: GoalSpec) -> dict[str, Any]:
    """A GoalSpec as the reply JSON (the inverse of parse_goal_json)."""
    return {
        "status": spec.status.value,
        "stages": [[{"predicate": lit.atom.predicate, "args": list(lit.atom.args),
                     "negated": not lit.positive} for lit in stage] for stage in spec.stages],
        "bindings": [{"mention": m, "object": o} for m, o in spec.bindings.items()],
        "ambiguous": [a.to_json() for a in spec.ambiguous],
        "values": [{"capability": c, "parameter": p, "value": v}
                   for c, params in spec.values.items() for p, v in params.items()],
        "reason": spec.reason,
    }
