import re

import pytest
from hypothesis import given
from hypothesis import strategies as st

from lingua_pddl.errors import CapabilityError
from lingua_pddl.names import NAME_PATTERN, NameMap, check_name, is_pddl_name, to_pddl_name


@pytest.mark.parametrize("name", ["robot_at", "pick-up", "a1", "from", "object", "at"])
def test_legal_names_pass(name):
    assert check_name(name, "predicate") == name
    assert is_pddl_name(name)


@pytest.mark.parametrize(("name", "words"), [
    ("and", "PDDL keyword"),
    ("coffee mug", "contains a space"),
    ("1st", "not a PDDL identifier"),
    ("Robot", "not a PDDL identifier"),
    ("lingua-stage-1", "reserved prefix"),
    ("", "non-empty"),
])
def test_illegal_names_are_refused_with_a_fix(name, words):
    with pytest.raises(CapabilityError) as err:
        check_name(name, "object")
    assert words in str(err.value)
    assert err.value.fix


def test_space_in_name_suggests_the_underscored_name():
    with pytest.raises(CapabilityError, match="coffee_mug"):
        check_name("coffee mug", "object")


@given(st.text(max_size=30))
def test_to_pddl_name_is_legal_and_idempotent(label):
    name = to_pddl_name(label)
    assert NAME_PATTERN.fullmatch(name)
    assert is_pddl_name(name)
    assert to_pddl_name(name) == name


@given(st.lists(st.text(max_size=12), max_size=20))
def test_name_map_gives_distinct_symbols_and_maps_back(labels):
    names = NameMap(taken={"table"})
    symbols = {label: names.symbol(label) for label in labels}
    assert len(set(symbols.values())) == len(symbols)
    assert "table" not in symbols.values()
    for label, symbol in symbols.items():
        assert names.label(symbol) == label
        assert names.symbol(label) == symbol
        assert re.fullmatch(NAME_PATTERN, symbol)
