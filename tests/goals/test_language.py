"""The interpreter on language a domain author never listed, one class of the new-domain issue
per test: sentences written for the bundled domains and the tests' workshop robot (never the
dev set's)."""

from pathlib import Path

import pytest

from lingua_pddl.facts import Atom
from lingua_pddl.goals import DialogueContext, GoalStatus, RulesReader
from lingua_pddl.loading import load_domain

WORKSHOP = Path(__file__).with_name("workshop.yaml")


@pytest.fixture(scope="module")
def bundles():
    names = ["humanoid", "household", "warehouse", "drone", "blocksworld"]
    out = {name: load_domain(name) for name in names}
    out["workshop"] = load_domain(WORKSHOP)
    return out


def read(bundles, domain, text, context=None):
    b = bundles[domain]
    return RulesReader(b.domain, b.world).read(
        text, context or DialogueContext(world=b.world))


def stages(spec):
    return [[str(lit) for lit in stage] for stage in spec.stages]


def planned(bundles, domain, text):
    spec = read(bundles, domain, text)
    assert spec.status is GoalStatus.PLANNED, spec.reason
    return stages(spec)


@pytest.mark.parametrize(("domain", "text", "expected"), [
    # 1. a domain's own verb binds its objects and values
    ("workshop", "tighten the bracket to 30 newton metres", [["tightened(bracket,30)"]]),
    ("workshop", "paint the bike frame grey", [["painted(frame,grey)"]]),
    ("workshop", "give the hammer to Sam", [["given(hammer,sam)"]]),
    ("warehouse", "lift tote two", [["carrying(tote_2)"]]),
    ("drone", "inspect the roof", [["inspected(roof)"]]),
    # ... through its name or description when it has no phrases
    ("workshop", "unlock the steel cabinet", [["not locked(steel_cabinet)"]]),
    ("workshop", "vacuum bench 2", [["not dusty(bench_2)"]]),
    # 2. attributes after the noun, types as head nouns, relations through facts
    ("workshop", "fetch the tool on bench 2", [["holding(hammer)"]]),
    ("workshop", "pick up the wrench by the window", [["holding(wrench_2)"]]),
    ("workshop", "start the machine on bench 1", [["running(lathe)"]]),
    ("household", "pick up the cup on the counter", [["holding(white_cup)"]]),
    ("workshop", "fetch the small spanner", [["holding(wrench_2)"]]),
    # 3. delete effects and conditions
    ("workshop", "switch off the saw", [["not running(saw)"]]),
    ("workshop", "make sure the saw is not running", [["not running(saw)"]]),
    ("workshop", "the cabinet should be unlocked", [["not locked(steel_cabinet)"]]),
    ("workshop", "make sure the cabinet is locked", [["locked(steel_cabinet)"]]),
    ("household", "make sure the green bottle is not in the living room",
     [["not item_at(green_bottle,living_room)"]]),
    # 4. abbreviations
    ("workshop", "wait 5 min. and then announce break", [["waited(5)"], ["announced(break)"]]),
    ("workshop", "hand the drill to Dr. Kim", [["given(drill,dr_kim)"]]),
    # 5. a domain phrase beats a built-in verb
    ("workshop", "take the small wrench to bench 2", [["tool_at(wrench_2,bench_2)"]]),
    ("warehouse", "move tote 3 to station 1", [["tote_at(tote_3,station_1)"]]),
    # 6. plurals, quantifiers, names with digits in words, lists
    ("workshop", "clean both benches", [["not dusty(bench_1)", "not dusty(bench_2)"]]),
    ("workshop", "give both wrenches to Sam", [["given(wrench_1,sam)", "given(wrench_2,sam)"]]),
    ("drone", "inspect all the targets",
     [["inspected(bridge)", "inspected(roof)", "inspected(tower)"]]),
    ("warehouse", "drive to station two", [["robot_at(station_2)"]]),
    ("warehouse", "bring totes 1 and 2 to shelf c",
     [["tote_at(tote_1,shelf_c)"], ["tote_at(tote_2,shelf_c)"]]),
    # 7. synonyms, particles, compounds
    ("workshop", "switch the lights on", [["lights(on)"]]),
    ("workshop", "Could you grab the red spanner?", [["holding(wrench_1)"]]),
    ("household", "set the red cup down on the counter", [["item_at(red_cup,counter)"]]),
    ("household", "pick the red cup up", [["holding(red_cup)"]]),
    # 8. "there", "inside", ", please"
    ("workshop", "drive to bench 2 and put the drill there",
     [["robot_at(bench_2)"], ["tool_at(drill,bench_2)"]]),
    ("household", "go to the kitchen, please", [["robot_at(kitchen)"]]),
    # units converted by the parameter's declared unit, percentages, fractions
    ("workshop", "wait for half an hour", [["waited(30)"]]),
    ("household", "wait for a quarter of an hour", [["waited(900)"]]),
    ("household", "wait two and a half minutes", [["waited(150)"]]),
    ("humanoid", "walk to the door at seventy percent speed", [["robot_at(door)"]]),
    # ordering words
    ("household", "after you look at the red cup, say done", [["seen(red_cup)"],
                                                             ["spoken(done)"]]),
    ("household", "put the book on the shelf before you go to the kitchen",
     [["item_at(blue_book,shelf)"], ["robot_at(kitchen)"]]),
    ("workshop", "start the lathe and then stop it", [["running(lathe)"],
                                                      ["not running(lathe)"]]),
    # a domain from PDDL: names that look like determiners
    ("blocksworld", "put b on a", [["clear(b)", "on(b,a)"]]),
    ("drone", "take off and fly to the tower", [["flying"], ["drone_at(north)"]]),
])
def test_language_classes(bundles, domain, text, expected):
    assert planned(bundles, domain, text) == expected


