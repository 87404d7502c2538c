# SPDX-License-Identifier: MIT
"""Stages: the goal facts a clause's reading asks for.

The goal of a capability reading is what the capability makes true about the objects the words
name (what it makes false only when it makes nothing true: closing, unlocking, removing), so
the planner, not the interpreter, chooses the steps and inserts the prerequisites. Parameters
the words leave open are filled from the state when a precondition decides them (the robot's
place, where an item lies), from an object's attributes ("deliver the letter" goes to its
recipient), from the previous clause, or asked about. "both", "all" and plurals give one fact
per object in one stage; a coordination ("the book and the bottle") one stage per member.
"""

from __future__ import annotations

import itertools
from collections.abc import Mapping

from lingua_pddl.domain import ArgValue, Capability, value_label
from lingua_pddl.facts import Atom, Literal
from lingua_pddl.goals import references
from lingua_pddl.goals.mentions import Mention
from lingua_pddl.goals.readings import Parse, Reading
from lingua_pddl.goals.scene import Scene
from lingua_pddl.goals.spec import Ambiguity
from lingua_pddl.goals.turn import Draft, Stage

MAX_ASKED = 8  # a question lists at most this many candidates


def goal_stages(scene: Scene, reading: Reading, turn: Draft) -> list[tuple[Literal, ...]] | None:
    """The goal stages of a reading, or None after recording why there is none."""
    cap = scene.domain.capability(reading.capability)
    assert cap is not None
    roles = scene.vocab.roles.get(cap.name)
    names = list(reading.objects)
    # A coordination ("the book and the bottle") is reached member by member, in order;
    # "both", "all" and plurals in one stage; several destinations one after the other.
    ordered = next((n for n in names if n in reading.sequence), None)
    groups: list[tuple[str, ...] | None] = list(reading.sequence[ordered]) if ordered \
        else [None]
    moving = roles is not None and roles.move is not None
    stages: list[tuple[Literal, ...]] = []
    for group in groups:
        objects = dict(reading.objects)
        if ordered is not None and group is not None:
            objects[ordered] = group
        choices = [objects[n] if (n in reading.every or n == ordered) else objects[n][:1]
                   for n in names]
        stage: list[Literal] = []
        for combo in itertools.product(*choices):
            binding = dict(zip(names, combo))
            literals, missing = goal_effects(scene, cap, binding, reading.values, turn)
            if literals is None:
                turn.ambiguous += missing
                return None
            if moving and roles is not None and roles.move in binding and len(choices[
                    names.index(roles.move)]) > 1:
                stages.append(tuple(literals))
            else:
                stage += literals
        if stage:
            stages.append(tuple(dict.fromkeys(stage)))
    if not any(stages):
        turn.problems.append(f"{cap.name} says nothing about these objects")
        return None
    _forbid_excepted(scene, cap, reading, turn)
    return stages


def _forbid_excepted(scene: Scene, cap: Capability, reading: Reading, turn: Draft) -> None:
    """Forbid what the reading would make true of the objects excepted.

    "every box except box 3": sealing box 3 must not happen; the exception is a prohibition
    too.
    """
    for name, mention in reading.mentions.items():
        param = cap.param(name)
        if not mention.excluded or param is None:
            continue
        words = {n: o[0] for n, o in reading.objects.items() if o}
        excepted: list[tuple[str, str]] = []  # (parameter, object)
        for obj in mention.excluded:
            if scene.is_type(obj, param.type):
                excepted.append((name, obj))
                continue
            # "feed the reef tank the shrimp, but not the seahorse tank": another parameter's
            other = next((p.name for p in cap.parameters if p.name in words and
                          p.name != name and scene.is_type(obj, p.type)), None)
            if other is not None:
                excepted.append((other, obj))
                continue
            tied = () if scene.is_argument(obj) else references.carriers(
                scene, (obj,), param.type, turn)  # "except the chandelier": its line
            if not tied:
                turn.problems.append(f"{cap.name} has no parameter for the exception {obj!r}")
            excepted += [(name, o) for o in tied]
        found: list[Literal] = []
        for parameter, obj in excepted:
            literals, _ = goal_effects(scene, cap, {**words, parameter: obj}, reading.values,
                                       turn)
            found += literals or []
        if found:
            turn.forbid(found, mention.text)


