# SPDX-License-Identifier: MIT
"""The language front end: text -> GoalSpec (goal stages, bindings, values), never actions."""

from lingua_pddl.goals.context import DialogueContext
from lingua_pddl.goals.rules import RulesInterpreter, RulesReader, interpret_request
from lingua_pddl.goals.spec import Ambiguity, GoalSpec, GoalStatus

__all__ = ["Ambiguity", "DialogueContext", "GoalSpec", "GoalStatus", "RulesInterpreter",
           "RulesReader", "interpret_request"]
