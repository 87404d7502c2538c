# SPDX-License-Identifier: MIT
"""Readings of one clause: the capability it asks for and the arguments its words fill.

Every way the domain's vocabulary offers to read the clause's verb (see vocabulary.py) is
scored: the verb match, each literal word of the template found, each parameter a mention or a
value fills, minus every content word nothing explains and every mentioned object nothing uses.
The most specific reading wins, so a built-in verb never takes a clause that a domain phrase
explains better, and a reading that leaves words unexplained is `not_understood`, never a plan.
"""

from __future__ import annotations

import dataclasses
import re
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field

from lingua_pddl.domain import ROOT_TYPE, ArgValue, Capability, Domain, Param
from lingua_pddl.errors import CapabilityError
from lingua_pddl.goals.clauses import Clause
from lingua_pddl.goals.lexicon import (
    ACT_NOUNS,
    FUNCTION_WORDS,
    LIGHT_VERBS,
    NOMINAL_SUFFIXES,
    OPPOSITE_STATE,
    PARTICLES,
    PREPOSITIONS_GOAL,
    PREPOSITIONS_SOURCE,
    QUALITY_NOUNS,
    SAME_STATE,
    SELF_WORDS,
    SYNSETS,
)
from lingua_pddl.goals.mentions import SYNONYMS, Mention
from lingua_pddl.goals.quantities import Quantity, clock_part, convert, param_unit
from lingua_pddl.goals.spec import Ambiguity
from lingua_pddl.goals.vocabulary import (
    NEEDS_DESTINATION,
    PUT,
    PUT_VERBS,
    Template,
    VerbEntry,
    Vocabulary,
    product_forms,
)
from lingua_pddl.goals.words import base_forms, same_word, words_of

UNKNOWN = -3.0  # a content word nothing explains
UNUSED = -3.0  # an object mentioned that no parameter takes
FILLED, PLANNING_FILLED, UNFILLED = 2.0, 1.5, -1.0
OWN_PLACE = 0.9  # a destination an attribute of the object gives ("table: table_5")
LITERAL, MISSING_LITERAL, ABSORBED = 2.0, -0.3, 0.2
SOURCE_BONUS = {"phrase": 0.3, "name": 0.2, "role": 0.1, "description": 0.0, "choice": 0.0,
                "product": 0.0}
_GOAL_NAMES = frozenset({"destination", "to", "target", "goal", "surface", "location", "place",
                         "where", "dest", "recipient", "customer", "person", "patient", "guest"})
_SOURCE_NAMES = frozenset({"from", "source", "origin", "start", "at"})

# (mention, parameter type) -> the objects of that type the mention can mean, or () when none.
Resolve = Callable[[Mention, str], tuple[str, ...]]


@dataclass(frozen=True, slots=True)
class Parse:
    """A clause with what was found in it: the words to read, mentions and numbers."""

    clause: Clause
    words: list[str]
    start: int  # first word after politeness and connectives
    end: int
    mentions: tuple[Mention, ...]
    quantities: tuple[Quantity, ...]


@dataclass(slots=True)
class Reading:
    """One way of reading a clause: a capability with the arguments its words give."""

    capability: str
    template: Template
    score: float
    objects: dict[str, tuple[str, ...]] = field(default_factory=dict)
    every: set[str] = field(default_factory=set)  # parameters for which all objects are meant
    values: dict[str, ArgValue] = field(default_factory=dict)
    mentions: dict[str, Mention] = field(default_factory=dict)  # parameter -> its mention
    # parameter -> the objects of each member of a coordination, in the order said
    sequence: dict[str, list[tuple[str, ...]]] = field(default_factory=dict)
    explained: set[int] = field(default_factory=set)
    unknown: list[str] = field(default_factory=list)
    unused: list[Mention] = field(default_factory=list)
    problems: list[str] = field(default_factory=list)
    missing: list[str] = field(default_factory=list)  # value parameters no word gave
    ambiguous: list[Ambiguity] = field(default_factory=list)
    verb: tuple[int, ...] = ()  # positions of the verb's words
    text_start: int = 1 << 30  # where a message starts (its words are not checked)
    text_end: int = 1 << 30  # where it ends ("... on the whiteboard" is where, not what)
    literal_at: dict[int, str] = field(default_factory=dict)  # position -> literal it matched
    text_from_rest: bool = False  # the message is what was left, not a quote or after ":"

    @property
    def valid(self) -> bool:
        """True when nothing keeps this reading from becoming a goal."""
        return not self.unknown and not self.problems and not self.unused


def match_verbs(parse: Parse, vocab: Vocabulary) -> list[tuple[VerbEntry, tuple[int, ...]]]:
    """Verb entries that match the clause's first words, with the positions they cover."""
    words, p = parse.words, parse.start
    if p >= parse.end:
        return []
    out: list[tuple[VerbEntry, tuple[int, ...]]] = []
    taken_by_mentions = {i for m in parse.mentions for i in span_of(m, words)}
    # A request's verb is never in its -s form: "lights off" names the lights.
    plural_noun = words[p].endswith("s") and words[p] not in vocab.verbs and any(
        m.start == p and m.candidates and not m.pronoun for m in parse.mentions)
    for entry in ([] if plural_noun else vocab.entries(words[p])):
        positions = _verb_positions(entry.words, words, p, parse.end, taken_by_mentions)
        if positions is not None:
            out.append((entry, _with_act_noun(entry, positions, words, parse.end,
                                              taken_by_mentions)))
    # "make an announcement", "run a thermal check", "do a load test": a light verb and the
    # noun of the act, maybe after a word or two that say how; "(I need) a gravity reading
    # from fermenter 1": the noun phrase of what a capability makes, said alone.
    if words[p] in LIGHT_VERBS or words[p] in ("a", "an", "some", "another"):
        q = p + 1
        while q < parse.end and words[q] in ("a", "an", "the", "some", "quick", "short",
                                             "new", "full", "final", "fresh", "another",
                                             "second", "any", "more"):
            q += 1
        if words[p] not in LIGHT_VERBS and q < parse.end:
            out += _product_alone(parse, vocab, q)
        for r in range(q, min(parse.end, q + 3)):
            if words[p] not in LIGHT_VERBS and r > q:
                break  # said alone, the noun comes first
            for entry in vocab.entries(words[r]):
                if entry.template.source == "product" and len(entry.words) == 1 and \
                        r + 1 < parse.end and words[r + 1] in ACT_NOUNS and \
                        not any(m.start <= r < m.end and m.candidates and
                                m.words != (words[r],) for m in parse.mentions):
                    out.append((VerbEntry(entry.words, entry.template, entry.weight - 0.5,
                                          entry.synonym), (*range(p, r), r, r + 1)))
            if words[p] not in LIGHT_VERBS:
                continue
            found = []
            for entry in vocab.entries(words[r]):
                positions = _verb_positions(entry.words, words, r, parse.end, taken_by_mentions)
                if positions is not None and (len(entry.words) > 1 or entry.template.source in (
                        "choice",)):
                    found.append((entry, positions))
            for stem in verb_stems(words[r]):
                for entry in vocab.entries(stem):
                    if len(entry.words) == 1 and same_word(entry.words[0], stem):
                        found.append((entry, (r,)))
            for entry, positions in found:
                weighted = VerbEntry(entry.words, entry.template, entry.weight - 0.5,
                                     entry.synonym)
                out.append((weighted, (p, *range(q, r), *positions) if r == q else
                            (p, *positions)))
    out += _given_act(parse, vocab, taken_by_mentions)
    return out


