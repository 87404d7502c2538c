# SPDX-License-Identifier: MIT
"""A domain's vocabulary: the verb phrases that can ask for each capability, and its words.

Each capability can be asked for through
- its phrases (templates with `{param}` slots: the first words are the verb, the other words
  literals, the word before a slot its preposition);
- its name ("switch_lights" reads "switch lights");
- the first verb of its description ("Picks the ripe fruit of a plant");
- the synonyms of those verbs in the built-in lexicon ("top up" for "refill");
- the role its effects give it: a capability that moves the robot answers "go", "head", "drive";
  one that makes the robot hold an object answers "take", "grab", "get"; one that puts an object
  at a place (or gives it to someone) answers "put", "bring", "deliver", "give".
Exact verbs of phrases and names weigh most, then synonyms and roles, then description verbs.
"""

from __future__ import annotations

import re
from collections import defaultdict
from dataclasses import dataclass, field
from functools import lru_cache

from lingua_pddl.domain import Capability, Domain
from lingua_pddl.facts import Atom
from lingua_pddl.goals.lexicon import (
    FUNCTION_WORDS,
    IRREGULAR,
    NOUN_SYNONYMS,
    OPPOSITE_VERBS,
    OPPOSITES,
    PARTICLES,
    SYNSETS,
)
from lingua_pddl.goals.words import base_forms, same_word, words_of

EXACT, SYNONYM, ROLE, DESCRIPTION = 4.0, 3.0, 3.0, 2.5
PRODUCT = 2.5  # a noun of what the capability makes, said as the verb ("message Sarah")
MOVE, TAKE, PUT = "move", "take", "put"
# Built-in verbs by role (the lexicon's synonym sets).
ROLE_SYNSETS = {MOVE: ("go",), TAKE: ("take",), PUT: ("put", "bring", "give")}
# Verbs of "bring"/"give" only put something somewhere when a destination is named:
# "take the book" takes it, "take the book to the table" puts it there.
NEEDS_DESTINATION = frozenset({m for s in ("bring", "give") for m in SYNSETS[s]}) - frozenset(
    SYNSETS["put"])
PUT_VERBS = frozenset(m.split()[0] for m in SYNSETS["put"])
_SLOT = re.compile(r"\{(\w+)\}")
_PRONOUN_SLOTS = frozenset({"it", "them", "this", "that"})


@dataclass(frozen=True, slots=True)
class Template:
    """One way of asking for a capability.

    `verb` are the verb's words (a particle may follow the object: "pick it up"); `literals`
    the template's other content words; `slots` (parameter, preposition before it) in order;
    `weight` what an exact match of the verb scores.
    """

    capability: str
    source: str  # phrase | name | description | role
    verb: tuple[str, ...]
    literals: tuple[str, ...] = ()
    slots: tuple[tuple[str, str], ...] = ()
    weight: float = EXACT
    text: str = ""
    role: str = ""  # move | take | put, for role templates


@dataclass(frozen=True, slots=True)
class VerbEntry:
    """A verb phrase that asks for a template, and what it scores."""

    words: tuple[str, ...]
    template: Template
    weight: float
    synonym: bool


@dataclass(slots=True)
class Roles:
    """The parameters a capability's role is about."""

    move: str | None = None  # the destination of a capability that moves the robot
    take: str | None = None  # the object a capability makes the robot hold
    put: tuple[str, str] | None = None  # (object, destination) of one that puts it there


