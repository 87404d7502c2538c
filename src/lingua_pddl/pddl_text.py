# SPDX-License-Identifier: MIT
"""PDDL text: our own writer (deterministic, minimal requirements, no grounding) and reader.

The writer emits what the task declares and nothing more: every type with an explicit parent,
the exact `:requirements` the text uses, and never an enumeration of possible facts. The reader
takes STRIPS with typing, negative preconditions, equality and constant action costs (the IPC
classical fragment) into our own Domain and World, with one-line errors that name the file, the
line and the construct.
"""

from __future__ import annotations

import difflib
import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from lingua_pddl.domain import ROOT_TYPE, VALUE_TYPES, Capability, Domain, first_error_message
from lingua_pddl.errors import CapabilityError, PddlSyntaxError
from lingua_pddl.facts import Atom, Equality, Literal
from lingua_pddl.names import PDDL_KEYWORDS
from lingua_pddl.task import EncodedTask
from lingua_pddl.world import World, check_world

# ---------------------------------------------------------------------------------------------
# writing


# Variable names some readers refuse although PDDL allows them after '?' (the `pddl` package
# rejects `?object`): such a parameter is written `?object-v`. Variables are local to an action,
# so plans, which name objects only, are unaffected.
_RESERVED_VARIABLES = frozenset({"object", "either", "number"}) | PDDL_KEYWORDS


def _variables(cap: Capability) -> dict[str, str]:
    """Parameter name -> the PDDL variable written for it (with '?')."""
    taken = {p.name for p in cap.parameters}
    out = {}
    for p in cap.parameters:
        name = p.name
        if name in _RESERVED_VARIABLES:
            name = f"{name}-v"
            while name in taken:
                name += "v"
            taken.add(name)
        out[p.name] = f"?{name}"
    return out


def _atom_text(atom: Atom, variables: dict[str, str]) -> str:
    args = " ".join(variables.get(a, a) for a in atom.args)
    return f"({atom.predicate}{' ' + args if args else ''})"


def _requirements(task: EncodedTask) -> list[str]:
    caps = task.domain.capabilities
    reqs = [":strips"]
    if _declared_types(task):
        reqs.append(":typing")
    if any(c.negative_preconditions for c in caps) or any(not g.positive for g in task.goal):
        reqs.append(":negative-preconditions")
    if any(c.equalities for c in caps):
        reqs.append(":equality")
    if not task.unit_cost:
        reqs.append(":action-costs")
    return reqs


def _value_types_used(domain: Domain) -> list[str]:
    used = {t for p in domain.predicates for t in p.args if t in VALUE_TYPES}
    used |= {c.type for c in domain.constants if c.type in VALUE_TYPES}
    return sorted(used)


def _declared_types(task: EncodedTask) -> list[tuple[str, str]]:
    pairs = [(t.name, t.parent) for t in task.domain.types]
    pairs += [(t, ROOT_TYPE) for t in _value_types_used(task.domain)]
    return pairs


def _typed_list(pairs: Iterable[tuple[str, str]], prefix: str = "") -> str:
    """`a b - t1 c - t2`, grouping consecutive names of the same type."""
    out: list[str] = []
    group: list[str] = []
    current: str | None = None
    for name, type_name in pairs:
        if type_name != current and group:
            out.append(f"{' '.join(group)} - {current}")
            group = []
        current = type_name
        group.append(prefix + name)
    if group:
        out.append(f"{' '.join(group)} - {current}")
    return " ".join(out)


