#!/usr/bin/env python3
"""Judge lingua-pddl's text interpretation on fresh robot domains (first runs).

A copy of ../newdomains/judge_dev.py (its YAML reader and STRIPS simulator unchanged) with:
- the domains found in a folder (`--dir DIR`: every `<name>.yaml` with a `<name>_cases.jsonl`);
- two optional fields per case for prohibitions: `never` (facts that must not become true in
  any state the printed plan passes through) and `avoid` (steps that must not appear:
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
import itertools
import json
import os
import re
import shlex
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

HERE = Path(__file__).resolve().parent
VALUE_TYPES = {"text", "int", "float", "bool"}
VALUE_ALIASES = {"string": "text", "str": "text", "integer": "int", "number": "float",
                 "double": "float", "boolean": "bool"}


# --------------------------------------------------------------------------------------------
# A reader for the YAML subset of the domain files: block mappings and sequences, one-line flow
# mappings and sequences, quoted and plain scalars, comments.
# --------------------------------------------------------------------------------------------

class YamlError(ValueError):
    pass


def _strip_comment(line: str) -> str:
    quote = None
    for i, ch in enumerate(line):
        if quote:
            if ch == quote:
                quote = None
        elif ch in "\"'" and (i == 0 or line[i - 1] in " \t[{,:-"):
            quote = ch
        elif ch == "#" and (i == 0 or line[i - 1] in " \t"):
            return line[:i].rstrip()
    return line.rstrip()


def _scalar(text: str):
    text = text.strip()
    if text in ("", "~", "null", "Null", "NULL"):
        return None
    if text in ("true", "True", "TRUE"):
        return True
    if text in ("false", "False", "FALSE"):
        return False
    if re.fullmatch(r"[-+]?\d+", text):
        return int(text)
    if re.fullmatch(r"[-+]?(\d+\.\d*|\.\d+|\d+)([eE][-+]?\d+)?", text):
        return float(text)
    return text


def _quoted(s: str, i: int):
    q = s[i]
    i += 1
    out = []
    while i < len(s):
        ch = s[i]
        if q == "'" and ch == "'":
            if i + 1 < len(s) and s[i + 1] == "'":
                out.append("'")
                i += 2
                continue
            return "".join(out), i + 1
        if q == '"' and ch == "\\" and i + 1 < len(s):
            out.append({"n": "\n", "t": "\t", '"': '"', "\\": "\\"}.get(s[i + 1], s[i + 1]))
            i += 2
            continue
        if q == '"' and ch == '"':
            return "".join(out), i + 1
        out.append(ch)
        i += 1
    raise YamlError(f"unterminated quote in {s!r}")


def _flow(s: str, i: int):
    """Parse one flow value at s[i:]; return (value, next index)."""
    while i < len(s) and s[i] == " ":
        i += 1
    if i >= len(s):
        return None, i
    ch = s[i]
    if ch in "\"'":
        return _quoted(s, i)
    if ch == "[":
        items, i = [], i + 1
        while True:
            while i < len(s) and s[i] == " ":
                i += 1
            if i < len(s) and s[i] == "]":
                return items, i + 1
            value, i = _flow(s, i)
            items.append(value)
            while i < len(s) and s[i] == " ":
                i += 1
            if i < len(s) and s[i] == ",":
                i += 1
            elif i < len(s) and s[i] == "]":
                return items, i + 1
            else:
                raise YamlError(f"bad flow sequence in {s!r}")
    if ch == "{":
        mapping, i = {}, i + 1
        while True:
            while i < len(s) and s[i] == " ":
                i += 1
            if i < len(s) and s[i] == "}":
                return mapping, i + 1
            if s[i] in "\"'":
                key, i = _quoted(s, i)
            else:
                j = i
                while j < len(s) and not (s[j] == ":" and (j + 1 == len(s) or s[j + 1] in " ,}")):
                    j += 1
                key, i = s[i:j].strip(), j
            if i >= len(s) or s[i] != ":":
                raise YamlError(f"bad flow mapping in {s!r}")
            value, i = _flow(s, i + 1)
            mapping[key] = value
            while i < len(s) and s[i] == " ":
                i += 1
            if i < len(s) and s[i] == ",":
                i += 1
            elif i < len(s) and s[i] == "}":
                return mapping, i + 1
            else:
                raise YamlError(f"bad flow mapping in {s!r}")
    j = i
    while j < len(s) and s[j] not in ",]}":
        j += 1
    return _scalar(s[i:j]), j


def _value(text: str):
    text = text.strip()
    if text[:1] in ("[", "{", '"', "'"):
        value, end = _flow(text, 0)
        if text[end:].strip():
            raise YamlError(f"trailing text after {text!r}")
        return value
    return _scalar(text)


def _split_key(content: str):
    """Return (key, rest) when `content` starts a mapping entry, else None."""
    if content[:1] in "\"'":
        key, end = _quoted(content, 0)
        rest = content[end:]
        if rest.startswith(":") and (len(rest) == 1 or rest[1] == " "):
            return key, rest[1:].strip()
        return None
    if content[:1] in "[{":
        return None
    m = re.match(r"([^:]+?):(\s+|$)", content)
    if not m:
        return None
    return m.group(1).strip(), content[m.end():].strip()


def load_yaml(text: str):
    lines = []
    for raw in text.splitlines():
        if "\t" in raw[: len(raw) - len(raw.lstrip())]:
            raise YamlError("tabs in indentation")
        line = _strip_comment(raw)
        if line.strip() and line.strip() != "---":
            lines.append([len(line) - len(line.lstrip()), line.strip()])

    def block(i: int, indent: int):
        if lines[i][1].startswith("- ") or lines[i][1] == "-":
            return sequence(i, indent)
        return mapping(i, indent)

    def child(i: int, indent: int, seq_ok: bool):
        """The value of a key whose text was empty: the block on the following lines."""
        if i < len(lines) and (lines[i][0] > indent or (
                seq_ok and lines[i][0] == indent and lines[i][1].startswith("-"))):
            return block(i, lines[i][0])
        return None, i

    def mapping(i: int, indent: int):
        out = {}
        while i < len(lines) and lines[i][0] == indent and not lines[i][1].startswith("- "):
            entry = _split_key(lines[i][1])
            if entry is None:
                raise YamlError(f"expected 'key: value', got {lines[i][1]!r}")
            key, rest = entry
            if rest:
                out[key] = _value(rest)
                i += 1
            else:
                out[key], i = child(i + 1, indent, True)
        return out, i

    def sequence(i: int, indent: int):
        out = []
        while i < len(lines) and lines[i][0] == indent and (
                lines[i][1].startswith("- ") or lines[i][1] == "-"):
            content = lines[i][1][1:].strip()
            if not content:
                value, i = child(i + 1, indent, False)
                out.append(value)
                continue
            if _split_key(content) is not None:
                lines[i] = [indent + 2, content]
                value, i = mapping(i, indent + 2)
                out.append(value)
                continue
            out.append(_value(content))
            i += 1
        return out, i

    if not lines:
        return None
    value, end = block(0, lines[0][0])
    if end != len(lines):
        raise YamlError(f"unexpected line {lines[end][1]!r}")
    return value


# --------------------------------------------------------------------------------------------
# The domain and a STRIPS simulator (negative preconditions, delete effects, equalities).
# --------------------------------------------------------------------------------------------

def norm_text(value) -> str:
    s = " ".join(str(value).split()).lower()
    s = s.strip(" \"'“”‘’")
    s = s.rstrip(".!?,;:").strip(" \"'“”‘’")
    return s


def canon(value, vtype: str) -> str:
    """The canonical text of an argument of type `vtype` (an object type or a value type)."""
    if vtype in ("int", "float"):
        try:
            number = float(value)
        except (TypeError, ValueError):
            return norm_text(value)
        return str(int(number)) if number.is_integer() else repr(number)
    if vtype == "bool":
        return "true" if str(value).lower() == "true" else "false"
    if vtype == "text":
        return norm_text(value)
    return str(value).strip()


FACT = re.compile(r"^\s*(not\s+)?([A-Za-z_][\w-]*)\s*(?:\((.*)\))?\s*$", re.S)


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


class Domain:
    def __init__(self, path: Path) -> None:
        data = load_yaml(path.read_text(encoding="utf-8"))
        self.name = data.get("name", path.stem)
        self.parent = {}
        for name, spec in (data.get("types") or {}).items():
            self.parent[name] = (spec or {}).get("parent", "object") if isinstance(spec, dict) \
                else "object"
        self.predicates = {}
        for name, spec in (data.get("predicates") or {}).items():
            args = (spec or {}).get("args", []) if isinstance(spec, dict) else []
            if isinstance(args, dict):
                args = list(args.values())
            self.predicates[name] = [VALUE_ALIASES.get(a, a) for a in args]
        self.objects = {}
        for name, t in (data.get("constants") or {}).items():
            self.objects[name] = t if isinstance(t, str) else t["type"]
        world = data.get("world") or {}
        for name, spec in (world.get("objects") or {}).items():
            self.objects[name] = spec if isinstance(spec, str) else spec["type"]
        self.capabilities = {}
        for cap in data.get("capabilities") or []:
            params = cap.get("parameters") or {}
            if isinstance(params, list):
                params = {p["name"]: p for p in params}
            norm = {}
            for pname, spec in params.items():
                spec = {"type": spec} if isinstance(spec, str) else dict(spec)
                spec["type"] = VALUE_ALIASES.get(spec["type"], spec["type"])
                norm[pname] = spec
            pre = [str(p) for p in cap.get("preconditions") or []]
            eff = [str(e) for e in cap.get("effects") or []]
            self.capabilities[cap["name"]] = {"params": norm, "pre": pre, "eff": eff}
        init = [self.literal(str(f)) for f in world.get("facts") or []]
        if any(not positive for positive, _ in init):
            raise ValueError(f"{path.name}: world facts must be positive")
        self.init = frozenset(atom for _, atom in init)

    def is_a(self, t: str, want: str) -> bool:
        seen = set()
        while t and t not in seen:
            if t == want or want == "object":
                return True
            seen.add(t)
            t = self.parent.get(t)
        return False

    def literal(self, text: str, bind=None):
        positive, name, args = split_fact(text)
        types = self.predicates.get(name)
        if types is None or len(types) != len(args):
            raise ValueError(f"undeclared predicate or wrong arity in {text!r}")
        out = []
        for a, t in zip(args, types):
            if bind is not None and a in bind:
                a = bind[a]
            out.append(canon(a, t))
        return positive, (name, *out)

    def check_value(self, spec, value):
        t = spec["type"]
        try:
            if t == "int":
                if float(value) != int(float(value)):
                    return None, f"{value!r} is not an int"
                v = int(float(value))
            elif t == "float":
                v = float(value)
            elif t == "bool":
                if str(value).lower() not in ("true", "false"):
                    return None, f"{value!r} is not a bool"
                v = str(value).lower() == "true"
            else:
                v = str(value)
        except (TypeError, ValueError):
            return None, f"{value!r} is not a {t}"
        if spec.get("choices") is not None and v not in spec["choices"] and \
                str(v) not in [str(c) for c in spec["choices"]]:
            return None, f"{value!r} is not one of {spec['choices']}"
        if t in ("int", "float"):
            lo, hi = spec.get("min"), spec.get("max")
            if lo is not None and (v <= lo if spec.get("exclusive_min") else v < lo):
                return None, f"{value!r} is below {lo}"
            if hi is not None and (v >= hi if spec.get("exclusive_max") else v > hi):
                return None, f"{value!r} is above {hi}"
        return v, None

    def candidates(self, spec, state):
        t = spec["type"]
        if t in VALUE_TYPES:
            if spec.get("default") is not None:
                return [spec["default"]]
            if spec.get("choices") is not None:
                return list(spec["choices"])
            values = set()
            for atom in state:
                for a, at in zip(atom[1:], self.predicates.get(atom[0], [])):
                    if at == t:
                        values.add(a)
            return sorted(values)
        return sorted(o for o, ot in self.objects.items() if self.is_a(ot, t))

    def _satisfied(self, cap, bind, state):
        for cond in cap["pre"]:
            m = re.fullmatch(r"\s*([\w-]+)\s*(!=|==)\s*([\w-]+)\s*", cond)
            if m:
                left = str(bind.get(m.group(1), m.group(1)))
                right = str(bind.get(m.group(3), m.group(3)))
                if (left == right) != (m.group(2) == "=="):
                    return f"{cond} is false"
                continue
            positive, atom = self.literal(cond, bind)
            if (atom in state) != positive:
                return f"{fact_text(atom)} is {'false' if positive else 'true'}"
        return None

    def apply(self, state, capability, args):
        """Return (next state, None) or (None, why the step is not applicable)."""
        cap = self.capabilities.get(capability)
        if cap is None:
            return None, f"unknown capability {capability!r}"
        args = dict(args or {})
        fixed, missing = {}, []
        for pname, spec in cap["params"].items():
            if pname in args and args[pname] is not None:
                value = args[pname]
                if spec["type"] in VALUE_TYPES:
                    v, err = self.check_value(spec, value)
                    if err:
                        return None, f"parameter {pname}: {err}"
                    fixed[pname] = v
                else:
                    value = str(value)
                    if value not in self.objects:
                        return None, f"parameter {pname}: unknown object {value!r}"
                    if not self.is_a(self.objects[value], spec["type"]):
                        return None, f"parameter {pname}: {value} is a {self.objects[value]}, " \
                                     f"not a {spec['type']}"
                    fixed[pname] = value
            else:
                missing.append(pname)
        for extra in set(args) - set(cap["params"]):
            return None, f"unknown parameter {extra!r}"
        pools = [self.candidates(cap["params"][p], state) for p in missing]
        first_err = None
        for combo in itertools.product(*pools):
            bind = {**fixed, **dict(zip(missing, combo))}
            err = self._satisfied(cap, bind, state)
            if err is None:
                adds, dels = set(), set()
                for e in cap["eff"]:
                    positive, atom = self.literal(e, bind)
                    (adds if positive else dels).add(atom)
                return frozenset((state - dels) | adds), None
            first_err = first_err or err
        if not missing:
            return None, first_err
        return None, (f"no value of the unsent {', '.join(missing)} makes it applicable"
                      + (f" (first try: {first_err})" if first_err else ""))


def fact_text(atom) -> str:
    return atom[0] if len(atom) == 1 else f"{atom[0]}({', '.join(atom[1:])})"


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
    forbidden = [domain.literal(f)[1] for f in never]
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
        for name, want in avoided:
            if step.get("capability") == name and all(
                    norm_text(args.get(k)) == norm_text(v) for k, v in want.items()):
                return f"step {index} {name}({', '.join(f'{k}={v}' for k, v in args.items())})" \
                       " was to be avoided"
        nxt, err = domain.apply(state, step.get("capability"), args)
        if nxt is None:
            text = ", ".join(f"{k}={v}" for k, v in args.items())
            return f"step {index} {step.get('capability')}({text}) is not applicable: {err}"
        for atom in nxt - state:
            became_true[atom] = index
            if atom in forbidden:
                return f"step {index} {step.get('capability')} makes {fact_text(atom)} true, " \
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

def tool_command() -> list[str]:
    return shlex.split(os.environ.get("LINGUA_PLAN", "lingua-plan"))


def run_tool(argv, timeout):
    try:
        proc = subprocess.run(tool_command() + argv, capture_output=True, text=True,
                              timeout=timeout)
    except subprocess.TimeoutExpired:
        return {"status": "judge_timeout", "reason": f"no answer in {timeout} s"}
    except FileNotFoundError as e:
        sys.exit(f"cannot run {os.environ.get('LINGUA_PLAN', 'lingua-plan')!r}: {e} "
                 "(install the project or set LINGUA_PLAN)")
    try:
        return json.loads(proc.stdout)
    except json.JSONDecodeError:
        tail = (proc.stderr or proc.stdout).strip().splitlines()[-3:]
        return {"status": "no_json", "reason": f"exit {proc.returncode}: {' | '.join(tail)}"}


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