@dataclass(slots=True)
class Vocabulary:
    """Everything the rules interpreter knows about one domain's words."""

    domain: Domain
    templates: list[Template] = field(default_factory=list)
    # base form of a verb's first word -> entries
    verbs: dict[str, list[VerbEntry]] = field(default_factory=lambda: defaultdict(list))
    # capability -> base forms of every word its phrases, name, description and parameters use
    words: dict[str, frozenset[str]] = field(default_factory=dict)
    roles: dict[str, Roles] = field(default_factory=dict)
    # predicate -> base forms of its name and description words
    predicate_words: dict[str, frozenset[str]] = field(default_factory=dict)
    # predicate -> base form of a description word -> the particle said after it ("folded
    # out"): said without it, the word may mean the opposite ("keep your tray folded")
    predicate_particles: dict[str, dict[str, str]] = field(default_factory=dict)
    # unary predicate -> base forms of the words that describe an object for which it holds
    # ("dirty", "open", "call light"), and of their opposites ("closed" for door_open)
    state_words: dict[str, frozenset[str]] = field(default_factory=dict)
    state_opposites: dict[str, frozenset[str]] = field(default_factory=dict)
    # ... and of the part of the object it is about ("the curtains" of curtains_open, every room)
    part_words: dict[str, frozenset[str]] = field(default_factory=dict)
    part_nouns: frozenset[str] = frozenset()  # every part word
    # base forms of the words of zero-argument predicates: the robot's own parts and states
    # ("the mast light", "your screen", "the hoist")
    own_words: frozenset[str] = frozenset()
    robot_at: str | None = None  # the predicate saying where the robot is
    holding: frozenset[str] = frozenset()  # predicates saying the robot holds an object

    def entries(self, word: str) -> list[VerbEntry]:
        """Verb entries whose first word may be `word`."""
        found: list[VerbEntry] = []
        for form in base_forms(word):
            found += self.verbs.get(form, [])
        return found

    def is_verb(self, word: str) -> bool:
        """True when `word` can start a request in this domain (its verbs or the lexicon's)."""
        return bool(self.entries(word)) or any(form in _LEXICON_VERBS for form in base_forms(word))


_LEXICON_VERBS = frozenset(m.split()[0] for members in SYNSETS.values() for m in members)
_OPPOSITE_VERBS = OPPOSITE_VERBS
# Verbs of moving something up, and down: a phrasal verb with the other particle is their
# opposite ("bring it down" never raises the mast).
_UPWARD = frozenset({"raise", "lift", "hoist", "elevate", "increase", "extend"})
_DOWNWARD = frozenset({"lower", "drop", "reduce", "decrease", "retract"})
# A noun -> the nouns that can name the same thing ("photo" -> photograph, picture, image).
_NOUN_SYNONYMS: dict[str, tuple[str, ...]] = {}
for _group in NOUN_SYNONYMS:
    for _noun in _group:
        _NOUN_SYNONYMS[_noun] = tuple(dict.fromkeys((*_NOUN_SYNONYMS.get(_noun, ()),
                                                     *(g for g in _group if g != _noun))))


def _content(words: tuple[str, ...]) -> tuple[str, ...]:
    return tuple(w for w in words if w not in FUNCTION_WORDS or w in PARTICLES)


def _phrase_template(cap: Capability, phrase: str) -> Template | None:
    tokens: list[str] = []
    for part in re.split(r"(\{\w+\})", phrase.lower()):
        m = _SLOT.fullmatch(part)
        tokens += [part] if m else list(words_of(part))
    if not tokens or tokens[0].startswith("{"):
        return None
    verb = [tokens[0]]
    if len(tokens) > 1 and (tokens[1] in PARTICLES or (
            not tokens[1].startswith("{") and tokens[1] not in FUNCTION_WORDS
            and f"{tokens[0]} {tokens[1]}" in _COMPOUND_VERBS)):
        verb.append(tokens[1])
    rest = tokens[len(verb):]
    literals: list[str] = []
    slots: list[tuple[str, str]] = []
    previous = ""
    for token in rest:
        m = _SLOT.fullmatch(token)
        if m:
            slots.append((m.group(1), previous if previous in _PREPOSITIONS else ""))
        elif token in _PRONOUN_SLOTS:
            slots.append(("", previous if previous in _PREPOSITIONS else ""))
        elif token not in FUNCTION_WORDS or token in PARTICLES or token in ("back", "home"):
            literals.append(token)
        if token not in ("the", "a", "an", "some", "your", "my"):
            previous = token
    return Template(capability=cap.name, source="phrase", verb=tuple(verb),
                    literals=tuple(literals), slots=tuple(slots), weight=EXACT, text=phrase)


_PREPOSITIONS = frozenset({"to", "into", "onto", "on", "in", "at", "from", "with", "for", "by",
                           "off", "of", "inside", "under", "near", "towards", "toward"})
_COMPOUND_VERBS = frozenset(m for members in SYNSETS.values() for m in members if " " in m)


