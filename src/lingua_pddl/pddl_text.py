# SPDX-License-Identifier: MIT
"""PDDL text: our own writer (deterministic, minimal requirements, no grounding) and reader.

The writer emits what the task declares and nothing more: every type with an explicit parent,
the exact `:requirements` the text uses, and never an enumeration of possible facts. The reader
takes STRIPS with typing, negative preconditions and equality, ADL (quantified and disjunctive
preconditions and goals, conditional and universal effects), derived predicates and action costs
given by numbers or static functions (everything the IPC classical tracks use) into our own
Domain and World, with one-line errors that name the file, the line and the construct.

Variables and objects are distinct in PDDL but not in our model, which names a variable without
its '?': a variable that shares a constant's (or, in a goal, an object's) name is renamed
(`?l1` beside the constant `l1` becomes `l1-1`). A PDDL type named like one of our value types
(`string`, `boolean`, `number`) is renamed `string-type` and so on; `(either a b)` in a
predicate declaration is read as the closest common parent type. Neither appears in plans.
"""

from __future__ import annotations

import difflib
import math
import re
from collections.abc import Callable, Iterable, Mapping, Sequence
from collections.abc import Set as AbstractSet
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from lingua_pddl.domain import (
    ROOT_TYPE,
    VALUE_TYPES,
    Capability,
    Constant,
    Domain,
    Param,
    Predicate,
    TypeDef,
    canonical_value_type,
    check_domain,
    first_error_message,
)
from lingua_pddl.errors import CapabilityError, PddlSyntaxError
from lingua_pddl.facts import Atom, Equality, Literal
from lingua_pddl.formulas import (
    And,
    Cost,
    DerivedRule,
    Effect,
    Equals,
    Exists,
    Fact,
    Forall,
    Formula,
    FunctionDef,
    Imply,
    Not,
    Or,
    TypedVariables,
    atom_text,
    conjuncts,
    cost_text,
    effect_text,
    formula_text,
    ground_atom,
    literal_parts,
    subformulas,
    substitute,
)
from lingua_pddl.names import PDDL_KEYWORDS
from lingua_pddl.task import GOAL_FACT, EncodedTask
from lingua_pddl.world import World, WorldObject, check_world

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
    if not task.domain.is_conjunctive:
        for req in _adl_requirements(task.domain):
            if req not in reqs:
                reqs.append(req)
    return reqs


def _adl_requirements(domain: Domain) -> list[str]:
    """The requirements the formulas, conditional effects and derived rules of a domain use."""
    formulas: list[Formula] = [r.body for r in domain.derived]
    for cap in domain.capabilities:
        if cap.condition is not None:
            formulas.append(cap.condition)
        formulas += [e.condition for e in cap.conditional_effects if e.condition is not None]
    kinds = {type(node) for f in formulas for node in subformulas(f)}
    reqs = []
    if Not in kinds:
        reqs.append(":negative-preconditions")
    if kinds & {Or, Imply}:
        reqs.append(":disjunctive-preconditions")
    if Equals in kinds:
        reqs.append(":equality")
    if Exists in kinds:
        reqs.append(":existential-preconditions")
    if Forall in kinds:
        reqs.append(":universal-preconditions")
    if any(c.conditional_effects for c in domain.capabilities):
        reqs.append(":conditional-effects")
    if any(r.head.predicate != GOAL_FACT for r in domain.derived):
        reqs.append(":derived-predicates")
    return reqs