@pytest.mark.parametrize(("domain", "text", "words"), [
    # 9. never a silent wrong plan: every content word is used or named
    ("workshop", "polish the lathe", []),
    ("workshop", "weld the bracket to the frame", ["weld"]),
    ("workshop", "paint the bracket purple", ["purple"]),
    ("household", "put the red cup on the moon", ["moon"]),
    ("warehouse", "drive to shelf a at 1.5 metres per second quickly and sing", ["sing"]),
    ("household", "wait 5 - 3 seconds", ["3"]),
])
def test_unexplained_words_are_named_not_dropped(bundles, domain, text, words):
    spec = read(bundles, domain, text)
    assert spec.status is GoalStatus.NOT_UNDERSTOOD, stages(spec)
    for word in words:
        assert word in spec.unknown and word in spec.reason


@pytest.mark.parametrize(("text", "reason"), [
    ("tighten the frame to 80 newton metres", "torque' must be in [5, 50], got 80"),
    ("wait 90 minutes", "minutes' must be in [1, 60], got 90"),
])
def test_a_value_out_of_range_is_a_reason_not_another_capability(bundles, text, reason):
    spec = read(bundles, "workshop", text)
    assert spec.status is GoalStatus.NOT_UNDERSTOOD
    assert reason in spec.reason


def test_a_negative_number_is_not_read_as_positive(bundles):
    spec = read(bundles, "household", "wait -5 seconds")
    assert spec.status is GoalStatus.NOT_UNDERSTOOD
    assert "got -5" in spec.reason


@pytest.mark.parametrize(("domain", "text", "candidates"), [
    ("workshop", "fetch the wrench", ("wrench_1", "wrench_2")),
    ("workshop", "put the wrench on the wall", ("wrench_1", "wrench_2")),
    ("workshop", "dust the bench", ("bench_1", "bench_2")),
])
def test_several_candidates_still_ask(bundles, domain, text, candidates):
    spec = read(bundles, domain, text)
    assert spec.status is GoalStatus.AMBIGUOUS
    assert spec.ambiguous[0].candidates == candidates


