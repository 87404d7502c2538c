"""PDDL text through read_domain_pddl and read_problem_pddl: a value, or a one-line error."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from lingua_pddl.domain import Domain
from lingua_pddl.errors import CapabilityError
from lingua_pddl.pddl_text import read_domain_pddl, read_problem_pddl
from lingua_pddl.world import World

from .contract import FUZZ, answer
from .strategies import mutated_pddl, pddl_pairs, random_pddl

PAIRS = pddl_pairs()
DOMAIN_TEXTS = [d.read_text(encoding="utf-8") for d, _ in PAIRS]


def _readable(pair):
    try:
        domain = read_domain_pddl(pair[0].read_text(encoding="utf-8"), str(pair[0]))
    except CapabilityError:  # outside the supported fragment (elevators: numeric fluents)
        return None
    return domain, pair[1].read_text(encoding="utf-8")


PROBLEMS = [found for found in map(_readable, PAIRS) if found is not None]


def read_domain(text):
    result = answer(lambda: read_domain_pddl(text, "fuzz.pddl"))
    assert isinstance(result, (Domain, CapabilityError))


def read_problem(text, domain):
    result = answer(lambda: read_problem_pddl(text, domain, "fuzz-problem.pddl"))
    assert isinstance(result, (World, CapabilityError))


@settings(FUZZ, max_examples=250)
@given(mutated_pddl(DOMAIN_TEXTS))
def test_mutated_domain_text(text):
    read_domain(text)


@settings(FUZZ, max_examples=150)
@given(random_pddl("domain"))
def test_random_domain_sexpr(text):
    read_domain(text)


@settings(FUZZ, max_examples=200)
@given(st.sampled_from(PROBLEMS).flatmap(
    lambda found: st.tuples(st.just(found[0]), mutated_pddl([found[1]]))))
def test_mutated_problem_text(case):
    domain, text = case
    read_problem(text, domain)


@settings(FUZZ, max_examples=100)
@given(st.sampled_from([d for d, _ in PROBLEMS]), random_pddl("problem"))
def test_random_problem_sexpr(domain, text):
    read_problem(text, domain)


@settings(FUZZ, max_examples=60)
@given(st.text(max_size=80))
def test_any_text_as_domain(text):
    read_domain(text)


@pytest.mark.parametrize("requirements", [
    ":adl", ":fluents", ":durative-actions", ":derived-predicates", ":foo", "", ":strips :strips",
    "strips", "(:typing)", ":universal-preconditions :conditional-effects",
])
def test_unknown_requirements(requirements):
    base = DOMAIN_TEXTS[0]
    read_domain(base.replace("(:requirements", f"(:requirements {requirements}", 1))


@pytest.mark.parametrize("text", [
    "", "(", ")", "()", "(define)", "(define ())", "(define (domain))", "(define (domain d) ())",
    "(define (domain d) (:predicates ()))", "(define (domain d) (:action))",
    "(define (domain d) (:action a :parameters))", "(define (domain d) (:action a :effect))",
    "(define (domain d) (:types a - (either b c)))", "(define (domain d) (:types a -))",
    "(define (domain d) (:predicates (p ?x - )))", "(define (domain d) (:constants - t))",
    "(define (domain d) (:functions (total-cost) - number) (:action a :effect "
    "(increase (total-cost) x)))",
    "(define (domain d) (:predicates (p)) (:action a :precondition (not) :effect (p)))",
    "(define (domain d) (:predicates (p)) (:action a :precondition (= ?x) :effect (p)))",
    "(define (domain d) (:predicates (p)) (:action a :effect (and (p) (not (p)))))",
    "(define (domain d) (:predicates (p ?x)) (:action a :parameters (?x) :effect ((p ?x))))",
    "(define (domain ?x) (:predicates (p)) (:action a :effect (p)))",
    "(define (domain object) (:predicates (p)) (:action and :effect (p)))",
    "(DEFINE (DOMAIN D) (:PREDICATES (P)) (:ACTION A :EFFECT (P)))",
    "(define (domain d)) trailing", "; only a comment", "(define (domain d) ; open",
])
def test_odd_domain_texts(text):
    read_domain(text)


@pytest.mark.parametrize("text", [
    "(define (problem p))", "(define (problem p) (:domain))", "(define (problem p) (:init ()))",
    "(define (problem p) (:init (not)))", "(define (problem p) (:init (and)))",
    "(define (problem p) (:goal))", "(define (problem p) (:goal ()))",
    "(define (problem p) (:goal (and)))", "(define (problem p) (:objects a - ))",
    "(define (problem p) (:init (= (total-cost))))", "(define (problem p) (:init 5))",
    "(define (problem p) (:goal (not (and))))",
])
def test_odd_problem_texts(text):
    read_problem(text, PROBLEMS[0][0])
