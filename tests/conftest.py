"""Shared fixtures: bundled domains, the --slow and --update-goldens options, planner markers."""

from __future__ import annotations

import importlib.util
import os
from pathlib import Path

import pytest
from hypothesis import settings

from lingua_pddl.facts import parse_goal
from lingua_pddl.loading import load_domain
from lingua_pddl.task import make_task

# CI runs the property tests derandomized, so that a red build is reproducible; locally they
# explore new examples on every run.
settings.register_profile("ci", derandomize=True, print_blob=True)
if os.environ.get("CI"):
    settings.load_profile("ci")

ROOT = Path(__file__).resolve().parents[1]
IPC = ROOT / "benchmarks" / "data" / "ipc"


def pytest_addoption(parser: pytest.Parser) -> None:
    parser.addoption("--slow", action="store_true", help="run slow tests")
    parser.addoption("--update-goldens", action="store_true",
                     help="rewrite tests/golden/ from the current writer")


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    has_fd = importlib.util.find_spec("up_fast_downward") is not None
    for item in items:
        if "slow" in item.keywords and not config.getoption("--slow"):
            item.add_marker(pytest.mark.skip(reason="slow: run with --slow"))
        for mark in item.iter_markers("planner"):
            if mark.args and mark.args[0] == "fast-downward" and not has_fd:
                item.add_marker(pytest.mark.skip(reason="fast-downward extra not installed"))


@pytest.fixture(autouse=True, scope="session")
def _domain_cache(tmp_path_factory: pytest.TempPathFactory):
    """The command line's domain cache in a folder of this test session, not the user's."""
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("LINGUA_PDDL_CACHE_DIR", str(tmp_path_factory.mktemp("domain-cache")))
        yield


@pytest.fixture
def update_goldens(request: pytest.FixtureRequest) -> bool:
    return bool(request.config.getoption("--update-goldens"))


@pytest.fixture(scope="session")
def humanoid():
    return load_domain("humanoid")


@pytest.fixture(scope="session")
def household():
    return load_domain("household")


def task_for(name: str, *goals: str, **kwargs):
    """A PlanningTask on a bundled domain's own world, one stage per goal string."""
    bundle = load_domain(name)
    return make_task(bundle.domain, bundle.world, tuple(parse_goal(g) for g in goals), **kwargs)
