# SPDX-License-Identifier: MIT
"""Frozen records: plain dataclasses that pydantic checks when they are built from data.

The domain model (domain.py, world.py) is made of these. Building one from keyword arguments
(`Domain(name=..., types=[...])`) or from a file's mapping (`model_validate`) runs pydantic's
validation with the conversions and checks the classes declare: a `_before` hook that reads the
file shorthand, an `_after` hook that checks the whole, `Before`/`Bound` markers on fields, and
no unknown fields. Reading them is plain attribute access, and unpickling one (the domain cache)
needs no pydantic at all: a run that finds its domain in the cache never imports it, which is
most of a cold start. A module whose annotations name lazily imported types lists them in
`LAZY_ANNOTATIONS` (name -> module); they are bound before pydantic first reads them.

The methods keep the names of pydantic's BaseModel that the code uses: `model_validate`,
`model_construct` (no checks: for values built from checked ones), `model_copy(update=...)`
(no checks either) and `model_dump`.
"""

from __future__ import annotations

import dataclasses
import sys
from collections.abc import Callable, Mapping
from typing import Any, ClassVar, TypeVar

R = TypeVar("R", bound="Record")

# Each record class's fields in declaration order: (name, default, default factory), MISSING
# where there is none.
_FIELDS: dict[type, tuple[tuple[str, Any, Any], ...]] = {}
# The pydantic TypeAdapter of each record class, built on first validation.
_ADAPTERS: dict[type, Any] = {}


def _fields(cls: type) -> tuple[tuple[str, Any, Any], ...]:
    known = _FIELDS.get(cls)
    if known is None:
        known = _FIELDS[cls] = tuple((f.name, f.default, f.default_factory)
                                     for f in dataclasses.fields(cls))
    return known


def _adapter(cls: type) -> Any:
    adapter = _ADAPTERS.get(cls)
    if adapter is None:
        # Types that the class's module imports lazily are bound before pydantic reads the
        # annotations that name them.
        import importlib

        from pydantic import TypeAdapter

        module = sys.modules[cls.__module__]
        for name, source in getattr(module, "LAZY_ANNOTATIONS", {}).items():
            if name not in vars(module):
                setattr(module, name, getattr(importlib.import_module(source), name))
        adapter = _ADAPTERS[cls] = TypeAdapter(cls)
    return adapter


class Record:
    """Base of a frozen record.

    Subclasses are `@dataclass(frozen=True, kw_only=True, init=False)` and may define the
    `_before` (the raw data -> data to check) and `_after` (the record -> the record) class hooks.
    """

    __slots__ = ()
    # Read by pydantic for dataclasses: unknown keys are errors.
    __pydantic_config__: ClassVar[dict[str, Any]] = {"extra": "forbid"}

    def __init__(self, **data: Any) -> None:
        """Build a checked record from keyword arguments.

        Raises:
            pydantic.ValidationError: (a ValueError) naming the field and the problem.
        """
        checked = _adapter(type(self)).validate_python(data)
        self.__dict__.update(checked.__dict__)

    @classmethod
    def model_validate(cls: type[R], data: Any) -> R:
        """Build a checked record from a mapping (or return a record of this class as it is)."""
        result: R = _adapter(cls).validate_python(data)
        return result

    @classmethod
    def model_construct(cls: type[R], **values: Any) -> R:
        """Build a record without checks, from values that are already of the right types."""
        fields = _fields(cls)
        if len(values) > len(fields) or not values.keys() <= {f[0] for f in fields}:
            unknown = sorted(set(values) - {f[0] for f in fields})
            raise TypeError(f"{cls.__name__} has no field {unknown[0]!r}")
        record = object.__new__(cls)
        state = record.__dict__
        for name, default, factory in fields:
            if name in values:
                state[name] = values[name]
            elif default is not dataclasses.MISSING:
                state[name] = default
            elif factory is not dataclasses.MISSING:
                state[name] = factory()
            else:
                raise TypeError(f"{cls.__name__}.model_construct needs {name!r}")
        return record

    def model_copy(self: R, *, update: Mapping[str, Any] | None = None) -> R:
        """A copy with the fields in `update` replaced, unchecked.

        Values computed from the fields and kept in the instance (indexes, caches) are not
        carried over.
        """
        record = object.__new__(type(self))
        state = self.__dict__
        record.__dict__.update({name: state[name] for name, _, _ in _fields(type(self))})
        if update:
            record.__dict__.update(update)
        return record

    def model_dump(self, *, mode: str = "python") -> dict[str, Any]:
        """The record as a mapping of plain values (`mode="json"`: JSON-ready)."""
        dumped: dict[str, Any] = _adapter(type(self)).dump_python(self, mode=mode)
        return dumped

    @classmethod
    def field_names(cls) -> list[str]:
        """The names of the fields, in declaration order."""
        return [name for name, _, _ in _fields(cls)]

    @classmethod
    def __get_pydantic_core_schema__(cls, source: Any, handler: Any) -> Any:
        from pydantic_core import core_schema

        schema = handler(source)
        after = getattr(cls, "_after", None)
        if after is not None:
            schema = core_schema.no_info_after_validator_function(after, schema)
        before = getattr(cls, "_before", None)
        if before is not None:
            schema = core_schema.no_info_before_validator_function(before, schema)
        return schema


class Before:
    """Field marker (`Annotated[T, Before(f)]`): `f` converts the value before it is checked."""

    __slots__ = ("convert",)

    def __init__(self, convert: Callable[[Any], Any]) -> None:
        self.convert = convert

    def __get_pydantic_core_schema__(self, source: Any, handler: Any) -> Any:
        from pydantic_core import core_schema

        return core_schema.no_info_before_validator_function(self.convert, handler(source))


class Bound:
    """Field marker (`Annotated[float, Bound(ge=0)]`): a number's lower bound; None passes."""

    __slots__ = ("ge", "gt")

    def __init__(self, *, ge: float | None = None, gt: float | None = None) -> None:
        self.ge, self.gt = ge, gt

    def _check(self, value: Any) -> Any:
        if value is None:
            return value
        if self.ge is not None and not value >= self.ge:
            raise ValueError(f"Input should be greater than or equal to {self.ge:g}")
        if self.gt is not None and not value > self.gt:
            raise ValueError(f"Input should be greater than {self.gt:g}")
        return value

    def __get_pydantic_core_schema__(self, source: Any, handler: Any) -> Any:
        from pydantic_core import core_schema

        return core_schema.no_info_after_validator_function(self._check, handler(source))