def write_domain_pddl(task: EncodedTask) -> str:
    """Return the PDDL domain text of an encoded task."""
    domain = task.domain
    typed = bool(_declared_types(task))
    lines = [f"(define (domain {domain.name})",
             f"  (:requirements {' '.join(_requirements(task))})"]
    if typed:
        lines.append("  (:types")
        lines.extend(f"    {name} - {parent}" for name, parent in _declared_types(task))
        lines.append("  )")
    if domain.constants:
        consts = [(c.name, c.type)
                  for c in sorted(domain.constants, key=lambda c: (c.type, c.name))]
        text = _typed_list(consts) if typed else " ".join(n for n, _ in consts)
        lines.append(f"  (:constants {text})")
    lines.append("  (:predicates")
    for pred in domain.predicates:
        args = [(f"a{i}", t) for i, t in enumerate(pred.args)]
        text = _typed_list(args, "?") if typed else " ".join(f"?{n}" for n, _ in args)
        lines.append(f"    ({pred.name}{' ' + text if text else ''})")
    lines.append("  )")
    if not task.unit_cost:
        lines.append("  (:functions (total-cost) - number)")
    for cap in domain.capabilities:
        lines.extend(_action_lines(cap, typed, task.unit_cost))
    lines.append(")")
    return "\n".join(lines) + "\n"


def _action_lines(cap: Capability, typed: bool, unit_cost: bool) -> list[str]:
    params = cap.pddl_parameters()
    variables = _variables(cap)
    pairs = [(variables[p.name], p.type) for p in params]
    ptext = _typed_list(pairs) if typed else " ".join(n for n, _ in pairs)
    pre = [_atom_text(a, variables) for a in cap.preconditions]
    pre += [f"(not {_atom_text(a, variables)})" for a in cap.negative_preconditions]
    for eq in cap.equalities:
        text = f"(= {variables.get(eq.left, eq.left)} {variables.get(eq.right, eq.right)})"
        pre.append(text if eq.equal else f"(not {text})")
    eff = [_atom_text(a, variables) for a in cap.add_effects]
    eff += [f"(not {_atom_text(a, variables)})" for a in cap.delete_effects]
    if not unit_cost:
        eff.append(f"(increase (total-cost) {_number(cap.cost)})")
    # An empty precondition is still written: some readers (the `pddl` package) require it.
    lines = [f"  (:action {cap.name}", f"    :parameters ({ptext})",
             f"    :precondition (and{' ' if pre else ''}{' '.join(pre)})"]
    lines.append(f"    :effect (and {' '.join(eff)}))")
    return lines


def _number(x: float) -> str:
    return str(int(x)) if float(x).is_integer() else repr(float(x))


def write_problem_pddl(task: EncodedTask, name: str | None = None) -> str:
    """Return the PDDL problem text of an encoded task."""
    typed = bool(_declared_types(task))
    lines = [f"(define (problem {name or task.domain.name + '-task'})",
             f"  (:domain {task.domain.name})"]
    if task.objects:
        objs = _typed_list(task.objects) if typed else " ".join(n for n, _ in task.objects)
        lines.append(f"  (:objects {objs})")
    init = [_atom_text(a, {}) for a in sorted(task.init)]
    if not task.unit_cost:
        init.append("(= (total-cost) 0)")
    lines.append("  (:init")
    lines.extend(f"    {fact}" for fact in init)
    lines.append("  )")
    goal = [_atom_text(g.atom, {}) if g.positive else f"(not {_atom_text(g.atom, {})})"
            for g in task.goal]
    lines.append(f"  (:goal (and {' '.join(goal)}))")
    if not task.unit_cost:
        lines.append("  (:metric minimize (total-cost))")
    lines.append(")")
    return "\n".join(lines) + "\n"


# ---------------------------------------------------------------------------------------------
# reading

# Every requirement of PDDL 1.2 to 3.1 (and PPDDL's), known whether or not it is read.
_REQUIREMENT_NAMES = (
    ":strips :typing :negative-preconditions :disjunctive-preconditions :equality "
    ":existential-preconditions :universal-preconditions :quantified-preconditions "
    ":conditional-effects :fluents :numeric-fluents :object-fluents :adl :durative-actions "
    ":duration-inequalities :continuous-effects :derived-predicates :timed-initial-literals "
    ":preferences :constraints :action-costs :goal-utilities :time :domain-axioms "
    ":expression-evaluation :open-world :true-negation :ucpop :safety-constraints "
    ":action-expansions :foreach-expansions :dag-expansions :subgoals-through-axioms "
    ":probabilistic-effects :rewards :non-deterministic :mdp :multi-agent "
    ":unfactored-privacy :factored-privacy")
