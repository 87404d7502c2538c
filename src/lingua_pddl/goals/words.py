# SPDX-License-Identifier: MIT
"""Words of an instruction: tokens with their place in the text, and the base forms of words.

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
_ABBREVIATIONS = frozenset({
    "mr", "mrs", "ms", "mx", "dr", "st", "prof", "sr", "jr", "mt", "ft", "no", "nr", "approx",
    "min", "mins", "sec", "secs", "hr", "hrs", "sgt", "capt", "lt", "rev", "gen", "col", "ave",
    "rd", "dept", "bldg", "fl", "rm", "vs", "etc", "ca", "deg", "temp", "max", "esp", "fig",
    "lb", "lbs", "oz", "pt", "qt", "tbsp", "tsp", "sq", "cm", "mm", "km", "kg"})
# Initialisms with periods: "e.g.", "a.m." read as one word.
_INITIALISMS = {"e.g.": "eg", "i.e.": "ie", "a.m.": "am", "p.m.": "pm"}
# Quoted text. Double quotes and curly quotes pair up as they are; a single quote opens at the
# start or after a space or bracket and closes before a space, punctuation or the end, so
# that apostrophes inside ("'I'm OK.'") and outside ("the Lees' table") are not quotes.
_QUOTE = re.compile("\"([^\"]*)\"|\u201c([^\u201d]*)\u201d|\u2018([^\u2019]*)\u2019"
                    "|(?:(?<=[\\s(\\[{:])|^)'((?:[^']|(?<=\\w)'(?=\\w))*)'(?=[\\s,.;:!?)\\]}]|$)")
# A word is a run of letters of any script, with apostrophes inside ("don't", "Patel's").
_WORD = r"[^\W\d_]+(?:['\u2019][^\W\d_]+)*"
# A number with thousands separators: "1,000", "12,500", "100,000" (not "bays 101,102").
_THOUSANDS = r"(?:\d{1,2}(?:,\d{3})+|\d{3}(?:,\d{3}){2,}|\d{3},000)(?!\d)(?:\.\d+)?"
_TOKEN = re.compile(r"(?P<time>\d{1,2}:\d{2})"
                    rf"|(?P<thousands>{_THOUSANDS})"
                    r"|(?P<number>(?:(?<=\s)|(?<=^)|(?<=\())-?\d+(?:\.\d+)?|\d+(?:\.\d+)?)"
                    r"|(?P<slashed>(?<![\w/])[wW]/[oO]?(?![\w/]))"  # "w/ oats", "w/o the lid"
                    rf"|(?P<word>{_WORD})"
                    r"|(?P<percent>%)"
                    r"|(?P<punct>[:,.;!?]|\n)")
# Contractions: the words they stand for. "don't" keeps its span (and its text, in a
# message); the words are what is read.
_CONTRACTED = {"can't": ("can", "not"), "won't": ("will", "not"), "shan't": ("shall", "not"),
               "let's": ("let", "us"), "i'm": ("i", "am"), "ain't": ("is", "not")}
_SUFFIXES = (("n't", ("not",)), ("'re", ("are",)), ("'ve", ("have",)), ("'ll", ("will",)),
             ("'d", ("would",)), ("'m", ("am",)))
# "it's" is "it is"; any other "X's" is a possessive ("Patel's"), read as X and the mark 's.
_IS = frozenset({"it", "that", "there", "here", "what", "where", "he", "she", "who", "how",
                 "this", "everything", "nothing", "something"})

# Words that never follow a possessive: "the light's off" is "the light is off".
_AFTER_IS = frozenset({"off", "on", "up", "down", "open", "closed", "shut", "out", "in", "not",
                       "empty", "full", "ready", "done", "finished", "gone", "back", "still",
                       "already", "now", "at", "inside", "outside"})


@dataclass(frozen=True, slots=True)
class Token:
    r"""One token of an instruction.

    `word` is the lowercase normal form ("%" reads "percent", quotes are "\"" with the quoted
    text in `text`, "don't" is two tokens "do" and "not"); `start`/`end` are offsets in the
    text as typed, so that a message keeps what the user wrote ("won't" stays "won't").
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