def _goal_rule(domain: Domain) -> DerivedRule | None:
    """The rule `bind_problem` made of a problem's goal formula, if any."""
    return next((r for r in domain.derived if r.head.predicate == GOAL_FACT), None)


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
    goal_rule = _goal_rule(domain)
    for pred in domain.predicates:
        if goal_rule is not None and pred.name == GOAL_FACT:
            continue  # the problem's goal formula, written back in the problem
        args = [(f"a{i}", t) for i, t in enumerate(pred.args)]
        text = _typed_list(args, "?") if typed else " ".join(f"?{n}" for n, _ in args)
        lines.append(f"    ({pred.name}{' ' + text if text else ''})")
    lines.append("  )")
    if not task.unit_cost or domain.functions:
        functions = [] if task.unit_cost else ["(total-cost) - number"]
        for f in domain.functions:
            args = [(f"a{i}", t) for i, t in enumerate(f.args)]
            text = _typed_list(args, "?") if typed else " ".join(f"?{n}" for n, _ in args)
            functions.append(f"({f.name}{' ' + text if text else ''}) - number")
        lines.append(f"  (:functions {' '.join(functions)})")
    for rule in domain.derived:
        if rule is not goal_rule:
            head = atom_text(rule.head, {v for v, _ in rule.variables})
            if rule.variables:
                head = f"({rule.head.predicate} {_typed_list(rule.variables, '?')})"
            lines.append(f"  (:derived {head}")
            lines.append(f"    {formula_text(rule.body, {v for v, _ in rule.variables})})")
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
    # Formulas name parameters without '?': rename them as above, then mark them.
    renamed = {p: v[1:] for p, v in variables.items()}
    marked = frozenset(renamed.values())
    if cap.condition is not None:
        pre += [formula_text(substitute(part, renamed), marked)
                for part in conjuncts(cap.condition)]
    eff = [_atom_text(a, variables) for a in cap.add_effects]
    eff += [f"(not {_atom_text(a, variables)})" for a in cap.delete_effects]
    for effect in cap.conditional_effects:
        effect = Effect(effect.variables,
                        None if effect.condition is None else substitute(effect.condition,
                                                                         renamed),
                        tuple(ground_atom(a, renamed) for a in effect.add),
                        tuple(ground_atom(a, renamed) for a in effect.delete))
        eff.append(effect_text(effect, marked))
    if cap.cost_expr is not None:
        eff.append(cost_text(Cost(cap.cost_expr.constant, tuple(
            ground_atom(t, renamed) for t in cap.cost_expr.terms)), marked))
    elif not unit_cost:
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
    init += [f"(= {atom_text(term)} {_number(value)})" for term, value in task.task.world.values]
    lines.append("  (:init")
    lines.extend(f"    {fact}" for fact in init)
    lines.append("  )")
    goal_rule = _goal_rule(task.domain)
    goal: list[str] = []
    for g in task.goal:
        if goal_rule is not None and g.atom == goal_rule.head:
            goal.extend(formula_text(part) for part in conjuncts(goal_rule.body))
        else:
            goal.append(_atom_text(g.atom, {}) if g.positive
                        else f"(not {_atom_text(g.atom, {})})")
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

_SUPPORTED = ("STRIPS and ADL (:typing, :negative-preconditions, :equality, quantified and "
              "disjunctive preconditions and goals, :conditional-effects, "
              ":derived-predicates) with action costs given by numbers or static functions")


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