_REQUIREMENTS = frozenset(_REQUIREMENT_NAMES.split())

_SUPPORTED = ("STRIPS with :typing, :negative-preconditions, :equality and constant "
              ":action-costs")


@dataclass(frozen=True, slots=True)
class _Node:
    """An S-expression: a token (`text`) or a list (`items`), with its line."""

    line: int
    text: str | None = None
    items: tuple[_Node, ...] = ()

    @property
    def is_list(self) -> bool:
        return self.text is None

    def head(self) -> str:
        return (self.items[0].text or "") if self.is_list and self.items else ""


_TOKEN = re.compile(r";[^\n]*|\(|\)|[^\s()]+|\n")


def parse_sexpr(text: str, source: str) -> _Node:
    """Parse PDDL text into one S-expression tree.

    Raises:
        PddlSyntaxError: for unbalanced parentheses or trailing text.
    """
    stack: list[list[_Node]] = [[]]
    starts: list[int] = []
    line = 1
    for m in _TOKEN.finditer(text):
        tok = m.group(0)
        if tok == "\n":
            line += 1
        elif tok.startswith(";"):
            continue
        elif tok == "(":
            stack.append([])
            starts.append(line)
        elif tok == ")":
            if len(stack) == 1:
                raise PddlSyntaxError("unexpected ')'", source=source, line=line,
                                      fix="remove it or add the matching '('")
            items = stack.pop()
            stack[-1].append(_Node(starts.pop(), items=tuple(items)))
        else:
            stack[-1].append(_Node(line, text=tok.lower()))
    if len(stack) > 1:
        raise PddlSyntaxError("unclosed '('", source=source, line=starts[-1],
                              fix="add the matching ')'")
    top = stack[0]
    if len(top) != 1 or not top[0].is_list:
        raise PddlSyntaxError("expected exactly one (define ...) form", source=source,
                              line=top[1].line if len(top) > 1 else 1,
                              fix="keep one domain or problem per file")
    return top[0]