def _product_alone(parse: Parse, vocab: Vocabulary, q: int
                   ) -> list[tuple[VerbEntry, tuple[int, ...]]]:
    """What a capability makes, said alone: "(I'd like) a photo of the airlock".

    Before what it is of or for, or at the end: "an inventory list for node 2".
    """
    words, end = parse.words, parse.end
    # (a word of what objects have names none: "an inventory" of inventory_list(module))
    in_objects = {i for m in parse.mentions if m.candidates and not m.pronoun and not all(
        w in vocab.part_nouns for w in m.words) for i in range(m.start, m.end)}
    out: list[tuple[VerbEntry, tuple[int, ...]]] = []
    # "a scan of box 9": "scan" also says the scan station, but what follows is what it is of
    of = q + 1 < end and words[q + 1] == "of" and all(
        m.words == (words[q],) and not any(words_of(c) == m.words for c in m.candidates)
        for m in parse.mentions if m.start <= q < m.end)
    for entry in vocab.entries(words[q]):
        if entry.template.source != "product" or len(entry.words) != 1 or (
                q in in_objects and not of):
            continue
        cap = vocab.domain.capability(entry.template.capability)
        made = product_forms(cap) if cap is not None else frozenset()
        r = q + 1
        if r < end and r not in in_objects and base_forms(words[r]) & made:
            r += 1  # "an inventory list": both words name what it makes
        if r == q + 1 and r < end and words[r] in ACT_NOUNS:
            continue  # "a gravity reading": the act noun's own reading
        if r < end and words[r] not in ("of", "for", "on", "from", "in", "at", ","):
            continue
        inside = any(m.start <= q and r <= m.end and m.narrowed_by is not None
                     for m in parse.mentions if m.candidates)
        # ("a thermal image of bay 2" names bay 2 as what has a thermal image: its words
        # are the mention's)
        out.append((VerbEntry(entry.words, entry.template, entry.weight - 0.5, entry.synonym),
                    () if inside else (*range(parse.start, q), *range(q, r))))
    return out


def _given_act(parse: Parse, vocab: Vocabulary, taken: set[int]
               ) -> list[tuple[VerbEntry, tuple[int, ...]]]:
    """"give room 202 a knock", "give the van a wash": the act done to what is named."""
    words, p = parse.words, parse.start
    if words[p] != "give":
        return []
    out: list[tuple[VerbEntry, tuple[int, ...]]] = []
    # "give the fern 150 ml of water": what is given, after how much of it
    given = next((m for m in parse.mentions if m.start == p + 1 and m.candidates), None)
    amount = next((q for q in parse.quantities if given is not None and q.start == given.end),
                  None)
    if amount is not None:
        r = amount.end + (amount.end < parse.end and words[amount.end] == "of")
        alone = r not in taken or any(m.start == r and m.end == r + 1 for m in parse.mentions)
        if r < parse.end and alone and (r + 1 == parse.end or words[r + 1] in (
                ",", "please", "now")):
            for entry in vocab.entries(words[r]):
                if len(entry.words) == 1:
                    out.append((VerbEntry(entry.words, entry.template, entry.weight - 0.5,
                                          entry.synonym), (p, *range(amount.end, r + 1))))
    # "give the bike a wash" (a wash bay): "a wash" names no place, it is the act
    indefinite = {m.start + 1 for m in parse.mentions if m.end == m.start + 2 and
                  words[m.start] in ("a", "an")}
    for r in range(p + 3, min(parse.end, p + 9)):
        if words[r - 1] not in ("a", "an") or (r in taken and r not in indefinite) or not any(
                m.start == p + 1 and m.end == r - 1 and m.candidates for m in parse.mentions):
            continue
        lead = [r - 1]
        # "give the skis a fresh coat of wax": the act after how much of it
        k = r + (words[r] in ("good", "fresh", "quick", "thorough", "light", "new", "final",
                              "proper", "second"))
        act = r
        if k + 2 < parse.end and words[k + 1] == "of" and words[k] in (
                "coat", "layer", "dose", "splash", "spray"):
            lead, act = list(range(r - 1, k + 2)), k + 2
        for stem in verb_stems(words[act]):
            for entry in vocab.entries(stem):
                if same_word(entry.words[0], stem) and all(
                        w in PREPOSITIONS_GOAL or w in PARTICLES for w in entry.words[1:]):
                    # (over "a wash" as a place the bike is given to: "give A B" gives
                    # B to A, and no place is given)
                    weight = entry.weight + (1.5 if act in indefinite else -0.5)
                    out.append((VerbEntry(entry.words[:1], entry.template, weight,
                                          entry.synonym), (p, *lead, act)))
    return out


def span_of(mention: Mention, words: Sequence[str]) -> list[int]:
    """The positions a mention's words take.

    Without a particle inside an exception: in "fly everything out except the chandelier",
    "out" is the verb's.
    """
    return [i for i in range(mention.start, mention.end) if not (
        mention.excluded and words[i] in PARTICLES and words[i] not in mention.words)]


def _with_act_noun(entry: VerbEntry, positions: tuple[int, ...], words: list[str], end: int,
                   taken: set[int]) -> tuple[int, ...]:
    """A product noun's positions with the noun of the act after it ("gravity reading")."""
    after = positions[-1] + 1
    if entry.template.source == "product" and after < end and words[after] in ACT_NOUNS and \
            after not in taken:
        return (*positions, after)
    return positions


def verb_stems(noun: str) -> list[str]:
    """The verbs a noun of an act may be made from ("announcements" -> announce)."""
    stems = []
    singular = noun[:-1] if noun.endswith("s") and len(noun) > 4 else noun  # announcements
    for suffix in NOMINAL_SUFFIXES:
        if suffix and singular.endswith(suffix) and len(singular) - len(suffix) >= 3:
            stem = singular[: -len(suffix)]
            stems += [stem, stem + "e"]
    return [*stems, noun]


def _verb_positions(verb: tuple[str, ...], words: list[str], p: int, end: int,
                    taken: set[int]) -> tuple[int, ...] | None:
    if not same_word(verb[0], words[p]) and verb[0] != words[p]:
        return None
    positions = [p]
    q = p + 1
    for part in verb[1:]:
        if q < end and same_word(part, words[q]):
            positions.append(q)
            q += 1
            continue
        if part in PARTICLES:
            # "switch the lights off", "pick it up": the particle after the object.
            later = next((k for k in range(q, end) if words[k] == part and k not in taken), None)
            if later is None:
                return None
            positions.append(later)
            continue
        # A word of a longer verb phrase ("put the lid on") may follow a determiner.
        later = next((k for k in range(q, min(end, q + 3)) if same_word(part, words[k])), None)
        if later is None:
            return None
        positions.append(later)
        q = later + 1
    return tuple(positions)


def _word_matches(literal: str, word: str) -> bool:
    if same_word(literal, word):
        return True
    for form in base_forms(word):
        if any(same_word(literal, s) for s in SYNONYMS.get(form, ()) if " " not in s):
            return True
        if any(same_word(literal, q) for q in QUALITY_NOUNS.get(form, ())):
            return True
    return False


