# SPDX-License-Identifier: MIT
"""Splitting an instruction into clauses, in the order the user wants them done.

Sentences end at ".", "!", "?", ";" and line breaks (abbreviations such as "Mr." and "min." do
not end one). Within a sentence, "then", "after that", "next", "finally" always start a new
clause; "and" and commas start one only when a verb follows ("scan shelves 1 and 2" is one
clause, "pick up the cup and put it down" two). "X before Y" and "before Y, X" keep X first;
"after Y, X" and "X after Y" put Y first. Politeness and filler at the edges ("could you",
"please", ", thanks") are dropped.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass

from lingua_pddl.goals.lexicon import (
    ASIDES,
    CONDITION_OPENERS,
    OPPOSITE_STATE,
    PARTICLES,
    POLITE_CLOSERS,
    POLITE_OPENERS,
    PROHIBITION_OPENERS,
    SAME_STATE,
    SPANS,
)
from lingua_pddl.goals.vocabulary import opposite_verbs
from lingua_pddl.goals.words import Token, tokenize

_ASIDES = tuple(tuple(p.split()) for p in ASIDES)
# Words that always start a new clause, longest first.
_SEQUENCE = tuple(tuple(p.split()) for p in (
    "and after that", "and afterwards", "and then", "and next", "and finally", "and lastly",
    "after that", "afterwards", "after which", "then", "next", "finally", "lastly",
    "and once done", "once done", "when done", "when you are done", "when finished",
    "once finished", "followed by", "and later", "later",
    # "(resurface the rink) and as soon as you've finished (switch the light off)": the
    # act before is what is finished
    *(f"{a}{b} {c}" for a in ("", "and ") for b in ("as soon as", "once", "when", "after")
      for c in ("you have finished", "you are finished", "you are done", "you have done that",
                "that is done", "it is done", "she is done", "he is done", "she has finished",
                "he has finished", "she is finished", "he is finished")),
))


_SUBORDINATE = tuple(tuple(p.split()) for p in (
    "after", "before", "once", "when", "as soon as", "right after", "just after",
    "immediately after", "while", "whilst", "whenever"))
# Inside a clause: "X before Y", "X after Y", "X once Y", "X when Y", "X as soon as Y" (Y is a
# state to reach first, or a request), "X while Y" (both, in order), "X until Y" (X holds
# until Y is reached).
_CUTS = tuple(tuple(p.split()) for p in (
    "before", "after", "once", "when", "whenever", "as soon as", "while", "whilst", "until",
    "till", "untill", "til"))
_UNTIL = frozenset({"until", "till", "untill", "til"})
# Typing slips of the connectives above: two neighbouring letters swapped.
_SWAPPED = {w[:i] + w[i + 1] + w[i] + w[i + 2:]: w
            for w in ("while", "until", "before", "after", "then", "without", "except")
            for i in range(len(w) - 1) if w[i] != w[i + 1]}


@dataclass(frozen=True, slots=True)
class Clause:
    """One clause: its tokens (offsets into `text`, the sentence they come from)."""

    tokens: tuple[Token, ...]
    text: str
    sequenced: bool = False  # started by "then", "after that", ... (not just "and")
    # The sentence's tokens and where this clause lies in them (None after reordering).
    sentence: tuple[Token, ...] = ()
    span: tuple[int, int] | None = None
    # "once the tank is filled, spray row 3": a state to reach first, said as a fact
    subordinate: bool = False
    # "... without raising the tray": what the clause asks for is not to be done
    prohibition: bool = False
    # "keep the arm folded until ...", "wait at the bar until ...": what holds until the next
    # clause (a subordinate one) is reached
    until: bool = False
    # "park in the store room with your arm out": a state that holds as the previous clause's
    # stage is reached (said without a verb or copula)
    accompanying: bool = False

    @property
    def words(self) -> list[str]:
        """The lowercase words."""
        return [t.word for t in self.tokens]

    def source(self, start: int, end: int) -> str:
        """The text as typed from token `start` to token `end` (exclusive)."""
        if start >= end or start >= len(self.tokens):
            return ""
        first, last = self.tokens[start], self.tokens[min(end, len(self.tokens)) - 1]
        if first.kind == "quote" and start + 1 == end:
            return first.text
        return self.text[first.start:last.end]


def starts_with(words: list[str], i: int, phrases: tuple[tuple[str, ...], ...]) -> int:
    """Length of the longest phrase at words[i:], or 0."""
    best = 0
    for phrase in phrases:
        if len(phrase) > best and tuple(words[i:i + len(phrase)]) == phrase:
            best = len(phrase)
    return best


def strip_edges(words: list[str], start: int, end: int) -> tuple[int, int]:
    """The first and end index of the clause without politeness and filler at its edges."""
    changed = True
    while changed and start < end:
        changed = False
        n = starts_with(words, start, POLITE_OPENERS)
        if n and start + n <= end:
            start, changed = start + n, True
        elif words[start] in (",", ":", "you") and start + 1 < end:
            start, changed = start + 1, True
    changed = True
    while changed and end > start:
        changed = False
        if words[end - 1] in (",", ".", "!", "?", ";"):
            end, changed = end - 1, True
            continue
        for phrase in POLITE_CLOSERS:
            n = len(phrase)
            if end - n > start and tuple(words[end - n:end]) == phrase:
                end, changed = end - n, True
                break
    return start, end


def strip_span(words: list[str], start: int, end: int) -> int:
    """The end of a clause without how long it holds ("... off the whole way")."""
    for phrase in sorted(SPANS, key=len, reverse=True):
        n = len(phrase)
        if end - n > start + 1 and tuple(words[end - n:end]) == phrase:
            end -= n
            while end > start + 1 and words[end - 1] in (",", "-"):
                end -= 1
            return end
    return end


def _respelt(tokens: list[Token], respell: Mapping[str, str]) -> list[Token]:
    """Words read as they are meant though mistyped, without the hesitations of speech.

    Connectives with two letters swapped ("whlie", "utnil"), "please" one letter off
    ("plese"), and the words in `respell`; "um" and "uh" (with the comma after them) are
    left out: "go to node two and, um, check the air".
    """
    out: list[Token] = []
    skip_comma = False
    for k, t in enumerate(tokens):
        if t.kind == "word" and (t.word in _HESITATIONS or (
                t.word in ("er", "ah") and k + 1 < len(tokens) and tokens[k + 1].word == ","
                and t.text.islower()) or (
                t.word == "like" and 0 < k < len(tokens) - 1 and tokens[k - 1].word == ","
                and tokens[k + 1].word == ",")):
            # (", like," as a filler: "could you, like, go to the kitchen")
            # ("er," only with its comma and in lower case: "the ER" is a place)
            skip_comma = True
            continue
        if skip_comma and t.kind == "punct" and t.word == ",":
            skip_comma = False
            continue
        skip_comma = False
        word = respell.get(t.word) or _SWAPPED.get(t.word) or (
            "please" if t.kind == "word" and _one_off(t.word, "please") else None)
        out.append(dataclasses.replace(t, word=word) if word and t.kind == "word" else t)
    return out


_HESITATIONS = frozenset({"um", "umm", "uh", "uhm", "erm", "hmm", "mmm"})


def _one_off(a: str, b: str) -> bool:
    """True when `a` is `b` with one letter left out, added or changed (not `b` itself)."""
    if a == b or abs(len(a) - len(b)) > 1 or len(a) < 4:
        return False
    if len(a) == len(b):
        return sum(x != y for x, y in zip(a, b)) == 1
    short, long = (a, b) if len(a) < len(b) else (b, a)
    return any(long[:i] + long[i + 1:] == short for i in range(len(long)))


# Words before a single word in capitals that make it a text ("the word UNSAFE").
_SHOUT_INTRODUCERS = frozenset({"word", "words", "saying", "says", "reading", "reads", "text",
                                "sign", "note", "label", "labelled", "labeled", "marked"})


def _shouted(tokens: list[Token], text: str) -> list[Token]:
    """Text written in capitals inside a sentence that is not is a text to keep, as if quoted.

    "leave a note saying BACK AT 5 on the door": the text is BACK AT 5 (two words in capitals
    or more, or one after "the word", "saying", ...); "the PET bin" stays a name.
    """
    def loud(t: Token) -> bool:
        return (t.kind == "word" and len(t.text) >= 2 and t.text.isupper()) or (
            t.kind == "number")

    letters = [t for t in tokens if t.kind == "word"]
    if not letters or all(t.text.isupper() for t in letters):
        return tokens  # all in capitals: nothing stands out
    out: list[Token] = []
    i = 0
    while i < len(tokens):
        j = i
        while j < len(tokens) and loud(tokens[j]):
            j += 1
        words = [t for t in tokens[i:j] if t.kind == "word"]
        said = out[-1].word if out else ""
        if words and (len(words) >= 2 or (len(words[0].text) >= 3 and said in
                                          _SHOUT_INTRODUCERS)):
            span = text[tokens[i].start:tokens[j - 1].end]
            out.append(Token(text=span, word='"', start=tokens[i].start, end=tokens[j - 1].end,
                             kind="quote"))
            i = j
            continue
        out.append(tokens[i])
        i += 1
    return out


def _colon_message(tokens: list[Token], text: str, is_verb: Callable[[str], bool]
                   ) -> list[Token]:
    """A message after a colon that goes on over sentences, kept whole as if quoted.

    "Message Priya: Rack 3's rebuild has started. I'll check back in an hour." is one
    message; a sentence that starts with a verb ("... has started. Go to rack 2.") is a
    request of its own again. Only after words with a verb ("message Priya:").
    """
    colon = next((i for i, t in enumerate(tokens) if t.kind == "punct" and t.word == ":"),
                 None)
    if colon is None or not any(t.kind == "word" and is_verb(t.word) for t in tokens[:colon]):
        return tokens
    if any(t.kind == "punct" and t.word in ".;!?\n" for t in tokens[:colon]):
        return tokens  # the colon is in a later sentence: left to that one
    end = len(tokens)
    crossed = False
    for i in range(colon + 1, len(tokens)):
        t = tokens[i]
        if t.kind != "punct" or t.word not in ".;!?\n":
            continue
        nxt = next((u for u in tokens[i + 1:] if u.kind != "punct"), None)
        if t.word == "\n" or (nxt is not None and (is_verb(nxt.word) or nxt.word in (
                "then", "and", "also", "please", "after", "next", "finally"))):
            end = i
            break
        if nxt is not None:
            crossed = True
    if not crossed or colon + 1 >= end:
        return tokens
    span = text[tokens[colon + 1].start:tokens[end - 1].end]
    quote = Token(text=span, word='"', start=tokens[colon + 1].start, end=tokens[end - 1].end,
                  kind="quote")
    return [*tokens[:colon + 1], quote, *tokens[end:]]


def split_instruction(text: str, is_verb: Callable[[str], bool],
                      joined: Callable[[list[str], int], bool] | None = None,
                      respell: Mapping[str, str] | None = None) -> list[Clause]:
    """The clauses of an instruction in the order they are to be reached.

    `is_verb` says whether a word can start a request (the domain's and the lexicon's verbs);
    `joined(words, i)` whether the "and" at words[i] is inside a name ("lost and found");
    `respell` words to read as others (mistyped ones, spelling.py).
    Token offsets, and `Clause.text`, are those of `text` as typed.
    """
    out: list[Clause] = []
    sentence: list[Token] = []
    tokens = _colon_message(_shouted(_respelt(tokenize(text), respell or {}), text), text,
                            is_verb)
    for token in [*tokens, None]:
        if token is None or (token.kind == "punct" and token.word in ".;!?\n"):
            if sentence:
                out += _split_sentence(sentence, text, is_verb, joined)
            sentence = []
        elif _after_quoted_end(sentence, token):
            # 'call out "MISTY'S OUT!" Do not open the gate': the quote ended its sentence
            out += _split_sentence(sentence, text, is_verb, joined)
            sentence = [token]
        else:
            sentence.append(token)
    return [c for c in out if c.tokens]


def _after_quoted_end(sentence: list[Token], token: Token) -> bool:
    """True when `token` starts a sentence after a quote that ended with its own "!", "?", "."."""
    if not sentence or sentence[-1].kind != "quote" or token.kind != "word":
        return False
    said = sentence[-1].text.strip("\"' \u201c\u201d\u2018\u2019")
    return said[-1:] in ("!", "?", ".") and token.text[:1].isupper()


def _split_sentence(tokens: list[Token], text: str, is_verb: Callable[[str], bool],
                    joined: Callable[[list[str], int], bool] | None = None) -> list[Clause]:
    tokens = list(tokens)
    words = [t.word for t in tokens]
    aside = starts_with(words, 0, POLITE_OPENERS) if words[:1] in (
        ["when"], ["if"], ["whenever"]) else 0
    if aside and words[aside:aside + 1] == [","]:
        # "When you get a moment, could you ...": an aside that asks for nothing, no condition
        return _split_sentence(tokens[aside + 1:], text, is_verb, joined)
    last = len(words)
    while last > 0 and words[last - 1] in ("please", "pls", "plz", "thanks", ","):
        last -= 1
    for phrase in _ASIDES:
        n = len(phrase)
        if last > n + 1 and tuple(words[last - n:last]) == phrase:
            # "... when you get a chance (please)": no condition either
            cut = last - n
            while cut > 0 and words[cut - 1] == ",":
                cut -= 1
            return _split_sentence(tokens[:cut] + tokens[last:], text, is_verb, joined)
    # "after you open the vent, mist the zone": the part before the comma comes first;
    # "before you leave, close the door": it comes last.
    lead = starts_with(words, 0, _SUBORDINATE) if not starts_with(words, 0, _SEQUENCE) else 0
    unmarked = next((j for j in range(lead + 2, len(words)) if lead and is_verb(words[j]) and (
        words[j - 1].endswith("ed") or words[j - 1] in ("done", "finished", "ready", "back",
                                                        "there", "here", "full", "empty"))
        and words[j - 1] not in ("need", "feed", "speed", "seed", "bed", "shed", "red")),
        None) if lead and "," not in words[lead:] else None
    if lead and ("," in words[lead:] or unmarked is not None):
        # ... without the comma: "as soon as the flyers are printed hand them to Ana"
        comma = words.index(",", lead) if unmarked is None else unmarked
        sub = [dataclasses.replace(c, subordinate=words[0] not in ("while", "whilst"))
               for c in _split_sentence(list(_robot_subject(tokens[lead:comma], tokens,
                                                            is_verb)), text, is_verb, joined)]
        main = _split_sentence(tokens[comma + (unmarked is None):], text, is_verb, joined)
        if words[0] == "before":
            return [*main, *sub]
        return [*sub, *(Clause(c.tokens, c.text, True, prohibition=c.prohibition)
                        for c in main)]
    # (start, end, sequenced, prohibition) of each clause
    pieces: list[tuple[int, int, bool, bool]] = []
    accompanying: set[int] = set()  # the starts of "with its arm out" pieces
    inherited: dict[int, tuple[int, int]] = {}  # a piece's start -> the opener it shares
    start = 0
    sequenced = prohibited = False
    i = 0
    while i < len(words):
        state = _accompanying_state(words, i) if i > start else None
        if state is not None:
            # "park in the store room with your arm out": the state goes with the request.
            pieces.append((start, i, sequenced, prohibited))
            pieces.append((i + 1, state + 1, False, False))
            accompanying.add(i + 1)
            start, sequenced, prohibited = state + 1, False, False
            i = state + 1
            continue
        if words[i] in _KEEPING and i > 1 and i + 2 < len(words) and words[i - 1] not in (
                "by", "without", "stop", "avoid", "about", "before", "after", "of", "for",
                "when", "while", "until"):
            # "drive to the dock, keeping the beacon off": kept along the way, as "keep ...".
            tokens[i] = dataclasses.replace(tokens[i], word=_KEEPING[words[i]])
            words[i] = tokens[i].word
            if i > start:
                pieces.append((start, i, sequenced, prohibited))
                start, sequenced, prohibited = i, False, False
            i += 1
            continue
        if words[i] == "without" and i == start and "," in words[i + 1:] and \
                words[i + 1].endswith("ing") and is_verb(words[i + 1]):
            # "Without picking up Marcus's ball, carry the grey ball ...": not to be done
            comma = words.index(",", i + 1)
            pieces.append((i + 1, comma, sequenced, True))
            start, sequenced, prohibited = comma + 1, False, False
            i = comma + 1
            continue
        ever = i + 1 + (i + 2 < len(words) and words[i + 1] in ("ever", "even"))
        if words[i] == "without" and i > start and ever < len(words) and \
                words[ever].endswith("ing") and (is_verb(words[ever]) or
                                                 words[ever] == "using"):
            # "serve the soup without raising the tray": what follows is not to be done.
            pieces.append((start, i, sequenced, prohibited))
            start, sequenced, prohibited = i + 1, False, True
            i += 1
            continue
        n = starts_with(words, i, _SEQUENCE)
        if n and words[i + n - 1] == "next" and i + n < len(words) and words[i + n] == "to":
            n = 0  # "next to the table"
        if n and i > start and words[i + n - 1] in ("finished", "done") and i + n < len(words) and \
                words[i + n].endswith("ing"):
            n = 0  # "(X) once you've finished sweeping ...": the sweeping comes first
        if n and i > start:
            pieces.append((start, i, sequenced, prohibited))
            start, sequenced, prohibited = i + n, True, False
            i += n
            continue
        if n and i == start:
            start, sequenced, i = i + n, True, i + n
            continue
        if words[i] in ("and", ",", "or", "but") and i > start:
            j = i + 1
            while j < len(words) and words[j] in (",", "and", "please", "also", "then", "but"):
                j += 1
            k = j + starts_with(words, j, POLITE_OPENERS)
            if joined is not None and joined(words, i):
                i += 1
                continue  # "the lost and found": a name
            lone = [w for w in words[start:i] if w not in ("please", "now", "just")]
            if lone in (["go"], ["come"], ["run"], ["hurry"], ["try"]):
                i += 1
                continue  # "go and get the cup" is one request
            negated = starts_with(words, j, PROHIBITION_OPENERS) and words[j] != "not"
            # ", I'm feeling better": a statement of its own after a request
            told = words[i] == "," and j + 1 < len(words) and words[j] in (
                "i", "we", "it", "that", "there", "she", "he", "they") and words[j + 1] in (
                "am", "is", "are", "was", "were", "feel", "think", "have", "will")
            # ("leave" opens a clause of its own only as "leave the blinds alone")
            piece_end = next((x for x in range(j, len(words)) if words[x] in (",", "and")),
                             len(words))
            stated = starts_with(words, j, CONDITION_OPENERS) and (
                words[j] != "leave" or "alone" in words[j:piece_end])
            if k < len(words) and (is_verb(words[k]) or starts_with(words, j, _SEQUENCE) or
                                   negated or stated or told) and not _in_list(words, i):
                pieces.append((start, i, sequenced, prohibited))
                start, sequenced, prohibited = j, False, False
                i = j
                continue
            opened = starts_with(words, start, CONDITION_OPENERS)
            if opened and words[start] not in ("leave", "keep") and _states(words, j) and \
                    any(w in _COPULAS for w in words[start:i]):
                # "make sure the light is off and the mast is down": both are made sure of
                pieces.append((start, i, sequenced, prohibited))
                inherited[j] = (start, start + opened)
                start, sequenced, prohibited = j, False, False
                i = j
                continue
        i += 1
    if start < len(words):
        pieces.append((start, len(words), sequenced, prohibited))
    sentence = tuple(tokens)
    clauses = [Clause((*(tokens[slice(*inherited[a])] if a in inherited else ()),
                       *tokens[a:b]), text, seq, sentence,
                      None if a in inherited else (a, b), prohibition=banned,
                      accompanying=a in accompanying or a in inherited)
               for a, b, seq, banned in pieces if b > a]
    return _reorder(_shared(clauses, is_verb), is_verb)


_KEEPING = {"keeping": "keep", "leaving": "leave"}
_COPULAS = frozenset({"is", "are", "stays", "remains"})


def _states(words: list[str], j: int) -> bool:
    """True when words[j:] start with a short subject and its copula ("the mast is down")."""
    for k in range(j + 1, min(len(words), j + 5)):
        if words[k] in _COPULAS:
            return True
        if words[k] in (",", "and", "then", "before", "after", "when", "once"):
            return False
    return False


def _accompanying_state(words: list[str], i: int) -> int | None:
    """Where "with <its arm> <out>" starting at words[i] ends in its state word, if it does.

    The phrase must end the sentence or its clause ("with the lid open, then ..."), and the
    state be a word for one ("out", "open", "folded").
    """
    if words[i] != "with":
        return None
    for j in range(i + 2, min(len(words), i + 6)):
        if j + 1 < len(words) and words[j + 1] not in (",", "and", "then", "please", "?", ".",
                                                       "!", ";"):
            continue
        w = words[j]
        if f"{words[j - 1]} {w}" in SAME_STATE:
            w = f"{words[j - 1]} {w}"  # "with her arm tucked in"
        if (w in SAME_STATE or w in OPPOSITE_STATE or (w.endswith("ed") and len(w) > 4)) and \
                words[i + 1] in ("the", "its", "your", "his", "her", "their", "my", "our"):
            return j
        return None
    return None


def _shared(clauses: list[Clause], is_verb: Callable[[str], bool]) -> list[Clause]:
    """Clauses that share their object.

    "open and close the hatch" (verbs of opposite acts) is "open the hatch" and "close the
    hatch"; "switch the lights
    on and off" is "switch the lights on" and "switch the lights off".
    """
    out: list[Clause] = []
    for k, clause in enumerate(clauses):
        tokens = clause.tokens
        while tokens and tokens[-1].kind == "punct" and tokens[-1].word != "'s":
            tokens = tokens[:-1]  # "..., and then": the comma before the connective
        clause = dataclasses.replace(clause, tokens=tokens)
        words = clause.words
        nxt = clauses[k + 1] if k + 1 < len(clauses) else None
        if nxt is not None and not nxt.sequenced and len(words) == 1 and is_verb(
                words[0]) and len(nxt.words) > 1 and is_verb(nxt.words[0]) and \
                opposite_verbs((words[0],), (nxt.words[0],)):
            # "open" of "open and close the hatch": the next clause's object is its object too.
            skip = 2 if len(nxt.words) > 2 and nxt.words[1] in PARTICLES else 1
            out.append(dataclasses.replace(clause, tokens=(*clause.tokens, *nxt.tokens[skip:]),
                                           span=None))
            continue
        gap = _gap(words, is_verb)
        if gap is not None:
            # "take the tea to the office and the coffee to the lab": the verb is said once.
            verb = 2 if len(words) > 2 and words[1] in PARTICLES else 1
            out.append(dataclasses.replace(clause, tokens=clause.tokens[:gap], span=None))
            out.append(dataclasses.replace(clause, tokens=(*clause.tokens[:verb],
                                                           *clause.tokens[gap + 1:]),
                                           span=None, sequenced=True))
            continue
        lone = [i for i, w in enumerate(words) if w not in ("again", "back", ",")]
        if out and len(lone) == 1 and words[lone[0]] in PARTICLES:
            # "turn the light on, then off, then on again": the request before, with this
            # particle for its own
            before = out[-1].tokens
            at = next((i for i in range(len(before) - 1, 0, -1)
                       if before[i].word in PARTICLES), None)
            if at is not None and before[at].word != words[lone[0]]:
                out.append(dataclasses.replace(clause, tokens=(
                    *before[:at], tokens[lone[0]], *before[at + 1:], *tokens[lone[0] + 1:]),
                    span=None))
                continue
        n = len(words)
        if n >= 4 and words[-2] == "and" and words[-1] in PARTICLES and words[-3] in \
                PARTICLES and words[-1] != words[-3] and is_verb(words[0]):
            # "switch the lights on and off": two requests, one particle each.
            out.append(dataclasses.replace(clause, tokens=clause.tokens[:-2], span=None))
            out.append(dataclasses.replace(clause, tokens=(*clause.tokens[:-3],
                                                           clause.tokens[-1]),
                                           span=None, sequenced=True))
            continue
        out.append(clause)
    return out


def merge(first: Clause, second: Clause) -> Clause | None:
    """The two clauses as one ("phone Mr. Okafor and tell him ...").

    Returns None unless "and" or a comma joined them in one sentence.
    """
    if first.span is None or second.span is None or second.sequenced or \
            first.sentence is not second.sentence or first.span[1] > second.span[0]:
        return None
    a, b = first.span[0], second.span[1]
    return Clause(first.sentence[a:b], first.text, first.sequenced, first.sentence, (a, b),
                  prohibition=first.prohibition)


def borrow_object(first: Clause, second: Clause, is_verb: Callable[[str], bool]
                  ) -> Clause | None:
    """A lone verb given the object of the verb after it ("check and record the temperature").

    "pick up and bring spare 3 to the cage": "pick up spare 3" (the object ends where a
    preposition starts the destination). None unless `first` is a verb alone (with a
    particle) that "and" joins to `second`, which starts with a verb and names something.
    """
    words = first.words
    lone = len(words) == 1 or (len(words) == 2 and words[1] in PARTICLES)
    if not lone or not is_verb(words[0]) or merge(first, second) is None:
        return None
    later = second.words
    if not later or not is_verb(later[0]):
        return None
    j = 1 + (len(later) > 1 and later[1] in PARTICLES)
    end = next((i for i in range(j, len(later)) if later[i] in _GAP_PREPOSITIONS
                or later[i] in (",", "and", "then")), len(later))
    if end <= j:
        return None
    return dataclasses.replace(first, tokens=(*first.tokens, *second.tokens[j:end]),
                               span=None)


def split_at(clause: Clause, i: int) -> tuple[Clause, Clause]:
    """The clause cut before token `i`: "go to the table pick up the bottle" is two requests."""
    span = clause.span
    first_span = (span[0], span[0] + i) if span is not None else None
    second_span = (span[0] + i, span[1]) if span is not None else None
    return (dataclasses.replace(clause, tokens=clause.tokens[:i], span=first_span),
            dataclasses.replace(clause, tokens=clause.tokens[i:], span=second_span,
                                sequenced=True))


# Prepositions that, said on both sides of "and", make the second side a pair of its own.
_GAP_PREPOSITIONS = frozenset({"to", "into", "onto", "on", "in", "at", "for", "from", "with",
                               "off", "inside"})


def _gap(words: list[str], is_verb: Callable[[str], bool]) -> int | None:
    """The "and" of a verb shared by two object-destination pairs, or None.

    "take the tea to the office and the coffee to the lab", "tag the left crate 'A' and the
    right one 'B'": each side of "and" has its own object and its own preposition or quote.
    """
    if len(words) < 6 or not is_verb(words[0]):
        return None
    for i in range(2, len(words) - 2):
        if words[i] != "and" or _in_list(words, i):
            continue
        before, after = words[1:i], words[i + 1:]
        if is_verb(after[0]) or after[0] in _GAP_PREPOSITIONS or starts_with(
                after, 0, _CUTS) or after[0] in ("it", "you", "she", "he", "they", "we", "i"):
            continue  # ("... in the kiln and once it's in": a clause of its own)
        said = [w for w in before if w in _GAP_PREPOSITIONS or w == '"']
        again = [w for w in after[1:] if w in _GAP_PREPOSITIONS or w == '"']
        if said and again and said[-1] == again[-1]:
            return i
    return None


def _in_list(words: list[str], i: int) -> bool:
    """True at the "and" of "1 and 2" (a list of numbers belongs to one noun)."""
    return i + 1 < len(words) and words[i + 1][:1].isdigit() and words[i - 1][:1].isdigit()


def _reorder(clauses: list[Clause], is_verb: Callable[[str], bool]) -> list[Clause]:
    """Apply "before", "after", "when", "until" ... inside clauses (see _CUTS).

    The part that says a state to reach or an act to do first comes first, as a subordinate
    clause (a statement of a state counts: "when the tank is full").
    """
    out: list[Clause] = []
    for clause in clauses:
        words = clause.words
        cut, n = next(((i, starts_with(words, i, _CUTS)) for i in range(len(words))
                       if starts_with(words, i, _CUTS) and i + 1 < len(words)
                       and words[i + starts_with(words, i, _CUTS)] != "that"), (None, 0))
        if cut is None:
            out.append(clause)
            continue
        word = " ".join(words[cut:cut + n])
        tokens = clause.tokens
        head, tail = tokens[:cut], tokens[cut + n:]
        tail = _robot_subject(tail, tokens, is_verb)
        comma = next((k for k, t in enumerate(tail) if t.word == ","), None)
        later = word in ("before",)  # the part after the cut comes last
        keep_order = word in ("while", "whilst")
        if cut == 0 and comma is not None and word not in _UNTIL:
            # "before Y, X" / "after Y, X" / "once Y, X"
            inner, rest = tail[:comma], tail[comma + 1:]
            first, second = (rest, inner) if later else (inner, rest)
            sub_first = not later and not keep_order
        elif cut > 1 and words[cut - 1] in ("and", "then") and word not in _UNTIL and \
                comma is None and _has_verb(tail, is_verb):
            # "put the bowl in the kiln and once it's in, (close the lid)": what comes after
            # the comma waits for it; the part before "and" is a request of its own
            out += _reorder([_fresh(head[:-1], clause)], is_verb)
            out += [dataclasses.replace(c, subordinate=True) for c in _reorder(
                [_fresh(tail, clause, True)], is_verb)]
            continue
        elif cut > 0 and (_has_verb(tail, is_verb) or word in _UNTIL):
            # "X before Y" / "X after Y" / "X until Y"
            if word in _UNTIL:
                out.append(dataclasses.replace(_fresh(head, clause), until=True))
                out += _reorder([dataclasses.replace(_fresh(tail, clause), subordinate=True,
                                                     sequenced=True)], is_verb)
                continue
            first, second = (head, tail) if later or keep_order else (tail, head)
            sub_first = not later and not keep_order
        else:
            out.append(clause)
            continue
        for k, (part, seq) in enumerate(((first, clause.sequenced), (second, True))):
            if part:
                fresh = _fresh(part, clause, seq)
                if part is head and clause.accompanying:
                    # "(make sure X and) the mast is down before you go": still with X
                    fresh = dataclasses.replace(fresh, accompanying=True)
                done = _reorder([fresh], is_verb)
                if k == 0 and sub_first:
                    done = [dataclasses.replace(c, subordinate=True) for c in done]
                out += done
    return out


def _robot_subject(part: Sequence[Token], sentence: Sequence[Token],
                   is_verb: Callable[[str], bool]) -> tuple[Token, ...]:
    """A subordinate part without its "she"/"he" when that is the robot, as "you" would be.

    "... before she drives to bay 1"; not when the sentence names a person "she" may be.
    """
    if len(part) > 1 and part[0].word in ("she", "he") and is_verb(part[1].word) and not any(
            t.text[:1].isupper() for t in sentence[1:] if t.kind == "word"
            and t.word not in ("she", "he", "i")):
        return tuple(part[1:])
    return tuple(part)


def _fresh(tokens: tuple[Token, ...], clause: Clause, sequenced: bool | None = None) -> Clause:
    """A clause of some of `clause`'s tokens (its place in the sentence forgotten)."""
    return Clause(tuple(tokens), clause.text, clause.sequenced if sequenced is None
                  else sequenced, prohibition=clause.prohibition)


def _has_verb(tokens: tuple[Token, ...], is_verb: Callable[[str], bool]) -> bool:
    words = [t.word for t in tokens]
    start, end = strip_edges(words, 0, len(words))
    return start < end and (is_verb(words[start]) or words[start] in (
        "you", "we", "i", "it", "they", "the") or (
        words[start] in ("she", "he") and start + 1 < end and is_verb(words[start + 1])))
