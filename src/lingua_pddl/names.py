# SPDX-License-Identifier: MIT
"""PDDL identifier rules: which names are legal, and the map between free-text labels and symbols.

Names a user declares (types, predicates, capabilities, parameters, objects) are checked with
`check_name` and never rewritten: a bad name is an error when it is declared, not a silent rename
at export. Free text that must become a PDDL object (a message to say, a duration) goes through
`NameMap`, which makes a legal, unique symbol and remembers the label it stands for.
"""

from __future__ import annotations

import re

from lingua_pddl.errors import CapabilityError

# Lowercase PDDL identifiers: a letter, then letters, digits, '_' or '-'.
NAME_PATTERN = re.compile(r"[a-z][a-z0-9_-]*")

# Words that PDDL reserves for its own syntax; a declared name may not be one of them.
PDDL_KEYWORDS = frozenset({
    "and", "or", "not", "imply", "forall", "exists", "when", "either", "define", "domain",
    "problem", "increase", "decrease", "assign", "scale-up", "scale-down", "preference",
    "minimize", "maximize", "total-time", "total-cost", "number", "oneof",
})

# Prefix of the symbols lingua_pddl adds itself (stage checkpoints, negation complements).
RESERVED_PREFIX = "lingua-"


def is_pddl_name(name: str) -> bool:
    """Return True when `name` is a legal, non-reserved PDDL identifier in our lowercase form."""
    return (bool(NAME_PATTERN.fullmatch(name)) and name not in PDDL_KEYWORDS
            and not name.startswith(RESERVED_PREFIX))


def check_name(name: object, what: str, *, reserved_ok: bool = False) -> str:
    """Return `name` when it is a legal PDDL identifier.

    Args:
        name: the declared name.
        what: what it names, for the message ("capability", "object 'x' type").
        reserved_ok: accept the reserved prefix (PDDL files, such as our own exports, may use
            it; encoding a task then refuses a name it would add itself).

    Raises:
        CapabilityError: naming the item and the fix when the name is not legal.
    """
    if not isinstance(name, str) or not name:
        raise CapabilityError(f"{what} name must be a non-empty string, got {name!r}",
                              fix="use lowercase letters, digits, '_' or '-'")
    if name in PDDL_KEYWORDS:
        raise CapabilityError(f"{what} name {name!r} is a PDDL keyword",
                              fix=f"rename it, e.g. {name}_1")
    if name.startswith(RESERVED_PREFIX) and not reserved_ok:
        raise CapabilityError(f"{what} name {name!r} starts with the reserved prefix "
                              f"{RESERVED_PREFIX!r}", fix="choose another name")
    if not NAME_PATTERN.fullmatch(name):
        hint = name.strip().lower().replace(" ", "_")
        reason = "contains a space" if " " in name else "is not a PDDL identifier"
        fix = (f"use {hint!r}" if NAME_PATTERN.fullmatch(hint) and hint not in PDDL_KEYWORDS
               else "start with a letter; use lowercase letters, digits, '_' or '-'")
        raise CapabilityError(f"{what} name {name!r} {reason}", fix=fix)
    return name


def to_pddl_name(label: str) -> str:
    """Turn free text into a legal PDDL identifier (not necessarily unique; see NameMap).

    The result always matches NAME_PATTERN and is not a keyword or reserved.
    """
    text = re.sub(r"[^a-z0-9]+", "_", str(label).lower()).strip("_")
    if not text:
        text = "v"
    if not text[0].isalpha():
        text = "v" + text
    if text in PDDL_KEYWORDS or text.startswith("lingua"):
        text = "v_" + text
    return text


class NameMap:
    """Two-way map between labels (free text, numbers) and the unique PDDL symbols for them.

    Symbols already in use (declared objects) are passed as `taken`, so a message "table" does
    not collide with the location `table`.
    """

    def __init__(self, taken: frozenset[str] | set[str] = frozenset()) -> None:
        # symbol -> label, and label -> symbol; both hold exactly the entries this map made.
        self._label_of: dict[str, str] = {}
        self._symbol_of: dict[str, str] = {}
        self._taken = set(taken)

    def symbol(self, label: str) -> str:
        """Return the symbol for `label`, making a new unique one the first time."""
        found = self._symbol_of.get(label)
        if found is not None:
            return found
        base = to_pddl_name(label)
        candidate, n = base, 2
        while candidate in self._taken or candidate in self._label_of:
            candidate, n = f"{base}_{n}", n + 1
        self._symbol_of[label] = candidate
        self._label_of[candidate] = label
        return candidate

    def label(self, symbol: str) -> str | None:
        """Return the label a symbol stands for, or None when this map did not make it."""
        return self._label_of.get(symbol)

    def items(self) -> list[tuple[str, str]]:
        """Return (symbol, label) pairs in the order they were made."""
        return list(self._label_of.items())