def _absorbed(word: str, absorbed: frozenset[str]) -> bool:
    """True when a word, or a synonym of it, is one of the capability's own words."""
    forms = base_forms(word)
    if forms & absorbed:
        return True
    return any(base_forms(s) & absorbed for f in forms for s in SYNONYMS.get(f, ())
               if " " not in s)


def _prep_class(prep: str) -> str:
    if prep in PREPOSITIONS_SOURCE:
        return "source"
    if prep in ("with", "using"):
        return "with"
    if prep in ("for",):
        return "for"
    if prep in ("by",):
        return "by"
    if prep in PREPOSITIONS_GOAL:
        return "goal"
    return ""


def _expected_class(cap: Capability, param: Param, template: Template, vocab: Vocabulary
                    ) -> str | None:
    """The preposition class the words should give this parameter, or None when any fits."""
    for name, prep in template.slots:
        if name == param.name:
            return _prep_class(prep)
    roles = vocab.roles.get(cap.name)
    if roles is not None:
        if roles.move == param.name or (roles.put and roles.put[1] == param.name):
            return "goal"
        if roles.take == param.name or (roles.put and roles.put[0] == param.name):
            return ""
    if param.planning_only and vocab.robot_at and (roles is None or roles.move is None) and any(
            a.predicate == vocab.robot_at and a.args == (param.name,) for a in cap.preconditions):
        return None  # where the robot does it (not where a move starts): "in tunnel 2"
    words = set(re.split(r"[_\W]+", param.name.lower()))
    if words & _SOURCE_NAMES:
        return "source"
    if words & _GOAL_NAMES:
        return "goal"
    return None


def read_capability(parse: Parse, entry: VerbEntry, verb: tuple[int, ...], domain: Domain,
                    vocab: Vocabulary, resolve: Resolve,
                    inherited: Mapping[str, ArgValue] | None = None,
                    belongs: Callable[[str, str, str], str | None] | None = None
                    ) -> Reading | None:
    """Score one reading of the clause: `entry`'s capability with the arguments the words give.

    `inherited` are values a clause without its own verb keeps from the previous one ("paint
    the bracket red, then the frame"). `belongs(obj, parameter, type)` is the object of that
    type an attribute of `obj` ties it to ("table: table_5"), if any.

    Returns None when the capability is not in the domain (a tag filter removed it).
    """
    template = entry.template
    cap = domain.capability(template.capability)
    if cap is None:
        return None
    words = parse.words
    reading = Reading(capability=cap.name, template=template,
                      score=entry.weight + SOURCE_BONUS[template.source], verb=verb)
    explained = reading.explained
    explained.update(verb)
    # Literal words of the template ("the lid" of "take the lid off the {tray}"); words of
    # mentions only when no other word fits ("refill the water tank").
    in_mentions = {i for m in parse.mentions if m.candidates
                   for i in range(m.start, m.end)}
    literal_at = reading.literal_at
    for literal in template.literals:
        free = [i for i in range(parse.start, parse.end) if i not in explained and
                _word_matches(literal, words[i])]
        at = next((i for i in free if i not in in_mentions), free[0] if free else None)
        if at is None:
            reading.score += MISSING_LITERAL
        else:
            explained.add(at)
            literal_at[at] = literal
            reading.score += LITERAL
    _fill_values(parse, cap, template, reading, text=False, inherited=inherited)
    # The noun of what the capability makes, said with its verb, counts as a word of it
    # ("log the temperature": measure_temperature makes temperature_logged).
    made = product_forms(cap)
    named = {i for m in parse.mentions if m.candidates and not m.pronoun and not all(
        w in vocab.part_nouns for w in m.words) for i in range(m.start, m.end)}
    for i in range(parse.start, parse.end):
        if made and i not in explained and i not in reading.verb and i not in named and \
                base_forms(words[i]) & made and template.source != "product":
            explained.add(i)
            reading.score += LITERAL
            break
    _fill_objects(parse, cap, template, vocab, reading, resolve, entry.synonym)
    _constant_pronouns(cap, domain, reading, resolve)
    # A message is what is left after the verb and the objects: "tell Nurse Omar that Noah is
    # awake" pages Nurse Omar with "Noah is awake"; objects inside a message are its words.
    _fill_values(parse, cap, template, reading, text=True, inherited=inherited,
                 synonym=entry.synonym, own=vocab.words.get(cap.name, frozenset()))
    message = [p.name for p in cap.parameters if p.type == "text" and not p.choices
               and p.name in reading.values]
    if message:
        # Objects inside a message are its words; those between the verb and the message are
        # who hears it ("tell the visitors 'the gallery is open'").
        kept = []
        for mention in reading.unused:
            if mention.start >= reading.text_start or (
                    verb and mention.start > verb[-1] and mention.end <= reading.text_start
                    and words[verb[0]] in _TELLING):
                reading.score -= UNUSED
            else:
                kept.append(mention)
        reading.unused = kept
    # A parameter the effects need and no word fills makes the reading less specific.
    for param in cap.parameters:
        if not param.is_value and not param.planning_only and param.name not in \
                reading.objects and any(param.name in a.args for a in cap.add_effects):
            reading.score += UNFILLED
    for name, mention in reading.mentions.items():
        # A literal that is the filled object's own name or type ("pick tote" for "tote 3")
        # was counted twice; "remove the tags from both mugs" keeps both.
        filled = cap.param(name)
        own = {f for t in (domain.ancestors(filled.type) if filled else ()) for w in words_of(t)
               for f in base_forms(w)}
        own |= {f for o in reading.objects.get(name, ()) for w in words_of(o)
                for f in base_forms(w)}
        for i in range(mention.start, mention.end):
            if i in literal_at and base_forms(literal_at[i]) & own:
                reading.score -= LITERAL
    roles = vocab.roles.get(cap.name)
    if template.role == PUT and roles is not None and roles.put and \
            cap.param(roles.put[1]) is None:
        # The place is fixed ("file the umbrella" puts it in the lost and found): a mention of
        # it says so.
        fixed = roles.put[1]
        taken = list(reading.mentions.values())
        said = next((m for m in parse.mentions if fixed in m.candidates and m not in taken),
                    None)
        if said is not None:
            if said in reading.unused:
                reading.unused.remove(said)
                reading.score -= UNUSED
            reading.score += FILLED
            reading.objects.setdefault(fixed, (fixed,))
    # A "bring" or "give" verb puts something somewhere only when the words name where.
    verb_words = [words[i] for i in verb]
    if template.role == PUT and template.verb[0] in ("bring", "give") and verb_words and any(
            " ".join((form, *verb_words[1:])) in NEEDS_DESTINATION
            for form in base_forms(verb_words[0])):
        assert roles is not None and roles.put is not None
        destination = roles.put[1]
        where = cap.param(destination)
        me: tuple[str, ...] = ()
        if destination not in reading.objects and where is not None and base_forms(
                words[verb[0]]) & {"fetch", "bring"}:
            # "fetch the paper": bring it to the one who asks, when the world has them.
            me = resolve(Mention(-1, -1, "me", pronoun="user"), where.type)
        if not me and destination not in reading.objects and where is not None and \
                belongs is not None:
            # "take the little salad out": to the table it is for (`table: table_5`).
            tied = {belongs(o, destination, where.type) or ""
                    for o in reading.objects.get(roles.put[0], ())}
            if len(tied) == 1 and "" not in tied:
                reading.objects[destination] = (tied.pop(),)
                # Less than a place said ("take the salad" picks it up), unless a particle
                # says it goes somewhere ("take the salad out").
                outward = any(words[i] == "out" and (
                    i + 1 >= parse.end or words[i + 1] not in ("of", "from"))
                    for i in range(parse.start, parse.end))
                reading.score += OWN_PLACE * (2 if outward else 1)
        if me:
            reading.objects[destination] = me
            reading.score += PLANNING_FILLED
        elif destination not in reading.objects:
            reading.score -= 5
            reading.problems.append("where to?")
    # Words nothing explains.
    absorbed = vocab.words.get(cap.name, frozenset())
    adjacent_particle = verb[-1] + 1 if verb else -1
    phrase_words = (*template.verb, *template.literals)
    # ("music off" is no "put some music on" of play_music, whichever phrase was matched)
    switched = {w for phrase in cap.phrases for w in words_of(phrase) if w in ("on", "off")}
    for i in range(parse.start, parse.end):
        if i in explained:
            continue
        w = words[i]
        if w in _PARTICLE_OPPOSITE and (
                (_PARTICLE_OPPOSITE[w] in phrase_words and w not in phrase_words) or
                switched == {_PARTICLE_OPPOSITE[w]}) and \
                not any(m.start <= i < m.end for m in parse.mentions):
            # "lights off" is no "switch on the suction": the phrase says the other way
            reading.unknown.append(w)
            reading.score += UNKNOWN
            continue
        if w in FUNCTION_WORDS or w in (",", ":", '"', "'s") or w in SELF_WORDS:
            if i == adjacent_particle and w in PARTICLES and w not in ("up", "down", "back",
                                                                       "over", "out", "in"):
                reading.score -= 1.5
            continue
        if _absorbed(w, absorbed) or any(_word_matches(a, w) for a in template.literals):
            reading.score += ABSORBED
            explained.add(i)
            continue
        reading.unknown.append(w)
        reading.score += UNKNOWN
    _particle_states(parse, cap, reading)
    return reading