def test_stop_unless_the_clause_names_what_to_stop(bundles):
    assert read(bundles, "workshop", "stop").status is GoalStatus.STOP
    assert read(bundles, "workshop", "stop it now").status is GoalStatus.STOP
    assert planned(bundles, "workshop", "stop the saw") == [["not running(saw)"]]


def test_state_words_describe_objects_by_the_facts(bundles):
    b = bundles["workshop"]
    world = b.world.with_facts([*b.world.facts, Atom("running", ("lathe",))])
    context = DialogueContext(world=world)
    spec = RulesReader(b.domain, world).read("stop all the running machines", context)
    assert stages(spec) == [["not running(lathe)", "not running(saw)"]]
    # "the dusty benches" are both; once one is clean, only the other
    world = b.world.with_facts([f for f in b.world.facts if f != Atom("dusty", ("bench_1",))])
    spec = RulesReader(b.domain, world).read("vacuum the dusty bench",
                                                       DialogueContext(world=world))
    assert stages(spec) == [["not dusty(bench_2)"]]


def test_it_and_there_come_from_earlier_clauses_and_turns(bundles):
    # taking what is then handed over is one stage: handing it over needs taking it
    assert planned(bundles, "workshop", "fetch the hammer and give it to Dr. Kim") == [
        ["given(hammer,dr_kim)"]]
    b = bundles["workshop"]
    context = DialogueContext(world=b.world)
    first = RulesReader(b.domain, b.world).read("go to bench 1", context)
    for name in first.mentioned:  # what a Session records between turns
        context.mention(name)
    spec = RulesReader(b.domain, b.world).read("start the machine there", context)
    assert stages(spec) == [["running(lathe)"]]


def test_explanation_says_how_each_part_was_read(bundles):
    spec = read(bundles, "workshop", "fetch the red spanner and give it to Sam")
    text = "\n".join(spec.explanation)
    assert "'the red spanner' -> wrench_1" in text
    assert "fetch_tool(tool=wrench_1" in text and "hand_over(" in text
    assert "stage 1: given(wrench_1,sam) (from 'give it to Sam')" in text


@pytest.mark.parametrize(("text", "expected"), [
    # possessives through an owner attribute, and "her" for the person just named
    ("put Sam's hammer on bench 1", [["tool_at(hammer,bench_1)"]]),
    ("bring Dr. Kim her drill", [["given(drill,dr_kim)"]]),
    # times of day fill an hour and a minute
    ("set the alarm for 6:30 am", [["alarm_at(6,30)"]]),
    ("set the alarm to 7 pm", [["alarm_at(19,0)"]]),
    # half of one request across "and"
    ("call Sam and tell him the saw is free", [["told(sam,the saw is free)"]]),
    # a place the capability always uses
    ("throw the red wrench in the scrap bin", [["tool_at(wrench_1,scrap_bin)"]]),
    # a clause without a verb keeps the previous one's values
    ("paint the bracket red, then the frame", [["painted(bracket,red)"], ["painted(frame,red)"]]),
    # the ends of a parameter's range
    ("tighten the frame to maximum torque", [["tightened(frame,50)"]]),
    # relations through relative clauses and "the one in"
    ("fetch the tool in the locker", [["holding(drill)"]]),
    ("start the machine that is on bench 2", [["running(saw)"]]),
])
def test_references_values_and_requests_across_clauses(bundles, text, expected):
    assert planned(bundles, "workshop", text) == expected


def test_a_place_named_earlier_fills_an_open_place_parameter(bundles):
    # "there" is the bench the robot was sent to; tightening happens where the part is
    assert planned(bundles, "workshop", "drive to bench 2 and vacuum it") == [
        ["robot_at(bench_2)"], ["not dusty(bench_2)"]]


def test_conditions_with_values_and_where_things_end_up(bundles):
    assert planned(bundles, "workshop", "the hammer should end up on bench 1") == [
        ["tool_at(hammer,bench_1)"]]
    assert planned(bundles, "workshop", "make sure the frame is tightened to 30 newton metres"
                   ) == [["tightened(frame,30)"]]
