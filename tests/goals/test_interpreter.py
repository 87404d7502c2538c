"""The Interpreter interface: the rules, a model checked against the words, rules then model.

The model is the scripted backend (recorded replies replayed in order): what it returns is
exactly what a real model could, and the checks after it are the real ones.
"""

import json

import pytest

from lingua_pddl.errors import BackendUnavailableError
from lingua_pddl.facts import Atom, Literal
from lingua_pddl.goals.context import DialogueContext
from lingua_pddl.goals.evidence import referenced_objects, unreferenced_objects
from lingua_pddl.goals.interpreter import (
    FallbackInterpreter,
    Interpreter,
    ModelInterpreter,
    make_interpreter,
)
from lingua_pddl.goals.rules import RulesInterpreter
from lingua_pddl.goals.spec import GoalSpec, GoalStatus
from lingua_pddl.loading import load_domain


def reply(*facts, bindings=()):
    return {"status": "planned",
            "stages": [[{"predicate": p, "args": list(a)} for p, *a in facts]],
            "bindings": [{"mention": m, "object": o} for m, o in bindings]}


@pytest.fixture(scope="module")
def humanoid():
    return load_domain("humanoid")


@pytest.fixture(scope="module")
def household():
    return load_domain("household")


def scripted(tmp_path, *replies):
    file = tmp_path / "replies.json"
    file.write_text(json.dumps(list(replies)))
    return ModelInterpreter("scripted", {"replies": str(file)})


def stages(spec):
    return [[str(lit) for lit in stage] for stage in spec.stages]


def test_every_interpreter_keeps_to_the_protocol(tmp_path, humanoid):
    made = [make_interpreter("rules"), scripted(tmp_path, reply(("robot_at", "table"))),
            make_interpreter("rules+scripted", {"replies": str(tmp_path / "replies.json")})]
    for interpreter in made:
        assert isinstance(interpreter.name, str)
        spec = interpreter.interpret("go to the table", humanoid.domain, humanoid.world,
                                     DialogueContext(world=humanoid.world), deadline=None)
        assert isinstance(spec, GoalSpec) and stages(spec) == [["robot_at(table)"]]
        assert spec.interpreter in ("rules", "scripted")
    # A class of one's own plugs in: the interface is the one method.
    class Echo:
        name = "echo"

        def interpret(self, text, domain, world, context=None, *, deadline=None):
            return GoalSpec(status=GoalStatus.NOT_UNDERSTOOD, reason=text)

    fallback = FallbackInterpreter(Echo(), make_interpreter("rules"))
    assert fallback.name == "echo+rules"
    spec = fallback.interpret("go to the table", humanoid.domain, humanoid.world)
    assert stages(spec) == [["robot_at(table)"]] and spec.interpreter == "rules"
    first: Interpreter = Echo()
    assert first.interpret("x", humanoid.domain, humanoid.world).reason == "x"


def test_the_rules_come_first_and_the_model_only_when_they_do_not_understand(
        tmp_path, humanoid):
    file = tmp_path / "replies.json"
    file.write_text(json.dumps([reply(("robot_at", "table"),
                                      bindings=[("the tablet", "table")])]))
    both = make_interpreter("rules+scripted", {"replies": str(file)})
    assert isinstance(both, FallbackInterpreter)
    spec = both.interpret("go to the door", humanoid.domain, humanoid.world)
    assert spec.interpreter == "rules" and stages(spec) == [["robot_at(door)"]]
    # The rules read no "proceed yonder": the model does, and "tablet" is one letter off
    # "table", so the words do refer to what its goal names.
    spec = both.interpret("proceed yonder to the tablet", humanoid.domain, humanoid.world)
    assert spec.interpreter == "scripted" and stages(spec) == [["robot_at(table)"]]


def test_a_model_goal_no_word_refers_to_falls_back_to_the_rules_reading(tmp_path, humanoid):
    """ "go to the table" read by a model as robot_at(charging_dock): declared, wrong."""
    model = scripted(tmp_path, reply(("robot_at", "charging_dock")))
    spec = model.interpret("go to the table", humanoid.domain, humanoid.world)
    assert spec.status is GoalStatus.PLANNED and stages(spec) == [["robot_at(table)"]]
    assert spec.interpreter == "rules"
    assert any("charging_dock" in line and "no word" in line for line in spec.explanation)


def test_a_model_goal_no_word_refers_to_is_a_question_when_the_rules_cannot_read_it(
        tmp_path, humanoid):
    model = scripted(tmp_path, reply(("robot_at", "charging_dock")))
    spec = model.interpret("proceed yonder to the table", humanoid.domain, humanoid.world)
    assert spec.status is GoalStatus.AMBIGUOUS
    assert spec.reason.startswith("Did you mean the charging dock?")
    assert [a.candidates for a in spec.ambiguous] == [("charging_dock",)]


def test_a_model_goal_the_words_support_is_planned_as_it_is(tmp_path, humanoid):
    model = scripted(tmp_path, reply(("robot_at", "kitchen")))
    spec = model.interpret("head over to the kitchen", humanoid.domain, humanoid.world)
    assert spec.interpreter == "scripted" and stages(spec) == [["robot_at(kitchen)"]]
    assert spec.mentioned == ("kitchen",)  # what "there" means next


def test_a_pronoun_refers_to_what_the_dialogue_named(tmp_path, household):
    world = household.world
    context = DialogueContext(world=world, mentioned=("red_cup",))
    model = scripted(tmp_path, reply(("holding", "red_cup")), reply(("holding", "red_cup")))
    spec = model.interpret("grab it", household.domain, world, context)
    assert spec.interpreter == "scripted" and stages(spec) == [["holding(red_cup)"]]
    # Without the dialogue, "it" refers to nothing yet: the red cup is a guess.
    spec = model.interpret("grab it", household.domain, world, DialogueContext(world=world))
    assert spec.status is not GoalStatus.PLANNED or spec.interpreter == "rules"


def test_referenced_objects_follow_names_types_relations_and_typos(household):
    scene = RulesInterpreter().reader(household.domain, household.world).scene
    found = referenced_objects(scene, "bring me the cup on the coffee table")
    assert {"user", "red_cup", "coffee_table"} <= found
    assert "bedroom" not in found
    spec = GoalSpec(status=GoalStatus.PLANNED,
                    stages=((Literal(Atom("item_at", ("red_cup", "shelf")), True),),))
    assert unreferenced_objects(scene, "put the red cup on the shelf", spec) == ()
    assert unreferenced_objects(scene, "put the red cup on the shelg", spec) == ()  # a typo
    assert unreferenced_objects(scene, "put the red cup away", spec) == ("shelf",)


def test_an_unknown_backend_names_the_choices():
    with pytest.raises(BackendUnavailableError, match="unknown backend 'nonesuch'"):
        make_interpreter("rules+nonesuch")
