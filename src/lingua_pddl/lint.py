# SPDX-License-Identifier: MIT
"""Domain lint for `lingua-plan check`.

It finds predicates nothing produces, capabilities that can never apply in the world, and
unused types (errors); and vocabulary problems the rules interpreter would meet (warnings): a
capability no phrase, name or lexicon verb can reach, a phrase another capability's reading
shadows, two capabilities with the same trigger, objects that share an alias and nothing else.
"""

from __future__ import annotations

import dataclasses
import logging
import time
from collections import defaultdict
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass

from lingua_pddl.domain import VALUE_TYPES, Capability, Domain
from lingua_pddl.facts import Atom
from lingua_pddl.grounding import FactIndex, all_objects, objects_by_type
from lingua_pddl.task import EncodedTask, encode_task, make_task
from lingua_pddl.world import World

logger = logging.getLogger(__name__)

# Stands for "some value" of each value type, so that capabilities taking a message or a
# duration are judged on their other preconditions.
_ANY_VALUE = "lint-any-value"


@dataclass(frozen=True, slots=True)
class Finding:
    """One lint finding: its kind, the item it is about, and what to do.

    Errors ("no-capabilities", "unproduced-predicate", "never-applies", "unused-type") make
    `check` exit 10;
    warnings about the vocabulary ("unreachable-capability", "shadowed-phrase",
    "same-trigger", "indistinct-objects", and "incomplete" when a time limit stopped the
    reading of phrases) do not.
    """

    kind: str
    item: str
    message: str
    severity: str = "error"  # error | warning

    def to_json(self) -> dict[str, str]:
        """The finding as a JSON object."""
        return {"kind": self.kind, "item": self.item, "message": self.message,
                "severity": self.severity}


def lint_domain(domain: Domain, world: World | None = None, *,
                deadline: float | None = None) -> list[Finding]:
    """Return the lint findings for a domain (and its world, when given).

    Args:
        domain: the domain.
        world: its world; without one, nothing is said about what applies or is read.
        deadline: a `time.monotonic()` value after which the phrases are no longer read back;
            an "incomplete" warning then says how many were. The errors are always complete.

    Raises:
        CapabilityError: when the world does not fit the domain.
    """
    findings: list[Finding] = []
    if not domain.capabilities:
        findings.append(Finding("no-capabilities", domain.name,
                                "the domain declares no capabilities, so nothing can be "
                                "planned (add capabilities: with parameters, preconditions and "
                                "effects, as the README's 'Writing a domain' shows)"))
    produced = {a.predicate for c in domain.capabilities for a in c.add_effects}
    # PDDL's conditional effects and derived predicates make facts true too.
    produced |= {a.predicate for c in domain.capabilities for e in c.conditional_effects
                 for a in e.add}
    produced |= {r.head.predicate for r in domain.derived}
    in_world = {a.predicate for a in world.facts} if world else set()
    for cap in domain.capabilities:
        for atom in cap.preconditions:
            if atom.predicate not in produced and atom.predicate not in in_world:
                where = "the world never has it" if world else "no world is given"
                findings.append(Finding(
                    "unproduced-predicate", atom.predicate,
                    f"{cap.name} needs {atom}, but no capability makes {atom.predicate} true "
                    f"and {where}"))
    used: set[str] = set()
    for p in domain.predicates:
        used.update(p.args)
    for cap in domain.capabilities:
        used.update(p.type for p in cap.parameters)
    used.update(c.type for c in domain.constants)
    if world:
        used.update(o.type for o in world.objects)
    used_with_ancestors = {a for t in used for a in domain.ancestors(t)}
    for t in domain.types:
        if t.name not in used_with_ancestors:
            findings.append(Finding("unused-type", t.name,
                                    f"type {t.name} is declared but nothing uses it"))
    if world is not None and not domain.is_conjunctive:
        # Reachability by grounding ignores conditional effects and derived predicates: it
        # would call capabilities "never applying" that do apply.
        findings.append(Finding("incomplete", domain.name, "the domain uses ADL (formulas, "
                                "conditional effects, cost functions or derived predicates): "
                                "which capabilities never apply is not checked",
                                severity="warning"))
    elif world is not None:
        start = time.perf_counter()
        never = _never_applies(domain, world)
        logger.info("%d of %d capabilities never apply (%.2f s)", len(never),
                    len(domain.capabilities), time.perf_counter() - start)
        findings += never
        if not domain.from_pddl:
            findings += vocabulary_findings(domain, world, deadline=deadline)
    return list(dict.fromkeys(findings))


