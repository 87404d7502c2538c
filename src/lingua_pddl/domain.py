# SPDX-License-Identifier: MIT
"""The domain model: types, predicates, capabilities and their parameters (frozen records).

A capability is what a robot declares; it compiles to one PDDL action schema. Its parameters are
either objects the planner chooses (`location_name: location`), values passed to the robot
(`speed: float in [0.1, 1.0] = 0.5`), or planning-only objects the robot's own action does not take
(the location it leaves). Every rule that makes a domain well formed is checked here, when the
domain is built, so that a bad file fails with the capability, the field and the fix.
"""

from __future__ import annotations

import dataclasses
import difflib
import functools
from collections.abc import Callable, Iterable, Mapping
from functools import cached_property
from typing import TYPE_CHECKING, Annotated, Any

from lingua_pddl.errors import CapabilityError
from lingua_pddl.facts import Atom, Equality, parse_atom, parse_condition, parse_literal
from lingua_pddl.names import check_name
from lingua_pddl.records import Before, Bound, Record

if TYPE_CHECKING:
    from lingua_pddl.formulas import Cost, DerivedRule, Effect, Formula, FunctionDef

ROOT_TYPE = "object"

# PDDL beyond the conjunctive fragment (formulas.py) is imported where a domain uses it: a robot
# domain read from the cache never does, and the module's classes were a tenth of a cold start.
# The field annotations that name its types are bound when pydantic first reads them (records).
LAZY_ANNOTATIONS = dict.fromkeys(("Cost", "DerivedRule", "Effect", "Formula", "FunctionDef"),
                                 "lingua_pddl.formulas")

# Types of values passed to the robot; "string" is read as "text".
VALUE_TYPES = frozenset({"text", "int", "float", "bool"})
_VALUE_ALIASES = {"string": "text", "str": "text", "integer": "int", "number": "float",
                  "double": "float", "boolean": "bool"}

ArgValue = str | int | float | bool


def canonical_value_type(name: str) -> str:
    """Return the canonical spelling of a value type ("string" -> "text"), or `name` unchanged."""
    return _VALUE_ALIASES.get(name, name) if isinstance(name, str) else name


def shape_checked(read: Callable[[Any, Any], Any]) -> Callable[[Any, Any], Any]:
    """Make a wrong-shaped value in a `mode="before"` reader a ValueError, not a TypeError.

    A list where a name belongs or a number where a list belongs then gets pydantic's report
    with its location.
    """
    @functools.wraps(read)
    def checked(cls: Any, data: Any) -> Any:
        try:
            return read(cls, data)
        except (TypeError, AttributeError, KeyError) as e:
            raise ValueError(f"a value has the wrong shape ({e})") from None
    return checked


def value_label(value: ArgValue, value_type: str) -> str:
    """Return the canonical text of a value in facts (10.0 -> "10", True -> "true")."""
    if value_type == "bool":
        return "true" if value is True or str(value).lower() == "true" else "false"
    if value_type in ("int", "float"):
        number = float(value)
        return str(int(number)) if number.is_integer() else repr(number)
    return str(value)


def _as_tuple(value: Any) -> Any:
    if value is None:
        return ()
    if isinstance(value, str):
        return (value,)
    if isinstance(value, list | tuple | set | frozenset):
        return tuple(value)
    return value  # pydantic reports it: "Input should be a valid tuple"


Strings = Annotated[tuple[str, ...], Before(_as_tuple)]


def named_entries(mapping: Mapping[str, Any], key: str) -> tuple[dict[str, Any], ...]:
    """Read the file shorthand `{name: value}` or `{name: {fields}}` into a list of entries.

    `{table: location}` becomes `({"name": "table", key: "location"},)`.
    """
    return tuple({"name": k, key: v} if isinstance(v, str) else {"name": k, **(v or {})}
                 for k, v in mapping.items())


# The form of every class of the model: a frozen record (records.py) checked when built from
# data, plain to read and to unpickle, so that a run that reads its domain from the cache
# (loading.py) never imports pydantic.
record = dataclasses.dataclass(frozen=True, kw_only=True, init=False)


@record
class TypeDef(Record):
    """An object type with its explicit parent (`object` at the root)."""

    name: str
    parent: str = ROOT_TYPE
    description: str = ""


@record
class Predicate(Record):
    """A predicate with the types of its arguments; zero arity is a state token."""

    name: str
    args: Strings = ()
    description: str = ""

    @classmethod
    @shape_checked
    def _before(cls, data: Any) -> Any:
        if isinstance(data, dict) and "args" in data:
            args = data["args"]
            if isinstance(args, Mapping):  # {who: item, where: location} keeps only the types
                data = {**data, "args": tuple(args.values())}
        if isinstance(data, dict) and "args" in data:
            data = {**data, "args": tuple(canonical_value_type(a) for a in _as_tuple(data["args"]))}
        return data


