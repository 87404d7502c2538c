# SPDX-License-Identifier: MIT
"""Compile an encoded task to a unified-planning Problem.

The problem serves any UP engine and checks against UP's own validator. unified-planning is
imported here, lazily, and nowhere on the default planning path.
"""

from __future__ import annotations

import sys
import warnings
from typing import Any

from lingua_pddl.errors import BackendUnavailableError, CapabilityError
from lingua_pddl.task import EncodedTask

INSTALL = "pip install unified-planning"


def up_environment() -> Any:
    """UP's global environment, with engine credits sent to stderr (never into --json)."""
    try:
        from unified_planning.environment import get_environment
    except ImportError as e:
        raise BackendUnavailableError("unified-planning is not installed", install=INSTALL) from e
    env = get_environment()
    env.credits_stream = sys.stderr
    # PDDL keeps types, predicates and actions in separate namespaces (household has both a
    # type and an action called `place`); UP refuses that unless told otherwise.
    env.error_used_name = False
    return env


def to_up_problem(task: EncodedTask) -> Any:
    """Build a `unified_planning.model.Problem` equivalent to the encoded task.

    Raises:
        BackendUnavailableError: when unified-planning is not installed.
        CapabilityError: for a domain beyond the conjunctive fragment (ADL is refused here
            rather than compiled partially).
    """
    if not task.domain.is_conjunctive:
        raise CapabilityError(f"domain {task.domain.name!r} uses ADL (formulas, conditional "
                              "effects, cost functions or derived predicates), which the "
                              "unified-planning compilation does not cover",
                              fix="use --planner fast-downward")
    with warnings.catch_warnings():
        # UP warns about a type and an action sharing a name; PDDL allows it (see above).
        warnings.filterwarnings("ignore", message="Name .* already defined")
        return _to_up_problem(task)


def _to_up_problem(task: EncodedTask) -> Any:
    up_environment()
    from unified_planning.model import Fluent, InstantaneousAction, Object, Problem
    from unified_planning.model.metrics import MinimizeActionCosts
    from unified_planning.shortcuts import BoolType, Equals, Int, Not, Real, UserType

    domain = task.domain
    user_types: dict[str, Any] = {}

    def up_type(name: str) -> Any:
        if name == "object":
            if "object" not in user_types:
                user_types["object"] = UserType("object")
            return user_types["object"]
        if name not in user_types:
            parent = next((t.parent for t in domain.types if t.name == name), "object")
            user_types[name] = UserType(name, up_type(parent))
        return user_types[name]

    problem = Problem(domain.name)
    fluents = {}
    for pred in domain.predicates:
        fluent = Fluent(pred.name, BoolType(), **{f"a{i}": up_type(t) for i, t in
                                                  enumerate(pred.args)})
        fluents[pred.name] = fluent
        problem.add_fluent(fluent, default_initial_value=False)
    objects = {}
    for c in domain.constants:
        objects[c.name] = Object(c.name, up_type(c.type))
    for name, type_name in task.objects:
        objects[name] = Object(name, up_type(type_name))
    problem.add_objects(objects.values())
    costs = {}
    for cap in domain.capabilities:
        params = cap.pddl_parameters()
        action = InstantaneousAction(cap.name, **{p.name: up_type(p.type) for p in params})
        names = {p.name for p in params}

        def term(arg: str, action: Any = action, names: set[str] = names) -> Any:
            return action.parameter(arg) if arg in names else objects[arg]

        for atom in cap.preconditions:
            action.add_precondition(fluents[atom.predicate](*(term(a) for a in atom.args)))
        for atom in cap.negative_preconditions:
            action.add_precondition(Not(fluents[atom.predicate](*(term(a) for a in atom.args))))
        for eq in cap.equalities:
            same = Equals(term(eq.left), term(eq.right))
            action.add_precondition(same if eq.equal else Not(same))
        for atom in cap.delete_effects:
            action.add_effect(fluents[atom.predicate](*(term(a) for a in atom.args)), False)
        for atom in cap.add_effects:
            action.add_effect(fluents[atom.predicate](*(term(a) for a in atom.args)), True)
        problem.add_action(action)
        costs[action] = Int(int(cap.cost)) if float(cap.cost).is_integer() else Real(cap.cost)
    for atom in task.init:
        problem.set_initial_value(fluents[atom.predicate](*(objects[a] for a in atom.args)), True)
    for lit in task.goal:
        fact = fluents[lit.atom.predicate](*(objects[a] for a in lit.atom.args))
        problem.add_goal(fact if lit.positive else Not(fact))
    if not task.unit_cost:
        problem.add_quality_metric(MinimizeActionCosts(costs))
    return problem
