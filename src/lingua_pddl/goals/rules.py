# SPDX-License-Identifier: MIT
"""The default interpreter: rules, no model, no network, driven by the domain's vocabulary.

An instruction is split into clauses in the order they are to be done (clauses.py). In each
clause, mentions of objects are found (mentions.py) and every reading the domain's vocabulary
offers for its verb is scored (vocabulary.py, readings.py); a clause may also state a condition
(conditions.py). The goal of a capability reading is what the capability makes true about the
objects the words name (what it makes false when it makes nothing true: closing, unlocking),
so the planner, not the interpreter, chooses the steps and inserts the prerequisites. Each
clause is one goal stage; "both", "all" and plurals give one fact per object in that stage.
"""

from __future__ import annotations

import itertools
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field

from lingua_pddl.domain import VALUE_TYPES, ArgValue, Capability, Domain, value_label
from lingua_pddl.facts import Atom, Literal
from lingua_pddl.goals.clauses import Clause, merge, split_at, split_instruction, strip_edges
from lingua_pddl.goals.conditions import (
    condition_literals,
    find_condition,
    negate,
    unexplained,
)
from lingua_pddl.goals.context import DialogueContext
from lingua_pddl.goals.lexicon import FUNCTION_WORDS, PARTICLES, PREPOSITIONS_GOAL, STOP_WORDS
from lingua_pddl.goals.mentions import Mention, ObjectIndex, Relations, find_mentions
from lingua_pddl.goals.quantities import find_quantities
from lingua_pddl.goals.readings import (
    Parse,
    Reading,
    choose_objects,
    match_verbs,
    rank,
    read_capability,
)
from lingua_pddl.goals.spec import Ambiguity, GoalSpec, GoalStatus
from lingua_pddl.goals.vocabulary import (
    MOVE,
    Template,
    VerbEntry,
    Vocabulary,
    build_vocabulary,
    robot_location,
)
from lingua_pddl.world import World, WorldObject

_USER_NAMES = ("user", "me", "person", "operator", "you")
_MAX_ASKED = 8  # a question lists at most this many candidates
# A verb right after one of these is not a new request ("to wait", "the pick", "not stop").
_NO_CUT_AFTER = FUNCTION_WORDS | PREPOSITIONS_GOAL | {"not", "please", "then", "and"}
# Verbs after a subject that make a clause a statement, not a request.
_TELLING_VERBS = frozenset({"is", "are", "was", "were", "has", "have", "had", "keeps", "keep",
                            "seems", "looks", "would", "will", "can", "could", "wants",
                            "needs", "just", "still", "already", "left"})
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


@dataclass(frozen=True, slots=True)
class _Stage:
    """A goal stage with the words it came from.

    `taken` is the object a "take" stage takes, so that "pick up X and put it on Y" is one
    stage (putting X there needs taking it).
    """

    literals: tuple[Literal, ...]
    source: str
    taken: tuple[str, ...] = ()


@dataclass(slots=True)
class _Turn:
    """What one instruction has established so far, clause by clause."""

    context: DialogueContext
    facts: set[Atom]
    location: str | None
    start: str | None
    recent: list[str] = field(default_factory=list)  # objects, newest last
    recent_set: tuple[str, ...] = ()  # the last mention of several objects ("them")
    place: str | None = None  # the last place named ("there")
    nearby: tuple[str, ...] = ()  # owners named in this clause ("Ms. Ito's scarf ... to her")
    named_place: str | None = None  # a place an earlier clause of this instruction named
    owners: list[str] = field(default_factory=list)  # possessors named ("Mrs. Ward's frame")
    stages: list[_Stage] = field(default_factory=list)
    bindings: dict[str, str] = field(default_factory=dict)
    values: dict[str, dict[str, ArgValue]] = field(default_factory=dict)
    ambiguous: list[Ambiguity] = field(default_factory=list)
    unknown: list[str] = field(default_factory=list)
    problems: list[str] = field(default_factory=list)
    explanation: list[str] = field(default_factory=list)
    previous: Reading | None = None