@record
class Param(Record):
    """A capability parameter: an object of a type, a value for the robot, or planning-only."""

    name: str
    type: str
    planning_only: bool = False
    description: str = ""
    default: ArgValue | None = None
    choices: tuple[ArgValue, ...] | None = None
    min: float | None = None
    max: float | None = None
    exclusive_min: bool = False
    exclusive_max: bool = False

    @classmethod
    @shape_checked
    def _before(cls, data: Any) -> Any:
        if isinstance(data, dict):
            data = dict(data)
            data.pop("required", None)  # the predecessor's flag: a default means optional
            if "type" in data and isinstance(data["type"], str):
                data["type"] = canonical_value_type(data["type"])
            if "enum" in data:
                data["choices"] = data.pop("enum")
        return data

    @property
    def is_value(self) -> bool:
        """True for values passed to the robot (text, int, float, bool)."""
        return self.type in VALUE_TYPES

    def check_value(self, value: object) -> ArgValue:
        """Return `value` converted to this parameter's value type.

        Raises:
            CapabilityError: when the value has the wrong type, is out of range or not a choice.
        """
        converted: ArgValue
        try:
            if self.type == "bool":
                if isinstance(value, bool):
                    converted = value
                elif str(value).lower() in ("true", "false"):
                    converted = str(value).lower() == "true"
                else:
                    raise ValueError(value)
            elif self.type == "int":
                if isinstance(value, bool) or float(str(value)) != int(float(str(value))):
                    raise ValueError(value)
                converted = int(float(str(value)))
            elif self.type == "float":
                if isinstance(value, bool):
                    raise ValueError(value)
                converted = float(str(value))
            else:
                if not isinstance(value, (str, int, float)) or isinstance(value, bool):
                    raise ValueError(value)
                converted = str(value)
        except ValueError:
            raise CapabilityError(f"parameter {self.name!r} needs a {self.type}, got {value!r}",
                                  item=self.name) from None
        if isinstance(converted, float) and converted != converted:
            raise CapabilityError(f"parameter {self.name!r} got NaN", item=self.name)
        if self.choices is not None and converted not in self.choices:
            choices = "|".join(str(c) for c in self.choices)
            raise CapabilityError(f"parameter {self.name!r} must be one of {choices}, "
                                  f"got {converted!r}", item=self.name)
        if isinstance(converted, (int, float)) and not isinstance(converted, bool):
            low_bad = self.min is not None and (
                converted <= self.min if self.exclusive_min else converted < self.min)
            high_bad = self.max is not None and (
                converted >= self.max if self.exclusive_max else converted > self.max)
            if low_bad or high_bad:
                raise CapabilityError(f"parameter {self.name!r} must be in {self.range_text()}, "
                                      f"got {converted!r}", item=self.name)
        return converted

    def range_text(self) -> str:
        """The range as interval text, e.g. "[0.1, 1.0]" or "(0, 3600]"; "" when unbounded."""
        if self.min is None and self.max is None:
            return ""
        low = "-inf" if self.min is None else f"{self.min:g}"
        high = "inf" if self.max is None else f"{self.max:g}"
        opening = "(" if self.exclusive_min else "["
        closing = ")" if self.exclusive_max else "]"
        return f"{opening}{low}, {high}{closing}"


def _pairs(value: Any) -> Any:
    if isinstance(value, Mapping):
        return tuple((str(k), str(v)) for k, v in value.items())
    return value


# A mapping kept as pairs in declaration order, so that a frozen domain stays hashable.
Pairs = Annotated[tuple[tuple[str, str], ...], Before(_pairs)]


@record
class FieldMap(Record):
    """Where one argument goes in a goal or request: a field path, and optional enum codes.

    `codes` maps argument values to the integers an enum-like field expects (`{left: 0,
    right: 1}`, waypoint ids); without codes the value is written as it is.
    """

    arg: str
    field: str
    codes: tuple[tuple[str, int], ...] = ()

    def code_of(self, value: object) -> int | None:
        """The code for `value`, or None when it has none."""
        return next((c for v, c in self.codes if v == str(value)), None)

    def value_of(self, code: int) -> str | None:
        """The value whose code is `code`, or None."""
        return next((v for v, c in self.codes if c == code), None)


def _field_maps(value: Any) -> Any:
    if not isinstance(value, Mapping):
        return value
    out = []
    for arg, target in value.items():
        if isinstance(target, Mapping):
            codes = target.get("codes") or {}
            out.append({"arg": str(arg), "field": target.get("field", ""),
                        "codes": tuple(codes.items()) if isinstance(codes, Mapping) else codes})
        else:
            out.append({"arg": str(arg), "field": target})
    return tuple(out)

# Keys of `Invocation.result`: where the robot's answer says success, the facts it saw, an error.
RESULT_KEYS = ("success", "facts", "error")
# A `goal` key that sends every robot argument as one JSON object in a string field.
ALL_ARGS = "*"


@record
class Invocation(Record):
    """How the robot runs a capability: a ROS 2 action or service, or a Python callable.

    For ROS 2, `interface` is the type (`nav2_msgs/action/NavigateToPose`, `std_srvs/srv/Trigger`),
    `goal` maps step arguments to goal or request fields (dotted paths, or `{field: path, codes:
    {value: int}}` for enum-like integer fields; `"*"` puts every robot argument as JSON in one
    string field), `result` maps `success`, `facts` and `error` to result
    or response fields, and `feedback` names the feedback field reported as progress.
    """

    ros_action: str | None = None
    ros_service: str | None = None
    interface: str | None = None  # e.g. "nav2_msgs/action/NavigateToPose"
    goal: Annotated[tuple[FieldMap, ...], Before(_field_maps)] = ()
    result: Pairs = ()  # (success|facts|error, field path)
    feedback: str | None = None
    python: str | None = None  # "package.module:function"
    timeout: Annotated[float | None, Bound(gt=0)] = None

    @classmethod
    @shape_checked
    def _before(cls, data: Any) -> Any:
        if isinstance(data, dict):  # services speak of requests and responses
            data = dict(data)
            if "request" in data:
                data["goal"] = data.pop("request")
            if "response" in data:
                data["result"] = data.pop("response")
        return data

    @property
    def ros_target(self) -> str | None:
        """The action or service name, whichever is declared."""
        return self.ros_action or self.ros_service


