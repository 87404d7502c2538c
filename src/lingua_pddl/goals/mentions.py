# SPDX-License-Identifier: MIT
"""Finding the objects a clause mentions.

An object can be named by its name ("bench 2", "bench two"), an alias, its type or kind as the
head noun ("the shelf", "the herbs"), attribute values before or after the noun ("the cherry
tomato", "the paperback by Frank Herbert"), a relation through the world's facts ("the tray on
bench 1", "every shelf in aisle 2"), a list ("shelves 1 and 2") and a quantifier ("both", "all",
"every"). A mention keeps every candidate that fits equally well; choosing among them (by the
capability's parameter type, by context, or by asking) is the interpreter's job.
"""

from __future__ import annotations

import dataclasses
from collections import defaultdict
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field

from lingua_pddl.facts import Atom
from lingua_pddl.goals.lexicon import (
    EVERY_KIND,
    EXCEPTIONS,
    NOUN_SYNONYMS,
    NUMBER_WORDS,
    PARTICLES,
    PREPOSITIONS_RELATION,
    PRONOUNS_MANY,
    PRONOUNS_ONE,
    QUANTIFIERS_ALL,
    RELATIVE_VERBS,
    RELATIVE_WORDS,
    UNITS,
)
from lingua_pddl.goals.words import base_forms, is_plural, words_of
from lingua_pddl.world import WorldObject

# Base form of a state word -> the objects it describes now ("dirty" -> the dirty plates).
Properties = Mapping[str, frozenset[str]]
# How a phrase names an object; the best-scoring candidates of a mention win.
NAME, ALIAS, KIND, DESCRIBED, PART = 6, 5, 4, 3, 2
_MAX_WORDS = 6
_DETERMINERS = frozenset({"the", "a", "an", "this", "that", "these", "those", "my", "your",
                          "our", "its", "their", "his", "her", "some", "any", "of"})
_POSSESSIVES = frozenset({"its", "their", "his", "her"})
# Titles a name may carry in speech but not in the domain ("Mr. Garcia" for garcia).
_TITLES = frozenset({"mr", "mrs", "ms", "miss", "mx", "dr", "prof", "sir", "madam", "mister",
                     "doctor", "nurse", "captain", "officer"})
# Words that may sit inside a name or alias ("guide to rome", "bench of roses").
_INNER = frozenset({"to", "of", "and", "the", "de", "on", "in", "'s"})


@dataclass(frozen=True, slots=True)
class Mention:
    """Words start..end (exclusive) of a clause that name objects.

    `candidates` fit equally well; `every` means all of them are meant ("both", "all the",
    plurals); `pronoun` is set for "it", "them", "there", "here", "back" (resolved later);
    `prep` is the preposition before the mention ("" for a direct object); `narrowed_by`
    holds the span of a relation that narrowed the candidates, and `unnarrowed` the
    candidates before it (the relation may instead be an argument of the verb).
    """

    start: int
    end: int
    text: str
    candidates: tuple[str, ...] = ()
    every: bool = False
    both: bool = False
    pronoun: str = ""
    prep: str = ""
    narrowed_by: tuple[int, int] | None = None
    unnarrowed: tuple[str, ...] = ()
    relation: Mention | None = None  # the mention inside the narrowing relation
    words: tuple[str, ...] = ()
    members: tuple[Mention, ...] = ()  # "the book and the bottle", "shelves 1 and 2": in order
    possessor: tuple[str, ...] = ()  # "Ms. Novak's luggage", "her suitcase": whose
    excluded: tuple[str, ...] = ()  # "every box except box 3", "a torch but not the big one"
    # "load all the kegs onto the truck except the black one": the exception's words, said
    # after another mention
    detached: tuple[int, int] | None = None


@dataclass(slots=True)
class _Entry:
    """What the index knows about one object."""

    name: str
    type: str
    phrases: dict[tuple[str, ...], int] = field(default_factory=dict)  # exact -> score
    words: dict[str, int] = field(default_factory=dict)  # descriptor word -> score


def _synonym_table() -> dict[str, set[str]]:
    table: dict[str, set[str]] = defaultdict(set)
    for group in NOUN_SYNONYMS:
        for member in group:
            for other in group:
                if other != member:
                    table[member].add(other)
    return table


SYNONYMS = _synonym_table()


