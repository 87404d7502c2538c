# SPDX-License-Identifier: MIT
"""lingua_pddl: plans a robot can run, proven against what it declared it can do."""

from lingua_pddl.domain import Capability, Constant, Domain, Invocation, Param, Predicate, TypeDef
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
from lingua_pddl.task import EncodedTask, PlanningTask, encode_task, make_task
from lingua_pddl.validation import ValidationReason, ValidationReport, validate_plan
from lingua_pddl.world import World, WorldObject

__all__ = [
    "PLANNERS",
    "Atom",
    "BackendUnavailableError",
    "CallbackExecutor",
    "Capability",
    "CapabilityError",
    "CapabilityRegistry",
    "Constant",
    "DialogueContext",
    "Domain",
    "DomainBundle",
    "EncodedTask",
    "Equality",
    "ExecutionError",
    "ExecutionReport",
    "GoalSpec",
    "GoalStatus",
    "InstructionResult",
    "InterpretationError",
    "Invocation",
    "LinguaPddlError",
    "Literal",
    "Param",
    "PddlSyntaxError",
    "PlanResult",
    "PlanStatus",
    "PlanningError",
    "PlanningTask",
    "Predicate",
    "RecoveryPolicy",
    "RulesInterpreter",
    "SimulatedExecutor",
    "Step",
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
    "make_task",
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