def vocabulary_findings(domain: Domain, world: World, *,
                        deadline: float | None = None) -> list[Finding]:
    """Warnings about the words of a domain, found by reading its own phrases back.

    Past `deadline` (a `time.monotonic()` value) no more phrases are read: the shadowed-phrase
    warnings so far come with an "incomplete" warning.
    """
    from lingua_pddl.goals.context import DialogueContext
    from lingua_pddl.goals.lexicon import SYNSETS
    from lingua_pddl.goals.rules import RulesReader
    from lingua_pddl.goals.samples import phrase_samples
    from lingua_pddl.goals.words import base_forms

    out: list[Finding] = []
    start = time.perf_counter()
    reader = RulesReader(domain, world)
    samples = phrase_samples(domain, world)
    logger.info("vocabulary and %d phrase samples (%.2f s)", len(samples),
                time.perf_counter() - start)
    start = time.perf_counter()
    reached: set[str] = set()
    for read_count, sample in enumerate(samples):
        if deadline is not None and time.monotonic() > deadline:
            out.append(Finding(
                "incomplete", "shadowed-phrase",
                f"the time limit stopped reading the phrases back after {read_count} of "
                f"{len(samples)}: shadowed-phrase warnings may be missing (check again with "
                "more time)", "warning"))
            break
        context = DialogueContext(world=world)
        if sample.referent:
            context.mention(sample.referent)
        read = reader.capabilities_for(sample.text, context)
        if read == (sample.capability,):
            reached.add(sample.capability)
        elif len(read) == 1:
            out.append(Finding(
                "shadowed-phrase", sample.capability,
                f"{sample.capability}'s phrase {sample.phrase!r} ({sample.text!r}) reads as "
                f"{read[0]}: reword it, or make {read[0]}'s phrases more specific", "warning"))
        elif sample.capability in read:
            other = next(c for c in read if c != sample.capability)
            out.append(Finding(
                "shadowed-phrase", sample.capability,
                f"{sample.capability}'s phrase {sample.phrase!r} ({sample.text!r}) reads as "
                f"{other} equally well, so the robot asks which: reword one of them",
                "warning"))
    logger.info("read phrase samples back (%.2f s)", time.perf_counter() - start)
    verbs = {m.split()[0] for members in SYNSETS.values() for m in members}
    # capability -> the first verb words of its name and description templates, in order
    spoken: dict[str, list[str]] = {}
    for t in reader.scene.vocab.templates:
        if t.source in ("name", "description"):
            spoken.setdefault(t.capability, []).append(t.verb[0])
    for cap in domain.capabilities:
        if cap.name in reached or cap.phrases:
            continue
        said = spoken.get(cap.name, [])
        roles = reader.scene.vocab.roles.get(cap.name)
        known = any(base_forms(w) & verbs for w in said) or (
            roles is not None and bool(roles.move or roles.take or roles.put))
        if not known:
            out.append(Finding(
                "unreachable-capability", cap.name,
                f"nothing in {cap.name}'s name or description is a verb users say, and it "
                "has no phrases: add phrases such as \"verb the {param}\"", "warning"))
    out += _same_triggers(domain, reader)
    out += _indistinct_objects(world)
    return out