def _split_conditions(items: Iterable[Any], field: str, cap: str) -> tuple[
        list[Atom], list[Atom], list[Equality]]:
    positive: list[Atom] = []
    negative: list[Atom] = []
    equalities: list[Equality] = []
    for item in items:
        if not isinstance(item, str):
            raise CapabilityError(f"capability {cap!r} field {field!r}: expected a fact string, "
                                  f"got {item!r}", fix='write e.g. "robot_at(location_name)"')
        try:
            cond = parse_condition(item) if field == "preconditions" else parse_literal(item)
        except CapabilityError as e:
            raise CapabilityError(f"capability {cap!r} field {field!r}: {e.detail}",
                                  fix=e.fix) from None
        if isinstance(cond, Equality):
            equalities.append(cond)
        elif cond.positive:
            positive.append(cond.atom)
        else:
            negative.append(cond.atom)
    return positive, negative, equalities


def _atoms(value: Any) -> Any:
    return tuple(parse_atom(v) if isinstance(v, str) else v for v in _as_tuple(value))


Atoms = Annotated[tuple[Atom, ...], Before(_atoms)]


@record
class Capability(Record):
    """What a robot declares it can do; compiles to one PDDL action schema.

    In files, `preconditions` and `effects` are lists of fact strings: `not p(x)` is a negative
    precondition or a delete effect, `a != b` an inequality between parameters.
    """

    name: str
    description: str = ""
    parameters: tuple[Param, ...] = ()
    preconditions: Atoms = ()
    negative_preconditions: Atoms = ()
    add_effects: Atoms = ()
    delete_effects: Atoms = ()
    equalities: tuple[Equality, ...] = ()
    cost: Annotated[float, Bound(ge=0)] = 1
    tags: Strings = ()
    invoke: Invocation | None = None
    phrases: Strings = ()
    requires_confirmation: bool = False
    # PDDL beyond the conjunctive fragment (never in robot files): a precondition formula that
    # must hold besides the literals above, conditional or universal effects applied besides
    # the plain ones, and a cost expression that replaces `cost`.
    condition: Formula | None = None
    conditional_effects: tuple[Effect, ...] = ()
    cost_expr: Cost | None = None

    @classmethod
    @shape_checked
    def _before(cls, data: Any) -> Any:
        if not isinstance(data, dict):
            return data
        data = dict(data)
        name = str(data.get("name", "?"))
        params = data.get("parameters")
        if isinstance(params, Mapping):  # {location_name: location, speed: {type: float, ...}}
            data["parameters"] = named_entries(params, "type")
        if "postconditions" in data:  # the predecessor's name for add effects
            data.setdefault("effects", [])
            data["effects"] = [*data["effects"], *data.pop("postconditions")]
        for key in ("ros_action", "ros_service"):  # the predecessor's flat invocation fields
            if key in data:
                target = data.pop(key)
                if target:
                    data["invoke"] = {**(data.get("invoke") or {}), key: target}
        data.pop("metadata", None)
        pre = data.get("preconditions", ())
        if any(isinstance(p, str) for p in _as_tuple(pre)):
            pos, neg, eqs = _split_conditions(_as_tuple(pre), "preconditions", name)
            data["preconditions"] = tuple(pos)
            data["negative_preconditions"] = (*_atoms(data.get("negative_preconditions")), *neg)
            data["equalities"] = (*data.get("equalities", ()), *eqs)
        if "effects" in data:
            adds, dels, _ = _split_conditions(_as_tuple(data.pop("effects")), "effects", name)
            data["add_effects"] = (*_atoms(data.get("add_effects")), *adds)
            data["delete_effects"] = (*_atoms(data.get("delete_effects")), *dels)
        return data

    def param(self, name: str) -> Param | None:
        """Return the parameter called `name`, or None."""
        return next((p for p in self.parameters if p.name == name), None)

    @property
    def is_conjunctive(self) -> bool:
        """True when only literals, equalities and a constant cost are used."""
        return self.condition is None and not self.conditional_effects and self.cost_expr is None

    def step_cost(self, binding: Mapping[str, str]) -> float:
        """The cost of this capability under `binding` (inf when a cost term has no value)."""
        if self.cost_expr is None:
            return self.cost
        value = self.cost_expr.value(binding)
        return float("inf") if value is None else value

    def atoms(self) -> Iterable[tuple[str, Atom]]:
        """Yield (field, atom) for every precondition and effect atom."""
        for field in ("preconditions", "negative_preconditions", "add_effects", "delete_effects"):
            for atom in getattr(self, field):
                yield field, atom

    def used_names(self) -> frozenset[str]:
        """Names that occur as arguments of atoms or in equalities."""
        used = {a for _, atom in self.atoms() for a in atom.args}
        used |= {n for e in self.equalities for n in (e.left, e.right)}
        return frozenset(used)

    def pddl_parameters(self) -> tuple[Param, ...]:
        """Parameters of the PDDL action: objects, planning-only objects, and values in atoms."""
        used = self.used_names()
        return tuple(p for p in self.parameters if not p.is_value or p.name in used)

    def robot_parameters(self) -> tuple[Param, ...]:
        """Parameters sent to the robot (everything but planning-only ones)."""
        return tuple(p for p in self.parameters if not p.planning_only)

    def signature(self) -> str:
        """A compact one-line signature: `name(param: type [range] = default, ...)`."""
        parts = []
        for p in self.robot_parameters():
            text = f"{p.name}: {p.type}"
            if p.choices is not None:
                text = f"{p.name}: {'|'.join(str(c) for c in p.choices)}"
            if p.range_text():
                text += f" {p.range_text()}"
            if p.default is not None:
                text += f" = {p.default}"
            parts.append(text)
        return f"{self.name}({', '.join(parts)})"


