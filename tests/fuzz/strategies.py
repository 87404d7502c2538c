"""Fuzzing strategies: wrong-typed values, mutated real files, odd bytes, s-expressions."""

from __future__ import annotations

import copy
import json
import re
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import yaml
from hypothesis import strategies as st

ROOT = Path(__file__).resolve().parents[2]

# Strings that mean something somewhere: names of the bundled domains, types, keywords, syntax.
WORDS = ["household", "humanoid", "item", "place", "object", "location", "robot_at", "holding",
         "item_at", "hand_empty", "red_cup", "user", "table", "text", "float", "int", "bool",
         "string", "not", "and", "either", "?x", "-", "", " ", "\t", "\n", "a b", "a(b)",
         "p(x, y)", "not p(x)", "x != y", "x == y", "*", "true", "false", "on", "null", "~",
         "1", "1.5", "-3", "nan", "inf", "1e400", "²", "Ünïcödé", "名前", "\x00", "\u200b",
         "\ufeff", "define", ":action", "{x}", "package/action/Name", "a.b", "..", "/"]

scalars = st.one_of(st.none(), st.booleans(), st.integers(-(2 ** 70), 2 ** 70),
                    st.floats(allow_nan=True, allow_infinity=True), st.sampled_from(WORDS),
                    st.text(max_size=12))
keys = st.one_of(st.sampled_from(WORDS), st.text(max_size=8), st.integers(-3, 3), st.none(),
                 st.booleans())
# Any value a YAML or JSON file can hold, kept small.
values = st.recursive(scalars, lambda inner: st.one_of(
    st.lists(inner, max_size=3), st.dictionaries(keys, inner, max_size=3)), max_leaves=8)


def _paths(tree: Any, prefix: tuple[Any, ...] = ()) -> list[tuple[Any, ...]]:
    """Every path to a node below the root, parents before children."""
    out: list[tuple[Any, ...]] = []
    items = (tree.items() if isinstance(tree, dict) else enumerate(tree)
             if isinstance(tree, list) else ())
    for key, child in items:
        out.append((*prefix, key))
        out.extend(_paths(child, (*prefix, key)))
    return out


def _node(tree: Any, path: Sequence[Any]) -> Any:
    for key in path:
        tree = tree[key]
    return tree


@st.composite
def mutated(draw: st.DrawFn, base: Any, max_edits: int = 3) -> Any:
    """`base` (a parsed file) with 1..max_edits nodes replaced, deleted, wrapped or added."""
    tree = copy.deepcopy(base)
    for _ in range(draw(st.integers(1, max_edits))):
        paths = _paths(tree)
        if not paths:
            return draw(values)
        path = draw(st.sampled_from(paths))
        parent, key = _node(tree, path[:-1]), path[-1]
        op = draw(st.sampled_from(["replace", "replace", "delete", "wrap", "add", "stringify"]))
        if op == "replace":
            parent[key] = draw(values)
        elif op == "delete":
            del parent[key]
        elif op == "wrap":
            parent[key] = draw(st.sampled_from([[parent[key]], {"x": parent[key]},
                                                [[parent[key]]]]))
        elif op == "stringify":
            parent[key] = str(parent[key])
        elif isinstance(parent, dict):
            parent[draw(keys)] = draw(values)
        else:
            parent.insert(draw(st.integers(0, len(parent))), draw(values))
    return tree


def dump_yaml(data: Any) -> str:
    """YAML text of `data` (keys in their order, unicode kept)."""
    return yaml.safe_dump(data, allow_unicode=True, sort_keys=False)


def dump_json(data: Any) -> str:
    """JSON text of `data`; NaN and Infinity are written as Python's json writes them."""
    return json.dumps(data, ensure_ascii=False)


# Bytes that break text: invalid UTF-8, NUL, BOMs, a lone surrogate's encoding, CR, tabs.
ODD_BYTES = [b"\xff", b"\xfe\xff", b"\xef\xbb\xbf", b"\x00", b"\xc3", b"\xed\xa0\x80", b"\r",
             b"\t", b"\x1b[0m", b"\x85", b"\xe2\x80\xa8", b": ", b"- ", b"{", b"[", b"&a", b"*a",
             b"!!python/object:os.system", b"%YAML 1.1\n", b"---\n", b"...\n", b"\"", b"'"]


