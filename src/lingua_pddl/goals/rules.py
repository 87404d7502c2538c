# SPDX-License-Identifier: MIT
"""The default interpreter: rules, no model, no network, driven by the domain's vocabulary.

An instruction is split into clauses ("and", "then", commas); each clause names an intent
(a verb from the built-in lexicon or from the domain's capability phrases) and objects (names,
aliases, attributes, pronouns resolved from context). An intent selects a capability of the
domain; the goal is that capability's effect with the mentioned objects bound, so the planner,
not the interpreter, decides the steps. Each clause is one goal stage.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from dataclasses import dataclass, field

from lingua_pddl.domain import ArgValue, Capability, Domain, Param, value_label
from lingua_pddl.facts import Atom, Literal
from lingua_pddl.goals.context import DialogueContext
from lingua_pddl.goals.lexicon import (
    FILLERS,
    PREPOSITIONS_FROM,
    PREPOSITIONS_TO,
    UNIT_SECONDS,
    VERBS,
    parse_number,
)
from lingua_pddl.goals.mentions import Mention, ObjectIndex, stem
from lingua_pddl.goals.spec import Ambiguity, GoalSpec, GoalStatus
from lingua_pddl.world import World, WorldObject

_SPLIT = re.compile(r"\s*(?:[,;!?]+|(?<!\d)\.(?!\d)|\b(?:and then|and afterwards|"
                    r"and after that|after that|afterwards|then|and|next|finally)\b)\s*", re.I)
_WORD = re.compile(r"[A-Za-z0-9]+(?:['.][A-Za-z0-9]+)*|%")
_HELD_PHRASES = ("what you are holding", "what you're holding", "the object you are holding",
                 "the thing you are holding", "the item you are holding",
                 "the object you're holding", "whatever you are holding", "what you hold",
                 "the object in your hand", "what is in your hand")
_PRONOUNS = frozenset({"it", "that", "this", "them"})
_SELF_WORDS = frozenset({"me", "myself", "us"})


@dataclass(slots=True)
class _Clause:
    words: list[str]  # lowercase
    original: list[str]  # as typed
    intent: str | None = None
    verb_end: int = 0
    items: list[tuple[str, str]] = field(default_factory=list)  # (mention text, object)
    places: list[tuple[str, str, str]] = field(default_factory=list)  # (role, text, object)
    used: set[int] = field(default_factory=set)


class RulesInterpreter:
    """Interprets instructions for one domain and world; see the module docstring."""

    def __init__(self, domain: Domain, world: World) -> None:
        self.domain = domain
        # Constants the world does not list (home) can be mentioned too.
        listed = {o.name for o in world.objects}
        self.index = ObjectIndex([*world.objects, *(
            WorldObject(name=c.name, type=c.type) for c in domain.constants
            if c.name not in listed)])
        self.capability_verbs = self._capability_verbs()
        self.phrase_words = {w for c in domain.capabilities for p in c.phrases
                             for w in _WORD.findall(p.lower())}
        self.param_words = {w for c in domain.capabilities for p in c.parameters
                            for w in re.split(r"[_\W]+", (p.name + " " + p.description).lower())
                            if w}
        builtin = {tuple(v.split()): intent for intent, verbs in VERBS.items() for v in verbs}
        phrases: dict[tuple[str, ...], str] = {}
        for name, verbs in self.capability_verbs.items():
            cap = domain.capability(name)
            assert cap is not None
            intents = sorted(self.intent_of_capability(cap))
            for verb in verbs:
                if verb in builtin:
                    continue  # the built-in lexicon reads it
                if any(verb[:n] in builtin for n in range(1, len(verb))):
                    # A longer phrase this domain gives a common verb ("take off", "go home"):
                    # it means this capability.
                    phrases.setdefault(verb, "cap:" + name)
                else:  # a verb only this domain uses ("fly", "recharge")
                    phrases.setdefault(verb, intents[0] if intents else "cap:" + name)
        self.verb_phrases = sorted({**phrases, **builtin}.items(), key=lambda vi: -len(vi[0]))
        # Words a clause may contain without naming an object: value choices ("left"),
        # and the words of speed and time expressions.
        self.value_words = {str(c).lower() for cap in domain.capabilities
                            for p in cap.parameters if p.choices for c in p.choices}
        self.value_words |= {"percent", "speed", "full", "max", "maximum", "top", "half", "fast"}

    # -- domain analysis -------------------------------------------------------------------

    def _capability_verbs(self) -> dict[str, set[tuple[str, ...]]]:
        """Capability -> verb phrases its own phrases start with ("pick up", "go")."""
        out: dict[str, set[tuple[str, ...]]] = {}
        for cap in self.domain.capabilities:
            verbs: set[tuple[str, ...]] = set()
            for phrase in cap.phrases:
                head = phrase.lower().split("{", 1)[0]
                words = _WORD.findall(head)
                # The verb is the phrase up to its first determiner or preposition.
                cut = [w for w in words]
                for i, w in enumerate(words):
                    if w in ("the", "a", "an", "to", "at", "on", "it", "for", "me", "them",
                             "in", "with", "your", "yourself"):
                        cut = words[:i]
                        break
                if cut:
                    verbs.add(tuple(cut))
            out[cap.name] = verbs
        return out

    def intent_of_capability(self, cap: Capability) -> set[str]:
        """The built-in intents a capability's phrases express (else its name's words)."""
        intents: set[str] = set()
        for verb in self.capability_verbs[cap.name]:
            for intent, verbs in VERBS.items():
                if any(" ".join(verb[:n]) in verbs for n in range(1, len(verb) + 1)):
                    intents.add(intent)
        if not intents:
            words = set(cap.name.split("_"))
            intents = {intent for intent, verbs in VERBS.items() if words & set(verbs)}
        return intents

    def capabilities_for(self, intent: str) -> list[Capability]:
        """Capabilities of the domain that express an intent, phrase matches first."""
        if intent.startswith("cap:"):
            cap = self.domain.capability(intent[4:])
            return [cap] if cap else []
        return [c for c in self.domain.capabilities if intent in self.intent_of_capability(c)]

    def _object_type_ok(self, name: str, type_name: str) -> bool:
        return self.domain.is_subtype(self.index.types.get(name, ""), type_name)

    # -- interpretation ---------------------------------------------------------------------

    def interpret(self, text: str, context: DialogueContext | None = None) -> GoalSpec:
        """Interpret one instruction.

        Returns:
            A GoalSpec: planned stages, or ambiguous / not_understood / stop with a reason.
        """
        context = context or DialogueContext(world=World())
        # "go and get the cup" is one request, not "go" and then "get the cup".
        text = re.sub(r"\b(go|come|run|hurry|please)\s+and\s+", r"\1 ", text, flags=re.I)
        pieces = [p for p in _SPLIT.split(text) if p and p.strip()]
        for held in _HELD_PHRASES:
            pieces = [re.sub(re.escape(held), " it ", p, flags=re.I) for p in pieces]
        clauses = []
        for piece in pieces:
            original = _WORD.findall(piece)
            if original:
                clauses.append(_Clause(words=[w.lower() for w in original], original=original))
        if not clauses:
            return GoalSpec(status=GoalStatus.NOT_UNDERSTOOD, reason="the instruction is empty")
        stages: list[tuple[Literal, ...]] = []
        bindings: dict[str, str] = {}
        values: dict[str, dict[str, ArgValue]] = {}
        unknown: list[str] = []
        ambiguous: list[Ambiguity] = []
        problems: list[str] = []
        previous_intent: str | None = None
        previous_places: list[tuple[str, str, str]] = []
        kinds: list[str | None] = []  # the intent of each stage
        location = self.robot_location(context.world)
        start = location
        for clause in clauses:
            self._find_verb(clause)
            if clause.intent == "stop":
                return GoalSpec(status=GoalStatus.STOP, reason="stop requested")
            inherited = clause.intent is None and previous_intent is not None
            if inherited:
                clause.intent = previous_intent  # "go to the bedroom and then the kitchen"
            amb = self._find_mentions(clause, context, bindings)
            if inherited and clause.items and not clause.places:
                clause.places = list(previous_places)  # "bring me the book and the bottle"
            ambiguous += amb
            leftovers = self._leftovers(clause)
            if clause.intent is None:
                if clause.places and not clause.items and all(
                        w in self.index.attribute_words or self._is_stem_mention(w, clause)
                        for w in leftovers):
                    clause.intent = "go"  # "charge at the dock": a bare destination
                    leftovers = []
                else:
                    unknown += leftovers or clause.words
                    continue
            stage, why = self._state_goal(clause, context) if clause.intent == "state" else \
                self._goal(clause, context, location, values, start)
            if stage is None:
                unknown += [w for w in leftovers if w not in unknown]
                problems.append(why)
                continue
            if leftovers:
                unknown += leftovers
                continue
            if stages and kinds and kinds[-1] == "pick" and clause.intent in ("put", "bring") \
                    and set(stages[-1][0].atom.args) <= set(stage[0].atom.args):
                stages.pop()  # "pick up X and put it on Y": putting X there needs picking it
                kinds.pop()
            stages.append(stage)
            kinds.append(clause.intent)
            for lit in stage:
                for arg in lit.atom.args:
                    if arg in self.index.types:
                        context.mention(arg)
            moved = self._destination(stage)
            if moved is None and clause.intent in ("put", "bring"):
                # Putting or bringing something somewhere leaves the robot there.
                places = [a for a in stage[-1].atom.args
                          if a in self.index.types and not self._is_item(a)]
                moved = places[-1] if places else None
            if moved is not None:
                location = moved
            previous_intent = clause.intent
            previous_places = clause.places
        if ambiguous:
            return GoalSpec(status=GoalStatus.AMBIGUOUS, bindings=bindings,
                            ambiguous=tuple(ambiguous),
                            reason=" ".join(a.question() for a in ambiguous))
        if unknown or problems or not stages:
            words = list(dict.fromkeys(unknown))
            reason = (f"no capability or object matches: {', '.join(words)}" if words
                      else "; ".join(problems) or "nothing to do")
            if problems and words:
                reason += "; " + "; ".join(problems)
            return GoalSpec(status=GoalStatus.NOT_UNDERSTOOD, unknown=tuple(words), reason=reason,
                            bindings=bindings)
        deduped: list[tuple[Literal, ...]] = []
        for stage in stages:
            if not deduped or deduped[-1] != stage:
                deduped.append(stage)
        return GoalSpec(status=GoalStatus.PLANNED, stages=tuple(deduped), bindings=bindings,
                        values=values)

    # -- clause parts -----------------------------------------------------------------------

    def _match_verb(self, words: list[str], i: int) -> tuple[str, int] | None:
        for phrase, intent in self.verb_phrases:
            if tuple(words[i:i + len(phrase)]) == phrase:
                return intent, i + len(phrase)
        return None

    def _find_verb(self, clause: _Clause) -> None:
        words = clause.words
        for n, opener in enumerate((("make", "sure"), ("ensure",), ("see", "to", "it"),
                                    ("check", "that"))):
            if tuple(words[:len(opener)]) == opener and (n < 3 or len(words) > 2):
                clause.intent, clause.verb_end = "state", len(opener)
                state_words = {"that", "is", "are", "be", "not", "no", "longer", "isn't",
                               "aren't", "still", "stays", "remains", "you", "holding", "have",
                               "hold", "carrying", "should", "must", "never"}
                clause.used |= set(range(len(opener))) | {
                    i for i, w in enumerate(words) if w in state_words}
                return
        i = 0
        while i < len(words):
            found = self._match_verb(words, i)
            if found is None:
                if words[i] in FILLERS and words[i] not in ("it", "me", "back", "up", "down"):
                    i += 1
                    continue
                return
            intent, end = found
            # "go pick up", "go and get", "come and look": the second verb is the intent.
            j = end + (1 if end < len(words) and words[end] == "and" else 0)
            if intent in ("go", "return") and j < len(words):
                second = self._match_verb(words, j)
                if second and second[0] not in ("go", "return"):
                    intent, end = second
                    j = end
            clause.intent, clause.verb_end = intent, end
            clause.used |= set(range(0, end))
            return

    def _find_mentions(self, clause: _Clause, context: DialogueContext,
                       bindings: dict[str, str]) -> list[Ambiguity]:
        words = clause.words
        ambiguous: list[Ambiguity] = []
        role = "to"
        i = clause.verb_end
        while i < len(words):
            w = words[i]
            if w in PREPOSITIONS_FROM:
                role = "from"
            elif w in PREPOSITIONS_TO:
                role = "to"
            mention = self.index.match(words, i)
            if mention is None:
                if w in _PRONOUNS:
                    clause.items.append((w, ""))  # resolved when the goal is built
                    clause.used.add(i)
                elif w in _SELF_WORDS:
                    clause.used.add(i)
                    user = self._user()
                    if user:
                        clause.places.append(("to", w, user))
                elif w in ("here",):
                    clause.used.add(i)
                    clause.places.append(("here", w, ""))
                i += 1
                continue
            candidates = self._narrow(mention, words, context)
            text = ("the " if i > 0 and words[i - 1] == "the" else "") + mention.text
            clause.used |= set(range(mention.start, mention.end))
            if i > 0 and words[i - 1] in self.index.attribute_words:
                clause.used.add(i - 1)
            if len(candidates) > 1 and mention.plural:
                for name in candidates:  # "bring the cups to the table": each of them
                    bindings[f"{text} ({name})"] = name
                    if self._is_item(name):
                        clause.items.append((text, name))
                    else:
                        clause.places.append((role, text, name))
            elif len(candidates) > 1:
                ambiguous.append(Ambiguity(mention=text, candidates=candidates))
            elif candidates:
                name = candidates[0]
                bindings[text] = name
                if self._is_item(name):
                    clause.items.append((text, name))
                else:
                    clause.places.append((role, text, name))
            else:
                bindings.pop(text, None)
            i = mention.end
        return ambiguous

    def _narrow(self, mention: Mention, words: list[str],
                context: DialogueContext) -> tuple[str, ...]:
        candidates = mention.candidates
        if mention.start > 0 and words[mention.start - 1] in self.index.attribute_words:
            wanted = self.index.attribute_words[words[mention.start - 1]]
            candidates = tuple(c for c in candidates if c in wanted)
        if len(candidates) > 1:
            # The most recently mentioned (or held) candidate is the one meant.
            recent = [m for m in reversed(context.mentioned) if m in candidates]
            held = [h for h in self._held(context.world) if h in candidates]
            if held:
                return (held[0],)
            if recent:
                return (recent[0],)
        return candidates

    def _leftovers(self, clause: _Clause) -> list[str]:
        out = []
        for i, w in enumerate(clause.words):
            if i in clause.used or w in FILLERS or w in self.phrase_words or w in \
                    self.param_words or w in self.value_words or w in UNIT_SECONDS or \
                    parse_number([w], 0) or w == "%":
                continue
            out.append(w)
        if clause.intent == "say":
            return []
        return out

    def _is_stem_mention(self, word: str, clause: _Clause) -> bool:
        return any(stem(word) == stem(part) for _, _, name in clause.places
                   for part in name.split("_"))

    # -- world facts ------------------------------------------------------------------------

    def _go_capability(self) -> Capability | None:
        caps = self.capabilities_for("go")
        return next((c for c in caps if any(not p.is_value for p in c.robot_parameters())),
                    caps[0] if caps else None)

    def robot_location(self, world: World) -> str | None:
        """Where the robot is in `world` (the object of the going capability's effect)."""
        cap = self._go_capability()
        if cap is None:
            return None
        effect = next((a for a in cap.add_effects if len(a.args) == 1), None)
        if effect is None:
            return None
        for fact in world.facts:
            if fact.predicate == effect.predicate and len(fact.args) == 1:
                return fact.args[0]
        return None

    def _held(self, world: World) -> list[str]:
        held = []
        for cap in self.capabilities_for("pick"):
            for effect in cap.add_effects:
                if len(effect.args) == 1:
                    held += [f.args[0] for f in world.facts if f.predicate == effect.predicate
                             and len(f.args) == 1]
        return held

    def _is_item(self, name: str) -> bool:
        """Objects a pick capability can take are items; everything else is a place."""
        for cap in self.capabilities_for("pick"):
            for p in cap.robot_parameters():
                if not p.is_value and self._object_type_ok(name, p.type):
                    return True
        return False

    def _user(self) -> str | None:
        for name in ("user", "me", "person"):
            mention = self.index.phrases.get((name,))
            if mention:
                return max(mention, key=lambda n: mention[n])
        return None

    def _destination(self, stage: tuple[Literal, ...]) -> str | None:
        cap = self._go_capability()
        if cap is None:
            return None
        effect = next((a for a in cap.add_effects if len(a.args) == 1), None)
        for lit in stage:
            if effect is not None and lit.atom.predicate == effect.predicate:
                return lit.atom.args[0]
        return None

    # -- goals ------------------------------------------------------------------------------

    def _resolve_item(self, clause: _Clause, context: DialogueContext) -> str | None:
        for text, name in clause.items:
            if name:
                return name
            if text in _PRONOUNS:
                held = self._held(context.world)
                recent = [m for m in reversed(context.mentioned) if self._is_item(m)]
                if recent:
                    return recent[0]
                if held:
                    return held[0]
        return None

    def _goal(self, clause: _Clause, context: DialogueContext, location: str | None,
              values: dict[str, dict[str, ArgValue]],
              start: str | None = None) -> tuple[tuple[Literal, ...] | None, str]:
        intent = clause.intent or ""
        item = self._resolve_item(clause, context)
        destinations = [name for role, _, name in clause.places if role == "to" and name]
        here = any(role == "here" for role, _, _ in clause.places)
        if intent in ("go", "pick") and item and clause.items and intent == "go" and not \
                destinations:
            # "go to the cup": where the cup is.
            spot = self._where(item, context.world)
            if spot:
                destinations = [spot]
                item = None
        if intent in ("go", "pick") and item and destinations and self._says_to(clause):
            intent = "bring"  # "take X to Y", "move X to Y", "get X to Y"
        if intent == "pick" and clause.words[clause.verb_end:clause.verb_end + 1] in (
                ["me"], ["us"]) and destinations:
            intent = "bring"  # "get me the red cup"
        if intent == "return":
            if destinations:
                intent = "go"
            else:
                # Back to where this instruction started, or where the last one did.
                moved = start is not None and location != start
                target = start if moved else context.previous_location or self._home()
                if target is None:
                    return None, "where is back?"
                destinations, intent = [target], "go"
        if intent == "go":
            if not destinations and here and self._user():
                destinations = [self._user() or ""]  # "come here": to the person speaking
            if not destinations:
                home = self._home() if "home" in clause.words else None
                if home is None:
                    return None, "where to go?"
                destinations = [home]
            return self._effect_goal("go", {"place": destinations[0]}, clause, values)
        if intent == "pick":
            if item is None:
                return None, "what to pick up?"
            return self._effect_goal("pick", {"item": item}, clause, values)
        if intent in ("put", "bring"):
            if item is None:
                held = self._held(context.world)
                item = held[0] if held and intent == "put" else None
            if item is None:
                return None, f"what to {intent}?"
            if not destinations:
                if intent == "bring" and any(w in _SELF_WORDS for w in clause.words):
                    return self._effect_goal("pick", {"item": item}, clause, values)
                if intent == "put" and (here or "down" in clause.words) and location:
                    destinations = [location]
                elif intent == "bring":
                    return self._effect_goal("pick", {"item": item}, clause, values)
                else:
                    return None, f"where to put {item}?"
            facts: list[Literal] = []
            items = [n for _, n in clause.items if n] or [item]
            for one in dict.fromkeys(items):
                goal = self._effect_goal("bring", {"item": one, "place": destinations[0]},
                                         clause, values)
                if goal[0] is None:
                    goal = self._effect_goal("put", {"item": one, "place": destinations[0]},
                                             clause, values)
                if goal[0] is None:
                    return goal
                facts += goal[0]
            return tuple(facts), ""
        if intent == "look":
            target = item or next((name for _, _, name in clause.places if name), None)
            if target is None:
                return None, "what to look at?"
            return self._effect_goal("look", {"item": target}, clause, values)
        if intent == "say":
            message = self._message(clause)
            if not message:
                return None, "what to say?"
            return self._effect_goal("say", {"value": message}, clause, values)
        if intent == "wait":
            duration = self._duration(clause)
            if duration is None:
                return None, "how long to wait?"
            return self._effect_goal("wait", {"value": duration}, clause, values)
        return self._effect_goal(intent, {}, clause, values)

    def _state_goal(self, clause: _Clause, context: DialogueContext) -> tuple[
            tuple[Literal, ...] | None, str]:
        """Goals stated as facts: "make sure the cup is not on the table"."""
        words = clause.words
        negated = any(w in ("not", "no", "isn't", "aren't", "never") for w in words) or \
            "no longer" in " ".join(words)
        item = self._resolve_item(clause, context)
        places = [name for _, _, name in clause.places if name]
        slots: dict[str, object] = {}
        intent = "go"
        if item and places:
            slots, intent = {"item": item, "place": places[0]}, "put"
        elif item and any(w in ("holding", "hold", "have", "carrying", "carry") for w in words):
            slots, intent = {"item": item}, "pick"
        elif places and not item:
            slots = {"place": places[0]}
        else:
            return None, "what should hold?"
        goal, why = self._effect_goal(intent, slots, clause, {})
        if goal is None and intent == "put":
            goal, why = self._effect_goal("bring", slots, clause, {})
        if goal is None:
            return None, why
        return tuple(Literal(lit.atom, positive=not negated) for lit in goal), ""

    def _says_to(self, clause: _Clause) -> bool:
        return any(w in ("to", "into", "onto") for w in clause.words[clause.verb_end:])

    def _where(self, item: str, world: World) -> str | None:
        for fact in world.facts:
            if len(fact.args) == 2 and fact.args[0] == item and not self._is_item(fact.args[1]):
                return fact.args[1]
        return None

    def _home(self) -> str | None:
        found = self.index.phrases.get(("home",))
        return max(found, key=lambda n: found[n]) if found else None

    def _message(self, clause: _Clause) -> str:
        text = " ".join(clause.original[clause.verb_end:])
        if clause.words[clause.verb_end - 1:clause.verb_end] in (["tell"], ["greet"]):
            text = re.sub(r"^(?:me|us|them|him|her|you|everyone|everybody|all|the (?:user|team|"
                          r"people|guests|room|visitors?))\s+", "", text, flags=re.I)
        text = re.sub(r"^(?:that|out loud|aloud|the words?|the message)\s+", "", text, flags=re.I)
        text = re.sub(r"\s+(?:out loud|aloud)$", "", text, flags=re.I)
        text = re.sub(r"\s+to (?:me|us|them|him|her|you|everyone|everybody|all|the (?:user|team|"
                      r"people|guests|room|visitors?))$", "", text, flags=re.I)
        return text.strip(" \"'")

    def _duration(self, clause: _Clause) -> float | None:
        words = clause.words
        for i in range(clause.verb_end, len(words)):
            found = parse_number(words, i)
            if found is None:
                continue
            value, used = found
            while i + used < len(words) and words[i + used] in ("a", "an", "of"):
                used += 1  # "half a minute", "a couple of seconds"
            unit = words[i + used] if i + used < len(words) else "seconds"
            scale = UNIT_SECONDS.get(unit, 1) or 1
            return value * scale
        return None

    def _effect_goal(self, intent: str, slots: Mapping[str, object], clause: _Clause,
                     values: dict[str, dict[str, ArgValue]]) -> tuple[
                         tuple[Literal, ...] | None, str]:
        """The effect of the first capability for `intent` that can take the slots."""
        caps = self.capabilities_for(intent)
        for cap in caps:
            goal = self._bind_effect(cap, slots)
            if goal is not None:
                self._clause_values(cap, clause, values)
                return (Literal(goal),), ""
        if not caps:
            return None, f"this robot has no capability to {intent}"
        return None, f"no capability to {intent} with these objects"

    def _bind_effect(self, cap: Capability, slots: Mapping[str, object]) -> Atom | None:
        params = {p.name: p for p in cap.parameters}
        best: tuple[int, Atom] | None = None
        for effect in cap.add_effects:
            binding: dict[str, str] = {}
            filled = set()
            ok = True
            for arg in effect.args:
                p = params.get(arg)
                if p is None:
                    binding[arg] = arg  # a constant (return_to_home's home)
                    continue
                chosen = None
                for slot, value in slots.items():
                    if slot in filled:
                        continue
                    if slot == "value" and p.is_value:
                        chosen = value_label(p.check_value(value), p.type) if isinstance(
                            value, (int, float, str)) else None
                    elif slot in ("item", "place") and not p.is_value and isinstance(
                            value, str) and self._object_type_ok(value, p.type):
                        chosen = value
                    if chosen is not None:
                        filled.add(slot)
                        break
                if chosen is None:
                    ok = False
                    break
                binding[arg] = chosen
            if not ok or filled != set(slots):
                continue
            atom = Atom(effect.predicate, tuple(binding[a] for a in effect.args))
            score = len(filled)
            if best is None or score > best[0]:
                best = (score, atom)
        if best is None and not slots and cap.add_effects:
            effect = cap.add_effects[0]
            if all(a not in params for a in effect.args):
                return effect
        return best[1] if best else None

    def _clause_values(self, cap: Capability, clause: _Clause,
                       values: dict[str, dict[str, ArgValue]]) -> None:
        """Values the words fix for parameters of `cap`: choices, speed percentages."""
        words = clause.words
        for p in cap.robot_parameters():
            if not p.is_value:
                continue
            if p.choices is not None:
                for w in words:
                    if w in {str(c).lower() for c in p.choices} and w != str(p.default).lower():
                        values.setdefault(cap.name, {})[p.name] = p.check_value(w)
            if p.type == "float" and p.max is not None and "speed" in (
                    p.name + " " + p.description).lower():
                speed = _speed(words, p)
                if speed is not None:
                    values.setdefault(cap.name, {})[p.name] = speed


def _speed(words: list[str], param: Param) -> float | None:
    text = " ".join(words)
    m = re.search(r"(\d+(?:\.\d+)?)\s*(?:percent|%)", text)
    if m:
        return _clamp(float(m.group(1)) / 100, param)
    for i, w in enumerate(words):
        if w in ("percent", "%") and i > 0:
            found = parse_number(words, i - 1)
            if found:
                return _clamp(found[0] / 100, param)
    if re.search(r"\b(?:full|max|maximum|top) speed\b|\bas fast as\b", text):
        return param.max
    if re.search(r"\bhalf speed\b", text):
        return _clamp(0.5 * (param.max or 1), param)
    return None


def _clamp(value: float, param: Param) -> float:
    if param.min is not None:
        value = max(value, param.min)
    if param.max is not None:
        value = min(value, param.max)
    return value


def interpret_request(text: str, domain: Domain, world: World,
                      context: DialogueContext | None = None) -> GoalSpec:
    """Interpret `text` for a domain and world with the rules interpreter."""
    return RulesInterpreter(domain, world).interpret(text, context or DialogueContext(world=world))