@record
class Constant(Record):
    """An object the domain itself names (`home` in `return_to_home`)."""

    name: str
    type: str


@record
class Domain(Record):
    """Types, predicates, constants and capabilities: a robot's vocabulary."""

    name: str
    description: str = ""
    types: tuple[TypeDef, ...] = ()
    predicates: tuple[Predicate, ...] = ()
    constants: tuple[Constant, ...] = ()
    capabilities: tuple[Capability, ...] = ()
    # Read from PDDL, which allows unused parameters and actions without effects.
    from_pddl: bool = False
    # Numeric functions (static: their values are given by a problem) and derived predicates.
    functions: tuple[FunctionDef, ...] = ()
    derived: tuple[DerivedRule, ...] = ()

    @classmethod
    @shape_checked
    def _before(cls, data: Any) -> Any:
        if not isinstance(data, dict):
            return data
        data = dict(data)
        data.pop("world", None)
        data.pop("codes", None)  # a place for YAML anchors of enum codes (see humanoid.yaml)
        types = data.get("types")
        if isinstance(types, Mapping):  # {location: object, item: object}
            data["types"] = named_entries(types, "parent")
        elif isinstance(types, (list, tuple)):
            data["types"] = tuple({"name": t} if isinstance(t, str) else t for t in types)
        preds = data.get("predicates")
        if isinstance(preds, Mapping):  # {robot_at: [location], arm_is_free: []}
            data["predicates"] = tuple(
                {"name": k, **v} if isinstance(v, Mapping) else {"name": k, "args": v or ()}
                for k, v in preds.items())
        elif isinstance(preds, (list, tuple)):
            data["predicates"] = tuple(_predicate_entry(p) for p in preds)
        consts = data.get("constants")
        if isinstance(consts, Mapping):
            data["constants"] = named_entries(consts, "type")
        return data

    @classmethod
    def _after(cls, domain: Domain) -> Domain:
        check_domain(domain)
        return domain

    # -- lookups -------------------------------------------------------------------------------

    def predicate(self, name: str) -> Predicate | None:
        """Return the predicate called `name`, or None."""
        return _by_name(self, "predicates").get(name)

    def capability(self, name: str) -> Capability | None:
        """Return the capability called `name`, or None."""
        return _by_name(self, "capabilities").get(name)

    @property
    def is_conjunctive(self) -> bool:
        """True when nothing beyond the conjunctive fragment with constant costs is used.

        The fragment is STRIPS with negative preconditions and equality: no precondition
        formulas, conditional effects, cost expressions or derived predicates. Computed once
        per capability tuple, so it is cheap to ask.
        """
        cached = self.__dict__.get("_conjunctive")
        if cached is not None and cached[0] is self.capabilities and cached[1] is self.derived:
            return bool(cached[2])
        value = not self.derived and all(c.is_conjunctive for c in self.capabilities)
        self.__dict__["_conjunctive"] = (self.capabilities, self.derived, value)
        return value

    def parent_of(self) -> dict[str, str]:
        """Map each declared type to its parent."""
        return {t.name: t.parent for t in self.types}

    @cached_property
    def _ancestry(self) -> dict[str, tuple[str, ...]]:
        # type -> the type and its ancestors; computed once (domains are immutable).
        parents = self.parent_of()
        out: dict[str, tuple[str, ...]] = {}
        for name in [*parents, ROOT_TYPE, *VALUE_TYPES]:
            chain = [name]
            while chain[-1] in parents and parents[chain[-1]] not in chain:
                chain.append(parents[chain[-1]])
            if chain[-1] != ROOT_TYPE and name not in VALUE_TYPES:
                chain.append(ROOT_TYPE)
            out[name] = tuple(chain)
        return out

    def ancestors(self, type_name: str) -> list[str]:
        """Return `type_name` and its ancestors up to `object` (value types: just themselves)."""
        known = self._ancestry.get(type_name)
        if known is not None:
            return list(known)
        return [type_name] if type_name == ROOT_TYPE else [type_name, ROOT_TYPE]

    def is_subtype(self, sub: str, sup: str) -> bool:
        """True when `sub` is `sup` or one of its descendants."""
        known = self._ancestry.get(sub)
        if known is not None:
            return sup in known
        return sup in (sub, ROOT_TYPE)

    def restricted(self, tags: Iterable[str], match_all: bool = False) -> Domain:
        """Return this domain with only the capabilities carrying any (or all) of `tags`."""
        wanted = set(tags)
        keep = tuple(c for c in self.capabilities
                     if (wanted <= set(c.tags) if match_all else wanted & set(c.tags)))
        return self.model_copy(update={"capabilities": keep})

    def with_capabilities(self, capabilities: Iterable[Capability]) -> Domain:
        """Return a checked copy with `capabilities` instead of this domain's.

        Raises:
            CapabilityError: when a capability does not fit the domain.
        """
        return build_domain(name=self.name, description=self.description, types=self.types,
                            predicates=self.predicates, constants=self.constants,
                            capabilities=tuple(capabilities), from_pddl=self.from_pddl,
                            functions=self.functions, derived=self.derived)


