# SPDX-License-Identifier: MIT
"""The default interpreter: rules, no model, no network, driven by the domain's vocabulary.

Reading an instruction is a chain of steps, each a value in and a value out:

1. clauses (clauses.py): the text split into clauses in the order they are to be done;
2. readings (readings.py, conditions.py): for each clause, every reading the domain's
   vocabulary offers for its verb, scored (or the condition it states);
3. references (references.py): which objects its mentions mean, from the world and the turn;
4. stages (stages.py): the goal facts the best reading asks for.

Each clause takes the `Turn` (turn.py: what the instruction has established so far) and gives a
new one; a reading that does not work out (two clauses that were one request, one that is two
requests said without "and") is dropped and the turn before it kept. The goal of a capability
reading is what the capability makes true about the objects the words name, so the planner,
not the interpreter, chooses the steps and inserts the prerequisites.
"""

from __future__ import annotations

import dataclasses
import itertools
from collections import OrderedDict
from collections.abc import Mapping

from lingua_pddl.constraints import Constraints, StepPattern
from lingua_pddl.domain import ROOT_TYPE, VALUE_TYPES, Domain
from lingua_pddl.facts import Atom, Literal
from lingua_pddl.goals import references
from lingua_pddl.goals.clauses import (
    Clause,
    borrow_object,
    merge,
    split_at,
    split_instruction,
    starts_with,
    strip_edges,
    strip_span,
)
from lingua_pddl.goals.conditions import (
    Condition,
    condition_literals,
    find_condition,
    negate,
    unexplained,
)
from lingua_pddl.goals.context import DialogueContext
from lingua_pddl.goals.lexicon import (
    AGAIN,
    COPULAS,
    FUNCTION_WORDS,
    KEEPING_VERBS,
    PARTICLES,
    POSTURES,
    PREPOSITIONS_GOAL,
    PROHIBITED_PLACES,
    PROHIBITION_OPENERS,
    REPEAT_VERBS,
    STOP_WORDS,
)
from lingua_pddl.goals.mentions import Mention, Relations, find_mentions
from lingua_pddl.goals.quantities import find_quantities
from lingua_pddl.goals.readings import (
    ABSORBED,
    UNUSED,
    Parse,
    Reading,
    Resolve,
    choose_objects,
    match_verbs,
    rank,
    read_capability,
    verb_stems,
)
from lingua_pddl.goals.scene import Scene
from lingua_pddl.goals.spec import Ambiguity, GoalSpec, GoalStatus
from lingua_pddl.goals.spelling import Speller
from lingua_pddl.goals.stages import (
    explain_reading,
    goal_effects,
    goal_stages,
    infer,
    note_bindings,
    record_stages,
)
from lingua_pddl.goals.turn import Draft, Stage, Turn
from lingua_pddl.goals.vocabulary import DESCRIPTION, MOVE, PUT, Template, VerbEntry
from lingua_pddl.goals.words import base_forms, is_plural, tokenize, words_of
from lingua_pddl.world import World

# A verb right after one of these is not a new request ("to wait", "the pick", "not stop").
_NO_CUT_AFTER = FUNCTION_WORDS | PREPOSITIONS_GOAL | {"not", "please", "then", "and"}
# Verbs after a subject that make a clause a statement, not a request.
_TELLING_VERBS = frozenset({"is", "are", "was", "were", "has", "have", "had", "keeps", "keep",
                            "seems", "looks", "would", "will", "can", "could", "wants",
                            "needs", "just", "still", "already", "left"})
# What a subordinate clause may say before its act: "once you have served ...".
_AUXILIARIES = tuple(tuple(p.split()) for p in (
    "are done with", "are done", "have done", "have finished", "are finished", "are through with",
    "are through", "have", "has", "are", "is", "had", "finished", "done"))
# Verbs that leave what the robot holds where it is ("drop it", "put it down").
_PUT_DOWN = frozenset({"drop", "release", "deposit", "unload", "leave"})
# Verbs of waiting somewhere until something happens ("wait at the bar until ...").
_WAITING = frozenset({"wait", "stay", "remain", "hang", "sit", "stand", "linger", "idle",
                      "hover", "park"})
# Scenes kept by a RulesInterpreter: one per domain and world a conversation is on.
_SCENES = 4


class RulesInterpreter:
    """The rules as an `Interpreter`: it keeps a Scene per domain and world it has read for.

    A conversation reads instruction after instruction on one domain and the same objects
    (plans and observations change the facts), so the object index is built once for them.
    """

    name = "rules"

    def __init__(self) -> None:
        self._scenes: OrderedDict[tuple[int, int], tuple[Domain, World, RulesReader]] = \
            OrderedDict()

    def reader(self, domain: Domain, world: World) -> RulesReader:
        """The reader for this domain and world (built on first use, then kept)."""
        # A scene depends on the world's objects, not its facts (a turn reads those from the
        # context): a conversation's worlds, fact after fact, share one.
        key = (id(domain), id(world.objects))
        found = self._scenes.get(key)
        if found is not None and found[0] is domain and found[1].objects is world.objects:
            self._scenes.move_to_end(key)
            return found[2]
        reader = RulesReader(domain, world)
        self._scenes[key] = (domain, world, reader)
        while len(self._scenes) > _SCENES:
            self._scenes.popitem(last=False)
        return reader

    def interpret(self, text: str, domain: Domain, world: World,
                  context: DialogueContext | None = None, *,
                  deadline: float | None = None) -> GoalSpec:
        """Interpret one instruction for a domain and world (see the module docstring).

        `deadline` is not needed: the rules take about a millisecond.

        Returns:
            A GoalSpec: planned stages, or ambiguous / not_understood / stop with a reason.
        """
        del deadline
        spec = self.reader(domain, world).read(text, context or DialogueContext(world=world))
        return dataclasses.replace(spec, interpreter=self.name)