@st.composite
def spliced(draw: st.DrawFn, originals: Sequence[bytes]) -> bytes:
    """A real file cut short, or with odd bytes spliced in at random places."""
    data = draw(st.sampled_from(list(originals)))
    if draw(st.booleans()):
        return data[:draw(st.integers(0, len(data)))]
    for _ in range(draw(st.integers(1, 3))):
        at = draw(st.integers(0, len(data)))
        cut = draw(st.integers(0, 3))
        data = data[:at] + draw(st.sampled_from(ODD_BYTES) | st.binary(min_size=1, max_size=4)) \
            + data[at + cut:]
    return data


def file_bytes(originals: Sequence[bytes]) -> st.SearchStrategy[bytes]:
    """Random bytes, or real files cut short or spliced with odd bytes."""
    return st.one_of(st.binary(max_size=120), spliced(originals),
                     st.text(max_size=60).map(lambda s: s.encode("utf-8")))


# --- PDDL ---------------------------------------------------------------------------------------

PDDL_TOKENS = ["(", ")", "-", "?", "?x", "?y", "either", "(either a b)", ":requirements",
               ":strips", ":typing", ":adl", ":fluents", ":durative-actions", ":derived",
               ":numeric-fluents", ":constants", ":types", ":predicates", ":functions",
               ":action", ":parameters", ":precondition", ":effect", ":objects", ":init",
               ":goal", ":domain", ":metric", "minimize", "and", "not", "or", "forall",
               "exists", "when", "=", "increase", "(total-cost)", "(increase (total-cost) 1)",
               "1", "1.5", "-1", "nan", "object", "number", "define", "domain", "problem", ";",
               "é", "\x00", '"', "NIL", "()", "(())", "(not)", "(not ())", "(and)", "(= ?x)",
               "(= (total-cost) 0)", "(at ?x)", "(p a b)", "x", "t", "#t", "|a|", "\\"]

_PDDL_TOKEN = re.compile(r"\(|\)|[^\s()]+")


def pddl_tokens(text: str) -> list[str]:
    """The parentheses and atoms of PDDL text (comments kept as atoms: they are odd input too)."""
    return _PDDL_TOKEN.findall(text)


@st.composite
def mutated_pddl(draw: st.DrawFn, texts: Sequence[str]) -> str:
    """Real PDDL with tokens deleted, duplicated, replaced or inserted, or cut short."""
    text = draw(st.sampled_from(list(texts)))
    if draw(st.integers(0, 3)) == 0:
        return text[:draw(st.integers(0, len(text)))]
    tokens = pddl_tokens(text)
    for _ in range(draw(st.integers(1, 3))):
        at = draw(st.integers(0, len(tokens)))
        op = draw(st.sampled_from(["delete", "duplicate", "replace", "insert"]))
        odd = draw(st.sampled_from(PDDL_TOKENS) | st.text(min_size=1, max_size=4))
        if op == "delete":
            del tokens[at:at + draw(st.integers(1, 4))]
        elif op == "duplicate" and at < len(tokens):
            tokens.insert(at, tokens[at])
        elif op == "replace" and at < len(tokens):
            tokens[at] = odd
        else:
            tokens.insert(at, odd)
    return " ".join(tokens)


sexprs = st.recursive(st.sampled_from(PDDL_TOKENS[2:]) | st.sampled_from(WORDS[:20]),
                      lambda inner: st.lists(inner, max_size=4), max_leaves=25)


def render_sexpr(node: Any) -> str:
    """`["a", ["b"]]` -> `(a (b))`."""
    if isinstance(node, list):
        return "(" + " ".join(render_sexpr(n) for n in node) + ")"
    return str(node)


@st.composite
def random_pddl(draw: st.DrawFn, kind: str) -> str:
    """A random s-expression, bare or inside `(define (domain|problem NAME) ...)`."""
    body = [draw(sexprs) for _ in range(draw(st.integers(0, 4)))]
    if draw(st.booleans()):
        return " ".join(render_sexpr(b) for b in body)
    name = draw(st.sampled_from(["d", "x", "", "?x", "(a)", "1"]))
    return f"(define ({kind} {name}) {' '.join(render_sexpr(b) for b in body)})"


# --- facts and instructions ----------------------------------------------------------------------

FACT_PIECES = ["(", ")", ",", " ", '"', "'", "!", "~", "¬", "not ", "not(", "=", "==", "!=",
               "-", "_", ".", ":", ";", "\t", "\n", "é", "1", "x", "?x", "()", "((", "))"]


