"""The command line on bad files and odd arguments: a documented exit code, never a traceback.

DESIGN.md: 0 planned; 10 not planned; 11 execution failed; 2 bad input (one line on stderr);
3 environment. `solve` also uses Fast Downward's 12 (unsolved, incomplete) and 23 (out of time),
as ExitCode documents. A few cases run the real console entry point in a subprocess; the argument
fuzz runs cli.main in-process (the same code, without the start-up cost).
"""

from __future__ import annotations

import contextlib
import io
import logging
import subprocess
import sys
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from lingua_pddl import cli

from .contract import FUZZ, assert_one_line, scratch, time_limit, write
from .strategies import ROOT, pddl_pairs

EXIT_CODES = {0, 2, 3, 10, 11}
SOLVE_EXIT_CODES = EXIT_CODES | {12, 23}
HOUSEHOLD_YAML = str(ROOT / "domains" / "household.yaml")
BLOCKS = ROOT / "domains" / "blocksworld"
PAIR = pddl_pairs()[-1]

# Files every argument-fuzz example can name, written fresh into its folder.
FILES = {
    "nested.yaml": "name: x\npredicates:\n  - name: p\n    args: [[a]]\n",
    "latin1.yaml": b"name: caf\xe9\n",
    "int-keys.yaml": "name: x\n1: 2\n",
    "facts5.yaml": "objects: {}\nfacts: 5\n",
    "goal-nested.yaml": "objects: {kitchen: place}\nfacts: []\ngoal: [[[robot_at(kitchen)]]]\n",
    "steps5.json": '{"steps": 5}',
    "plan.txt": "(navigate_to kitchen living_room)\n",
    "plan-bytes.txt": b"(navigate_to \xff)\n",
    "replies.json": '[{"status": "planned", "stages": [[{"predicate": "hand_empty"}]]}]',
    "replies-dict.json": '{"status": "stop"}',
    "replies-bytes.json": b"[\xff]",
    "cut.pddl": BLOCKS.joinpath("domain.pddl").read_text(encoding="utf-8")[:300],
    "empty.pddl": "",
}


def run_main(argv: list[str], stdin: str = "") -> tuple[int, str, str]:
    """cli.main in-process: (exit code, stdout, stderr); logging is restored afterwards."""
    out, err = io.StringIO(), io.StringIO()
    root = logging.getLogger()
    handlers, level, old_stdin = root.handlers[:], root.level, sys.stdin
    sys.stdin = io.StringIO(stdin)
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err), time_limit(30):
            try:
                code = cli.main(argv)
            except SystemExit as e:  # argparse --help
                code = e.code if isinstance(e.code, int) else 2
    finally:
        sys.stdin = old_stdin
        root.handlers[:] = handlers
        root.setLevel(level)
    return code, out.getvalue(), err.getvalue()


def check_contract(argv: list[str], code: int, err: str) -> None:
    allowed = SOLVE_EXIT_CODES if "solve" in argv else EXIT_CODES
    assert code in allowed, f"exit code {code} for {argv}: {err[-2000:]}"
    assert "Traceback" not in err, err
    if code == 2:
        assert_one_line(err)


