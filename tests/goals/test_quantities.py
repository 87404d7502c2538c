"""Numbers and quantities in words, converted to a parameter's unit."""

import pytest

from lingua_pddl.domain import Param
from lingua_pddl.goals.quantities import convert, find_quantities, param_unit, parse_number


@pytest.mark.parametrize(("text", "value", "used"), [
    ("3", 3, 1), ("2.5", 2.5, 1), ("ten", 10, 1), ("twenty five", 25, 2),
    ("a hundred and twenty", 120, 4), ("two hundred fifty", 250, 3),
    ("three thousand two hundred", 3200, 4), ("two and a half", 2.5, 4), ("a couple of", 2, 3),
    ("a dozen", 12, 2), ("ten five", 10, 1),
])
def test_parse_number(text, value, used):
    assert parse_number(text.split(), 0) == (value, used)


def test_no_number():
    assert parse_number(["the"], 0) is None
    assert find_quantities(["the", "red", "one"]) == [
        q for q in find_quantities(["the", "red", "one"]) if q.unit is None]


@pytest.mark.parametrize(("text", "value", "unit"), [
    ("for half an hour", 0.5, "hour"), ("wait a minute", 1, "minute"),
    ("take 15 percent off", 15, "percent"), ("mark it down to half price", 50, "percent"),
    ("at 1.5 metres per second", 1.5, "metres"), ("to 30 newton metres", 30, "newton metres"),
])
def test_find_quantities(text, value, unit):
    (q,) = find_quantities(text.split())
    assert (q.value, q.unit) == (value, unit)


@pytest.mark.parametrize(("description", "text", "value"), [
    ("minutes", "half an hour", 30), ("seconds", "two minutes", 120),
    ("the discount in percent", "twenty percent", 20), ("metres per second", "3.6 km per hour", 1),
    ("degrees", "180 degrees", 180),
])
def test_convert_to_the_parameter_unit(description, text, value):
    param = Param(name="p", type="float", description=description)
    (q,) = find_quantities(text.split())
    assert convert(q, param) == pytest.approx(value)


def test_dimensions_that_differ_do_not_convert():
    param = Param(name="p", type="float", description="seconds")
    (q,) = find_quantities(["5", "metres"])
    assert param_unit(param) == ("time", 1.0) and convert(q, param) is None
