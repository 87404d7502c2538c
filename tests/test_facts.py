import pytest
from hypothesis import given
from hypothesis import strategies as st

from lingua_pddl.errors import CapabilityError
from lingua_pddl.facts import (
    Atom,
    Equality,
    Literal,
    parse_atom,
    parse_condition,
    parse_goal,
    parse_literal,
    split_top_level,
)


@pytest.mark.parametrize(("text", "literal"), [
    ("holding(bottle)", Literal(Atom("holding", ("bottle",)))),
    ("item_at(cup, table)", Literal(Atom("item_at", ("cup", "table")))),
    ("arm_is_free", Literal(Atom("arm_is_free"))),
    ("not item_at(cup,table)", Literal(Atom("item_at", ("cup", "table")), positive=False)),
    ("not(holding(cup))", Literal(Atom("holding", ("cup",)), positive=False)),
    ('said("hello, world")', Literal(Atom("said", ("hello, world",)))),
    ("said(hello there)", Literal(Atom("said", ("hello there",)))),
    ("nothing_held", Literal(Atom("nothing_held"))),
])
def test_parse_literal(text, literal):
    assert parse_literal(text) == literal


def test_conditions_read_equalities():
    assert parse_condition("from != to") == Equality("from", "to", equal=False)
    assert parse_condition("a == b") == Equality("a", "b")
    assert parse_condition("robot_at(from)") == Literal(Atom("robot_at", ("from",)))


def test_goal_splits_at_top_level_commas_only():
    stage = parse_goal("item_at(cup,shelf), not holding(cup), said(\"a, b\")")
    assert [str(lit) for lit in stage] == ["item_at(cup,shelf)", "not holding(cup)",
                                           'said("a, b")']
    assert split_top_level("a(b,c),d") == ["a(b,c)", "d"]


@pytest.mark.parametrize("text", ["holding(cup", "item_at(cup,(x))", "3abc", ""])
def test_bad_facts_are_errors(text):
    with pytest.raises(CapabilityError):
        parse_goal(text) if text else parse_goal("  ")


def test_unbalanced_parentheses_hint_at_yaml_quoting():
    with pytest.raises(CapabilityError, match="quote facts with commas"):
        parse_atom("item_at(object_name")


names = st.from_regex(r"[a-z][a-z0-9_]{0,8}", fullmatch=True)
args = st.one_of(names, st.from_regex(r"[A-Za-z][A-Za-z0-9 ,!']{0,10}[A-Za-z0-9]", fullmatch=True))


@given(names, st.lists(args, max_size=3), st.booleans())
def test_format_then_parse_round_trips(pred, arguments, positive):
    lit = Literal(Atom(pred, tuple(a.replace('"', "'") for a in arguments)), positive)
    assert parse_literal(str(lit)) == lit


def test_a_text_with_an_apostrophe_is_told_to_be_quoted():
    with pytest.raises(CapabilityError) as caught:
        parse_atom("said(We're closed)")
    assert "apostrophes" in str(caught.value.fix) and 'said("' in str(caught.value.fix)
    assert parse_atom('said("We\'re closed.")').args == ("We're closed.",)