def _name_template(cap: Capability) -> Template | None:
    words = words_of(cap.name)
    if not words:
        return None
    verb = [words[0]]
    if len(words) > 1 and (words[1] in PARTICLES or f"{words[0]} {words[1]}" in _COMPOUND_VERBS):
        verb.append(words[1])
    if words[0] not in _LEXICON_VERBS and len(words) > 1 and words[1] in _LEXICON_VERBS:
        verb = [words[0], words[1]]  # "gift_wrap": a compound verb
    literals = _content(words[len(verb):])
    return Template(capability=cap.name, source="name", verb=tuple(verb), literals=literals,
                    weight=EXACT, text=" ".join(words))


def _third_person_base(word: str) -> str:
    """The verb of a third-person form ("drives" -> "drive", "pushes" -> "push")."""
    known = [f for f in base_forms(word) if f != word and f in _LEXICON_VERBS]
    if known:
        return max(known, key=len)
    if word.endswith(("sses", "shes", "ches", "xes", "zes", "oes")):
        return word[:-2]
    if word.endswith("ies") and len(word) > 4:
        return word[:-3] + "y"
    if word.endswith("s") and not word.endswith("ss") and len(word) > 3:
        return word[:-1]
    return word


def _description_templates(cap: Capability) -> list[Template]:
    """Templates for the verbs of a capability's description.

    Its first word ("Picks the ripe fruit") and verbs after "and" or a comma ("... and switches
    it off"), with a particle nearby.
    """
    words = words_of(cap.description)
    out: list[Template] = []
    for i, word in enumerate(words):
        if i > 0 and words[i - 1] not in ("and", "then", "or") and words[i - 1] != ",":
            continue
        if i > 0 and not word.endswith("s"):
            continue
        verb = _third_person_base(word)
        if i > 0 and verb not in _LEXICON_VERBS:
            continue
        if verb in FUNCTION_WORDS:
            continue
        # A particle right after the verb, or after a pronoun: "switches it off".
        near = words[i + 1:i + 2] if words[i + 1:i + 2] and words[i + 1] not in (
            "it", "them") else words[i + 2:i + 3]
        particle = next((w for w in near if w in PARTICLES and w not in ("in", "on")), None)
        out.append(Template(capability=cap.name, source="description",
                            verb=(verb, particle) if particle else (verb,),
                            literals=_content(words[i + 1:i + 8]), weight=DESCRIPTION,
                            text=cap.description))
    return out


def _roles(cap: Capability, constants: frozenset[str] = frozenset()) -> Roles:
    roles = Roles()
    robot = {p.name for p in cap.parameters if not p.is_value and not p.planning_only}
    # A constant can be where things go: item_at(item, lost_and_found).
    objects = {p.name for p in cap.parameters if not p.is_value} | constants
    for add in cap.add_effects:
        if len(add.args) == 1 and add.args[0] in robot:
            moved = any(d.predicate == add.predicate and len(d.args) == 1 and d.args != add.args
                        for d in cap.delete_effects)
            if moved and roles.move is None:
                roles.move = add.args[0]
            taken = any(len(d.args) == 2 and add.args[0] in d.args for d in cap.delete_effects)
            if taken and not moved and roles.take is None:
                roles.take = add.args[0]
        if len(add.args) == 2 and all(a in objects for a in add.args):
            for thing, place in (add.args, add.args[::-1]):
                if thing in constants:
                    continue
                released = any(thing in d.args and place not in d.args
                               for d in cap.delete_effects)
                if released and roles.put is None:
                    roles.put = (thing, place)
    return roles


def _lexicon_index() -> dict[str, list[tuple[tuple[str, ...], str]]]:
    """Base form of a lexicon verb's first word -> (the verb's words, the synset it is in)."""
    index: dict[str, list[tuple[tuple[str, ...], str]]] = defaultdict(list)
    for name, members in SYNSETS.items():
        for member in members:
            said = tuple(member.split())
            for form in base_forms(said[0]):
                index[form].append((said, name))
    return index


_LEXICON_INDEX = _lexicon_index()


