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
    from pddl import parse_domain, parse_problem

    import tempfile

    with tempfile.TemporaryDirectory() as tmp:
        d = Path(tmp) / "domain.pddl"
        p = Path(tmp) / "problem.pddl"
        d.write_text(domain_text)
        p.write_text(problem_text)
        return parse_domain(d), parse_problem(p)