def goal_effects(scene: Scene, cap: Capability, words: Mapping[str, str],
             values: Mapping[str, ArgValue], turn: Draft
             ) -> tuple[list[Literal] | None, list[Ambiguity]]:
    """What `cap` makes true (else false) about the objects the words name.

    Parameters the words leave open are filled from the state where a precondition
    determines them (the robot's place, where an item is); a parameter that still matters
    and has several candidates is asked about.
    """
    binding: dict[str, str] = dict(words)
    for p in cap.parameters:
        if p.is_value:
            if p.name in values:
                binding[p.name] = value_label(values[p.name], p.type)
            elif p.default is not None:
                binding[p.name] = value_label(p.check_value(p.default), p.type)
    placed: set[str] = set()  # filled by where the robot is
    infer(scene, cap, binding, turn, placed=placed)
    known = set(binding)
    infer(scene, cap, binding, turn, robot=True, placed=placed)
    _from_attributes(scene, cap, binding)
    _same_as_before(scene, cap, binding, turn)
    # Parameters sent to the robot that the state or an earlier clause decides count as
    # named: "feed Rosie" (the feed in the hopper), "take the sign off the door" (of the
    # room the robot went to).
    inferred = {k: v for k, v in binding.items() if k not in known}
    words = {**words, **inferred, **_here(scene, cap, binding, turn)}
    constants = {c.name for c in scene.domain.constants}

    def ground(atom: Atom) -> Atom | None:
        args = []
        for a in atom.args:
            if a in binding:
                args.append(binding[a])
            elif a in constants:
                args.append(a)
            else:
                return None
        return Atom(atom.predicate, tuple(args))

    def about_words(atom: Atom) -> bool:
        return any(a in words or (a in values) for a in atom.args)

    # What it makes false counts only when it makes nothing true about these objects
    # (closing, unlocking, removing).
    open_about_words = False
    for effects, positive in ((cap.add_effects, True), (cap.delete_effects, False)):
        about = [a for a in effects if about_words(a)]
        literals = [Literal(g, positive) for a in about for g in [ground(a)] if g is not None]
        if literals:
            return literals, []
        if about and positive:
            open_about_words = True
            break
    # What it makes true regardless of its parameters: "stabilize", "go home", "land"; never
    # a side effect of an act on objects no word named ("pop your tray out" is no hand-over
    # of nothing that leaves the gripper empty).
    parameters = {p.name for p in cap.parameters}
    open_object = any(not p.is_value and not p.planning_only and p.name not in binding and any(
        p.name in a.args for a in cap.add_effects) for p in cap.parameters)
    for effects, positive in ((cap.add_effects, True), (cap.delete_effects, False)):
        if open_about_words or open_object:
            break
        literals = [Literal(a, positive) for a in effects
                    if not any(x in parameters for x in a.args)]
        if literals and (positive or not cap.add_effects):
            return literals, []
    # What it makes true where the robot does it, the place known from the state ("measure
    # the gas": gas_reading of where the robot is).
    located = {p.name for p in cap.parameters if p.planning_only and p.name in binding and any(
        a.predicate == scene.vocab.robot_at and a.args == (p.name,) for a in cap.preconditions)}
    if located and not open_about_words:
        literals = [Literal(g, True) for a in cap.add_effects if a.args and all(
            x in located or x not in parameters for x in a.args) for g in [ground(a)]
            if g is not None]
        if literals:
            return literals, []
    # A parameter the words left open decides the goal: ask which one is meant.
    asks: list[Ambiguity] = []
    for p in cap.parameters:
        if p.is_value or p.name in binding:
            continue
        if not any(p.name in a.args for a in (*cap.add_effects, *cap.delete_effects)):
            continue
        pool = tuple(sorted(n for n in scene.types if scene.is_type(n, p.type)))
        if len(pool) == 1:
            binding[p.name] = pool[0]
            return goal_effects(scene, cap, {**words, p.name: pool[0]}, values, turn)
        if not pool or len(pool) > MAX_ASKED:
            turn.problems.append(f"{cap.name} needs a {p.type}: which one?")
            return None, []
        asks.append(Ambiguity(mention=p.type.replace("_", " "), candidates=pool))
    if not asks:
        turn.problems.append(f"{cap.name} says nothing about these objects")
    return None, asks