# Synonym members of each synset: (the member's words, the base forms of its first word).
_MEMBERS = {name: tuple((tuple(m.split()), base_forms(m.split()[0])) for m in members)
            for name, members in SYNSETS.items()}


@lru_cache(maxsize=4096)
def _synonyms(key: tuple[str, ...], senses: tuple[str, ...], avoid: tuple[str, ...] = ()
              ) -> tuple[tuple[tuple[str, ...], frozenset[str]], ...]:
    """The lexicon's synonyms of a verb (its words, first-word forms), in order, each once.

    `senses` keeps only those synsets when the verb is in one of them; `avoid` leaves those
    out. Verbs repeat across a large domain's capabilities, so this is worked out once per verb.
    """
    synsets = {name for form in base_forms(key[0]) for said, name in _LEXICON_INDEX.get(form, ())
               if len(said) == len(key) and all(same_word(a, b) for a, b in zip(said, key))}
    if senses and synsets & set(senses):
        synsets &= set(senses)  # "take {item} to {place}": take in the sense of bring
    synsets -= set(avoid)
    seen = {key}
    out = []
    for name in sorted(synsets):
        for said, forms in _MEMBERS[name]:
            if said not in seen and not opposite_verbs(key, said):
                seen.add(said)
                out.append((said, forms))
    return tuple(out)


def opposite_verbs(a: tuple[str, ...], b: tuple[str, ...]) -> bool:
    """True when two verbs mean opposite acts ("raise" and "lower", "lift" and "bring down")."""
    for one, other in ((a, b), (b, a)):
        if ("down" in one[1:] and (base_forms(other[0]) & _UPWARD or "up" in other[1:])) or (
                "up" in one[1:] and base_forms(other[0]) & _DOWNWARD):
            return True
    for x, y in ((" ".join(a), " ".join(b)), (a[0], b[0])):
        forms_x, forms_y = base_forms(x.split()[0]), base_forms(y.split()[0])
        for p, q in _OPPOSITE_VERBS:
            if (x == p and y == q) or (x == q and y == p):
                return True
            if " " not in p and " " not in q and ((p in forms_x and q in forms_y) or (
                    q in forms_x and p in forms_y)):
                return True
    return False


def _add(vocab: Vocabulary, template: Template, synonyms: bool = True,
         senses: tuple[str, ...] = (), avoid: tuple[str, ...] = ()) -> None:
    """Record a template and the verb phrases that ask for it, with the lexicon's synonyms.

    `senses` keeps only those synsets when the verb is in one of them; `avoid` leaves out
    those synsets.
    """
    vocab.templates.append(template)
    key = template.verb
    if not key:
        return
    for form in base_forms(key[0]):
        vocab.verbs[form].append(VerbEntry(key, template, template.weight, False))
    if not synonyms:
        return
    weight = template.weight - 1
    for said, forms in _synonyms(key, senses, avoid):
        for form in forms:
            vocab.verbs[form].append(VerbEntry(said, template, weight, True))


def _add_capability(vocab: Vocabulary, cap: Capability, roles: Roles) -> None:
    """Templates of one capability: phrases, name, description verbs, choices, roles."""
    for phrase in cap.phrases:
        template = _phrase_template(cap, phrase)
        if template is None:
            continue
        directed = any(prep in ("to", "into", "onto", "towards") for _, prep in template.slots)
        senses: tuple[str, ...] = ()
        if directed and roles.put:
            senses = ROLE_SYNSETS[PUT]
        elif directed and roles.move:
            senses = ROLE_SYNSETS[MOVE]
        _add(vocab, template, senses=senses)
    named = _name_template(cap)
    if named is not None:
        _add(vocab, named)
    # A later verb of a description ("picks up ... and stows it") keeps no synonyms of the
    # opposite role: a capability that takes is never asked for by "leave" or "drop".
    opposed = ((*ROLE_SYNSETS[PUT], "deliver") if roles.take else ()) + (
        ROLE_SYNSETS[TAKE] if roles.put else ())
    for k, description in enumerate(_description_templates(cap)):
        _add(vocab, description, avoid=opposed if k else ())
    for param in cap.robot_parameters():
        # A choice can name the act: "dim the lights" (scene: dim), "a load test".
        for choice in param.choices or ():
            said = words_of(str(choice))
            if param.type == "text" and said and said[0] not in FUNCTION_WORDS:
                _add(vocab, Template(capability=cap.name, source="choice", verb=said,
                                     weight=SYNONYM, text=f"{param.name}: {choice}"),
                     synonyms=False)
    _add_products(vocab, cap)
    for role, target in ((MOVE, roles.move), (TAKE, roles.take),
                         (PUT, roles.put[0] if roles.put else None)):
        if target is None:
            continue
        slots: tuple[tuple[str, str], ...] = ((target, "to" if role == MOVE else ""),)
        if role == PUT and roles.put:
            slots = ((roles.put[0], ""), (roles.put[1], "to"))
        for synset in ROLE_SYNSETS[role]:
            template = Template(capability=cap.name, source="role", verb=(synset,),
                                slots=slots, weight=ROLE, text=f"{role} ({synset})", role=role)
            vocab.templates.append(template)
            for said, forms in _MEMBERS[synset]:
                for form in forms:
                    vocab.verbs[form].append(VerbEntry(said, template, ROLE, True))