def tokenize(text: str) -> list[Token]:
    r"""The tokens of an instruction, with offsets in `text` (see Token).

    Quotes are one token each; hyphens and underscores split words ("gift-wrap"); a period
    after an abbreviation ("Mr.", "3 min.") is dropped; a line break is a "\n" punctuation
    token (it ends a sentence, as "." does). Symbols other than "%" are skipped ("°C" is "C").
    """
    out: list[Token] = []
    pos = 0
    for quote in _QUOTE.finditer(text):
        out += _tokens(text, pos, quote.start())
        inner = next(g for g in quote.groups() if g is not None)
        out.append(Token(text=inner, word='"', start=quote.start(), end=quote.end(),
                         kind="quote"))
        pos = quote.end()
    out += _tokens(text, pos, len(text))
    for i, token in enumerate(out[:-1]):
        if token.word == "'s" and out[i + 1].word in _AFTER_IS:
            # "your light's off": no possessive is followed by a particle or "not"
            out[i] = Token(text=token.text, word="is", start=token.start, end=token.end)
    return out


def _tokens(text: str, start: int, end: int) -> list[Token]:
    out: list[Token] = []
    part = text[start:end]
    for m in _TOKEN.finditer(part):
        a, b = start + m.start(), start + m.end()
        raw = m.group(0)
        kind = m.lastgroup
        if kind == "word":
            out += _word_tokens(text, raw, a, b)
        elif kind in ("time", "number", "thousands"):
            out.append(Token(text=raw, word=raw.replace(",", ""), start=a, end=b,
                             kind="number"))
        elif kind == "slashed":
            out.append(Token(text=raw, word="without" if raw[-1] in "oO" else "with", start=a,
                             end=b))
        elif kind == "percent":
            out.append(Token(text=raw, word="percent", start=a, end=b))
        elif raw == "." and out and _abbreviated(text, out[-1], b):
            continue  # "Mr. Patel": the period belongs to the word
        else:
            out.append(Token(text=raw, word=raw, start=a, end=b, kind="punct"))
    return _initialisms(text, out)


def _abbreviated(text: str, last: Token, after: int) -> bool:
    """True when the period ending at `after` closes an abbreviation ("Mr.", "min.")."""
    if last.kind != "word" or last.end != after - 1 or last.word not in _ABBREVIATIONS:
        return False
    return after >= len(text) or text[after] in " \t,)\n"


def _initialisms(text: str, tokens: list[Token]) -> list[Token]:
    """"e.g.", "a.m." as one word each."""
    out: list[Token] = []
    i = 0
    while i < len(tokens):
        t = tokens[i]
        if t.kind == "word" and len(t.word) == 1 and i + 2 < len(tokens):
            span = text[t.start:tokens[i + 2].end + 1].lower()
            word = _INITIALISMS.get(span)
            if word and tokens[i + 2].kind == "word" and text[tokens[i + 2].end:
                                                              tokens[i + 2].end + 1] == ".":
                out.append(Token(text=text[t.start:tokens[i + 2].end + 1], word=word,
                                 start=t.start, end=tokens[i + 2].end + 1))
                i += 3
                if i < len(tokens) and tokens[i].word == "." and tokens[i].end == out[-1].end:
                    i += 1  # the period of "a.m." is not also a sentence's end
                continue
        out.append(t)
        i += 1
    return out


# Texting shorthand and the commonest slips of function words: "can u", "pls", "teh".
_SHORTHAND = {"u": "you", "ur": "your", "pls": "please", "plz": "please", "thx": "thanks",
              "teh": "the", "hte": "the", "yuo": "you", "adn": "and", "nad": "and"}


def _word_tokens(text: str, raw: str, start: int, end: int) -> list[Token]:
    """A word as the words it stands for: "don't" -> do, not; "Patel's" -> patel, 's."""
    low = raw.lower().replace("\u2019", "'")
    if low[:1] in "\u00b5\u03bc":
        low = "u" + low[1:]  # the micro sign: "\u00b5l" is ul, microlitres
    if "'" not in low:
        return [Token(text=raw, word=_SHORTHAND.get(low, low), start=start, end=end)]
    words: tuple[str, ...] | None = _CONTRACTED.get(low)
    if words is None:
        for suffix, rest in _SUFFIXES:
            if low.endswith(suffix) and len(low) > len(suffix):
                stem = low[: -len(suffix)]
                words = (stem if stem != "ca" else "can", *rest)
                break
    if words is None and low.endswith("'s"):
        stem = low[:-2]
        if stem in _IS:
            words = (stem, "is")
        else:
            return [Token(text=raw[:-2], word=stem, start=start, end=end - 2),
                    Token(text="'s", word="'s", start=end - 2, end=end, kind="punct")]
    if words is None:
        return [Token(text=raw, word=low, start=start, end=end)]
    return [Token(text=raw, word=w, start=start, end=end) for w in words]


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