class _Reader:
    """Reads a domain or problem tree, raising errors that name the file and line."""

    def __init__(self, source: str) -> None:
        self.source = source

    def fail(self, node: _Node, message: str, fix: str | None = None) -> PddlSyntaxError:
        return PddlSyntaxError(message, source=self.source, line=node.line, fix=fix)

    def requirements(self, node: _Node) -> None:
        """Refuse a requirement no PDDL version defines (a typo is not silently ignored)."""
        for item in node.items[1:]:
            text = "a list" if item.is_list else (item.text or "")
            if text.lower() not in _REQUIREMENTS:
                close = difflib.get_close_matches(text.lower(), sorted(_REQUIREMENTS), n=1)
                hint = f"did you mean {close[0]}? " if close else ""
                raise self.fail(item, f"unknown requirement {text}",
                                fix=f"{hint}PDDL requirements are keywords such as :strips, "
                                ":typing, :negative-preconditions, :equality, :action-costs")

    def name(self, node: _Node, what: str) -> str:
        if node.is_list or not node.text:
            raise self.fail(node, f"expected a {what} name")
        return node.text

    def typed_list(self, nodes: Sequence[_Node], what: str) -> list[tuple[str, str]]:
        """Read `a b - t c` into [(a, t), (b, t), (c, object)]."""
        out: list[tuple[str, str]] = []
        pending: list[str] = []
        i = 0
        while i < len(nodes):
            node = nodes[i]
            if node.text == "-":
                if i + 1 >= len(nodes):
                    raise self.fail(node, f"'-' without a type in a {what} list")
                type_node = nodes[i + 1]
                if type_node.is_list:
                    if type_node.head() == "either":
                        raise self.fail(type_node, "(either ...) types are not supported",
                                        fix=f"lingua-pddl reads {_SUPPORTED}")
                    raise self.fail(type_node, "expected a type name")
                out.extend((n, type_node.text or ROOT_TYPE) for n in pending)
                pending = []
                i += 2
                continue
            pending.append(self.name(node, what))
            i += 1
        out.extend((n, ROOT_TYPE) for n in pending)
        return out

    def section(self, form: _Node, key: str) -> _Node | None:
        for item in form.items[2:]:
            if item.is_list and item.head() == key:
                return item
        return None

    def literals(self, node: _Node, params: frozenset[str], where: str,
                 allow_equality: bool) -> tuple[list[Literal], list[Equality]]:
        """Read a conjunction of literals (and, with `allow_equality`, (= a b))."""
        if not node.is_list:
            raise self.fail(node, f"expected a formula in {where}")
        if node.head() == "and":
            lits: list[Literal] = []
            eqs: list[Equality] = []
            for child in node.items[1:]:
                sub_lits, sub_eqs = self.literals(child, params, where, allow_equality)
                lits += sub_lits
                eqs += sub_eqs
            return lits, eqs
        if not node.items:
            return [], []
        head = node.head()
        if head == "not":
            if len(node.items) != 2:
                raise self.fail(node, "(not ...) takes one formula")
            inner = node.items[1]
            if inner.is_list and inner.head() == "=" and allow_equality:
                left, right = self.terms(inner, params)
                return [], [Equality(left, right, equal=False)]
            lits, eqs = self.literals(inner, params, where, allow_equality)
            if len(lits) != 1 or eqs or inner.head() == "and":
                raise self.fail(node, "only (not (atom)) is supported",
                                fix=f"lingua-pddl reads {_SUPPORTED}")
            return [Literal(lits[0].atom, positive=False)], []
        if head == "=" and allow_equality:
            left, right = self.terms(node, params)
            return [], [Equality(left, right)]
        if head in ("or", "imply", "forall", "exists", "when", "=", "increase", "decrease",
                    ">", "<", ">=", "<="):
            raise self.fail(node, f"({head} ...) in {where} is not supported",
                            fix=f"lingua-pddl reads {_SUPPORTED}")
        args = []
        for arg in node.items[1:]:
            if arg.is_list:
                raise self.fail(arg, f"nested term in {where}",
                                fix="arguments are variables or object names")
            text = arg.text or ""
            args.append(text[1:] if text.startswith("?") else text)
        return [Literal(Atom(head, tuple(args)))], []

    def terms(self, node: _Node, params: frozenset[str]) -> tuple[str, str]:
        if len(node.items) != 3:
            raise self.fail(node, "(= a b) takes two terms")
        left, right = (self.name(n, "term") for n in node.items[1:])
        return left.lstrip("?"), right.lstrip("?")