def _same_triggers(domain: Domain, reader: object) -> list[Finding]:
    from lingua_pddl.goals.rules import RulesReader

    assert isinstance(reader, RulesReader)
    seen: dict[tuple[tuple[str, ...], tuple[str, ...]], list[tuple[str, tuple[str, ...]]]] = {}
    for template in reader.scene.vocab.templates:
        if template.source != "phrase":
            continue
        cap = domain.capability(template.capability)
        assert cap is not None
        types = tuple(p.type for name, _ in template.slots for p in cap.parameters
                      if p.name == name and not p.is_value)
        seen.setdefault((template.verb, template.literals), []).append((cap.name, types))
    out = []
    for (verb, literals), users in seen.items():
        names = sorted({name for name, _ in users})
        if len(names) < 2:
            continue
        first, second = (next(t for n, t in users if n == name) for name in names[:2])
        overlap = len(first) == len(second) and all(
            domain.is_subtype(a, b) or domain.is_subtype(b, a) for a, b in zip(first, second))
        if overlap:
            words = " ".join((*verb, *literals))
            out.append(Finding(
                "same-trigger", names[0],
                f"{' and '.join(names)} have the same phrase words ({words!r}) for objects of "
                "the same types: only the words around them can tell them apart", "warning"))
    return out


def _indistinct_objects(world: World) -> list[Finding]:
    by_alias: dict[str, list[str]] = {}
    objects = {o.name: o for o in world.objects}
    # What the facts say about each object, with the object itself left out: "the door of
    # room 12" tells door_12 from door_14.
    said: dict[str, set[tuple[str, tuple[str, ...]]]] = {}
    for fact in world.facts:
        for arg in fact.args:
            if arg in objects:
                said.setdefault(arg, set()).add(
                    (fact.predicate, tuple("_" if a == arg else a for a in fact.args)))
    for obj in world.objects:
        for alias in obj.aliases:
            by_alias.setdefault(alias.lower(), []).append(obj.name)
    out = []
    for alias, names in sorted(by_alias.items()):
        if len(names) < 2:
            continue
        groups: dict[tuple[object, ...], list[str]] = {}
        for name in names:
            obj = objects[name]
            groups.setdefault((obj.type, tuple(sorted(obj.attributes.items())),
                               tuple(sorted(said.get(name, set())))), []).append(name)
        for same in groups.values():
            if len(same) > 1:
                out.append(Finding(
                    "indistinct-objects", same[0],
                    f"{', '.join(same)} share the alias {alias!r} and no attribute or fact "
                    "tells them apart: users can only name them by name (add attributes such "
                    "as colour or position)", "warning"))
    return out


def _never_applies(domain: Domain, world: World) -> list[Finding]:
    encoded = encode_task(make_task(domain, world, ()))
    value_types = sorted({p.type for c in domain.capabilities for p in c.pddl_parameters()
                          if p.type in VALUE_TYPES})
    encoded = dataclasses.replace(encoded, objects=(
        *encoded.objects, *((f"{_ANY_VALUE}-{t}", t) for t in value_types)))
    applies = applying_capabilities(encoded)
    out = []
    for cap in domain.capabilities:
        if cap.name not in applies:
            out.append(Finding("never-applies", cap.name,
                               f"{cap.name} can never apply in this world, even ignoring what "
                               "steps undo: check its preconditions and parameter types"))
    return out


def applying_capabilities(task: EncodedTask) -> set[str]:
    """Names of the capabilities that have a ground action in the relaxed reachable state.

    The capabilities of `ground_task(task, prune=False).actions`: starting from the initial
    facts, a capability applies when its positive preconditions hold in what is reachable (delete
    effects ignored), its parameters have their types, its inequalities hold and no static fact
    it negates is true; what it adds becomes reachable. The ground actions are never built: for
    each add effect, only the distinct values of the effect's own parameters are searched for,
    each with one binding of the others that completes it, so a capability moving between n
    places costs n, not n^2. A capability whose precondition predicates gained nothing new in a
    round is not searched again.
    """
    domain = task.domain
    typed_lists = objects_by_type(domain, all_objects(task))
    typed = {t: frozenset(v) for t, v in typed_lists.items()}
    types_of: dict[str, list[str]] = defaultdict(list)  # object -> its type and ancestors
    for type_name, names in typed_lists.items():
        for name in names:
            types_of[name].append(type_name)
    changing = frozenset(a.predicate for c in domain.capabilities
                         for a in (*c.add_effects, *c.delete_effects))
    static = frozenset(p.name for p in domain.predicates if p.name not in changing)
    init = frozenset(task.init)
    reachable = set(init)
    searches = [_Search(cap, typed, typed_lists, static, init) for cap in domain.capabilities]
    applies: set[str] = set()
    changed: set[str] | None = None  # predicates that gained facts last round (None: all)
    while True:
        index = _FactIndex(reachable, types_of)
        new_atoms: set[Atom] = set()
        for search in searches:
            if changed is not None and not search.predicates & changed:
                continue
            if search.run(index, new_atoms):
                applies.add(search.cap.name)
        new_atoms -= reachable
        if not new_atoms:
            return applies
        reachable |= new_atoms
        changed = {a.predicate for a in new_atoms}


