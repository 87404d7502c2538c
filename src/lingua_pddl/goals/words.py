# SPDX-License-Identifier: MIT
"""Words of an instruction: normalised text, tokens, and the base forms a word may have.

Base forms are candidates, not a dictionary lemma: "shelves" may be "shelf" or "shelve",
"closed" may be "close" or "clos". They are only ever compared with words the domain or the
lexicon declares, so a wrong candidate matches nothing.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache

from lingua_pddl.goals.lexicon import IRREGULAR, SPELLINGS

# Abbreviations whose period does not end a sentence: "Mr. Patel", "3 min. and then".
_ABBREVIATIONS = ("mr", "mrs", "ms", "mx", "dr", "st", "prof", "sr", "jr", "mt", "ft", "no",
                  "nr", "approx", "min", "mins", "sec", "secs", "hr", "hrs", "sgt", "capt",
                  "lt", "rev", "gen", "col", "ave", "rd", "dept", "bldg", "fl", "rm", "vs",
                  "etc", "ca", "deg", "temp", "max", "esp", "fig", "lb", "lbs", "oz", "pt",
                  "qt", "tbsp", "tsp", "sq", "cm", "mm", "km", "kg")
_ABBREVIATION = re.compile(r"\b(" + "|".join(_ABBREVIATIONS) + r")\.(?=\s|$|,)", re.I)
_INITIALISM = re.compile(r"\b(e)\.(g)\.|\b(i)\.(e)\.", re.I)
# Quotes: "...", \u201c...\u201d, '...' between spaces, \u2018...\u2019.
_QUOTE = re.compile("\"([^\"]*)\"|\u201c([^\u201d]*)\u201d|(?:(?<=\\s)|^)'([^']*)'"
                    "(?=[\\s,.;:!?]|$)|\u2018([^\u2019]*)\u2019")
_CONTRACTIONS = (
    (r"\bcan't\b", "can not"), (r"\bwon't\b", "will not"), (r"\bshan't\b", "shall not"),
    (r"\b(\w+)n't\b", r"\1 not"), (r"\b(i)'m\b", r"\1 am"), (r"\blet's\b", "let us"),
    (r"\b(you|we|they)'re\b", r"\1 are"), (r"\b(i|you|we|they)'ve\b", r"\1 have"),
    (r"\b(i|you|we|they|he|she|it)'ll\b", r"\1 will"), (r"\b(i|you|we|they|he|she)'d\b",
                                                       r"\1 would"),
    (r"\b(it|that|there|here|what|where|he|she)'s\b", r"\1 is"),
)
_TOKEN = re.compile(r"\x00(\d+)\x00|(?<=\s)'s\b|\d{1,2}:\d{2}|(?:(?<=\s)|^)-\d+(?:\.\d+)?"
                    r"|\d+(?:\.\d+)?|[A-Za-z]+(?:'[A-Za-z]+)?|%|:|,|[.;!?]")


@dataclass(frozen=True, slots=True)
class Token:
    r"""One token of a sentence.

    `word` is the lowercase normal form ("%" reads "percent", quotes are "\"" with the quoted
    text in `text`); `start`/`end` are offsets in the sentence's text, so that messages keep
    what the user typed.
    """

    text: str
    word: str
    start: int
    end: int
    kind: str = "word"  # word | number | quote | punct

    @property
    def is_word(self) -> bool:
        """True for a word (not a number, quote or punctuation)."""
        return self.kind == "word"


def normalise(text: str) -> tuple[str, list[str]]:
    """Normalise an instruction; return it with the quoted texts, in order.

    Quotes become placeholders, abbreviation periods are dropped, contractions expanded.
    """
    quotes: list[str] = []

    def keep(m: re.Match[str]) -> str:
        quotes.append(next(g for g in m.groups() if g is not None))
        return f" \x00{len(quotes) - 1}\x00 "

    text = _QUOTE.sub(keep, text)
    text = text.replace("\u2019", "'").replace("\u2018", "'").replace("\u2013", "-")
    text = text.replace("\u2014", " - ")
    text = re.sub(r"\b([ap])\.\s?m\.(?=\s|$|[,?!:;\"'\x00])", r"\1m", text, flags=re.I)
    text = re.sub(r"[µμ]\s?([lL])\b", r"ul", text).replace("°", " ")
    text = _INITIALISM.sub(lambda m: "".join(g for g in m.groups() if g), text)
    text = _ABBREVIATION.sub(r"\1", text)
    for pattern, replacement in _CONTRACTIONS:
        text = re.sub(pattern, replacement, text, flags=re.I)
    # Possessives: "Mr. Patel's book" keeps a mark the mention finder reads; "nurses' station"
    # loses the apostrophe.
    text = re.sub(r"(\w)'s\b", r"\1 's", text)
    text = re.sub(r"(\w)s'(?=\s)", r"\1s", text)
    return text, quotes


def tokenize(text: str, quotes: list[str] | None = None) -> list[Token]:
    """Split a normalised sentence into tokens; hyphenated words become separate words."""
    out: list[Token] = []
    for m in _TOKEN.finditer(text):
        raw = m.group(0)
        if m.group(1) is not None:
            quoted = (quotes or [])[int(m.group(1))] if quotes else ""
            out.append(Token(text=quoted, word='"', start=m.start(), end=m.end(), kind="quote"))
        elif raw == "'s":
            out.append(Token(text=raw, word="'s", start=m.start(), end=m.end(), kind="punct"))
        elif raw[0].isdigit() or raw[0] == "-":
            out.append(Token(text=raw, word=raw, start=m.start(),
                             end=m.end(), kind="number"))
        elif raw == "%":
            out.append(Token(text=raw, word="percent", start=m.start(), end=m.end()))
        elif raw in ":,.;!?":
            out.append(Token(text=raw, word=raw, start=m.start(), end=m.end(), kind="punct"))
        else:
            out.append(Token(text=raw, word=raw.lower(), start=m.start(), end=m.end()))
    return out


# A name of only letters, digits, spaces, _ and - (most object names): its words are its runs
# of letters and of digits. Worlds of thousands of objects read each name once.
_PLAIN = re.compile(r"[A-Za-z0-9_ -]*")
_PLAIN_WORD = re.compile(r"\d+|[A-Za-z]+")


@lru_cache(maxsize=1 << 16)
def words_of(text: str) -> tuple[str, ...]:
    """Lowercase words of a short text (a name, an alias, a phrase).

    Hyphens and _ split, possessives marked as in instructions ("children's ward" ->
    children 's ward).
    """
    if _PLAIN.fullmatch(text):  # letters, digits, _ and -: what tokenize would give, faster
        return tuple(w.lower() for w in _PLAIN_WORD.findall(text))
    text = re.sub(r"(\w)'s\b", r"\1 's", text.replace("\u2019", "'"))
    text = re.sub(r"(\w)s'(?=\s|$)", r"\1s", text)
    return tuple(t.word for t in tokenize(text.replace("_", " ").replace("-", " "))
                 if t.kind in ("word", "number") or t.word == "'s")


@lru_cache(maxsize=8192)
def base_forms(word: str) -> frozenset[str]:
    """The word and the base forms it may be an inflection of ("tomatoes" -> "tomato")."""
    out = {word}
    out.update(IRREGULAR.get(word, ()))
    n = len(word)

    def add(stem: str, least: int = 3) -> None:
        if len(stem) >= least:
            out.add(stem)

    if n > 4 and word.endswith("ies"):
        add(word[:-3] + "y")
    if n > 4 and word.endswith("ves"):
        add(word[:-3] + "f")
        add(word[:-3] + "fe")
    if n > 3 and word.endswith("es"):
        add(word[:-2])
    if n > 3 and word.endswith("s") and not word.endswith("ss"):
        add(word[:-1])
    if n > 4 and word.endswith("ied"):
        add(word[:-3] + "y")
    if n >= 4 and word.endswith("ed"):
        stem = word[:-2]
        add(stem)
        add(stem + "e", 3)
        if len(stem) > 2 and stem[-1] == stem[-2]:
            add(stem[:-1])
    if n > 5 and word.endswith("ing"):
        stem = word[:-3]
        add(stem)
        add(stem + "e")
        if len(stem) > 2 and stem[-1] == stem[-2]:
            add(stem[:-1])
    if n > 5 and word.endswith("ally"):
        add(word[:-2])  # "visually" -> visual
    elif n > 4 and word.endswith("ily"):
        add(word[:-3] + "y")  # "easily" -> easy
    elif n > 4 and word.endswith("ly") and not word.endswith("lly"):
        add(word[:-2])  # "quickly" -> quick
    for form in list(out):
        for british, american in SPELLINGS:
            if form.endswith(british):
                out.add(form[: -len(british)] + american)
            elif form.endswith(american):
                out.add(form[: -len(american)] + british)
    return frozenset(out)


def same_word(a: str, b: str) -> bool:
    """True when two words may be forms of one word ("closed" and "close")."""
    return a == b or bool(base_forms(a) & base_forms(b))


_IRREGULAR_PLURALS = frozenset({"men", "women", "children", "people", "feet", "teeth", "mice",
                                "geese", "knives", "leaves", "shelves", "halves", "loaves"})


def is_plural(word: str) -> bool:
    """True when a noun looks plural ("cups", "shelves", "people")."""
    return word in _IRREGULAR_PLURALS or (
        len(word) > 3 and word.endswith("s") and not word.endswith(("ss", "us", "is")))
