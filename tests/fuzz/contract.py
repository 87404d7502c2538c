"""The answers the fuzz tests allow, the time limit that turns a hang into a failure, and files."""

from __future__ import annotations

import contextlib
import signal
import tempfile
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import TypeVar

from hypothesis import HealthCheck, settings

from lingua_pddl.errors import CapabilityError

T = TypeVar("T")

# Seconds one in-process call may take before it counts as a hang (generous for a 2-core CI).
CALL_LIMIT = 10.0

# Every fuzz test is derandomized and keeps no example database, so that CI is reproducible.
FUZZ = settings(derandomize=True, deadline=None, database=None, print_blob=True,
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large,
                                       HealthCheck.filter_too_much,
                                       HealthCheck.large_base_example])


class _Hang(BaseException):
    # A BaseException, so that no `except Exception` in the code under test swallows it.
    pass


@contextlib.contextmanager
def time_limit(seconds: float = CALL_LIMIT) -> Iterator[None]:
    """Fail (AssertionError) when the block runs longer than `seconds`."""

    def alarm(signum: int, frame: object) -> None:
        raise _Hang

    previous = signal.signal(signal.SIGALRM, alarm)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    except _Hang:
        raise AssertionError(f"no answer within {seconds:g} s (a hang)") from None
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


def answer(call: Callable[[], T], allowed: tuple[type[Exception], ...] = (CapabilityError,),
           ) -> T | Exception:
    """Run `call`; return its value, or the allowed error it raised.

    Any other exception propagates, so that Hypothesis reports and shrinks it. An allowed
    CapabilityError must be one non-empty line (the CLI prints it as its only stderr line).
    """
    with time_limit():
        try:
            return call()
        except allowed as e:
            if isinstance(e, CapabilityError):
                assert_one_line(str(e))
            return e


def assert_one_line(text: str) -> None:
    """A bad-input message: one non-empty line."""
    assert text.strip(), "an empty error message"
    assert "\n" not in text.strip() and "\r" not in text.strip(), \
        f"the error message is not one line: {text!r}"


@contextlib.contextmanager
def scratch() -> Iterator[Path]:
    """A fresh folder for one example's files."""
    with tempfile.TemporaryDirectory(prefix="lingua-fuzz-") as folder:
        yield Path(folder)


def write(folder: Path, name: str, content: str | bytes) -> Path:
    """Write `content` (text as UTF-8) to `folder/name` and return the path."""
    path = folder / name
    path.write_bytes(content.encode("utf-8", "surrogatepass") if isinstance(content, str)
                     else content)
    return path