# A particle said against the opposite one in a phrase ("switch on ..." read from "... off").
_PARTICLE_OPPOSITE = {"on": "off", "off": "on", "up": "down", "down": "up", "in": "out",
                      "out": "in"}


def _constant_pronouns(cap: Capability, domain: Domain, reading: Reading,
                       resolve: Resolve) -> None:
    """An "it" that means a constant the capability is about is no unused word.

    "go to the cold room and set it to 4 °C": `set_cold_room` needs robot_at(cold_room).
    """
    if not reading.unused:
        return
    names = {p.name for p in cap.parameters}
    about = {a for atom in (*cap.preconditions, *cap.add_effects, *cap.delete_effects)
             for a in atom.args if a not in names}
    constants = [c for c in domain.constants if c.name in about]
    for mention in list(reading.unused):
        if mention.pronoun == "it" and any(c.name in resolve(mention, c.type)
                                           for c in constants):
            reading.unused.remove(mention)
            reading.score -= UNUSED


def _particle_states(parse: Parse, cap: Capability, reading: Reading) -> None:
    """A particle that says the opposite of what the capability makes rules the reading out.

    "put your arm out" never folds the arm, though "put" may mean stow: "out" is unfolded,
    and `fold_arm` makes `arm_folded` true.
    """
    words = parse.words
    starts = {m.start for m in parse.mentions if m.candidates}
    made = [(words_of(a.predicate), True) for a in cap.add_effects] + [
        (words_of(a.predicate), False) for a in cap.delete_effects]
    for i in range(parse.start, parse.end):
        w = words[i]
        if w not in PARTICLES or w not in SAME_STATE or i + 1 in starts or i + 2 in starts \
                or any(m.start <= i < m.end for m in parse.mentions):
            continue
        same = {f for s in SAME_STATE[w] for f in base_forms(s)}
        opposite = {f for s in SAME_STATE[w] for o in OPPOSITE_STATE.get(s, ())
                    for f in base_forms(o)}
        for pred_words, adds in made:
            forms = {f for p in pred_words for f in base_forms(p)}
            agrees, contradicts = bool(forms & same), bool(forms & opposite)
            if agrees == contradicts:
                continue
            if agrees != adds:
                reading.unknown.append(w)
                reading.score += UNKNOWN
                return


def _fill_values(parse: Parse, cap: Capability, template: Template, reading: Reading,
                 text: bool, inherited: Mapping[str, ArgValue] | None = None,
                 synonym: bool = False, own: frozenset[str] = frozenset()) -> None:
    """Fill value parameters: messages (`text`) after the objects, the others before.

    A message that is the rest of the clause (not a quote, not after a colon) needs a verb of
    saying, or the capability's own verb (not a synonym of another sense: "take the burger
    to table 4" is no message to show).
    """
    words = parse.words
    explained = reading.explained
    used_quantities: set[int] = set()
    for param in cap.robot_parameters():
        if not param.is_value or (param.type == "text" and not param.choices) != text:
            continue
        if param.choices is not None:
            # "mince the onion" and "chop it into slices" give the choice minced or sliced;
            # a verb's word may be the choice, a particle too ("switch the lights off").
            found = None
            for i in range(parse.start, parse.end):
                for c in param.choices:
                    said = words_of(str(c))
                    span = range(i, i + len(said))
                    if span.stop > parse.end or not all(
                            k not in explained or words[k] in PARTICLES or k in reading.verb
                            for k in span):
                        continue
                    if all(_is_choice(words[k], w) for k, w in zip(span, said)):
                        found = (span, c)
                        break
                if found:
                    break
            if found is not None:
                span, choice = found
                reading.values[param.name] = choice
                explained.update(span)
                unit = next((q for q in parse.quantities if q.start == span.start and
                             q.end > span.stop), None)
                if unit is not None and param.type in ("int", "float") and \
                        convert(unit, param) == choice:
                    explained.update(range(unit.start, unit.end))  # "at 60 °C"
                    used_quantities.add(unit.start)
                reading.score += FILLED
                continue
        elif param.type in ("int", "float"):
            if _fill_number(parse, param, reading, used_quantities):
                continue
        elif param.type == "text":
            before = set(reading.explained)
            message = _text_value(parse, template, reading, own)
            saying = bool(reading.verb) and bool(
                base_forms(parse.words[reading.verb[0]]) & (_SAY_VERBS | _TELLING))
            writing = saying or (bool(reading.verb) and bool(
                base_forms(parse.words[reading.verb[0]]) & _WRITING))
            slotted = any(name == param.name for name, _ in template.slots)
            # "print a customs declaration for the green box": what is written down is no
            # request about the world's objects (a verb of saying may tell of them).
            about = reading.text_from_rest and not saying and any(
                m.candidates and not m.pronoun and reading.text_start <= m.start <
                reading.text_end
                for m in parse.mentions)
            # "put {message} on the screen" said without the screen: "put your tray out"
            unplaced = not writing and bool(template.literals) and not any(
                base_forms(w) & set(template.literals) for w in words[parse.start:parse.end])
            if message and reading.text_from_rest and (about or unplaced or (not writing and (
                    synonym or (template.source == "phrase" and not slotted)))):
                # A verb of another sense, or a phrase without this slot ("seal {container}"
                # and a seal number): its words are no message, and stay to be read.
                message = ""
                reading.text_from_rest = False
                reading.text_start = 1 << 30
                reading.explained.clear()
                reading.explained.update(before)
            if message:
                reading.values[param.name] = message
                reading.score += FILLED
                if reading.text_from_rest and not saying and template.source != "phrase":
                    # The rest of a clause is a message only after a verb of saying or a
                    # phrase's {slot}: "get Dr. Patel a latte" is no reminder "a latte".
                    reading.score -= 2.5
                continue
        elif param.type == "bool":
            at = next((i for i in range(parse.start, parse.end) if words[i] in (
                "true", "false", "yes", "no")), None)
            if at is not None:
                reading.values[param.name] = words[at] in ("true", "yes")
                explained.add(at)
                continue
        if inherited and param.name in inherited:
            reading.values[param.name] = inherited[param.name]
            continue
        if param.default is None and (param.choices is not None or param.type != "bool"):
            reading.problems.append(_missing_value(param))
            reading.missing.append(param.name)
    for value_name, value in list(reading.values.items()):
        checked = cap.param(value_name)
        assert checked is not None
        if (checked.type == "text" and not checked.choices) != text:
            continue
        try:
            reading.values[value_name] = checked.check_value(value)
        except CapabilityError as e:
            reading.problems.append(f"{cap.name}: {e.detail}")


