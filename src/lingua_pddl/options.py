# SPDX-License-Identifier: MIT
"""Command-line options that check their range before any work is done.

Most are an argparse `type=`: a bad value is argparse's usage error (exit 2, one line naming
the option and the value), so `--timeout -1`, `--timeout nan` or `--replans -5` never reach a
planner. `capability_counts` reads `--fail CAPABILITY[:N]` and `parse_tags` reads `--tags`;
both need the domain.
"""

from __future__ import annotations

import argparse
import math
from typing import TYPE_CHECKING

from lingua_pddl.errors import CapabilityError

if TYPE_CHECKING:
    from lingua_pddl.domain import Domain


def seconds(text: str) -> float:
    """A positive, finite number of seconds."""
    value = _number(text)
    if not value > 0:
        raise argparse.ArgumentTypeError(f"{text!r} is not a positive number of seconds")
    return value


def seconds_or_zero(text: str) -> float:
    """Zero or a positive, finite number of seconds."""
    value = _number(text)
    if value < 0:
        raise argparse.ArgumentTypeError(f"{text!r} is negative (give 0 or more seconds)")
    return value


def count(text: str) -> int:
    """A whole number, zero or more."""
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a whole number") from None
    if value < 0:
        raise argparse.ArgumentTypeError(f"{text!r} is negative (give 0 or more)")
    return value


def port(text: str) -> int:
    """A TCP port, 0 to 65535 (0: any free port)."""
    value = count(text)
    if value > 65535:
        raise argparse.ArgumentTypeError(f"{text!r} is not a port (give 0 to 65535)")
    return value


def _number(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"{text!r} is not a finite number")
    return value


def capability_counts(items: list[str], domain: Domain, option: str = "--fail"
                      ) -> dict[str, int]:
    """Read `CAPABILITY[:N]` options (N defaults to 1), checking the capability exists.

    Raises:
        CapabilityError: naming the option, the capability and the fix.
    """
    out: dict[str, int] = {}
    for item in items:
        name, _, count = item.partition(":")
        if domain.capability(name) is None:
            names = ", ".join(c.name for c in domain.capabilities)
            raise CapabilityError(f"{option} {item}: no capability {name!r}",
                                  fix=f"use one of: {names}")
        try:
            out[name] = int(count) if count else 1
        except ValueError:
            raise CapabilityError(f"{option} {item}: {count!r} is not a count",
                                  fix="write CAPABILITY:N") from None
        if out[name] < 1:
            raise CapabilityError(f"{option} {item}: the count must be 1 or more",
                                  fix="write CAPABILITY:N with N >= 1, or leave the option out")
    return out


def parse_tags(text: str | None, domain: Domain) -> tuple[str, ...]:
    """Read `--tags` (a comma list) and check each tag is one of the domain's.

    Returns:
        The tags in the order given; () when `text` is None (no tag filter).

    Raises:
        CapabilityError: for a list without a tag, or a tag no capability carries.
    """
    tags = tuple(t.strip() for t in (text or "").split(",") if t.strip())
    if text is not None and not tags:
        raise CapabilityError("--tags is empty", fix="give tags such as --tags locomotion")
    known = {t for c in domain.capabilities for t in c.tags}
    for tag in tags:
        if tag not in known:
            raise CapabilityError(f"unknown tag {tag!r}",
                                  fix=f"tags of {domain.name}: {', '.join(sorted(known))}")
    return tags