# A '?' always starts a variable and ';' a comment, as in Fast Downward's reader: IPC files
# write `(aircraft?a)`.
_TOKEN = re.compile(r";[^\n]*|\(|\)|\??[^\s();?]+|\?|\n")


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

    def __init__(self, source: str, type_names: Mapping[str, str] | None = None) -> None:
        self.source = source
        # Declared type -> its name in the model (see `_type_renames`).
        self.type_names: Mapping[str, str] = type_names or {}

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

    def typed_list(self, nodes: Sequence[_Node], what: str,
                   either: Callable[[list[str]], str] | None = None) -> list[tuple[str, str]]:
        """Read `a b - t c` into [(a, t), (b, t), (c, object)].

        `either` turns the types of `(either t u)` into one type; without it such a type is
        refused.
        """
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
                    if type_node.head() != "either":
                        raise self.fail(type_node, "expected a type name")
                    if either is None:
                        raise self.fail(type_node, f"(either ...) types of a {what} are not "
                                        "supported", fix="declare a common parent type and use "
                                        "it (either is read in predicate declarations only)")
                    options = [self.type_names.get(t, t) for t in
                               (self.name(n, "type") for n in type_node.items[1:])]
                    type_name = either(options)
                else:
                    type_name = type_node.text or ROOT_TYPE
                    type_name = self.type_names.get(type_name, type_name)
                out.extend((n, type_name) for n in pending)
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

    # -- formulas ----------------------------------------------------------------------------

    def term(self, node: _Node, scope: Mapping[str, str], where: str) -> str:
        """A variable (renamed by `scope`) or an object name."""
        if node.is_list:
            raise self.fail(node, f"nested term in {where}",
                            fix="arguments are variables or object names")
        text = node.text or ""
        if text.startswith("?"):
            name = scope.get(text[1:])
            if name is None:
                raise self.fail(node, f"{where}: variable {text} is not declared",
                                fix="declare it as a parameter or in forall/exists")
            return name
        return text

    def atom(self, node: _Node, scope: Mapping[str, str], where: str) -> Atom:
        head = node.head()
        if not node.items or node.items[0].is_list or not head:
            raise self.fail(node, f"expected an atom (predicate args...) in {where}")
        return Atom(head, tuple(self.term(a, scope, where) for a in node.items[1:]))

    def variables(self, node: _Node, scope: dict[str, str], taken: set[str],
                  what: str) -> TypedVariables:
        """Read `(?x ?y - t)`, adding each to `scope` under a name not in `taken`."""
        if not node.is_list:
            raise self.fail(node, f"expected a ({what} ?x - type) list")
        out = []
        for var, type_name in self.typed_list(node.items, what):
            if not var.startswith("?") or len(var) < 2:
                raise self.fail(node, f"{what} {var!r} is not a variable",
                                fix="variables start with '?'")
            name = fresh_name(var[1:], taken)
            taken.add(name)
            scope[var[1:]] = name
            out.append((name, type_name))
        return tuple(out)

    def formula(self, node: _Node, scope: Mapping[str, str], taken: set[str],
                where: str) -> Formula:
        """Read a goal description (precondition, goal, when-condition, rule body)."""
        if not node.is_list:
            raise self.fail(node, f"expected a formula in {where}")
        if not node.items:
            return And(())
        head = node.head()
        args = node.items[1:]
        if head == "and":
            return And(tuple(self.formula(a, scope, taken, where) for a in args))
        if head == "or":
            return Or(tuple(self.formula(a, scope, taken, where) for a in args))
        if head == "not":
            if len(args) != 1:
                raise self.fail(node, "(not ...) takes one formula")
            return Not(self.formula(args[0], scope, taken, where))
        if head == "imply":
            if len(args) != 2:
                raise self.fail(node, "(imply A B) takes two formulas")
            return Imply(self.formula(args[0], scope, taken, where),
                         self.formula(args[1], scope, taken, where))
        if head in ("exists", "forall"):
            if len(args) != 2:
                raise self.fail(node, f"({head} (?x - type) FORMULA) takes variables and a "
                                "formula")
            inner = dict(scope)
            variables = self.variables(args[0], inner, taken, f"{head} variable")
            body = self.formula(args[1], inner, taken, where)
            return (Exists if head == "exists" else Forall)(variables, body)
        if head == "=":
            if len(args) != 2:
                raise self.fail(node, "(= a b) takes two terms")
            if any(a.is_list for a in args):
                raise self.fail(node, f"numeric comparison in {where} is not supported",
                                fix="only static numeric functions in action costs are read")
            return Equals(self.term(args[0], scope, where), self.term(args[1], scope, where))
        if head in (">", "<", ">=", "<="):
            raise self.fail(node, f"numeric comparison ({head} ...) in {where} is not "
                            "supported", fix="only static numeric functions in action costs "
                            "are read")
        if head in ("when", "increase", "decrease", "assign", "scale-up", "scale-down"):
            raise self.fail(node, f"({head} ...) is an effect, not a condition ({where})")
        return Fact(self.atom(node, scope, where))


def fresh_name(name: str, taken: AbstractSet[str]) -> str:
    """`name`, or `name-1`, `name-2`... when it is taken (a variable that equals a constant)."""
    if name not in taken:
        return name
    n = 1
    while f"{name}-{n}" in taken:
        n += 1
    return f"{name}-{n}"


def _type_renames(tree: _Node, source: str) -> dict[str, str]:
    """PDDL types whose names our model reads as values get a name of their own.

    `string`, `boolean` or `number` are plain object types in PDDL, but aliases of our value
    types; `text` or `bool` are ours only as our exports write them (directly under object,
    without subtypes). Types never occur in plans, so the new name changes nothing there.
    """
    declared: dict[str, list[str]] = {}
    for part in tree.items[2:]:
        if part.head() == ":types":
            for name, parent in _Reader(source).typed_list(part.items[1:], "type"):
                declared.setdefault(name, []).append(parent)
                declared.setdefault(parent, [])
    children = {p for ps in declared.values() for p in ps}
    out: dict[str, str] = {}
    for name, parents in declared.items():
        ours = name in VALUE_TYPES and all(p == ROOT_TYPE for p in parents) \
            and name not in children
        if name != ROOT_TYPE and (canonical_value_type(name) != name or (
                name in VALUE_TYPES and not ours)):
            out[name] = fresh_name(f"{name}-type", set(declared))
    return out