class ObjectIndex:
    """The phrases and descriptor words that name each object of a world."""

    def __init__(self, objects: Iterable[WorldObject], ancestors: Mapping[str, Sequence[str]]
                 ) -> None:
        self.entries: dict[str, _Entry] = {}
        self.types: dict[str, str] = {}
        # exact phrase -> {object: score}
        self.phrases: dict[tuple[str, ...], dict[str, int]] = defaultdict(dict)
        # base form of a descriptor word -> {object: score}
        self.word_objects: dict[str, dict[str, int]] = defaultdict(dict)
        # the first word of a multi-word phrase -> longest phrase length, for quick matching
        self.longest: dict[str, int] = defaultdict(int)
        self.attribute_words: set[str] = set()
        # words of attribute keys only ("temperature" of `temperature: 28`): alone they name
        # no object ("the tube with barcode TB-1004" needs the value too)
        self.key_words: set[str] = set()
        self.values: dict[str, set[str]] = {}  # object -> its attribute values (lowercase)
        self.kinds: dict[str, str] = {}  # object -> its `kind` attribute (lowercase)
        self.name_digits: set[str] = set()  # the numbers in object names ("bed_2": 2)
        self.values_words: set[str] = set()  # words of attribute values
        for obj in objects:
            entry = _Entry(obj.name, obj.type)
            self.entries[obj.name] = entry
            self.types[obj.name] = obj.type
            name_words = words_of(obj.name)
            self.name_digits.update(w for w in name_words if w.isdigit())
            self._phrase(entry, name_words, NAME)
            for alias in obj.aliases:
                self._phrase(entry, words_of(alias), ALIAS)
            for word in name_words:
                if not word.isdigit():
                    self._word(entry, word, PART if len(name_words) > 1 else NAME)
            for alias in obj.aliases:
                alias_words = words_of(alias)
                for word in alias_words:
                    if word not in _INNER:
                        self._word(entry, word, PART if len(alias_words) > 1 else ALIAS)
            for key, value in obj.attributes.items():
                value_words = words_of(str(value))
                self.values.setdefault(obj.name, set()).add(str(value).lower())
                for word in words_of(key):
                    self._word(entry, word, PART)  # "the tube with barcode TB-1004"
                    self.attribute_words.add(word)
                    self.key_words.add(word)
                for synonym in SYNONYMS.get(" ".join(value_words), ()):
                    for word in synonym.split():
                        self._word(entry, word, PART)  # a near word: "gray" for silver
                        self.attribute_words.add(word)
                self.values_words.update(value_words)
                if key == "kind":
                    self._phrase(entry, value_words, KIND)
                    self.kinds[obj.name] = str(value).lower()
                for word in value_words:
                    if word not in _INNER:
                        self._word(entry, word, KIND if key == "kind" else DESCRIBED)
                        self.attribute_words.add(word)
                if len(value_words) > 1:
                    self._phrase(entry, value_words, DESCRIBED)
            for type_name in ancestors.get(obj.type, (obj.type,)):
                if type_name == "object":
                    continue
                type_words = words_of(type_name)
                self._phrase(entry, type_words, KIND)
                for word in type_words:
                    self._word(entry, word, KIND if len(type_words) == 1 else PART)

    def _phrase(self, entry: _Entry, words: tuple[str, ...], score: int) -> None:
        if not words:
            return
        if entry.phrases.get(words, 0) < score:
            entry.phrases[words] = score
        if self.phrases[words].get(entry.name, 0) < score:
            self.phrases[words][entry.name] = score
        self.longest[words[0]] = max(self.longest[words[0]], len(words))

    def _word(self, entry: _Entry, word: str, score: int) -> None:
        if word in _INNER or word in _DETERMINERS:
            return
        for form in base_forms(word):
            if entry.words.get(form, 0) < score:
                entry.words[form] = score
            if self.word_objects[form].get(entry.name, 0) < score:
                self.word_objects[form][entry.name] = score

    # -- lookups --------------------------------------------------------------------------

    def objects_of_word(self, word: str, properties: Properties | None = None
                        ) -> dict[str, int]:
        """Objects a descriptor word can describe, with scores (a synonym scores one less).

        `properties` adds the objects a state word describes now ("the dirty plate").
        """
        found: dict[str, int] = {}
        for form in base_forms(word):
            for name, score in self.word_objects.get(form, {}).items():
                if found.get(name, 0) < score:
                    found[name] = score
            for name in (properties or {}).get(form, ()):
                found.setdefault(name, DESCRIBED)
        for form in base_forms(word):
            for synonym in SYNONYMS.get(form, ()):
                if " " in synonym:
                    continue
                for other in base_forms(synonym):
                    for name, score in self.word_objects.get(other, {}).items():
                        # a near word describes, never names, and no better than a word
                        # said: "tiny" fits the Mini (its name) no better than the Fiat whose
                        # `size` is small, "grey" fits the silver car less than the grey one
                        near = min(score - 1, PART)
                        if found.get(name, 0) < near:
                            found[name] = near
        return found

    def is_descriptor(self, word: str, properties: Properties | None = None) -> bool:
        """True when some object can be described by this word."""
        return bool(self.objects_of_word(word, properties))

    def exact(self, words: Sequence[str]) -> dict[str, int]:
        """Objects whose name, alias, kind or type is exactly these words (plural allowed)."""
        key = tuple(words)
        found = dict(self.phrases.get(key, {}))
        if not found and key:
            for form in base_forms(key[-1]):
                if form != key[-1]:
                    found.update(self.phrases.get((*key[:-1], form), {}))
            for synonym in SYNONYMS.get(key[-1], ()):
                for name, score in self.phrases.get((*key[:-1], *synonym.split()), {}).items():
                    found.setdefault(name, score - 1)
        return found

    def describe(self, words: Sequence[str], properties: Properties | None = None
                 ) -> dict[str, int]:
        """Objects that every word describes, scored by how exactly the words name them."""
        if not words:
            return {}
        exact = self.exact(words)
        # object -> (the weakest word's score, the sum): every word must describe it, and
        # among equally weak descriptions the closer one wins ("the dirty plate").
        result: dict[str, tuple[int, int]] | None = None
        for word in words:
            if word in _INNER and result is not None:
                continue
            digit = str(int(NUMBER_WORDS[word])) if word in NUMBER_WORDS else ""
            if digit and word not in self.attribute_words and digit in \
                    self.attribute_words and digit not in self.name_digits:
                word = digit  # "the twenty foot box": size 20ft (no name has a 20)
            found = self.objects_of_word(word, properties)
            if (word.isdigit() or word in NUMBER_WORDS) and word not in self.attribute_words:
                continue
            result = {n: (s, s) for n, s in found.items()} if result is None else {
                n: (min(low, found[n]), total + found[n]) for n, (low, total) in result.items()
                if n in found}
            if not result:
                break
        scored = {n: low * 100 + total for n, (low, total) in (result or {}).items()}
        for name, score in exact.items():
            scored[name] = max(scored.get(name, 0), (score + 2) * 100 + 99)
        # A number must be the digits of the object's name ("bench 2", "bench two").
        digits = [w if w.isdigit() else str(int(NUMBER_WORDS[w])) for w in words
                  if (w.isdigit() or (w in NUMBER_WORDS and w != "one"))
                  and w not in self.attribute_words]
        if digits:
            named = {n: s for n, s in scored.items() if all(d in words_of(n) for d in digits)}
            if not named and all(d in self.attribute_words for d in digits):
                named = scored  # "the twenty foot box": the number is its size, not its name
            scored = named
            for name in list(scored):
                if any(p[-1].isdigit() for p in self.entries[name].phrases):
                    scored[name] += 200
        return scored


