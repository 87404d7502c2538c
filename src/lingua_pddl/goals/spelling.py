# SPDX-License-Identifier: MIT
"""Mistyped words read as the domain's: "pilowcases", "girafes", "towles", "exept".

A word nothing explains is read as a word the domain (or the interpreter's own lexicon of
exceptions and quantities) knows only when it is that word with one letter left out, one
letter too many, two neighbouring letters swapped, or a doubled letter moved ("vaccum"), and
no other known word is that close. A changed letter is never guessed ("plane" is not "place").
The reading with the corrected words is used only when it understands every word; the
explanation says what was read how.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping

MIN_LENGTH = 5  # shorter words have too many neighbours


def near(typed: str, known: str) -> bool:
    """True when `typed` is `known` with one letter dropped, added, or two letters swapped."""
    if typed == known or abs(len(typed) - len(known)) > 1:
        return False
    if len(typed) == len(known):
        diff = [i for i, (a, b) in enumerate(zip(typed, known)) if a != b]
        if len(diff) == 1:
            # the doubled letter moved: "vaccum" for vacuum, "occurence" for occurrence
            return _doubled(typed, diff[0]) and _doubled(known, diff[0])
        return len(diff) == 2 and diff[1] == diff[0] + 1 and \
            typed[diff[0]] == known[diff[1]] and typed[diff[1]] == known[diff[0]]
    short, long = (typed, known) if len(typed) < len(known) else (known, typed)
    return any(long[:i] + long[i + 1:] == short for i in range(len(long)))


def _doubled(word: str, i: int) -> bool:
    """True when word[i] is one of a doubled letter."""
    return (i > 0 and word[i - 1] == word[i]) or (i + 1 < len(word) and word[i + 1] == word[i])


class Speller:
    """The known words of one domain, and the corrections of unknown words against them."""

    def __init__(self, words: Iterable[str]) -> None:
        self._by_length: dict[int, set[str]] = {}
        for word in words:
            if word.isalpha() and len(word) >= MIN_LENGTH - 1:
                for form in (word, word + "s", word + "es"):
                    self._by_length.setdefault(len(form), set()).add(form)
        self._known = {w for ws in self._by_length.values() for w in ws}

    def corrections(self, unknown: Iterable[str]) -> Mapping[str, str]:
        """Each unknown word with exactly one known word near it, mapped to that word."""
        out: dict[str, str] = {}
        for word in unknown:
            if len(word) < MIN_LENGTH or not word.isalpha() or word in self._known:
                continue
            found = {k for n in (len(word) - 1, len(word), len(word) + 1)
                     for k in self._by_length.get(n, ()) if near(word, k)}
            # "girafes": giraffe + s and giraffes are one word
            stems = {k[:-2] if k.endswith("es") and k[:-2] in self._known else
                     k[:-1] if k.endswith("s") and k[:-1] in self._known else k for k in found}
            if len(stems) == 1:
                out[word] = min(found, key=lambda k: (abs(len(k) - len(word)), k))
        return out
