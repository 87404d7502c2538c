# SPDX-License-Identifier: MIT
"""Goals stated as conditions: "make sure the vent is closed", "the tank should be full".

Also "ensure the first edition has no security tag", "make sure the cup is not on the table".
A condition names a subject (objects, or "you" for the robot), maybe a negation, and what
should hold: an adjective or participle, a relation to other objects, or "has (no) N". It is
read against the domain's predicates (their names and descriptions, and the opposites of their
words: "closed" is "not open") and, for participles, against the capabilities whose verb it is
("closed" is what `close_vent` makes true).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

from lingua_pddl.domain import Domain, value_label
from lingua_pddl.errors import CapabilityError
from lingua_pddl.facts import Atom, Literal
from lingua_pddl.goals.lexicon import (
    CONDITION_OPENERS,
    COPULAS,
    FUNCTION_WORDS,
    NEGATIONS,
    OPPOSITE_STATE,
    PARTICLES,
    POSTURES,
    SAME_STATE,
)
from lingua_pddl.goals.mentions import Mention
from lingua_pddl.goals.quantities import Quantity, convert
from lingua_pddl.goals.readings import Parse, Resolve
from lingua_pddl.goals.vocabulary import Vocabulary
from lingua_pddl.goals.words import base_forms

OPENERS = CONDITION_OPENERS
# "keep the fan off", "keep reefer 201 plugged in": an invariant, said without a copula.
KEEP = frozenset({("keep",), ("leave",)})
_HOLDS = frozenset({"has", "have", "holding", "hold", "holds", "carrying", "carries", "carry"})
_MODALS = frozenset({"should", "must", "needs", "need", "has", "have", "ought"})
_HAVE = frozenset({"has", "have", "had", "carries", "carry", "with", "without"})
# After "should", "need to", "has to": where something ends up ("the bricks need to go to
# zone B", "the luggage should end up in room 205").
_MOTION = frozenset({"go", "end", "get", "wind", "arrive", "stay", "remain", "sit", "stand",
                     "lie"})


_OPPOSITE = OPPOSITE_STATE
_SAME = SAME_STATE


@dataclass(slots=True)
class Condition:
    """A clause read as a condition: the subject, the words of what should hold, negation."""

    body: int  # where the condition's subject starts
    subject: Mention | None  # None: the robot ("you")
    negated: bool
    words: list[tuple[int, str]] = field(default_factory=list)  # predicate words (index, word)
    quantities: list[Quantity] = field(default_factory=list)  # numbers after the copula
    relations: list[Mention] = field(default_factory=list)  # mentions after the copula
    explained: set[int] = field(default_factory=set)
    # words before the copula naming a part of the robot ("the mast light", "your screen")
    parts: list[tuple[int, str]] = field(default_factory=list)
    kept: bool = False  # "keep ...": it must stay so (an invariant), not only become so
    copula: int = -1  # where its copula is ("is", "'s", "should be")
    have: int = -1  # where its "has", "holds" or "is carrying" is, when that says what holds


def find_condition(parse: Parse, stated: bool = False,
                   own: frozenset[str] = frozenset(), implied: bool = False,
                   robot_pronoun: bool = False) -> Condition | None:
    """The condition a clause states, or None when it is not one.

    With `stated`, a plain statement counts too ("once the tank is filled, ..."). `own` are
    the words of the robot's own parts and states (Vocabulary.own_words): "make sure the
    lights are off" is about the robot's lights, no object of the world. With `implied`, the
    copula is not said: "(with) its arm out". With `robot_pronoun` (nothing was named before
    it), "it" or "she" is the robot: "once it's at oven 2, ...".
    """
    words, p = parse.words, parse.start
    n = 0
    for opener in OPENERS:
        if tuple(words[p:p + len(opener)]) == opener and len(opener) > n:
            n = len(opener)
    body = p + n
    kept = tuple(words[p:body]) in KEEP
    copula = next((i for i in range(body, parse.end) if words[i] in COPULAS | _HAVE
                   | {"holding", "hold", "carrying"} or (
                       words[i] in _MOTION and any(w in _MODALS for w in words[body:i])) or (
                       words[i] == "'s" and _is_state(words, i + 1, parse.end))), None)
    guessed = copula is None
    if copula is None and (kept or implied) and parse.end - body >= 2:
        # "keep the lights off", "keep reefer 201 plugged in": the state is the last words
        copula = parse.end - 2 if words[parse.end - 1] in ("in", "on", "up", "down", "off",
                                                           "out", "away") and words[
            parse.end - 2].endswith("ed") else parse.end - 1
        copula -= 1  # the word before the state stands for the copula
    if copula is None:
        return None
    modal = any(words[i] in _MODALS for i in range(body, copula + 1))
    # Without "make sure", only "X should/must be ..." is a condition.
    if n == 0 and not modal and not stated and not implied and not (
            copula > body and words[copula - 1] in _MODALS) and \
            not any(w in ("should", "must") for w in words[body:parse.end]):
        return None
    if n and words[p] == "leave" and not any(w in ("nothing", "no") for w in words[body:]) \
            and not _is_state(words, parse.end - 1, parse.end):
        return None  # "leave the book on the table" puts it there; "leave it unlocked" is a state
    subject = next((m for m in parse.mentions if body <= m.start < copula), None)
    if subject is not None and subject.pronoun in ("it", "person") and words[
            subject.start] in ("her", "his", "its") and subject.end < copula and all(
            words[i] in FUNCTION_WORDS or base_forms(words[i]) & own
            for i in range(subject.end, copula)) and not any(
            m.start >= subject.end for m in parse.mentions if body <= m.start < copula):
        subject = None  # "make sure her light's off": the robot's own light
    if subject is not None and (robot_pronoun or implied) and subject.pronoun in (
            "it", "person") and subject.start == body:
        # ("with her arm tucked in": the robot's own arm)
        subject = None  # "once it's at oven 2": the robot, where it is
        robot_word = True
    else:
        robot_word = robot_pronoun and subject is None and words[body] in ("she", "he")
    parts = [(i, words[i]) for i in range(body, copula + (kept or implied)) if words[i] not in
             FUNCTION_WORDS and base_forms(words[i]) & own and (
                 subject is None or not subject.start <= i < subject.end)]
    if subject is None and not parts and not robot_word and not any(
            words[i] in ("you", "robot", "yourself", "it") for i in range(body, copula + 1)):
        return None
    negated = False
    condition = Condition(body=body, subject=subject, negated=False, parts=parts, kept=kept,
                          copula=copula if words[copula] in COPULAS | {"'s"} else -1,
                          have=copula if words[copula] in _HOLDS else -1)
    condition.explained.update(range(p, body))
    after = copula
    for i in range(body, parse.end):
        w = words[i]
        if subject is not None and subject.start <= i < subject.end and not (
                kept and i > copula):
            continue  # ("keep the saw running": the mention took the state word too)
        if w in POSTURES and i + 1 < parse.end and words[i + 1] in (
                "at", "in", "on", "by", "beside", "near", "next", "inside", "outside"):
            condition.explained.add(i)  # "(until) you're standing at hive 2": where
            continue
        if w in NEGATIONS or w in ("longer", "without"):
            negated = not negated if w != "longer" else negated
            condition.explained.add(i)
            continue
        if i > after:
            if any(m.start <= i < m.end for m in parse.mentions if m is not subject and not (
                    m.start == i == after + 1 and m.end == i + 1 and w.endswith("ed"))):
                continue  # (but "the van's washed": the washed cars are no object here)
            if w not in FUNCTION_WORDS or w in ("on", "off", "open", "up", "down", "in", "out",
                                                "free", "full", "empty", "clear", "holding",
                                                "away"):
                condition.words.append((i, w))
                continue
        elif guessed and w not in FUNCTION_WORDS and not base_forms(w) & own and not any(
                m.start <= i < m.end for m in parse.mentions) and any(
                words[k] in _SUBORDINATORS for k in range(body, i)):
            condition.words.append((i, w))  # "keep the beacon off while you wax it"
            continue
        condition.explained.add(i)
    condition.negated = negated
    condition.relations = [m for m in parse.mentions if m is not subject and m.start > copula]
    if len(condition.relations) > 1 and condition.relations[0].pronoun == "back":
        # "keg 4 is back in the cold room": where it is again, the place said after "back"
        back = condition.relations.pop(0)
        condition.explained.update(range(back.start, back.end))
    condition.quantities = [q for q in parse.quantities if q.start > copula]
    inside = {i for q in condition.quantities for i in range(q.start, q.end)}
    condition.words = [(i, w) for i, w in condition.words if i not in inside]
    return condition


# Words that start a clause of their own: what follows them is no word of the state kept.
_SUBORDINATORS = frozenset({"while", "whilst", "when", "as", "until", "before", "after", "once",
                            "whenever"})


def _is_state(words: list[str], i: int, end: int) -> bool:
    """True when words[i] says a state, so the "'s" before it is "is" ("the light's off")."""
    if i >= end:
        return False
    w = words[i]
    return w in PARTICLES or w in ("not", "no", "still", "now") or w in _OPPOSITE or \
        w.endswith("ed")


def condition_literals(condition: Condition, domain: Domain, vocab: Vocabulary,
                       resolve: Resolve,
                       related: Callable[[tuple[str, ...], tuple[str, ...]],
                                         tuple[str, ...]] | None = None
                       ) -> tuple[list[Literal], set[int]] | None:
    """Facts a condition asks for from the domain's predicates, and the words they explain.

    `related` gives the candidates a world fact ties to some of the others ("the light is
    off in surgery 1": the light that hangs there). Returns None when no predicate fits; the
    caller then tries the capabilities whose verb the condition's participle is.
    """
    # ("is parked in bay 103": "in" says where, no state of being plugged in)
    starts = {m.start for m in condition.relations}
    said = [(i, w) for i, w in condition.words if not (w in ("in", "on", "at") and
                                                        i + 1 in starts)]
    # "packed away", "switched off": a state said in two words
    pairs = {(i, said[k + 1][0]): f"{w} {said[k + 1][1]}" for k, (i, w) in enumerate(said[:-1])
             if f"{w} {said[k + 1][1]}" in _SAME}
    # ("switched off": its "switched" says no more than the pair, and is no hit of "the
    # machine is switched on")
    firsts = {a for a, _ in pairs}
    words = [w for i, w in said if i not in firsts] + list(pairs.values())
    wanted = {f for w in words for s in _SAME.get(w, (w,)) for f in base_forms(s)}
    # ... though "in" may name a relation of two: "parcel 44 is in the van" is in_van
    related_too = wanted | {f for i, w in condition.words if i + 1 in starts
                            for f in base_forms(w)}
    opposite = {f for w in words for s in _SAME.get(w, (w,)) for o in _OPPOSITE.get(s, ())
                for x in _SAME.get(o, (o,)) for f in base_forms(x)}
    if words and words[0].startswith("un") and len(words[0]) > 4:
        opposite |= base_forms(words[0][2:])
    best: tuple[float, list[Literal], set[int]] | None = None
    subject_words = set()
    if condition.subject is not None:
        subject_words = {f for w in condition.subject.words for f in base_forms(w)}
    if condition.quantities and condition.subject is not None:
        found = _value_literals(condition, domain, resolve)
        if found:
            return found, set()
    for pred in domain.predicates:
        if pred.name.startswith("lingua-"):
            continue
        pwords = vocab.predicate_words.get(pred.name, frozenset())
        turned = vocab.predicate_particles.get(pred.name, {})
        if any(f in turned and turned[f] not in words for w in words for f in base_forms(w)):
            continue  # "keep your tray folded" is not the tray "folded out"
        hits = len((related_too if len(pred.args) == 2 else wanted) & pwords)
        flips = len(opposite & pwords)
        if not hits and not flips and not condition.relations:
            continue
        negate = condition.negated != (flips > hits)
        literals: list[Literal] = []
        explained: set[int] = {i for i, w in condition.words
                               if base_forms(w) & pwords or (
                                   {f for s in _SAME.get(w, (w,)) for o in (
                                       s, *_OPPOSITE.get(s, ())) for x in _SAME.get(o, (o,))
                                    for f in base_forms(x)} & pwords)}
        for at, pair in pairs.items():
            if {f for s in _SAME[pair] for x in (s, *_OPPOSITE.get(s, ()))
                    for f in base_forms(x)} & pwords:
                explained.update(at)
        score = float(max(hits, flips))
        if not pred.args:
            # "the tank should be full": the subject's words belong to the predicate's name;
            # "the mast light should be off": so do the words of the robot's part.
            if condition.subject is not None and not (subject_words & pwords):
                continue
            if condition.relations:
                continue  # "she's handed Leo the cone" is no state of her hand alone
            part_forms = {f for _, w in condition.parts for f in base_forms(w)}
            if condition.parts and not (part_forms & pwords):
                continue
            if not (hits or flips):
                continue
            score += len(subject_words & pwords) + len(part_forms & pwords)
            explained |= {i for i, w in condition.parts if base_forms(w) & pwords}
            literals.append(Literal(Atom(pred.name), positive=not negate))
        elif len(pred.args) == 1 and condition.subject is not None and (hits or flips):
            objects = resolve(condition.subject, pred.args[0])
            if not objects:
                continue
            if condition.relations:
                # "the blinds are down in the huddle room": the room named after them
                place = set(condition.relations[0].candidates)
                there = related(objects, tuple(place)) if related is not None else ()
                if not (place & set(objects) or (there and len(there) < len(objects))):
                    continue  # "the golf is parked in bay 103" is no fact of the golf alone
                objects = tuple(o for o in objects if o in place) or there
                explained |= set(range(condition.relations[0].start,
                                       condition.relations[0].end))
            literals += [Literal(Atom(pred.name, (o,)), positive=not negate) for o in objects]
        elif len(pred.args) == 1 and condition.subject is None and condition.relations:
            # "you are holding the book", "you are at the door"
            objects = resolve(condition.relations[0], pred.args[0])
            # ("once it has box 9": what the robot has is what it holds)
            has = pred.name in vocab.holding and condition.copula < 0 and \
                condition.body <= condition.have < condition.relations[0].start
            if not objects or not (hits or pred.name == vocab.robot_at or has):
                continue
            literals += [Literal(Atom(pred.name, (o,)), positive=not negate) for o in objects]
            explained |= set(range(condition.relations[0].start, condition.relations[0].end))
            score += 1
        elif len(pred.args) == 2 and condition.subject is not None and condition.relations:
            other = condition.relations[0]
            direct = True
            for first, second in ((condition.subject, other), (other, condition.subject)):
                a = resolve(first, pred.args[0])
                b = resolve(second, pred.args[1])
                if a and b:
                    literals += [Literal(Atom(pred.name, (x, y)), positive=not negate)
                                 for x in a for y in b]
                    # (the van itself, not the bay a fact puts it in)
                    direct = bool(set(a if first is other else b) & set(other.candidates))
                    break
            if not literals:
                continue
            explained |= set(range(other.start, other.end))
            if not (hits or flips):
                produced = any(e.predicate == pred.name for c in domain.capabilities
                               for e in c.add_effects)
                score = 0.5 if produced else 0.1
            if not direct:
                score -= 0.25
        else:
            continue
        if best is None or score > best[0]:
            best = (score, literals, explained)
    if best is None:
        return None
    return best[1], best[2]


def _value_literals(condition: Condition, domain: Domain, resolve: Resolve) -> list[Literal]:
    """The fact with a value a capability makes true: "room 205 is at 22 degrees"."""
    assert condition.subject is not None
    quantity = condition.quantities[0]
    for cap in domain.capabilities:
        for effect in cap.add_effects:
            params = [cap.param(a) for a in effect.args]
            if len(params) != 2 or any(p is None for p in params):
                continue
            thing, value = params
            assert thing is not None and value is not None
            if thing.is_value or not value.is_value or value.type not in ("int", "float"):
                continue
            amount = convert(quantity, value)
            if amount is None or quantity.dimension is None:
                continue
            objects = resolve(condition.subject, thing.type)
            if not objects:
                continue
            try:
                checked = value.check_value(int(amount) if value.type == "int" and float(
                    amount).is_integer() else amount)
            except CapabilityError:
                continue
            label = value_label(checked, value.type)
            return [Literal(Atom(effect.predicate, tuple(o if a == thing.name else label
                                                         for a in effect.args)))
                    for o in objects]
    return []


def unexplained(condition: Condition, explained: set[int]) -> list[str]:
    """The condition's content words that nothing explains.

    "on", "off", "up" and "down" count when they say a state, not where: "the light is off
    in surgery 1" is no fact of where the light hangs, "the poster is up in frame 1" none of
    where the frame is.
    """
    starts = {m.start for m in condition.relations}
    return [w for i, w in condition.words if i not in explained and (
        w not in FUNCTION_WORDS or (w in ("on", "off") and i + 1 not in starts) or (
            w in ("up", "down") and i == condition.copula + 1 and i + 1 not in starts))]


def negate(literals: Sequence[Literal]) -> list[Literal]:
    """The literals with their sign flipped."""
    return [Literal(lit.atom, positive=not lit.positive) for lit in literals]
