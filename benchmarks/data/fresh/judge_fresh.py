#!/usr/bin/env python3
"""Judge lingua-pddl's text interpretation on fresh robot domains (first runs).

Built on ../newdomains/judge_dev.py (its YAML reader, domain model and STRIPS simulator are
imported from there, unchanged), with:
- the domains found in a folder (`--dir DIR`: every `<name>.yaml` with a `<name>_cases.jsonl`);
- two optional fields per case for prohibitions: `never` (facts that must not become true in
  any state the printed plan passes through; "FACT until stage K" only before goal stage K is
  reached, as `--never` reads it) and `avoid` (steps that must not appear:
  `capability` or `capability(param=value, ...)`, matching any step with those argument values);
- a count of wrong plans reported as `planned` (planned when another status was expected, or a
  planned case whose plan fails the simulation): the number that must be zero.

    python3 judge_fresh.py --dir round1             # all cases of round1/
    python3 judge_fresh.py --dir round1 --goals     # the expected stages directly (checks the set)

`--goals` passes the constraints too (`--never`, `--avoid`) when the tool's `plan --help` lists
them. Standard library only; it never imports lingua_pddl.
"""


from __future__ import annotations

import argparse
import json
import re
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

HERE = Path(__file__).resolve().parent
# The YAML reader, the domain model and the STRIPS simulator are the new-domain judge's, kept
# unchanged there (a copy of the shared data); what differs here is below.
sys.path.insert(0, str(HERE.parent / "newdomains"))
import judge_dev  # noqa: E402
from judge_dev import FACT, Domain, fact_text, norm_text, run_tool, tool_command  # noqa: E402


def split_fact(text: str):
    """'not p(a, b)' -> (False, 'p', ['a', 'b'])."""
    m = FACT.match(text)
    if not m:
        raise ValueError(f"bad fact {text!r}")
    args = split_args(m.group(3)) if m.group(3) and m.group(3).strip() else []
    return m.group(1) is None, m.group(2), args


def split_args(text: str) -> list:
    """'a, "b, c"' -> ['a', '"b, c"']: a comma inside quotes belongs to the message."""
    out, part, quote = [], "", None
    for ch in text:
        if quote is None and ch in "\"'" and not part.strip():
            quote = ch
        elif quote is not None and ch == quote:
            quote = None
        elif quote is None and ch == ",":
            out.append(part.strip())
            part = ""
            continue
        part += ch
    out.append(part.strip())
    return out


judge_dev.split_fact = split_fact  # world facts with a comma inside a quoted message too


STEP = re.compile(r"^\s*([A-Za-z_][\w-]*)\s*(?:\((.*)\))?\s*$", re.S)


def parse_avoid(text: str):
    """'pick_up(object=cup)' -> ('pick_up', {'object': 'cup'})."""
    m = STEP.match(text)
    if not m:
        raise ValueError(f"bad avoid entry {text!r}")
    args = {}
    for part in (m.group(2) or "").split(","):
        if part.strip():
            key, _, value = part.partition("=")
            if not _:
                raise ValueError(f"avoid entry {text!r}: write param=value")
            args[key.strip()] = value.strip()
    return m.group(1), args


def check_plan(domain: Domain, steps, stages, never=(), avoid=()):
    """Simulate `steps`; return None when they reach `stages` in order, else the reason."""
    state = domain.init
    goals = [[domain.literal(f) for f in stage] for stage in stages]
    # (True, atom, k): never made true (before goal stage k is reached, for "... until
    # stage k", as `--never` reads it; k = 0: at any time)
    forbidden = []
    for fact in never:
        until = re.fullmatch(r"(.*?)\s+until\s+stage\s+(\d+)", fact.strip())
        positive, atom = domain.literal(until.group(1) if until else fact)
        forbidden.append((positive, atom, int(until.group(2)) if until else 0))
    avoided = [parse_avoid(a) for a in avoid]
    became_true = {}
    reached = []

    def counts(k, state):
        for positive, atom in goals[k]:
            if (atom in state) != positive:
                return False
            if k > 0 and positive and atom not in domain.init and \
                    became_true.get(atom, -1) <= reached[k - 1]:
                return False
        return True

    def advance(state, index):
        while len(reached) < len(goals) and counts(len(reached), state):
            reached.append(index)

    advance(state, 0)
    for index, step in enumerate(steps, 1):
        args = step.get("args") or {}
        said = f"step {index} {step.get('capability')}" \
               f"({', '.join(f'{k}={v}' for k, v in args.items())})"
        for name, want in avoided:
            if step.get("capability") == name and all(
                    norm_text(args.get(k)) == norm_text(v) for k, v in want.items()):
                return f"{said} was to be avoided"
        nxt, err = domain.apply(state, step.get("capability"), args)
        if nxt is None:
            return f"{said} is not applicable: {err}"
        for atom in nxt - state:
            became_true[atom] = index
        for positive, atom, until in forbidden:
            if until and len(reached) >= until:
                continue
            if atom in (nxt - state if positive else state - nxt):
                return f"{said} makes {fact_text(atom)} {'true' if positive else 'false'}, " \
                       "which was never to happen"
        state = nxt
        advance(state, index)
    if len(reached) < len(goals):
        k = len(reached)
        missing = [("" if p else "not ") + fact_text(a) for p, a in goals[k] if (a in state) != p]
        why = f"missing at the end: {', '.join(missing)}" if missing else \
            "its facts did not become true after the previous stage"
        return f"stage {k + 1} {stages[k]} not reached ({why})"
    for positive, atom in goals[-1] if goals else []:
        if (atom in state) != positive:
            return f"{'' if positive else 'not '}{fact_text(atom)} does not hold at the end"
    return None