# id(capability) -> (the capability, its product forms): asked for every reading of a clause;
# keyed by identity, since hashing a capability costs more than the forms themselves.
_PRODUCT_FORMS: dict[int, tuple[Capability, frozenset[str]]] = {}


def product_forms(cap: Capability) -> frozenset[str]:
    """The base forms of a capability's product nouns."""
    found = _PRODUCT_FORMS.get(id(cap))
    if found is None or found[0] is not cap:
        if len(_PRODUCT_FORMS) > 65536:
            _PRODUCT_FORMS.clear()
        found = _PRODUCT_FORMS[id(cap)] = (
            cap, frozenset(f for n in product_nouns(cap) for f in base_forms(n)))
    return found[1]


def product_nouns(cap: Capability) -> tuple[str, ...]:
    """The nouns of what a capability makes.

    The words of its effects' predicates that are no verb forms ("shift_report_sent": shift,
    report; "photo_taken": photo; "watered": none).
    """
    out: list[str] = []
    for atom in cap.add_effects:
        for word in words_of(atom.predicate):
            if word in FUNCTION_WORDS or word.endswith(("ed", "en")) or IRREGULAR.get(word) or \
                    len(word) < 3 or word.isdigit():
                continue
            out.append(word)
    return tuple(dict.fromkeys(out))


def effect_verbs(cap: Capability) -> tuple[str, ...]:
    """Verbs whose participle names what a capability makes true ("marked": mark)."""
    out: list[str] = []
    for atom in cap.add_effects:
        for word in words_of(atom.predicate):
            if not word.endswith("ed") or len(word) < 5 or word in FUNCTION_WORDS:
                continue
            verbs = [f for f in base_forms(word) if f != word and f in _LEXICON_VERBS]
            out += verbs[:1] or [f for f in sorted(base_forms(word), key=len) if f != word
                                 and len(f) >= 3][:1]
    return tuple(dict.fromkeys(out))


def _add_products(vocab: Vocabulary, cap: Capability) -> None:
    """A capability's product nouns said as its verb.

    "message Sarah", "photograph the kitchen" (a noun synonym), "voice note to my son"; with a
    light verb too ("send in the shift report": see readings.match_verbs).
    """
    for verb in effect_verbs(cap):
        # "mark the face ..." for a capability that makes marked(wall, mark)
        said = Template(capability=cap.name, source="product", verb=(verb,), weight=PRODUCT,
                        text=f"{verb} (what it makes true)")
        vocab.templates.append(said)
        for form in base_forms(verb):
            vocab.verbs[form].append(VerbEntry((verb,), said, PRODUCT, False))
    # "(I'd like) a photo of the vase", "I need a scan of box 9": photographed(piece) makes
    # a photograph, scanned(box) a scan: the verb of the effect is its noun too
    nouns = product_nouns(cap) or effect_verbs(cap)
    if not nouns:
        return
    template = Template(capability=cap.name, source="product", verb=(nouns[0],),
                        literals=nouns[1:], weight=PRODUCT, text=" ".join(nouns))
    vocab.templates.append(template)
    for noun in nouns:
        rest = tuple(n for n in nouns if n != noun)
        said = Template(capability=cap.name, source="product", verb=(noun,), literals=rest,
                        weight=PRODUCT, text=" ".join(nouns))
        for word in (noun, *(s for s in _NOUN_SYNONYMS.get(noun, ()) if " " not in s)):
            for form in base_forms(word):
                vocab.verbs[form].append(VerbEntry((word,), said, PRODUCT, word != noun))