def problem_type(name: str, domain: Domain) -> str:
    """The model's name of a type a problem names (see `_type_renames`)."""
    if domain.from_pddl and (canonical_value_type(name) != name or name in VALUE_TYPES):
        renamed = f"{name}-type"
        if any(t.name == renamed for t in domain.types):
            return renamed
    return name


def _common_type(parents: Mapping[str, str]) -> Callable[[list[str]], str]:
    """`(either t u)` in a predicate declaration: the closest type above all of them."""
    def chain(t: str) -> list[str]:
        out = [t]
        while out[-1] in parents and parents[out[-1]] not in out:
            out.append(parents[out[-1]])
        return [*out, ROOT_TYPE] if out[-1] != ROOT_TYPE else out

    def common(options: list[str]) -> str:
        chains = [chain(t) for t in options]
        return next((t for t in chains[0] if all(t in c for c in chains[1:])), ROOT_TYPE)

    return common


def read_domain_pddl(text: str, source: str = "<domain>") -> Domain:
    """Read a PDDL domain into a Domain.

    Raises:
        PddlSyntaxError: for text outside the supported fragment or malformed PDDL.
        CapabilityError: when the domain breaks a naming or typing rule.
    """
    tree = parse_sexpr(text, source)
    r = _Reader(source, _type_renames(tree, source))
    if tree.head() != "define" or len(tree.items) < 2 or tree.items[1].head() != "domain":
        raise r.fail(tree, "expected (define (domain NAME) ...)")
    name = r.name(tree.items[1].items[1], "domain") if len(tree.items[1].items) > 1 else ""
    types: list[dict[str, str]] = []
    constants: list[dict[str, str]] = []
    predicates: list[dict[str, Any]] = []
    capabilities: list[dict[str, object]] = []
    functions: list[FunctionDef] = []
    derived: list[DerivedRule] = []
    # Constants first: a variable that shares a constant's name is renamed.
    for part in tree.items[2:]:
        if part.head() == ":constants":
            constants += [{"name": n, "type": t}
                          for n, t in r.typed_list(part.items[1:], "constant")]
    constant_names = frozenset(c["name"] for c in constants)
    costed = any(part.head() == ":functions" and any(
        f.head() == "total-cost" for f in part.items[1:]) for part in tree.items[2:])
    parents: dict[str, str] = {}
    for part in tree.items[2:]:
        head = part.head()
        if head == ":requirements":
            r.requirements(part)
            continue
        if head == ":types":
            for tname, parent in r.typed_list(part.items[1:], "type"):
                tname = r.type_names.get(tname, tname)
                # Our own exports declare value types (text, float) as object types.
                if tname == ROOT_TYPE or (tname in VALUE_TYPES and parent == ROOT_TYPE):
                    continue
                if tname in parents:  # `a - object` and later `a - b`: the specific one counts
                    if parent == ROOT_TYPE or parents[tname] == parent:
                        continue
                    if parents[tname] != ROOT_TYPE:
                        raise r.fail(part, f"type {tname!r} has two parents, "
                                     f"{parents[tname]!r} and {parent!r}",
                                     fix="give each type one parent")
                    types = [t for t in types if t["name"] != tname]
                types.append({"name": tname, "parent": parent})
                parents[tname] = parent
        elif head == ":constants":
            continue
        elif head == ":predicates":
            for pred in part.items[1:]:
                if not pred.is_list or not pred.items:
                    raise r.fail(pred, "expected (predicate ?arg - type ...)")
                args = r.typed_list(pred.items[1:], "predicate argument",
                                    either=_common_type(parents))
                predicates.append({"name": r.name(pred.items[0], "predicate"),
                                   "args": tuple(t for _, t in args)})
        elif head == ":functions":
            functions += _read_functions(r, part)
        elif head == ":derived":
            derived.append(_read_derived(r, part, constant_names, predicates))
        elif head == ":action":
            capabilities.append(_read_action(r, part, constant_names,
                                             {f.name for f in functions}, costed))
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
        return _constructed_domain(name=name, types=types, predicates=predicates,
                                   constants=constants, capabilities=capabilities,
                                   functions=tuple(functions), derived=tuple(derived))
    except CapabilityError as e:
        raise e.with_source(source) from None
    except ValueError as e:  # pydantic wraps our CapabilityError
        raise CapabilityError(first_error_message(e), source=source) from None