def _is_choice(word: str, choice: str) -> bool:
    if word == choice:
        return True
    if len(word) < 3 or len(choice) < 3 or word in FUNCTION_WORDS:
        return False
    return same_word(word, choice)


def _missing_value(param: Param) -> str:
    if param.choices is not None:
        return f"which {param.name}: {' or '.join(str(c) for c in param.choices)}?"
    if param.type == "text":
        return f"what {param.name}?"
    dimension, _ = param_unit(param)
    unit = {"time": "how long", "percent": "by how much"}.get(dimension or "", "how much")
    return f"{unit} ({param.name})?"


def _fill_number(parse: Parse, param: Param, reading: Reading, used: set[int]) -> bool:
    name_words = f"{param.name} {param.description}".lower()
    own = {f for w in words_of(name_words) for f in base_forms(w)} - {
        "number", "of", "the", "a", "in", "how", "many"}
    words = parse.words
    # "no sugar", "without sugar": none of what the parameter counts.
    for i in range(parse.start, parse.end - 1):
        if words[i] in ("no", "without", "zero") and i not in reading.explained and \
                base_forms(words[i + 1]) & own:
            reading.values[param.name] = 0
            reading.explained.update((i, i + 1))
            reading.score += FILLED
            return True
    # "scene twelve, take three": a number right after the parameter's own name is its.
    named = [q for q in parse.quantities if q.start > 0 and q.start not in used and
             q.start not in reading.explained and same_word(words[q.start - 1], param.name)]
    ordered = named + [q for q in parse.quantities if q not in named]
    for q in ordered:
        if q.dimension == "clock" and q.start in used and clock_part(q, param) is not None:
            pass  # one time of day gives both the hour and the minute
        elif q.start in used or q.start in reading.explained:
            continue
        counted = q.end < len(words) and bool(base_forms(words[q.end]) & own)
        if q in named:
            reading.explained.add(q.start - 1)
        if parse.words[q.start] == "one" and q.unit is None and not counted:
            continue  # "the red one" (but "one sugar")
        value: float | None
        if "speed" in name_words and param.max is not None and param.max <= 1 and \
                q.dimension == "percent":
            value = q.value / 100
        else:
            value = convert(q, param)
        if value is None:
            continue
        used.add(q.start)
        reading.explained.update(range(q.start, q.end))
        if q.end < len(parse.words) and (parse.words[q.end] in ("speed", "off", "price")
                                         or counted):
            reading.explained.add(q.end)  # "two sugars", "12 copies"
        reading.values[param.name] = int(value) if param.type == "int" and float(
            value).is_integer() else value
        reading.score += FILLED
        return True
    # "full speed", "maximum brightness", "lowest power": the ends of the range. The noun
    # must be the parameter's own word (its name or description) or the only numbers asked.
    for i in range(parse.start, parse.end - 1):
        if i in reading.explained:
            continue
        end = {"full": "max", "max": "max", "maximum": "max", "top": "max", "highest": "max",
               "min": "min", "minimum": "min", "lowest": "min", "half": "half"}.get(words[i])
        if end is None or not (base_forms(words[i + 1]) & own or words[i + 1] in (
                "power", "level", "setting", "speed", "blast", "volume")):
            continue
        high = param.max
        low = param.min if param.min is not None else 0.0
        if end == "max" and high is not None:
            amount: float = high
        elif end == "min" and param.min is not None:
            amount = param.min
        elif end == "half" and high is not None:
            amount = max(low, high / 2) if "speed" in name_words or high <= 1 else (
                low + high) / 2
        else:
            continue
        reading.values[param.name] = int(amount) if param.type == "int" else amount
        reading.explained.update((i, i + 1))
        reading.score += FILLED
        return True
    if "speed" in name_words and param.max is not None and re.search(
            r"\bas fast as\b", " ".join(words[parse.start:parse.end])):
        reading.values[param.name] = param.max
        reading.explained.update(i for i in range(parse.start, parse.end)
                                 if words[i] in ("as", "fast", "possible", "you", "can"))
        reading.score += FILLED
        return True
    return False


_MESSAGE_LEAD = re.compile(r"^(?:that|out loud|aloud|the words?|the message|the following|"
                           r"this|something like|as|saying|reading|with the text)\s+", re.I)
_SAY_VERBS = frozenset(m for m in SYNSETS["say"] if " " not in m)
# Words that start no message said without quotes: connectives and negations.
_NOT_A_MESSAGE = frozenset({"but", "and", "or", "not", "except", "without", "unless", "then",
                            "never", "no"})
# Verbs of writing a text down: their object can be the rest of the clause too.
_WRITING = frozenset({"write", "log", "record", "note", "enter", "display", "show", "print",
                      "type", "post", "label", "mark", "tag", "sign", "spell", "message", "text",
                      "email", "page", "read"})
_HEARERS = frozenset({"him", "her", "them", "me", "us", "you", "everyone", "everybody"})
# Verbs whose object can be who hears the message.
_TELLING = frozenset({"tell", "inform", "remind", "notify", "ask", "warn", "greet", "call",
                      "phone", "radio", "text", "message", "page", "alert"})
# Words before a message that say it is one: "a label reading 'batch 7'", "a sign saying".
_INTRODUCERS = frozenset({"reading", "saying", "says", "titled", "called", "named", "labelled",
                          "labeled", "that", "with", "text", "words", "as", "message", "reads",
                          "read", "say", "stating", "states", "which", "word"})