def _capability_words(cap: Capability) -> frozenset[str]:
    """Base forms of every word a capability's phrases, name, description and parameters use.

    Of the description, its first sentence: what the capability does. The rest tells what it
    needs ("The arm must be folded"), and "go to the store room with your arm out" is not
    explained by it.
    """
    found: set[str] = set()
    does = re.split(r"(?<=[.!?])\s+", cap.description.strip(), maxsplit=1)[0]
    texts = [*(_SLOT.sub(" ", phrase) for phrase in cap.phrases), cap.name, does,
             *product_nouns(cap)]
    texts += [f"{p.name} {p.description}" for p in cap.parameters]
    texts += [str(c).lower() for p in cap.parameters for c in p.choices or ()]
    for text in texts:
        for w in words_of(text):
            found |= base_forms(w)
    return frozenset(w for w in found if w not in FUNCTION_WORDS)


_DENIALS = frozenset({"nothing", "no", "not", "none", "never", "without", "nobody"})
# A particle that turns a participle's sense: "folded out" and "folded (in)".
_TURNING = frozenset({"out"})


def _add_predicates(vocab: Vocabulary, domain: Domain) -> None:
    """The words of each predicate, and what one-argument predicates say about objects."""
    opposites: dict[str, set[str]] = defaultdict(set)
    for a, b in OPPOSITES:
        opposites[a].add(b)
        opposites[b].add(a)
    for pred in domain.predicates:
        pwords: set[str] = set()
        said = words_of(pred.description)
        # "the gripper holds nothing": a word said as not so is no word of the state
        denied = {k for k, w in enumerate(said) for k in (k - 1, k + 1) if w in _DENIALS}
        for w in (*words_of(pred.name), *(w for k, w in enumerate(said) if k not in denied)):
            if w not in FUNCTION_WORDS or w in PARTICLES or w in ("at", "open", "full"):
                pwords |= base_forms(w)
        vocab.predicate_words[pred.name] = frozenset(pwords)
        vocab.predicate_particles[pred.name] = {
            f: said[k + 1] for k, w in enumerate(said[:-1]) if said[k + 1] in _TURNING
            and w not in FUNCTION_WORDS for f in base_forms(w)}
        if len(pred.args) != 1 or pred.name in (vocab.robot_at, *vocab.holding):
            continue
        # The words of its name that are not its argument's type: "door_open" -> open.
        type_words = {f for t in domain.ancestors(pred.args[0]) for w in words_of(t)
                      for f in base_forms(w)}
        own = [w for w in words_of(pred.name) if w not in FUNCTION_WORDS or w in (
            "on", "off", "open", "full", "in", "out", "up", "down")]
        # "curtains_open": "open" is the state, "curtains" a part every room has;
        # "dirty", "running": the whole name is the state.
        last = own[-1:]
        state = {f for w in last for f in base_forms(w)} - type_words
        parts = {f for w in own[:-1] for f in base_forms(w)} - type_words - state
        if state:
            vocab.state_words[pred.name] = frozenset(state)
            vocab.state_opposites[pred.name] = frozenset(
                f for w in last for o in opposites.get(w, ()) for f in base_forms(o)) - state
        if parts:
            vocab.part_words[pred.name] = frozenset(parts)
    vocab.part_nouns = frozenset(w for part in vocab.part_words.values() for w in part)
    # the nouns of zero-argument predicates' names: "mast_light_on" -> mast, light
    states = {w for pair in OPPOSITES for w in pair}
    # ... and of their descriptions: "the robot's amber warning beacon is on" -> warning
    own_nouns = {f for pred in domain.predicates if not pred.args
                 for w in (*words_of(pred.name), *words_of(pred.description))
                 if w not in FUNCTION_WORDS and
                 w not in PARTICLES and w not in states and not w.endswith("ed")
                 and not w.startswith("lingua") for f in base_forms(w)}
    # ... and the nouns of the phrases of capabilities that change only such states:
    # "turn on your light" of headlamp_on makes "the light" the headlamp
    zero = {pred.name for pred in domain.predicates if not pred.args}
    for cap in domain.capabilities:
        changed = [a.predicate for a in (*cap.add_effects, *cap.delete_effects)]
        if not changed or any(p not in zero for p in changed) or any(
                not p.is_value and not p.planning_only for p in cap.parameters):
            continue
        for phrase in cap.phrases:
            nouns = {f for w in words_of(_SLOT.sub(" ", phrase))[1:] if w not in FUNCTION_WORDS
                     and w not in PARTICLES and w not in states and not w.endswith("ed")
                     for f in base_forms(w)}
            own_nouns |= nouns
            for name in changed:
                vocab.predicate_words[name] = vocab.predicate_words[name] | nouns
    vocab.own_words = frozenset(own_nouns)
    _add_switched_states(vocab, domain)