class RulesInterpreter:
    """Interprets instructions for one domain and world; see the module docstring."""

    def __init__(self, domain: Domain, world: World) -> None:
        self.domain = domain
        self.world = world
        self.vocab = vocabulary_of(domain)
        listed = {o.name for o in world.objects}
        objects = [*world.objects, *(WorldObject(name=c.name, type=c.type)
                                     for c in domain.constants if c.name not in listed)]
        self.types = {o.name: o.type for o in objects}
        self._is_type: dict[tuple[str, str], bool] = {}  # objects never change type
        ancestors = {t: domain.ancestors(t) for t in set(self.types.values())}
        self.index = ObjectIndex(objects, ancestors)
        self.user = self._user(objects)
        self.attributes = {o.name: dict(o.attributes) for o in objects}
        self._and_names = [p for p in self.index.phrases if "and" in p and p[0] != "and"]
        # The type of the places the robot stands at (None when the domain does not say).
        at = domain.predicate(self.vocab.robot_at) if self.vocab.robot_at else None
        self.place_type = at.args[0] if at is not None and at.args else None
        # The types of what capabilities take (worked out once: "him" never means one).
        taken = (self._param_type(cap, roles.take) for cap, roles in self.vocab.roles.items()
                 if roles.take is not None)
        self.taken_types = frozenset(t for t in taken if t is not None)

    @staticmethod
    def _user(objects: Iterable[WorldObject]) -> str | None:
        for obj in objects:
            names = {obj.name, *(a.lower() for a in obj.aliases)}
            if names & set(_USER_NAMES):
                return obj.name
        return None

    def robot_location(self, world: World) -> str | None:
        """Where the robot is in `world`, or None when the domain does not say."""
        return robot_location(self.vocab, world.facts)

    def is_type(self, name: str, type_name: str) -> bool:
        """True when object `name` is of type `type_name` (or a subtype)."""
        key = (name, type_name)
        known = self._is_type.get(key)
        if known is None:
            got = self.types.get(name)
            known = self._is_type[key] = got is not None and self.domain.is_subtype(got,
                                                                                 type_name)
        return known

    # -- interpretation ---------------------------------------------------------------------

    def interpret(self, text: str, context: DialogueContext | None = None) -> GoalSpec:
        """Interpret one instruction.

        Returns:
            A GoalSpec: planned stages, or ambiguous / not_understood / stop with a reason.
        """
        context = context or DialogueContext(world=self.world)
        clauses = split_instruction(text, self.vocab.is_verb, self._joined)
        if not clauses:
            return GoalSpec(status=GoalStatus.NOT_UNDERSTOOD, reason="the instruction is empty")
        turn = self._new_turn(context)
        k = 0
        while k < len(clauses):
            clause = clauses[k]
            words = clause.words
            start, end = strip_edges(words, 0, len(words))
            k += 1
            if start >= end:
                continue
            if self._is_stop(words, start, end) and not self._names_objects(
                    clause, start, end, turn):
                return GoalSpec(status=GoalStatus.STOP, reason="stop requested",
                                explanation=(f"{clause.source(start, end)!r}: stop",))
            before = _snapshot(turn)
            self._clause(clause, start, end, turn)
            merged = merge(clause, clauses[k]) if k < len(clauses) and _failed(
                before, turn) else None
            if merged is not None:
                # "phone Mr. Okafor and tell him ...": the clause was half of one request.
                first = _snapshot(turn)
                _restore(turn, before)
                words = merged.words
                m_start, m_end = strip_edges(words, 0, len(words))
                self._clause(merged, m_start, m_end, turn)
                if _failed(before, turn):
                    _restore(turn, first)
                else:
                    k += 1
                    continue
            if _failed(before, turn) and self._split_in_two(clause, start, end, turn, before):
                continue
            if k < len(clauses) and _failed(before, turn) and self._is_statement(
                    clause, start, end, turn):
                # "The projector in room 2 is still running, switch it off": what the user
                # tells says what "it" is; it asks for nothing itself.
                _restore(turn, before)
                parse = self._parse(clause, start, end, turn)
                for mention in parse.mentions:
                    if len(mention.candidates) == 1:
                        self._remember(mention.candidates[0], turn)
                turn.explanation.append(f"{clause.source(start, end)!r}: a statement (context "
                                        "for what follows, no goal)")
        return self._result(turn)

    def _split_in_two(self, clause: Clause, start: int, end: int, turn: _Turn,
                      before: dict[str, object]) -> bool:
        """Read a failed clause as two requests said without "and", cut before a verb.

        "go to the table pick up the bottle" is two requests. The cut is kept only when both
        halves read without leftover words or questions; otherwise the turn is as the whole
        clause left it.
        """
        words = clause.words
        after = _snapshot(turn)
        for i in range(start + 2, end - 1):
            if not self.vocab.is_verb(words[i]) or words[i - 1] in _NO_CUT_AFTER:
                continue
            _restore(turn, before)
            first, second = split_at(clause, i)
            self._clause(first, start, i, turn)
            if not _failed(before, turn):
                self._clause(second, 0, end - i, turn)
                if not _failed(before, turn):
                    return True
        _restore(turn, after)
        return False

    def _is_statement(self, clause: Clause, start: int, end: int, turn: _Turn) -> bool:
        """True for a clause that tells something ("Gate 12 has finished boarding").

        It opens with a noun phrase, then a verb that is no imperative.
        """
        words = clause.words
        if self.vocab.is_verb(words[start]) and not self.index.exact(words[start:start + 1]):
            return False
        parse = self._parse(clause, start, end, turn)
        first = next((m for m in parse.mentions if not m.pronoun), None)
        if first is None or first.start != start or first.end >= end:
            return False
        nxt = words[first.end]
        return nxt in _TELLING_VERBS or (nxt.endswith(("s", "ed", "ing")) and nxt not in (
            "is", "as", "its", "this", "us"))

    def _joined(self, words: list[str], i: int) -> bool:
        """True when the "and" at words[i] is inside an object's name ("lost and found")."""
        for phrase in self._and_names:
            at = phrase.index("and")
            if tuple(words[i - at:i - at + len(phrase)]) == phrase:
                return True
        return False

    def _new_turn(self, context: DialogueContext) -> _Turn:
        location = self.robot_location(context.world)
        # "there" in a new turn: the place named last in the conversation.
        place = next((m for m in reversed(context.mentioned) if self.place_type is not None
                      and self.is_type(m, self.place_type)), None)
        return _Turn(context=context, facts=set(context.world.facts), location=location,
                     start=location, recent=list(context.mentioned), place=place)

    def _result(self, turn: _Turn) -> GoalSpec:
        explanation = tuple(turn.explanation)
        if turn.ambiguous:
            return GoalSpec(status=GoalStatus.AMBIGUOUS, bindings=turn.bindings,
                            ambiguous=tuple(turn.ambiguous), explanation=explanation,
                            reason=" ".join(a.question() for a in turn.ambiguous))
        if turn.unknown or turn.problems or not turn.stages:
            words = list(dict.fromkeys(turn.unknown))
            reason = f"no capability or object matches: {', '.join(words)}" if words else ""
            problems = "; ".join(dict.fromkeys(turn.problems))
            reason = "; ".join(r for r in (reason, problems) if r) or "nothing to do"
            return GoalSpec(status=GoalStatus.NOT_UNDERSTOOD, unknown=tuple(words),
                            reason=reason, bindings=turn.bindings, explanation=explanation)
        stages: list[tuple[Literal, ...]] = []
        lines = []
        for stage in turn.stages:
            # A stage the previous one already reaches adds nothing ("lead the seniors to the
            # gallery and give them the tour": one tour).
            if not stages or not set(stage.literals) <= set(stages[-1]):
                stages.append(stage.literals)
                lines.append(f"stage {len(stages)}: {', '.join(map(str, stage.literals))} "
                             f"(from {stage.source!r})")
        explanation = (*explanation, *lines)
        mentioned = tuple(arg for reached in stages for lit in reached for arg in lit.atom.args
                          if arg in self.types)
        return GoalSpec(status=GoalStatus.PLANNED, stages=tuple(stages), bindings=turn.bindings,
                        values=turn.values, explanation=explanation, mentioned=mentioned)

    def _names_objects(self, clause: Clause, start: int, end: int, turn: _Turn) -> bool:
        """True when a "stop" clause is about something: "stop the saw", "then stop it"."""
        parse = self._parse(clause, start, end, turn)
        if any(m.candidates and not m.pronoun for m in parse.mentions):
            return True
        return bool(turn.stages) and any(m.pronoun in ("it", "them", "person")
                                         for m in parse.mentions)

    @staticmethod
    def _is_stop(words: list[str], start: int, end: int) -> bool:
        rest = [w for w in words[start:end] if w not in FUNCTION_WORDS and w not in (
            "everything", "emergency", "moving", "all", "immediately", "now", "that", "it")]
        return bool(words[start] in STOP_WORDS or (words[start] == "emergency" and
                                                   "stop" in words[start:end])) and not rest[1:]

    def capability_for(self, text: str, context: DialogueContext | None = None) -> str | None:
        """The capability the first clause of `text` reads as (None: no capability reading)."""
        context = context or DialogueContext(world=self.world)
        clauses = split_instruction(text, self.vocab.is_verb, self._joined)
        if not clauses:
            return None
        turn = self._new_turn(context)
        words = clauses[0].words
        start, end = strip_edges(words, 0, len(words))
        if start >= end:
            return None
        self._clause(clauses[0], start, end, turn)
        return turn.previous.capability if turn.previous is not None else None

    # -- one clause ---------------------------------------------------------------------

    def _parse(self, clause: Clause, start: int, end: int, turn: _Turn) -> Parse:
        words = clause.words[:end]
        relations = Relations.of(turn.facts, self.types)
        refs: dict[str, tuple[str, ...]] = {}
        for key, value in (("there", turn.place or turn.location), ("here", turn.location)):
            if value:
                refs[key] = (value,)
        if turn.recent:
            refs["its"] = (turn.recent[-1],)
        if turn.owners:
            refs["her"] = refs["his"] = (turn.owners[-1],)
        if turn.recent_set:
            refs["their"] = turn.recent_set
        quotes = frozenset(i for i, t in enumerate(clause.tokens) if t.kind == "quote")
        properties = self._properties(turn)
        # Objects are named after the verb ("open vent 1" opens vent 1).
        first = start + 1 if self.vocab.entries(words[start]) and not self.index.exact(
            words[start:start + 1]) else start
        if first != start and first < end and words[first] in PARTICLES and any(
                len(e.words) > 1 and e.words[1] == words[first]
                for e in self.vocab.entries(words[start])):
            first += 1  # "switch off the light": the particle belongs to the verb
        nouns = self.vocab.part_nouns
        mentions = find_mentions(words, self.index, relations, first, taken=quotes, refs=refs,
                                 properties=properties, nouns=nouns)
        if first != start:
            # ... unless the first word is a name as well ("return" of "returns cart").
            mentions = [m for m in find_mentions(words[:first], self.index, relations, start,
                                                 taken=quotes, refs=refs, properties=properties,
                                                 nouns=nouns)] + mentions
        turn.nearby = tuple(o for m in mentions for o in m.possessor)
        in_names = frozenset(i for m in mentions if not m.pronoun and not all(
            w.isdigit() for w in m.words) for i in range(m.start, m.end))
        quantities = find_quantities(words, skip=in_names | quotes)
        return Parse(clause=clause, words=list(words), start=start, end=end,
                     mentions=tuple(mentions), quantities=tuple(quantities))

    def _properties(self, turn: _Turn) -> dict[str, frozenset[str]]:
        """State words and the objects they describe now.

        "dirty" the dirty plates, "open" the open doors, "closed" the doors that are not open.
        """
        holds: dict[str, set[str]] = {}
        for fact in turn.facts:
            if len(fact.args) == 1 and fact.args[0] in self.types:
                holds.setdefault(fact.predicate, set()).add(fact.args[0])
        out: dict[str, set[str]] = {}
        for pred in self.domain.predicates:
            if len(pred.args) != 1 or pred.args[0] in VALUE_TYPES:
                continue
            words = self.vocab.state_words.get(pred.name, frozenset())
            true = holds.get(pred.name, set())
            for word in words:
                out.setdefault(word, set()).update(true)
            pool = {n for n in self.types if self.is_type(n, pred.args[0])}
            for word in self.vocab.state_opposites.get(pred.name, frozenset()):
                out.setdefault(word, set()).update(pool - true)
            for word in self.vocab.part_words.get(pred.name, frozenset()):
                out.setdefault(word, set()).update(pool)
        return {k: frozenset(v) for k, v in out.items() if v}

    def _clause(self, clause: Clause, start: int, end: int, turn: _Turn) -> None:
        words = clause.words
        if words[start] in ("go", "come", "run", "hurry", "try") and start + 1 < end and \
                words[start + 1] == "and":
            start += 2  # "go and get the cup" asks for the cup
        if words[start] in ("go", "come", "run", "hurry") and start + 1 < end and \
                self.vocab.is_verb(words[start + 1]) and words[start + 1] not in (
                    "back", "home", "to", "over", "up", "down", "in", "out"):
            start += 1  # "go get the cup"
        parse = self._parse(clause, start, end, turn)
        text = clause.source(start, end)

        # Scoring the readings of one clause changes nothing in the turn, so what a mention
        # resolves to for a type is worked out once per clause (hundreds of readings on a
        # large domain ask the same).
        resolved: dict[tuple[Mention, str], tuple[str, ...]] = {}

        def resolve(mention: Mention, type_name: str) -> tuple[str, ...]:
            key = (mention, type_name)  # a frozen value: equal mentions resolve alike
            found = resolved.get(key)
            if found is None:
                found = resolved[key] = self._resolve(mention, type_name, turn)
            return found

        readings: list[Reading] = []
        condition = find_condition(parse, stated=clause.subordinate)
        if condition is not None and self._condition(parse, condition, text, turn, resolve):
            return
        best_by_template: dict[Template, Reading] = {}
        for entry, verb in match_verbs(parse, self.vocab):
            reading = read_capability(parse, entry, verb, self.domain, self.vocab, resolve)
            if reading is None:
                continue
            known = best_by_template.get(entry.template)
            if known is None or reading.score > known.score:
                best_by_template[entry.template] = reading
        readings = list(best_by_template.values())
        if not readings and turn.previous is not None and parse.mentions:
            # "go to the bedroom and then the kitchen": the verb carries over.
            entry = VerbEntry((), turn.previous.template, turn.previous.template.weight, False)
            reading = read_capability(parse, entry, (), self.domain, self.vocab, resolve,
                                      inherited=turn.previous.values)
            if reading is not None:
                readings.append(reading)
        if not readings:
            reading = self._bare_destination(parse, resolve)
            if reading is not None:
                readings.append(reading)
        if not readings:
            words = [w for w in parse.words[start:end] if w not in FUNCTION_WORDS
                     and w not in (",", ":", '"')]
            for m in parse.mentions:
                if m.candidates and not m.pronoun and self.index.exact(m.words):
                    words = [w for w in words if w not in m.words]
            turn.unknown += words or [parse.words[start]]
            turn.explanation.append(f"{text!r}: no capability reads {parse.words[start]!r}")
            return
        ranked = rank(readings)
        best = ranked[0]
        choose_objects(best, lambda objects: self._narrow(objects, turn))
        self._explain_reading(best, text, parse, turn)
        if best.ambiguous:
            turn.ambiguous += best.ambiguous
            return
        if not best.valid:
            if best.unused and best.verb and best.score < 2:
                # Only a far synonym reads this verb, and it cannot take what was named:
                # the verb is what is not understood ("open the door" for a robot without
                # doors to open).
                turn.unknown.append(parse.words[best.verb[0]])
            turn.unknown += best.unknown
            turn.problems += best.problems
            for m in best.unused:
                turn.problems.append(f"{best.capability} has no parameter for "
                                     f"{m.text!r}")
            return
        stages = self._goal_stages(best, turn)
        if stages is None:
            return
        self._record(best, stages, parse, turn)

    def _condition(self, parse: Parse, condition: object, text: str, turn: _Turn,
                   resolve: object) -> bool:
        from lingua_pddl.goals.conditions import Condition

        assert isinstance(condition, Condition)
        found = condition_literals(condition, self.domain, self.vocab,
                                   lambda m, t: self._resolve(m, t, turn))
        if found is not None:
            literals, explained = found
            left = unexplained(condition, explained)
            if not left and literals:
                turn.stages.append(_Stage(tuple(dict.fromkeys(literals)), text))
                turn.explanation.append(f"{text!r}: condition -> "
                                        f"{', '.join(str(x) for x in literals)}")
                self._note_bindings(condition.subject, turn)
                return True
        # A participle of a capability's verb: "the vent is closed" is what close_vent does.
        subject = condition.subject
        for index, word in condition.words:
            sub = Parse(clause=parse.clause, words=parse.words, start=index,
                        end=parse.end, mentions=tuple(m for m in (subject, *condition.relations)
                                                      if m is not None),
                        quantities=parse.quantities)
            readings = []
            for entry, verb in match_verbs(sub, self.vocab):
                reading = read_capability(sub, entry, verb, self.domain, self.vocab,
                                          lambda m, t: self._resolve(m, t, turn))
                if reading is not None and reading.objects:
                    readings.append(reading)
            if not readings:
                continue
            best = rank(readings)[0]
            choose_objects(best, lambda objects: self._narrow(objects, turn))
            if best.ambiguous:
                turn.ambiguous += best.ambiguous
                return True
            if best.problems or best.unused:
                continue
            stages = self._goal_stages(best, turn)
            if not stages:
                continue
            literals = [lit for stage in stages for lit in stage]
            if condition.negated:
                literals = negate(literals)
            turn.stages.append(_Stage(tuple(dict.fromkeys(literals)), text))
            turn.explanation.append(f"{text!r}: condition {word!r} is what {best.capability} "
                                    f"makes true -> {', '.join(str(x) for x in literals)}")
            self._note_bindings(subject, turn)
            return True
        return False

    def _bare_destination(self, parse: Parse, resolve: object) -> Reading | None:
        """"charge at the dock": a clause that only names a place and words of its name."""
        places = [m for m in parse.mentions if m.candidates and not m.pronoun]
        if not places or len({m.candidates for m in places}) != 1:
            return None
        mention = places[-1]
        name_words = {f for c in mention.candidates for w in c.split("_")
                      for f in _forms(w)}
        act = False  # a word that says what to do there ("charge" at the charging dock)
        for i in range(parse.start, parse.end):
            if mention.start <= i < mention.end:
                continue
            w = parse.words[i]
            if w in FUNCTION_WORDS or w in (",",):
                continue
            if not (_forms(w) & name_words or any(
                    f.startswith(n[:5]) for f in _forms(w) for n in name_words if len(n) >= 5)):
                return None
            act = True
        if not act:
            return None
        for template in self.vocab.templates:
            if template.role == MOVE:
                entry = VerbEntry((), template, template.weight, True)
                sub = Parse(clause=parse.clause, words=parse.words, start=parse.start,
                            end=parse.end, mentions=(mention,), quantities=())
                reading = read_capability(sub, entry, (), self.domain, self.vocab,
                                          resolve)  # type: ignore[arg-type]
                if reading is not None and reading.objects:
                    reading.unknown = []
                    return reading
        return None

    # -- references ---------------------------------------------------------------------

    def _resolve(self, mention: Mention, type_name: str, turn: _Turn) -> tuple[str, ...]:
        """The objects of `type_name` a mention can mean (pronouns from context)."""
        if mention.pronoun in ("it", "person"):
            held = self._held(turn)
            for name in [*turn.nearby, *reversed(turn.recent), *held]:
                if self.is_type(name, type_name) and not (
                        mention.pronoun == "person" and self._is_thing_or_place(name)):
                    return (name,)
            return ()
        if mention.pronoun == "them":
            if turn.recent_set and all(self.is_type(n, type_name) for n in turn.recent_set):
                return turn.recent_set
            held = [h for h in self._held(turn) if self.is_type(h, type_name)]
            if held:
                return tuple(held)
            # "lead the seniors ... give them the tour": one group named before.
            for name in reversed(turn.recent):
                if self.is_type(name, type_name):
                    return (name,)
            return ()
        if mention.pronoun == "there":
            for place in (turn.place, turn.location):
                if place is not None and self.is_type(place, type_name):
                    return (place,)
            return ()
        if mention.pronoun == "here":
            for place in (self.user if mention.prep == "" else None, turn.location):
                if place is not None and self.is_type(place, type_name):
                    return (place,)
            return ()
        if mention.pronoun == "back":
            moved = turn.start is not None and turn.location != turn.start
            target = turn.start if moved else turn.context.previous_location or self._home()
            if target is not None and self.is_type(target, type_name):
                return (target,)
            return ()
        if mention.pronoun:
            return ()
        objects = tuple(c for c in mention.candidates if self.is_type(c, type_name))
        if not objects and mention.prep in PREPOSITIONS_GOAL and len(mention.candidates) == 1 \
                and type_name == self.place_type and not self.is_type(mention.candidates[0],
                                                                        type_name):
            # "go to the cup", "fly to the tower": the place a fact relates it to.
            related = {a for f in turn.facts if len(f.args) == 2 and mention.candidates[0] in
                       f.args for a in f.args if a != mention.candidates[0]
                       and self.is_type(a, type_name)}
            if len(related) == 1:
                return (related.pop(),)
        return objects

    def _is_thing_or_place(self, name: str) -> bool:
        """True for an object "him" or "her" cannot mean: a place, or a thing taken."""
        if self.place_type is not None and self.is_type(name, self.place_type):
            return True
        return any(self.is_type(name, t) for t in self.taken_types)

    def _param_type(self, capability: str, param: str) -> str | None:
        cap = self.domain.capability(capability)
        p = cap.param(param) if cap is not None else None
        return p.type if p is not None else None

    def _narrow(self, objects: tuple[str, ...], turn: _Turn) -> tuple[str, ...]:
        """One of several candidates when context says which: held, then last mentioned."""
        held = [h for h in self._held(turn) if h in objects]
        if len(held) == 1:
            return (held[0],)
        recent = [m for m in reversed(turn.recent) if m in objects]
        if recent:
            return (recent[0],)
        return objects

    def _held(self, turn: _Turn) -> list[str]:
        return [f.args[0] for f in turn.facts if f.predicate in self.vocab.holding
                and len(f.args) == 1]

    def _home(self) -> str | None:
        found = self.index.phrases.get(("home",))
        return max(found, key=lambda n: found[n]) if found else None

    # -- goals --------------------------------------------------------------------------

    def _goal_stages(self, reading: Reading, turn: _Turn) -> list[tuple[Literal, ...]] | None:
        """The goal stages of a reading, or None after recording why there is none."""
        cap = self.domain.capability(reading.capability)
        assert cap is not None
        roles = self.vocab.roles.get(cap.name)
        names = list(reading.objects)
        # A coordination ("the book and the bottle") is reached member by member, in order;
        # "both", "all" and plurals in one stage; several destinations one after the other.
        ordered = next((n for n in names if n in reading.sequence), None)
        groups: list[tuple[str, ...] | None] = list(reading.sequence[ordered]) if ordered \
            else [None]
        moving = roles is not None and roles.move is not None
        stages: list[tuple[Literal, ...]] = []
        for group in groups:
            objects = dict(reading.objects)
            if ordered is not None and group is not None:
                objects[ordered] = group
            choices = [objects[n] if (n in reading.every or n == ordered) else objects[n][:1]
                       for n in names]
            stage: list[Literal] = []
            for combo in itertools.product(*choices):
                binding = dict(zip(names, combo))
                literals, missing = self._effects(cap, binding, reading.values, turn)
                if literals is None:
                    turn.ambiguous += missing
                    return None
                if moving and roles is not None and roles.move in binding and len(choices[
                        names.index(roles.move)]) > 1:
                    stages.append(tuple(literals))
                else:
                    stage += literals
            if stage:
                stages.append(tuple(dict.fromkeys(stage)))
        if not any(stages):
            turn.problems.append(f"{cap.name} says nothing about these objects")
            return None
        return stages

    def _effects(self, cap: Capability, words: Mapping[str, str],
                 values: Mapping[str, ArgValue], turn: _Turn
                 ) -> tuple[list[Literal] | None, list[Ambiguity]]:
        """What `cap` makes true (else false) about the objects the words name.

        Parameters the words leave open are filled from the state where a precondition
        determines them (the robot's place, where an item is); a parameter that still matters
        and has several candidates is asked about.
        """
        binding: dict[str, str] = dict(words)
        for p in cap.parameters:
            if p.is_value:
                if p.name in values:
                    binding[p.name] = value_label(values[p.name], p.type)
                elif p.default is not None:
                    binding[p.name] = value_label(p.check_value(p.default), p.type)
        self._infer(cap, binding, turn)
        known = set(binding)
        self._infer(cap, binding, turn, robot=True)
        self._from_attributes(cap, binding)
        self._same_as_before(cap, binding, turn)
        # Parameters sent to the robot that the state or an earlier clause decides count as
        # named: "feed Rosie" (the feed in the hopper), "take the sign off the door" (of the
        # room the robot went to).
        inferred = {k: v for k, v in binding.items() if k not in known}
        words = {**words, **inferred, **self._here(cap, binding, turn)}
        constants = {c.name for c in self.domain.constants}

        def ground(atom: Atom) -> Atom | None:
            args = []
            for a in atom.args:
                if a in binding:
                    args.append(binding[a])
                elif a in constants:
                    args.append(a)
                else:
                    return None
            return Atom(atom.predicate, tuple(args))

        def about_words(atom: Atom) -> bool:
            return any(a in words or (a in values) for a in atom.args)

        # What it makes false counts only when it makes nothing true about these objects
        # (closing, unlocking, removing).
        open_about_words = False
        for effects, positive in ((cap.add_effects, True), (cap.delete_effects, False)):
            about = [a for a in effects if about_words(a)]
            literals = [Literal(g, positive) for a in about for g in [ground(a)] if g is not None]
            if literals:
                return literals, []
            if about and positive:
                open_about_words = True
                break
        # What it makes true regardless of its parameters: "stabilize", "go home", "land".
        parameters = {p.name for p in cap.parameters}
        for effects, positive in ((cap.add_effects, True), (cap.delete_effects, False)):
            if open_about_words:
                break
            literals = [Literal(a, positive) for a in effects
                        if not any(x in parameters for x in a.args) and (positive or a.args)]
            if literals and (positive or not cap.add_effects):
                return literals, []
        # A parameter the words left open decides the goal: ask which one is meant.
        asks: list[Ambiguity] = []
        for p in cap.parameters:
            if p.is_value or p.name in binding:
                continue
            if not any(p.name in a.args for a in (*cap.add_effects, *cap.delete_effects)):
                continue
            pool = tuple(sorted(n for n in self.types if self.is_type(n, p.type)))
            if len(pool) == 1:
                binding[p.name] = pool[0]
                return self._effects(cap, {**words, p.name: pool[0]}, values, turn)
            if not pool or len(pool) > _MAX_ASKED:
                turn.problems.append(f"{cap.name} needs a {p.type}: which one?")
                return None, []
            asks.append(Ambiguity(mention=p.type.replace("_", " "), candidates=pool))
        if not asks:
            turn.problems.append(f"{cap.name} says nothing about these objects")
        return None, asks

    def _infer(self, cap: Capability, binding: dict[str, str], turn: _Turn,
               robot: bool = False) -> None:
        """Fill planning-only parameters that a precondition and the state determine.

        With `robot`, parameters sent to the robot. A fact that names the other arguments
        decides first ("where the item lies", "the feed in the hopper"); the robot's own place
        decides a planning-only parameter that only the
        robot's position constrains.
        """
        for robot_place in ((False,) if robot else (False, True)):
            for p in cap.parameters:
                if p.name in binding or p.is_value or p.planning_only == robot:
                    continue
                for atom in cap.preconditions:
                    if p.name not in atom.args:
                        continue
                    if atom.predicate == self.vocab.robot_at and len(atom.args) == 1:
                        if robot_place and turn.location is not None and \
                                self.is_type(turn.location, p.type):
                            binding[p.name] = turn.location
                            break
                        continue
                    others = [a for a in atom.args if a != p.name]
                    if not all(a in binding for a in others):
                        continue
                    found = {f.args[atom.args.index(p.name)] for f in turn.facts
                             if f.predicate == atom.predicate and len(f.args) == len(atom.args)
                             and all(f.args[k] == binding[a] for k, a in enumerate(atom.args)
                                     if a != p.name)}
                    if len(found) == 1:
                        binding[p.name] = found.pop()
                        break

    def _same_as_before(self, cap: Capability, binding: dict[str, str], turn: _Turn) -> None:
        """Fill an object the effects need with the one of that type the previous clause named.

        "switch on camera 1 and start recording" records with camera 1.
        """
        previous = turn.previous
        if previous is None:
            return
        named = [o for objects in previous.objects.values() for o in objects]
        for p in cap.parameters:
            if p.name in binding or p.is_value or p.planning_only:
                continue
            if not any(p.name in a.args for a in (*cap.add_effects, *cap.delete_effects)):
                continue
            fitting = [o for o in named if self.is_type(o, p.type)]
            if len(fitting) == 1:
                binding[p.name] = fitting[0]

    def _from_attributes(self, cap: Capability, binding: dict[str, str]) -> None:
        """Fill a parameter that an object's attribute names.

        "deliver the letter" goes to the letter's recipient (`recipient: lena`).
        """
        for p in cap.parameters:
            if p.name in binding or p.is_value:
                continue
            for value in list(binding.values()):
                named = self.attributes.get(value, {})
                for key in (p.name, p.type):
                    target = named.get(key, "").lower().replace(" ", "_")
                    if target and self.is_type(target, p.type):
                        binding[p.name] = target
                        break
                if p.name in binding:
                    break

    def _here(self, cap: Capability, binding: dict[str, str], turn: _Turn) -> dict[str, str]:
        """Fill a place parameter the words leave open with where a clause took the robot.

        "head up to room 305 and take the sign off the door" is room 305's door. Returns the
        parameters it filled.
        """
        place = turn.named_place
        filled: dict[str, str] = {}
        if place is None:
            return filled
        roles = self.vocab.roles.get(cap.name)
        for p in cap.parameters:
            if p.name in binding or p.is_value or not self.is_type(place, p.type):
                continue
            at_robot = any(a.predicate == self.vocab.robot_at and a.args == (p.name,)
                           for a in cap.preconditions)
            if at_robot or (roles is not None and roles.move == p.name):
                binding[p.name] = filled[p.name] = place
        return filled

    def _record(self, reading: Reading, stages: list[tuple[Literal, ...]], parse: Parse,
                turn: _Turn) -> None:
        cap = self.domain.capability(reading.capability)
        assert cap is not None
        used = {p.name for p in cap.pddl_parameters()}
        fixed = {k: v for k, v in reading.values.items() if k not in used}
        if fixed:
            turn.values.setdefault(cap.name, {}).update(fixed)
        roles = self.vocab.roles.get(cap.name)
        if roles is not None and roles.put and roles.put[0] in reading.objects and \
                turn.stages and turn.stages[-1].taken and set(turn.stages[-1].taken) <= set(
                    reading.objects[roles.put[0]]):
            turn.stages.pop()
        for stage in stages:
            taken = reading.objects.get(roles.take, ()) if roles is not None and roles.take \
                else ()
            turn.stages.append(_Stage(stage, parse.clause.source(parse.start, parse.end),
                                      tuple(taken)))
            for lit in stage:
                if lit.positive:
                    turn.facts.add(lit.atom)
                else:
                    turn.facts.discard(lit.atom)
        # Everyone named on the way is someone "him" or "her" can mean next ("the parcel for
        # Tom ... deliver it to him"), before the objects the capability took.
        for mention in parse.mentions:
            for inner in (mention.relation, *mention.members):
                if inner is not None and len(inner.candidates) == 1:
                    self._remember(inner.candidates[0], turn)
            for owner in mention.possessor:
                self._remember(owner, turn)
                turn.owners.append(owner)
        for name, mention in reading.mentions.items():
            objects = reading.objects[name]
            if mention.pronoun in ("", "it", "them", "person"):
                if len(objects) > 1:
                    turn.recent_set = objects
                for obj in objects:
                    if obj in turn.recent:
                        turn.recent.remove(obj)
                    turn.recent.append(obj)
            if mention.pronoun == "":
                if len(objects) == 1:
                    turn.bindings[mention.text] = objects[0]
                else:
                    for obj in objects:
                        turn.bindings[f"{mention.text} ({obj})"] = obj
            if not self._is_thing(cap, name):
                turn.place = objects[0]
                turn.named_place = objects[0]
        # Where the robot is after this clause.
        binding = {n: o[0] for n, o in reading.objects.items()}
        self._infer(cap, binding, turn)
        moved = next((lit.atom.args[0] for stage in stages for lit in stage if lit.positive
                      and lit.atom.predicate == self.vocab.robot_at), None)
        if moved is None:
            for atom in cap.preconditions:
                if atom.predicate == self.vocab.robot_at and atom.args and \
                        atom.args[0] in binding:
                    moved = binding[atom.args[0]]
        if moved is not None:
            if turn.location is not None and self.vocab.robot_at:
                turn.facts.discard(Atom(self.vocab.robot_at, (turn.location,)))
                turn.facts.add(Atom(self.vocab.robot_at, (moved,)))
            turn.location = moved
            turn.place = turn.place or moved
            turn.named_place = moved
        turn.previous = reading

    @staticmethod
    def _remember(name: str, turn: _Turn) -> None:
        if name in turn.recent:
            turn.recent.remove(name)
        turn.recent.append(name)

    def _is_thing(self, cap: Capability, param: str) -> bool:
        """True for a parameter naming a thing handled, not a place or a person."""
        roles = self.vocab.roles.get(cap.name)
        if roles is None:
            return True
        if roles.move == param or (roles.put and roles.put[1] == param):
            return False
        return not any(a.predicate == self.vocab.robot_at and param in a.args
                       for a in cap.preconditions)

    def _note_bindings(self, mention: Mention | None, turn: _Turn) -> None:
        if mention is None or mention.pronoun or not mention.candidates:
            return
        if len(mention.candidates) == 1:
            turn.bindings[mention.text] = mention.candidates[0]
            if mention.candidates[0] not in turn.recent:
                turn.recent.append(mention.candidates[0])
        else:
            turn.recent_set = mention.candidates

    def _explain_reading(self, reading: Reading, text: str, parse: Parse, turn: _Turn) -> None:
        verb = " ".join(parse.words[i] for i in reading.verb) or "(the previous verb)"
        how = f"{reading.template.source} {reading.template.text!r}"
        args = ", ".join(f"{k}={'+'.join(v)}" for k, v in reading.objects.items())
        vals = ", ".join(f"{k}={v}" for k, v in reading.values.items())
        inner = ", ".join(x for x in (args, vals) if x)
        turn.explanation.append(f"{text!r}: {verb!r} -> {reading.capability}({inner}) by {how}"
                                f" (score {reading.score:.1f})")
        for name, mention in reading.mentions.items():
            if mention.pronoun == "":
                turn.explanation.append(f"  {mention.text!r} -> {'+'.join(reading.objects[name])}")
            else:
                turn.explanation.append(f"  {mention.pronoun!r} -> "
                                        f"{'+'.join(reading.objects[name])}")
        if reading.unknown:
            turn.explanation.append(f"  not understood: {', '.join(reading.unknown)}")