def _by_name(domain: Domain, field: str) -> dict[str, Any]:
    """Name -> item of a domain's `predicates` or `capabilities` (the first of a name).

    Built on first use and kept in the instance, beside the tuple it indexes (a `model_copy`
    starts without it); an index whose tuple is no longer the field's is rebuilt.
    """
    items = getattr(domain, field)
    key = f"_index_{field}"
    cached = domain.__dict__.get(key)
    if cached is None or cached[0] is not items:
        index: dict[str, Any] = {}
        for item in items:
            index.setdefault(item.name, item)
        cached = (items, index)
        domain.__dict__[key] = cached
    return cached[1]


def build_domain(**data: Any) -> Domain:
    """Build a Domain, reporting the first problem as a CapabilityError (not pydantic's error).

    Raises:
        CapabilityError: naming the item, the field and the fix.
    """
    try:
        return Domain(**data)
    except CapabilityError:
        raise
    except ValueError as e:  # pydantic.ValidationError wraps the CapabilityError raised inside
        raise CapabilityError(first_error_message(e, data)) from None


def _predicate_entry(entry: Any) -> Any:
    if isinstance(entry, str):  # "robot_at(location)" or "arm_is_free"
        atom = parse_atom(entry)
        return {"name": atom.predicate, "args": atom.args}
    return entry


def _suggest(name: str, options: Iterable[str]) -> str:
    close = difflib.get_close_matches(name, list(options), n=1)
    return f" (did you mean {close[0]!r}?)" if close else ""


def check_domain(domain: Domain) -> None:
    """Check every rule that makes a domain well formed.

    Raises:
        CapabilityError: naming the first bad item, its field and the fix.
    """
    check_name(domain.name, "domain", reserved_ok=domain.from_pddl)
    parents: dict[str, str] = {}
    for t in domain.types:
        check_name(t.name, "type", reserved_ok=domain.from_pddl)
        if t.name == ROOT_TYPE:
            raise CapabilityError("type 'object' is the root type and needs no declaration",
                                  fix="remove it from types")
        if t.name in parents:
            raise CapabilityError(f"type {t.name!r} is declared twice", fix="keep one declaration")
        if t.name in VALUE_TYPES:
            raise CapabilityError(f"type {t.name!r} is a value type",
                                  fix="value types (text, int, float, bool) need no declaration")
        parents[t.name] = t.parent
    for t in domain.types:
        if t.parent != ROOT_TYPE and t.parent not in parents:
            raise CapabilityError(f"type {t.name!r} has unknown parent {t.parent!r}"
                                  f"{_suggest(t.parent, parents)}",
                                  fix=f"declare type {t.parent!r} or use 'object'")
        seen = [t.name]
        current = t.parent
        while current in parents:
            if current in seen:
                cycle = " -> ".join([*seen[seen.index(current):], current])
                raise CapabilityError(f"type cycle {cycle}",
                                      fix="give one of these types the parent 'object'")
            seen.append(current)
            current = parents[current]
    known_types = set(parents) | {ROOT_TYPE}

    def check_type(name: str, where: str) -> None:
        if name not in known_types and name not in VALUE_TYPES:
            raise CapabilityError(f"{where}: unknown type {name!r}"
                                  f"{_suggest(name, known_types | VALUE_TYPES)}",
                                  fix="declare it under types, or use text, int, float or bool")

    predicates: dict[str, Predicate] = {}
    for p in domain.predicates:
        check_name(p.name, "predicate", reserved_ok=domain.from_pddl)
        if p.name in predicates:
            raise CapabilityError(f"predicate {p.name!r} is declared twice",
                                  fix="keep one declaration")
        for arg_type in p.args:
            check_type(arg_type, f"predicate {p.name!r}")
        predicates[p.name] = p
    constants: dict[str, str] = {}
    for c in domain.constants:
        check_name(c.name, "constant", reserved_ok=domain.from_pddl)
        check_type(c.type, f"constant {c.name!r}")
        if c.name in constants:
            raise CapabilityError(f"constant {c.name!r} is declared twice",
                                  fix="keep one declaration")
        constants[c.name] = c.type
    seen_caps: set[str] = set()
    for cap in domain.capabilities:
        check_name(cap.name, "capability", reserved_ok=domain.from_pddl)
        if cap.name in seen_caps:
            raise CapabilityError(f"capability {cap.name!r} is declared twice",
                                  fix="rename one, or use update to replace it")
        seen_caps.add(cap.name)
        _check_capability(domain, cap, predicates, constants, check_type)
    if domain.derived:
        check_derived(domain, predicates, constants)


