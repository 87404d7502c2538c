# SPDX-License-Identifier: MIT
"""Facts and literals: `pred(arg1,arg2)`, bare `name` for zero arity, `not pred(...)` for negation.

This is the one text syntax for facts, shared by domain files, `--goal`, the JSON output and the
validator, so that what lingua-plan prints can be fed back to it.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from lingua_pddl.errors import CapabilityError


@dataclass(frozen=True, slots=True, order=True)
class Atom:
    """A predicate applied to arguments (object names, parameter names or value labels)."""

    predicate: str
    args: tuple[str, ...] = ()

    def __str__(self) -> str:
        if not self.args:
            return self.predicate
        return f"{self.predicate}({','.join(_format_arg(a) for a in self.args)})"


@dataclass(frozen=True, slots=True, order=True)
class Literal:
    """An atom that must hold (`positive`) or must not hold."""

    atom: Atom
    positive: bool = True

    def __str__(self) -> str:
        return str(self.atom) if self.positive else f"not {self.atom}"


@dataclass(frozen=True, slots=True, order=True)
class Equality:
    """`left == right` (or `left != right` when not `equal`) between parameters or constants."""

    left: str
    right: str
    equal: bool = True

    def __str__(self) -> str:
        return f"{self.left} {'==' if self.equal else '!='} {self.right}"


_SAFE_ARG = re.compile(r"[^,()\"']*[^\s,()\"']")
_ATOM = re.compile(r"\s*([A-Za-z_][\w-]*)\s*(?:\((.*)\))?\s*", re.S)
_EQUALITY = re.compile(r"\s*([^\s=!]+)\s*(==|!=|=)\s*([^\s=!]+)\s*")
_NOT = re.compile(r"\s*(?:not\b\s*|!|~|¬)(.*)", re.S | re.I)


def _format_arg(arg: str) -> str:
    if _SAFE_ARG.fullmatch(arg):
        return arg
    return '"' + arg.replace('"', "'") + '"'


def split_top_level(text: str, sep: str = ",") -> list[str]:
    """Split `text` at `sep` outside parentheses and quotes; empty parts are dropped."""
    parts: list[str] = []
    depth, quote, current = 0, "", []
    for ch in text:
        if quote:
            current.append(ch)
            if ch == quote:
                quote = ""
            continue
        if ch in "\"'":
            quote = ch
        elif ch == "(":
            depth += 1
        elif ch == ")":
            depth -= 1
        if ch == sep and depth == 0:
            parts.append("".join(current))
            current = []
        else:
            current.append(ch)
    parts.append("".join(current))
    return [p.strip() for p in parts if p.strip()]


def parse_atom(text: str) -> Atom:
    """Parse `pred(a,b)` or a bare `pred` into an Atom.

    Raises:
        CapabilityError: when the text is not an atom.
    """
    m = _ATOM.fullmatch(text)
    if not m:
        fix = "write pred(arg1,arg2), or a bare name for zero arity"
        if text.count("(") != text.count(")"):
            fix = 'unbalanced parentheses; in a YAML [a, b] list quote facts with commas: "p(x, y)"'
        raise CapabilityError(f"cannot read fact {text.strip()!r}", fix=fix)
    inner = m.group(2)
    args: list[str] = []
    if inner is not None and inner.strip():
        for part in split_top_level(inner):
            if len(part) >= 2 and part[0] == part[-1] and part[0] in "\"'":
                part = part[1:-1]
            elif not _SAFE_ARG.fullmatch(part):
                raise CapabilityError(
                    f"cannot read argument {part!r} of fact {text.strip()!r}",
                    fix='put a text with commas, parentheses, quotes or apostrophes in double '
                        'quotes: said("We\'re closed.")')
            args.append(part)
    return Atom(m.group(1).lower(), tuple(args))


def parse_literal(text: str) -> Literal:
    """Parse a fact, optionally negated with `not` (also `not(...)`), into a Literal.

    Raises:
        CapabilityError: when the text is not a literal.
    """
    stripped = text.strip()
    if stripped.startswith("(") and stripped.endswith(")") and stripped.count("(") == 1:
        stripped = stripped[1:-1].strip()
    m = _NOT.fullmatch(stripped)
    if m:
        inner = m.group(1).strip()
        if inner.startswith("(") and inner.endswith(")"):
            inner = inner[1:-1]
        return Literal(parse_atom(inner), positive=False)
    return Literal(parse_atom(stripped))


def parse_condition(text: str) -> Literal | Equality:
    """Parse a capability condition: a literal, or `a == b` / `a != b` between parameters."""
    m = _EQUALITY.fullmatch(text)
    if m and "(" not in text:
        return Equality(m.group(1), m.group(3), equal=m.group(2) != "!=")
    return parse_literal(text)


def parse_goal(text: str) -> tuple[Literal, ...]:
    """Parse one goal stage: literals separated by top-level commas.

    Raises:
        CapabilityError: when a part is not a literal or the stage is empty.
    """
    parts = split_top_level(text)
    if not parts:
        raise CapabilityError(f"empty goal {text!r}", fix='give a fact such as "holding(bottle)"')
    return tuple(parse_literal(p) for p in parts)