def _constructed_domain(*, name: str, types: list[dict[str, str]],
                        predicates: list[dict[str, Any]], constants: list[dict[str, str]],
                        capabilities: list[dict[str, object]], functions: tuple[FunctionDef, ...],
                        derived: tuple[DerivedRule, ...]) -> Domain:
    """The Domain of what the reader read, checked by `check_domain` without pydantic.

    The reader gives every field in the model's own form (atoms, literals, tuples, canonical
    type names), so pydantic's validation would only convert what is converted already; building
    its validators is a quarter of a cold `solve`'s reading.

    Raises:
        CapabilityError: for the first rule the domain breaks.
    """
    caps = []
    for data in capabilities:
        fields: dict[str, Any] = dict(data)
        fields["parameters"] = tuple(Param.model_construct(name=p["name"], type=p["type"])
                                     for p in fields.get("parameters", ()))
        caps.append(Capability.model_construct(**fields))
    domain = Domain.model_construct(
        name=name,
        types=tuple(TypeDef.model_construct(name=t["name"], parent=t["parent"]) for t in types),
        predicates=tuple(Predicate.model_construct(name=p["name"], args=tuple(p["args"]))
                         for p in predicates),
        constants=tuple(Constant.model_construct(name=c["name"], type=c["type"])
                        for c in constants),
        capabilities=tuple(caps), from_pddl=True, functions=functions, derived=derived)
    check_domain(domain)
    return domain


def _read_functions(r: _Reader, part: _Node) -> list[FunctionDef]:
    """`(:functions (f ?a - t) - number ...)`; `(total-cost)` is implied by action costs."""
    out = []
    items = part.items[1:]
    i = 0
    while i < len(items):
        item = items[i]
        if item.text == "-":
            if i + 1 >= len(items) or items[i + 1].text != "number":
                raise r.fail(item, "only numeric functions (- number) are supported",
                             fix="object fluents are not read")
            i += 2
            continue
        if not item.is_list or not item.items:
            raise r.fail(item, "expected (function ?arg - type ...)")
        fname = r.name(item.items[0], "function")
        if fname != "total-cost":
            args = r.typed_list(item.items[1:], "function argument")
            out.append(FunctionDef(fname, tuple(t for _, t in args)))
        i += 1
    return out


def _read_derived(r: _Reader, part: _Node, constants: frozenset[str],
                  predicates: list[dict[str, Any]]) -> DerivedRule:
    if len(part.items) != 3 or not part.items[1].is_list or not part.items[1].items:
        raise r.fail(part, "expected (:derived (predicate ?x - type ...) FORMULA)")
    head_node = part.items[1]
    pred = r.name(head_node.items[0], "derived predicate")
    declared = next((p["args"] for p in predicates if p["name"] == pred), None)
    scope: dict[str, str] = {}
    taken = set(constants)
    variables = list(r.variables(_Node(head_node.line, items=head_node.items[1:]), scope, taken,
                                 f"derived predicate {pred!r} argument"))
    if declared is not None and len(declared) == len(variables):
        # An untyped head takes the predicate's declared types.
        variables = [(v, t if t != ROOT_TYPE else declared[i])
                     for i, (v, t) in enumerate(variables)]
    body = r.formula(part.items[2], scope, taken, f"derived predicate {pred!r}")
    return DerivedRule(Atom(pred, tuple(v for v, _ in variables)), tuple(variables), body)