def _check_capability(domain: Domain, cap: Capability, predicates: Mapping[str, Predicate],
                      constants: Mapping[str, str], check_type: Any) -> None:
    where = f"capability {cap.name!r}"
    params: dict[str, Param] = {}
    for p in cap.parameters:
        check_name(p.name, f"{where} parameter", reserved_ok=domain.from_pddl)
        if p.name in params:
            raise CapabilityError(f"{where} field 'parameters': duplicate parameter {p.name!r}",
                                  fix="give each parameter its own name")
        if p.name in constants:
            raise CapabilityError(f"{where} parameter {p.name!r} has the name of a constant",
                                  fix="rename the parameter")
        check_type(p.type, f"{where} parameter {p.name!r}")
        if p.planning_only and p.is_value:
            raise CapabilityError(f"{where} parameter {p.name!r}: a planning-only parameter "
                                  "must be an object", fix="give it an object type")
        if not p.is_value and (p.default is not None or p.choices is not None
                               or p.min is not None or p.max is not None):
            raise CapabilityError(f"{where} parameter {p.name!r}: default, choices and range "
                                  "apply to values only", fix="the planner chooses objects")
        if p.default is not None:
            try:
                p.check_value(p.default)
            except CapabilityError as e:
                raise CapabilityError(f"{where} default: {e.detail}",
                                      fix="make the default a valid value") from None
        params[p.name] = p

    def arg_type(arg: str) -> str | None:
        if arg in params:
            return params[arg].type
        return constants.get(arg)

    if not cap.add_effects and not cap.delete_effects and not domain.from_pddl:
        raise CapabilityError(f"{where} has no effects",
                              fix="add an effect fact so that a goal can ask for it, e.g. waved")
    for model_field, atom in cap.atoms():
        # Files write "preconditions" and "effects"; the model splits them by sign.
        field = "effects" if model_field.endswith("effects") else "preconditions"
        pred = predicates.get(atom.predicate)
        if pred is None:
            raise CapabilityError(f"{where} field {field!r}: undeclared predicate "
                                  f"{atom.predicate!r}{_suggest(atom.predicate, predicates)}",
                                  fix="declare it under predicates, or fix the name")
        if len(atom.args) != len(pred.args):
            raise CapabilityError(f"{where} field {field!r}: {atom} has {len(atom.args)} "
                                  f"argument(s), predicate {pred.name!r} takes {len(pred.args)}",
                                  fix=f"write {pred.name}({', '.join(pred.args)})")
        for arg, want in zip(atom.args, pred.args):
            got = arg_type(arg)
            if got is None:
                raise CapabilityError(f"{where} field {field!r}: {atom} names {arg!r}, which is "
                                      f"neither a parameter nor a constant"
                                      f"{_suggest(arg, list(params) + list(constants))}",
                                      fix="declare the parameter, or the constant in constants")
            related = (domain.is_subtype(got, want) or domain.is_subtype(want, got))
            # In PDDL every type is an object, values too (our STRIPS export's `lingua-same`).
            related = related or (domain.from_pddl and want == ROOT_TYPE)
            if not related:
                raise CapabilityError(f"{where} field {field!r}: argument {arg!r} of {atom} is a "
                                      f"{got}, predicate {pred.name!r} wants a {want}",
                                      fix="change the parameter's type or the predicate")
    for eq in cap.equalities:
        for side in (eq.left, eq.right):
            if arg_type(side) is None:
                raise CapabilityError(f"{where} field 'preconditions': {eq} names {side!r}, "
                                      "which is neither a parameter nor a constant",
                                      fix="compare parameters or constants")
    if not cap.is_conjunctive:
        _check_general(domain, cap, predicates, arg_type)
    if cap.invoke is not None:
        _check_invocation(cap, params)
    if domain.from_pddl:
        return
    used = cap.used_names()
    for p in cap.parameters:
        if p.name in used:
            continue
        if not p.is_value:
            raise CapabilityError(f"{where} field 'parameters': parameter {p.name!r} is unused",
                                  fix="use it in a precondition or effect, or remove it")
        if p.default is None:
            raise CapabilityError(f"{where} parameter {p.name!r} has no default and no fact "
                                  "mentions it, so nothing can choose its value",
                                  fix="give it a default, or use it in an effect")


def _check_formula(formula: Formula, where: str, predicates: Mapping[str, Predicate],
                   known: Callable[[str], str | None], check_type: Any) -> None:
    """Check a formula's atoms (declared, right arity) and names (bound, or constants)."""
    from lingua_pddl.formulas import Equals, Exists, Fact, Forall

    def visit(f: Formula, bound: frozenset[str]) -> None:
        if isinstance(f, Exists | Forall):
            for var, type_name in f.variables:
                check_type(type_name, f"{where} variable {var!r}")
            visit(f.body, bound | {v for v, _ in f.variables})
        elif isinstance(f, Fact):
            _check_atom_shape(f.atom, where, predicates)
            for name in f.atom.args:
                _check_known(name, bound, known, where, f)
        elif isinstance(f, Equals):
            for name in (f.left, f.right):
                _check_known(name, bound, known, where, f)
        else:
            for part in _direct_parts(f):
                visit(part, bound)

    visit(formula, frozenset())


def _direct_parts(f: Formula) -> tuple[Formula, ...]:
    from lingua_pddl.formulas import And, Imply, Not, Or

    if isinstance(f, And | Or):
        return f.parts
    if isinstance(f, Not):
        return (f.body,)
    if isinstance(f, Imply):
        return (f.left, f.right)
    return ()


def _check_known(name: str, bound: frozenset[str], known: Callable[[str], str | None],
                 where: str, f: Formula) -> None:
    if name not in bound and known(name) is None:
        raise CapabilityError(f"{where}: {f} names {name!r}, which is neither a variable nor "
                              "a constant", fix="declare the variable, or the constant")


def _check_atom_shape(atom: Atom, where: str, predicates: Mapping[str, Predicate]) -> None:
    pred = predicates.get(atom.predicate)
    if pred is None:
        raise CapabilityError(f"{where}: undeclared predicate {atom.predicate!r}"
                              f"{_suggest(atom.predicate, predicates)}",
                              fix="declare it under predicates, or fix the name")
    if len(atom.args) != len(pred.args):
        raise CapabilityError(f"{where}: {atom} has {len(atom.args)} argument(s), predicate "
                              f"{pred.name!r} takes {len(pred.args)}",
                              fix=f"write {pred.name}({', '.join(pred.args)})")


