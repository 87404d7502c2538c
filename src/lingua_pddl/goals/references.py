# SPDX-License-Identifier: MIT
"""References: which objects a mention means, given what the turn and the dialogue say.

A name, an alias or a description gives its candidates (mentions.py); "it", "him", "them",
"there", "here" and "back" are resolved from the turn: what was named or held last, the place
named last, where the robot is or was. Several candidates are narrowed by context (the one
held, the one named last) before anything is asked.
"""

from __future__ import annotations

from lingua_pddl.goals.lexicon import EVERY_PERSON, PREPOSITIONS_GOAL
from lingua_pddl.goals.mentions import Mention
from lingua_pddl.goals.scene import Scene
from lingua_pddl.goals.turn import TurnState


def resolve(scene: Scene, mention: Mention, type_name: str, turn: TurnState
            ) -> tuple[str, ...]:
    """The objects of `type_name` a mention can mean (pronouns from context; () for none)."""
    if mention.pronoun in ("it", "person"):
        held = scene.held(turn.facts)
        for name in [*turn.nearby, *reversed(turn.recent), *held]:
            # (an owner named is someone, even where people are places the robot goes to)
            if scene.is_type(name, type_name) and not (
                    mention.pronoun == "person" and scene.is_thing_or_place(name) and
                    name not in turn.nearby):
                return (name,)
        return ()
    if mention.pronoun == "them":
        if turn.recent_set and all(scene.is_type(n, type_name) for n in turn.recent_set):
            return turn.recent_set
        held = [h for h in scene.held(turn.facts) if scene.is_type(h, type_name)]
        if held:
            return tuple(held)
        # "lead the seniors ... give them the tour": one group named before.
        for name in reversed(turn.recent):
            if scene.is_type(name, type_name):
                return (name,)
        return ()
    if mention.pronoun == "there":
        for place in (turn.place, turn.location):
            if place is not None and scene.is_type(place, type_name):
                return (place,)
        return ()
    if mention.pronoun == "here":
        for place in (scene.user if mention.prep == "" else None, turn.location):
            if place is not None and scene.is_type(place, type_name):
                return (place,)
        return ()
    if mention.pronoun == "user":  # the one who gives the instruction, if the world has them
        if scene.user is not None and scene.is_type(scene.user, type_name):
            return (scene.user,)
        return ()
    if mention.pronoun == "back":
        moved = turn.start is not None and turn.location != turn.start
        target = turn.start if moved else turn.context.previous_location or scene.home()
        if target is not None and scene.is_type(target, type_name):
            return (target,)
        return ()
    if mention.pronoun:
        return ()
    objects = tuple(c for c in mention.candidates if scene.is_type(c, type_name))
    if mention.words[:1] == ("everywhere",):
        objects = tuple(c for c in objects if scene.place_type is not None and
                        scene.is_type(c, scene.place_type))
    elif mention.words[:1] and mention.words[0] in EVERY_PERSON:
        objects = tuple(c for c in objects if not scene.is_thing_or_place(c))
    other = tuple(c for c in mention.excluded if not scene.is_type(c, type_name))
    if other and objects and not any(scene.is_argument(c) for c in other):
        # "fly everything out except the chandelier": not the chandelier's line. Such an
        # exception that ties to nothing of this type leaves nothing meant (never dropped
        # unsaid); one of another capability's kind is another clause's ("feed the reef tank
        # the shrimp, but not the seahorse tank").
        out = carriers(scene, other, type_name, turn)
        if not out:
            return ()
        objects = tuple(c for c in objects if c not in out)
    if not objects and mention.prep in PREPOSITIONS_GOAL and mention.candidates and \
            scene.place_type is not None and scene.domain.is_subtype(
                type_name, scene.place_type) and not any(scene.is_type(c, scene.place_type)
                                                      for c in mention.candidates):
        # "go to the cup", "fly to the tower", "the bucket to the penguins": the one place
        # facts relate it (or all of them) to.
        related: set[str] = set()
        for candidate in mention.candidates:
            here = {a for f in turn.facts if len(f.args) == 2 and candidate in f.args
                    for a in f.args if a != candidate and scene.is_type(a, type_name)}
            if not here:
                related = set()
                break
            related |= here
        if len(related) == 1:
            return (related.pop(),)
    if not objects and mention.candidates and not any(
            scene.is_argument(c) for c in mention.candidates):
        # "fly out the chandelier": no capability takes a chandelier, so it is named for the
        # line a fixed fact hangs it on (two backdrops on two lines: a question).
        return carriers(scene, mention.candidates, type_name, turn)
    return objects


def carriers(scene: Scene, candidates: tuple[str, ...], type_name: str, turn: TurnState
              ) -> tuple[str, ...]:
    """The objects of `type_name` that fixed binary facts tie each candidate to.

    () when one candidate has none: "the chandelier" is line 2, the one it hangs on.
    """
    found: set[str] = set()
    for candidate in candidates:
        tied = {a for f in turn.facts if len(f.args) == 2 and f.predicate in
                scene.static_predicates and candidate in f.args for a in f.args
                if a != candidate and scene.is_type(a, type_name)}
        if not tied:
            return ()
        found |= tied
    return tuple(sorted(found))


def narrow(scene: Scene, objects: tuple[str, ...], turn: TurnState) -> tuple[str, ...]:
    """One of several candidates when context says which.

    The one held, then the one named last, then the one where the robot is ("go to the shed,
    then take the rake": the rake in the shed, when only one is there).
    """
    held = [h for h in scene.held(turn.facts) if h in objects]
    if len(held) == 1:
        return (held[0],)
    recent = [m for m in reversed(turn.recent) if m in objects]
    if recent:
        return (recent[0],)
    # Only a place the words took the robot to (in this instruction, or the one before): where
    # it merely happens to stand says nothing of which one is meant.
    went = turn.named_place or turn.place
    if went is not None and went == turn.location:
        if went in objects:
            return (went,)  # "go to fermenter 2 and measure the gravity": of fermenter 2
        here = {o for f in turn.facts if len(f.args) == 2 and went in f.args
                for o in f.args if o in objects and o != went}
        if len(here) == 1:
            return (here.pop(),)
    return objects
