"""Mistyped words: one letter left out or added, or two swapped; never a changed letter."""

import pytest

from lingua_pddl.goals.spelling import Speller, near


@pytest.mark.parametrize(("typed", "known", "close"), [
    ("exept", "except", True), ("towles", "towels", True), ("pilowcases", "pillowcases", True),
    ("ttowels", "towels", True), ("plane", "place", False), ("towels", "towels", False),
    ("twoels", "towels", True), ("tewols", "towels", False), ("towel", "towels", True),
    ("vaccum", "vacuum", True), ("occurence", "occurrence", True), ("vacaum", "vacuum", False),
])
def test_near(typed, known, close):
    assert near(typed, known) is close


def test_corrections_need_one_known_word():
    speller = Speller(["giraffe", "pillowcase", "crate", "grate", "place"])
    assert speller.corrections(["girafes", "pilowcases"]) == {
        "girafes": "giraffes", "pilowcases": "pillowcases"}
    assert speller.corrections(["plane"]) == {}  # a changed letter is never guessed
    assert speller.corrections(["crte"]) == {}  # too short to guess
    assert speller.corrections(["giraffe"]) == {}  # known words stay


def test_two_known_words_as_close_is_no_correction():
    speller = Speller(["trays", "traps"])
    assert speller.corrections(["trasy"]) == {"trasy": "trays"}
    assert Speller(["stairs", "stains"]).corrections(["stais"]) == {}
