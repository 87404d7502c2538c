# SPDX-License-Identifier: MIT
"""Numbers and quantities in words, converted to the unit a parameter declares.

"3", "twenty five", "half an hour", "15%", "half price", "6:30 am".
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from lingua_pddl.domain import Param
from lingua_pddl.goals.lexicon import FRACTIONS, NUMBER_WORDS, ORDINALS, UNITS
from lingua_pddl.goals.words import words_of

_NUMBER = re.compile(r"-?\d+(?:\.\d+)?")


@dataclass(frozen=True, slots=True)
class Quantity:
    """A number at words[start:end] with the unit the words give (None: a bare number)."""

    start: int
    end: int
    value: float
    unit: str | None = None
    dimension: str | None = None  # time, length, percent, degrees, ... (UNITS)
    factor: float = 1.0  # to the dimension's base unit


def parse_number(words: list[str], start: int) -> tuple[float, int] | None:
    """Read a number at words[start:] ("3", "ten", "twenty five", "two and a half", "a couple").

    Returns:
        (value, words consumed), or None when there is no number there.
    """
    if start >= len(words):
        return None
    word = words[start]
    nxt = words[start + 1] if start + 1 < len(words) else ""
    if word in ("minus", "negative") and (_NUMBER.fullmatch(nxt) or nxt in NUMBER_WORDS):
        below = parse_number(words, start + 1)  # "minus 20 degrees"
        if below is not None and below[0] >= 0:
            return -below[0], below[1] + 1
    if _NUMBER.fullmatch(word):
        value, used = float(word), 1
    elif word in NUMBER_WORDS or (word in ("a", "an") and nxt in ("hundred", "thousand")):
        value, used = _number_words(words, start)
        if used == 0:
            return None
    elif word in ("a", "an") and nxt in ("couple", "few", "half", "quarter", "dozen"):
        if nxt == "half":
            return 0.5, 2
        value = FRACTIONS.get(nxt, NUMBER_WORDS.get(nxt, 1))
        used = 3 if start + 2 < len(words) and words[start + 2] == "of" else 2
        return float(value), used
    elif word in ("a", "an") and nxt in UNITS:
        return 1.0, 1
    elif word in ("half", "quarter"):
        return FRACTIONS[word], 1
    else:
        return None
    rest = words[start + used:start + used + 3]
    if rest[:3] == ["and", "a", "half"]:
        value, used = value + 0.5, used + 3
    elif rest[:1] == ["half"]:
        value, used = value + 0.5, used + 1
    return value, used


def _number_words(words: list[str], start: int) -> tuple[float, int]:
    """(value, words used) of "twenty five", "a hundred and twenty", "two thousand ..."."""
    total, current, i = 0.0, 0.0, start
    seen = False
    while i < len(words):
        w = words[i]
        if w in ("a", "an") and not seen and i + 1 < len(words) and words[i + 1] in (
                "hundred", "thousand"):
            current, i, seen = 1.0, i + 1, True
            continue
        if w == "and" and seen and i + 1 < len(words) and words[i + 1] in NUMBER_WORDS and \
                words[i + 1] not in ("hundred", "thousand"):
            i += 1
            continue
        if w == "hundred" and seen:
            current = max(current, 1.0) * 100
        elif w == "thousand" and seen:
            total += max(current, 1.0) * 1000
            current = 0.0
        elif w in NUMBER_WORDS and w not in ("hundred", "thousand", "dozen") and (
                not seen or (NUMBER_WORDS[w] < 100 and (current % 100 == 0 or (
                    current % 100 >= 20 and NUMBER_WORDS[w] < 10 and current % 10 == 0)))):
            if seen and NUMBER_WORDS[w] >= 10 and current % 100 != 0:
                break
            current += NUMBER_WORDS[w]
        elif w == "dozen" and not seen:
            current = 12.0
        else:
            break
        seen = True
        i += 1
    if words[i - 1:i] == ["and"]:
        i -= 1
    return total + current, i - start


def find_quantities(words: list[str], skip: frozenset[int] = frozenset()) -> list[Quantity]:
    """Every number in `words` (indices in `skip` are not read), with its unit when one follows.

    "half an hour" is 0.5 hour, "twenty percent" and "15 %" are percentages, "half price" is
    50 percent, "a third off" 33 percent.
    """
    out: list[Quantity] = []
    i = 0
    while i < len(words):
        if i in skip:
            i += 1
            continue
        word = words[i]
        nxt = words[i + 1] if i + 1 < len(words) else ""
        if word in ("half", "quarter", "third") and nxt == "price":
            share = {"half": 50.0, "quarter": 75.0, "third": 100 / 3 * 2}[word]
            out.append(Quantity(i, i + 2, share, "percent", "percent"))
            i += 2
            continue
        if word in ("half", "quarter", "third") and nxt == "off" and (
                i == 0 or words[i - 1] in ("a", "take", "by", "with", "at")):
            share = {"half": 50.0, "quarter": 25.0, "third": 100 / 3}[word]
            out.append(Quantity(i, i + 1, share, "percent", "percent"))
            i += 1
            continue
        clock = _clock(words, i)
        if clock is not None:
            minutes, used_words = clock
            out.append(Quantity(i, i + used_words, minutes, "clock", "clock"))
            i += used_words
            continue
        if word in ORDINALS and word != "second":
            i += 1
            continue
        found = parse_number(words, i)
        if found is None:
            i += 1
            continue
        value, used = found
        j = i + used
        while j < len(words) and words[j] in ("a", "an", "of") and j + 1 < len(words) and \
                words[j + 1] in UNITS:
            j += 1  # "half a minute", "a couple of seconds"
        unit = None
        if j + 1 < len(words) and f"{words[j]} {words[j + 1]}" in UNITS:
            unit = f"{words[j]} {words[j + 1]}"
            j += 2
        elif j < len(words) and words[j] in UNITS:
            unit = words[j]
            j += 1
        if unit is None and value == 0.5 and words[i] in ("a", "an", "half") and j == i + used:
            i += used  # "half" alone is not a number
            continue
        if unit and words[j:j + 3] == ["and", "a", "half"]:
            value, j = value + 0.5, j + 3  # "an hour and a half"
        dimension, factor = UNITS[unit] if unit else (None, 1.0)
        if unit and j + 1 < len(words) and words[j] == "per" and words[j + 1] in UNITS:
            per_dimension, per_factor = UNITS[words[j + 1]]
            if dimension == "length" and per_dimension == "time":
                dimension, factor = "speed", factor / per_factor  # metres per second
            j += 2
        elif dimension == "length" and j < len(words) and words[j] in (
                "s", "sec", "min", "h", "hr"):
            # "15 cm/s" (the slash is no word): a length per a time
            dimension, factor = "speed", factor / UNITS[words[j]][1]
            j += 1
        out.append(Quantity(i, j, value, unit, dimension, factor))
        i = j
    return out


_CLOCK = re.compile(r"(\d{1,2}):(\d{2})")


def _clock(words: list[str], i: int) -> tuple[float, int] | None:
    """A time of day at words[i] ("6:30", "6:30 am", "7 pm", "noon").

    Returns:
        (minutes after midnight, words used), or None.
    """
    word = words[i]
    nxt = words[i + 1] if i + 1 < len(words) else ""
    m = _CLOCK.fullmatch(word)
    if m:
        hour, minute = int(m.group(1)), int(m.group(2))
        used = 1
    elif word.isdigit() and nxt in ("am", "pm") and int(word) <= 12:
        hour, minute, used = int(word), 0, 1
    elif word in ("noon", "midday"):
        return 12 * 60.0, 1
    elif word == "midnight":
        return 0.0, 1
    else:
        return None
    if nxt in ("am", "pm"):
        used += 1
        if nxt == "pm" and hour < 12:
            hour += 12
        if nxt == "am" and hour == 12:
            hour = 0
    elif i + 1 < len(words) and nxt == "o" and i + 2 < len(words) and words[i + 2] == "clock":
        used += 2
    if hour > 23 or minute > 59:
        return None
    return hour * 60.0 + minute, used


def clock_part(quantity: Quantity, param: Param) -> int | None:
    """The hour or the minute of a time of day, for a parameter that asks for one of them."""
    if quantity.dimension != "clock":
        return None
    words = set(words_of(param.name))
    described = " ".join(words_of(param.description))
    # A minute of the hour ("minute", "minutes past the hour"), not a duration in minutes.
    if words & {"minute", "min"} or "past the hour" in described or "of the hour" in described:
        return int(quantity.value) % 60
    if words & {"hour", "hours", "time", "clock"} or any(
            w in described for w in ("hour of the day", "start hour", "24 hour", "o clock",
                                     "time of day", "hour")):
        return int(quantity.value) // 60
    return None


def param_unit(param: Param) -> tuple[str | None, float]:
    """The dimension and factor of the unit a numeric parameter's name or description gives.

    "minutes", "seconds", "metres per second", "the discount in percent".
    """
    words = list(words_of(f"{param.name} {param.description}"))
    for i, w in enumerate(words):
        if i + 1 < len(words) and f"{w} {words[i + 1]}" in UNITS:
            return UNITS[f"{w} {words[i + 1]}"]
        if w in UNITS and w not in ("s", "m", "c", "l", "g", "h", "w", "v", "time", "times"):
            if i + 2 < len(words) and words[i + 1] == "per" and words[i + 2] in UNITS:
                dimension, factor = UNITS[w]
                per_dimension, per_factor = UNITS[words[i + 2]]
                if dimension == "length" and per_dimension == "time":
                    return "speed", factor / per_factor
                return "rate", 1.0
            return UNITS[w]
    if any(w in ("duration", "delay", "timeout", "seconds") for w in words):
        return "time", 1.0
    if any(w in ("percent", "percentage", "discount") for w in words):
        return "percent", 1.0
    if any(w in ("temperature", "temp") for w in words):
        return "degrees", 1.0
    return None, 1.0


def convert(quantity: Quantity, param: Param) -> float | None:
    """The quantity in the parameter's unit, or None when the dimensions differ."""
    if quantity.dimension == "clock":
        part = clock_part(quantity, param)
        return None if part is None else float(part)
    if quantity.dimension == "time" and clock_part(Quantity(0, 0, 0, "clock", "clock"),
                                                   param) is not None:
        return None  # "for an hour and a half" is no hour of the day
    dimension, factor = param_unit(param)
    if quantity.dimension is None:
        return quantity.value
    if dimension is None:
        return quantity.value if quantity.dimension in ("percent", "degrees", "count") else None
    if dimension != quantity.dimension:
        return None
    return float(f"{quantity.value * quantity.factor / factor:.10g}")