def _read_action(r: _Reader, part: _Node, constants: frozenset[str], functions: set[str],
                 costed: bool) -> dict[str, object]:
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
    scope: dict[str, str] = {}
    taken = set(constants)
    params = r.variables(params_node, scope, taken, "parameter") if params_node else ()
    data: dict[str, object] = {
        "name": name, "parameters": tuple({"name": p, "type": t} for p, t in params)}
    if ":precondition" in fields:
        where = f"action {name!r} precondition"
        pos, neg, eqs, more = literal_parts(r.formula(fields[":precondition"], scope, taken,
                                                      where))
        data["preconditions"] = tuple(pos)
        data["negative_preconditions"] = tuple(neg)
        data["equalities"] = tuple(Equality(a, b, equal=e) for a, b, e in eqs)
        if more:
            data["condition"] = more[0] if len(more) == 1 else And(tuple(more))
    if ":effect" in fields:
        effects = _EffectReader(r, f"action {name!r} effect", functions, taken)
        effects.walk(fields[":effect"], (), (), scope)
        plain = effects.groups.pop(((), ()), ([], []))
        data["add_effects"] = tuple(plain[0])
        data["delete_effects"] = tuple(plain[1])
        data["conditional_effects"] = tuple(
            Effect(variables, None if not cond else cond[0] if len(cond) == 1 else And(cond),
                   tuple(adds), tuple(dels))
            for (variables, cond), (adds, dels) in effects.groups.items())
        if effects.terms:
            data["cost_expr"] = Cost(effects.constant, tuple(effects.terms))
        elif effects.costed:
            data["cost"] = effects.constant
        elif costed:
            data["cost"] = 0.0  # with action costs, an action that increases nothing is free
    elif costed:
        data["cost"] = 0.0
    return data


class _EffectReader:
    """Flattens an effect: plain atoms, and (forall variables, when conditions) groups."""

    def __init__(self, r: _Reader, where: str, functions: set[str], taken: set[str]) -> None:
        self.r = r
        self.where = where
        self.functions = functions
        self.taken = taken
        # (variables, conditions) -> (added atoms, deleted atoms), in the order read.
        self.groups: dict[tuple[TypedVariables, tuple[Formula, ...]],
                          tuple[list[Atom], list[Atom]]] = {}
        self.constant = 0.0
        self.terms: list[Atom] = []
        self.costed = False

    def walk(self, node: _Node, variables: TypedVariables, conditions: tuple[Formula, ...],
             scope: Mapping[str, str]) -> None:
        r = self.r
        if not node.is_list:
            raise r.fail(node, f"expected an effect in {self.where}")
        if not node.items:
            return
        head = node.head()
        args = node.items[1:]
        if head == "and":
            for child in args:
                self.walk(child, variables, conditions, scope)
            return
        if head == "forall":
            if len(args) != 2:
                raise r.fail(node, "(forall (?x - type) EFFECT) takes variables and an effect")
            inner = dict(scope)
            more = r.variables(args[0], inner, self.taken, "forall variable")
            self.walk(args[1], (*variables, *more), conditions, inner)
            return
        if head == "when":
            if len(args) != 2:
                raise r.fail(node, "(when CONDITION EFFECT) takes a condition and an effect")
            cond = r.formula(args[0], scope, self.taken, f"{self.where} (when condition)")
            self.walk(args[1], variables, (*conditions, cond), scope)
            return
        if head == "increase":
            self.cost(node, variables, conditions, scope)
            return
        if head in ("decrease", "assign", "scale-up", "scale-down"):
            raise r.fail(node, f"({head} ...) in {self.where} is not supported",
                         fix="numeric functions are read only as static action costs")
        group = self.groups.setdefault((variables, conditions), ([], []))
        if head == "not":
            if len(args) != 1 or not args[0].is_list:
                raise r.fail(node, "(not ...) in an effect takes one atom")
            group[1].append(r.atom(args[0], scope, self.where))
            return
        if head in ("or", "imply", "exists", "="):
            raise r.fail(node, f"({head} ...) is a condition, not an effect ({self.where})")
        group[0].append(r.atom(node, scope, self.where))

    def cost(self, node: _Node, variables: TypedVariables, conditions: tuple[Formula, ...],
             scope: Mapping[str, str]) -> None:
        r = self.r
        if len(node.items) != 3 or node.items[1].head() != "total-cost":
            raise r.fail(node, f"{self.where}: only (increase (total-cost) ...) is supported",
                         fix="numeric functions are read only as static action costs")
        if variables or conditions:
            raise r.fail(node, f"{self.where}: a cost inside forall or when is not supported",
                         fix="give the cost at the top of the effect")
        self.costed = True
        self.expression(node.items[2], scope)

    def expression(self, node: _Node, scope: Mapping[str, str]) -> None:
        r = self.r
        if not node.is_list:
            try:
                self.constant += float(node.text or "")
            except ValueError:
                raise r.fail(node, f"{self.where}: {node.text!r} is not a number") from None
            return
        head = node.head()
        if head == "+":
            for part in node.items[1:]:
                self.expression(part, scope)
            return
        if head in self.functions:
            self.terms.append(r.atom(node, scope, self.where))
            return
        raise r.fail(node, f"{self.where}: the cost ({head} ...) is not supported",
                     fix="a cost is a number, a declared static function, or their sum (+)")