# Who hears a message, said before it ("tell the cast fight call in five"): pronouns and the
# English nouns of groups of people.
_PEOPLE = (r"(?:user|users|team|people|guests?|room|visitors?|customers?|staff|shop|store|cast|"
           r"crew|class|group|audience|kids|children|residents?|patients?|workers?|players?|"
           r"students?|family|folks|guys|nurses?|doctors?|keepers?|owners?|managers?|boss|"
           r"operators?|drivers?|public|crowd|room|floor|office|house|company|band|"
           r"actors?|dancers?|musicians?|growers?|farmers?|pickers?|engineers?|technicians?|"
           r"cooks?|chefs?|waiters?|servers?|cleaners?|pilots?|passengers?)")
_RECIPIENT = re.compile(r"^(?:me|us|them|him|her|you|everyone|everybody|all|(?:the|all the|"
                        r"your|our|my) " + _PEOPLE + r")\s+", re.I)
_TRAILING_RECIPIENT = re.compile(r"\s+(?:to|for) (?:me|us|them|him|her|you|everyone|everybody|"
                                 r"all|(?:the|all the|your|our|my) " + _PEOPLE +
                                 r")$|\s+(?:out loud|aloud)$", re.I)


def _text_value(parse: Parse, template: Template, reading: Reading,
                own: frozenset[str] = frozenset()) -> str:
    """The message a text parameter carries: a quote, what follows a colon, or the rest.

    The rest ends before words that say where the capability puts it (`own`, its words):
    "write Happy Birthday on your screen" shows "Happy Birthday".
    """
    words = parse.words
    for i in range(parse.start, parse.end):
        if parse.clause.tokens[i].kind == "quote":
            reading.explained.add(i)
            k = i - 1
            while k >= parse.start and words[k] in _INTRODUCERS | {"the", "a", ":"}:
                reading.explained.add(k)  # "a label reading 'batch 7'"
                k -= 1
            for mention in [m for m in reading.unused if k < m.start and m.end <= i]:
                reading.unused.remove(mention)  # ("reading" is no reading room here)
                reading.score -= UNUSED
            return parse.clause.tokens[i].text.strip()
    used = {i for m in reading.mentions.values() for i in range(m.start, m.end)}
    # after the verb and what it took next to it (a literal or an object said after the
    # message, "write homework due friday on the whiteboard", is no start of it)
    took = used | set(reading.literal_at)
    k = after = max(reading.verb, default=parse.start - 1) + 1
    while k < parse.end and (k in took or words[k] in FUNCTION_WORDS or words[k] in (",", ":")):
        if k in took:
            after = k + 1
        k += 1
    colon = next((i for i in range(parse.start, parse.end) if words[i] == ":"), None)
    if colon is not None:
        after = colon + 1
    # Literal words of the template between the verb and the message ("tell them {message}"),
    # and a second verb of saying with its hearer ("call Sam and tell him the saw is free").
    saying = False
    lead = after
    unused = {i for m in reading.unused for i in range(m.start, m.end)}
    # "show Back at 5": a place word the reading did not use is a word of the message
    taken = set(reading.mentions.values())
    unused |= {i for m in parse.mentions if m.pronoun and m not in taken
               for i in range(m.start, m.end)}
    read = reading.explained - unused  # what the verb, literals, values and objects took
    while after < parse.end:
        w = words[after]
        if after in read or (w in ("at", "on", "by", "for") and after + 1 in read):
            after += 1  # a time or value already read: "remind Mr. Hughes at 3 pm to ..."
            continue
        if any(same_word(lit, w) for lit in template.literals) or w in ("and", ",") or (
                w in _SAY_VERBS) or (saying and w in _HEARERS):
            saying = saying or w in _SAY_VERBS or any(same_word(lit, w) and lit in _SAY_VERBS
                                                       for lit in template.literals)
            after += 1
            continue
        break
    if after >= parse.end:
        return ""
    if colon is None and (words[after] in _NOT_A_MESSAGE or (
            after > lead and words[after - 1] in ("and", ","))):
        return ""  # "seal each box, but not the grey one": the rest says which, not what
    reading.text_from_rest = colon is None
    verb_word = words[reading.verb[0]] if reading.verb else ""
    # "radio the bridge that lane 3 is clear": who hears it, then the message after "that"
    hearer = range(0)
    if colon is None and verb_word in _TELLING:
        that = next((i for i in range(after + 1, min(parse.end - 1, after + 5))
                     if words[i] == "that"), None)
        if that is not None:
            hearer, after = range(after, that), that + 1
    reading.text_start = after
    stop = parse.end
    for i in range(parse.end - 1 if colon is None else after, after, -1):
        if words[i] in ("on", "onto", "to", "in", "into", "at") and any(
                base_forms(w) & own for w in words[i + 1:parse.end]) and all(
                w in FUNCTION_WORDS or base_forms(w) & own for w in words[i + 1:parse.end]):
            stop = i  # "... on your screen", "... on the board": where, not what
            break
    reading.text_end = stop
    text = parse.clause.source(after, stop).strip()
    if verb_word in ("tell", "greet", "inform", "notify", "remind", "ask", "warn"):
        text = _RECIPIENT.sub("", text)
        # "remind Tom to call the plumber": the message is what to do.
        text = re.sub(r"^to\s+(?=\w)", "", text, flags=re.I)
    text = _MESSAGE_LEAD.sub("", text)
    text = _TRAILING_RECIPIENT.sub("", text)
    text = text.strip(" \"'“”")
    if text:
        # A hearer the capability does not speak of is a word to account for ("the bridge"
        # for an announcement to the passengers); a person named, or "the crew", is not.
        named = {i for m in parse.mentions if m.candidates for i in range(m.start, m.end)}
        reading.explained.update(i for i in range(lead, parse.end) if i not in hearer or (
            i in named or words[i] in FUNCTION_WORDS or base_forms(words[i]) & own
            or _RECIPIENT.match(f"the {words[i]} ")))
    return text


