"""The command line: JSON contract, exit codes, --help examples, solve/export/validate/check."""

import json
import re
import subprocess
import sys
from pathlib import Path

import pytest

from lingua_pddl import cli
from lingua_pddl.planners.fast_downward import driver_path

from .conftest import IPC, ROOT


def run(capsys, *argv):
    code = cli.main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_optimal_json_for_the_cup_on_the_shelf(capsys):
    code, out, _ = run(capsys, "plan", "--domain", "humanoid", "--goal", "item_at(cup,shelf)",
                       "--optimal", "--json")
    assert code == 0
    obj = json.loads(out)
    assert obj["status"] == "planned" and obj["reason"] is None
    assert obj["goals"] == [["item_at(cup,shelf)"]]
    assert [(s["capability"], s["args"]) for s in obj["steps"]] == [
        ("stabilize_robot", {}),
        ("navigate_to_location", {"location_name": "table", "speed": 0.5}),
        ("pick_up_object", {"object_name": "cup", "arm": "auto"}),
        ("navigate_to_location", {"location_name": "shelf", "speed": 0.5}),
        ("place_object", {"surface_name": "shelf"})]
    assert [s["prerequisite"] for s in obj["steps"]] == [True, True, True, True, False]
    assert obj["cost"] == 5 and obj["planner"] == "pyperplan"
    assert set(obj) >= {"instruction", "status", "reason", "goals", "bindings", "ambiguous",
                        "steps", "cost", "planner", "backend"}


def test_household_goal_json(capsys):
    code, out, _ = run(capsys, "plan", "--domain", "household", "--goal",
                       "item_at(red_cup,user)", "--optimal", "--json")
    assert code == 0
    assert [s["capability"] for s in json.loads(out)["steps"]] == [
        "navigate_to", "look_at", "pick_up", "navigate_to", "place"]


def test_unreachable_goal_exits_10_with_a_reason(capsys):
    code, out, _ = run(capsys, "plan", "--domain", "humanoid", "--goal", "holding(phone)",
                       "--tags", "locomotion,manipulation", "--json")
    obj = json.loads(out)
    assert code == 10 and obj["status"] == "unsolvable" and obj["steps"] == []
    assert "stabilize_robot" in obj["reason"] and "not in the allowed tags" in obj["reason"]


def test_text_plan_shows_prerequisites(capsys):
    code, out, _ = run(capsys, "plan", "--domain", "humanoid", "--goal", "robot_at(table)",
                       "--goal", "holding(bottle)")
    assert code == 0
    assert "1. stabilize_robot  ← prerequisite" in out
    assert "2. navigate_to_location(location_name=table, speed=0.5)\n" in out


@pytest.mark.parametrize(("argv", "words"), [
    (["plan", "--domain", "nosuch", "--goal", "x"], ["no domain named 'nosuch'"]),
    (["plan", "--domain", "humanoid", "--goal", "holding(banana)"], ["unknown object 'banana'"]),
    (["plan", "--domain", "humanoid"], ["no goal given"]),
    (["plan", "--domain", "humanoid", "--goal", "x", "--tags", "flying"], ["unknown tag"]),
    (["plan", "--domain", "humanoid", "--timeout", "soon"], ["--timeout", "is not a number"]),
    # Ranges are checked before any work, with the option named.
    (["plan", "--domain", "humanoid", "--goal", "waved", "--timeout", "-1"],
     ["--timeout", "not a positive number"]),
    (["plan", "--domain", "humanoid", "--goal", "waved", "--timeout", "nan"],
     ["--timeout", "not a finite number"]),
    (["plan", "--domain", "humanoid", "--goal", "waved", "--llm-timeout", "0"],
     ["--llm-timeout"]),
    (["plan", "--domain", "humanoid", "--goal", "waved", "--execute", "sim", "--retries", "-1"],
     ["--retries", "negative"]),
    (["plan", "--domain", "humanoid", "--goal", "waved", "--execute", "sim", "--replans", "-5"],
     ["--replans", "negative"]),
    (["plan", "--domain", "humanoid", "--goal", "waved", "--execute", "sim",
      "--step-duration", "-1"], ["--step-duration", "negative"]),
    (["plan", "--domain", "humanoid", "--goal", "waved", "--execute", "sim",
      "--step-timeout", "inf"], ["--step-timeout", "not a finite number"]),
    (["plan", "--domain", "humanoid", "--goal", "waved", "--repairs", "-2"], ["--repairs"]),
    (["plan", "--domain", "humanoid", "--goal", "waved", "--execute", "sim",
      "--fail", "wave_hand:0"], ["--fail wave_hand:0", "1 or more"]),
    (["plan", "--domain", "humanoid", "--goal", "waved", "--planner", "pyperplam"],
     ["no planner named 'pyperplam'", "did you mean 'pyperplan'", "fast-downward"]),
    (["solve", "a.pddl", "b.pddl", "--timeout", "0"], ["--timeout"]),
    (["plan", "go to the table", "--domain", "humanoid", "--goal", "waved"], ["not both"]),
    (["validate", "--domain", "humanoid", "--goal", "waved", "/nonexistent/plan.txt"],
     ["cannot read plan"]),
])
def test_bad_input_exits_2_with_one_line(capsys, argv, words):
    code, out, err = run(capsys, *argv)
    assert code == 2 and out == ""
    assert err.count("\n") == 1 and err.startswith("error: ")
    for word in words:
        assert word in err