def read_problem_pddl(text: str, domain: Domain, source: str = "<problem>") -> World:
    """Read a PDDL problem into a World whose `goals` hold the problem's goal as one stage.

    A goal that is not a conjunction of literals is kept whole in `goal_formula` instead.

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
    values: list[tuple[Atom, float]] = []
    goal: list[Literal] = []
    goal_formula: Formula | None = None
    for part in tree.items[2:]:
        if part.head() == ":objects":
            objects += [(n, problem_type(t, domain))
                        for n, t in r.typed_list(part.items[1:], "object")]
    functions = {f.name for f in domain.functions}
    for part in tree.items[2:]:
        head = part.head()
        if head == ":domain":
            named = r.name(part.items[1], "domain") if len(part.items) > 1 else ""
            if named != domain.name:
                raise CapabilityError(f"problem is for domain {named!r}, not {domain.name!r}",
                                      source=source, fix="pass the matching domain file")
        elif head == ":objects":
            continue
        elif head == ":init":
            for fact in part.items[1:]:
                if fact.head() == "=":
                    value = _read_value(r, fact, functions)
                    if value is not None:
                        values.append(value)
                    continue
                lits, _ = r.literals(fact, frozenset(), "init", allow_equality=False)
                if len(lits) != 1 or fact.head() == "and":
                    raise r.fail(fact, "each :init entry is one fact, such as (at robot room1)")
                if not lits[0].positive:
                    continue  # closed world: negative init facts say nothing new
                facts.append(lits[0].atom)
        elif head == ":goal":
            if len(part.items) != 2:
                raise r.fail(part, "(:goal ...) takes one formula, such as (and (p a) (q b))")
            taken = {n for n, _ in objects} | {c.name for c in domain.constants}
            formula = r.formula(part.items[1], {}, taken, "goal")
            while isinstance(formula, And) and len(formula.parts) == 1:
                formula = formula.parts[0]  # `(and X)` is X: written goals keep their `and`
            pos, neg, eqs, more = literal_parts(formula)
            if more or eqs:
                goal_formula = formula
            else:
                goal += [Literal(a) for a in pos] + [Literal(a, positive=False) for a in neg]
        elif head in (":metric", ":requirements"):
            continue
        else:
            raise r.fail(part, f"{head or 'this form'} is not supported",
                         fix=f"lingua-pddl reads {_SUPPORTED}")
    constants = {c.name for c in domain.constants}
    try:
        # Objects of a value type are values (messages, durations), named by the facts.
        # Every field is in the model's own form already: constructed, then checked below.
        world = World.model_construct(
            objects=tuple(WorldObject.model_construct(name=n, type=t) for n, t in objects
                          if n not in constants and t not in VALUE_TYPES),
            facts=tuple(facts), goals=(tuple(goal),) if goal else (), values=tuple(values),
            goal_formula=goal_formula)
    except ValueError as e:
        raise CapabilityError(first_error_message(e), source=source) from None
    try:
        check_world(domain, world)
    except CapabilityError as e:
        raise e.with_source(source) from None
    return world


def _read_value(r: _Reader, node: _Node, functions: set[str]) -> tuple[Atom, float] | None:
    """`(= (f a b) 5)` in :init; None for `(= (total-cost) 0)`."""
    if len(node.items) != 3 or not node.items[1].is_list or node.items[2].is_list:
        raise r.fail(node, "expected (= (function args...) NUMBER) in :init")
    term = r.atom(node.items[1], {}, "init")
    try:
        number = float(node.items[2].text or "")
    except ValueError:
        raise r.fail(node, f"{node.items[2].text!r} is not a number",
                     fix="give numeric functions numbers") from None
    if term.predicate == "total-cost":
        return None
    if not math.isfinite(number) or number < 0:  # the values are action costs
        raise r.fail(node, f"{term} = {node.items[2].text}: action costs must be finite and "
                     "not negative", fix="give the function a value of 0 or more")
    if term.predicate not in functions:
        raise r.fail(node, f"{term.predicate!r} is not a function the domain declares",
                     fix="declare it under :functions")
    return term, number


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