class _FactIndex(FactIndex):
    """Reachable facts by predicate, by the values at some positions, by the types at one."""

    def __init__(self, atoms: set[Atom], types_of: Mapping[str, Sequence[str]]) -> None:
        super().__init__(atoms)
        self._types_of = types_of
        # (predicate, position) -> type -> the argument tuples with an object of it there
        self._typed: dict[tuple[str, int], dict[str, list[tuple[str, ...]]]] = {}

    def typed(self, pred: str, position: int, type_name: str) -> list[tuple[str, ...]]:
        table = self._typed.get((pred, position))
        if table is None:
            table = defaultdict(list)
            for args in self.by_pred.get(pred, []):
                for t in self._types_of.get(args[position], ()):
                    table[t].append(args)
            self._typed[(pred, position)] = table
        return table.get(type_name, [])


class _Search:
    """The bindings of one capability that relaxed reachability allows (see above)."""

    def __init__(self, cap: Capability, typed: Mapping[str, frozenset[str]],
                 typed_lists: Mapping[str, list[str]], static: frozenset[str],
                 init: frozenset[Atom]) -> None:
        self.cap = cap
        self.params = {p.name: p.type for p in cap.pddl_parameters()}
        self.typed = typed
        self.typed_lists = typed_lists
        self.init = init
        self.pres = tuple(cap.preconditions)
        self.predicates = frozenset(a.predicate for a in self.pres)
        self.static_negatives = tuple(a for a in cap.negative_preconditions
                                      if a.predicate in static)
        self.applies = False
        # parameters of an add effect (in order) -> the effects over them
        self.targets: dict[tuple[str, ...], list[Atom]] = defaultdict(list)
        for atom in cap.add_effects:
            own = tuple(dict.fromkeys(a for a in atom.args if a in self.params))
            self.targets[own].append(atom)
        # parameters of an add effect -> their values found so far
        self.found: dict[tuple[str, ...], set[tuple[str, ...]]] = defaultdict(set)

    def run(self, index: _FactIndex, new_atoms: set[Atom]) -> bool:
        """Add what the capability makes reachable to `new_atoms`; True when it applies."""
        goals = list(self.targets)
        if not self.applies and () not in self.targets:
            goals.append(())
        for target in goals:
            found = self.found[target]
            for values in self._values(index, target, found):
                self.applies = True
                found.add(values)
                binding = dict(zip(target, values))
                for atom in self.targets.get(target, ()):
                    new_atoms.add(Atom(atom.predicate,
                                       tuple(binding.get(a, a) for a in atom.args)))
        return self.applies

    def _values(self, index: _FactIndex, target: tuple[str, ...],
                found: set[tuple[str, ...]]) -> list[tuple[str, ...]]:
        """New values of `target` that some complete binding has."""
        out: dict[tuple[str, ...], None] = {}
        free = tuple(p for p in self.params if not any(p in a.args for a in self.pres))

        def bind(binding: dict[str, str], atoms: tuple[Atom, ...], loose: tuple[str, ...]
                 ) -> None:
            open_targets = frozenset(v for v in target if v not in binding)
            if not open_targets:
                values = tuple(binding[v] for v in target)
                if values not in found and values not in out and \
                        self._complete(index, binding, atoms, loose):
                    out[values] = None
                return
            for extended, rest, rest_loose in self._extensions(index, binding, atoms, loose,
                                                               open_targets):
                bind(extended, rest, rest_loose)

        if self._consistent({}):  # inequalities of constants, negated static facts of them
            bind({}, self.pres, free)
        return list(out)

    def _complete(self, index: _FactIndex, binding: dict[str, str], atoms: tuple[Atom, ...],
                  loose: tuple[str, ...]) -> bool:
        """True when `binding` extends to a binding of every parameter."""
        if not atoms and not loose:
            return True
        return any(self._complete(index, extended, rest, rest_loose)
                   for extended, rest, rest_loose in self._extensions(index, binding, atoms,
                                                                      loose, None))

    def _extensions(self, index: _FactIndex, binding: dict[str, str], atoms: tuple[Atom, ...],
                    loose: tuple[str, ...], wanted: frozenset[str] | None
                    ) -> Iterator[tuple[dict[str, str], tuple[Atom, ...], tuple[str, ...]]]:
        """The consistent extensions of `binding` by its most selective next step, lazily.

        A step matches a precondition against the reachable facts (those with the bound
        values, or those with an object of a parameter's type at its position, whichever
        are fewer), or gives a parameter no precondition names each object of its type. With
        `wanted`, only steps that bind one of those parameters are taken; a precondition no
        fact can match ends the branch in any case.
        """
        size = -1  # candidates of the chosen step
        chosen_atom = -1
        chosen: list[tuple[str, ...]] | list[str] = []
        for i, atom in enumerate(atoms):
            positions = []
            unbound = []
            for j, a in enumerate(atom.args):
                if a in binding or a not in self.params:
                    positions.append(j)
                elif a not in unbound:
                    unbound.append(a)
            key = tuple(binding.get(atom.args[j], atom.args[j]) for j in positions)
            options = [index.matching(atom.predicate, tuple(positions), key)]
            for j, a in enumerate(atom.args):
                if a in unbound:
                    options.append(index.typed(atom.predicate, j, self.params[a]))
            matches = min(options, key=len)
            if not matches:
                return
            if wanted is not None and not wanted.intersection(unbound):
                continue
            if size < 0 or len(matches) < size:
                size, chosen_atom, chosen = len(matches), i, matches
        chosen_var = ""
        for var in loose:
            if wanted is not None and var not in wanted:
                continue
            pool = self.typed_lists.get(self.params[var], [])
            if size < 0 or len(pool) < size:
                size, chosen_atom, chosen, chosen_var = len(pool), -1, pool, var
        if size < 0:
            return
        if chosen_var:
            rest_loose = tuple(v for v in loose if v != chosen_var)
            for value in self.typed_lists.get(self.params[chosen_var], []):
                extended = {**binding, chosen_var: value}
                if self._consistent(extended):
                    yield extended, atoms, rest_loose
            return
        atom = atoms[chosen_atom]
        rest = atoms[:chosen_atom] + atoms[chosen_atom + 1:]
        for args in chosen:
            assert isinstance(args, tuple)
            extended = dict(binding)
            ok = True
            for var, value in zip(atom.args, args):
                if var not in self.params:
                    ok = value == var  # a constant (the typed facts need not have it)
                    if not ok:
                        break
                    continue
                bound = extended.get(var)
                if bound is None:
                    if value not in self.typed.get(self.params[var], ()):
                        ok = False
                        break
                    extended[var] = value
                elif bound != value:
                    ok = False
                    break
            if ok and self._consistent(extended):
                yield extended, rest, loose

    def _consistent(self, binding: Mapping[str, str]) -> bool:
        """False when an inequality or a negated static fact already fails."""
        for eq in self.cap.equalities:
            left = binding.get(eq.left, None if eq.left in self.params else eq.left)
            right = binding.get(eq.right, None if eq.right in self.params else eq.right)
            if left is not None and right is not None and (left == right) != eq.equal:
                return False
        for atom in self.static_negatives:
            args = _bound_args(atom.args, binding, self.params)
            if args is not None and Atom(atom.predicate, args) in self.init:
                return False
        return True


def _bound_args(args: Sequence[str], binding: Mapping[str, str],
                params: Mapping[str, str]) -> tuple[str, ...] | None:
    out = []
    for a in args:
        if a in params:
            value = binding.get(a)
            if value is None:
                return None
            out.append(value)
        else:
            out.append(a)
    return tuple(out)