def read_domain_pddl(text: str, source: str = "<domain>") -> Domain:
    """Read a PDDL domain into a Domain.

    Raises:
        PddlSyntaxError: for text outside the supported fragment or malformed PDDL.
        CapabilityError: when the domain breaks a naming or typing rule.
    """
    tree = parse_sexpr(text, source)
    r = _Reader(source)
    if tree.head() != "define" or len(tree.items) < 2 or tree.items[1].head() != "domain":
        raise r.fail(tree, "expected (define (domain NAME) ...)")
    name = r.name(tree.items[1].items[1], "domain") if len(tree.items[1].items) > 1 else ""
    types: list[dict[str, str]] = []
    constants: list[dict[str, str]] = []
    predicates: list[dict[str, Any]] = []
    capabilities: list[dict[str, object]] = []
    for part in tree.items[2:]:
        head = part.head()
        if head == ":requirements":
            r.requirements(part)
            continue
        if head == ":types":
            for tname, parent in r.typed_list(part.items[1:], "type"):
                # Our own exports declare value types (text, float) as object types.
                if tname != ROOT_TYPE and not (tname in VALUE_TYPES and parent == ROOT_TYPE):
                    types.append({"name": tname, "parent": parent})
        elif head == ":constants":
            constants += [{"name": n, "type": t}
                          for n, t in r.typed_list(part.items[1:], "constant")]
        elif head == ":predicates":
            for pred in part.items[1:]:
                if not pred.is_list or not pred.items:
                    raise r.fail(pred, "expected (predicate ?arg - type ...)")
                args = r.typed_list(pred.items[1:], "predicate argument")
                predicates.append({"name": r.name(pred.items[0], "predicate"),
                                   "args": tuple(t for _, t in args)})
        elif head == ":functions":
            names = [f.head() for f in part.items[1:] if f.is_list]
            if any(n != "total-cost" for n in names):
                raise r.fail(part, "numeric functions other than (total-cost) are not supported",
                             fix=f"lingua-pddl reads {_SUPPORTED}")
        elif head == ":action":
            capabilities.append(_read_action(r, part))
        else:
            raise r.fail(part, f"{head or 'this form'} is not supported",
                         fix=f"lingua-pddl reads {_SUPPORTED}")
    known = {t["name"] for t in types} | VALUE_TYPES
    for p in predicates:
        for t in p["args"]:
            if t != ROOT_TYPE and t not in known:
                raise CapabilityError(f"predicate {p['name']!r} uses undeclared type {t!r}",
                                      source=source, fix="declare it under :types")
    try:
        return Domain(name=name, types=tuple(types), predicates=tuple(predicates),
                      constants=tuple(constants), capabilities=tuple(capabilities),
                      from_pddl=True)
    except CapabilityError as e:
        raise e.with_source(source) from None
    except ValueError as e:  # pydantic wraps our CapabilityError
        raise CapabilityError(first_error_message(e), source=source) from None


def _read_action(r: _Reader, part: _Node) -> dict[str, object]:
    if len(part.items) < 2:
        raise r.fail(part, "(:action NAME ...) needs a name")
    name = r.name(part.items[1], "action")
    fields: dict[str, _Node] = {}
    rest = part.items[2:]
    for i in range(0, len(rest) - 1, 2):
        key = rest[i].text or ""
        if key not in (":parameters", ":precondition", ":effect"):
            raise r.fail(rest[i], f"action {name!r}: {key or 'this'} is not supported",
                         fix=f"lingua-pddl reads {_SUPPORTED}")
        fields[key] = rest[i + 1]
    params_node = fields.get(":parameters")
    params = [(p.lstrip("?"), t) for p, t in
              (r.typed_list(params_node.items, "parameter") if params_node else [])]
    pnames = frozenset(p for p, _ in params)
    pre_lits: list[Literal] = []
    eqs: list[Equality] = []
    if ":precondition" in fields:
        pre_lits, eqs = r.literals(fields[":precondition"], pnames, f"action {name!r} precondition",
                                   allow_equality=True)
    cost = 1.0
    eff_lits: list[Literal] = []
    if ":effect" in fields:
        effect = fields[":effect"]
        children = effect.items[1:] if effect.head() == "and" else (effect,)
        plain = []
        for child in children:
            if child.head() == "increase":
                cost = _read_cost(r, child, name)
            else:
                plain.append(child)
        eff_lits, _ = r.literals(_Node(effect.line, items=(_Node(effect.line, text="and"),
                                                            *plain)),
                                 pnames, f"action {name!r} effect", allow_equality=False)
    return {
        "name": name,
        "parameters": tuple({"name": p, "type": t} for p, t in params),
        "preconditions": tuple(lit.atom for lit in pre_lits if lit.positive),
        "negative_preconditions": tuple(lit.atom for lit in pre_lits if not lit.positive),
        "equalities": tuple(eqs),
        "add_effects": tuple(lit.atom for lit in eff_lits if lit.positive),
        "delete_effects": tuple(lit.atom for lit in eff_lits if not lit.positive),
        "cost": cost,
    }