def test_bad_domain_file_never_shows_a_traceback(tmp_path):
    file = tmp_path / "robot.yaml"
    file.write_text("name: r\npredicates: {p: []}\ncapabilities:\n  - name: a\n"
                    "    effects: [q]\n")
    proc = subprocess.run([sys.executable, "-m", "lingua_pddl.cli", "plan", "--domain",
                           str(file), "--goal", "p"], capture_output=True, text=True)
    assert proc.returncode == 2
    assert "Traceback" not in proc.stderr and proc.stderr.count("\n") == 1
    assert f"{file}: capability 'a' field 'effects': undeclared predicate 'q'" in proc.stderr


@pytest.mark.parametrize("option", [["--fail", "teleport:1"], ["--fallback", "teleport"]])
def test_an_unknown_capability_in_an_option_is_refused_before_planning(capsys, option):
    code, out, err = run(capsys, "go to the table", "--domain", "humanoid", "--execute", "sim",
                         *option)
    assert code == 2 and out == ""  # no plan printed first
    assert "no capability 'teleport'" in err and "navigate_to_location" in err


def test_missing_engine_exits_3_with_the_install_command(capsys):
    code, _, err = run(capsys, "plan", "--domain", "humanoid", "--goal", "waved",
                       "--planner", "up:nosuch")
    assert code == 3 and "pip install up-nosuch" in err


