"""The rules interpreter, one phenomenon per test, on the bundled domains."""

import pytest

from lingua_pddl.facts import Atom
from lingua_pddl.goals import DialogueContext, GoalStatus, RulesReader
from lingua_pddl.loading import load_domain


@pytest.fixture(scope="module")
def bundles():
    return {name: load_domain(name) for name in ["humanoid", "household", "warehouse", "drone"]}


def interpret(bundles, domain, text, context=None):
    b = bundles[domain]
    return RulesReader(b.domain, b.world).read(text, context or
                                                         DialogueContext(world=b.world))


def stages(spec):
    return [[str(lit) for lit in stage] for stage in spec.stages]


@pytest.mark.parametrize(("domain", "text", "expected"), [
    # clauses keep the user's order; "and", "then", commas, "afterwards"
    ("humanoid", "go to the table and pick up the bottle",
     [["robot_at(table)"], ["holding(bottle)"]]),
    ("humanoid", "go to the window, then come back home",
     [["robot_at(window)"], ["robot_at(home)"]]),
    ("humanoid", "go to the door afterwards go to the window",
     [["robot_at(door)"], ["robot_at(window)"]]),
    ("household", "go to the bedroom and then the kitchen",
     [["robot_at(bedroom)"], ["robot_at(kitchen)"]]),
    # verbs of the built-in lexicon
    ("humanoid", "head to the shelf", [["robot_at(shelf)"]]),
    ("humanoid", "grab the box", [["holding(box)"]]),
    ("humanoid", "take the book", [["holding(book)"]]),
    ("humanoid", "take the book to the table", [["item_at(book,table)"]]),
    ("humanoid", "deliver the tool to the door", [["item_at(tool,door)"]]),
    ("household", "move the blue book to the bedroom", [["item_at(blue_book,bedroom)"]]),
    ("household", "drop the red cup in the kitchen", [["item_at(red_cup,kitchen)"]]),
    ("household", "inspect the white cup", [["seen(white_cup)"]]),
    ("household", "check the red cup", [["seen(red_cup)"]]),
    # "me" is the user object; pick-then-place merges into one goal
    ("household", "bring me the red cup", [["item_at(red_cup,user)"]]),
    ("household", "get me the red cup", [["item_at(red_cup,user)"]]),
    ("household", "pick up the white cup and bring it to me", [["item_at(white_cup,user)"]]),
    # names, aliases and attributes
    ("household", "pick up the bottle", [["holding(green_bottle)"]]),
    ("household", "go to the living room", [["robot_at(living_room)"]]),
    ("humanoid", "go to the dock", [["robot_at(charging_dock)"]]),
    ("humanoid", "charge at the dock", [["robot_at(charging_dock)"]]),
    ("household", "bring the cups to the table",
     [["item_at(red_cup,table)", "item_at(white_cup,table)"]]),
    # values: messages, numbers and units
    ("humanoid", "say good morning", [["said(good morning)"]]),
    ("humanoid", "announce that dinner is ready", [["said(dinner is ready)"]]),
    ("household", "tell me hello", [["spoken(hello)"]]),
    ("household", "wait ten seconds", [["waited(10)"]]),
    ("household", "wait for two minutes", [["waited(120)"]]),
    ("household", "pause for 2.5 seconds", [["waited(2.5)"]]),
    ("household", "wait half a minute", [["waited(30)"]]),
    ("household", "wait a minute", [["waited(60)"]]),
    # negated goals
    ("humanoid", "make sure the cup is not on the table", [["not item_at(cup,table)"]]),
    ("household", "ensure you are holding the blue book", [["holding(blue_book)"]]),
    # "go and get", recipients of messages, "come here", shared destinations
    ("humanoid", "go and get the cup", [["holding(cup)"]]),
    ("household", "say hi to me", [["spoken(hi)"]]),
    ("household", "come here", [["robot_at(user)"]]),
    ("household", "bring me the book and the bottle",
     [["item_at(blue_book,user)"], ["item_at(green_bottle,user)"]]),
    ("household", "bring the blue book to the bedroom, then come back",
     [["item_at(blue_book,bedroom)"], ["robot_at(living_room)"]]),
    ("humanoid", "go to the charging station", [["robot_at(charging_dock)"]]),
    # the domain's own phrases and verbs, no code for them
    ("humanoid", "stand up straight and balance", [["robot_is_balanced"]]),
    ("drone", "take off", [["flying"]]),
    ("drone", "inspect the bridge and land", [["inspected(bridge)"], ["landed"]]),
    ("warehouse", "bring tote 1 to station 2", [["tote_at(tote_1,station_2)"]]),
    ("warehouse", "charge the battery", [["battery(full)"]]),
])
def test_planned_goals(bundles, domain, text, expected):
    spec = interpret(bundles, domain, text)
    assert spec.status is GoalStatus.PLANNED, spec.reason
    assert stages(spec) == expected


