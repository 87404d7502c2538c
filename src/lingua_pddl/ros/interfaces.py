# SPDX-License-Identifier: MIT
"""ROS 2 interface types by name, and the declared mapping between steps and their fields.

`import_interface("nav2_msgs/action/NavigateToPose")` imports the generated Python class.
`fill_goal` writes a step's arguments into a goal or request (`invoke.goal`: argument -> field
path, with enum codes for integer fields; `"*"` -> all robot arguments as JSON in one string
field); `read_result` reads success,
observed facts and an error from a result or response (`invoke.result`). Fields are type-checked
by the generated setters; a mismatch is a one-line CapabilityError, never a wrong message.
"""

from __future__ import annotations

import importlib
import json
from collections.abc import Mapping
from typing import Any

from lingua_pddl.domain import ALL_ARGS, ArgValue, Capability
from lingua_pddl.errors import BackendUnavailableError, CapabilityError
from lingua_pddl.facts import Literal, parse_literal


def import_interface(name: str) -> Any:
    """The class of a ROS 2 type `package/kind/Name` (kind: msg, srv or action).

    Raises:
        CapabilityError: for a malformed name or a type the package does not have.
        BackendUnavailableError: when the package is not installed.
    """
    parts = name.split("/")
    if len(parts) != 3 or parts[1] not in ("msg", "srv", "action"):
        raise CapabilityError(f"interface {name!r} is not a ROS 2 type name",
                              fix="write package/action/Name, package/srv/Name or "
                              "package/msg/Name")
    package, kind, type_name = parts
    try:
        module = importlib.import_module(f"{package}.{kind}")
    except ImportError:
        pypi = "ros-" + package.replace("_", "-")
        raise BackendUnavailableError(f"ROS 2 interface package {package!r} is not installed",
                                      install=f"pip install {pypi}, or source its workspace"
                                      ) from None
    cls = getattr(module, type_name, None)
    if cls is None:
        raise CapabilityError(f"interface {name!r}: {package}.{kind} has no type {type_name!r}",
                              fix="check the type name")
    return cls


def _walk(message: Any, path: str, where: str) -> tuple[Any, str]:
    *parents, last = path.split(".")
    node = message
    for part in parents:
        if part not in node.get_fields_and_field_types():
            raise CapabilityError(f"{where}: {type(node).__name__} has no field {part!r}",
                                  fix=f"fields: {', '.join(node.get_fields_and_field_types())}")
        node = getattr(node, part)
    fields = node.get_fields_and_field_types()
    if last not in fields:
        raise CapabilityError(f"{where}: {type(node).__name__} has no field {last!r}",
                              fix=f"fields: {', '.join(fields)}")
    return node, last


def field_type(message: Any, path: str, where: str) -> str:
    """The ROS type of the field at `path` (`string`, `double`, `int32`, `sequence<string>`)."""
    node, last = _walk(message, path, where)
    return str(node.get_fields_and_field_types()[last])


def get_field(message: Any, path: str, where: str) -> Any:
    """The value at a dotted field path."""
    node, last = _walk(message, path, where)
    return getattr(node, last)


_INT_BITS = {"int8": 8, "int16": 16, "int32": 32, "int64": 64, "octet": 8, "char": 8}


def _converted(kind: str, value: Any) -> Any:
    """`value` as the field type wants it; ValueError (with the reason) when it does not fit.

    The generated setters check types only when ROS_PYTHON_CHECK_FIELDS is set, so this is
    what stops a wrong value from going out silently truncated or garbled.
    """
    if kind == "boolean":
        if not isinstance(value, bool):
            raise ValueError("not a bool")
        return value
    if kind == "string":
        if not isinstance(value, str):
            raise ValueError("not a string")
        return value
    if kind in ("float", "double"):
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ValueError("not a number")
        if value != value or value in (float("inf"), float("-inf")):
            raise ValueError("not finite")
        return float(value)
    unsigned = kind.startswith("uint") or kind in ("octet", "char")
    bits = _INT_BITS.get(kind.removeprefix("u"))
    if bits is not None:
        if isinstance(value, bool) or not isinstance(value, int):
            raise ValueError("not an integer")
        low, high = (0, 2 ** bits - 1) if unsigned else (-(2 ** (bits - 1)), 2 ** (bits - 1) - 1)
        if not low <= value <= high:
            raise ValueError(f"out of range [{low}, {high}]")
        return bytes([value]) if kind == "octet" else value
    if kind.startswith("sequence<string"):
        if not isinstance(value, (list, tuple)) or not all(isinstance(v, str) for v in value):
            raise ValueError("not a list of strings")
        return list(value)
    raise ValueError(f"fields of type {kind} are not supported")


def set_field(message: Any, path: str, value: Any, where: str) -> None:
    """Set the field at a dotted path, checking the value against the field's type and range.

    Raises:
        CapabilityError: when the value does not fit the field (type or range).
    """
    node, last = _walk(message, path, where)
    kind = str(node.get_fields_and_field_types()[last])
    try:
        setattr(node, last, _converted(kind, value))
    except (AssertionError, TypeError, ValueError) as e:
        detail = str(e).splitlines()[0] if str(e) else "does not fit"
        raise CapabilityError(f"{where}: field {path} ({kind}) cannot hold {value!r}: {detail}",
                              fix="map the argument to a field of its type") from None


