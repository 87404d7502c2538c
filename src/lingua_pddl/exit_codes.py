# SPDX-License-Identifier: MIT
"""Exit codes of lingua-plan (the documented contract)."""

from __future__ import annotations

import enum


class ExitCode(enum.IntEnum):
    """Exit codes; `solve` uses Fast Downward's classes for its search outcomes."""

    OK = 0
    INTERNAL_ERROR = 1  # a bug in lingua-plan: one line on stderr, the traceback with -vv
    NOT_PLANNED = 10  # ambiguous, not understood, unsolvable, stop, timeout; invalid plan
    EXECUTION_FAILED = 11
    BAD_INPUT = 2  # unreadable or invalid domain, problem, plan or arguments
    ENVIRONMENT = 3  # a backend or planner that is missing, unreachable or crashed
    # `solve` only, as Fast Downward's driver reports them:
    UNSOLVED_INCOMPLETE = 12
    OUT_OF_TIME = 23