# --------------------------------------------------------------------------------------------
# Running the tool.
# --------------------------------------------------------------------------------------------

def tool_takes_constraints() -> bool:
    try:
        proc = subprocess.run(tool_command() + ["plan", "--help"], capture_output=True,
                              text=True, timeout=60)
    except (OSError, subprocess.TimeoutExpired):
        return False
    return "--never" in proc.stdout and "--avoid" in proc.stdout


def judge_case(case, domain: Domain, path: Path, goals_mode: bool, timeout: float,
               constraints: bool):
    """Return (passed, why, output, wrong_plan)."""
    never, avoid = case.get("never") or [], case.get("avoid") or []
    if goals_mode:
        if case["status"] != "planned":
            return None, "skipped (not a planned case)", {}, False
        if not case["stages"]:
            return True, "", {"status": "planned", "steps": []}, False  # nothing to do
        argv = ["plan", "--domain", str(path), "--json"]
        for stage in case["stages"]:
            argv += ["--goal", ", ".join(stage)]
        if constraints:
            for fact in never:
                argv += ["--never", fact]
            for step in avoid:
                argv += ["--avoid", step]
    else:
        argv = [case["text"], "--domain", str(path), "--json"]
    out = run_tool(argv, timeout)
    status = out.get("status")
    if status != case["status"]:
        return False, f"status {status}, expected {case['status']}", out, status == "planned"
    if status != "planned":
        return True, "", out, False
    why = check_plan(domain, out.get("steps") or [], case["stages"], never, avoid)
    return why is None, why or "", out, why is not None


def domains_in(folder: Path) -> list[str]:
    return sorted(p.name[: -len("_cases.jsonl")] for p in folder.glob("*_cases.jsonl")
                  if (folder / (p.name[: -len("_cases.jsonl")] + ".yaml")).exists())


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--dir", default=".", help="the folder of domains and cases")
    parser.add_argument("--goals", action="store_true",
                        help="plan each case's expected stages with `plan --goal` instead")
    parser.add_argument("--domain", action="append", help="only this domain (repeatable)")
    parser.add_argument("--ids", help="only these case ids, comma separated")
    parser.add_argument("--jobs", type=int, default=4, help="cases run in parallel (default 4)")
    parser.add_argument("--timeout", type=float, default=120, help="seconds per case")
    parser.add_argument("--verbose", action="store_true", help="print the steps of failures")
    args = parser.parse_args(argv)
    folder = (HERE / args.dir) if not Path(args.dir).is_absolute() else Path(args.dir)
    if not folder.is_dir():
        folder = Path(args.dir).resolve()
    names = domains_in(folder)
    if not names:
        sys.exit(f"{folder}: no <name>.yaml with a <name>_cases.jsonl")
    for name in args.domain or ():
        if name not in names:
            sys.exit(f"--domain {name}: not in {folder} (there: {', '.join(names)})")
    ids = set(args.ids.split(",")) if args.ids else None
    constraints = args.goals and tool_takes_constraints()
    total_ok = total_n = total_wrong = 0
    summary = []
    for name in args.domain or names:
        path = folder / f"{name}.yaml"
        domain = Domain(path)
        cases = [json.loads(line) for line in
                 (folder / f"{name}_cases.jsonl").read_text(encoding="utf-8").splitlines()
                 if line.strip()]
        cases = [c for c in cases if ids is None or c["id"] in ids]
        with ThreadPoolExecutor(max(1, args.jobs)) as pool:
            results = list(pool.map(
                lambda c: judge_case(c, domain, path, args.goals, args.timeout, constraints),
                cases))
        ok = n = wrong = 0
        for case, (passed, why, out, wrong_plan) in zip(cases, results):
            if passed is None:
                print(f"SKIP {case['id']}  {case['text']}")
                continue
            n += 1
            wrong += bool(wrong_plan)
            if passed:
                ok += 1
                print(f"PASS {case['id']}  {case['text']}")
                continue
            mark = "  (WRONG PLAN)" if wrong_plan else ""
            print(f"FAIL {case['id']}  {case['text']}{mark}")
            extra = "".join(f" {k}={json.dumps(case[k])}" for k in ("never", "avoid") if case.get(k))
            print(f"     expected {case['status']} {json.dumps(case['stages'])}{extra}")
            print(f"     got {out.get('status')} goals={json.dumps(out.get('goals'))} "
                  f"reason={out.get('reason')!r}")
            print(f"     why: {why}")
            if args.verbose and out.get("steps"):
                for s in out["steps"]:
                    print(f"       {s.get('capability')} {json.dumps(s.get('args'))}")
        total_ok += ok
        total_n += n
        total_wrong += wrong
        summary.append(f"{name}: {ok}/{n} = {ok / n if n else 0:.4f}, wrong plans {wrong}")
    for line in summary:
        print(line)
    print(f"wrong plans reported as planned: {total_wrong}")
    print(f"accuracy: {total_ok / total_n if total_n else 0:.4f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