def best(scored: Mapping[str, int]) -> tuple[str, ...]:
    """The candidates with the highest score, in name order."""
    if not scored:
        return ()
    top = max(scored.values())
    return tuple(sorted(n for n, s in scored.items() if s == top))


@dataclass(frozen=True, slots=True)
class Relations:
    """Binary world facts by object, for "the tray on bench 1" (either argument order)."""

    pairs: Mapping[str, frozenset[str]]  # object -> objects it is related to

    @classmethod
    def of(cls, facts: Iterable[Atom], objects: Mapping[str, str]) -> Relations:
        """Index the binary facts between objects."""
        pairs: dict[str, set[str]] = defaultdict(set)
        for fact in facts:
            args = [a for a in fact.args if a in objects]
            if len(args) < 2:
                continue
            for a in args:
                for b in args:
                    if a != b:
                        pairs[a].add(b)
        return cls({k: frozenset(v) for k, v in pairs.items()})

    def related(self, candidates: Iterable[str], others: Iterable[str]) -> tuple[str, ...]:
        """The candidates that some fact relates to one of `others`.

        Among several candidates, one of `others` itself counts too: "the call light in room
        14" is room 14's.
        """
        wanted = set(others)
        candidates = tuple(candidates)
        same = len(candidates) > 1
        return tuple(c for c in candidates if (same and c in wanted) or self.pairs.get(
            c, frozenset()) & wanted)


def find_mentions(words: Sequence[str], index: ObjectIndex, relations: Relations,
                  start: int = 0, taken: frozenset[int] = frozenset(),
                  refs: Mapping[str, tuple[str, ...]] | None = None,
                  properties: Properties | None = None,
                  nouns: frozenset[str] = frozenset()) -> list[Mention]:
    """Mentions of objects in words[start:], left to right (positions in `taken` are skipped).

    `refs` says what "there", "here" and "you" (a place), "its" (the object mentioned last)
    and "their" (the objects mentioned last) mean inside a noun phrase ("the tray there",
    "the door behind you", "its trough"); `properties` what state words describe now, and
    `nouns` which of those words are nouns ("the sash" of sash_open names the fume hood).
    """
    return _Finder(words, index, relations, taken, refs or {}, properties or {},
                   nouns=nouns).run(start)