@pytest.mark.parametrize(("text", "values"), [
    ("wave with your left hand", {"wave_hand": {"hand": "left"}}),
    ("walk to the shelf at 30 percent speed", {"navigate_to_location": {"speed": 0.3}}),
    ("go to the kitchen at full speed", {"navigate_to_location": {"speed": 1.0}}),
    ("pick up the cup with your left arm", {"pick_up_object": {"arm": "left"}}),
])
def test_values_for_capability_parameters(bundles, text, values):
    assert interpret(bundles, "humanoid", text).values == values


def test_bindings_name_the_mentions(bundles):
    spec = interpret(bundles, "humanoid", "go to the table and pick up the bottle")
    assert spec.bindings == {"the table": "table", "the bottle": "bottle"}


def test_ambiguity_is_asked_not_guessed(bundles):
    spec = interpret(bundles, "household", "Pick up the cup")
    assert spec.status is GoalStatus.AMBIGUOUS
    assert [(a.mention, a.candidates) for a in spec.ambiguous] == [
        ("the cup", ("red_cup", "white_cup"))]
    assert spec.reason == "Which cup: red_cup or white_cup?"


@pytest.mark.parametrize(("domain", "text", "words"), [
    ("humanoid", "fly to the moon", ["fly", "moon"]),
    ("humanoid", "open the door", ["open"]),
    ("humanoid", "pick up the banana", ["banana"]),
    ("household", "make coffee", ["make", "coffee"]),
    ("household", "go to the bathroom", ["bathroom"]),
    ("humanoid", "look at the cup", []),  # no capability to look in this domain
])
def test_not_understood_names_the_words(bundles, domain, text, words):
    spec = interpret(bundles, domain, text)
    assert spec.status is GoalStatus.NOT_UNDERSTOOD
    for word in words:
        assert word in spec.unknown and word in spec.reason


@pytest.mark.parametrize("text", ["stop", "Stop now", "halt", "cancel that", "abort"])
def test_stop(bundles, text):
    assert interpret(bundles, "humanoid", text).status is GoalStatus.STOP


def test_pronouns_and_references_come_from_context(bundles):
    b = bundles["household"]
    context = DialogueContext(world=b.world.with_facts(
        [*[f for f in b.world.facts if f.predicate not in ("hand_empty",)],
         Atom("holding", ("white_cup",))]))
    context.mention("white_cup")
    spec = interpret(bundles, "household", "put it on the table", context)
    assert stages(spec) == [["item_at(white_cup,table)"]]
    spec = interpret(bundles, "household", "put the cup on the table", context)
    assert stages(spec) == [["item_at(white_cup,table)"]]  # the cup it holds


def test_go_back_returns_to_the_previous_location(bundles):
    b = bundles["humanoid"]
    context = DialogueContext(world=b.world, previous_location="door")
    assert stages(interpret(bundles, "humanoid", "go back", context)) == [["robot_at(door)"]]
    spec = interpret(bundles, "humanoid", "go to the shelf, grab the book, then come back")
    assert stages(spec)[-1] == ["robot_at(charging_dock)"]


def test_there_and_it_within_one_instruction(bundles):
    spec = interpret(bundles, "humanoid", "pick up the phone and bring it to the table")
    assert stages(spec) == [["item_at(phone,table)"]]


def test_a_tag_filter_also_restricts_interpretation(bundles):
    b = bundles["humanoid"]
    spec = RulesReader(b.domain.restricted(["speech"]), b.world).read(
        "wave hello", DialogueContext(world=b.world))
    assert spec.status is GoalStatus.NOT_UNDERSTOOD


def test_interpretation_is_fast(bundles):
    import time

    b = bundles["household"]
    interpreter = RulesReader(b.domain, b.world)
    start = time.perf_counter()
    for _ in range(50):
        interpreter.read("take the blue book to the kitchen, then come back to the living "
                              "room", DialogueContext(world=b.world))
    assert (time.perf_counter() - start) / 50 < 0.05  # generous; the benchmark reports ~1 ms