class RulesReader:
    """Reads instructions for one domain and world (its Scene); see the module docstring."""

    def __init__(self, domain: Domain, world: World) -> None:
        self.scene = Scene(domain, world)
        self._pools: dict[str, frozenset[str]] = {}  # type -> the objects of it
        self._speller: Speller | None = None  # built the first time a word is unknown

    def robot_location(self, world: World) -> str | None:
        """Where the robot is in `world`, or None when the domain does not say."""
        return self.scene.robot_location(world.facts)

    # -- interpretation ---------------------------------------------------------------------

    def read(self, text: str, context: DialogueContext | None = None) -> GoalSpec:
        """Interpret one instruction.

        A reading that leaves mistyped words unknown is read again with them corrected
        (spelling.py), and kept only when it then understands every word.

        Returns:
            A GoalSpec: planned stages, or ambiguous / not_understood / stop with a reason.
        """
        spec = self._read(text, context)
        better: tuple[GoalStatus, ...]
        if spec.status is GoalStatus.NOT_UNDERSTOOD and spec.unknown:
            unknown, better = list(spec.unknown), (GoalStatus.PLANNED, GoalStatus.AMBIGUOUS)
        elif spec.status is GoalStatus.AMBIGUOUS:
            # "mix the baguete dough": a descriptor nothing matched left two doughs
            unknown = [t.word for t in tokenize(text) if t.kind == "word" and len(t.word) >= 6
                       and t.word not in FUNCTION_WORDS]
            better = (GoalStatus.PLANNED,)
        else:
            return spec
        if self._speller is None:
            self._speller = Speller(self.scene.known_words())
        fixes = self._speller.corrections(unknown)
        if not fixes:
            return spec
        again = self._read(text, context, fixes)
        if again.status not in better:
            return spec
        read_as = tuple(f"{typed!r} read as {meant!r}" for typed, meant in fixes.items())
        return dataclasses.replace(again, explanation=(*read_as, *again.explanation))

    def _read(self, text: str, context: DialogueContext | None,
              respell: Mapping[str, str] | None = None) -> GoalSpec:
        context = context or DialogueContext(world=self.scene.world)
        clauses = split_instruction(text, self.scene.vocab.is_verb, self.scene.joined,
                                    respell)
        if not clauses:
            return GoalSpec(status=GoalStatus.NOT_UNDERSTOOD, reason="the instruction is empty")
        turn = self._forward_pronoun(clauses, self.first_turn(context))
        pending: tuple[Literal, ...] = ()  # what must still hold when the next stage is reached
        waiting: tuple[Literal, ...] = ()  # what must not happen until the next stage is reached
        kept = False  # the pending facts are kept ("keep ... until"), not only reached
        waiting_text = ""
        k = 0
        while k < len(clauses):
            clause = clauses[k]
            start, end = strip_edges(clause.words, 0, len(clause.words))
            if start < end and (clause.words[start] in KEEPING_VERBS or clause.prohibition or
                                starts_with(clause.words, start, PROHIBITION_OPENERS)):
                end = strip_span(clause.words, start, end)  # "... off the whole way"
            k += 1
            if start >= end:
                continue
            if self._is_stop(clause.words, start, end) and not self._names_objects(
                    clause, start, end, turn):
                return GoalSpec(status=GoalStatus.STOP, reason="stop requested",
                                explanation=(f"{clause.source(start, end)!r}: stop",))
            if clause.accompanying and turn.stages:
                turn = self._accompanying(clause, start, end, turn)
                continue
            if clause.until and not waiting:
                banned = self._prohibition(clause, start, end, turn)
                if banned is not None:
                    # "don't come back to the dock until you've scanned ...": not before then
                    waiting = tuple(lit for lit in banned.constraints.never
                                    if lit not in turn.constraints.never)
                    turn = dataclasses.replace(banned, constraints=turn.constraints)
                    waiting_text = clause.source(start, end)
                    if waiting:
                        continue
            if clause.until:
                held = self._holding(clause, start, end, turn)
                if held is not None:
                    turn, pending = held
                    kept = clause.words[start] in ("keep", "leave", "hold")
                    continue
            before = len(turn.stages)
            turn, k = self._step(clause, start, end, turn, clauses, k)
            if pending and len(turn.stages) > before:
                # "keep the arm folded until you're in the bedroom": both hold together there;
                # "keep the beacon on until you switch it off" ends with the stage.
                first = turn.stages[before]
                held_too = [lit for lit in pending if Literal(lit.atom, not lit.positive)
                            not in first.literals]
                joined = dataclasses.replace(first, literals=tuple(dict.fromkeys(
                    (*first.literals, *held_too))))
                turn = dataclasses.replace(turn, stages=(*turn.stages[:before], joined,
                                                         *turn.stages[before + 1:]))
                if kept and held_too:
                    # ... and it is never changed on the way there
                    turn = dataclasses.replace(turn, constraints=turn.constraints.merged(
                        Constraints(until=tuple((lit, before + 1)
                                                for lit in negate(held_too)))))
                pending = ()
            if waiting and len(turn.stages) > before:
                turn = self._after_until(turn, waiting, waiting_text)
                waiting = ()
        if waiting:  # nothing said when it may happen: never
            turn = dataclasses.replace(turn, constraints=turn.constraints.merged(
                Constraints(never=waiting)))
        return self._result(turn)

    def _forward_pronoun(self, clauses: list[Clause], turn: Turn) -> Turn:
        """The turn whose "it" is what the main clause names, when a fronted clause says "it".

        "After you've hoovered it, move the white saloon to bay 3": nothing was named before,
        so "it" is the white saloon.
        """
        if len(clauses) < 2 or turn.recent or not clauses[0].tokens or not clauses[1].tokens:
            return turn
        said_later = clauses[0].tokens[0].start > clauses[1].tokens[0].start
        if not (clauses[0].subordinate or said_later):
            return turn
        # "Before you measure Priya, tell her ...", "tell Anna ... after you've handed her
        # the lantern": a person named in the other clause
        person = any(w in ("her", "him", "his") for w in clauses[0].words)
        if not person and not any(w in ("it", "them") for w in clauses[0].words):
            return turn
        main = clauses[1]
        start, end = strip_edges(main.words, 0, len(main.words))
        if start >= end:
            return turn
        named = [m for m in self._parse(main, start, end, turn.draft()).mentions
                 if m.candidates and not m.pronoun and (not person or not any(
                     self.scene.is_thing_or_place(c) for c in m.candidates))]
        if not named or len(named[0].candidates) != 1:
            return turn
        return dataclasses.replace(turn, recent=(named[0].candidates[0],))

    def _after_until(self, turn: Turn, waiting: tuple[Literal, ...], text: str) -> Turn:
        """The turn after "don't X until Y": X is not done before Y is reached, then it is."""
        reached = len(turn.stages)
        draft = turn.draft()
        draft.constraints = draft.constraints.merged(Constraints(until=tuple(
            (lit, reached) for lit in waiting)))
        _add_stage(draft, list(waiting), text, self.scene.vocab.robot_at or "")
        draft.explanation.append(f"{text!r}: not until stage {reached} is reached, then "
                                 f"done -> {', '.join(map(str, waiting))}")
        return draft.done()

    def _step(self, clause: Clause, start: int, end: int, turn: Turn, clauses: list[Clause],
              k: int) -> tuple[Turn, int]:
        """The turn after one clause, and the index of the clause to read next.

        The next clause is read too when the two are one request.
        """
        again = any(starts_with(clause.words, i, AGAIN) for i in range(len(clause.words)))
        if self._repeats_all(clause.words, start, end):
            return self._repeat(turn, clause.source(start, end)), k
        banned = self._prohibition(clause, start, end, turn)
        if banned is not None:
            return banned, k
        start = self._after_auxiliaries(clause, start, end)
        if clause.subordinate and start > 0 and clause.words[start - 1] in ("you", "we") and \
                clause.words[start] in COPULAS:
            start -= 1  # "(until) you are in the bedroom": the robot is the subject
        clause, start, end = _let_go(clause, start, end)
        read = self.read_clause(clause, start, end, turn, again=again)
        if read.failed_since(turn) and k < len(clauses):
            # "check and record the temperature": the lone verb's object is the next one's
            lent = borrow_object(clause, clauses[k], self.scene.vocab.is_verb)
            if lent is not None:
                both = self.read_clause(lent, 0, len(lent.words), turn, again=again)
                if not both.failed_since(turn):
                    return both, k
        if read.failed_since(turn) and k < len(clauses):
            # "phone Mr. Okafor and tell him ...": the clause was half of one request.
            merged = merge(clause, clauses[k])
            if merged is not None:
                both = self.read_clause(merged, *strip_edges(merged.words, 0, len(
                    merged.words)), turn)
                if not both.failed_since(turn):
                    return both, k + 1
        if read.failed_since(turn) and turn.previous is not None and start + 1 < end and \
                clause.words[start] in ("do", "does"):
            # "vacuum lanes 1 and 2, then do the rest": "do" stands for the verb said before
            done = self.read_clause(clause, start + 1, end, turn, again=again)
            if not done.failed_since(turn) and done.previous is not None and \
                    done.previous.template == turn.previous.template:
                return done, k
        if read.failed_since(turn):
            split = self._split_in_two(clause, start, end, turn)
            if split is not None:
                return split, k
            needed = self._needed_act(clause, start, end) or self._goes(clause, start, end)
            if needed is not None:
                act = self.read_clause(needed, 0, len(needed.words), turn, again=again)
                if not act.failed_since(turn):
                    return act, k
            words = clause.words
            for a in range(start + 3, end - 3):
                # "the oak logs go to pit 1, and the rest goes to the main one"
                first = self._goes(clause, start, a - (words[a - 1] == ",")) \
                    if words[a] == "and" else None
                second = self._goes(clause, a + 1, end) if first is not None else None
                if first is None or second is None:
                    continue
                one = self.read_clause(first, 0, len(first.words), turn)
                both = self.read_clause(second, 0, len(second.words), one)
                if not one.failed_since(turn) and not both.failed_since(turn):
                    return both, k
            if (k < len(clauses) or turn.stages or turn.constraints) and \
                    not clause.subordinate and self._is_statement(clause, start, end, turn):
                # (what "until" or "once" waits for is a state to reach, never context)
                return self._statement(clause, start, end, turn), k
        return read, k

    def _after_auxiliaries(self, clause: Clause, start: int, end: int) -> int:
        """Where a subordinate clause's act begins.

        "(once you) have served the cola", "(when you) are done clearing table 3".
        """
        if not clause.subordinate:
            return start
        words = clause.words
        n = starts_with(words, start, _AUXILIARIES)
        if n and start + n < end and self.scene.vocab.is_verb(words[start + n]) and \
                words[start + n] not in POSTURES:  # ("you're standing at hive 2": where)
            return start + n
        return start

    def _accompanying(self, clause: Clause, start: int, end: int, turn: Turn) -> Turn:
        """The turn after a state said with the request before it.

        "park in the store room with your arm out": the arm is out when the robot is there
        (the state joins the last stage).
        """
        draft = turn.draft()
        draft.holding = True
        self._clause(clause, start, end, draft)
        draft.holding = False
        found = tuple(draft.pending)
        draft.pending.clear()
        if found:
            draft.explanation.append(f"{clause.source(start, end)!r}: holds with the stage "
                                     f"before ({', '.join(map(str, found))})")
        done = draft.done()
        if found and done.stages:
            last = done.stages[-1]
            joined = dataclasses.replace(last, literals=tuple(dict.fromkeys(
                (*last.literals, *found))))
            done = dataclasses.replace(done, stages=(*done.stages[:-1], joined))
        return done

    def _holding(self, clause: Clause, start: int, end: int, turn: Turn
                 ) -> tuple[Turn, tuple[Literal, ...]] | None:
        """What holds until the next clause, and the turn after it.

        "keep the hoist up (until ...)", "wait at the bar (until ...)". None when the clause
        is no such thing (it is read as a request).
        """
        words = clause.words
        draft = turn.draft()
        if words[start] in ("keep", "leave", "hold"):
            draft.holding = True
            self._clause(clause, start, end, draft)
            draft.holding = False
            found = tuple(draft.pending)
            draft.pending.clear()
            return draft.done(), found
        if words[start] not in _WAITING:
            return None
        # "wait at the bar until ...": where the robot waits, if it says so.
        text = clause.source(start, end)
        parse = self._parse(clause, start + 1, end, draft)
        place: list[Literal] = []
        if parse.mentions:
            reading = self._move_reading(parse, draft)
            if reading is None:
                draft.problems.append(f"{text!r}: nothing takes the robot there")
                return draft.done(), ()
            stages = goal_stages(self.scene, reading, draft)
            place = [lit for stage in stages or () for lit in stage]
        draft.explanation.append(f"{text!r}: holds until the next clause "
                                 f"({', '.join(map(str, place)) or 'waiting'})")
        return draft.done(), tuple(place)

    def read_clause(self, clause: Clause, start: int, end: int, turn: Turn, *,
                    again: bool = False) -> Turn:
        """The turn after reading words start..end of one clause (`turn` is not changed).

        `again`: the clause says its request once more ("wave again").
        """
        draft = turn.draft()
        draft.repeating = again
        self._clause(clause, start, end, draft)
        draft.repeating = False
        return draft.done()

    def _repeats_all(self, words: list[str], start: int, end: int) -> bool:
        """True for a clause that only says to do it all again ("and then do it again")."""
        said = [w for w in words[start:end] if w not in FUNCTION_WORDS or w == "do"]
        rest = [w for w in said if w not in REPEAT_VERBS and w not in ("same", "thing")]
        return bool(said) and not rest and (
            said[0] in REPEAT_VERBS or "again" in words[start:end]) and (
            "again" in words or said[0] in ("repeat", "redo"))

    def _repeat(self, turn: Turn, text: str) -> Turn:
        """The instruction's stages so far, said again ("turn it on and off, then again")."""
        if not turn.stages:
            draft = turn.draft()
            draft.problems.append(f"{text!r}: nothing said before to do again")
            return draft.done()
        copies = tuple(dataclasses.replace(s, repeat=True) for s in turn.stages)
        line = f"{text!r}: the {len(copies)} stage(s) before, again"
        return dataclasses.replace(turn, stages=(*turn.stages, *copies),
                                   explanation=(*turn.explanation, line))

    def _prohibition(self, clause: Clause, start: int, end: int, turn: Turn) -> Turn | None:
        """The turn after a clause that says what not to do; None when it says no such thing.

        "don't pick up the bottle", "never unplug the reefers", "... without raising the
        tray", "stay away from stack A": the clause is read as a request, and what it would
        make true (or false) becomes a `never` constraint instead of a goal stage. A mention
        that fits several objects forbids every one of them; words it leaves unread make the
        instruction `not_understood`, never a plan that drops the prohibition.
        """
        words = clause.words
        if words[start] == "leave" and words[end - 1] in ("alone", "be") and end - start > 2:
            # "leave the blinds alone": no step does anything with them
            draft = turn.draft()
            self._forbid_use(clause, start + 1, end - 1, draft)
            return draft.done()
        n = starts_with(words, start, PROHIBITION_OPENERS)
        if not n and not clause.prohibition:
            return None
        opener = tuple(words[start:start + n])
        body = start + n
        while body < end and words[body] in ("ever", "please", "to", "you", ","):
            body += 1
        if body >= end:
            return None
        while end - 1 > body and words[end - 1] in ("anywhere", "ever", "again"):
            end -= 1  # "don't tow it anywhere": whatever the place
        is_verb = self.scene.vocab.is_verb
        if opener == ("not",) and not is_verb(words[body]):
            return None  # "not the red one": a correction, read with the rest of the clause
        draft = turn.draft()
        draft.forbidding = True
        if words[body] in ("use", "using") and body + 1 < end:
            self._forbid_use(clause, body + 1, end, draft)
        elif opener in PROHIBITED_PLACES and not (words[body].endswith("ing") and
                                                  is_verb(words[body])):
            self._keep_away(clause, body, end, draft)
        elif not (words[body] in _DEPART and self._stay(clause, body + 1, end, draft)):
            self._clause(clause, body, end, draft)
        draft.forbidding = False
        return draft.done()

    def _forbid_use(self, clause: Clause, start: int, end: int, turn: Draft) -> None:
        """No step that uses what is named ("without using washer 2", "don't use the lift").

        An object: no step with it as an argument; a word no object has: no step of the
        capabilities whose name or tags have it (`ride_lift`, `call_lift` for "the lift").
        """
        parse = self._parse(clause, start, end, turn)
        text = clause.source(start, end)
        capabilities = self.scene.domain.capabilities

        def named_for(word: str) -> list[StepPattern]:
            forms = base_forms(word)
            return [StepPattern(cap.name) for cap in capabilities
                    if forms & {f for w in (*words_of(cap.name), *cap.tags)
                                for f in base_forms(w)}]

        # "the lift" when no object is called that (only "lift lobby 1"): the lift's acts
        named = [m for m in parse.mentions if m.candidates and not m.pronoun and (
            self.scene.index.exact(m.words) or not all(named_for(w) for w in m.words))]
        covered = {i for m in named for i in range(m.start, m.end)}
        rest = [w for i, w in enumerate(parse.words[start:end], start)
                if i not in covered and w not in FUNCTION_WORDS and w not in (",", "and")]
        patterns: list[StepPattern] = []
        for mention in named:
            for obj in mention.candidates:
                patterns += [StepPattern(cap.name, ((p.name, obj),))
                             for cap in capabilities for p in cap.parameters
                             if not p.is_value and self.scene.is_type(obj, p.type)]
        for word in rest:
            found = named_for(word)
            if not found:
                turn.unknown.append(word)
            patterns += found
        if not patterns:
            turn.problems.append(f"no step uses {text!r}")
            return
        turn.avoid(patterns, text, "not to be used")

    def _keep_away(self, clause: Clause, start: int, end: int, turn: Draft) -> None:
        """Never go to the places named ("stay away from stack A")."""
        text = clause.source(start, end)
        parse = self._parse(clause, start, end, turn)
        there = self._arrival(parse, turn)
        if there is None:
            there = self._places_of(parse, turn) or None
        if there is None:
            turn.problems.append(f"nothing takes the robot to {text!r}")
        elif there:
            turn.forbid(there, text)

    def _places_of(self, parse: Parse, turn: Draft) -> list[Literal]:
        """Being at the places a world fact ties to the one thing named.

        "stay off level 2": the bays `on_level(bay, level_2)`, when what is named is no place
        the robot goes to. Empty when it is one, or nothing ties places to it.
        """
        at, place = self.scene.vocab.robot_at, self.scene.place_type
        named = [m for m in parse.mentions if m.candidates and not m.pronoun]
        if at is None or place is None or len(named) != 1 or any(
                self.scene.is_type(c, place) for c in named[0].candidates):
            return []
        relations = Relations.of(turn.facts, self.scene.types)
        return [Literal(Atom(at, (p,))) for p in relations.related(
            sorted(self._of_type(place)), named[0].candidates)]

    def _arrival(self, parse: Parse, turn: Draft) -> list[Literal] | None:
        """What going to every place a clause names makes true or false (None: no move)."""
        best = self._move_reading(parse, turn)
        if best is None:
            return None
        best.every.update(best.objects)
        choose_objects(best, lambda objects: objects)
        best.ambiguous.clear()
        return [lit for stage in goal_stages(self.scene, best, turn) or () for lit in stage]

    def _stay(self, clause: Clause, start: int, end: int, turn: Draft) -> bool:
        """Never be away from the one place named ("don't leave the front desk").

        False when what follows the verb is not a place alone ("don't leave the cup there").
        """
        parse = self._parse(clause, start, end, turn)
        said = [m for m in parse.mentions if m.candidates or m.pronoun]
        place = self.scene.place_type
        if len(said) != 1 or place is None or said[0].pronoun or not all(
                self.scene.is_type(c, place) for c in said[0].candidates) or any(
                w not in FUNCTION_WORDS for i, w in enumerate(parse.words[start:end], start)
                if not said[0].start <= i < said[0].end):
            return False
        there = [lit for lit in self._arrival(parse, turn) or () if lit.positive]
        if not there:
            return False
        turn.forbid(negate(there), clause.source(start - 1, end))
        return True

    def _move_reading(self, parse: Parse, turn: Draft) -> Reading | None:
        """The best reading of a clause's mentions as where the robot is to go.

        None when no capability that moves the robot takes it there.
        """

        def resolve(mention: Mention, type_name: str) -> tuple[str, ...]:
            return references.resolve(self.scene, mention, type_name, turn)

        readings = []
        for template in self.scene.vocab.templates:
            if template.role != MOVE:
                continue
            entry = VerbEntry((), template, template.weight, True)
            reading = read_capability(parse, entry, (), self.scene.domain, self.scene.vocab,
                                      resolve)
            if reading is not None and reading.objects and reading.valid:
                readings.append(reading)
        return rank(readings)[0] if readings else None

    def _split_in_two(self, clause: Clause, start: int, end: int, turn: Turn) -> Turn | None:
        """A failed clause read as two requests said without "and", cut before a verb.

        "go to the table pick up the bottle" is two requests. The cut is kept only when both
        halves read without leftover words or questions; None when no cut does.
        """
        words = clause.words
        for i in range(start + 2, end - 1):
            if not self.scene.vocab.is_verb(words[i]) or words[i - 1] in _NO_CUT_AFTER or (
                    words[i].endswith("ing") and words[i] not in self.scene.vocab.verbs):
                continue  # ("get a fire going": no request starts with "going")
            first, second = split_at(clause, i)
            after_first = self.read_clause(first, start, i, turn)
            if after_first.failed_since(turn):
                continue
            after_both = self.read_clause(second, 0, end - i, after_first)
            if not after_both.failed_since(turn):
                return after_both
        return None

    def _needed_act(self, clause: Clause, start: int, end: int) -> Clause | None:
        """"Lane 4 needs a fresh oiling" as "oil lane 4"; None when it is no such thing.

        What something needs (could do with, is due for) said as the noun of a capability's
        verb: the request is that verb, its object what needs it, and the words between
        ("a 4 cm hem", "a ten-minute steam") what they say.
        """
        words = clause.words
        at = next(((i, n) for i in range(start + 1, end) if (n := starts_with(
            words, i, _NEEDS))), None)
        if at is None:
            return None
        i, n = at
        if i + n >= end or words[i + n] in ("to", "you", "it", "them"):
            return None  # "the cup needs to go ...": a verb of its own
        for q in range(i + n, min(end, i + n + 5)):
            stems = [stem for stem in verb_stems(words[q]) if any(
                entry.words == (stem,) for entry in self.scene.vocab.entries(stem))]
            if not stems:
                continue
            tokens = clause.tokens
            verb = dataclasses.replace(tokens[q], word=stems[0])
            between = [t for t in tokens[i + n:q] if t.word not in _NEED_FILLERS]
            return Clause((verb, *tokens[start:i], *between, *tokens[q + 1:end]), clause.text,
                          clause.sequenced)
        return None

    def _goes(self, clause: Clause, start: int, end: int) -> Clause | None:
        """"the oak logs go to the lakeside pit" as "put the oak logs in the lakeside pit".

        Where things go (can go, belong), said of them: a request to put them there.
        """
        words = clause.words
        g = next((i for i in range(start + 1, end - 2) if words[i] in _GOES), None)
        if g is None:
            return None
        k = g + 1
        while k < end and words[k] in ("over", "back", "across", "straight", "right"):
            k += 1
        if k >= end - 1 or words[k] not in ("to", "in", "into", "on", "onto", "at", "by"):
            return None
        subject = g
        while subject > start and words[subject - 1] in _GOES_BEFORE:
            subject -= 1
        if subject == start:
            return None
        tokens = clause.tokens
        verb = dataclasses.replace(tokens[g], word="put")
        return Clause((verb, *tokens[start:subject], *tokens[k:end]), clause.text,
                      clause.sequenced)

    def _statement(self, clause: Clause, start: int, end: int, turn: Turn) -> Turn:
        """A clause that tells something: context for what follows, no goal.

        "The projector in room 2 is still running, switch it off": what the user tells says
        what "it" is; it asks for nothing itself.
        """
        draft = turn.draft()
        parse = self._parse(clause, start, end, draft)
        for mention in parse.mentions:
            if len(mention.candidates) == 1:
                draft.remember(mention.candidates[0])
            elif mention.candidates and not mention.pronoun and (
                    mention.every or (mention.words and is_plural(mention.words[-1]))):
                draft.recent_set = mention.candidates  # "The skimmers are full. Empty them."
        draft.explanation.append(f"{clause.source(start, end)!r}: a statement (context for "
                                 "what follows, no goal)")
        return draft.done()

    def _is_statement(self, clause: Clause, start: int, end: int, turn: Turn) -> bool:
        """True for a clause that tells something ("Gate 12 has finished boarding").

        It opens with a noun phrase, then a verb that is no imperative; or with "I", "it",
        "that" or "there" and a copula ("I'm feeling much better now", "it's cold in here").
        """
        words = clause.words
        scene = self.scene
        if words[start] in ("i", "we", "it", "that", "there", "this") and start + 1 < end and \
                words[start + 1] in _TELLING_VERBS | {"am", "feel", "think", "guess", "hope"}:
            return True
        if scene.vocab.is_verb(words[start]) and not scene.index.exact(words[start:start + 1]):
            return False
        parse = self._parse(clause, start, end, turn.draft())
        first = next((m for m in parse.mentions if not m.pronoun), None)
        if first is None or first.start != start or first.end >= end:
            return False
        nxt = words[first.end]
        if nxt in ("can", "could", "should", "must", "will", "would", "needs", "need") and \
                first.end + 1 < end and (scene.vocab.is_verb(words[first.end + 1]) or
                                         words[first.end + 1] in _GOES_BEFORE):
            return False  # "the rest can all go over to basin 2": a request, said of them
        return nxt in _TELLING_VERBS or (nxt.endswith(("s", "ed", "ing")) and nxt not in (
            "is", "as", "its", "this", "us"))

    def first_turn(self, context: DialogueContext) -> Turn:
        """The turn an instruction starts from: the context's world and what it mentioned."""
        scene = self.scene
        location = scene.robot_location(context.world.facts)
        # "there" in a new turn: the place named last in the conversation.
        place = next((m for m in reversed(context.mentioned) if scene.place_type is not None
                      and scene.is_type(m, scene.place_type)), None)
        return Turn(context=context, facts=frozenset(context.world.facts), location=location,
                    start=location, recent=tuple(context.mentioned), place=place)

    def _result(self, turn: Turn) -> GoalSpec:
        explanation = tuple(turn.explanation)
        # A question about one part is worth asking only when the rest was understood.
        if turn.ambiguous and not turn.unknown:
            return GoalSpec(status=GoalStatus.AMBIGUOUS, bindings=dict(turn.bindings),
                            ambiguous=tuple(turn.ambiguous), explanation=explanation,
                            reason=" ".join(a.question() for a in turn.ambiguous))
        if turn.unknown or turn.problems or not (turn.stages or turn.constraints):
            words = list(dict.fromkeys(turn.unknown))
            reason = f"no capability or object matches: {', '.join(words)}" if words else ""
            problems = "; ".join(dict.fromkeys(turn.problems))
            reason = "; ".join(r for r in (reason, problems) if r) or "nothing to do"
            return GoalSpec(status=GoalStatus.NOT_UNDERSTOOD, unknown=tuple(words),
                            reason=reason, bindings=dict(turn.bindings),
                            explanation=explanation)
        stages: list[tuple[Literal, ...]] = []
        repeated: list[int] = []
        lines = []
        counted: list[int] = []  # how many stages there are after each of the turn's
        for stage in turn.stages:
            # A stage the previous one already reaches adds nothing ("lead the seniors to the
            # gallery and give them the tour": one tour), unless it is said again on purpose.
            if not stages or stage.repeat or not set(stage.literals) <= set(stages[-1]):
                if stage.repeat and stages:
                    repeated.append(len(stages))
                stages.append(stage.literals)
                lines.append(f"stage {len(stages)}: {', '.join(map(str, stage.literals))} "
                             f"(from {stage.source!r})")
            counted.append(len(stages))
        explanation = (*explanation, *lines)
        constraints = turn.constraints
        if constraints.until:  # numbered by the turn's stages until now
            constraints = dataclasses.replace(constraints, until=tuple(
                (lit, counted[k - 1]) for lit, k in constraints.until))
        mentioned = tuple(arg for reached in stages for lit in reached for arg in lit.atom.args
                          if arg in self.scene.types)
        said: str | None = None
        if not stages:  # a prohibition alone: the answer is to do nothing
            said = f"nothing to do: {turn.constraints.describe()}"
        return GoalSpec(status=GoalStatus.PLANNED, stages=tuple(stages),
                        bindings=dict(turn.bindings),
                        values={k: dict(v) for k, v in turn.values.items()},
                        explanation=explanation, mentioned=mentioned,
                        constraints=constraints, reason=said,
                        repeated=tuple(repeated))

    def _names_objects(self, clause: Clause, start: int, end: int, turn: Turn) -> bool:
        """True when a "stop" clause is about something: "stop the saw", "then stop it"."""
        parse = self._parse(clause, start, end, turn.draft())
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

    def capabilities_for(self, text: str,
                         context: DialogueContext | None = None) -> tuple[str, ...]:
        """The capabilities the first clause of `text` reads as.

        One when it reads as one; the two the robot would ask between when two read it equally
        well; none when it reads as no capability.
        """
        context = context or DialogueContext(world=self.scene.world)
        clauses = split_instruction(text, self.scene.vocab.is_verb, self.scene.joined)
        if not clauses:
            return ()
        words = clauses[0].words
        start, end = strip_edges(words, 0, len(words))
        if start >= end:
            return ()
        turn = self.read_clause(clauses[0], start, end, self.first_turn(context))
        if turn.previous is not None:
            return (turn.previous.capability,)
        return next((a.candidates for a in turn.ambiguous if a.mention == "request"), ())

    # -- one clause ---------------------------------------------------------------------

    def _parse(self, clause: Clause, start: int, end: int, turn: Draft) -> Parse:
        words = clause.words[:end]
        relations = Relations.of(turn.facts, self.scene.types)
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
        # what "the rest" and "everything else" leave out: objects this instruction named
        refs["earlier"] = tuple(dict.fromkeys(a for stage in turn.stages for lit in
                                              stage.literals for a in lit.atom.args))
        quotes = frozenset(i for i, t in enumerate(clause.tokens) if t.kind == "quote")
        properties = self._properties(turn)
        # Objects are named after the verb ("open vent 1" opens vent 1).
        first = start + 1 if self.scene.vocab.entries(words[start]) and not self.scene.index.exact(
            words[start:start + 1]) else start
        if first != start and first < end and words[first] in PARTICLES and any(
                len(e.words) > 1 and e.words[1] == words[first]
                for e in self.scene.vocab.entries(words[start])):
            first += 1  # "switch off the light": the particle belongs to the verb
        nouns = self.scene.vocab.part_nouns
        mentions = find_mentions(words, self.scene.index, relations, first, taken=quotes, refs=refs,
                                 properties=properties, nouns=nouns)
        if first != start:
            # ... unless the first word is a name as well ("return" of "returns cart").
            mentions = [m for m in find_mentions(words[:first], self.scene.index, relations, start,
                                                 taken=quotes, refs=refs, properties=properties,
                                                 nouns=nouns)] + mentions
        turn.nearby = tuple(o for m in mentions for o in m.possessor)
        in_names = frozenset(i for m in mentions if not m.pronoun and not all(
            w.isdigit() for w in m.words) for i in range(m.start, m.end))
        quantities = find_quantities(words, skip=in_names | quotes)
        return Parse(clause=clause, words=list(words), start=start, end=end,
                     mentions=tuple(mentions), quantities=tuple(quantities))

    def _of_type(self, type_name: str) -> frozenset[str]:
        """The objects of a type (the scene's objects never change: kept)."""
        found = self._pools.get(type_name)
        if found is None:
            found = self._pools[type_name] = frozenset(
                n for n in self.scene.types if self.scene.is_type(n, type_name))
        return found

    def _properties(self, turn: Draft) -> dict[str, frozenset[str]]:
        """State words and the objects they describe now.

        "dirty" the dirty plates, "open" the open doors, "closed" the doors that are not open.
        """
        holds: dict[str, set[str]] = {}
        for fact in turn.facts:
            if len(fact.args) == 1 and fact.args[0] in self.scene.types:
                holds.setdefault(fact.predicate, set()).add(fact.args[0])
        out: dict[str, set[str]] = {}
        for pred in self.scene.domain.predicates:
            if len(pred.args) != 1 or pred.args[0] in VALUE_TYPES:
                continue
            words = self.scene.vocab.state_words.get(pred.name, frozenset())
            true = holds.get(pred.name, set())
            for word in words:
                out.setdefault(word, set()).update(true)
            pool = self._of_type(pred.args[0])
            for word in self.scene.vocab.state_opposites.get(pred.name, frozenset()):
                out.setdefault(word, set()).update(pool - true)
            for word in self.scene.vocab.part_words.get(pred.name, frozenset()):
                out.setdefault(word, set()).update(pool)
        return {k: frozenset(v) for k, v in out.items() if v}

    def _clause(self, clause: Clause, start: int, end: int, turn: Draft) -> None:
        words = clause.words
        if words[start] in ("go", "come", "run", "hurry", "try") and start + 1 < end and \
                words[start + 1] == "and":
            start += 2  # "go and get the cup" asks for the cup
        if words[start] in ("go", "come", "run", "hurry") and start + 1 < end and \
                self.scene.vocab.is_verb(words[start + 1]) and words[start + 1] not in (
                    "back", "home", "to", "over", "up", "down", "in", "out") and not any(
                    self.scene.index.exact(words[start + 1:start + k]) for k in range(
                        3, min(end - start, 5) + 1)):
            start += 1  # "go get the cup" (but "go cue 12" goes to what cue 12 names)
        parse = self._parse(clause, start, end, turn)
        text = clause.source(start, end)
        turn.down_here = words[start] in _PUT_DOWN or "down" in words[start + 1:end]
        # the robot's own parts this clause names, for an "it" in the next ("the magnet")
        in_mentions = {i for m in parse.mentions if m.candidates for i in range(m.start, m.end)}
        parts = [w for i, w in enumerate(words[start:end], start) if i not in in_mentions
                 and w not in FUNCTION_WORDS and base_forms(w) & self.scene.vocab.own_words]
        earlier_parts = turn.parts
        if parts:
            turn.parts = (*turn.parts, *parts)

        # Scoring the readings of one clause changes nothing in the turn, so what a mention
        # resolves to for a type is worked out once per clause (hundreds of readings on a
        # large domain ask the same).
        resolved: dict[tuple[Mention, str], tuple[str, ...]] = {}

        def resolve(mention: Mention, type_name: str) -> tuple[str, ...]:
            key = (mention, type_name)  # a frozen value: equal mentions resolve alike
            found = resolved.get(key)
            if found is None:
                found = resolved[key] = references.resolve(self.scene, mention, type_name, turn)
            return found

        readings: list[Reading] = []
        condition = find_condition(parse, stated=clause.subordinate,
                                   own=self.scene.vocab.own_words,
                                   implied=clause.accompanying,
                                   robot_pronoun=not turn.recent and not turn.nearby)
        if condition is not None and self._condition(parse, condition, text, turn, resolve):
            return
        best_by_template: dict[Template, Reading] = {}
        borrowed = True  # every verb reading is the lexicon's sense, none the domain's words
        for entry, verb in match_verbs(parse, self.scene.vocab):
            reading = read_capability(parse, entry, verb, self.scene.domain, self.scene.vocab,
                                      resolve, belongs=self.scene.belongs)
            if reading is None:
                continue
            borrowed = borrowed and (entry.synonym or entry.template.source not in (
                "phrase", "name"))
            known = best_by_template.get(entry.template)
            if known is None or reading.score > known.score:
                best_by_template[entry.template] = reading
        readings = list(best_by_template.values())
        if not readings and end - start == 1:
            readings += self._denominal(parse, resolve)  # "(then) dock": a verb of its own
        elif readings and borrowed and any(self.scene.index.exact((noun,))
                                           for noun in _noun_forms(parse.words[start])):
            # "bin the letter": the domain's bins say more than the lexicon's "discard",
            # when a fact or attribute says which bin
            readings += [r for r in self._denominal(parse, resolve) if any(
                m.start == start and len(r.objects.get(name, ())) == 1
                for name, m in r.mentions.items())]
        # "(take crate 1 to row 2 and) crate 4 to the shed": the first word starts a name
        named_first = any(m.start == start and m.end > start + 1 and m.candidates and
                          not m.pronoun for m in parse.mentions)
        if (not readings or (named_first and not clause.sequenced)) and \
                turn.previous is not None and parse.mentions:
            # "go to the bedroom and then the kitchen": the verb carries over.
            entry = VerbEntry((), turn.previous.template, turn.previous.template.weight, False)
            reading = read_capability(parse, entry, (), self.scene.domain, self.scene.vocab,
                                      resolve, inherited=turn.previous.values)
            if reading is not None:
                readings.append(reading)
        if not readings:
            reading = self._bare_destination(parse, resolve)
            if reading is not None:
                readings.append(reading)
        if not readings or not any(r.valid for r in readings):
            readings += self._denominal(parse, resolve)
        if not readings:
            words = [w for w in parse.words[start:end] if w not in FUNCTION_WORDS
                     and w not in (",", ":", '"')]
            for m in parse.mentions:
                if m.candidates and not m.pronoun and self.scene.index.exact(m.words):
                    words = [w for w in words if w not in m.words]
            turn.unknown += words or [parse.words[start]]
            turn.explanation.append(f"{text!r}: no capability reads {parse.words[start]!r}")
            return
        if earlier_parts and any(m.pronoun == "it" for m in parse.mentions) and not parts:
            # "keep the magnet on until ..., then switch it off": "it" is the part named last
            named = base_forms(earlier_parts[-1])
            for reading in readings:
                if named & self.scene.vocab.words.get(reading.capability, frozenset()):
                    reading.score += 1.0
                    for mention in [m for m in reading.unused if m.pronoun == "it"]:
                        reading.unused.remove(mention)  # the part, not the thing named
                        reading.score -= UNUSED
        ranked = rank(readings)
        best = ranked[0]
        if not turn.forbidding and self._unsure(ranked, turn):
            return
        self._settle_planning_only(best, turn)
        if turn.forbidding:
            # A prohibition about "the cup" holds for every cup it may mean.
            best.every.update(best.objects)
            choose_objects(best, lambda objects: objects)
            best.ambiguous.clear()
        else:
            choose_objects(best, lambda objects: references.narrow(self.scene, objects, turn))
        self._put_back(best, turn)
        explain_reading(best, text, parse, turn)
        if best.ambiguous:
            turn.ambiguous += best.ambiguous
            return
        if not best.valid and turn.forbidding and not best.unknown and not best.unused and \
                len(best.problems) == len(best.missing):
            # "don't make any announcements": whatever it would say, no such step
            names = list(best.objects)
            patterns = tuple(StepPattern(best.capability, tuple(zip(names, combo)))
                             for combo in itertools.product(*best.objects.values()))
            turn.avoid(list(patterns), text, "not to be done")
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
        cap = self.scene.domain.capability(best.capability)
        if turn.forbidding and cap is not None and any(
                not p.is_value and not p.planning_only and p.name not in best.objects and
                len(self._of_type(p.type)) > 1 for p in cap.parameters):
            # "don't tow it anywhere": no step of it with what was named, wherever to
            for mention in best.mentions.values():
                note_bindings(mention, turn)
            names = [n for n in best.objects if (p := cap.param(n)) and not p.planning_only]
            patterns = tuple(StepPattern(best.capability, tuple(zip(names, combo)))
                             for combo in itertools.product(*(best.objects[n] for n in names)))
            turn.avoid(list(patterns), text, "not to be done")
            return
        stages = goal_stages(self.scene, best, turn)
        if stages is None:
            return
        if turn.forbidding:
            for mention in best.mentions.values():
                note_bindings(mention, turn)
            banned = [lit for stage in stages for lit in stage]
            at = self.scene.vocab.robot_at
            if any(lit.atom.predicate != at for lit in banned):
                # "don't put Misty out in the paddock (until ...)": the robot may go there
                banned = [lit for lit in banned if lit.atom.predicate != at]
            turn.forbid(banned, text)
            return
        roles = self.scene.vocab.roles.get(best.capability)
        held = [lit for stage in stages for lit in stage]
        moving = {*self.scene.vocab.holding, *(lit.atom.predicate for lit in held)}
        acted = {a for stage in turn.stages for lit in stage.literals
                 if lit.atom.predicate in moving for a in lit.atom.args}
        if parse.words[start] == "leave" and roles is not None and roles.put is not None and \
                held and all(lit.atom in turn.facts if lit.positive else
                             lit.atom not in turn.facts for lit in held) and not (
                    set(best.objects.get(roles.put[0], ())) & acted):
            # ("grab the pan, wash it and leave it on the counter" puts it back there)
            # "leave her on her cradle", "leave the rest on the shelf" where they already are:
            # they stay there, never moved
            for mention in best.mentions.values():
                note_bindings(mention, turn)
            turn.forbid(negate(held), text)
            return
        back = self._and_back(best, parse, turn)
        if back:
            stages = [*stages, back]
        record_stages(self.scene, best, stages, parse, turn)

    def _put_back(self, reading: Reading, turn: Draft) -> None:
        """A put's "back" is where its one object lay when the instruction started.

        "(take box 4 off shelf 3 ...) and put it back": back on shelf 3, not where the robot
        began, when the world says where the box was.
        """
        roles = self.scene.vocab.roles.get(reading.capability)
        if roles is None or roles.put is None:
            return
        thing, destination = roles.put
        said = reading.mentions.get(destination)
        objects = reading.objects.get(thing, ())
        cap = self.scene.domain.capability(reading.capability)
        where = cap.param(destination) if cap is not None else None
        if said is None or said.pronoun != "back" or said.words != ("back",) or len(
                objects) != 1 or where is None or reading.template.verb[:1] in (
                ("bring",), ("fetch",), ("come",)):
            return  # ("bring it back here", "bring it back": to where the robot began)
        was = {a for f in turn.context.world.facts if len(f.args) == 2 and objects[0] in f.args
               for a in f.args if a != objects[0] and self.scene.is_type(a, where.type)}
        if len(was) == 1:
            reading.objects[destination] = (was.pop(),)

    def _settle_planning_only(self, reading: Reading, turn: Draft) -> None:
        """A planning-only place several objects fit, decided by the state when it can be.

        "take the beer bottle out of the plastic bin" (two plastic bins): the one the bottle
        is in; where it is taken from needs no question.
        """
        cap = self.scene.domain.capability(reading.capability)
        if cap is None:
            return
        for name, objects in list(reading.objects.items()):
            param = cap.param(name)
            if param is None or not param.planning_only or len(objects) < 2 or \
                    name in reading.every:
                continue
            binding = {n: o[0] for n, o in reading.objects.items() if len(o) == 1 and n != name}
            infer(self.scene, cap, binding, turn)
            if binding.get(name) in objects:
                reading.objects[name] = (binding[name],)

    def _unsure(self, ranked: list[Reading], turn: Draft) -> bool:
        """True, after asking, when two capabilities read the clause equally well.

        And they would do different things ("switch it off": the beacon or the magnet?).
        """
        if len(ranked) < 2 or not ranked[0].valid or not ranked[1].valid or abs(
                ranked[0].score - ranked[1].score) > 1e-6 or \
                ranked[0].capability == ranked[1].capability:
            return False
        goals = []
        for reading in ranked[:2]:
            scratch = turn.done().draft()

            def narrow(objects: tuple[str, ...], on: Draft = scratch) -> tuple[str, ...]:
                return references.narrow(self.scene, objects, on)

            choose_objects(reading, narrow)
            if reading.ambiguous:
                return False
            found = goal_stages(self.scene, reading, scratch)
            if not found:
                return False
            goals.append(found)
        if goals[0] == goals[1]:
            return False
        turn.ambiguous.append(Ambiguity(mention="request", candidates=(
            ranked[0].capability, ranked[1].capability)))
        turn.explanation.append(f"{ranked[0].capability} and {ranked[1].capability} read it "
                                "equally well: asked")
        return True

    def _and_back(self, reading: Reading, parse: Parse, turn: Draft) -> tuple[Literal, ...]:
        """The way back of "go to the quay and back": where the robot was before the clause."""
        roles = self.scene.vocab.roles.get(reading.capability)
        cap = self.scene.domain.capability(reading.capability)
        if roles is None or roles.move is None or cap is None or turn.location is None:
            return ()
        there = reading.mentions.get(roles.move)
        used = set(reading.mentions.values())
        if there is None or not any(m.pronoun == "back" and m not in used and m.start > there.start
                                    for m in parse.mentions):
            return ()
        if reading.objects.get(roles.move) == (turn.location,):
            return ()
        literals, _ = goal_effects(self.scene, cap, {roles.move: turn.location}, reading.values,
                                   turn)
        return tuple(literals or ())

    def _condition(self, parse: Parse, condition: Condition, text: str, turn: Draft,
                   resolve: object) -> bool:
        if self._echoes_last_stage(parse, condition, turn):
            turn.explanation.append(f"{text!r}: what the request before it does (no stage)")
            return True
        found = condition_literals(condition, self.scene.domain, self.scene.vocab,
                                   lambda m, t: references.resolve(self.scene, m, t, turn),
                                   Relations.of(turn.facts, self.scene.types).related)
        if found is not None:
            literals, explained = found
            left = unexplained(condition, explained)
            if not left and literals:
                note_bindings(condition.subject, turn)
                for related in condition.relations:  # "... is in oven 1, time it": oven 1
                    if related.candidates and not related.pronoun and any(
                            a in related.candidates for lit in literals for a in lit.atom.args):
                        note_bindings(related, turn)
                self._note_place(condition, turn)
                self._stated(condition, literals, text, turn, f"{text!r}: condition")
                return True
        # A participle of a capability's verb: "the vent is closed" is what close_vent does.
        subject = condition.subject
        for index, word in condition.words:
            if any(i < index and (w not in FUNCTION_WORDS or w in ("on", "off"))
                   for i, w in condition.words):
                break  # "her beacon is on before she drives": "on" would be lost
            sub = Parse(clause=parse.clause, words=parse.words, start=index,
                        end=parse.end, mentions=tuple(m for m in (subject, *condition.relations)
                                                      if m is not None),
                        quantities=parse.quantities)
            readings = []
            for entry, verb in match_verbs(sub, self.scene.vocab):
                reading = read_capability(sub, entry, verb, self.scene.domain, self.scene.vocab,
                                          lambda m, t: references.resolve(self.scene, m, t, turn))
                if reading is not None and reading.objects:
                    readings.append(reading)
            if not readings:
                continue
            best = rank(readings)[0]
            choose_objects(best, lambda objects: references.narrow(self.scene, objects, turn))
            if best.ambiguous:
                turn.ambiguous += best.ambiguous
                return True
            if best.problems or best.unused:
                continue
            stages = goal_stages(self.scene, best, turn)
            if not stages:
                continue
            literals = [lit for stage in stages for lit in stage]
            if condition.negated:
                literals = negate(literals)
            note_bindings(subject, turn)
            self._stated(condition, literals, text, turn,
                         f"{text!r}: condition {word!r} is what {best.capability} makes true")
            return True
        return False

    def _echoes_last_stage(self, parse: Parse, condition: Condition, turn: Draft) -> bool:
        """True for "(put the bowl in the kiln and) as soon as it's in, ...".

        A time clause whose "it" or "they" is what the request before it acted on, and whose
        state is only a particle that request said ("in", "down", "off"): it waits for that
        request to be done, which the stage before already is.
        """
        subject = condition.subject
        if not parse.clause.subordinate or not turn.stages or subject is None or \
                subject.pronoun not in ("it", "them") or condition.relations or \
                condition.negated or not condition.words:
            return False
        said = set(words_of(turn.stages[-1].source))
        if not all(w in PARTICLES and w in said for _, w in condition.words):
            return False
        acted = {a for lit in turn.stages[-1].literals for a in lit.atom.args}
        return any(a in acted for a in references.resolve(
            self.scene, subject, ROOT_TYPE, turn))

    def _note_place(self, condition: Condition, turn: Draft) -> None:
        """The one place a condition named is what "there" means next.

        "Keep the light in surgery 3 off while you raise the chair there".
        """
        place_type = self.scene.place_type
        if place_type is None:
            return
        subject = condition.subject
        for mention in (subject.relation if subject is not None else None,
                        *condition.relations):
            if mention is not None and len(mention.candidates) == 1 and \
                    not mention.pronoun and self.scene.is_type(mention.candidates[0],
                                                               place_type):
                turn.place = mention.candidates[0]

    def _stated(self, condition: Condition, literals: list[Literal], text: str, turn: Draft,
                why: str) -> None:
        """What a condition's facts become: forbidden, kept, held until later, or a stage."""
        if turn.forbidding:
            turn.forbid(literals, text)
        elif condition.kept and not turn.holding:
            self._keep(literals, text, turn)
        elif turn.holding:
            turn.pending.extend(literals)
        else:
            _add_stage(turn, literals, text, self.scene.vocab.robot_at or "")
            turn.explanation.append(f"{why} -> {', '.join(str(x) for x in literals)}")

    def _keep(self, literals: list[Literal], text: str, turn: Draft) -> None:
        """Keep facts as they are ("keep the fan off"): never changed, and true from the start."""
        unmet = [lit for lit in literals if (lit.atom in turn.facts) != lit.positive]
        if unmet and turn.stages and not turn.constraints.until and \
                not any(s.repeat for s in turn.stages):
            # "drive to the dock, keeping your arm folded": folded first, then kept so
            turn.stages.insert(0, Stage(tuple(dict.fromkeys(unmet)), text))
            turn.facts.update(lit.atom for lit in unmet if lit.positive)
            turn.facts.difference_update(lit.atom for lit in unmet if not lit.positive)
        elif unmet:  # it does not hold now: make it so first
            _add_stage(turn, unmet, text, self.scene.vocab.robot_at or "")
        turn.forbid(negate(literals), text)

    def _denominal(self, parse: Parse, resolve: Resolve) -> list[Reading]:
        """Readings of a verb made from the noun of a place or container.

        "dock" goes to the dock; "shelve the novel" puts it on its shelf; "box the mugs"
        puts them in a box: what a capability that moves the robot, or puts things, does
        with the objects the noun names (one that a fact or attribute ties to the thing, when
        several fit; else asked about).
        """
        words = parse.words
        p = parse.start
        nouns = {w for w in _noun_forms(words[p])}
        scored: dict[str, int] = {}
        for noun in nouns:
            for name, score in self.scene.index.exact((noun,)).items():
                scored[name] = max(scored.get(name, 0), score)
        if not scored:
            return []
        top = max(scored.values())
        places = tuple(sorted(n for n, s in scored.items() if s == top))
        named = Mention(p, p + 1, words[p], places, prep="to", words=(words[p],))
        things = tuple(m for m in parse.mentions if m.start > p)
        role = PUT if any((m.candidates and not m.pronoun) or m.pronoun in ("it", "them")
                          for m in things) else MOVE
        sub = Parse(clause=parse.clause, words=words, start=p, end=parse.end,
                    mentions=(named, *things), quantities=parse.quantities)
        out = []
        if role == MOVE and not things:
            # "(then) dock": what is done at a place of that kind, when one capability is
            # done there (charge, whose place must be a dock), before merely going there.
            done_at = self._done_at(places, sub, resolve)
            if done_at:
                return done_at
        for template in self.scene.vocab.templates:
            cap = self.scene.domain.capability(template.capability)
            used = role == PUT and template.source == "phrase" and cap is not None and \
                not base_forms(words[p]) & set(template.verb[:1]) and any(
                not p.is_value and not p.planning_only and all(
                    self.scene.is_type(name, p.type) for name in places)
                for p in cap.parameters)
            if template.role != role and not used:
                continue  # ("wax the van": what the wax is used in, "apply the {product}")
            entry = VerbEntry((), template, DESCRIPTION, True)
            reading = read_capability(sub, entry, (), self.scene.domain, self.scene.vocab,
                                      resolve)
            if reading is None or named not in reading.mentions.values():
                continue
            if role == PUT:
                self._own_place(reading, named)
                roles = self.scene.vocab.roles.get(reading.capability)
                cap = self.scene.domain.capability(reading.capability)
                if roles is not None and roles.put is not None and cap is not None and any(
                        nouns & set(words_of(a.predicate)) and set(roles.put) <= set(a.args)
                        for a in cap.add_effects):
                    reading.score += ABSORBED  # "bin the letter": in_bin, not merely put
            out.append(reading)
        return out

    def _done_at(self, places: tuple[str, ...], sub: Parse, resolve: Resolve) -> list[Reading]:
        """Readings of the one capability done at places of the noun's type ("dock")."""
        types = {self.scene.types.get(name) for name in places}
        if len(types) != 1 or None in types:
            return []
        kind = next(iter(types))
        caps = [cap for cap in self.scene.domain.capabilities
                if any(p.planning_only and p.type == kind for p in cap.parameters) and
                all(p.planning_only or p.is_value for p in cap.parameters)]
        if len(caps) != 1:
            return []
        out = []
        for template in self.scene.vocab.templates:
            if template.capability != caps[0].name or template.source not in ("phrase", "name"):
                continue
            reading = read_capability(sub, VerbEntry((), template, DESCRIPTION, True), (),
                                      self.scene.domain, self.scene.vocab, resolve)
            if reading is not None and reading.valid:
                out.append(reading)
        return rank(out)[:1] if out else []

    def _own_place(self, reading: Reading, named: Mention) -> None:
        """Of several places a noun names, the one a fact or attribute ties to the thing."""
        roles = self.scene.vocab.roles.get(reading.capability)
        if roles is None or roles.put is None:
            return
        thing, place = roles.put
        objects, places = reading.objects.get(thing, ()), reading.objects.get(place, ())
        if len(places) < 2 or not objects:
            return
        facts = self.scene.world.facts
        tied = tuple(c for c in places if any(
            c in f.args and any(o in f.args for o in objects) for f in facts) or any(
            c in {str(v).lower().replace(" ", "_") for v in self.scene.attributes.get(o, {})
                  .values()} for o in objects))
        if not tied:
            # "rack the kettlebell" (a dumbbell rack and a kettlebell rack): the one whose
            # name says what it is for
            said = set(base_forms(named.words[0])) | set(_noun_forms(named.words[0]))

            def own_words(name: str) -> set[str]:
                kind = self.scene.types.get(name, "")
                return {f for w in (*words_of(name), *words_of(kind)) if not w.isdigit()
                        for f in base_forms(w)} - said

            wanted = set().union(*(own_words(o) for o in objects))
            tied = tuple(c for c in places if own_words(c) & wanted)
        if tied:
            reading.objects[place] = tied

    def _bare_destination(self, parse: Parse, resolve: object) -> Reading | None:
        """"charge at the dock": a clause that only names a place and words of its name."""
        places = [m for m in parse.mentions if m.candidates and not m.pronoun]
        if not places or len({m.candidates for m in places}) != 1:
            return None
        mention = places[-1]
        name_words = {f for c in mention.candidates for w in c.split("_")
                      for f in base_forms(w)}
        act = False  # a word that says what to do there ("charge" at the charging dock)
        for i in range(parse.start, parse.end):
            if mention.start <= i < mention.end:
                continue
            w = parse.words[i]
            if w in FUNCTION_WORDS or w in (",",):
                continue
            if not (base_forms(w) & name_words or any(
                    f.startswith(n[:5]) for f in base_forms(w) for n in name_words if len(n) >= 5)):
                return None
            act = True
        if not act:
            return None
        for template in self.scene.vocab.templates:
            if template.role == MOVE:
                entry = VerbEntry((), template, template.weight, True)
                sub = Parse(clause=parse.clause, words=parse.words, start=parse.start,
                            end=parse.end, mentions=(mention,), quantities=())
                reading = read_capability(sub, entry, (), self.scene.domain, self.scene.vocab,
                                          resolve)  # type: ignore[arg-type]
                if reading is not None and reading.objects:
                    reading.unknown = []
                    return reading
        return None

    # -- references ---------------------------------------------------------------------


