"""Words of an instruction: normalising, tokens, base forms."""

import pytest

from lingua_pddl.goals.words import base_forms, is_plural, same_word, tokenize, words_of


@pytest.mark.parametrize(("text", "expected"), [
    ("give it to Mr. Patel.", ["give", "it", "to", "mr", "patel", "."]),
    ("mist it for 3 min. and then stop", ["mist", "it", "for", "3", "min", "and", "then",
                                         "stop"]),
    ("don't stop", ["do", "not", "stop"]),
    ("it's Patel's book", ["it", "is", "patel", "'s", "book"]),
    ("e.g. the cup", ["eg", "the", "cup"]),
    ("at 6 a.m. then", ["at", "6", "am", "then"]),
    ("fire it to 1,000 degrees", ["fire", "it", "to", "1000", "degrees"]),
    ("bays 101,102 and 100,000 g", ["bays", "101", ",", "102", "and", "100000", "g"]),
    ("the Lees' table", ["the", "lees", "table"]),
    ("heat to 65°C", ["heat", "to", "65", "c"]),
    ("250 µl", ["250", "ul"]),
    ("y después limpia", ["y", "después", "limpia"]),  # words of any script are words
])
def test_words_as_read(text, expected):
    assert [t.word for t in tokenize(text)] == expected


def test_a_contraction_is_two_words_over_the_text_as_typed():
    text = "say I won't be long"
    tokens = tokenize(text)
    assert [t.word for t in tokens] == ["say", "i", "will", "not", "be", "long"]
    assert {text[t.start:t.end] for t in tokens[2:4]} == {"won't"}


def test_quotes_become_one_token_with_the_words_as_typed():
    tokens = tokenize('announce "Closing in Ten Minutes, thanks" now')
    assert [t.kind for t in tokens] == ["word", "quote", "word"]
    assert tokens[1].text == "Closing in Ten Minutes, thanks"


@pytest.mark.parametrize(("text", "quoted"), [
    ("say 'I'm OK. Call later.' to Sarah", "I'm OK. Call later."),
    ("tell them \u201cwe're closed\u201d", "we're closed"),
    ("say \u2018back at 5\u2019", "back at 5"),
])
def test_apostrophes_and_full_stops_stay_inside_a_quote(text, quoted):
    tokens = tokenize(text)
    assert [t.text for t in tokens if t.kind == "quote"] == [quoted]


def test_apostrophes_outside_quotes_are_no_quotes():
    assert [t.kind for t in tokenize("the Lees' table and Sam's mug")].count("quote") == 0


def test_tokens_keep_numbers_signs_and_split_hyphens():
    words = [t.word for t in tokenize("wait -5 s, gift-wrap 2.5 %")]
    assert words == ["wait", "-5", "s", ",", "gift", "wrap", "2.5", "percent"]


@pytest.mark.parametrize(("word", "base"), [
    ("tomatoes", "tomato"), ("shelves", "shelf"), ("benches", "bench"), ("batteries", "battery"),
    ("watering", "water"), ("closed", "close"), ("wrapped", "wrap"), ("tagged", "tag"),
    ("fertilise", "fertilize"), ("colour", "color"), ("leaves", "leaf"), ("took", "take"),
    ("fed", "feed"), ("people", "person"), ("used", "use"),
])
def test_base_forms(word, base):
    assert base in base_forms(word)
    assert same_word(word, base)


@pytest.mark.parametrize(("a", "b"), [("need", "ne"), ("bring", "br"), ("closet", "close")])
def test_short_stems_match_nothing(a, b):
    assert not same_word(a, b)


def test_plurals_and_names():
    assert is_plural("cups") and is_plural("people") and not is_plural("glass")
    assert not is_plural("bus") and not is_plural("iris")
    assert words_of("children's ward") == ("children", "'s", "ward")
    assert words_of("bench_2") == ("bench", "2")