def _type_check(domain: Domain) -> Callable[[str, str], None]:
    """A check that a variable's type is declared (or a value type), for formulas and rules."""
    known_types = {t.name for t in domain.types} | {ROOT_TYPE} | VALUE_TYPES

    def check_type(name: str, what: str) -> None:
        if name not in known_types:
            raise CapabilityError(f"{what}: unknown type {name!r}", fix="declare it under types")

    return check_type


def _check_general(domain: Domain, cap: Capability, predicates: Mapping[str, Predicate],
                   arg_type: Callable[[str], str | None]) -> None:
    """Check the formula, conditional effects and cost expression of a PDDL capability."""
    from lingua_pddl.formulas import Fact

    where = f"capability {cap.name!r}"
    check_type = _type_check(domain)

    if cap.condition is not None:
        _check_formula(cap.condition, f"{where} field 'preconditions'", predicates, arg_type,
                       check_type)
    derived = {r.head.predicate for r in domain.derived}
    for effect in cap.conditional_effects:
        bound = {v: t for v, t in effect.variables}
        for var, type_name in effect.variables:
            check_type(type_name, f"{where} effect variable {var!r}")

        def known(name: str, bound: Mapping[str, str] = bound) -> str | None:
            return bound.get(name) or arg_type(name)

        if effect.condition is not None:
            _check_formula(effect.condition, f"{where} field 'effects'", predicates, known,
                           check_type)
        for atom in (*effect.add, *effect.delete):
            _check_formula(Fact(atom), f"{where} field 'effects'", predicates, known, check_type)
            if atom.predicate in derived:
                raise CapabilityError(f"{where} field 'effects': {atom} changes a derived "
                                      "predicate", fix="derived predicates are never effects")
    if cap.cost_expr is not None:
        functions = {f.name: f for f in domain.functions}
        for term in cap.cost_expr.terms:
            function = functions.get(term.predicate)
            if function is None or len(function.args) != len(term.args):
                raise CapabilityError(f"{where} cost: {term} is not a declared function of "
                                      f"{len(term.args)} argument(s)",
                                      fix="declare it under :functions")
            for name in term.args:
                if arg_type(name) is None:
                    raise CapabilityError(f"{where} cost: {term} names {name!r}, which is "
                                          "neither a parameter nor a constant",
                                          fix="use the action's parameters")


def check_derived(domain: Domain, predicates: Mapping[str, Predicate],
                  constants: Mapping[str, str]) -> None:
    """Check derived-predicate rules: a declared head over distinct variables, a good body.

    Raises:
        CapabilityError: naming the rule and the fix.
    """
    check_type = _type_check(domain)

    for rule in domain.derived:
        where = f"derived predicate {rule.head.predicate!r}"
        _check_atom_shape(rule.head, where, predicates)
        variables = {v: t for v, t in rule.variables}
        if tuple(rule.head.args) != tuple(variables) or len(variables) != len(rule.variables):
            raise CapabilityError(f"{where}: the head's arguments must be distinct variables",
                                  fix="write (:derived (p ?x ?y) ...)")

        def known(name: str, variables: Mapping[str, str] = variables) -> str | None:
            return variables.get(name) or constants.get(name)

        _check_formula(rule.body, where, predicates, known, check_type)
    for cap in domain.capabilities:
        for atom in cap.add_effects + cap.delete_effects:
            if any(r.head.predicate == atom.predicate for r in domain.derived):
                raise CapabilityError(f"capability {cap.name!r} field 'effects': {atom} changes "
                                      "a derived predicate",
                                      fix="derived predicates are never effects")


def _check_invocation(cap: Capability, params: Mapping[str, Param]) -> None:
    inv = cap.invoke
    assert inv is not None
    where = f"capability {cap.name!r} field 'invoke'"
    if inv.ros_action and inv.ros_service:
        raise CapabilityError(f"{where}: both ros_action and ros_service are given",
                              fix="a capability is one action or one service")
    if inv.interface is not None:
        parts = inv.interface.split("/")
        kind = "action" if inv.ros_action else "srv" if inv.ros_service else None
        if len(parts) != 3 or not all(parts) or parts[1] not in ("action", "srv"):
            raise CapabilityError(f"{where}: interface {inv.interface!r} is not a ROS 2 type "
                                  "name", fix="write package/action/Name or package/srv/Name")
        if kind is None:
            raise CapabilityError(f"{where}: an interface without ros_action or ros_service",
                                  fix="name the action or service the interface belongs to")
        if parts[1] != kind:
            what = "an action" if kind == "action" else "a service"
            raise CapabilityError(f"{where}: interface {inv.interface!r} is not {what} type",
                                  fix=f"use a package/{kind}/Name type")
    if (inv.goal or inv.result or inv.feedback) and inv.interface is None:
        raise CapabilityError(f"{where}: goal/result fields without an interface type",
                              fix="add interface: package/action/Name")
    robot = {p.name for p in params.values() if not p.planning_only}
    for entry in inv.goal:
        arg, path = entry.arg, entry.field
        if entry.codes and arg == ALL_ARGS:
            raise CapabilityError(f"{where} goal: '*' cannot have codes",
                                  fix="give codes to single arguments")
        param = params.get(arg)
        if param is not None and param.choices is not None and entry.codes:
            missing = [str(c) for c in param.choices if entry.code_of(c) is None]
            if missing:
                raise CapabilityError(f"{where} goal {arg}: no code for {', '.join(missing)}",
                                      fix="give every choice a code")
        if arg != ALL_ARGS and arg not in robot:
            raise CapabilityError(f"{where} goal: {arg!r} is not a parameter sent to the robot"
                                  f"{_suggest(arg, robot)}",
                                  fix=f"map parameters ({', '.join(sorted(robot)) or 'none'}) "
                                  f"or {ALL_ARGS!r} to fields")
        if not path or any(not part.isidentifier() for part in path.split(".")):
            raise CapabilityError(f"{where} goal: {path!r} is not a field path",
                                  fix="write field or field.subfield")
    for key, path in inv.result:
        if key not in RESULT_KEYS:
            raise CapabilityError(f"{where} result: unknown key {key!r}",
                                  fix=f"use {', '.join(RESULT_KEYS)}")
        if not path or any(not part.isidentifier() for part in path.split(".")):
            raise CapabilityError(f"{where} result: {path!r} is not a field path",
                                  fix="write field or field.subfield")


