# SPDX-License-Identifier: MIT
"""Planners: interchangeable engines behind one Protocol, registered by their CLI names."""

from lingua_pddl.planners.base import (
    PLANNERS,
    Planner,
    PlanStatus,
    SearchResult,
    available_planners,
    get_planner,
)

__all__ = ["PLANNERS", "PlanStatus", "Planner", "SearchResult", "available_planners",
           "get_planner"]