@dataclass(slots=True)
class _Finder:
    words: Sequence[str]
    index: ObjectIndex
    relations: Relations
    taken: frozenset[int]
    refs: Mapping[str, tuple[str, ...]]
    properties: Properties
    nouns: frozenset[str] = frozenset()
    last: tuple[str, ...] = ()  # the objects of the mention found last in this clause
    found: list[Mention] = field(default_factory=list)  # the mentions found so far

    def run(self, start: int) -> list[Mention]:
        words = self.words
        out: list[Mention] = self.found
        i = start
        prep = ""
        while i < len(words):
            if i in self.taken:
                i += 1
                prep = ""
                continue
            w = words[i]
            if (w in PREPOSITIONS_RELATION and w not in ("there", "here")) or w in (
                    "to", "into", "onto", "for", "towards", "toward", "out", "away"):
                if w == "of" and prep in ("out", "off"):
                    pass  # "out of the fridge", "off of the shelf": from
                elif w == "from" and prep in ("away", "out"):
                    prep = "from"
                else:
                    prep = "next" if w == "next" and i + 1 < len(words) and \
                        words[i + 1] == "to" else w
                i += 1
                continue
            if w in PRONOUNS_ONE or w in PRONOUNS_MANY:
                if w in ("that", "this", "those", "these", "her", "his") and \
                        i + 1 < len(words) and self.index.is_descriptor(words[i + 1],
                                                                         self.properties):
                    pass  # "that cup", "her suitcase": a determiner
                else:
                    kind = "them" if w in PRONOUNS_MANY else "person" if w in (
                        "him", "her") else "it"
                    said = Mention(i, i + 1, w, prep=prep, words=(w,), pronoun=kind)
                    if kind == "them":
                        said = self.exception(said, out)
                    out.append(said)
                    i = said.end
                    prep = ""
                    continue
            if w in ("there", "here", "back") or (w == "inside" and (
                    i + 1 >= len(words) or words[i + 1] in ("and", "then", ","))):
                # "come back here": back to where the instruction began, one place
                end = i + 2 if w == "back" and words[i + 1:i + 2] == ["here"] else i + 1
                kind = "there" if w == "inside" else w
                if w == "here" and i > 0 and words[i - 1] == "back":
                    kind = "back"  # "come back here" (the verb took "back")
                out.append(Mention(i, end, " ".join(words[i:end]), pronoun=kind, prep=prep,
                                   words=tuple(words[i:end])))
                i = end
                prep = ""
                continue
            if w in ("except", "excluding") and out:
                target = next((k for k in range(len(out) - 1, -1, -1) if out[k].every), None)
                if target is not None and out[target].end < i:
                    # "all the kegs ... onto the truck except the black one"
                    probe = self.exception(dataclasses.replace(out[target], end=i))
                    if probe.end > i:
                        out[target] = dataclasses.replace(
                            probe, start=out[target].start, end=out[target].end,
                            detached=(i, probe.end))
                        i = probe.end
                        prep = ""
                        continue
            mention = self.noun_phrase(i)
            if mention is None:
                if w not in _DETERMINERS and w not in QUANTIFIERS_ALL:
                    prep = "" if w not in ("all", "of") else prep
                i += 1
                continue
            mention = dataclasses.replace(mention, prep=prep)
            mention = self.coordination(self.post_modifiers(mention))
            mention = self.exception(self.possessed(mention), out)
            out.append(mention)
            self.last = mention.possessor or mention.candidates or self.last
            i = mention.end
            prep = ""
        return out

    def exception(self, mention: Mention, before: list[Mention] | None = None) -> Mention:
        """The objects left when some are excepted.

        "every shelf except shelf 3", "each box, but not the grey one", "everything from the
        bedroom other than the tissues".
        """
        words = self.words
        k = mention.end + (mention.end < len(words) and words[mention.end] == ",")
        if k + 1 < len(words) and words[k] in PARTICLES and words[k + 1] in (
                "except", "but", "apart", "other", "excluding", "besides"):
            k += 1  # "fly everything out except the chandelier": the verb's particle
        n = max((len(p) for p in EXCEPTIONS if tuple(words[k:k + len(p)]) == p), default=0)
        if not n and k > mention.end and words[k:k + 1] == ["not"]:
            n = 1  # "add chlorine to the spa, not the big bucket"
        if n and mention.pronoun == "them" and not mention.candidates and self.refs.get("their"):
            # "The skimmers are a mess. Empty all of them except skimmer 2."
            mention = dataclasses.replace(mention, candidates=self.refs["their"], pronoun="",
                                          every=True)
        if not n or not mention.candidates or (words[k] == "but" and words[k + 1:k + 2] != [
                "not"] and not (mention.every or mention.words[:1] in (
                    ("everything",), *((w,) for w in EVERY_KIND)))):
            return mention  # a plain "but" excepts only after "all", "every", "everything"
        if k + n + 1 < len(words) and words[k + n] in ("at", "in", "on", "for") and \
                mention.words[:1] == ("everywhere",):
            n += 1  # "everywhere except at the front desk"
        # ("each tile except the one on the bench": "one" is of the kind just named)
        self.found.append(mention)
        try:
            inner = self.noun_phrase(k + n) if k + n < len(words) else None
            if inner is not None:
                inner = self.coordination(self.post_modifiers(self.possessed(inner)))
        finally:
            self.found.pop()
        if inner is None:
            return mention
        if inner.end < len(words) and words[inner.end] == "'s" and (
                inner.end + 1 >= len(words) or words[inner.end + 1] in (
                    ",", "and", "then", "to", "into", "onto", "in", "on", "at", "with", "from",
                    "over", "back", "up", "down", "off", "out", "too", "as", "for")):
            # "the marked worksheets, but not Chloe's": hers of them
            owned = self.owned(mention.candidates, inner.candidates)
            if owned:
                inner = dataclasses.replace(inner, end=inner.end + 1, candidates=owned)
        if words[inner.end - 1] in ("one", "ones") and mention.words and not set(
                inner.candidates) & set(mention.candidates):
            # "the dirty enclosures, but not the lion one": the lion enclosure, not the lions
            said = [w for w in words[k + n:inner.end - 1] if w not in _DETERMINERS]
            meant = best(self.index.describe((*said, mention.words[-1]))) if said else ()
            meant = tuple(c for c in meant if c in mention.candidates) or meant
            if meant:
                inner = dataclasses.replace(inner, candidates=meant)
        out = set(inner.candidates)
        keep = tuple(c for c in mention.candidates if c not in out)
        if len(keep) == len(mention.candidates) and before:
            # "give both wrenches to Sam but not the red one": the wrenches, named before
            for k in range(len(before) - 1, -1, -1):
                earlier = before[k]
                kept = tuple(c for c in earlier.candidates if c not in out)
                if kept and len(kept) < len(earlier.candidates):
                    before[k] = dataclasses.replace(
                        earlier, candidates=kept, members=(), both=False, excluded=tuple(
                            c for c in earlier.candidates if c in out))
                    return dataclasses.replace(mention, end=inner.end)
        if not keep:
            return mention
        if len(keep) == len(mention.candidates):
            # "fly out all the lines except the chandelier": what it names is none of them;
            # kept for the types to settle (its line), never dropped unsaid.
            return dataclasses.replace(mention, end=inner.end, excluded=tuple(sorted(out)))
        return dataclasses.replace(mention, end=inner.end, candidates=keep, both=False,
                                   excluded=tuple(c for c in mention.candidates if c in out),
                                   members=())

    def everything(self, i: int) -> Mention | None:
        """A mention of all the objects: "everything", "the rest (of the drinks)".

        Also "everything else"; the parameter's type keeps those it may mean, and the
        objects named earlier in the instruction are left out of "the rest" and "else".
        """
        words, n = self.words, len(self.words)
        earlier = set(self.refs.get("earlier", ()))
        if words[i] == "the" and i + 1 < n and words[i + 1] in ("rest", "remainder"):
            j = i + 2
            if j + 1 < n and words[j] == "of":
                inner = self.noun_phrase(j + 1)
                if inner is not None:
                    inner = self.post_modifiers(inner)
                    # "the rest of their drinks": of those; "the rest of stack B": of what
                    # is there.
                    # ("the rest of the toppings": of those, never the bar they are kept at)
                    plural = inner.words and is_plural(inner.words[-1]) and len(
                        inner.candidates) > 1
                    pool = [*inner.candidates, *(c for c in self.relations.related(
                        self.index.entries, inner.candidates) if c not in inner.candidates
                        and not plural)]
                    if inner.possessor:  # "the rest of his clothes": his, of those
                        pool = list(self.owned(pool, inner.possessor)) or pool
                    keep = tuple(c for c in dict.fromkeys(pool) if c not in earlier)
                    rest = Mention(i, inner.end, " ".join(words[i:inner.end]), keep or
                                   inner.candidates, every=True, words=tuple(words[i:j]))
                    if inner.narrowed_by is not None:
                        # "leave the rest of the parts on the shelf": the shelf may be the
                        # verb's, as for any mention a relation narrowed
                        rest = dataclasses.replace(
                            rest, narrowed_by=inner.narrowed_by, relation=inner.relation,
                            unnarrowed=tuple(c for c in inner.unnarrowed if c not in earlier)
                            or inner.unnarrowed)
                    return rest
            everything = tuple(sorted(c for c in self.index.entries if c not in earlier))
            return Mention(i, j, " ".join(words[i:j]), everything, every=True,
                           words=tuple(words[i:j]))
        lead = 2 if tuple(words[i:i + 2]) in (("all", "the"), ("the", "other")) else 1
        if words[i] in ("the", "all") and i + lead < n and words[i + lead] in (
                "stuff", "things") and not self.index.objects_of_word(words[i + lead]) and (
                i + lead + 1 >= n or words[i + lead + 1] in (
                    "in", "on", "at", "from", "inside", "there", "here", "except", "but",
                    ",", "and", "that")):
            # "the stuff in the control room", "all the things on the desk": everything there
            end = i + lead + 1
            everything = tuple(sorted(c for c in self.index.entries if c not in earlier))
            return Mention(i, end, " ".join(words[i:end]), everything, every=True,
                           words=("everything",))
        if words[i] in EVERY_KIND:
            # "everyone except Ines", "everywhere but the front desk": the people or places
            # (references.resolve keeps those of the kind)
            everything = tuple(sorted(self.index.entries))
            return Mention(i, i + 1, words[i], everything, every=True, words=(words[i],))
        if words[i] not in ("everything", "all", "each", "anything"):
            return None
        j = i + 1
        if words[i] == "all" and j < n and words[j] == "of":
            return None  # "all of them", "all of the cups": the pronoun or noun phrase after
        if words[i] != "everything" and j < n and self.index.is_descriptor(words[j],
                                                                             self.properties):
            return None  # "all the cups", "each box": a quantifier of a noun phrase
        if words[i] in ("all", "each", "anything") and not (j >= n or words[j] in (
                "in", "on", "at", "from", "inside", "that", "there", "here", "else", "except",
                "but", "other", "apart", "aside", "excluding", "besides", ",", "and")):
            return None
        others = j < n and words[j] == "else"
        everything = tuple(sorted(c for c in self.index.entries
                                  if not (others and c in earlier)))
        end = j + others
        return Mention(i, end, " ".join(words[i:end]), everything, every=True,
                       words=("everything",))

    def possessed(self, owner: Mention) -> Mention:
        """The thing an owner has: "Ms. Novak's luggage" (by a fact or an attribute)."""
        k = owner.end
        if k + 1 >= len(self.words) or self.words[k] != "'s" or not owner.candidates:
            return owner
        after = self.words[k + 2] if k + 2 < len(self.words) else ","
        if self.words[k + 1].endswith("ed") and after in (",", "and", "then", ".", "?", "!",
                                                          "now", "already"):
            return owner  # "as soon as the van's washed": is, not the van's "washed"
        thing = self.noun_phrase(k + 1)
        if thing is None:
            return owner
        thing = self.post_modifiers(thing)
        owned = self.owned(thing.candidates, owner.candidates)
        return dataclasses.replace(thing, start=owner.start, prep=owner.prep,
                                   candidates=owned or thing.candidates,
                                   possessor=owner.candidates)

    def owned(self, candidates: Sequence[str], owners: Sequence[str]) -> tuple[str, ...]:
        """The candidates a fact relates to an owner, or whose attribute names one."""
        names = {o.lower() for o in owners} | {" ".join(words_of(o)) for o in owners}
        by_value = tuple(c for c in candidates if self.index.values.get(c, set()) & names)
        if by_value:
            return by_value
        return tuple(c for c in self.relations.related(candidates, owners) if c not in owners)

    def noun_phrase(self, i: int) -> Mention | None:
        """The noun phrase starting at words[i] (quantifiers and determiners included)."""
        words, index = self.words, self.index
        start = i
        found = self.everything(i)
        if found is not None:
            return found
        every = both = False
        possessor: tuple[str, ...] = ()
        if words[i] in _DETERMINERS and index.phrases.get((words[i],)) and (
                i + 1 >= len(words) or not index.is_descriptor(words[i + 1], self.properties)):
            # An object named like a determiner: block "a" of "put a on b".
            return Mention(i, i + 1, words[i], best(index.phrases[(words[i],)]),
                           words=(words[i],))
        count = 0
        while i < len(words) and (words[i] in _DETERMINERS or words[i] in QUANTIFIERS_ALL or (
                words[i] in _TITLES and i + 1 < len(words) and not index.exact(
                    words[i:i + 2]) and index.is_descriptor(words[i + 1])) or (
                i > start and words[i - 1] in ("the", "these", "those", "all", "both") and
                words[i] in NUMBER_WORDS and words[i] not in ("one", "once", "twice") and
                i + 1 < len(words) and index.is_descriptor(words[i + 1], self.properties))):
            if words[i] in NUMBER_WORDS:
                count = int(NUMBER_WORDS[words[i]])  # "the two green crates"
                every = True
            if words[i] in QUANTIFIERS_ALL:
                every = True
                both = both or words[i] == "both"
            if words[i] in _POSSESSIVES:
                # "her room": whose, if someone owned something already; else what was named
                possessor = self.last or self.refs.get(words[i], ()) or self.refs.get(
                    "their", ()) or self.refs.get("its", ())
            i += 1
        other = i < len(words) and words[i] in ("other", "others") and i > start and \
            words[i - 1] in ("the", "all", "every", "both")
        if other and i + 1 < len(words) and words[i] == "other":
            i += 1  # "the other tablets": those not named before
            every = True
        if i >= len(words) or i in self.taken:
            return None
        if start == i and not index.objects_of_word(words[i]) and not words[i].isdigit():
            return None  # a state word without "the" is no noun phrase ("start irrigating")
        # The longest run of words that together still describe some object.
        run_end = i
        scored: dict[str, int] = {}
        j = i
        run = list(words)
        while j < len(words) and j - i < _MAX_WORDS and j not in self.taken:
            if run[j] == "one" and j > i and index.exact((*run[i:j], "1")):
                run[j] = "1"  # "shelf one" (not "the red one")
            if j > i and run[j] in PARTICLES and not index.objects_of_word(run[j]) and \
                    not index.exact(run[i:j + 1]):
                break  # "switch its light off": a state after the noun is no descriptor
            candidate = index.describe(run[i:j + 1], self.properties)
            is_digit = run[j].isdigit() or (run[j] in NUMBER_WORDS and j > i)
            if candidate and (index.is_descriptor(run[j], self.properties) or is_digit or
                              bool(index.exact(run[i:j + 1])) or
                              (run[j] in _INNER and j + 1 < len(words))):
                if run[j] in _INNER and not index.exact(run[i:j + 2]) and not any(
                        index.exact(run[i:k])
                        for k in range(j + 2, min(len(words), i + 6) + 1)):
                    break
                scored, run_end = candidate, j + 1
                j += 1
                continue
            break
        phrase = tuple(run[i:run_end])
        if run_end == i and start < i and words[i] in ("one", "ones") and words[i - 1] in (
                "the", "that", "this") and i + 1 < len(words) and words[i + 1] in (
                "for", "from", "with", "by", "of", "in", "on", "at"):
            # "(the letter for Mr Ahmed ...) and the one for Mrs Lee": of the kind named first
            first = next((c for c in (*self.refs.get("earlier", ()),
                                      *(c for m in self.found for c in m.candidates))
                          if c in index.types), None)
            if first is not None:
                kind = index.types[first]
                same = tuple(sorted(o for o, t in index.types.items() if t == kind))
                return Mention(start, i + 1, " ".join(words[start:i + 1]), same,
                               words=(words[i],))
        if run_end == i or (all(w.isdigit() for w in phrase) and not index.exact(phrase)):
            # "print 12 copies": a number, not the object with 12 in its name (nor the bag
            # whose `room: room_204` says 204), unless a preposition makes it a place
            return self.bare_number(i) if start == i else None
        if all(w in index.key_words and not index.exact((w,)) and w not in index.values_words
               for w in phrase):
            return None  # "log the temperature": what places have, not a place
        if start == i and all(w in PARTICLES for w in phrase) and not index.exact(phrase):
            return None  # "put her arm down": a particle, not the "ph down" jug
        ones = start < i and (phrase[-1] in ("one", "ones") or (
            run_end < len(words) and words[run_end] in ("one", "ones")))
        if not any(index.objects_of_word(w) or w.isdigit() or base_forms(w) & self.nouns
                   for w in phrase) and not (every or ones or (is_plural(phrase[-1]) and
                                                               start < i)):
            # State words alone name objects only as "all the call lights", "the open ones",
            # "the cracked one"; "is closed" and "the battery" are not a mention.
            return None
        candidates = best(scored)
        if ones and len({index.types.get(c) for c in candidates}) > 1:
            # "(the red filter ...) and the blue one": of a kind named before, if one is
            kinds = {index.types.get(c) for c in (
                *self.refs.get("earlier", ()), *(c for m in self.found for c in m.candidates))}
            candidates = tuple(c for c in candidates if index.types.get(c) in kinds) or \
                candidates
        if ones and len(candidates) > 1:
            # "(the brown saddle ...) and the black one": a saddle, when `kind` says what
            # the objects named before are
            said = {index.kinds.get(c) for c in (
                *self.refs.get("earlier", ()), *(c for m in self.found for c in m.candidates))}
            said.discard(None)
            candidates = tuple(c for c in candidates if index.kinds.get(c) in said) or \
                candidates
        if possessor:
            # "its trough", "her suitcase": the one that belongs to what was named last.
            candidates = self.owned(candidates, possessor) or candidates
        members: list[Mention] = []
        k = run_end
        if phrase[-1].isdigit() or phrase[-1] in NUMBER_WORDS:
            head = phrase[:-1]
            while k + 1 < len(words) and words[k] in ("and", ",", "or") and (
                    words[k + 1].isdigit() or words[k + 1] in NUMBER_WORDS):
                more = index.describe((*head, words[k + 1]))
                if not more:
                    break
                if not members:
                    members.append(Mention(start, run_end, " ".join(words[start:run_end]),
                                           candidates, words=phrase))
                members.append(Mention(k + 1, k + 2, " ".join((*head, words[k + 1])),
                                       best(more), words=(*head, words[k + 1])))
                k += 2
        if members:
            return Mention(start, k, " ".join(words[start:k]), tuple(dict.fromkeys(
                c for m in members for c in m.candidates)), words=tuple(words[i:k]),
                members=tuple(members))
        # A plural names several objects only when it is an object's own word: "the vitals
        # of the patient" is one patient.
        plural = is_plural(phrase[-1]) and phrase not in index.phrases and bool(
            index.objects_of_word(phrase[-1])) and not (len(candidates) > 1 and all(
                any(phrase[-1] in named for named in index.entries[c].phrases)
                for c in candidates if c in index.entries))
        # ("the slides" of the fractions slides and the phonics slides: one of them, which?)
        if (every or plural) and not count and not possessor:
            # "all the cans": every object the noun names (by name, alias, kind or type), not
            # only the ones that have it as their own word.
            named = sorted(n for n, s in index.exact(phrase).items() if s >= KIND)
            if set(candidates) < set(named):
                candidates = tuple(named)
        if other:
            earlier = set(self.refs.get("earlier", ())) | {
                c for m in self.found for c in m.candidates}
            candidates = tuple(c for c in candidates if c not in earlier) or candidates
        if count and count != len(candidates):
            every = False  # "the two green crates" when three fit: which two?
        return Mention(start, run_end, " ".join(words[start:run_end]), candidates,
                       every=every or (plural and len(candidates) > 1 and not count),
                       both=both, words=tuple(run[i:run_end]), possessor=possessor)

    def bare_number(self, i: int) -> Mention | None:
        """"Mrs. Kim in 204", "deliver the bag to 204": the object whose name ends with it."""
        words = self.words
        after = words[i + 1] if i + 1 < len(words) else ""
        if not words[i].isdigit() or i == 0 or words[i - 1] not in (
                "in", "at", "to", "into", "from", "near", "on", "except", "outside", "past") or \
                after in UNITS or after in ("and", "or", "percent", "%", "am", "pm", "o"):
            return None
        named = sorted(n for n in self.index.entries if words_of(n)[-1:] == (words[i],))
        if not 0 < len(named) <= 4:
            return None
        # (several: "the soup to 204" is room 204, not dishes 204: the type decides)
        return Mention(i, i + 1, words[i], tuple(named), words=(words[i],))

    def coordination(self, mention: Mention) -> Mention:
        """One mention for "the book and the bottle", its members in the order said."""
        words = self.words
        members = list(mention.members or (mention,))
        k = mention.end
        while k + 1 < len(words) and words[k] in ("and", ",", "or"):
            j = k + 1
            if words[j] == "and" and words[k] == ",":
                j += 1
            nxt = self.noun_phrase(j) if j < len(words) else None
            if nxt is None:
                break
            nxt = self.post_modifiers(nxt)
            members += list(nxt.members or (nxt,))
            k = nxt.end
        if len(members) == 1:
            return mention
        return Mention(mention.start, k, " and ".join(m.text for m in members), tuple(
            dict.fromkeys(c for m in members for c in m.candidates)), prep=mention.prep,
            words=tuple(w for m in members for w in m.words), members=tuple(members))

    def post_modifiers(self, mention: Mention) -> Mention:
        """Attributes after the noun ("by Frank Herbert") and relations ("on bench 1").

        Also "the door behind you", "the gate between pen 1 and the parlour".
        """
        words, index = self.words, self.index
        k = mention.end
        if tuple(words[k:k + 3]) in (("it", "is", "for"), ("they", "are", "for"),
                                     ("it", "belongs", "to"), ("they", "belong", "to")):
            # "hand it to the customer it's for": whom what was named is for
            things = self.refs.get("its" if words[k] == "it" else "their", ())
            owners = tuple(c for c in mention.candidates if any(
                c.lower() in index.values.get(t, set()) or c in self.relations.related(
                    (c,), (t,)) for t in things))
            if owners:
                return _narrow(mention, owners, (k, k + 3), None)
        if k < len(words) and words[k] in RELATIVE_WORDS:
            # "the case containing the vase", "the case that holds the coin"
            j = k + 1
            while j < len(words) and words[j] in RELATIVE_VERBS and j < k + 3:
                j += 1
            if j < len(words) and words[j] in ("there", "here") and j > k + 1:
                # "everything that's there": what is at the place named last
                narrowed = self.relations.related(mention.candidates,
                                                  self.refs.get(words[j], ()))
                narrowed = tuple(c for c in narrowed if c not in self.refs.get(words[j], ()))
                if narrowed:
                    return _narrow(mention, narrowed, (k, j + 1), None)
                return mention
            inner = self.noun_phrase(j) if j < len(words) and j > k + (
                words[k] not in ("containing", "holding", "showing", "displaying", "carrying",
                                 "housing", "storing")) else None
            if inner is None:
                return mention
            inner = self.post_modifiers(inner)
            narrowed = self.relations.related(mention.candidates, inner.candidates)
            if narrowed and set(narrowed) != set(inner.candidates):
                return _narrow(mention, narrowed, (mention.end, inner.end), inner)
            return mention
        if k + 1 < len(words) and words[k] in ("out", "over", "up", "down", "right", "back",
                                                "just", "off", "on") and words[k + 1] in \
                PREPOSITIONS_RELATION and words[k + 1] not in ("of", "for", "with") and (
                words[k], words[k + 1]) != ("on", "on"):
            k += 1  # "the big table out on the patio", "the lamp over by the window", "turn
            # the lights off in surgery 1" (the ones there, when some are)
        if k >= len(words) or words[k] not in PREPOSITIONS_RELATION:
            return mention
        prep = words[k]
        if prep in ("there", "here"):
            narrowed = self.relations.related(mention.candidates, self.refs.get(prep, ()))
            if narrowed:
                return _narrow(mention, narrowed, (k, k + 1), None)
            return mention
        if prep == "next" and k + 1 < len(words) and words[k + 1] == "to":
            k += 1
        if k + 1 < len(words) and words[k + 1] in ("you", "yourself", "it", "them"):
            # "the door behind you": the robot's place; "the box under it": what was named.
            key = "here" if words[k + 1] in ("you", "yourself") else (
                "its" if words[k + 1] == "it" else "their")
            said = self.refs.get(key, ())
            # (nothing is on itself: "the toppings on it" are not the nuts "it" was)
            narrowed = tuple(c for c in self.relations.related(mention.candidates, said)
                             if c not in said)
            if narrowed:
                return _narrow(mention, narrowed, (mention.end, k + 2), None)
            return mention
        inner = self.noun_phrase(k + 1) if k + 1 < len(words) else None
        if inner is None:
            return mention
        # Attribute values of the same objects: "the paperback by Frank Herbert".
        described = index.describe(words[inner.start:inner.end])
        attribute_only = all(w in index.attribute_words or w in _DETERMINERS
                             for w in words[inner.start:inner.end])
        if attribute_only:
            narrowed = tuple(c for c in mention.candidates if c in described)
            if narrowed:
                out = _narrow(mention, narrowed, (mention.end, inner.end), inner)
                further = self.post_modifiers(out)  # "... in the mail room"
                if further.end > out.end and set(further.candidates) <= set(out.candidates):
                    return dataclasses.replace(further, relation=inner,
                                               unnarrowed=out.unnarrowed)
                return out
        inner = self.coordination(self.post_modifiers(self.possessed(inner)))
        groups = [m.candidates for m in (inner.members or (inner,))]
        if prep == "between":
            narrowed = tuple(c for c in mention.candidates if all(
                self.relations.related((c,), g) for g in groups))
        else:
            narrowed = self.relations.related(mention.candidates, inner.candidates)
            if prep == "for":
                # ("a label for each parcel": what is for them is none of them)
                narrowed = tuple(c for c in narrowed if c not in inner.candidates)
            itself = tuple(c for c in inner.candidates if c in mention.candidates)
            if itself and mention.words and all(w in self.nouns for w in mention.words) and \
                    prep != "for":
                narrowed = itself  # "the air in the galley": the galley's, no neighbour's
            if mention.words == ("everything",) or mention.words[:2] == ("the", "rest"):
                # "everything in stack A": what is there, not stack A itself
                narrowed = tuple(c for c in narrowed if c not in inner.candidates)
            if not narrowed or set(narrowed) == set(mention.candidates):
                # "the parcel for Tom", "the letter from Dr. Patel": an attribute names him.
                named = tuple(c for c in mention.candidates if self.index.values.get(c, set())
                              & {o.lower() for o in inner.candidates})
                narrowed = named or narrowed
        if narrowed:
            out = _narrow(mention, narrowed, (mention.end, inner.end), inner)
            if set(narrowed) <= set(inner.candidates):
                # "the tags of both mugs": the part names the objects themselves.
                out = dataclasses.replace(out, every=out.every or inner.every or bool(
                    inner.members), both=out.both or inner.both)
            # "the parcel for Tom in the mail room": a second relation may follow.
            further = self.post_modifiers(out)
            if further.end > out.end and set(further.candidates) <= set(out.candidates):
                return dataclasses.replace(further, relation=out.relation, unnarrowed=(
                    out.unnarrowed or further.unnarrowed))
            return out
        return mention


def _narrow(mention: Mention, narrowed: tuple[str, ...], span: tuple[int, int],
            inner: Mention | None) -> Mention:
    return dataclasses.replace(mention, end=span[1], candidates=narrowed, narrowed_by=span,
                               unnarrowed=mention.candidates, relation=inner)