def _read_cost(r: _Reader, node: _Node, action: str) -> float:
    if (len(node.items) == 3 and node.items[1].is_list and node.items[1].head() == "total-cost"
            and not node.items[2].is_list):
        try:
            return float(node.items[2].text or "")
        except ValueError:
            pass
    raise r.fail(node, f"action {action!r}: only (increase (total-cost) NUMBER) is supported",
                 fix=f"lingua-pddl reads {_SUPPORTED}")


def read_problem_pddl(text: str, domain: Domain, source: str = "<problem>") -> World:
    """Read a PDDL problem into a World whose `goals` hold the problem's goal as one stage.

    Raises:
        PddlSyntaxError: for text outside the supported fragment or malformed PDDL.
        CapabilityError: when the problem names unknown objects, types or predicates.
    """
    tree = parse_sexpr(text, source)
    r = _Reader(source)
    if tree.head() != "define" or len(tree.items) < 2 or tree.items[1].head() != "problem":
        raise r.fail(tree, "expected (define (problem NAME) ...)")
    objects: list[tuple[str, str]] = []
    facts: list[Atom] = []
    goal: list[Literal] = []
    for part in tree.items[2:]:
        head = part.head()
        if head == ":domain":
            named = r.name(part.items[1], "domain") if len(part.items) > 1 else ""
            if named != domain.name:
                raise CapabilityError(f"problem is for domain {named!r}, not {domain.name!r}",
                                      source=source, fix="pass the matching domain file")
        elif head == ":objects":
            objects += r.typed_list(part.items[1:], "object")
        elif head == ":init":
            for fact in part.items[1:]:
                if fact.head() == "=":
                    continue  # (= (total-cost) 0)
                lits, _ = r.literals(fact, frozenset(), "init", allow_equality=False)
                if len(lits) != 1 or fact.head() == "and":
                    raise r.fail(fact, "each :init entry is one fact, such as (at robot room1)")
                if not lits[0].positive:
                    continue  # closed world: negative init facts say nothing new
                facts.append(lits[0].atom)
        elif head == ":goal":
            if len(part.items) != 2:
                raise r.fail(part, "(:goal ...) takes one formula, such as (and (p a) (q b))")
            lits, _ = r.literals(part.items[1], frozenset(), "goal", allow_equality=False)
            goal += lits
        elif head in (":metric", ":requirements"):
            continue
        else:
            raise r.fail(part, f"{head or 'this form'} is not supported",
                         fix=f"lingua-pddl reads {_SUPPORTED}")
    constants = {c.name for c in domain.constants}
    try:
        # Objects of a value type are values (messages, durations), named by the facts.
        world = World(objects=tuple({"name": n, "type": t} for n, t in objects
                                    if n not in constants and t not in VALUE_TYPES),
                      facts=tuple(facts), goals=(tuple(goal),) if goal else ())
    except ValueError as e:
        raise CapabilityError(first_error_message(e), source=source) from None
    try:
        check_world(domain, world)
    except CapabilityError as e:
        raise e.with_source(source) from None
    return world


def load_pddl_domain(path: Path) -> Domain:
    """Read a PDDL domain file.

    Raises:
        CapabilityError: when the file cannot be read or is not a supported domain.
    """
    return read_domain_pddl(_read_text(path), str(path))


def load_pddl_problem(path: Path, domain: Domain) -> World:
    """Read a PDDL problem file for `domain`.

    Raises:
        CapabilityError: when the file cannot be read or does not fit the domain.
    """
    return read_problem_pddl(_read_text(path), domain, str(path))


def _read_text(path: Path) -> str:
    from lingua_pddl.files import read_text

    return read_text(path, "PDDL file")