def check_mapping(cap: Capability, goal_type: Any, result_type: Any,
                  feedback_type: Any | None) -> None:
    """Check that every mapped field exists (and has a usable type) before anything is sent.

    Raises:
        CapabilityError: naming the capability, the field and the fix.
    """
    inv = cap.invoke
    assert inv is not None
    where = f"capability {cap.name!r} invoke"
    goal = goal_type()
    for entry in inv.goal:
        kind = field_type(goal, entry.field, f"{where} goal {entry.arg}")
        if entry.arg == ALL_ARGS and kind != "string":
            raise CapabilityError(f"{where} goal: '*' needs a string field, {entry.field} is "
                                  f"{kind}", fix="map '*' to a string field")
        if entry.codes and "int" not in kind:
            raise CapabilityError(f"{where} goal {entry.arg}: codes need an integer field, "
                                  f"{entry.field} is {kind}", fix="map it to an integer field")
    result = result_type()
    for key, path in inv.result:
        kind = field_type(result, path, f"{where} result {key}")
        want = {"success": ("boolean",), "facts": ("string", "sequence<string>"),
                "error": ("string",)}[key]
        if kind not in want:
            raise CapabilityError(f"{where} result: {key} needs a {' or '.join(want)} field, "
                                  f"{path} is {kind}", fix="map it to a field of that type")
    if inv.feedback and feedback_type is not None:
        field_type(feedback_type(), inv.feedback, f"{where} feedback")


def fill_goal(cap: Capability, args: Mapping[str, ArgValue], goal: Any) -> Any:
    """Write the step's arguments into `goal` as the capability declares; return `goal`."""
    inv = cap.invoke
    assert inv is not None
    robot = {p.name for p in cap.robot_parameters()}
    where = f"capability {cap.name!r} goal"
    for entry in inv.goal:
        if entry.arg == ALL_ARGS:
            value: Any = json.dumps({k: v for k, v in args.items() if k in robot},
                                    sort_keys=True)
        elif entry.arg in args:
            value = args[entry.arg]
            if entry.codes:
                code = entry.code_of(value)
                if code is None:
                    raise CapabilityError(f"{where}: {entry.arg}={value} has no code for field "
                                          f"{entry.field}", fix=f"add {value}: N to its codes")
                value = code
        else:
            continue
        set_field(goal, entry.field, value, where)
    return goal


def read_goal(cap: Capability, goal: Any) -> dict[str, ArgValue]:
    """The arguments a goal or request carries (the robot side of `fill_goal`).

    Raises:
        CapabilityError: when the `"*"` field is not a JSON object.
    """
    inv = cap.invoke
    assert inv is not None
    out: dict[str, ArgValue] = {}
    for entry in inv.goal:
        arg, path = entry.arg, entry.field
        value = get_field(goal, path, f"capability {cap.name!r} goal")
        if entry.codes:
            name = entry.value_of(int(value))
            if name is None:
                raise CapabilityError(f"capability {cap.name!r} goal: {path}={value} is no "
                                      f"known code of {arg}", fix="send a declared code")
            value = name
        if arg == ALL_ARGS:
            try:
                data = json.loads(value or "{}")
            except json.JSONDecodeError:
                data = None
            if not isinstance(data, dict):
                raise CapabilityError(f"capability {cap.name!r} goal: field {path} is not a JSON "
                                      "object", fix="send the arguments as a JSON object")
            out.update(data)
        else:
            out[arg] = value
    return out


def read_result(cap: Capability, result: Any) -> tuple[bool | None, tuple[Literal, ...], str]:
    """(success or None when not mapped, observed facts, error text) from a result/response.

    Facts come as a JSON list of literals in a string field, or a string sequence field;
    unreadable facts are an error, not silently dropped.
    """
    inv = cap.invoke
    assert inv is not None
    mapping = dict(inv.result)
    where = f"capability {cap.name!r} result"
    success = bool(get_field(result, mapping["success"], where)) if "success" in mapping else None
    error = str(get_field(result, mapping["error"], where)) if "error" in mapping else ""
    facts: list[Literal] = []
    if "facts" in mapping:
        raw = get_field(result, mapping["facts"], where)
        items: Any
        if isinstance(raw, str):
            try:
                items = json.loads(raw) if raw.strip() else []
            except json.JSONDecodeError:
                items = None
            if not isinstance(items, list):
                if success is False and not error:
                    return success, (), raw  # a failed robot may answer with plain text
                raise CapabilityError(f"{where}: field {mapping['facts']} is not a JSON list of "
                                      f"facts: {raw[:80]!r}", fix="report facts as a JSON list")
        else:
            items = list(raw)
        for item in items:
            facts.append(parse_literal(str(item)))
    return success, tuple(facts), error