_DEPART = ("leave", "exit", "quit")
# Where things go, said of them ("the rest can all go to basin 2"), and what may come between.
_GOES = frozenset({"go", "goes", "belong", "belongs"})
_GOES_BEFORE = frozenset({"can", "could", "should", "must", "will", "need", "needs", "to",
                          "all", "both", "each", "now", "then", "also", "just", "please"})
# What something needs, said before the noun of the act ("the van needs a wash").
_NEEDS = tuple(tuple(p.split()) for p in (
    "needs", "need", "could do with", "could use", "is due for", "are due for", "is due",
    "are due", "wants", "want", "requires", "require"))
_NEED_FILLERS = frozenset({"a", "an", "some", "another", "the", "fresh", "new", "good",
                           "quick", "proper", "little", "bit", "of", "nice", "full"})


def _let_go(clause: Clause, start: int, end: int) -> tuple[Clause, int, int]:
    """"let it go (again)", "let the fish go": a release, never a drive."""
    words = clause.words
    go = next((i for i in range(start + 2, end) if words[i] == "go"), None)
    if words[start] != "let" or go is None or any(
            w not in FUNCTION_WORDS for w in words[go + 1:end]):
        return clause, start, end
    tokens = clause.tokens
    verb = dataclasses.replace(tokens[start], word="release")
    rewritten = Clause((verb, *tokens[start + 1:go], *tokens[go + 1:end]), clause.text,
                       clause.sequenced)
    return rewritten, 0, len(rewritten.tokens)