@st.composite
def fact_texts(draw: st.DrawFn, predicates: Sequence[str], objects: Sequence[str]) -> str:
    """Text that looks like a fact: a predicate with arguments, odd prefixes and punctuation."""
    if draw(st.integers(0, 3)) == 0:
        return draw(st.text(max_size=30) | st.lists(
            st.sampled_from([*FACT_PIECES, "a", "b", "z"]), max_size=20).map("".join))
    names = st.sampled_from(list(objects) + WORDS) | st.text(max_size=6)
    pred = draw(st.sampled_from(list(predicates)) | names)
    prefix = draw(st.sampled_from(["", "", "not ", "!", "~", "¬", "(", "not(", "NOT ", " "]))
    args = draw(st.lists(names | st.sampled_from(FACT_PIECES), max_size=4))
    parens = draw(st.sampled_from(["()", "()", "", "(", ")", "(())", "[]"]))
    text = pred if not parens else pred + parens[:len(parens) // 2] + \
        draw(st.sampled_from([",", ", ", " ", ",,"])).join(args) + parens[len(parens) // 2:]
    suffix = draw(st.sampled_from(["", "", ")", ",", " ", "\n"]))
    return prefix + text + suffix


GLUE_WORDS = ["and", "then", "it", "them", "there", "here", "back", "both", "all", "every",
              "each", "if", "unless", "until", "when", "twice", "three", "3", "0", "-1", "1e400",
              "nan", "²", "①", "seconds", "minutes", "not", "don't", "never", "stop", "please",
              "me", "my", "your", "left", "right", ",", ".", "?", "!", "'", '"', "the", "a",
              "to", "from", "on", "in", "with", "of", "after", "before", "first", "again"]


# --- the real files the mutations start from -----------------------------------------------------

def yaml_domain_files() -> list[Path]:
    """The bundled YAML domains."""
    return sorted((ROOT / "domains").glob("*.yaml"))


def world_files() -> list[tuple[str, Path]]:
    """(bundled domain name, world file) for the example problems."""
    return [(p.stem.split("_")[0], p) for p in sorted((ROOT / "problems").glob("*.yaml"))]


def pddl_pairs() -> list[tuple[Path, Path]]:
    """(domain.pddl, its smallest problem) from the bundled, golden and IPC folders."""
    folders = [ROOT / "domains" / "blocksworld", *sorted((ROOT / "tests" / "golden").iterdir()),
               *sorted((ROOT / "benchmarks" / "data" / "ipc").iterdir())]
    pairs = []
    for folder in folders:
        domain = folder / "domain.pddl"
        problems = sorted((p for p in folder.glob("*.pddl") if p.name != "domain.pddl"),
                          key=lambda p: p.stat().st_size)
        if domain.is_file() and problems and problems[0].stat().st_size < 20_000:
            pairs.append((domain, problems[0]))
    return pairs


# --- structurally plausible domain and world files -------------------------------------------

def sloppy(good: st.SearchStrategy[Any]) -> st.SearchStrategy[Any]:
    """`good` most of the time; now and then any value (a list for a string, None, a number)."""
    return st.one_of(good, good, good, good, good, values)


def sloppy_key(good: st.SearchStrategy[Any]) -> st.SearchStrategy[Any]:
    """A mapping key: `good` most of the time, now and then a number, None, a bool or text."""
    return st.one_of(good, good, good, good, good, keys)


# Small name pools, so that types, predicates, parameters and objects refer to each other.
TYPE_NAMES = ["place", "item", "object", "text", "float", "int", "bool", "string"]
PREDICATE_NAMES = ["at", "has", "ready", "said"]
PARAM_NAMES = ["x", "y", "from", "speed", "msg"]
OBJECT_NAMES = ["kitchen", "cup", "home", "user"]
_names = st.sampled_from(TYPE_NAMES + PREDICATE_NAMES + PARAM_NAMES + OBJECT_NAMES + WORDS[:40])


@st.composite
def plausible_domains(draw: st.DrawFn, with_world: bool = True) -> dict[str, Any]:
    """A domain file's data shaped like a real one, with wrong-typed values here and there."""
    type_names = st.sampled_from(TYPE_NAMES) | _names
    facts = sloppy(fact_texts(PREDICATE_NAMES, PARAM_NAMES + OBJECT_NAMES))
    fact_lists = sloppy(st.lists(facts, max_size=3))
    parent = sloppy(type_names | st.fixed_dictionaries(
        {"parent": sloppy(type_names)}, optional={"description": sloppy(st.text(max_size=5))}))
    args = sloppy(st.lists(sloppy(type_names), max_size=3) | st.dictionaries(
        _names, sloppy(type_names), max_size=2))
    predicate_entry = sloppy(args | st.fixed_dictionaries(
        {"args": args}, optional={"description": sloppy(st.text(max_size=5))}))
    param = sloppy(type_names | st.fixed_dictionaries({"type": sloppy(type_names)}, optional={
        "planning_only": sloppy(st.booleans()), "default": scalars, "min": scalars,
        "max": scalars, "choices": sloppy(st.lists(scalars, max_size=3)),
        "enum": sloppy(st.lists(scalars, max_size=3)), "required": scalars,
        "exclusive_min": scalars, "description": scalars}))
    invoke = st.fixed_dictionaries({}, optional={
        "ros_action": sloppy(st.sampled_from(["/go", "go", ""])),
        "ros_service": sloppy(st.sampled_from(["/srv", ""])),
        "interface": sloppy(st.sampled_from(["pkg/action/Go", "pkg/srv/Go", "a/b", "a//c"])),
        "goal": sloppy(st.dictionaries(sloppy_key(st.sampled_from([*PARAM_NAMES, "*"])), sloppy(
            st.sampled_from(["f", "a.b", "1x", ""]) | st.fixed_dictionaries(
                {"field": sloppy(st.sampled_from(["f", "a.b"]))},
                optional={"codes": sloppy(st.dictionaries(_names, scalars, max_size=2))})),
            max_size=2)),
        "request": values, "response": values,
        "result": sloppy(st.dictionaries(st.sampled_from(["success", "facts", "error", "x"]),
                                         sloppy(st.sampled_from(["ok", "a.b", ""])),
                                         max_size=2)),
        "feedback": scalars, "python": scalars, "timeout": scalars})
    capability = sloppy(st.fixed_dictionaries(
        {"name": sloppy(_names)},
        optional={"description": scalars,
                  "parameters": sloppy(st.dictionaries(_names, param, max_size=3) | st.lists(
                      st.fixed_dictionaries({"name": sloppy(_names), "type": sloppy(
                          type_names)}), max_size=2)),
                  "preconditions": fact_lists, "effects": fact_lists,
                  "postconditions": fact_lists, "cost": scalars,
                  "tags": sloppy(st.lists(sloppy(_names), max_size=2)),
                  "phrases": sloppy(st.lists(sloppy(st.sampled_from(
                      ["go to {x}", "{", "{nope}", "say {msg}", ""])), max_size=2)),
                  "invoke": sloppy(invoke), "requires_confirmation": scalars,
                  "ros_action": scalars, "metadata": values}))
    data: dict[str, Any] = draw(st.fixed_dictionaries(
        {"name": sloppy(_names)},
        optional={
            "description": scalars,
            "types": sloppy(st.dictionaries(_names, parent, max_size=3) | st.lists(
                sloppy(type_names | st.fixed_dictionaries({"name": sloppy(type_names),
                                                           "parent": sloppy(type_names)})),
                max_size=3)),
            "constants": sloppy(st.dictionaries(_names, sloppy(type_names), max_size=2)),
            "predicates": sloppy(st.dictionaries(st.sampled_from(PREDICATE_NAMES) | _names,
                                                 predicate_entry, max_size=4) | st.lists(
                sloppy(facts | st.fixed_dictionaries({"name": sloppy(_names), "args": args})),
                max_size=3)),
            "capabilities": sloppy(st.lists(capability, max_size=3)),
            "codes": values,
        }))
    if with_world and draw(st.booleans()):
        data["world"] = draw(sloppy(plausible_worlds(OBJECT_NAMES, type_names, facts)))
    return data


def plausible_worlds(objects: Sequence[str], types: st.SearchStrategy[Any],
                     facts: st.SearchStrategy[Any]) -> st.SearchStrategy[dict[str, Any]]:
    """A world's data (objects, facts, goal) with wrong-typed values here and there."""
    obj = sloppy(types | st.fixed_dictionaries({"type": sloppy(types)}, optional={
        "aliases": sloppy(st.lists(sloppy(st.text(max_size=6)), max_size=2)),
        "attributes": sloppy(st.dictionaries(sloppy_key(_names), sloppy(_names), max_size=2)),
        "description": scalars}))
    fact_lists = sloppy(st.lists(facts, max_size=3))
    return st.fixed_dictionaries({}, optional={
        "objects": sloppy(st.dictionaries(sloppy_key(st.sampled_from(list(objects)) | _names), obj,
                                          max_size=4) | st.lists(
            st.fixed_dictionaries({"name": sloppy(_names), "type": sloppy(types)}),
            max_size=2)),
        "facts": fact_lists,
        "goal": sloppy(facts | fact_lists | st.lists(fact_lists, max_size=2)),
        "goals": values})
