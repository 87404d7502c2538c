# SPDX-License-Identifier: MIT
"""Any unified-planning engine, by its UP name.

`--planner up:NAME`, or a name we do not register ourselves, selects it. Features the engine
lacks are compiled away with UP's compilers and the plan is mapped back.
"""

from __future__ import annotations

import logging
import warnings
from typing import Any

from lingua_pddl.compiler import to_up_problem, up_environment
from lingua_pddl.errors import BackendUnavailableError
from lingua_pddl.planners.base import PlanStatus, SearchResult
from lingua_pddl.task import EncodedTask

logger = logging.getLogger(__name__)

# The compilations tried, in order, when an engine does not support a problem as it is.
_COMPILATIONS = ("CONDITIONAL_EFFECTS_REMOVING", "DISJUNCTIVE_CONDITIONS_REMOVING",
                 "NEGATIVE_CONDITIONS_REMOVING", "GROUNDING")


class UPPlanner:
    """A unified-planning OneshotPlanner engine."""

    def __init__(self, name: str) -> None:
        self.engine = name.removeprefix("up:")
        self.name = f"up:{self.engine}"
        env = up_environment()
        if self.engine not in env.factory.engines:
            known = ", ".join(sorted(e for e in env.factory.engines
                                     if env.factory.engine(e).is_oneshot_planner()))
            raise BackendUnavailableError(
                f"no planner or unified-planning engine named {self.engine!r} (installed UP "
                f"engines: {known})", install=f"pip install up-{self.engine}")

    def _engine_name(self, optimal: bool) -> str:
        env = up_environment()
        if optimal and f"{self.engine}-opt" in env.factory.engines:
            return f"{self.engine}-opt"
        return self.engine

    def solve(self, task: EncodedTask, *, optimal: bool = False,
              timeout: float | None = None) -> SearchResult:
        """Search with the UP engine; see the Planner protocol.

        Raises:
            BackendUnavailableError: when optimal plans are asked of an engine without that
                guarantee.
        """
        from unified_planning.exceptions import UPException

        try:
            return self._solve(task, optimal, timeout)
        except BackendUnavailableError:
            raise
        except (UPException, RuntimeError, OSError, AttributeError, ValueError) as e:
            # A crash inside unified-planning or the engine is reported as a value.
            return SearchResult(status=PlanStatus.ERROR, planner=self.name,
                                reason=f"{self.engine} failed: {type(e).__name__}: {e}")

    def _solve(self, task: EncodedTask, optimal: bool, timeout: float | None) -> SearchResult:
        from unified_planning.engines import (
            CompilationKind,
            OptimalityGuarantee,
            PlanGenerationResultStatus,
        )
        from unified_planning.shortcuts import Compiler, OneshotPlanner

        problem = to_up_problem(task)
        engine_name = self._engine_name(optimal)
        mappers = []
        with OneshotPlanner(name=engine_name) as planner:
            if optimal and not planner.satisfies(OptimalityGuarantee.SOLVED_OPTIMALLY):
                raise BackendUnavailableError(
                    f"unified-planning engine {engine_name!r} does not guarantee optimal plans",
                    install="drop --optimal or choose an optimal engine")
            if not planner.supports(problem.kind) and problem.quality_metrics:
                if optimal:
                    return SearchResult(status=PlanStatus.ERROR, planner=self.name,
                                        reason=f"{engine_name} does not support action costs")
                # Costs do not change which plans are valid; a satisficing engine may ignore them.
                problem.clear_quality_metrics()
            for kind_name in _COMPILATIONS:
                if planner.supports(problem.kind):
                    break
                kind = getattr(CompilationKind, kind_name)
                if not _uses(problem, kind_name):
                    continue
                with Compiler(problem_kind=problem.kind, compilation_kind=kind) as compiler:
                    compiled = compiler.compile(problem, kind)
                problem = compiled.problem
                mappers.append(compiled.map_back_action_instance)
            if not planner.supports(problem.kind):
                return SearchResult(status=PlanStatus.ERROR, planner=self.name,
                                    reason=f"{engine_name} does not support this problem")
            logger.info("solving with unified-planning engine %s", engine_name)
            with warnings.catch_warnings(record=True) as caught:
                warnings.simplefilter("always")
                result = planner.solve(problem, timeout=timeout)
            for w in caught:
                logger.warning("%s: %s", engine_name, w.message)
        status = result.status
        if status in (PlanGenerationResultStatus.SOLVED_SATISFICING,
                      PlanGenerationResultStatus.SOLVED_OPTIMALLY):
            actions = []
            for ai in result.plan.actions:
                for back in reversed(mappers):
                    ai = back(ai)
                actions.append((ai.action.name, tuple(str(p) for p in ai.actual_parameters)))
            return SearchResult(status=PlanStatus.PLANNED, planner=self.name,
                                actions=tuple(actions), optimal=optimal)
        mapping = {
            PlanGenerationResultStatus.UNSOLVABLE_PROVEN: PlanStatus.UNSOLVABLE,
            PlanGenerationResultStatus.UNSOLVABLE_INCOMPLETELY: PlanStatus.UNSOLVED,
            PlanGenerationResultStatus.TIMEOUT: PlanStatus.TIMEOUT,
        }
        return SearchResult(status=mapping.get(status, PlanStatus.ERROR), planner=self.name,
                            reason=f"{engine_name}: {status.name.lower()}")


def _uses(problem: Any, kind_name: str) -> bool:
    kind = problem.kind
    checks = {
        "CONDITIONAL_EFFECTS_REMOVING": kind.has_conditional_effects,
        "DISJUNCTIVE_CONDITIONS_REMOVING": kind.has_disjunctive_conditions,
        "NEGATIVE_CONDITIONS_REMOVING": kind.has_negative_conditions,
        "GROUNDING": lambda: True,
    }
    return bool(checks[kind_name]())
