# SPDX-License-Identifier: MIT
"""The built-in lexicon: common robot verbs grouped by intent, fillers, and number words.

The groups are domain-independent; which capability an intent means in a domain is decided from
the domain's own phrases and capability names (see rules.py).
"""

from __future__ import annotations

import re

# Intent -> verb phrases (multi-word first when matching). Domain phrases add their own verbs.
VERBS: dict[str, tuple[str, ...]] = {
    "stop": ("emergency stop", "stop", "halt", "cancel", "abort", "freeze"),
    "return": ("come back", "go back", "get back", "head back", "walk back", "move back",
               "drive back", "return"),
    "bring": ("bring", "carry", "deliver", "fetch", "hand", "give", "transport"),
    "go": ("go", "move", "head", "walk", "drive", "navigate", "travel", "proceed", "run",
           "come", "get", "approach", "visit"),
    "pick": ("pick up", "pick", "grab", "take", "get", "lift", "collect", "grasp", "hold",
             "retrieve"),
    "put": ("put down", "set down", "put", "place", "set", "drop", "leave", "deposit", "lay",
            "store", "release"),
    "look": ("look at", "look", "check", "inspect", "examine", "observe", "view", "scan",
             "watch", "locate", "find", "see"),
    "say": ("say", "tell", "announce", "speak", "utter", "shout", "state", "greet"),
    "wave": ("wave",),
    "wait": ("wait", "pause", "sleep", "hold on", "stay"),
    "balance": ("stabilize", "stabilise", "balance", "stand up", "stand"),
}

# Words that carry no meaning of their own in an instruction.
FILLERS = frozenset({
    "a", "an", "the", "please", "now", "then", "and", "also", "next", "finally", "afterwards",
    "after", "that", "first", "could", "can", "would", "will", "you", "your", "yourself", "i",
    "want", "need", "to", "robot", "kindly", "just", "quickly", "slowly", "carefully",
    "gently", "right", "away", "immediately", "soon", "there", "it", "its", "of", "for",
    "with", "at", "on", "in", "into", "onto", "from", "by", "up", "down", "over", "some",
    "one", "me", "my", "us", "our", "them", "this", "those", "these", "be", "is", "are", "am",
    "was", "were", "please,", "go", "ok", "okay", "hey", "so", "let", "lets", "let's", "back",
    "straight", "towards", "toward", "inside",
})

PREPOSITIONS_TO = frozenset({"to", "into", "onto", "on", "in", "at", "towards", "toward",
                             "inside", "next"})
PREPOSITIONS_FROM = frozenset({"from", "off", "out"})

NUMBER_WORDS = {
    "zero": 0, "one": 1, "a": 1, "an": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6,
    "seven": 7, "eight": 8, "nine": 9, "ten": 10, "eleven": 11, "twelve": 12, "thirteen": 13,
    "fourteen": 14, "fifteen": 15, "sixteen": 16, "seventeen": 17, "eighteen": 18,
    "nineteen": 19, "twenty": 20, "thirty": 30, "forty": 40, "fifty": 50, "sixty": 60,
    "seventy": 70, "eighty": 80, "ninety": 90, "hundred": 100, "half": 0.5, "couple": 2,
}
UNIT_SECONDS = {"second": 1, "seconds": 1, "sec": 1, "secs": 1, "s": 1, "minute": 60,
                "minutes": 60, "min": 60, "mins": 60, "hour": 3600, "hours": 3600, "moment": None}

_NUMBER = re.compile(r"\d+(?:\.\d+)?")


def parse_number(words: list[str], start: int) -> tuple[float, int] | None:
    """Read a number at words[start:] ("3", "ten", "twenty five", "two and a half").

    Returns:
        (value, words consumed), or None when there is no number there.
    """
    if start >= len(words):
        return None
    word = words[start]
    if _NUMBER.fullmatch(word):
        value, used = float(word), 1
    elif word in NUMBER_WORDS and word not in ("a", "an", "half"):
        value, used = float(NUMBER_WORDS[word]), 1
        nxt = words[start + 1] if start + 1 < len(words) else ""
        if value >= 20 and nxt in NUMBER_WORDS and NUMBER_WORDS[nxt] < 10:
            value, used = value + NUMBER_WORDS[nxt], 2
        if nxt == "hundred":
            value, used = value * 100, 2
    elif word in ("a", "an") and start + 1 < len(words) and words[start + 1] in (
            *UNIT_SECONDS, "couple", "half"):
        if words[start + 1] == "couple":
            return 2.0, 3 if start + 2 < len(words) and words[start + 2] == "of" else 2
        if words[start + 1] == "half":
            return 0.5, 2
        return 1.0, 1
    elif word == "half":
        return 0.5, 1
    else:
        return None
    rest = words[start + used:start + used + 3]
    if rest[:3] == ["and", "a", "half"]:
        value, used = value + 0.5, used + 3
    return value, used
