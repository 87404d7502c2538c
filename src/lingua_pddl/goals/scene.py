# SPDX-License-Identifier: MIT
"""What the rules interpreter knows of one domain and world, worked out once.

A `Scene` holds the domain's vocabulary (vocabulary.py), the index of the world's objects
(mentions.py) and the facts about types and places every clause asks for. It never changes
after it is built; the rules interpreter keeps one per domain and world and reads every
instruction of a conversation with it.
"""

from __future__ import annotations

from collections.abc import Iterable

from lingua_pddl.domain import Capability, Domain
from lingua_pddl.facts import Atom
from lingua_pddl.goals.lexicon import EXCEPTIONS, QUANTIFIERS_ALL
from lingua_pddl.goals.mentions import ObjectIndex
from lingua_pddl.goals.vocabulary import Vocabulary, build_vocabulary, robot_location
from lingua_pddl.world import World, WorldObject

USER_NAMES = ("user", "me", "person", "operator", "you")
# Vocabularies by domain: built once per domain object (domains are immutable).
_VOCABULARIES: dict[int, tuple[Domain, Vocabulary]] = {}


def vocabulary_of(domain: Domain) -> Vocabulary:
    """The vocabulary of a domain, built on first use."""
    found = _VOCABULARIES.get(id(domain))
    if found is not None and found[0] is domain:
        return found[1]
    vocab = build_vocabulary(domain)
    if len(_VOCABULARIES) > 32:
        _VOCABULARIES.clear()
    _VOCABULARIES[id(domain)] = (domain, vocab)
    return vocab


class Scene:
    """A domain's words and a world's objects, indexed for reading instructions."""

    def __init__(self, domain: Domain, world: World) -> None:
        self.domain = domain
        self.world = world
        self.vocab = vocabulary_of(domain)
        listed = {o.name for o in world.objects}
        objects = [*world.objects, *(WorldObject(name=c.name, type=c.type)
                                     for c in domain.constants if c.name not in listed)]
        # object -> its type, for every object a clause can name (world objects, constants)
        self.types = {o.name: o.type for o in objects}
        self._is_type: dict[tuple[str, str], bool] = {}  # objects never change type
        ancestors = {t: domain.ancestors(t) for t in set(self.types.values())}
        self.index = ObjectIndex(objects, ancestors)
        self.user = _user(objects)
        self.attributes = {o.name: dict(o.attributes) for o in objects}
        # phrases of names with "and" inside ("lost and found"): such an "and" joins nothing
        self._and_names = [p for p in self.index.phrases if "and" in p and p[0] != "and"]
        # The type of the places the robot stands at (None when the domain does not say).
        at = domain.predicate(self.vocab.robot_at) if self.vocab.robot_at else None
        self.place_type = at.args[0] if at is not None and at.args else None
        # The types of what capabilities take (worked out once: "him" never means one).
        taken = (self.param_type(cap, roles.take) for cap, roles in self.vocab.roles.items()
                 if roles.take is not None)
        self.taken_types = frozenset(t for t in taken if t is not None)
        # The types some capability takes, and the predicates no capability changes.
        self._param_types = frozenset(p.type for cap in domain.capabilities
                                      for p in cap.parameters)
        changed = {a.predicate for cap in domain.capabilities
                   for a in (*cap.add_effects, *cap.delete_effects,
                             *(x for e in cap.conditional_effects for x in (*e.add, *e.delete)))}
        self.static_predicates = frozenset(
            p.name for p in domain.predicates if p.name not in changed)

    def robot_location(self, facts: Iterable[Atom]) -> str | None:
        """Where the robot is in these facts, or None when the domain does not say."""
        return robot_location(self.vocab, tuple(facts))

    def is_type(self, name: str, type_name: str) -> bool:
        """True when object `name` is of type `type_name` (or a subtype)."""
        key = (name, type_name)
        known = self._is_type.get(key)
        if known is None:
            got = self.types.get(name)
            known = self._is_type[key] = got is not None and self.domain.is_subtype(got,
                                                                                 type_name)
        return known

    def belongs(self, obj: str, parameter: str, type_name: str) -> str | None:
        """The object of `type_name` that an attribute of `obj` ties it to, if any.

        The attribute is named after the parameter or the type: `recipient: lena`,
        `table: table_5`; or it is the owner, when the owner is of that type.
        """
        named = self.attributes.get(obj, {})
        for key in (parameter, type_name, "owner"):  # "hand back the worksheets": to whose
            target = named.get(key, "").lower().replace(" ", "_")
            if target and self.is_type(target, type_name):
                return target
        return None

    def joined(self, words: list[str], i: int) -> bool:
        """True when the "and" at words[i] is inside an object's name ("lost and found")."""
        for phrase in self._and_names:
            at = phrase.index("and")
            if tuple(words[i - at:i - at + len(phrase)]) == phrase:
                return True
        return False

    def is_argument(self, name: str) -> bool:
        """True when some capability can take object `name` as an argument."""
        return any(self.is_type(name, t) for t in self._param_types)

    def known_words(self) -> set[str]:
        """Every word the domain and world use (what a mistyped word may be meant as).

        With the lexicon's words of quantity and exception ("exept" is "except").
        """
        words = {w for phrase in self.index.phrases for w in phrase}
        words.update(self.index.values_words)  # "porcelian" is the clay whose body is porcelain
        words.update(self.vocab.verbs)
        for forms in (*self.vocab.words.values(), *self.vocab.predicate_words.values()):
            words.update(forms)
        words.update(w for phrase in EXCEPTIONS for w in phrase)
        words.update(QUANTIFIERS_ALL)
        return words

    def param_type(self, capability: str, param: str) -> str | None:
        """The type of a capability's parameter (None: no such capability or parameter)."""
        cap = self.domain.capability(capability)
        p = cap.param(param) if cap is not None else None
        return p.type if p is not None else None

    def is_thing_or_place(self, name: str) -> bool:
        """True for an object "him" or "her" cannot mean: a place, or a thing taken."""
        if self.place_type is not None and self.is_type(name, self.place_type):
            return True
        return any(self.is_type(name, t) for t in self.taken_types)

    def is_thing(self, cap: Capability, param: str) -> bool:
        """True for a parameter naming a thing handled, not a place or a person."""
        roles = self.vocab.roles.get(cap.name)
        if roles is None:
            return True
        if roles.move == param or (roles.put and roles.put[1] == param):
            return False
        return not any(a.predicate == self.vocab.robot_at and param in a.args
                       for a in cap.preconditions)

    def held(self, facts: Iterable[Atom]) -> list[str]:
        """The objects the robot holds in these facts."""
        return [f.args[0] for f in facts if f.predicate in self.vocab.holding
                and len(f.args) == 1]

    def home(self) -> str | None:
        """The object called "home", if any (the best named one)."""
        found = self.index.phrases.get(("home",))
        return max(found, key=lambda n: found[n]) if found else None


def _user(objects: Iterable[WorldObject]) -> str | None:
    """The object that stands for the person giving the instruction ("me"), if any."""
    for obj in objects:
        names = {obj.name, *(a.lower() for a in obj.aliases)}
        if names & set(USER_NAMES):
            return obj.name
    return None