# Verbs that switch a thing on or off: "turn the music off", "switch the pump on".
_SWITCHING = frozenset({"turn", "switch", "put", "flip", "power", "shut"})


def _add_switched_states(vocab: Vocabulary, domain: Domain) -> None:
    """"on" and "off" as words of the one fact a switching phrase changes.

    A capability whose only effect is one predicate and whose phrase switches something on or
    off ("turn the music off" of pause_music, whose effect is not music_playing) says what
    "on" means for that predicate: "keep the music off" and "music on" then read as its facts.
    """
    for cap in domain.capabilities:
        changed = {(e.predicate, True) for e in cap.add_effects} | {
            (e.predicate, False) for e in cap.delete_effects}
        if len(changed) != 1:
            continue
        ((name, made), ) = changed
        for phrase in cap.phrases:
            said = words_of(_SLOT.sub(" ", phrase))
            if not said or said[0] not in _SWITCHING:
                continue
            for w in said[1:]:
                if w in ("on", "off"):
                    on = (w == "on") == made
                    vocab.predicate_words[name] = vocab.predicate_words.get(
                        name, frozenset()) | {"on" if on else "off"}


def build_vocabulary(domain: Domain) -> Vocabulary:
    """Analyse a domain's capabilities, phrases and predicates once."""
    vocab = Vocabulary(domain=domain)
    robot_at: dict[str, int] = defaultdict(int)
    holding: set[str] = set()
    constants = frozenset(c.name for c in domain.constants)
    all_roles = {cap.name: _roles(cap, constants) for cap in domain.capabilities}
    # What a take makes true is holding; a capability that needs the thing held already acts
    # on what the robot holds ("check in the book": holding(book) -> checked_in(book)): no take.
    taken = {e.predicate for cap in domain.capabilities for e in cap.add_effects
             if all_roles[cap.name].take and e.args == (all_roles[cap.name].take,)}
    for cap in domain.capabilities:
        thing = all_roles[cap.name].take
        if thing and any(pre.args == (thing,) and pre.predicate in taken and not any(
                e.predicate == pre.predicate for e in cap.add_effects)
                for pre in cap.preconditions):
            all_roles[cap.name].take = None
    for cap in domain.capabilities:
        roles = all_roles[cap.name]
        vocab.roles[cap.name] = roles
        vocab.words[cap.name] = _capability_words(cap)
        _add_capability(vocab, cap, roles)
        for effect in cap.add_effects:
            if roles.move and effect.args == (roles.move,):
                robot_at[effect.predicate] += 1
            if roles.take and effect.args == (roles.take,):
                holding.add(effect.predicate)
    vocab.robot_at = max(robot_at, key=lambda p: robot_at[p]) if robot_at else None
    vocab.holding = frozenset(holding)
    _add_predicates(vocab, domain)
    return vocab


def robot_location(vocab: Vocabulary, facts: tuple[Atom, ...] | frozenset[Atom]) -> str | None:
    """Where the robot is in these facts, or None when the domain does not say."""
    if vocab.robot_at is None:
        return None
    for fact in facts:
        if fact.predicate == vocab.robot_at and len(fact.args) == 1:
            return fact.args[0]
    return None
