"""Independent readers for checking our PDDL text: unified-planning's and the `pddl` package's."""

from __future__ import annotations

import sys
from pathlib import Path


def up_reader_parse(domain_text: str, problem_text: str, tmp: Path):
    from unified_planning.environment import get_environment
    from unified_planning.io import PDDLReader

    get_environment().credits_stream = sys.stderr
    get_environment().error_used_name = False
    import warnings

    (tmp / "domain.pddl").write_text(domain_text)
    (tmp / "problem.pddl").write_text(problem_text)
    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", message="Name .* already defined")
        return PDDLReader().parse_problem(str(tmp / "domain.pddl"), str(tmp / "problem.pddl"))


def pddl_package_parse(domain_text: str, problem_text: str):
    import tempfile

    from pddl import parse_domain, parse_problem

    with tempfile.TemporaryDirectory() as tmp:
        d = Path(tmp) / "domain.pddl"
        p = Path(tmp) / "problem.pddl"
        d.write_text(domain_text)
        p.write_text(problem_text)
        return parse_domain(d), parse_problem(p)


def up_validate(bundle, steps, goal, report):
    """Validate steps with unified-planning's SequentialPlanValidator on our compiled problem.

    Planning-only arguments come from our own report's bindings where it has them; a step our
    validator rejected for its arguments is rejected here too (UP cannot express it).
    """
    import warnings

    from unified_planning.engines import ValidationResultStatus
    from unified_planning.plans import ActionInstance, SequentialPlan
    from unified_planning.shortcuts import PlanValidator

    from lingua_pddl.compiler import to_up_problem
    from lingua_pddl.facts import parse_goal
    from lingua_pddl.task import encode_task, make_task
    from lingua_pddl.validation import ValidationReason

    if report.reason in (ValidationReason.BAD_ARGUMENT, ValidationReason.UNKNOWN_CAPABILITY):
        return False
    task = make_task(bundle.domain, bundle.world, (parse_goal(goal),))
    encoded = encode_task(task)
    problem = to_up_problem(encoded)
    objects = {o.name: o for o in problem.all_objects}
    actions = []
    n_bound = len(report.bindings)
    for i, step in enumerate(steps):
        cap = bundle.domain.capability(step.capability)
        if i < n_bound:
            binding = report.bindings[i]
        else:  # the failing step: planning-only arguments as our validator chose them
            binding = {**{p.name: str(step.args[p.name]) for p in cap.robot_parameters()
                          if p.name in step.args}}
            for p in cap.pddl_parameters():
                if p.name not in binding:
                    pool = sorted(o.name for o in problem.all_objects
                                  if bundle.domain.is_subtype(o.type.name, p.type))
                    binding[p.name] = pool[0]
        args = [objects[encoded.names.symbol(binding[p.name]) if p.is_value else binding[p.name]]
                for p in cap.pddl_parameters()]
        actions.append(ActionInstance(problem.action(cap.name), args))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        with PlanValidator(name="sequential_plan_validator") as validator:
            result = validator.validate(problem, SequentialPlan(actions))
    return result.status is ValidationResultStatus.VALID