def _fill_objects(parse: Parse, cap: Capability, template: Template, vocab: Vocabulary,
                  reading: Reading, resolve: Resolve, synonym: bool = False) -> None:
    params = [p for p in cap.parameters if not p.is_value]
    absorbed = vocab.words.get(cap.name, frozenset())
    mentions = [m for m in parse.mentions
                if not any(i in reading.verb for i in span_of(m, parse.words))]
    # Words of a literal ("refill the water tank", "put the lids on"): such a mention fills a
    # parameter only when no other mention does.
    # ... and so does a mention of only what the capability makes ("log the temperature": the
    # temperature is no place, though places have a temperature).
    made = product_forms(cap)
    literal = [m.pronoun == "" and (any(i in reading.explained for i in range(m.start, m.end))
                                    or (bool(made) and all(base_forms(w) & made
                                                           for w in m.words)))
               for m in mentions]
    # "collect the balls on court 1" of "collect the balls on {court}": the phrase's own words
    # took "the balls", so the court that narrowed them is the court to fill
    for k in range(len(mentions)):
        inner = mentions[k].relation
        if literal[k] and inner is not None and inner not in mentions and (
                inner.candidates or inner.pronoun in ("it", "them")) and not (
                    # ("the pressure of each hose but the red one" names the hoses)
                    mentions[k].candidates and set(mentions[k].candidates) <= set(
                        inner.candidates)) \
                and all(i in reading.explained or parse.words[i] in FUNCTION_WORDS
                        for i in range(mentions[k].start, inner.start)):
            # ("every minibar on the third floor": every room there)
            mentions.append(dataclasses.replace(inner, every=True) if mentions[k].every
                            else inner)
            literal.append(False)
    # score[k][j]: what mention k filling parameter j scores (None: it cannot).
    scores: list[list[tuple[float, tuple[str, ...]] | None]] = []
    for k, mention in enumerate(mentions):
        row: list[tuple[float, tuple[str, ...]] | None] = []
        for param in params:
            row.append(_slot_score(mention, param, literal[k], cap, template, vocab, resolve))
        scores.append(row)
    idle = [0.0 if literal[k] else -0.5 if m.pronoun in ("there", "here", "back") else UNUSED
            for k, m in enumerate(mentions)]
    choice = _best_assignment(scores, idle)
    for k, mention in enumerate(mentions):
        j = choice[k]
        robot = [i for i, p in enumerate(params) if not p.planning_only]
        if j is None and mention.pronoun in ("it", "them") and any(
                resolve(mention, params[i].type) for i in choice if i is not None
                and not params[i].planning_only):
            # "(fetch the paste wax, then) wax it": what "it" means could fill a parameter
            # another mention took; it is no filler word
            reading.unused.append(mention)
            reading.explained.update(range(mention.start, mention.end))
            reading.score += UNUSED
            continue
        if j is None and mention.pronoun in ("it", "them", "person") and robot and all(
                i in choice for i in robot) and (not mention.prep or set(
                    resolve(mention, ROOT_TYPE)) & {o for os in reading.objects.values()
                                                    for o in os}):
            # "phone Mr. Okafor and tell him": "him" is who already fills the parameter.
            reading.explained.update(range(mention.start, mention.end))
            continue
        if j is None and mention.words in (("it",), ("them",)) and not robot and resolve(
                mention, ROOT_TYPE):
            # "(grab the fries ...) and put them down": the fries, never the robot's pad
            reading.unused.append(mention)
            reading.explained.update(range(mention.start, mention.end))
            reading.score += UNUSED
            continue
        if j is None and literal[k] and mention.possessor and template.source == "phrase" and all(
                base_forms(w) & {f for x in template.literals for f in base_forms(x)}
                for w in mention.words if w not in FUNCTION_WORDS):
            # "pump the red bike's tyres up": the tyres are the phrase's, the bike its {bike}
            owner = dataclasses.replace(mention, candidates=mention.possessor, possessor=())
            free = [i for i in robot if i not in choice and params[i].name not in
                    reading.objects and resolve(owner, params[i].type)]
            if len(free) == 1:
                param = params[free[0]]
                reading.objects[param.name] = resolve(owner, param.type)
                reading.mentions[param.name] = owner
                reading.explained.update(range(mention.start, mention.end))
                reading.score += FILLED
                continue
        if j is None:
            # (whether every object parameter is taken: else "Tom's tyres" may say whose car)
            _leave(mention, literal[k], parse, reading, absorbed, template,
                   filled=all(y in choice for y in robot))
            continue
        param = params[j]
        entry = scores[k][j]
        assert entry is not None
        score, objects = entry
        reading.objects[param.name] = objects
        reading.mentions[param.name] = mention
        if mention.members:
            reading.sequence[param.name] = [resolve(m, param.type) for m in mention.members]
        if mention.every or mention.pronoun == "them":
            reading.every.add(param.name)
        reading.score += score
        reading.explained.update(range(mention.start, mention.end))
        if mention.detached is not None:
            reading.explained.update(range(*mention.detached))
        if mention.start > 0 and parse.words[mention.start - 1] in (
                "to", "into", "onto", "from", "for", "with", "at", "on", "in", "by", "inside",
                "of"):
            reading.explained.add(mention.start - 1)
    _fill_from_relations(parse, cap, template, vocab, reading, resolve, synonym, params)


def _slot_score(mention: Mention, param: Param, literal: bool, cap: Capability,
                template: Template, vocab: Vocabulary, resolve: Resolve
                ) -> tuple[float, tuple[str, ...]] | None:
    """What a mention scores as this parameter, with the objects it then means."""
    if literal and param.planning_only:
        return None
    if param.planning_only and mention.every and mention.words[:1] in (("everything",),
                                                                        ("the",)):
        return None  # "everything", "the rest": the things the act is about, not where
    if mention.words and mention.narrowed_by is None and not mention.pronoun and all(
            w in vocab.part_nouns for w in mention.words) and not any(
            words_of(c) == mention.words for c in mention.candidates):
        # (an object's own name is no part noun: "the cold room" of cold_room_temp)
        # "the temperature" of temperature_logged(place) names every place: only for the
        # capability that makes that fact ("log the temperature" is no place to upload from)
        preds = {p for p, ws in vocab.part_words.items() if set(mention.words) & ws}
        if not any(a.predicate in preds for a in (*cap.add_effects, *cap.delete_effects)):
            return None
    objects = _resolve_members(mention, param.type, resolve)
    if not objects:
        return None
    score = PLANNING_FILLED if param.planning_only else FILLED
    if not mention.pronoun and not mention.members and not set(objects) & set(
            mention.candidates):
        if template.source == "role" and template.verb[:1] in (("give",), ("hand",)):
            return None  # "give it to Max" is no "put it where Max is"
        score -= 1.0  # reached through a fact ("to the tower": where it is seen)
    expected = _expected_class(cap, param, template, vocab)
    got = _prep_class(mention.prep)
    if expected is None and param.planning_only and (mention.prep in (
            "to", "into", "onto", "towards", "toward") or not mention.prep) and not (
            not mention.prep and not mention.pronoun and any(
                param.name in a.args for a in cap.add_effects)):
        # Where the robot does it is no "to the bench", nor "(get) me"; but what the act
        # makes a fact of may be its object: "fog the stage" fogs where the robot is.
        score -= 1.5
    if mention.pronoun == "back" and expected != "goal":
        return None  # "back" is where the robot or an object goes
    if mention.pronoun in ("there", "here", "back"):
        got = "goal" if mention.pronoun != "back" or expected == "goal" else got
    if expected is not None:
        if expected == got or (expected == "goal" and got in ("for", "by") and
                               mention.pronoun == ""):
            score += 0.5
        elif {expected, got} == {"goal", "source"}:
            score -= 1.5
        elif (expected == "" and got == "goal") or (expected == "source" and got == ""):
            score -= 1.0
        elif expected == "goal" and got == "" and not param.planning_only:
            score -= 0.2
    if score < 1.0:
        return None  # only a parameter the preposition contradicts would take it
    if literal:
        score -= 0.5
    return score, objects


def _best_assignment(scores: list[list[tuple[float, tuple[str, ...]] | None]],
                     idle: list[float]) -> list[int | None]:
    """The parameter each mention fills (None: none), maximising the total score.

    `idle` is what each mention costs when it fills nothing.
    """
    n = len(scores)
    best: tuple[float, list[int | None]] = (float("-inf"), [None] * n)

    def search(k: int, used: frozenset[int], total: float, picked: list[int | None]) -> None:
        nonlocal best
        if k == n:
            if total > best[0]:
                best = (total, list(picked))
            return
        row = scores[k]
        for j, entry in enumerate(row):
            if entry is not None and j not in used:
                picked.append(j)
                search(k + 1, used | {j}, total + entry[0], picked)
                picked.pop()
        picked.append(None)
        search(k + 1, used, total + idle[k], picked)
        picked.pop()

    if n <= 7:
        search(0, frozenset(), 0.0, [])
        return best[1]
    # Many mentions: take them in order, each the best parameter left.
    used: set[int] = set()
    out: list[int | None] = []
    for row in scores:
        options = [(e[0], j) for j, e in enumerate(row) if e is not None and j not in used]
        pick = max(options)[1] if options else None
        if pick is not None:
            used.add(pick)
        out.append(pick)
    return out