def infer(scene: Scene, cap: Capability, binding: dict[str, str], turn: Draft,
           robot: bool = False, placed: set[str] | None = None) -> None:
    """Fill planning-only parameters that a precondition and the state determine.

    With `robot`, parameters sent to the robot. A fact that names the other arguments
    decides first ("where the item lies", "the feed in the hopper"); the robot's own place
    decides a planning-only parameter that only the robot's position constrains, and one
    sent to the robot when the words put something down where it is ("put it down").
    `placed` collects the parameters the robot's place filled: facts about those alone
    decide nothing sent to the robot ("pick up" said of nothing is a question).
    """
    places = (False, True) if not robot or turn.down_here else (False,)
    placed = placed if placed is not None else set()
    for robot_place in places:
        for p in cap.parameters:
            if p.name in binding or p.is_value or p.planning_only == robot:
                continue
            for atom in cap.preconditions:
                if p.name not in atom.args:
                    continue
                if atom.predicate == scene.vocab.robot_at and len(atom.args) == 1:
                    if robot_place and turn.location is not None and \
                            scene.is_type(turn.location, p.type):
                        binding[p.name] = turn.location
                        placed.add(p.name)
                        break
                    continue
                others = [a for a in atom.args if a != p.name]
                if not all(a in binding for a in others):
                    continue
                if robot and others and all(a in placed for a in others) and \
                        not turn.down_here:
                    # "pick up" said of nothing: what lies where the robot stands is a guess.
                    continue
                found = {f.args[atom.args.index(p.name)] for f in turn.facts
                         if f.predicate == atom.predicate and len(f.args) == len(atom.args)
                         and all(f.args[k] == binding[a] for k, a in enumerate(atom.args)
                                 if a != p.name)}
                if len(found) == 1:
                    binding[p.name] = found.pop()
                    break

def _same_as_before(scene: Scene, cap: Capability, binding: dict[str, str], turn: Draft) -> None:
    """Fill an object the effects need with the one of that type the previous clause named.

    "switch on camera 1 and start recording" records with camera 1.
    """
    previous = turn.previous
    if previous is None:
        return
    named = [o for objects in previous.objects.values() for o in objects]
    for p in cap.parameters:
        if p.name in binding or p.is_value or p.planning_only:
            continue
        if not any(p.name in a.args for a in (*cap.add_effects, *cap.delete_effects)):
            continue
        fitting = [o for o in named if scene.is_type(o, p.type)]
        if len(fitting) == 1:
            binding[p.name] = fitting[0]

def _from_attributes(scene: Scene, cap: Capability, binding: dict[str, str]) -> None:
    """Fill a parameter that an object's attribute names.

    "deliver the letter" goes to the letter's recipient (`recipient: lena`).
    """
    for p in cap.parameters:
        if p.name in binding or p.is_value:
            continue
        for value in list(binding.values()):
            target = scene.belongs(value, p.name, p.type)
            if target is not None:
                binding[p.name] = target
                break

def _here(scene: Scene, cap: Capability, binding: dict[str, str], turn: Draft) -> dict[str, str]:
    """Fill a place parameter the words leave open with where a clause took the robot.

    "head up to room 305 and take the sign off the door" is room 305's door. Returns the
    parameters it filled.
    """
    place = turn.named_place
    filled: dict[str, str] = {}
    if place is None:
        return filled
    roles = scene.vocab.roles.get(cap.name)
    for p in cap.parameters:
        if p.name in binding or p.is_value or not scene.is_type(place, p.type):
            continue
        at_robot = any(a.predicate == scene.vocab.robot_at and a.args == (p.name,)
                       for a in cap.preconditions)
        if at_robot or (roles is not None and roles.move == p.name):
            binding[p.name] = filled[p.name] = place
    return filled


