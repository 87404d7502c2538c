# SPDX-License-Identifier: MIT
"""Evidence in the words: which objects an instruction can be talking about.

Symbol checks stop a model's undeclared names, not a declared but wrong one ("go to the table"
read as `robot_at(charging_dock)`). An object a goal names must be referred to by the words:
by its name, an alias, its type or attributes, a relation through the world's facts ("the cup
on the counter"), a pronoun or a place word the dialogue gives a meaning ("it", "there",
"back", "me"), or be the robot's own place ("put it down"). `unreferenced_objects` lists the
goal's objects nothing refers to.
"""

from __future__ import annotations

from lingua_pddl.goals.clauses import split_instruction
from lingua_pddl.goals.context import DialogueContext
from lingua_pddl.goals.lexicon import SELF_WORDS
from lingua_pddl.goals.mentions import Mention, Relations, find_mentions
from lingua_pddl.goals.scene import Scene
from lingua_pddl.goals.spec import GoalSpec


def unreferenced_objects(scene: Scene, text: str, spec: GoalSpec,
                         context: DialogueContext | None = None) -> tuple[str, ...]:
    """The objects in `spec`'s goal (and prohibitions) that no word of `text` refers to."""
    named = referenced_objects(scene, text, context)
    said = [w for clause in split_instruction(text, scene.vocab.is_verb, scene.joined)
            for w in clause.words if len(w) >= 4]
    world = context.world if context is not None else scene.world
    # The robot's own place is implicit where something is put or done ("put it down"),
    # never where it is to go: "go to the table" is not robot_at(where it stands).
    here = scene.robot_location(world.facts)
    out: list[str] = []
    facts = [lit.atom for stage in spec.stages for lit in stage]
    facts += [lit.atom for lit in spec.constraints.never]
    for atom in facts:
        implicit = {here} if here is not None and atom.predicate != scene.vocab.robot_at \
            else set()
        for arg in atom.args:
            if arg in scene.types and arg not in named and arg not in implicit and \
                    arg not in out and not _misspelt(scene, arg, said):
                out.append(arg)
    return tuple(out)


def _misspelt(scene: Scene, name: str, said: list[str]) -> bool:
    """True when a word said is one letter off a word of the object's name or alias.

    A typo ("the tablet" for the table) still refers to the object.
    """
    entry = scene.index.entries.get(name)
    own = {w for phrase in (entry.phrases if entry else ()) for w in phrase if len(w) >= 4}
    return any(_one_off(w, o) for w in said for o in own)


def _one_off(a: str, b: str) -> bool:
    """True when `a` and `b` differ by one letter inserted, deleted or changed."""
    if a == b or abs(len(a) - len(b)) > 1:
        return a == b
    if len(a) == len(b):
        return sum(x != y for x, y in zip(a, b)) == 1
    short, long = (a, b) if len(a) < len(b) else (b, a)
    return any(long[:i] + long[i + 1:] == short for i in range(len(long)))


def referenced_objects(scene: Scene, text: str, context: DialogueContext | None = None
                       ) -> frozenset[str]:
    """Every object the words of `text` may refer to, in the world and dialogue given."""
    world = context.world if context is not None else scene.world
    facts = frozenset(world.facts)
    relations = Relations.of(facts, scene.types)
    out: set[str] = set()
    pronoun = False
    clauses = split_instruction(text, scene.vocab.is_verb, scene.joined)
    # A constant a capability's effects name is referred to by a word that asks for that
    # capability ("go home" for go_home: robot_at(home)); any other only by its name.
    asked = {e.template.capability for clause in clauses for w in clause.words
             for e in scene.vocab.entries(w)}
    constants = {c.name for c in scene.domain.constants}
    for cap in scene.domain.capabilities:
        if cap.name in asked:
            out |= {a for atom in (*cap.add_effects, *cap.delete_effects) for a in atom.args
                    if a in constants}
    for clause in clauses:
        words = clause.words
        if any(w in SELF_WORDS or w in ("i", "you") for w in words) and scene.user:
            out.add(scene.user)
        for mention in find_mentions(words, scene.index, relations):
            if mention.pronoun:
                pronoun = True
                if mention.pronoun in ("here", "there"):
                    here = scene.robot_location(facts)
                    out |= {here} if here else set()
            out |= _objects_of(mention)
    if pronoun and context is not None:
        out |= set(context.mentioned)
        out |= {p for p in (context.previous_location, context.start_location) if p}
        out |= set(scene.held(facts))
        home = scene.home()
        if home is not None:
            out.add(home)
    # What a named object is related to by a fact: "go to the cup" is where the cup is.
    for name in list(out):
        out |= relations.pairs.get(name, frozenset())
    return frozenset(out)


def _objects_of(mention: Mention) -> set[str]:
    out = set(mention.candidates) | set(mention.unnarrowed) | set(mention.possessor)
    for inner in (mention.relation, *mention.members):
        if inner is not None:
            out |= _objects_of(inner)
    return out
