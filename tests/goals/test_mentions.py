"""Finding the objects a clause mentions."""

from pathlib import Path

import pytest

from lingua_pddl.goals.mentions import ObjectIndex, Relations, find_mentions
from lingua_pddl.goals.words import tokenize
from lingua_pddl.loading import load_domain
from lingua_pddl.world import world_objects

WORKSHOP = Path(__file__).with_name("workshop.yaml")


@pytest.fixture(scope="module")
def workshop():
    bundle = load_domain(WORKSHOP)
    types = world_objects(bundle.domain, bundle.world)
    index = ObjectIndex(bundle.world.objects, {t: bundle.domain.ancestors(t)
                                               for t in set(types.values())})
    return index, Relations.of(bundle.world.facts, types)


def mentions(workshop, text, **kw):
    index, relations = workshop
    words = [t.word for t in tokenize(text)]
    return [(m.text, m.candidates, m.every) for m in find_mentions(words, index, relations,
                                                                   **kw)]


@pytest.mark.parametrize(("text", "candidates", "every"), [
    ("the red spanner", ("wrench_1",), False),       # attribute before an alias
    ("the spanner", ("wrench_1", "wrench_2"), False),  # an alias both share
    ("bench two", ("bench_2",), False),               # digits said as a word
    ("the steel cabinet", ("steel_cabinet",), False),  # the name itself
    ("the cordless drill", ("drill",), False),         # a multi-word kind
    ("the benches", ("bench_1", "bench_2"), True),     # a plural of the type
    ("both wrenches", ("wrench_1", "wrench_2"), True),
    ("the tool on bench 2", ("hammer",), False),       # a relation through a fact
    ("the wrench by the window", ("wrench_2",), False),  # ... to a place named by attribute
    ("the workbench by the door", ("bench_2",), False),  # an attribute after the noun
])
def test_noun_phrases(workshop, text, candidates, every):
    (found,) = mentions(workshop, text)
    assert found[1:] == (candidates, every)


def test_lists_and_coordination_keep_their_order(workshop):
    index, relations = workshop
    words = ["benches", "2", "and", "1"]
    (m,) = find_mentions(words, index, relations)
    assert [member.candidates for member in m.members] == [("bench_2",), ("bench_1",)]
    words = ["the", "hammer", "and", "the", "drill"]
    (m,) = find_mentions(words, index, relations)
    assert [member.candidates for member in m.members] == [("hammer",), ("drill",)]


def test_pronouns_and_references(workshop):
    index, relations = workshop
    words = ["put", "it", "there"]
    found = find_mentions(words, index, relations)
    assert [(m.pronoun, m.candidates) for m in found] == [("it", ()), ("there", ())]
    words = ["the", "machine", "there"]
    (m,) = find_mentions(words, index, relations, refs={"there": ("bench_2",)})
    assert m.candidates == ("saw",)
    words = ["its", "wrench"]
    (m,) = find_mentions(words, index, relations, refs={"its": ("bench_1",)})
    assert m.candidates == ("wrench_2",)


def test_state_words_need_a_noun_or_a_plural(workshop):
    index, relations = workshop
    properties = {"dusty": frozenset({"bench_2"})}
    (m,) = find_mentions(["the", "dusty", "bench"], index, relations, properties=properties)
    assert m.candidates == ("bench_2",)
    assert find_mentions(["it", "is", "dusty"], index, relations, properties=properties)[1:] \
        == []