def test_up_engine_credits_never_reach_json_stdout():
    proc = subprocess.run([sys.executable, "-m", "lingua_pddl.cli", "plan", "--domain",
                           "humanoid", "--goal", "waved", "--planner", "up:pyperplan", "--json"],
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    json.loads(proc.stdout)
    assert "Credits" in proc.stderr


def test_help_examples_run(capsys, tmp_path):
    examples = [line.strip().removeprefix("lingua-plan ").split()
                for line in cli.__doc__.splitlines() if line.strip().startswith("lingua-plan ")]
    assert len(examples) >= 5
    for argv in examples:
        argv = [a.strip('"') for a in _split(" ".join(argv))]
        argv = [str(tmp_path / "out") if a.startswith("/tmp/") else a for a in argv]
        code, _, err = run(capsys, *argv)
        assert code == 0, (argv, err)


def _split(text):
    import shlex

    return shlex.split(text)


def test_domains_lists_the_bundled_domains(capsys):
    code, out, _ = run(capsys, "domains")
    assert code == 0
    assert [line.split()[0] for line in out.splitlines()] == [
        "blocksworld", "drone", "household", "humanoid", "warehouse"]


def test_check_reports_findings(capsys, tmp_path):
    code, out, _ = run(capsys, "check", "--domain", "humanoid")
    assert code == 0 and "no findings" in out
    file = tmp_path / "d.yaml"
    file.write_text("name: d\ntypes: {room: object, gadget: object}\npredicates: {p: [], q: []}\n"
                    "capabilities:\n  - name: a\n    preconditions: [q]\n    effects: [p]\n"
                    "world: {objects: {r: room}}\n")
    code, out, _ = run(capsys, "check", "--domain", str(file), "--json")
    kinds = {f["kind"]: f["severity"] for f in json.loads(out)["findings"]}
    # a capability called "a" with no phrases is also a word nobody says: a warning
    assert code == 10 and kinds == {"unproduced-predicate": "error", "unused-type": "error",
                                    "never-applies": "error",
                                    "unreachable-capability": "warning"}


def read_ipc_plan(text):
    return [line for line in text.splitlines() if line.startswith("(")]


@pytest.mark.parametrize(("folder", "problem"), [("blocks", "probBLOCKS-4-0"),
                                                 ("blocks", "probBLOCKS-8-0"),
                                                 ("gripper", "prob01"), ("gripper", "prob05")])
def test_solve_prints_valid_ipc_plans(capsys, tmp_path, folder, problem):
    domain, prob = IPC / folder / "domain.pddl", IPC / folder / f"{problem}.pddl"
    plan_file = tmp_path / "plan.txt"
    code, out, _ = run(capsys, "solve", str(domain), str(prob), "--plan-file", str(plan_file))
    assert code == 0
    assert re.search(r"^; cost = \d+ \(unit cost\)$", out, re.M)
    assert plan_file.read_text() == out
    # Our validator and unified-planning's agree that the printed plan is valid.
    code, vout, _ = run(capsys, "validate", "--domain", str(domain), "--problem", str(prob),
                        str(plan_file))
    assert code == 0 and vout.startswith("valid:")
    assert _up_validates(domain, prob, read_ipc_plan(out))


def _up_validates(domain, problem, lines):
    import warnings

    from unified_planning.engines import ValidationResultStatus
    from unified_planning.io import PDDLReader
    from unified_planning.shortcuts import PlanValidator, get_environment

    get_environment().credits_stream = sys.stderr
    reader = PDDLReader()
    up_problem = reader.parse_problem(str(domain), str(problem))
    plan = reader.parse_plan_string(up_problem, "\n".join(lines))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        with PlanValidator(problem_kind=up_problem.kind) as validator:
            return validator.validate(up_problem, plan).status is ValidationResultStatus.VALID


def test_solve_optimal_matches_the_known_optimum(capsys):
    code, out, _ = run(capsys, "solve", str(IPC / "gripper" / "domain.pddl"),
                       str(IPC / "gripper" / "prob01.pddl"), "--optimal")
    assert code == 0 and len(read_ipc_plan(out)) == 11


def test_solve_unsolvable_and_timeout_exit_codes(capsys, tmp_path):
    (tmp_path / "d.pddl").write_text("(define (domain d) (:predicates (p) (q)) "
                                     "(:action a :parameters () :precondition (p) :effect (q)))")
    (tmp_path / "p.pddl").write_text("(define (problem x) (:domain d) (:init) (:goal (q)))")
    code, out, err = run(capsys, "solve", str(tmp_path / "d.pddl"), str(tmp_path / "p.pddl"))
    assert code == 10 and out == "" and "unsolvable" in err
    code, _, err = run(capsys, "solve", str(IPC / "visitall-sat11-strips" / "domain.pddl"),
                       str(IPC / "visitall-sat11-strips" / "problem50.pddl"), "--timeout", "1")
    assert code == 23 and "timeout" in err


def test_validate_reports_the_failing_step(capsys, tmp_path):
    plan = tmp_path / "plan.json"
    plan.write_text(json.dumps({"steps": [
        {"capability": "navigate_to_location", "args": {"location_name": "table"}}]}))
    code, out, _ = run(capsys, "validate", "--domain", "humanoid", "--goal", "robot_at(table)",
                       str(plan), "--json")
    obj = json.loads(out)
    assert code == 10 and obj["valid"] is False and obj["failed_step"] == 1
    assert obj["fact"] == "robot_is_balanced"


def test_plan_json_output_validates(capsys, tmp_path):
    code, out, _ = run(capsys, "plan", "--domain", "household", "--goal", "robot_at(kitchen)",
                       "--goal", "spoken(hello)", "--json")
    (tmp_path / "plan.json").write_text(out)
    code, vout, _ = run(capsys, "validate", "--domain", "household", "--goal", "robot_at(kitchen)",
                        "--goal", "spoken(hello)", str(tmp_path / "plan.json"))
    assert code == 0, vout


EXPORTS = [
    ("humanoid", ["item_at(cup,shelf)", "said(done)"]),
    ("household", ["item_at(red_cup,user)", "waited(10)"]),
    ("warehouse", ["tote_at(tote_1,station_1), tote_at(tote_2,station_2)"]),
    ("drone", ["inspected(tower), landed"]),
    ("blocksworld", ["on(d,c), on(c,b), on(b,a)"]),
    ("humanoid", ["not item_at(cup,table)"]),
]


def ours_optimal(capsys, domain, goals):
    args = [a for g in goals for a in ("--goal", g)]
    code, out, _ = run(capsys, "plan", "--domain", domain, *args, "--optimal", "--json")
    assert code == 0
    return len(json.loads(out)["steps"])


@pytest.mark.planner("fast-downward")
@pytest.mark.parametrize(("domain", "goals"), EXPORTS)
def test_exported_pddl_is_solved_by_fast_downward_with_the_same_optimal_length(
        capsys, tmp_path, domain, goals):
    args = [a for g in goals for a in ("--goal", g)]
    code, _, _ = run(capsys, "export", "--domain", domain, *args, "--out", str(tmp_path))
    assert code == 0 and {p.name for p in tmp_path.iterdir()} == {"domain.pddl", "problem.pddl",
                                                                  "names.json"}
    proc = subprocess.run([sys.executable, str(driver_path()), "domain.pddl", "problem.pddl",
                           "--search", "astar(lmcut())"], cwd=tmp_path, capture_output=True,
                          text=True, timeout=120)
    assert proc.returncode == 0, proc.stdout[-500:]
    plan = read_ipc_plan((tmp_path / "sas_plan").read_text())
    robot_steps = [s for s in plan if not s.startswith("(lingua-stage")]
    assert len(robot_steps) == ours_optimal(capsys, domain, goals)


@pytest.mark.parametrize(("domain", "goals"), EXPORTS)
def test_exported_strips_is_solved_by_pyperplan_with_the_same_optimal_length(
        capsys, tmp_path, domain, goals):
    args = [a for g in goals for a in ("--goal", g)]
    code, _, _ = run(capsys, "export", "--domain", domain, *args, "--strips", "--out",
                     str(tmp_path))
    assert code == 0
    proc = subprocess.run([sys.executable, "-m", "pyperplan", "-s", "astar", "-H", "lmcut",
                           "domain.pddl", "problem.pddl"], cwd=tmp_path, capture_output=True,
                          text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr[-500:]
    plan = read_ipc_plan((tmp_path / "problem.pddl.soln").read_text())
    robot_steps = [s for s in plan if not s.startswith("(lingua-stage")]
    assert len(robot_steps) == ours_optimal(capsys, domain, goals)


def test_export_writes_a_name_map(capsys, tmp_path):
    run(capsys, "export", "--domain", "household", "--goal", "spoken(hello there)",
        "--out", str(tmp_path))
    names = json.loads((tmp_path / "names.json").read_text())
    assert names["values"] == {"hello_there": "hello there"}


def test_export_to_an_unwritable_folder_is_bad_input(capsys, tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("")
    code, _, err = run(capsys, "export", "--domain", "humanoid", "--goal", "waved",
                       "--out", str(blocker / "sub"))
    assert code == 2 and "cannot write" in err


def test_readme_commands_are_the_ones_ci_runs():
    readme = (ROOT / "README.md").read_text()
    blocks = re.findall(r"```(?:sh|bash)\n(.*?)```", readme, re.S)
    assert len(blocks) >= 2
    setup, tests = blocks[0], blocks[1]
    assert "pip install" in setup and "lingua-plan" in setup
    assert "pytest" in tests
    ci = (ROOT / ".ci" / "run").read_text()
    for part in tests.strip().split("&&"):
        part = part.strip()
        assert part.replace("pip install -e", "pip install --quiet -e") in ci or part in ci, part


def test_readme_python_snippet_runs(capsys):
    readme = (ROOT / "README.md").read_text()
    snippet = re.findall(r"```python\n(.*?)```", readme, re.S)[0]
    exec(compile(snippet, "README.md", "exec"), {})
    out = capsys.readouterr().out
    assert out.splitlines()[-1].startswith("place {'object': 'red_cup', 'location': 'user'}")


def test_readme_example_output_is_what_the_cli_prints(capsys):
    readme = (ROOT / "README.md").read_text()
    shown = re.findall(r"The first command prints:\n\n```\n(.*?)```", readme, re.S)[0]
    code, out, _ = run(capsys, "go to the table and pick up the bottle", "--domain", "humanoid")
    assert code == 0 and out == shown



def test_plan_from_text_without_the_plan_word(capsys):
    code, out, _ = run(capsys, "go to the table and pick up the bottle", "--domain", "humanoid",
                       "--json")
    obj = json.loads(out)
    assert code == 0 and obj["backend"] == "rules"
    assert obj["instruction"] == "go to the table and pick up the bottle"
    assert obj["bindings"] == {"the table": "table", "the bottle": "bottle"}
    assert [(s["capability"], s["prerequisite"]) for s in obj["steps"]] == [
        ("stabilize_robot", True), ("navigate_to_location", False), ("pick_up_object", False)]


def test_ambiguous_text_exits_10(capsys):
    code, out, _ = run(capsys, "plan", "pick up the cup", "--domain", "household", "--json")
    obj = json.loads(out)
    assert code == 10 and obj["status"] == "ambiguous" and obj["steps"] == []
    assert obj["ambiguous"] == [{"mention": "the cup", "candidates": ["red_cup", "white_cup"]}]
    assert obj["reason"] == "Which cup: red_cup or white_cup?"


@pytest.mark.parametrize(("text", "status"), [("fly to the moon", "not_understood"),
                                              ("stop", "stop")])
def test_text_statuses(capsys, text, status):
    code, out, _ = run(capsys, text, "--domain", "humanoid", "--json")
    assert code == 10 and json.loads(out)["status"] == status


def test_bring_me_the_red_cup_is_five_steps(capsys):
    code, out, _ = run(capsys, "bring me the red cup", "--domain", "household", "--json")
    assert code == 0 and len(json.loads(out)["steps"]) == 5


def test_values_reach_the_steps(capsys):
    code, out, _ = run(capsys, "wave with your left hand", "--domain", "humanoid", "--json")
    assert code == 0
    assert json.loads(out)["steps"][-1] == {"capability": "wave_hand", "args": {"hand": "left"},
                                            "prerequisite": False}


def test_chat_carries_the_world_over(capsys, monkeypatch):
    import io

    monkeypatch.setattr("sys.stdin", io.StringIO("grab the cup\nnow put it on the shelf\n"))
    code = cli.main(["chat", "--domain", "humanoid", "--json"])
    lines = capsys.readouterr().out.splitlines()
    assert code == 0
    assert len(lines) == 2
    second = json.loads(lines[1])
    assert second["goals"] == [["item_at(cup,shelf)"]]
    assert [s["capability"] for s in second["steps"]] == ["navigate_to_location", "place_object"]


def test_execute_sim_recovers_from_a_failed_pick(capsys):
    code, out, _ = run(capsys, "plan", "bring the cup to the shelf", "--domain", "humanoid",
                       "--execute", "sim", "--fail", "pick_up_object:1", "--json")
    execution = json.loads(out)["execution"]
    events = [e["event"] for e in execution["events"]]
    assert code == 0 and execution["status"] == "completed"
    assert "step_failed" in events and ("retrying" in events or "replanning" in events)
    assert "item_at(cup,shelf)" in execution["final_state"]


def test_execute_sim_unrecoverable_exits_11(capsys):
    code, out, _ = run(capsys, "plan", "bring the cup to the shelf", "--domain", "humanoid",
                       "--execute", "sim", "--fail", "place_object:999", "--json")
    execution = json.loads(out)["execution"]
    assert code == 11 and execution["status"] == "failed"
    assert "place_object failed" in execution["reason"] and execution["replans"] == 3


def test_events_stream_as_jsonl(capsys):
    code, out, _ = run(capsys, "plan", "go to the table", "--domain", "humanoid",
                       "--execute", "sim", "--events", "jsonl")
    events = [json.loads(line)["event"] for line in out.splitlines()]
    assert code == 0 and events[0] == "plan_started" and events[-1] == "completed"


def test_fail_needs_execute(capsys):
    code, _, err = run(capsys, "plan", "go to the table", "--domain", "humanoid",
                       "--fail", "stabilize_robot")
    assert code == 2 and "--execute sim" in err


def test_ctrl_c_cancels_a_running_plan_cleanly():
    import signal
    import time

    proc = subprocess.Popen([sys.executable, "-m", "lingua_pddl.cli", "plan", "go to the table",
                             "--domain", "humanoid", "--execute", "sim", "--step-duration", "30",
                             "--json"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    time.sleep(2.0)
    start = time.monotonic()
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=20)
    assert time.monotonic() - start < 10
    execution = json.loads(out)["execution"]
    assert execution["status"] == "cancelled" and proc.returncode == 11
    assert "Traceback" not in err


def test_confirmation_without_a_terminal_declines(tmp_path, capsys):
    import yaml

    data = yaml.safe_load((ROOT / "domains" / "humanoid.yaml").read_text())
    for cap in data["capabilities"]:
        if cap["name"] == "wave_hand":
            cap["requires_confirmation"] = True
    file = tmp_path / "humanoid.yaml"
    file.write_text(yaml.safe_dump(data, sort_keys=False))
    code, out, err = run(capsys, "plan", "wave", "--domain", str(file), "--execute", "sim",
                         "--json")
    assert code == 11 and json.loads(out)["execution"]["status"] == "cancelled"
    assert "needs confirmation" in err


def _copy_ipc(tmp_path, folder, problem):
    import shutil

    for name in ("domain.pddl", f"{problem}.pddl"):
        shutil.copyfile(IPC / folder / name, tmp_path / name)
    return tmp_path / "domain.pddl", tmp_path / f"{problem}.pddl"


@pytest.mark.parametrize("planner", ["pyperplan", "fast-downward"])
def test_solve_hands_the_files_to_the_planner_and_leaves_nothing_behind(capsys, tmp_path,
                                                                       planner):
    domain, prob = _copy_ipc(tmp_path, "gripper", "prob01")
    code, out, _ = run(capsys, "solve", str(domain), str(prob), "--planner", planner)
    assert code == 0 and len(read_ipc_plan(out)) >= 11  # 11 is the optimum
    assert sorted(p.name for p in tmp_path.iterdir()) == ["domain.pddl", "prob01.pddl"]
    assert _up_validates(domain, prob, read_ipc_plan(out))


def test_solve_uses_our_search_when_pyperplans_command_line_fails(capsys, tmp_path,
                                                                  monkeypatch):
    import subprocess as sp

    from lingua_pddl.planners import pyperplan_cli

    started = []

    def broken(folder, domain, problem, optimal):
        started.append(domain)
        return sp.Popen([sys.executable, "-c", "import sys; sys.exit(3)"],
                        start_new_session=True, text=True)

    monkeypatch.setattr(pyperplan_cli, "start_cli", broken)
    domain, prob = _copy_ipc(tmp_path, "blocks", "probBLOCKS-4-0")
    code, out, _ = run(capsys, "solve", str(domain), str(prob), "--planner", "pyperplan")
    assert started and code == 0 and len(read_ipc_plan(out)) >= 6  # 6 is the optimum
    assert _up_validates(domain, prob, read_ipc_plan(out))


def test_pyperplans_command_line_is_not_started_for_what_it_cannot_read(tmp_path):
    from lingua_pddl.planners.pyperplan_cli import can_read

    assert can_read(IPC / "gripper" / "domain.pddl")
    d = tmp_path / "d.pddl"
    d.write_text("(define (domain d) (:requirements :strips :negative-preconditions) "
                 "(:predicates (p) (q)) (:action a :parameters () :precondition (not (p)) "
                 ":effect (q)))")
    assert not can_read(d)
    (tmp_path / "p.pddl").write_text("(define (problem x) (:domain d) (:init) (:goal (q)))")
    proc = subprocess.run([sys.executable, "-m", "lingua_pddl.cli", "solve", str(d),
                           str(tmp_path / "p.pddl")], capture_output=True, text=True)
    assert proc.returncode == 0 and proc.stdout.startswith("(a)")


@pytest.mark.parametrize("planner", ["pyperplan", "fast-downward"])
def test_a_killed_solve_leaves_no_planner_running(tmp_path, planner):
    import os
    import signal
    import time

    domain, prob = _copy_ipc(tmp_path, "visitall-sat11-strips", "problem50")
    proc = subprocess.Popen([sys.executable, "-m", "lingua_pddl.cli", "solve", str(domain),
                             str(prob), "--planner", planner], stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
    marker = "pyperplan" if planner == "pyperplan" else "downward"

    def descendants(pid):
        out = subprocess.run(["pgrep", "-P", str(pid)], capture_output=True, text=True)
        kids = [int(p) for p in out.stdout.split()]
        return kids + [d for k in kids for d in descendants(k)]

    def command(pid):
        try:
            return Path(f"/proc/{pid}/cmdline").read_bytes().replace(b"\0", b" ").decode()
        except OSError:
            return ""

    def alive(pid):  # a process that is not a zombie
        try:
            status = Path(f"/proc/{pid}/status").read_text()
        except OSError:
            return False
        return "State:\tZ" not in status

    seen: set[int] = set()
    deadline = time.monotonic() + 20
    while time.monotonic() < deadline:  # until the planner's search itself runs
        seen.update(descendants(proc.pid))
        if any(marker in command(p) and "lingua_pddl" not in command(p) for p in seen):
            break
        time.sleep(0.05)
    assert seen, "the planner's own program did not start"
    os.kill(proc.pid, signal.SIGKILL)  # no chance to clean up
    proc.wait()
    deadline = time.monotonic() + 5
    while any(alive(p) for p in seen) and time.monotonic() < deadline:
        time.sleep(0.05)
    assert not [p for p in seen if alive(p)]


def test_explain_says_how_the_words_were_read(capsys):
    code, out, _ = run(capsys, "plan", "go to the door and say hello", "--domain", "humanoid",
                       "--explain")
    assert code == 0
    reading = out.split("bindings:")[0]
    assert "'go to the door': 'go' -> navigate_to_location(location_name=door" in reading
    assert "'the door' -> door" in reading
    assert "stage 2: said(hello) (from 'say hello')" in reading
    code, out, _ = run(capsys, "plan", "go to the door", "--domain", "humanoid", "--explain",
                       "--json")
    obj = json.loads(out)
    assert any("navigate_to_location" in line for line in obj["explanation"])


def test_check_warns_about_words_without_failing(tmp_path, capsys):
    domain = tmp_path / "d.yaml"
    domain.write_text("""\
name: d
types: {room: object, cup: object}
predicates: {at: [room], frobbed: [cup], cup_at: [cup, room]}
capabilities:
  - name: go
    parameters: {to: room, f: {type: room, planning_only: true}}
    preconditions: [at(f)]
    effects: [at(to), not at(f)]
    phrases: ["go to {to}"]
  - name: zqx_frob
    parameters: {c: cup}
    effects: [frobbed(c)]
world:
  objects:
    a: room
    b: room
    cup_1: {type: cup, aliases: [cup]}
    cup_2: {type: cup, aliases: [cup]}
  facts: [at(a), "cup_at(cup_1, a)", "cup_at(cup_2, a)"]
""")
    code, out, _ = run(capsys, "check", "--domain", str(domain))
    assert code == 0
    assert "warning: unreachable-capability: nothing in zqx_frob's name" in out
    assert "warning: indistinct-objects: cup_1, cup_2 share the alias 'cup'" in out
    code, out, _ = run(capsys, "check", "--domain", str(domain), "--json")
    kinds = {(f["kind"], f["severity"]) for f in json.loads(out)["findings"]}
    assert ("unreachable-capability", "warning") in kinds


def test_readme_explain_example_is_what_the_cli_prints(capsys):
    readme = (ROOT / "README.md").read_text()
    shown = re.findall(r'\$ lingua-plan plan "bring the cup to the shelf" --domain humanoid '
                       r"--explain\n(.*?)\.\.\.\n", readme, re.S)[0]
    code, out, _ = run(capsys, "plan", "bring the cup to the shelf", "--domain", "humanoid",
                       "--explain")
    assert code == 0 and out.startswith(shown)


# Every reader turns malformed bytes into one line naming the file and the item.
@pytest.mark.parametrize(("command", "name", "content", "words"), [
    ("check", "b.yaml", b"\xff\xfe", ["b.yaml", "line 1", "not UTF-8"]),
    ("check", "b.json", b'{"name": "\xe9"}', ["b.json", "not UTF-8"]),
    ("check", "n.yaml", b"name: n\npredicates:\n  p: {args: [[object]]}\n",
     ["predicate 'p' argument 1", "got a list"]),
    ("check", "z.yaml", b"name: n\x00\n", ["binary"]),
    ("world", "w.yaml", b"facts: 5\n", ["w.yaml", "facts must be a list"]),
    ("world", "w2.yaml", b"\xff", ["w2.yaml", "not UTF-8"]),
    ("validate", "p.json", b'{"steps": 5}', ["p.json", "'steps' is int"]),
    ("validate", "p2.json", b"\xff\x00\x01", ["p2.json", "not UTF-8"]),
    ("validate", "p3.txt", b"(wave_hand\n", ["p3.txt", "line 1"]),
    ("solve", "d.pddl", b"(define (domain \xff", ["d.pddl", "not UTF-8"]),
])
def test_malformed_files_are_one_line_errors(capsys, tmp_path, command, name, content, words):
    path = tmp_path / name
    path.write_bytes(content)
    argv = {"check": ["check", "--domain", str(path)],
            "world": ["plan", "--domain", "humanoid", "--problem", str(path), "--goal", "waved"],
            "validate": ["validate", "--domain", "humanoid", "--goal", "waved", str(path)],
            "solve": ["solve", str(path), str(path)]}[command]
    code, out, err = run(capsys, *argv)
    assert code == 2 and out == ""
    assert err.count("\n") == 1 and err.startswith("error: ")
    for word in words:
        assert word in err


def test_an_internal_error_is_one_line_with_exit_1(capsys, monkeypatch):
    import lingua_pddl.cli as cli

    def broken(args):
        raise ZeroDivisionError("boom")

    monkeypatch.setitem(cli._COMMANDS, "domains", broken)
    code, out, err = run(capsys, "domains")
    assert code == 1 and out == ""
    assert err == ("error: internal error: ZeroDivisionError: boom (a bug in lingua-plan: please "
                   "report it with the command; -vv prints the traceback)\n")


def test_an_unknown_pddl_requirement_is_refused(capsys, tmp_path):
    domain = tmp_path / "d.pddl"
    domain.write_text("(define (domain d) (:requirements :strips :typng)\n (:predicates (p))\n"
                      " (:action a :parameters () :precondition () :effect (p)))")
    problem = tmp_path / "p.pddl"
    problem.write_text("(define (problem q) (:domain d) (:init) (:goal (p)))")
    code, out, err = run(capsys, "solve", str(domain), str(problem))
    assert code == 2 and out == ""
    assert "d.pddl: line 1: unknown requirement :typng" in err and "did you mean :typing" in err


def test_export_never_overwrites_other_files_without_force(capsys, tmp_path):
    out = tmp_path / "e"
    first = ["export", "--domain", "humanoid", "--goal", "robot_at(door)", "--out", str(out)]
    assert run(capsys, *first)[0] == 0
    before = {p.name: p.read_text() for p in out.iterdir()}
    assert run(capsys, *first)[0] == 0  # the same files again: nothing to refuse
    second = ["export", "--domain", "humanoid", "--goal", "robot_at(table)", "--out", str(out)]
    code, out_text, err = run(capsys, *second)
    assert code == 2 and out_text == "" and "--force" in err and "problem.pddl" in err
    assert {p.name: p.read_text() for p in out.iterdir()} == before
    assert run(capsys, *second, "--force")[0] == 0
    assert "table" in (out / "problem.pddl").read_text()
    assert sorted(p.name for p in out.iterdir()) == ["domain.pddl", "names.json", "problem.pddl"]


def test_an_export_that_fails_midway_leaves_the_old_files(capsys, tmp_path, monkeypatch):
    from pathlib import Path

    out = tmp_path / "e"
    assert run(capsys, "export", "--domain", "humanoid", "--goal", "robot_at(door)", "--goal",
               "said(hello)", "--out", str(out))[0] == 0
    before = {p.name: p.read_text() for p in out.iterdir()}
    real = Path.write_text

    def full_disk(self, *args, **kwargs):
        if self.name == "names.json":
            raise OSError(28, "No space left on device")
        return real(self, *args, **kwargs)

    monkeypatch.setattr(Path, "write_text", full_disk)
    code, _, err = run(capsys, "export", "--domain", "humanoid", "--goal", "robot_at(table)",
                       "--out", str(out), "--force")
    assert code == 2 and "No space left on device" in err and err.count("\n") == 1
    assert {p.name: p.read_text() for p in out.iterdir()} == before  # no temp files, no mix


def test_solve_gives_the_same_plan_whatever_the_hash_seed():
    import os

    outputs = set()
    for seed in ("1", "2", "3"):
        proc = subprocess.run([sys.executable, "-m", "lingua_pddl.cli", "solve",
                               str(IPC / "blocks" / "domain.pddl"),
                               str(IPC / "blocks" / "probBLOCKS-8-0.pddl")],
                              capture_output=True, text=True, timeout=120,
                              env={**os.environ, "PYTHONHASHSEED": seed})
        assert proc.returncode == 0, proc.stderr
        outputs.add(proc.stdout)
    assert len(outputs) == 1


@pytest.mark.parametrize("strips", [[], ["--strips"]])
def test_solve_and_validate_read_our_own_export_with_goal_stages(capsys, tmp_path, strips):
    out = tmp_path / "e"
    assert run(capsys, "export", "--domain", "humanoid", "--goal", "robot_at(door)", "--goal",
               "said(hello)", "--out", str(out), *strips)[0] == 0
    code, plan, err = run(capsys, "solve", str(out / "domain.pddl"), str(out / "problem.pddl"))
    assert code == 0, err
    assert "(lingua-stage-1)" in plan
    (tmp_path / "plan.txt").write_text(plan)
    code, text, err = run(capsys, "validate", "--domain", str(out / "domain.pddl"), "--problem",
                          str(out / "problem.pddl"), str(tmp_path / "plan.txt"))
    assert code == 0 and text.startswith("valid: "), err


def test_chat_answers_every_line_after_a_value_out_of_range(capsys, monkeypatch):
    import io

    monkeypatch.setattr("sys.stdin", io.StringIO("wait 0 seconds\nwait 5 seconds\n"))
    cli.main(["chat", "--domain", "household", "--json"])
    lines = [json.loads(line) for line in capsys.readouterr().out.splitlines()]
    assert [obj["status"] for obj in lines] == ["not_understood", "planned"]
    assert "must be in" in lines[0]["reason"]
    assert lines[1]["steps"][0]["args"]["duration"] == 5


@pytest.mark.parametrize(("domain", "text", "goals"), [
    ("humanoid", "go to the table\npick up the bottle", [["robot_at(table)"], ["holding(bottle)"]]),
    ("humanoid", "go to the table pick up the bottle", [["robot_at(table)"], ["holding(bottle)"]]),
    ("household", "go to the kitchen pick up the red cup",
     [["robot_at(kitchen)"], ["holding(red_cup)"]]),
])
def test_a_line_break_or_a_second_imperative_starts_a_new_request(capsys, domain, text, goals):
    code, out, _ = run(capsys, "plan", text, "--domain", domain, "--json")
    assert code == 0
    assert json.loads(out)["goals"] == goals


def test_a_negative_number_keeps_its_sign(capsys):
    code, out, _ = run(capsys, "plan", "wait -5 seconds", "--domain", "household", "--json")
    obj = json.loads(out)
    assert code == 10 and obj["status"] == "not_understood" and "-5" in obj["reason"]


def test_check_says_a_domain_without_capabilities_can_plan_nothing(capsys, tmp_path):
    path = tmp_path / "only.yaml"
    path.write_text("name: only\n")
    code, out, _ = run(capsys, "check", "--domain", str(path))
    assert code == 10
    assert "no-capabilities" in out and "nothing can be planned" in out


def test_check_stops_reading_phrases_at_its_timeout(capsys):
    code, out, _ = run(capsys, "check", "--domain", "humanoid", "--timeout", "0.000001")
    assert code == 0  # what was left out is a warning; every error is still checked
    assert "warning: incomplete" in out


def test_importing_the_command_line_loads_no_heavy_module():
    """`lingua-plan` imports the domain model, the parsers and the engines when a command needs
    them (checked in a fresh process; a start-up's speed is measured by benchmarks/startup.py)."""
    heavy = ("pydantic", "yaml", "unified_planning", "pyperplan", "jinja2", "importlib.metadata",
             "importlib.resources", "lingua_pddl.domain", "lingua_pddl.pddl_text",
             "lingua_pddl.ros.commands", "lingua_pddl.pipeline", "lingua_pddl.goals")
    code = ("import sys, lingua_pddl.cli\n"
            f"print(' '.join(m for m in {heavy!r} if m in sys.modules))")
    done = subprocess.run([sys.executable, "-c", code], check=True, capture_output=True,
                          text=True)
    assert done.stdout.split() == []


def test_the_ros_arguments_are_built_for_the_ros_command_only(capsys):
    with pytest.raises(SystemExit) as done:
        cli.main(["ros", "send", "--help"])
    assert done.value.code == 0 and "--namespace" in capsys.readouterr().out
    with pytest.raises(SystemExit):
        cli.main(["--help"])
    assert "ros" in capsys.readouterr().out
