# SPDX-License-Identifier: MIT
"""Finding the objects a text mentions: names, aliases, attributes ("the red cup"), kinds."""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Iterable
from dataclasses import dataclass

from lingua_pddl.world import WorldObject

# Scores of the ways a phrase can name an object: the best-scoring objects win.
_NAME, _ALIAS, _ATTRIBUTES, _KIND, _PART, _STEM = 6, 5, 4, 3, 2, 1
_MAX_WORDS = 4


def stem(word: str) -> str:
    """A crude stem: "cups" -> "cup", "charging" -> "charg", "charge" -> "charg"."""
    for suffix in ("ing", "es", "ed", "s", "e"):
        if word.endswith(suffix) and len(word) - len(suffix) >= 3:
            return word[: -len(suffix)]
    return word


@dataclass(frozen=True, slots=True)
class Mention:
    """Words start..end (exclusive) of a clause that name one or more objects."""

    start: int
    end: int
    text: str
    candidates: tuple[str, ...]
    plural: bool = False  # "the cups": every candidate is meant


class ObjectIndex:
    """Phrases that name each object, built from names, aliases and attributes."""

    def __init__(self, objects: Iterable[WorldObject]) -> None:
        # phrase -> {object: score}
        self.phrases: dict[tuple[str, ...], dict[str, int]] = defaultdict(dict)
        self.attribute_words: dict[str, set[str]] = defaultdict(set)  # word -> objects
        self.types: dict[str, str] = {}
        for obj in objects:
            self.types[obj.name] = obj.type
            words = tuple(obj.name.replace("-", "_").split("_"))
            self._add(words, obj.name, _NAME)
            for alias in obj.aliases:
                self._add(tuple(alias.lower().replace("_", " ").split()), obj.name, _ALIAS)
            kind = obj.attributes.get("kind")
            values = [v.lower() for k, v in obj.attributes.items() if k != "kind"]
            for value in values:
                self.attribute_words[value].add(obj.name)
                if kind:
                    self._add((value, kind.lower()), obj.name, _ATTRIBUTES)
            if kind:
                self._add((kind.lower(),), obj.name, _KIND)
            if len(words) > 1:
                self._add((words[-1],), obj.name, _PART)
            # Inflected forms of the head noun: "cups", "tables".
            self._add((stem(words[-1]),), obj.name, _STEM, stemmed=True)

    def _add(self, phrase: tuple[str, ...], name: str, score: int, stemmed: bool = False) -> None:
        key = ("~", *phrase) if stemmed else phrase
        if self.phrases[key].get(name, 0) < score:
            self.phrases[key][name] = score

    def match(self, words: list[str], start: int) -> Mention | None:
        """The longest phrase naming objects at words[start:], or None."""
        for length in range(min(_MAX_WORDS, len(words) - start), 0, -1):
            phrase = tuple(words[start:start + length])
            found = self.phrases.get(phrase)
            plural = False
            if not found and length == 1:
                found = self.phrases.get(("~", stem(phrase[0])))
                plural = bool(found) and phrase[0].endswith("s")
            if not found and length > 1 and phrase[-1].endswith("s"):
                found = self.phrases.get((*phrase[:-1], phrase[-1][:-1]))  # "red cups"
                plural = bool(found)
            if found:
                best = max(found.values())
                names = tuple(sorted(n for n, s in found.items() if s == best))
                return Mention(start, start + length, " ".join(phrase), names, plural)
        return None
