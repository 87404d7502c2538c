"""Splitting an instruction into clauses in the order they are to be done."""

import pytest

from lingua_pddl.goals.clauses import split_instruction, strip_edges

VERBS = {"go", "pick", "put", "wait", "say", "scan", "close", "switch", "open", "get", "set",
         "unlock", "fetch", "lock", "give", "return", "water", "mist", "take"}


def parts(text):
    out = []
    for clause in split_instruction(text, lambda w: w in VERBS):
        words = clause.words
        start, end = strip_edges(words, 0, len(words))
        out.append(" ".join(words[start:end]))
    return out


@pytest.mark.parametrize(("text", "expected"), [
    ("go to the door and say hello", ["go to the door", "say hello"]),
    ("scan shelves 1 and 2", ["scan shelves 1 and 2"]),
    ("bring the book and the bottle", ["bring the book and the bottle"]),
    ("go to the bedroom and then the kitchen", ["go to the bedroom", "the kitchen"]),
    ("Pick up tray 2. After that, put it down.", ["pick up tray 2", "put it down"]),
    ("close the vents before you switch the lights off",
     ["close the vents", "switch the lights off"]),
    ("before you leave, close the door", ["close the door", "leave"]),
    ("after you open the vent, mist the nursery", ["open the vent", "mist the nursery"]),
    ("water it for 3 min. and then say done", ["water it for 3 min", "say done"]),
    ("Could you fetch the atlas for Mr. Patel, please?", ["fetch the atlas for mr patel"]),
    ("put the cup next to the sink", ["put the cup next to the sink"]),
    ("go and get the cup", ["go and get the cup"]),
    ("unlock it, take it out and lock it again", ["unlock it", "take it out", "lock it"]),
])
def test_split(text, expected):
    assert parts(text) == expected


def test_quoted_text_is_never_split():
    assert parts('say "stop and go, then wait"') == ['say "']