def interpret_request(text: str, domain: Domain, world: World,
                      context: DialogueContext | None = None) -> GoalSpec:
    """Interpret `text` for a domain and world with the rules interpreter."""
    return RulesReader(domain, world).read(text, context or DialogueContext(world=world))


def _noun_forms(verb: str) -> list[str]:
    """The nouns a verb may be made from ("shelve" -> shelf, "boxing" -> box, "dock")."""
    out: list[str] = []
    for form in base_forms(verb):
        out.append(form)
        if form.endswith("ve"):
            out.append(form[:-2] + "f")  # shelve -> shelf
        if form.startswith("re") and len(form) > 5:
            out.append(form[2:])  # refuel -> fuel
    out += [f"{form}s" for form in out if not form.endswith("s")]  # rack -> (ski) racks
    return list(dict.fromkeys(out))


def _add_stage(turn: Draft, literals: list[Literal], text: str, robot_at: str = "") -> None:
    """Add a stage a condition asks for; the world after it is what the next clause reads.

    "as soon as the Garcias are seated at table 1, take their order": their table.
    """
    turn.stages.append(Stage(tuple(dict.fromkeys(literals)), text, repeat=turn.repeating))
    for lit in literals:
        if lit.positive:
            turn.facts.add(lit.atom)
        else:
            turn.facts.discard(lit.atom)
    moved = [lit.atom.args[0] for lit in literals if robot_at and lit.positive and
             lit.atom.predicate == robot_at and len(lit.atom.args) == 1]
    if moved:  # "(until) you're at fermenter 2, then measure the gravity": of fermenter 2
        if turn.location is not None:
            turn.facts.discard(Atom(robot_at, (turn.location,)))
        turn.location = turn.named_place = moved[-1]
        turn.place = turn.place or moved[-1]