_SINGULAR = {"predicates": "predicate", "capabilities": "capability", "types": "type",
             "constants": "constant", "parameters": "parameter", "objects": "object",
             "facts": "fact", "phrases": "phrase", "tags": "tag", "args": "argument"}
# Keys a file may use besides the model's own fields.
_FILE_KEYS = {"capability": ("effects", "postconditions", "ros_action", "ros_service",
                             "metadata"),
              "parameter": ("required", "enum")}


def _entries(node: Any, key: str) -> list[tuple[str | None, Any]]:
    """(name, value) of the entries under `key`, in the order the model sees them."""
    value = node.get(key) if isinstance(node, Mapping) else None
    if isinstance(value, Mapping):
        return [(str(k), v) for k, v in value.items()]
    if isinstance(value, (list, tuple)):
        return [(str(v.get("name")) if isinstance(v, Mapping) and "name" in v else
                 (v if isinstance(v, str) else None), v) for v in value]
    return []


# pydantic's error types for a key no field has (a record is a dataclass to pydantic).
_UNKNOWN_KEY = ("unexpected_keyword_argument", "extra_forbidden")


def _model_fields(kind: str) -> list[str]:
    model = {"capability": Capability, "parameter": Param, "predicate": Predicate,
             "type": TypeDef, "constant": Constant, "domain": Domain}.get(kind)
    if model is None:
        return []
    return [*model.field_names(), *_FILE_KEYS.get(kind, ())]


def describe_error(error: dict[str, Any], data: Any) -> str:
    """One line for a pydantic error, naming the item ("predicate 'on'") and the fix."""
    loc = list(error.get("loc", ()))
    parts: list[str] = []
    node: Any = data
    kind = "domain"
    i = 0
    while i < len(loc):
        key = loc[i]
        if isinstance(key, str) and key in _SINGULAR and i + 1 < len(loc) and \
                isinstance(loc[i + 1], int):
            entries = _entries(node, key)
            index = int(loc[i + 1])
            name, node = entries[index] if index < len(entries) else (None, None)
            kind = _SINGULAR[key]
            parts.append(f"{kind} {name!r}" if name and name != "None" else
                         f"{kind} {index + 1}")
            if isinstance(node, str) and kind in ("parameter",):
                node = {"type": node}
            i += 2
            continue
        if isinstance(key, str):
            if error.get("type") in _UNKNOWN_KEY and i == len(loc) - 1:
                close = difflib.get_close_matches(key, _model_fields(kind), n=1)
                hint = f" (did you mean {close[0]!r}?)" if close else ""
                where = " ".join(parts) or "the file"
                fields = ", ".join(f for f in _model_fields(kind) if not f.startswith(
                    ("negative_", "add_", "delete_", "equalities", "condition", "cost_expr",
                     "functions", "derived")))
                return f"{where}: unknown field {key!r}{hint} (fields: {fields})"
            parts.append(f"field {key!r}")
            node = node.get(key) if isinstance(node, Mapping) else None
        i += 1
    where = " ".join(parts)
    message = str(error.get("msg", "invalid")).removeprefix("Value error, ")
    given = error.get("input")
    fix = ""
    if error.get("type") == "string_type" and isinstance(given, (bool, int, float)):
        fix = f" (got {given!r}; quote it: \"{str(given).lower()}\")"
    elif error.get("type") == "string_type":
        fix = f" (got {_shape(given)}; write a name)"
    return f"{where + ': ' if where else ''}{message}{fix}"


def first_error_message(error: ValueError, data: Any = None) -> str:
    """One line for the first problem in a pydantic ValidationError (or any ValueError).

    With the `data` that was validated, the message names the item ("capability 'move'
    field 'effect'") instead of its position.
    """
    errors = getattr(error, "errors", None)
    if callable(errors):
        first = errors()[0]
        ctx = first.get("ctx") or {}
        inner = ctx.get("error")
        if isinstance(inner, CapabilityError):
            return str(inner)
        if data is not None:
            return describe_error(first, data)
        loc = ".".join(str(x) for x in first.get("loc", ()))
        message = str(first.get("msg", error)).removeprefix("Value error, ")
        return f"{loc + ': ' if loc else ''}{message}"
    return str(error)


def _shape(value: Any) -> str:
    if isinstance(value, Mapping):
        return "a mapping"
    if isinstance(value, list | tuple):
        return "a list"
    return "nothing" if value is None else type(value).__name__