def _leave(mention: Mention, literal: bool, parse: Parse, reading: Reading,
           absorbed: frozenset[str], template: Template | None = None,
           filled: bool = False) -> None:
    """A mention no parameter takes: explained by the capability's words, or unused.

    Also the one object a word of the phrase names: "show the slides on the board" of "show
    the {slideshow} on the whiteboard". `filled`: every object parameter the robot is sent
    is taken, so a possessor ("Oscar's hair") can say no more whose object is meant.
    """
    if mention.pronoun in ("there", "here", "back"):
        reading.explained.update(range(mention.start, mention.end))
        reading.score -= 0.5
        return
    if template is not None and len(mention.candidates) == 1 and not mention.pronoun and {
            f for w in words_of(mention.candidates[0]) for f in base_forms(w)} <= {
            f for w in template.literals for f in base_forms(w)}:
        reading.explained.update(range(mention.start, mention.end))
        reading.score += ABSORBED
        return
    if literal and mention.possessor and filled and not set(mention.possessor) & {
            o for objects in reading.objects.values() for o in objects}:
        # "wash Oscar's hair" read as sweeping the hair: whose it is was said, and is lost
        reading.unused.append(mention)
        reading.explained.update(range(mention.start, mention.end))
        reading.score += UNUSED
        return
    if mention.pronoun in ("person", "it", "them") and mention.prep and not literal:
        # "take the red cup to her": whoever she is, she is no word to drop
        reading.unused.append(mention)
        reading.explained.update(range(mention.start, mention.end))
        reading.score += UNUSED
        return
    if literal or all(i in reading.explained or _absorbed(parse.words[i], absorbed)
                      or parse.words[i] in FUNCTION_WORDS
                      for i in range(mention.start, mention.end)):
        reading.explained.update(range(mention.start, mention.end))
        if not literal:
            reading.score += ABSORBED  # "wrap it as a present": words of the capability
        return
    reading.unused.append(mention)
    reading.explained.update(range(mention.start, mention.end))
    reading.score += UNUSED


def _fill_from_relations(parse: Parse, cap: Capability, template: Template, vocab: Vocabulary,
                         reading: Reading, resolve: Resolve, synonym: bool,
                         params: list[Param]) -> None:
    # The objects of a relation that narrowed a mention may also be arguments ("take Emma from
    # the returns cart": where it is taken from; "measure the gas in tunnel 1": where).
    taken = set(reading.mentions.values())
    literals = [(None, m) for m in parse.mentions if m.relation is not None and m not in taken
                and any(i in reading.explained for i in range(m.start, m.end))]
    for name, mention in [*reading.mentions.items(), *literals]:
        inner = mention.relation
        if inner is None:
            continue
        for param in params:
            if param.name in reading.objects:
                continue
            objects = resolve(inner, param.type)
            expected = _expected_class(cap, param, template, vocab)
            roles = vocab.roles.get(cap.name)
            located = param.planning_only and expected is None and bool(vocab.robot_at) and (
                roles is None or roles.move is None) and any(
                a.predicate == vocab.robot_at and a.args == (param.name,)
                for a in cap.preconditions) and len(objects) == 1 and words_before(
                parse, inner) in ("in", "at", "on", "inside", "within")
            if not objects or (_prep_class(words_before(parse, inner)) != expected and
                               not located):
                continue
            # The object already is there: that is where it is taken from, or, for a verb of
            # putting said outright ("put the book on the shelf"), where it stays.
            slotted = any(slot == param.name for slot, _ in template.slots)
            if name is None or located:
                if located:  # where the robot does it
                    reading.objects[param.name] = objects
                    reading.mentions[param.name] = inner
                    reading.score += 0.5
                break
            said_slot = any(slot == param.name and prep == words_before(parse, inner)
                            for slot, prep in template.slots)
            if expected == "source" or said_slot or (not synonym and (
                    template.verb[0] in PUT_VERBS or slotted)):
                # ("image the Pleiades with the refractor": the phrase's own "with the
                # {telescope}", though the verb is a synonym)
                reading.objects[param.name] = objects
                reading.mentions[param.name] = inner
                reading.score += 0.5
                if expected != "source" and mention.unnarrowed:
                    # "put the wrench on the wall": the wall is where it goes, so it does not
                    # say which wrench (the one already there would need nothing done).
                    wanted = next(p for p in params if p.name == name).type
                    reading.objects[name] = resolve(dataclasses.replace(
                        mention, candidates=tuple(c for c in mention.unnarrowed if c not in
                                                  mention.excluded), relation=None,
                        unnarrowed=()), wanted)
                break


def _resolve_members(mention: Mention, type_name: str, resolve: Resolve) -> tuple[str, ...]:
    if not mention.members:
        return resolve(mention, type_name)
    out: list[str] = []
    for member in mention.members:
        objects = resolve(member, type_name)
        if not objects:
            return ()
        out += objects
    return tuple(dict.fromkeys(out))


def words_before(parse: Parse, mention: Mention) -> str:
    """The word before a mention (its preposition, if any)."""
    return parse.words[mention.start - 1] if mention.start > 0 else ""


def choose_objects(reading: Reading, narrow: Callable[[tuple[str, ...]], tuple[str, ...]]
                   ) -> None:
    """Settle each parameter's objects: all of them ("both"), one (by context), or ask."""
    for name, groups in reading.sequence.items():
        mention = reading.mentions[name]
        for k, (member, group) in enumerate(zip(mention.members, groups)):
            if len(group) > 1 and not member.every:
                chosen = narrow(group)
                if len(chosen) == 1:
                    groups[k] = chosen
                else:
                    reading.ambiguous.append(Ambiguity(mention=member.text, candidates=group))
        reading.objects[name] = tuple(dict.fromkeys(o for g in groups for o in g))
    for name, objects in list(reading.objects.items()):
        if name in reading.sequence:
            continue
        if len(objects) <= 1 or name in reading.every:
            said = reading.mentions.get(name)
            if said is not None and said.both and len(objects) != 2:
                reading.problems.append(f"'both' names {len(objects)} objects: "
                                        f"{', '.join(objects)}")
            continue
        chosen = narrow(objects)
        if len(chosen) == 1:
            reading.objects[name] = chosen
            continue
        mention = reading.mentions[name]
        text = mention.text if mention.pronoun == "" else mention.pronoun
        reading.ambiguous.append(Ambiguity(mention=text, candidates=objects))


def rank(readings: Sequence[Reading]) -> list[Reading]:
    """Best first: the highest score, then fewer problems, then more parameters filled."""
    return sorted(readings, key=lambda r: (-r.score, len(r.problems),
                                           -len(r.objects) - len(r.values)))
