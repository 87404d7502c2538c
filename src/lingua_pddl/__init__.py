# SPDX-License-Identifier: MIT
"""lingua_pddl: plans a robot can run, proven against what it declared it can do.

The names below are imported when first used, so that `lingua-plan` can start a planner
process before the domain model is loaded.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from lingua_pddl.constraints import Constraints, StepPattern, parse_constraints
    from lingua_pddl.domain import (
        Capability,
        Constant,
        Domain,
        Invocation,
        Param,
        Predicate,
        TypeDef,
    )
    from lingua_pddl.errors import (
        BackendUnavailableError,
        CapabilityError,
        ExecutionError,
        InterpretationError,
        LinguaPddlError,
        PddlSyntaxError,
        PlanningError,
    )
    from lingua_pddl.executors import (
        CallbackExecutor,
        ExecutionReport,
        RecoveryPolicy,
        SimulatedExecutor,
        StepPolicy,
        dry_run,
        execute_plan,
    )
    from lingua_pddl.facts import Atom, Equality, Literal, parse_goal, parse_literal
    from lingua_pddl.goals import DialogueContext, GoalSpec, GoalStatus, RulesInterpreter
    from lingua_pddl.goals.interpreter import (
        FallbackInterpreter,
        Interpreter,
        ModelInterpreter,
        make_interpreter,
    )
    from lingua_pddl.loading import DomainBundle, bundled_domains, load_domain, load_world
    from lingua_pddl.pddl_text import (
        read_domain_pddl,
        read_problem_pddl,
        write_domain_pddl,
        write_problem_pddl,
    )
    from lingua_pddl.pipeline import (
        InstructionResult,
        PlanResult,
        chain,
        find_plan,
        plan_from_text,
        validate_task_plan,
    )
    from lingua_pddl.plan import Step
    from lingua_pddl.planners.base import PLANNERS, PlanStatus, available_planners, get_planner
    from lingua_pddl.registry import CapabilityRegistry
    from lingua_pddl.session import Session
    from lingua_pddl.settings import PlanSettings
    from lingua_pddl.task import EncodedTask, PlanningTask, encode_task, make_task
    from lingua_pddl.validation import ValidationReason, ValidationReport, validate_plan
    from lingua_pddl.world import World, WorldObject

# name -> the module that defines it
_WHERE = {
    "Constraints": "lingua_pddl.constraints",
    "StepPattern": "lingua_pddl.constraints",
    "parse_constraints": "lingua_pddl.constraints",
    "Capability": "lingua_pddl.domain",
    "Constant": "lingua_pddl.domain",
    "Domain": "lingua_pddl.domain",
    "Invocation": "lingua_pddl.domain",
    "Param": "lingua_pddl.domain",
    "Predicate": "lingua_pddl.domain",
    "TypeDef": "lingua_pddl.domain",
    "BackendUnavailableError": "lingua_pddl.errors",
    "CapabilityError": "lingua_pddl.errors",
    "ExecutionError": "lingua_pddl.errors",
    "InterpretationError": "lingua_pddl.errors",
    "LinguaPddlError": "lingua_pddl.errors",
    "PddlSyntaxError": "lingua_pddl.errors",
    "PlanningError": "lingua_pddl.errors",
    "CallbackExecutor": "lingua_pddl.executors",
    "ExecutionReport": "lingua_pddl.executors",
    "RecoveryPolicy": "lingua_pddl.executors",
    "SimulatedExecutor": "lingua_pddl.executors",
    "StepPolicy": "lingua_pddl.executors",
    "dry_run": "lingua_pddl.executors",
    "execute_plan": "lingua_pddl.executors",
    "Atom": "lingua_pddl.facts",
    "Equality": "lingua_pddl.facts",
    "Literal": "lingua_pddl.facts",
    "parse_goal": "lingua_pddl.facts",
    "parse_literal": "lingua_pddl.facts",
    "DialogueContext": "lingua_pddl.goals",
    "GoalSpec": "lingua_pddl.goals",
    "GoalStatus": "lingua_pddl.goals",
    "RulesInterpreter": "lingua_pddl.goals",
    "FallbackInterpreter": "lingua_pddl.goals.interpreter",
    "Interpreter": "lingua_pddl.goals.interpreter",
    "ModelInterpreter": "lingua_pddl.goals.interpreter",
    "make_interpreter": "lingua_pddl.goals.interpreter",
    "DomainBundle": "lingua_pddl.loading",
    "bundled_domains": "lingua_pddl.loading",
    "load_domain": "lingua_pddl.loading",
    "load_world": "lingua_pddl.loading",
    "read_domain_pddl": "lingua_pddl.pddl_text",
    "read_problem_pddl": "lingua_pddl.pddl_text",
    "write_domain_pddl": "lingua_pddl.pddl_text",
    "write_problem_pddl": "lingua_pddl.pddl_text",
    "InstructionResult": "lingua_pddl.pipeline",
    "PlanResult": "lingua_pddl.pipeline",
    "chain": "lingua_pddl.pipeline",
    "find_plan": "lingua_pddl.pipeline",
    "plan_from_text": "lingua_pddl.pipeline",
    "validate_task_plan": "lingua_pddl.pipeline",
    "Step": "lingua_pddl.plan",
    "PLANNERS": "lingua_pddl.planners.base",
    "PlanStatus": "lingua_pddl.planners.base",
    "available_planners": "lingua_pddl.planners.base",
    "get_planner": "lingua_pddl.planners.base",
    "CapabilityRegistry": "lingua_pddl.registry",
    "EncodedTask": "lingua_pddl.task",
    "PlanningTask": "lingua_pddl.task",
    "encode_task": "lingua_pddl.task",
    "make_task": "lingua_pddl.task",
    "Session": "lingua_pddl.session",
    "PlanSettings": "lingua_pddl.settings",
    "ValidationReason": "lingua_pddl.validation",
    "ValidationReport": "lingua_pddl.validation",
    "validate_plan": "lingua_pddl.validation",
    "World": "lingua_pddl.world",
    "WorldObject": "lingua_pddl.world",
}


def __getattr__(name: str) -> Any:
    module = _WHERE.get(name)
    if module is None:
        raise AttributeError(f"module 'lingua_pddl' has no attribute {name!r}")
    value = getattr(importlib.import_module(module), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(__all__)


__all__ = [
    "PLANNERS",
    "Atom",
    "BackendUnavailableError",
    "CallbackExecutor",
    "Capability",
    "CapabilityError",
    "CapabilityRegistry",
    "Constant",
    "Constraints",
    "DialogueContext",
    "Domain",
    "DomainBundle",
    "EncodedTask",
    "Equality",
    "ExecutionError",
    "ExecutionReport",
    "FallbackInterpreter",
    "GoalSpec",
    "GoalStatus",
    "InstructionResult",
    "InterpretationError",
    "Interpreter",
    "Invocation",
    "LinguaPddlError",
    "Literal",
    "ModelInterpreter",
    "Param",
    "PddlSyntaxError",
    "PlanResult",
    "PlanSettings",
    "PlanStatus",
    "PlanningError",
    "PlanningTask",
    "Predicate",
    "RecoveryPolicy",
    "RulesInterpreter",
    "Session",
    "SimulatedExecutor",
    "Step",
    "StepPattern",
    "StepPolicy",
    "TypeDef",
    "ValidationReason",
    "ValidationReport",
    "World",
    "WorldObject",
    "available_planners",
    "bundled_domains",
    "chain",
    "dry_run",
    "encode_task",
    "execute_plan",
    "find_plan",
    "get_planner",
    "load_domain",
    "load_world",
    "make_interpreter",
    "make_task",
    "parse_constraints",
    "parse_goal",
    "parse_literal",
    "plan_from_text",
    "read_domain_pddl",
    "read_problem_pddl",
    "validate_plan",
    "validate_task_plan",
    "write_domain_pddl",
    "write_problem_pddl",
]
