"""Words of an instruction: normalising, tokens, base forms."""

import pytest

from lingua_pddl.goals.words import base_forms, is_plural, normalise, same_word, tokenize, words_of


@pytest.mark.parametrize(("text", "expected"), [
    ("give it to Mr. Patel.", "give it to Mr Patel."),
    ("mist it for 3 min. and then stop", "mist it for 3 min and then stop"),
    ("don't stop", "do not stop"),
    ("it's Patel's book", "it is Patel 's book"),
    ("e.g. the cup", "eg the cup"),
])
def test_normalise(text, expected):
    assert normalise(text)[0] == expected


def test_quotes_become_one_token_with_the_words_as_typed():
    text, quotes = normalise('announce "Closing in Ten Minutes, thanks" now')
    tokens = tokenize(text, quotes)
    assert [t.kind for t in tokens] == ["word", "quote", "word"]
    assert tokens[1].text == "Closing in Ten Minutes, thanks"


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