@st.composite
def argvs(draw, folder: Path):
    """An lingua-plan command line over bundled domains, the FILES and odd option values."""
    f = {name: str(folder / name) for name in FILES}
    domains = st.sampled_from(["household", "humanoid", "blocksworld", "drone", "nosuch", "",
                               HOUSEHOLD_YAML, f["nested.yaml"], f["latin1.yaml"],
                               f["int-keys.yaml"], f["cut.pddl"], str(folder)])
    goals = st.sampled_from(["hand_empty", "item_at(red_cup,user)", "holding(bottle)",
                             "robot_at(table)", "waited(10)", "waited(abc)", "on(a,b)", "",
                             "not hand_empty", "item_at(", "x(\x7f)", "spoken(hi), waited(-1)"])
    numbers = st.sampled_from(["1", "0", "-1", "nan", "inf", "abc", "1e-9", "2"])
    command = draw(st.sampled_from(["plan", "plan", "plan", "validate", "export", "check",
                                    "solve", "chat"]))
    options = {
        "--domain": domains, "--problem": st.sampled_from([
            f["facts5.yaml"], f["goal-nested.yaml"], f["latin1.yaml"], f["empty.pddl"],
            str(BLOCKS / "problem.pddl"), "missing.yaml"]),
        "--goal": goals, "--tags": st.sampled_from(["", ",", "locomotion", "nosuch"]),
        "--all-tags": st.none(), "--planner": st.sampled_from(["auto", "pyperplan", "nosuch"]),
        "--optimal": st.none(), "--timeout": numbers, "--json": st.none(),
        "--explain": st.none(), "--execute": st.sampled_from(["sim", "real"]),
        "--fail": st.sampled_from(["pick_up", "pick_up:x", "nosuch:1", "pick_up:-1", ":",
                                   "navigate_to:99"]),
        "--retries": numbers, "--replans": numbers, "--step-timeout": numbers,
        "--step-duration": st.sampled_from(["0", "-1", "nan", "abc"]),
        "--fallback": st.sampled_from(["speak", "nosuch"]),
        "--events": st.sampled_from(["jsonl", "xml"]),
        "--backend": st.sampled_from(["rules", "scripted", "nosuch", "rules+scripted",
                                      "rules+nosuch", "+", "scripted+rules"]),
        "--replies": st.sampled_from([f["replies.json"], f["replies-dict.json"],
                                      f["replies-bytes.json"], "missing.json"]),
        "--repairs": numbers, "--out": st.just(str(folder / "out")), "--strips": st.none(),
        "--plan-file": st.just(str(folder / "plan.out")),
    }
    allowed = {
        "plan": ["--domain", "--problem", "--goal", "--tags", "--all-tags", "--planner",
                 "--optimal", "--timeout", "--json", "--explain", "--execute", "--fail",
                 "--retries", "--replans", "--step-timeout", "--step-duration", "--fallback",
                 "--events", "--backend", "--replies", "--repairs"],
        "validate": ["--domain", "--problem", "--goal", "--tags", "--json"],
        "export": ["--domain", "--problem", "--goal", "--tags", "--out", "--strips"],
        "check": ["--domain", "--problem", "--json"],
        "solve": ["--planner", "--optimal", "--timeout", "--plan-file"],
        "chat": ["--domain", "--problem", "--tags", "--planner", "--optimal", "--timeout",
                 "--json", "--explain", "--backend", "--replies", "--repairs"],
    }[command]
    argv = [command]
    if command != "solve":
        argv += ["--domain", draw(domains)]
    for name in draw(st.lists(st.sampled_from(allowed), max_size=6)):
        value = draw(options[name])
        argv += [name] if value is None else [name, value]
    if command == "plan" and draw(st.booleans()):
        argv.insert(1, draw(st.sampled_from(["bring me the red cup", "go to the table",
                                             "pick up the cup", "blorp", "", "stop",
                                             "wait 5 seconds"])))
    elif command == "validate":
        argv.append(draw(st.sampled_from([f["steps5.json"], f["plan.txt"],
                                          f["plan-bytes.txt"], "missing.txt"])))
    elif command == "solve":
        argv += [draw(st.sampled_from([str(PAIR[0]), f["cut.pddl"], f["empty.pddl"]])),
                 draw(st.sampled_from([str(PAIR[1]), f["empty.pddl"], f["cut.pddl"]]))]
    return argv


@settings(FUZZ, max_examples=80)
@given(st.data(), st.text(max_size=40))
def test_command_lines(data, stdin):
    with scratch() as folder:
        for name, content in FILES.items():
            write(folder, name, content)
        argv = data.draw(argvs(folder))
        code, _, err = run_main(argv, stdin)
        check_contract(argv, code, err)


def run_process(argv: list[str], stdin: str = "") -> tuple[int, str]:
    proc = subprocess.run([sys.executable, "-m", "lingua_pddl.cli", *argv], input=stdin,
                          capture_output=True, text=True, timeout=60, cwd=ROOT)
    return proc.returncode, proc.stderr


@pytest.mark.parametrize(("argv", "stdin"), [
    (["check", "--domain", "{nested.yaml}"], ""),
    (["check", "--domain", "{latin1.yaml}"], ""),
    (["check", "--domain", "{int-keys.yaml}"], ""),
    (["plan", "--domain", "household", "--problem", "{facts5.yaml}", "--goal", "hand_empty"], ""),
    (["plan", "--domain", "household", "--problem", "{goal-nested.yaml}"], ""),
    (["validate", "--domain", "household", "--goal", "hand_empty", "{steps5.json}"], ""),
    (["validate", "--domain", "household", "--goal", "hand_empty", "{plan-bytes.txt}"], ""),
    (["plan", "do it", "--domain", "household", "--backend", "scripted", "--replies",
      "{replies-bytes.json}"], ""),
    (["plan", "do it", "--domain", "household", "--backend", "scripted", "--replies",
      "{replies-dict.json}"], ""),
    (["solve", "{cut.pddl}", str(BLOCKS / "problem.pddl")], ""),
    (["plan", "--domain", "household", "--goal", "item_at(red_cup,user)", "--execute", "sim",
      "--step-duration", "nan"], ""),
    (["chat", "--domain", "household", "--json"], "bring me the red cup\n\x00\n¶ and it\nstop\n"),
])
def test_console_entry_point(argv, stdin):
    with scratch() as folder:
        for name, content in FILES.items():
            write(folder, name, content)
        for name in FILES:
            argv = [a.replace("{" + name + "}", str(folder / name)) for a in argv]
        code, err = run_process(argv, stdin)
        check_contract(argv, code, err)