def _snapshot(turn: _Turn) -> dict[str, object]:
    """A copy of what interpreting a clause may change."""
    return {"facts": set(turn.facts), "location": turn.location, "recent": list(turn.recent),
            "recent_set": turn.recent_set, "place": turn.place, "stages": list(turn.stages),
            "bindings": dict(turn.bindings),
            "values": {k: dict(v) for k, v in turn.values.items()},
            "ambiguous": list(turn.ambiguous), "unknown": list(turn.unknown),
            "problems": list(turn.problems), "explanation": list(turn.explanation),
            "previous": turn.previous, "nearby": turn.nearby, "named_place": turn.named_place,
            "owners": list(turn.owners)}


def _restore(turn: _Turn, state: dict[str, object]) -> None:
    """Put back what `_snapshot` copied (copying again: the snapshot stays as it was)."""
    for key, value in state.items():
        if isinstance(value, (list, set)):
            value = type(value)(value)
        elif isinstance(value, dict):
            value = {k: dict(v) if isinstance(v, dict) else v for k, v in value.items()}
        setattr(turn, key, value)


def _failed(before: dict[str, object], turn: _Turn) -> bool:
    """True when the clause just read left words, problems or questions."""
    return any(len(getattr(turn, key)) > len(before[key])  # type: ignore[arg-type]
               for key in ("unknown", "problems", "ambiguous"))


def _forms(word: str) -> frozenset[str]:
    from lingua_pddl.goals.words import base_forms

    return base_forms(word)


def interpret_request(text: str, domain: Domain, world: World,
                      context: DialogueContext | None = None) -> GoalSpec:
    """Interpret `text` for a domain and world with the rules interpreter."""
    return RulesInterpreter(domain, world).interpret(text, context or DialogueContext(world=world))