def record_stages(scene: Scene, reading: Reading, stages: list[tuple[Literal, ...]],
                  parse: Parse, turn: Draft) -> None:
    """Add a reading's stages to the turn, with what they change.

    The world, what "it", "them", "her" and "there" mean next, the bindings, where the robot
    is.
    """
    cap = scene.domain.capability(reading.capability)
    assert cap is not None
    used = {p.name for p in cap.pddl_parameters()}
    fixed = {k: v for k, v in reading.values.items() if k not in used}
    if fixed:
        turn.values.setdefault(cap.name, {}).update(fixed)
    roles = scene.vocab.roles.get(cap.name)
    if roles is not None and roles.put and roles.put[0] in reading.objects and \
            turn.stages and turn.stages[-1].taken and (
                len(turn.stages[-1].taken) == 1 or _one_at_a_time(scene, turn.stages[-1])) and \
            set(turn.stages[-1].taken) <= set(
                reading.objects[roles.put[0]]) and all(
                set(lit.atom.args) <= set(turn.stages[-1].taken)
                for lit in turn.stages[-1].literals) and not all(
                (lit.atom in turn.context.world.facts) == lit.positive
                for stage in stages for lit in stage):
        # ("scoop up the piranha and then release it": put back where it was, the catch
        # itself was asked for)
        # "pick up X and put it on Y": taking it is part of putting it (not "load X into the
        # top compartment, then take it up to 204": where it was put was asked for; nor "pick
        # up all the dishes and bring them down" when the robot can hold them all at once)
        turn.stages.pop()
    for stage in stages:
        taken = reading.objects.get(roles.take, ()) if roles is not None and roles.take \
            else ()
        turn.stages.append(Stage(stage, parse.clause.source(parse.start, parse.end),
                                 tuple(taken), repeat=turn.repeating))
        for lit in stage:
            if lit.positive:
                turn.facts.add(lit.atom)
            else:
                turn.facts.discard(lit.atom)
    # Everyone named on the way is someone "him" or "her" can mean next ("the parcel for
    # Tom ... deliver it to him"), before the objects the capability took.
    for mention in parse.mentions:
        for inner in (mention, mention.relation, *mention.members):
            if inner is not None and len(inner.candidates) == 1 and not inner.pronoun:
                if inner is not mention:
                    turn.remember(inner.candidates[0])
                if scene.place_type is not None and scene.is_type(inner.candidates[0],
                                                                  scene.place_type):
                    turn.place = inner.candidates[0]  # "the keys from the hall ... there"
        for owner in mention.possessor:
            turn.remember(owner)
            turn.owners.append(owner)
    for name, mention in reading.mentions.items():
        objects = reading.objects[name]
        if mention.pronoun in ("", "it", "them", "person"):
            if len(objects) > 1:
                turn.recent_set = objects
            for obj in objects:
                if obj in turn.recent:
                    turn.recent.remove(obj)
                turn.recent.append(obj)
        if mention.pronoun == "":
            if len(objects) == 1:
                turn.bindings[mention.text] = objects[0]
            else:
                for obj in objects:
                    turn.bindings[f"{mention.text} ({obj})"] = obj
        if not scene.is_thing(cap, name) and (scene.place_type is None or scene.is_type(
                objects[0], scene.place_type)):
            turn.place = objects[0]  # a place, not a person given to: what "there" means
            turn.named_place = objects[0]
    # Where the robot is after this clause.
    binding = {n: o[0] for n, o in reading.objects.items()}
    infer(scene, cap, binding, turn)
    # Where the last move of the clause takes it ("to the quay and back": back).
    moves = [lit.atom.args[0] for stage in stages for lit in stage if lit.positive
             and lit.atom.predicate == scene.vocab.robot_at and lit.atom.args]
    moved = moves[-1] if moves else None
    if moved is None:
        for atom in cap.preconditions:
            if atom.predicate == scene.vocab.robot_at and atom.args and \
                    atom.args[0] in binding:
                moved = binding[atom.args[0]]
    if moved is not None:
        if turn.location is not None and scene.vocab.robot_at:
            turn.facts.discard(Atom(scene.vocab.robot_at, (turn.location,)))
            turn.facts.add(Atom(scene.vocab.robot_at, (moved,)))
        turn.location = moved
        turn.place = turn.place or moved
        turn.named_place = moved
    turn.previous = reading

def note_bindings(mention: Mention | None, turn: Draft) -> None:
    """Record a mention a condition named: its binding, and what "it"/"them" mean next."""
    if mention is None or mention.pronoun or not mention.candidates:
        return
    if len(mention.candidates) == 1:
        turn.bindings[mention.text] = mention.candidates[0]
        if mention.candidates[0] not in turn.recent:
            turn.recent.append(mention.candidates[0])
    else:
        turn.recent_set = mention.candidates

def explain_reading(reading: Reading, text: str, parse: Parse, turn: Draft) -> None:
    """Add how a clause was read (verb, capability, arguments, mentions) to the explanation."""
    verb = " ".join(parse.words[i] for i in reading.verb) or "(the previous verb)"
    how = f"{reading.template.source} {reading.template.text!r}"
    args = ", ".join(f"{k}={'+'.join(v)}" for k, v in reading.objects.items())
    vals = ", ".join(f"{k}={v}" for k, v in reading.values.items())
    inner = ", ".join(x for x in (args, vals) if x)
    turn.explanation.append(f"{text!r}: {verb!r} -> {reading.capability}({inner}) by {how}"
                            f" (score {reading.score:.1f})")
    for name, mention in reading.mentions.items():
        if mention.pronoun == "":
            turn.explanation.append(f"  {mention.text!r} -> {'+'.join(reading.objects[name])}")
        else:
            turn.explanation.append(f"  {mention.pronoun!r} -> "
                                    f"{'+'.join(reading.objects[name])}")
    if reading.unknown:
        turn.explanation.append(f"  not understood: {', '.join(reading.unknown)}")


def _one_at_a_time(scene: Scene, stage: Stage) -> bool:
    """True when what a take stage makes true is held one thing at a time.

    The capability that makes it uses up a state of the robot's own (`not hand_free`), so
    "take both carrots out and put them on the counter" cannot hold both before putting.
    """
    made = {lit.atom.predicate for lit in stage.literals if lit.positive}
    takes = [cap for cap in scene.domain.capabilities
             if any(e.predicate in made for e in cap.add_effects)]
    return bool(takes) and all(any(not d.args for d in cap.delete_effects) for cap in takes)
